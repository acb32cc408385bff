//! PNG line charts and heat maps with plotters and a bundled font (no system fonts needed):
//! every series in its own colour, stroke and marker, legends and notes beside the data
//! (never on it), shapes to scale, and series that coincide named in a note.

mod heat;
mod legend;
mod style;

use std::path::Path;
use std::sync::Once;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;

pub(crate) use heat::ColourBar;
pub use heat::{HeatMap, NAN_COLOR, ZERO_COLOR, heat_maps, viridis};
pub use style::{COLORS, Marker, Stroke, cycle_style};

use crate::AppError;

static FONT: Once = Once::new();

/// Registers the bundled DejaVu Sans as `sans-serif` (once).
pub(crate) fn register_font() {
    FONT.call_once(|| {
        // The bytes are a valid TrueType file shipped with the crate; should registration
        // ever fail, plotters reports a font error when drawing, which is returned as an error.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            include_bytes!("../../assets/DejaVuSans.ttf"),
        );
    });
}

/// One curve of a line chart.
///
/// ```
/// use ccrobot::plot::{Marker, Series, Stroke};
/// let s = Series::new("reached", vec![(0.0, 1.0), (1.0, 2.0)]).with_stroke(Stroke::None).with_marker(Marker::Circle);
/// assert_eq!((s.stroke, s.marker, s.color), (Stroke::None, Marker::Circle, None));
/// ```
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text (an empty name has no legend entry).
    pub name: String,
    /// Points `(x, y)`; non-finite points are skipped.
    pub points: Vec<(f64, f64)>,
    /// Index into [`COLORS`]; `None`: the series' position in its panel.
    pub color: Option<usize>,
    /// How the points are joined.
    pub stroke: Stroke,
    /// The marker on the points.
    pub marker: Marker,
}

impl Series {
    /// A solid line in the next colour of its panel.
    ///
    /// ```
    /// let s = ccrobot::plot::Series::new("tip", vec![(0.0, 0.0)]);
    /// assert_eq!(s.name, "tip");
    /// ```
    #[must_use]
    pub fn new(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self { name: name.into(), points, color: None, stroke: Stroke::Solid, marker: Marker::None }
    }

    /// The same series in colour `index` of [`COLORS`] (taken modulo their number).
    ///
    /// ```
    /// assert_eq!(ccrobot::plot::Series::new("a", vec![]).with_color(3).color, Some(3));
    /// ```
    #[must_use]
    pub fn with_color(mut self, index: usize) -> Self {
        self.color = Some(index);
        self
    }

    /// The same series with another stroke.
    ///
    /// ```
    /// use ccrobot::plot::{Series, Stroke};
    /// assert_eq!(Series::new("a", vec![]).with_stroke(Stroke::Dashed).stroke, Stroke::Dashed);
    /// ```
    #[must_use]
    pub fn with_stroke(mut self, stroke: Stroke) -> Self {
        self.stroke = stroke;
        self
    }

    /// The same series with markers.
    ///
    /// ```
    /// use ccrobot::plot::{Marker, Series};
    /// assert_eq!(Series::new("a", vec![]).with_marker(Marker::Cross).marker, Marker::Cross);
    /// ```
    #[must_use]
    pub fn with_marker(mut self, marker: Marker) -> Self {
        self.marker = marker;
        self
    }

    /// The same series in the `i`-th style of [`cycle_style`] (stroke and marker).
    ///
    /// ```
    /// use ccrobot::plot::{Series, cycle_style};
    /// let s = Series::new("a", vec![]).styled(2);
    /// assert_eq!((s.stroke, s.marker), cycle_style(2));
    /// ```
    #[must_use]
    pub fn styled(self, i: usize) -> Self {
        let (stroke, marker) = cycle_style(i);
        self.with_stroke(stroke).with_marker(marker)
    }
}

/// One panel of a figure.
///
/// ```
/// use ccrobot::plot::{Panel, Series};
/// let p = Panel::new("error", "t [s]", "e [mm]", vec![Series::new("e", vec![(0.0, 1e-3)])]).log_y().note("P2 reached");
/// assert!(p.log_y && !p.log_x && p.notes.len() == 1);
/// ```
#[derive(Debug, Clone)]
pub struct Panel {
    /// Title above the panel.
    pub title: String,
    /// X-axis label (with unit).
    pub x_label: String,
    /// Y-axis label (with unit).
    pub y_label: String,
    /// The curves.
    pub series: Vec<Series>,
    /// Logarithmic y axis.
    pub log_y: bool,
    /// Logarithmic x axis.
    pub log_x: bool,
    /// One mm is as long on both axes (shapes are not distorted); linear axes only.
    pub equal_axes: bool,
    /// Lines of text under the legend (what the reader should know about the series).
    pub notes: Vec<String>,
    /// On a log y axis: values at or below this one (exact zeros) are drawn on it, and its
    /// tick reads `0`.
    pub zero_floor: Option<f64>,
}

