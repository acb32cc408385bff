//! The figure of a planned motion (Fig. 6 in `ccrobot reproduce`, `trajectory.png` in
//! `ccrobot plan`): the tip path to scale, the tracking error, the coordinates, the
//! sections' bending vectors, rates and accelerations, and the tendon space (shortening,
//! rate and acceleration of every tendon), all against time in seconds.
//!
//! ```no_run
//! use cc_robot::presets;
//! use planners::IkTarget;
//! use planners::trajectory::{PlanOptions, plan_task_space};
//! let robot = presets::paper_robot();
//! let t = plan_task_space(&robot, None, &IkTarget::position(presets::PAPER_P2), &PlanOptions::default()).unwrap();
//! ccrobot::trajectory_plot::trajectory_figure(&t, &robot, std::path::Path::new("fig6.png"), "P1 -> P2").unwrap();
//! ```

use std::path::Path;

use cc_robot::{Chain, Kinematics};
use planners::trajectory::{Trajectory, TrajectoryPoint};

use crate::AppError;
use crate::plot::{Marker, Panel, Series, Stroke, line_charts};

/// The bending vector `(u, v) = phi (cos delta, sin delta)` of every section at `q`, in rad.
fn bending_vectors(chain: &Chain, q: &[f64]) -> Vec<(f64, f64)> {
    chain
        .space()
        .sections()
        .iter()
        .filter_map(|(at, s)| q.get(*at..*at + s.dof()).and_then(|qs| s.bending_vector(qs).ok()))
        .map(|(u, v, _)| (u, v))
        .collect()
}

/// Draws `t` (planned on `chain`) into `png`; `name` says where the motion goes.
pub fn trajectory_figure(t: &Trajectory, chain: &Chain, png: &Path, name: &str) -> Result<(), AppError> {
    let over_time =
        |f: &dyn Fn(&TrajectoryPoint) -> f64| -> Vec<(f64, f64)> { t.points.iter().map(|p| (p.t, f(p))).collect() };
    let per = |labels: &[String], pick: &dyn Fn(&TrajectoryPoint, usize) -> f64| -> Vec<Series> {
        labels.iter().enumerate().map(|(i, l)| Series::new(l.clone(), over_time(&|p| pick(p, i))).styled(i)).collect()
    };
    let path = |a: usize, b: usize| -> Vec<Series> {
        vec![
            Series::new("planned", t.points.iter().map(|p| (p.planned[a], p.planned[b])).collect()),
            Series::new("reached", t.points.iter().map(|p| (p.reached[a], p.reached[b])).collect())
                .with_stroke(Stroke::None)
                .with_marker(Marker::Circle),
        ]
    };
    // the units of the coordinates: rad, and mm for arc lengths and prismatic joints
    let in_mm: Vec<&str> =
        t.labels.iter().zip(&t.units).filter(|(_, u)| **u == "mm").map(|(l, _)| l.as_str()).collect();
    let unit = |quantity: &str, per: &str| {
        if in_mm.is_empty() {
            format!("{quantity} [rad{per}]")
        } else {
            format!("{quantity} [rad{per}; mm{per} for {}]", in_mm.join(", "))
        }
    };
    let time = "t [s]";
    let error = format!("largest {:.1e} mm", t.max_error());
    let mut panels = vec![
        Panel::new(format!("(a) tip path {name}, x-z"), "x [mm]", "z [mm]", path(0, 2)).equal_axes(),
        Panel::new("(a') tip path, y-z", "y [mm]", "z [mm]", path(1, 2)).equal_axes(),
        Panel::new(
            "(b) tracking error |planned - reached|",
            time,
            "error [mm] (log)",
            vec![Series::new("", over_time(&|p| p.error))],
        )
        .log_y()
        .zero_floor(1e-16)
        .note(error),
        Panel::new("(c) coordinates", time, unit("value", ""), per(&t.labels, &|p, i| p.q[i]))
            .note("δ jumps by π where a section passes straight"),
    ];
    let uv: Vec<Vec<(f64, f64)>> = t.points.iter().map(|p| bending_vectors(chain, &p.q)).collect();
    let sections = uv.first().map_or(0, Vec::len);
    if sections > 0 {
        let series = (0..sections)
            .flat_map(|k| [(k, 0, "u"), (k, 1, "v")])
            .enumerate()
            .map(|(i, (k, c, name))| {
                let points =
                    t.points.iter().zip(&uv).map(|(p, b)| (p.t, if c == 0 { b[k].0 } else { b[k].1 })).collect();
                Series::new(format!("{name}{}", k + 1), points).styled(i)
            })
            .collect();
        panels.push(
            Panel::new("(c') bending vectors u = φ cos δ, v = φ sin δ", time, "value [rad]", series)
                .note("smooth where (c) jumps: the plan runs in (u, v)"),
        );
    }
    panels.extend([
        Panel::new("(d) rates", time, unit("rate", "/s"), per(&t.labels, &|p, i| p.qd[i]))
            .note("from a straight start the rates grow like t^1/2"),
        Panel::new("(e) accelerations (exact)", time, unit("acceleration", "/s²"), per(&t.labels, &|p, i| p.qdd[i])),
        Panel::new("(f) tendon shortening", time, "shortening [mm]", per(&t.tendon_labels, &|p, i| p.tendons[i])),
        Panel::new("(g) tendon rates", time, "rate [mm/s]", per(&t.tendon_labels, &|p, i| p.tendons_d[i])),
        Panel::new(
            "(h) tendon accelerations",
            time,
            "acceleration [mm/s²]",
            per(&t.tendon_labels, &|p, i| p.tendons_dd[i]),
        ),
    ]);
    let rows = panels.len().div_ceil(3) as u32;
    line_charts(png, &panels, 3, (1500, 400 * rows))
}
