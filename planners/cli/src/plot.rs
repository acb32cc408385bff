//! PNG line charts and heat maps with plotters and a bundled font (no system fonts needed).

use std::path::Path;
use std::sync::Once;

use plotters::prelude::*;
use plotters::style::FontStyle;

use crate::AppError;

static FONT: Once = Once::new();

/// Registers the bundled DejaVu Sans as `sans-serif` (once).
pub(crate) fn register_font() {
    FONT.call_once(|| {
        // The bytes are a valid TrueType file shipped with the crate; should registration
        // ever fail, plotters reports a font error when drawing, which is returned as an error.
        let _ =
            plotters::style::register_font("sans-serif", FontStyle::Normal, include_bytes!("../assets/DejaVuSans.ttf"));
    });
}

/// One curve of a line chart.
pub struct Series {
    /// Legend text.
    pub name: String,
    /// Points `(x, y)`; non-finite points are skipped.
    pub points: Vec<(f64, f64)>,
}

/// One panel of a figure.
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
    /// One mm is as long on both axes (shapes are not distorted; the legend goes to the lower
    /// right); linear axes only.
    pub equal_axes: bool,
}

fn out_err(path: &Path, e: impl std::fmt::Display) -> AppError {
    AppError::Output { path: path.display().to_string(), message: e.to_string() }
}

const COLORS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];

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
pub fn line_charts(path: &Path, panels: &[Panel], columns: usize, size: (u32, u32)) -> Result<(), AppError> {
    register_font();
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| out_err(path, e))?;
    let rows = panels.len().div_ceil(columns);
    let areas = root.split_evenly((rows, columns));
    for (panel, area) in panels.iter().zip(areas) {
        draw_panel(panel, &area).map_err(|e| out_err(path, e))?;
    }
    root.present().map_err(|e| out_err(path, e))
}

fn draw_panel<DB: DrawingBackend>(panel: &Panel, area: &DrawingArea<DB, plotters::coord::Shift>) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let xs = panel.series.iter().flat_map(|s| s.points.iter().map(|p| p.0));
    let ys = panel.series.iter().flat_map(|s| s.points.iter().map(|p| p.1));
    let (mut x0, mut x1) = bounds(xs, panel.log_x);
    let (mut y0, mut y1) = bounds(ys, panel.log_y);
    if panel.equal_axes && !panel.log_x && !panel.log_y {
        // the plotting area inside the caption, the label areas and the margins
        let (w, h) = area.dim_in_pixel();
        let (w, h) = ((f64::from(w) - 64.0 - 16.0).max(1.0), (f64::from(h) - 36.0 - 16.0 - 30.0).max(1.0));
        let per_pixel = ((x1 - x0) / w).max((y1 - y0) / h);
        let widen = |lo: &mut f64, hi: &mut f64, pixels: f64| {
            let (mid, half) = (0.5 * (*lo + *hi), 0.5 * per_pixel * pixels);
            (*lo, *hi) = (mid - half, mid + half);
        };
        widen(&mut x0, &mut x1, w);
        widen(&mut y0, &mut y1, h);
    }
    let mut builder = ChartBuilder::on(area);
    builder.caption(&panel.title, ("sans-serif", 18)).margin(8).x_label_area_size(36).y_label_area_size(64);
    macro_rules! finish {
        ($chart:expr) => {{
            let mut chart = $chart.map_err(|e| e.to_string())?;
            let fx = |v: &f64| tick(*v, panel.log_x);
            let fy = |v: &f64| tick(*v, panel.log_y);
            chart
                .configure_mesh()
                .x_desc(panel.x_label.as_str())
                .y_desc(panel.y_label.as_str())
                .x_label_formatter(&fx)
                .y_label_formatter(&fy)
                .label_style(("sans-serif", 12))
                .draw()
                .map_err(|e| e.to_string())?;
            for (i, s) in panel.series.iter().enumerate() {
                let color = COLORS[i % COLORS.len()];
                let pts: Vec<(f64, f64)> = s
                    .points
                    .iter()
                    .copied()
                    .filter(|(x, y)| {
                        x.is_finite() && y.is_finite() && (!panel.log_y || *y > 0.0) && (!panel.log_x || *x > 0.0)
                    })
                    .collect();
                chart
                    .draw_series(LineSeries::new(pts, color.stroke_width(2)))
                    .map_err(|e| e.to_string())?
                    .label(s.name.as_str())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2)));
            }
            if panel.series.len() > 1 || !panel.series.iter().all(|s| s.name.is_empty()) {
                // shapes drawn to scale leave their lower right empty (they rise from the base)
                let at = if panel.equal_axes {
                    plotters::chart::SeriesLabelPosition::LowerRight
                } else {
                    plotters::chart::SeriesLabelPosition::MiddleRight
                };
                chart
                    .configure_series_labels()
                    .position(at)
                    .background_style(WHITE.mix(0.8))
                    .border_style(BLACK)
                    .label_font(("sans-serif", 12))
                    .draw()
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
    Ok(())
}

