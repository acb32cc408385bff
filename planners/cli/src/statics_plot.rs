//! Statics beside the paper: the peer benchmark robot under a few tension sets, both models,
//! against the peer implementation's numbers (`statics.csv`), and the backbone shapes
//! projected on the x-z and y-z planes (`statics.png`, the book's figure).
//!
//! ```no_run
//! let c = ccrobot::statics_plot::peer_comparison(std::path::Path::new("results")).unwrap();
//! assert!(c.max_peer_error_mm < 0.05);
//! ```

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use cc_robot::presets;
use cc_robot::statics::{Load, Shape, Statics, StaticsModel, StaticsOptions};

use crate::AppError;
use crate::plot::{Marker, Panel, Series, Stroke, line_charts};

/// The tension sets (N, peer robot) with the tip of the peer implementation's Cosserat rod
/// (mm) where it is published: its two test cases, and the set its C++ solves only with a
/// manual continuation.
pub const PEER_CASES: [([f64; 6], Option<[f64; 3]>); 3] = [
    ([2.0, 0.0, 0.0, 0.0, 0.0, 0.0], Some([0.000, 115.335, 379.659])),
    ([0.0, 0.0, 0.0, 1.0, 1.0, 0.0], Some([67.165, 38.778, 389.783])),
    ([4.0, 0.0, 0.0, 0.0, 2.0, 0.0], None),
];

/// A tension set with a tip force (N), where the models part: the tip force's moment grows
/// along the backbone, so the curvature is no longer constant.
pub const TIP_FORCE_CASE: ([f64; 6], [f64; 3]) = ([2.0, 0.0, 0.0, 0.0, 1.0, 0.0], [0.0, -0.1, 0.0]);

/// What [`peer_comparison`] wrote and measured.
#[derive(Debug, Clone)]
pub struct PeerComparison {
    /// `statics.csv` and `statics.png`.
    pub files: [PathBuf; 2],
    /// Largest distance of our Cosserat tip from the peer's (mm).
    pub max_peer_error_mm: f64,
    /// Largest distance between our `cc` and `cosserat` disks, over the tension-only sets (mm).
    pub max_cc_gap_mm: f64,
}

/// One load's shapes: its label, the shape of each model, and the peer implementation's
/// tip (mm) where it is published.
///
/// ```
/// let case: ccrobot::statics_plot::LoadCase = ("T = (2, 0, 0, 0, 0, 0) N".into(), Vec::new(), None);
/// assert!(case.1.is_empty() && case.2.is_none());
/// ```
pub type LoadCase = (String, Vec<Shape>, Option<[f64; 3]>);

/// Draws the disks of each labelled set of shapes (one colour per set: the `cc` model as a
/// solid line, the `cosserat` rod as circles at its disks) in x-z and y-z projections, to
/// scale, with the peer implementation's tips (crosses) where a set has one, into a PNG.
pub fn backbone_png(path: &Path, sets: &[LoadCase]) -> Result<(), AppError> {
    let projection = |axis: usize, title: &str, x_label: &str, named: bool| {
        let name = |text: String| if named { text } else { String::new() };
        let mut series = Vec::new();
        for (k, (label, shapes, peer)) in sets.iter().enumerate() {
            for s in shapes {
                let points = s.disk_positions().iter().map(|p| (p[axis], p[2])).collect();
                let line = Series::new(name(format!("{label}: {}", s.model.name())), points).with_color(k);
                series.push(match s.model {
                    StaticsModel::ConstantCurvature => line,
                    StaticsModel::Cosserat => line.with_stroke(Stroke::None).with_marker(Marker::Circle),
                });
            }
            if let Some(p) = peer {
                series.push(
                    Series::new(name(format!("{label}: peer's Cosserat tip")), vec![(p[axis], p[2])])
                        .with_color(k)
                        .with_stroke(Stroke::None)
                        .with_marker(Marker::Cross),
                );
            }
        }
        let panel = Panel::new(title, x_label, "z [mm]", series).equal_axes();
        if named {
            panel.note("cc: constant-curvature moment balance; cosserat: the Cosserat rod (circles at the disks)")
        } else {
            panel
        }
    };
    let panels = [
        projection(0, "backbones under tendon tensions T, x-z projection", "x [mm]", false),
        projection(1, "y-z projection: cc (lines) against the Cosserat rod (circles)", "y [mm]", true),
    ];
    line_charts(path, &panels, 2, (1500, 800))
}