impl Panel {
    /// A panel with linear axes and no notes.
    ///
    /// ```
    /// let p = ccrobot::plot::Panel::new("path", "x [mm]", "z [mm]", vec![]);
    /// assert!(!p.equal_axes && p.zero_floor.is_none());
    /// ```
    #[must_use]
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
        series: Vec<Series>,
    ) -> Self {
        Self {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series,
            log_y: false,
            log_x: false,
            equal_axes: false,
            notes: Vec::new(),
            zero_floor: None,
        }
    }

    /// The same panel with a logarithmic x axis.
    ///
    /// ```
    /// assert!(ccrobot::plot::Panel::new("a", "x", "y", vec![]).log_x().log_x);
    /// ```
    #[must_use]
    pub fn log_x(mut self) -> Self {
        self.log_x = true;
        self
    }

    /// The same panel with a logarithmic y axis.
    ///
    /// ```
    /// assert!(ccrobot::plot::Panel::new("a", "x", "y", vec![]).log_y().log_y);
    /// ```
    #[must_use]
    pub fn log_y(mut self) -> Self {
        self.log_y = true;
        self
    }

    /// The same panel drawn to scale (one mm as long on both axes).
    ///
    /// ```
    /// assert!(ccrobot::plot::Panel::new("a", "x", "y", vec![]).equal_axes().equal_axes);
    /// ```
    #[must_use]
    pub fn equal_axes(mut self) -> Self {
        self.equal_axes = true;
        self
    }

    /// The same panel with one more note under its legend.
    ///
    /// ```
    /// assert_eq!(ccrobot::plot::Panel::new("a", "x", "y", vec![]).note("n").notes, ["n"]);
    /// ```
    #[must_use]
    pub fn note(mut self, text: impl Into<String>) -> Self {
        self.notes.push(text.into());
        self
    }

    /// The same panel drawing values at or below `floor` on it, its tick labelled `0` (for
    /// exact zeros on a log axis).
    ///
    /// ```
    /// assert_eq!(ccrobot::plot::Panel::new("a", "x", "y", vec![]).log_y().zero_floor(1e-16).zero_floor, Some(1e-16));
    /// ```
    #[must_use]
    pub fn zero_floor(mut self, floor: f64) -> Self {
        self.zero_floor = Some(floor);
        self
    }

    /// The zero floor where it applies: on a log y axis.
    fn floor(&self) -> Option<f64> {
        self.zero_floor.filter(|_| self.log_y)
    }

    /// The notes to print: the panel's own, then one for each pair of series drawn over each
    /// other (the same number of points, every point within 0.1% of the axes' spans).
    fn all_notes(&self, spans: (f64, f64)) -> Vec<String> {
        let mut notes = self.notes.clone();
        let at = |v: f64, log: bool| if log { v.max(f64::MIN_POSITIVE).log10() } else { v };
        for (i, a) in self.series.iter().enumerate() {
            for b in &self.series[i + 1..] {
                let same = !a.name.is_empty()
                    && !b.name.is_empty()
                    && a.points.len() == b.points.len()
                    && !a.points.is_empty()
                    && a.points.iter().zip(&b.points).all(|(p, q)| {
                        let dx = (at(p.0, self.log_x) - at(q.0, self.log_x)).abs() / spans.0;
                        let dy = (at(p.1, self.log_y) - at(q.1, self.log_y)).abs() / spans.1;
                        !(dx > 1e-3 || dy > 1e-3)
                    });
                if same {
                    notes.push(format!("{} and {} coincide", a.name, b.name));
                }
            }
        }
        if let Some(floor) = self.floor() {
            let any = self.series.iter().any(|s| s.points.iter().any(|p| p.1 <= floor));
            if any {
                notes.push(format!("exact zeros are drawn on the line 0 (at {floor:.0e})"));
            }
        }
        notes
    }
}

fn out_err(path: &Path, e: impl std::fmt::Display) -> AppError {
    AppError::Output { path: path.display().to_string(), message: e.to_string() }
}

fn bounds(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite() && (!log || *v > 0.0)) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return if log { (1e-16, 1.0) } else { (0.0, 1.0) };
    }
    if log {
        (lo / 2.0, hi * 2.0)
    } else if hi - lo < 1e-12 * (1.0 + hi.abs()) {
        (lo - 1.0, hi + 1.0)
    } else {
        let pad = 0.05 * (hi - lo);
        (lo - pad, hi + pad)
    }
}