/// A heat map of `log10(value)` over a grid (`values[i][j]` at `(xs[i], ys[j])`); NaN cells
/// are drawn black.
pub struct HeatMap {
    /// Title.
    pub title: String,
    /// X label.
    pub x_label: String,
    /// Y label.
    pub y_label: String,
    /// Grid x values.
    pub xs: Vec<f64>,
    /// Grid y values.
    pub ys: Vec<f64>,
    /// Values (positive; shown as log10).
    pub values: Vec<Vec<f64>>,
}

/// Draws heat maps side by side with a shared log10 colour scale, plus line panels below.
pub fn heat_maps(path: &Path, maps: &[HeatMap], lines: &[Panel], size: (u32, u32)) -> Result<(), AppError> {
    register_font();
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| out_err(path, e))?;
    let (top, bottom) = root.split_vertically(size.1 / 2);
    let all = maps.iter().flat_map(|m| m.values.iter().flatten()).copied().filter(|v| v.is_finite() && *v > 0.0);
    let (lo, hi) = bounds(all.map(f64::log10), false);
    let areas = top.split_evenly((1, maps.len().max(1)));
    for (map, area) in maps.iter().zip(areas) {
        draw_map(map, &area, lo, hi).map_err(|e| out_err(path, e))?;
    }
    let areas = bottom.split_evenly((1, lines.len().max(1)));
    for (panel, area) in lines.iter().zip(areas) {
        draw_panel(panel, &area).map_err(|e| out_err(path, e))?;
    }
    root.present().map_err(|e| out_err(path, e))
}

/// The viridis colour map (8 stops, linear interpolation), `t` in `[0, 1]`.
pub(crate) fn viridis(t: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 8] = [
        (68.0, 1.0, 84.0),
        (70.0, 50.0, 127.0),
        (54.0, 92.0, 141.0),
        (39.0, 127.0, 143.0),
        (31.0, 162.0, 136.0),
        (74.0, 194.0, 110.0),
        (160.0, 219.0, 57.0),
        (254.0, 232.0, 37.0),
    ];
    let x = t.clamp(0.0, 1.0) * 7.0;
    let i = (x.floor() as usize).min(6);
    let f = x - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let mix = |p: f64, q: f64| (p + f * (q - p)).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

fn draw_map<DB: DrawingBackend>(
    map: &HeatMap,
    area: &DrawingArea<DB, plotters::coord::Shift>,
    lo: f64,
    hi: f64,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let (x0, x1) = (map.xs[0], map.xs[map.xs.len() - 1]);
    let (y0, y1) = (map.ys[0], map.ys[map.ys.len() - 1]);
    let (dx, dy) = ((x1 - x0) / (map.xs.len() - 1).max(1) as f64, (y1 - y0) / (map.ys.len() - 1).max(1) as f64);
    let mut chart = ChartBuilder::on(area)
        .caption(format!("{} (log10 {lo:.0} dark .. {hi:.0} yellow; black NaN)", map.title), ("sans-serif", 14))
        .margin(8)
        .x_label_area_size(36)
        .y_label_area_size(48)
        .build_cartesian_2d(x0 - dx / 2.0..x1 + dx / 2.0, y0 - dy / 2.0..y1 + dy / 2.0)
        .map_err(|e| e.to_string())?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(map.x_label.as_str())
        .y_desc(map.y_label.as_str())
        .label_style(("sans-serif", 12))
        .draw()
        .map_err(|e| e.to_string())?;
    let cells = map.xs.iter().enumerate().flat_map(|(i, &x)| {
        map.ys.iter().enumerate().map(move |(j, &y)| {
            let v = map.values[i][j];
            let color = if v.is_finite() && v > 0.0 {
                let t = ((v.log10() - lo) / (hi - lo)).clamp(0.0, 1.0);
                viridis(t)
            } else if v == 0.0 {
                viridis(0.0)
            } else {
                RGBColor(0, 0, 0)
            };
            Rectangle::new([(x - dx / 2.0, y - dy / 2.0), (x + dx / 2.0, y + dy / 2.0)], color.filled())
        })
    });
    chart.draw_series(cells).map_err(|e| e.to_string())?;
    Ok(())
}