/// Solves [`PEER_CASES`] and [`TIP_FORCE_CASE`] with both models, writes `statics.csv` (one
/// row per set and model: tip, peer tip, distance to it, largest disk gap between the models,
/// Newton iterations, solve time) and `statics.png` (the backbones) into `out`.
pub fn peer_comparison(out: &Path) -> Result<PeerComparison, AppError> {
    let statics = Statics::new(&presets::peer_robot())?;
    let options = StaticsOptions::default();
    let mut csv = String::from(
        "tensions_n,tip_force_n,model,x,y,z,peer_x,peer_y,peer_z,peer_distance_mm,cc_gap_mm,iterations,time_s\n",
    );
    let (mut max_peer_error_mm, mut max_cc_gap_mm) = (0.0_f64, 0.0_f64);
    let mut sets = Vec::new();
    let cases = PEER_CASES.iter().map(|(t, peer)| (*t, [0.0; 3], *peer));
    for (t, force, peer) in cases.chain([(TIP_FORCE_CASE.0, TIP_FORCE_CASE.1, None)]) {
        let load = Load::tensions(t.to_vec()).with_tip_force(force);
        let mut shapes = Vec::new();
        let mut times = Vec::new();
        for model in [StaticsModel::ConstantCurvature, StaticsModel::Cosserat] {
            let start = std::time::Instant::now();
            shapes.push(statics.solve(&load, model, &options)?);
            times.push(start.elapsed().as_secs_f64());
        }
        let gap = shapes[0]
            .disk_positions()
            .iter()
            .zip(shapes[1].disk_positions())
            .map(|(a, b)| dq_core::vec3::distance(*a, b))
            .fold(0.0, f64::max);
        if force == [0.0; 3] {
            max_cc_gap_mm = max_cc_gap_mm.max(gap);
        }
        let words = |v: &[f64]| v.iter().map(f64::to_string).collect::<Vec<_>>().join(" ");
        for (shape, time) in shapes.iter().zip(&times) {
            let p = shape.tip_position();
            let (peer_cols, distance) = match peer {
                Some(q) => {
                    let d = dq_core::vec3::distance(p, q);
                    if shape.model == StaticsModel::Cosserat {
                        max_peer_error_mm = max_peer_error_mm.max(d);
                    }
                    (format!("{},{},{}", q[0], q[1], q[2]), d.to_string())
                }
                None => (",,".to_owned(), String::new()),
            };
            let _ = writeln!(
                csv,
                "{},{},{},{},{},{},{peer_cols},{distance},{gap},{},{time}",
                words(&t),
                words(&force),
                shape.model.name(),
                p[0],
                p[1],
                p[2],
                shape.iterations
            );
        }
        let label = tension_label(&t, force);
        sets.push((label, shapes, peer));
    }
    let csv_path = out.join("statics.csv");
    std::fs::write(&csv_path, csv)
        .map_err(|e| AppError::Output { path: csv_path.display().to_string(), message: e.to_string() })?;
    let png = out.join("statics.png");
    backbone_png(&png, &sets)?;
    Ok(PeerComparison { files: [csv_path, png], max_peer_error_mm, max_cc_gap_mm })
}

/// `T = (2, 0, 0, 0, 0, 0) N`, and `, tip force (0, -0.1, 0) N` where there is one.
pub(crate) fn tension_label(tensions: &[f64], force: [f64; 3]) -> String {
    let list = |v: &[f64]| v.iter().map(f64::to_string).collect::<Vec<_>>().join(", ");
    if force == [0.0; 3] {
        format!("T = ({}) N", list(tensions))
    } else {
        format!("T = ({}) N, tip force ({}) N", list(tensions), list(&force))
    }
}