/// The ranges `x` and `y` widened about their middles so that one unit is as many pixels
/// on both axes of a plotting area of `pixels` (width, height).
pub(crate) fn to_scale(x: (f64, f64), y: (f64, f64), pixels: (f64, f64)) -> ((f64, f64), (f64, f64)) {
    let (w, h) = (pixels.0.max(1.0), pixels.1.max(1.0));
    let per_pixel = ((x.1 - x.0) / w).max((y.1 - y.0) / h);
    let widen = |(lo, hi): (f64, f64), pixels: f64| {
        let (mid, half) = (0.5 * (lo + hi), 0.5 * per_pixel * pixels);
        (mid - half, mid + half)
    };
    (widen(x, w), widen(y, h))
}

/// A short tick label: powers of ten on log axes, a few significant digits otherwise.
fn tick(v: f64, log: bool) -> String {
    if log {
        return format!("{v:.0e}");
    }
    let a = v.abs();
    if a != 0.0 && !(1e-2..1e4).contains(&a) {
        format!("{v:.1e}")
    } else {
        let t = format!("{v:.3}");
        let t = t.trim_end_matches('0').trim_end_matches('.');
        if t == "-0" { "0".to_owned() } else { t.to_owned() }
    }
}

/// Draws `panels` in a grid of `columns` into a PNG of `width x height` pixels.
///
/// ```no_run
/// use ccrobot::plot::{Panel, Series, line_charts};
/// let p = Panel::new("a line", "x [mm]", "y [mm]", vec![Series::new("y = x", vec![(0.0, 0.0), (1.0, 1.0)])]);
/// line_charts(std::path::Path::new("line.png"), &[p], 1, (600, 400)).unwrap();
/// ```
pub fn line_charts(path: &Path, panels: &[Panel], columns: usize, size: (u32, u32)) -> Result<(), AppError> {
    let rows = panels.len().div_ceil(columns.max(1)) as u32;
    let heights = vec![size.1 / rows.max(1); rows as usize];
    line_chart_rows(path, panels, columns, size.0, &heights)
}

/// [`line_charts`] with rows of their own heights (pixels), so that shapes drawn to scale
/// fill their panels: a grid of `columns`, `width` pixels wide.
///
/// ```no_run
/// use ccrobot::plot::{Panel, Series, line_chart_rows};
/// let tall = Panel::new("side", "x [mm]", "z [mm]", vec![Series::new("", vec![(0.0, 0.0), (1.0, 3.0)])]).equal_axes();
/// let flat = Panel::new("top", "x [mm]", "y [mm]", vec![Series::new("", vec![(0.0, 0.0), (3.0, 1.0)])]).equal_axes();
/// line_chart_rows(std::path::Path::new("shapes.png"), &[tall, flat], 1, 600, &[900, 300]).unwrap();
/// ```
pub fn line_chart_rows(
    path: &Path,
    panels: &[Panel],
    columns: usize,
    width: u32,
    heights: &[u32],
) -> Result<(), AppError> {
    register_font();
    let root = BitMapBackend::new(path, (width, heights.iter().sum::<u32>().max(1))).into_drawing_area();
    root.fill(&WHITE).map_err(|e| out_err(path, e))?;
    let columns = columns.max(1);
    let breaks: Vec<i32> = (1..columns).map(|c| (width as usize * c / columns) as i32).collect();
    let rows: Vec<i32> = heights
        .iter()
        .scan(0, |y, h| {
            *y += *h as i32;
            Some(*y)
        })
        .take(heights.len().saturating_sub(1))
        .collect();
    let areas = root.split_by_breakpoints(breaks, rows);
    for (panel, area) in panels.iter().zip(areas) {
        draw_panel(panel, &area).map_err(|e| out_err(path, e))?;
    }
    root.present().map_err(|e| out_err(path, e))
}

/// The points of `s` that can be drawn on the panel's axes (finite, positive on log axes,
/// lifted to the zero floor).
fn drawable(panel: &Panel, s: &Series) -> Vec<(f64, f64)> {
    s.points
        .iter()
        .map(|&(x, y)| match panel.floor() {
            Some(f) if y <= f => (x, f),
            _ => (x, y),
        })
        .filter(|(x, y)| x.is_finite() && y.is_finite() && (!panel.log_y || *y > 0.0) && (!panel.log_x || *x > 0.0))
        .collect()
}

