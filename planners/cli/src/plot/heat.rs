//! Heat maps on a log10 scale with their colour bar, and the viridis colour map.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::{Panel, draw_panel, out_err, register_font};
use crate::AppError;

/// The colour of cells whose value is exactly zero (below every log scale).
pub const ZERO_COLOR: RGBColor = RGBColor(205, 205, 205);
/// The colour of cells whose value is NaN (undefined).
pub const NAN_COLOR: RGBColor = RGBColor(0, 0, 0);

/// A heat map of `log10(value)` over a grid (`values[i][j]` at `(xs[i], ys[j])`); exact
/// zeros are drawn light grey and NaN cells black, both named under the colour bar.
///
/// ```
/// let map = ccrobot::plot::HeatMap {
///     title: "error".into(),
///     x_label: "phi [rad]".into(),
///     y_label: "delta [rad]".into(),
///     xs: vec![0.0, 1.0],
///     ys: vec![0.0, 1.0],
///     values: vec![vec![1e-3, 0.0], vec![f64::NAN, 1e-12]],
/// };
/// assert_eq!(map.values.len(), map.xs.len());
/// ```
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

/// A vertical colour bar: `color_of(t)` for `t` from 0 (bottom) to 1 (top), ticks at
/// `(t, label)`, a title above and swatches (colour, meaning) below.
pub(crate) struct ColourBar<'a> {
    pub title: &'a str,
    pub color_of: &'a dyn Fn(f64) -> RGBColor,
    pub ticks: Vec<(f64, String)>,
    pub swatches: &'a [(RGBColor, &'a str)],
}

impl ColourBar<'_> {
    /// Draws the bar into `area`, between `top` and `bottom` pixels from its top edge.
    pub(crate) fn draw<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, Shift>,
        top: i32,
        bottom: i32,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let font = ("sans-serif", 12).into_font();
        area.draw(&Text::new(self.title.to_owned(), (4, top - 30), font.clone()))?;
        let (x0, x1) = (8, 28);
        let bar_bottom = bottom - 22 * self.swatches.len() as i32 - 10;
        let span = f64::from((bar_bottom - top).max(1));
        for y in top..bar_bottom {
            let t = f64::from(bar_bottom - y) / span;
            area.draw(&Rectangle::new([(x0, y), (x1, y + 1)], (self.color_of)(t).filled()))?;
        }
        area.draw(&Rectangle::new([(x0, top), (x1, bar_bottom)], BLACK.stroke_width(1)))?;
        for (t, label) in &self.ticks {
            let y = bar_bottom - (t * span).round() as i32;
            area.draw(&PathElement::new(vec![(x1, y), (x1 + 5, y)], BLACK.stroke_width(1)))?;
            area.draw(&Text::new(label.clone(), (x1 + 8, y - 6), font.clone()))?;
        }
        for (k, (color, meaning)) in self.swatches.iter().enumerate() {
            let y = bar_bottom + 12 + 22 * k as i32;
            area.draw(&Rectangle::new([(x0, y), (x1, y + 14)], color.filled()))?;
            area.draw(&Rectangle::new([(x0, y), (x1, y + 14)], BLACK.stroke_width(1)))?;
            area.draw(&Text::new((*meaning).to_owned(), (x1 + 8, y + 1), font.clone()))?;
        }
        Ok(())
    }
}

/// Draws heat maps side by side on one log10 colour scale with its colour bar (in `unit`),
/// and line panels below.
pub fn heat_maps(path: &Path, maps: &[HeatMap], unit: &str, lines: &[Panel], size: (u32, u32)) -> Result<(), AppError> {
    register_font();
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(|e| out_err(path, e))?;
    let (top, bottom) = root.split_vertically(size.1 / 2);
    let all = maps.iter().flat_map(|m| m.values.iter().flatten()).copied().filter(|v| v.is_finite() && *v > 0.0);
    let (lo, hi) = all.map(f64::log10).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    let (lo, hi) = if lo.is_finite() { (lo.floor(), hi.ceil().max(lo.floor() + 1.0)) } else { (-16.0, 0.0) };
    let (maps_area, bar_area) = top.split_horizontally(size.0.saturating_sub(130));
    let areas = maps_area.split_evenly((1, maps.len().max(1)));
    for (map, area) in maps.iter().zip(areas) {
        draw_map(map, &area, lo, hi).map_err(|e| out_err(path, e))?;
    }
    let step = ((hi - lo) / 8.0).ceil().max(1.0);
    let ticks = (0..)
        .map(|k| lo + step * f64::from(k))
        .take_while(|v| *v <= hi + 1e-9)
        .map(|v| ((v - lo) / (hi - lo), format!("1e{v:.0}")))
        .collect();
    let title = format!("|error| [{unit}]");
    let bar = ColourBar {
        title: &title,
        color_of: &viridis,
        ticks,
        swatches: &[(ZERO_COLOR, "exactly 0"), (NAN_COLOR, "NaN")],
    };
    bar.draw(&bar_area, 48, i32::try_from(size.1 / 2).unwrap_or(i32::MAX) - 40).map_err(|e| out_err(path, e))?;
    let areas = bottom.split_evenly((1, lines.len().max(1)));
    for (panel, area) in lines.iter().zip(areas) {
        draw_panel(panel, &area).map_err(|e| out_err(path, e))?;
    }
    root.present().map_err(|e| out_err(path, e))
}

/// The viridis colour map (8 stops, linear interpolation), `t` in `[0, 1]` (dark to yellow).
///
/// ```
/// use ccrobot::plot::viridis;
/// assert_eq!(viridis(0.0), plotters::style::RGBColor(68, 1, 84));
/// assert_eq!(viridis(2.0), viridis(1.0));
/// ```
#[must_use]
pub fn viridis(t: f64) -> RGBColor {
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

fn draw_map<DB: DrawingBackend>(map: &HeatMap, area: &DrawingArea<DB, Shift>, lo: f64, hi: f64) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let (x0, x1) = (map.xs[0], map.xs[map.xs.len() - 1]);
    let (y0, y1) = (map.ys[0], map.ys[map.ys.len() - 1]);
    let (dx, dy) = ((x1 - x0) / (map.xs.len() - 1).max(1) as f64, (y1 - y0) / (map.ys.len() - 1).max(1) as f64);
    let mut chart = ChartBuilder::on(area)
        .caption(&map.title, ("sans-serif", 15))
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
                viridis(((v.log10() - lo) / (hi - lo)).clamp(0.0, 1.0))
            } else if v == 0.0 {
                ZERO_COLOR
            } else {
                NAN_COLOR
            };
            Rectangle::new([(x - dx / 2.0, y - dy / 2.0), (x + dx / 2.0, y + dy / 2.0)], color.filled())
        })
    });
    chart.draw_series(cells).map_err(|e| e.to_string())?;
    Ok(())
}