fn draw_panel<DB: DrawingBackend>(panel: &Panel, area: &DrawingArea<DB, Shift>) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let lifted: Vec<Vec<(f64, f64)>> = panel.series.iter().map(|s| drawable(panel, s)).collect();
    let (mut x0, mut x1) = bounds(lifted.iter().flatten().map(|p| p.0), panel.log_x);
    let (mut y0, mut y1) = bounds(lifted.iter().flatten().map(|p| p.1), panel.log_y);
    if let Some(f) = panel.floor() {
        y0 = f / 1.6;
        y1 = y1.max(f * 10.0);
    }
    let spans = |log: bool, lo: f64, hi: f64| if log { (hi / lo).log10() } else { hi - lo };
    let notes = panel.all_notes((spans(panel.log_x, x0, x1), spans(panel.log_y, y0, y1)));
    let area = area.titled(&panel.title, ("sans-serif", 17)).map_err(|e| e.to_string())?;
    let named: Vec<&str> = panel.series.iter().map(|s| s.name.as_str()).filter(|n| !n.is_empty()).collect();
    let (w, h) = area.dim_in_pixel();
    let legend_width = if named.is_empty() && notes.is_empty() {
        0
    } else {
        legend::width(&named, w * 2 / 5).max(if notes.is_empty() { 0 } else { (w / 4).min(170) })
    };
    let (chart_area, legend_area) = area.split_horizontally(w - legend_width);
    if panel.equal_axes && !panel.log_x && !panel.log_y {
        // the plotting area inside the label areas and the margins
        let pixels = (f64::from(w - legend_width) - 64.0 - 16.0, f64::from(h) - 36.0 - 16.0);
        ((x0, x1), (y0, y1)) = to_scale((x0, x1), (y0, y1), pixels);
    }
    let mut builder = ChartBuilder::on(&chart_area);
    builder.margin(8).x_label_area_size(36).y_label_area_size(64);
    macro_rules! finish {
        ($chart:expr) => {{
            let mut chart = $chart.map_err(|e| e.to_string())?;
            let floor = panel.floor();
            let fx = |v: &f64| tick(*v, panel.log_x);
            let fy = |v: &f64| match floor {
                Some(f) if *v < f * 1.5 => String::new(),
                _ => tick(*v, panel.log_y),
            };
            chart
                .configure_mesh()
                .x_desc(panel.x_label.as_str())
                .y_desc(panel.y_label.as_str())
                .x_label_formatter(&fx)
                .y_label_formatter(&fy)
                .y_labels(if panel.log_y { 20 } else { 10 })
                .label_style(("sans-serif", 12))
                .draw()
                .map_err(|e| e.to_string())?;
            if let Some(f) = floor {
                // the floor's own tick: log axes label powers of ten only where they fit
                let (px, py) = chart.backend_coord(&(x0, f));
                let (bx, by) = chart_area.get_base_pixel();
                let (px, py) = (px - bx, py - by);
                chart_area.draw(&PathElement::new(vec![(px - 5, py), (px, py)], BLACK)).map_err(|e| e.to_string())?;
                chart_area.draw(&Text::new("0", (px - 16, py - 6), ("sans-serif", 12))).map_err(|e| e.to_string())?;
            }
            for (i, (s, pts)) in panel.series.iter().zip(&lifted).enumerate() {
                let color = COLORS[s.color.unwrap_or(i) % COLORS.len()];
                let line = color.stroke_width(2);
                match s.stroke {
                    Stroke::Solid => chart.draw_series(LineSeries::new(pts.iter().copied(), line)).map(|_| ()),
                    Stroke::Dashed => {
                        chart.draw_series(DashedLineSeries::new(pts.iter().copied(), 8, 5, line)).map(|_| ())
                    }
                    Stroke::Dotted => chart
                        .draw_series(DottedLineSeries::new(pts.iter().copied(), 0, 6, move |c| {
                            Circle::new(c, 1, color.filled())
                        }))
                        .map(|_| ()),
                    Stroke::None => Ok(()),
                }
                .map_err(|e| e.to_string())?;
                // a scatter (no line) marks every point; a line about 25 of them
                let scatter = s.stroke == Stroke::None;
                let keep = style::marked(pts.len());
                let marked = || pts.iter().enumerate().filter(|(k, _)| scatter || keep(*k)).map(|(_, p)| *p);
                style::with_marker_shape!(s.marker, color, |shape| chart.draw_series(marked().map(shape)).map(|_| ()))
                    .map_err(|e| e.to_string())?;
            }
        }};
    }
    match (panel.log_x, panel.log_y) {
        (false, false) => finish!(builder.build_cartesian_2d(x0..x1, y0..y1)),
        (false, true) => finish!(builder.build_cartesian_2d(x0..x1, (y0..y1).log_scale())),
        (true, false) => finish!(builder.build_cartesian_2d((x0..x1).log_scale(), y0..y1)),
        (true, true) => finish!(builder.build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())),
    }
    if legend_width > 0 {
        let entries: Vec<legend::Entry<'_>> = panel
            .series
            .iter()
            .enumerate()
            .filter(|(_, s)| !s.name.is_empty())
            .map(|(i, s)| legend::Entry {
                text: &s.name,
                color: COLORS[s.color.unwrap_or(i) % COLORS.len()],
                stroke: s.stroke,
                marker: s.marker,
            })
            .collect();
        legend::draw(&legend_area, &entries, &notes, 12).map_err(|e| e.to_string())?;
    }
    Ok(())
}
