//! The obstacles scenario of `ccrobot reproduce`: P2 behind a ball on the straight tip path
//! (scenario (a) of the tests), planned without and with the scene. `obstacles.csv` has the
//! smallest clearance of every point of both plans; `obstacles.png` draws the backbone at
//! several points of each, projected on the vertical plane through the base and P2 and seen
//! from above, with the ball's outline.
//!
//! ```no_run
//! let r = ccrobot::obstacles_plot::ball_scenario(std::path::Path::new("results")).unwrap();
//! assert!(r.without_scene_mm < 0.0 && r.with_scene_mm >= 2.0);
//! ```

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use cc_robot::{Chain, Obstacle, Scene, presets};
use planners::IkTarget;
use planners::trajectory::{PlanOptions, Trajectory, plan_task_space};

use crate::AppError;
use crate::plot::{Panel, Series, Stroke, line_chart_rows};

/// The ball of the scenario: on the straight path from P1 to P2, 10 mm off its line (mm).
pub const BALL: ([f64; 3], f64) = ([191.7373, 165.6157, 831.4509], 60.0);
/// The scene's margin (mm).
pub const MARGIN: f64 = 2.0;

/// What [`ball_scenario`] wrote and measured.
#[derive(Debug, Clone)]
pub struct BallScenario {
    /// `obstacles.csv` and `obstacles.png`.
    pub files: [PathBuf; 2],
    /// The smallest clearance of the plan without the scene (mm; negative: inside the ball).
    pub without_scene_mm: f64,
    /// The smallest clearance of the plan with it (mm).
    pub with_scene_mm: f64,
}

/// The scene of the scenario.
///
/// ```
/// assert_eq!(ccrobot::obstacles_plot::scene().unwrap().obstacles().len(), 1);
/// ```
pub fn scene() -> Result<Scene, AppError> {
    Ok(Scene::new(vec![Obstacle::sphere(BALL.0, BALL.1)?], MARGIN)?)
}

fn clearances(scene: &Scene, robot: &Chain, plan: &Trajectory) -> Result<Vec<f64>, AppError> {
    let mut out = Vec::with_capacity(plan.points.len());
    for p in &plan.points {
        out.push(scene.nearest(robot, &p.q)?.distance);
    }
    Ok(out)
}

/// Plans P1 -> P2 without and with the ball, writes `obstacles.csv` and `obstacles.png`.
pub fn ball_scenario(out: &Path) -> Result<BallScenario, AppError> {
    let robot = presets::paper_robot();
    let scene = scene()?;
    let target = IkTarget::position(presets::PAPER_P2);
    let free = plan_task_space(&robot, None, &target, &PlanOptions::default())?;
    let among =
        plan_task_space(&robot, None, &target, &PlanOptions { scene: Some(scene.clone()), ..PlanOptions::default() })?;
    if !among.converged {
        let why = among.failure.map_or_else(String::new, |f| f.to_string());
        return Err(AppError::Scenario(format!("the plan around the ball failed: {why}")));
    }
    let (c_free, c_among) = (clearances(&scene, &robot, &free)?, clearances(&scene, &robot, &among)?);
    let mut csv = String::from("point,t_s,clearance_without_scene_mm,clearance_with_scene_mm\n");
    for (k, (a, b)) in c_free.iter().zip(&c_among).enumerate() {
        let _ = writeln!(csv, "{k},{},{a},{b}", free.points[k].t);
    }
    let csv_path = out.join("obstacles.csv");
    std::fs::write(&csv_path, csv)
        .map_err(|e| AppError::Output { path: csv_path.display().to_string(), message: e.to_string() })?;
    // views: the vertical plane through the base and P2 (horizontal coordinate along P2's
    // direction), and from above (along, across)
    let [px, py, _] = presets::PAPER_P2;
    let h = px.hypot(py);
    let (c, s) = (px / h, py / h);
    let side = |p: &[f64; 3]| (p[0] * c + p[1] * s, p[2]);
    let top = |p: &[f64; 3]| (p[0] * c + p[1] * s, -p[0] * s + p[1] * c);
    let outline = |view: &dyn Fn(&[f64; 3]) -> (f64, f64)| -> Vec<(f64, f64)> {
        let (x, y) = view(&BALL.0);
        (0..=72)
            .map(|k| {
                let a = k as f64 * std::f64::consts::TAU / 72.0;
                (x + BALL.1 * a.cos(), y + BALL.1 * a.sin())
            })
            .collect()
    };
    let panel = |plan: &Trajectory,
                 clear: &[f64],
                 title: String,
                 view: &dyn Fn(&[f64; 3]) -> (f64, f64),
                 y_label: &str|
     -> Result<Panel, AppError> {
        let mut series = vec![Series::new(format!("ball, r = {} mm (outline)", BALL.1), outline(view)).with_color(1)];
        for (i, k) in [0, 15, 25, 30, 40, 49].into_iter().enumerate() {
            let Some(p) = plan.points.get(k) else { continue };
            let points = robot.backbone(&p.q, 40)?.iter().map(view).collect();
            let color = [0, 2, 3, 4, 5, 6][i];
            series
                .push(Series::new(format!("t = {:.2} s, clearance {:.1} mm", p.t, clear[k]), points).with_color(color));
        }
        series.push(
            Series::new("tip path", plan.points.iter().map(|p| view(&p.reached)).collect())
                .with_color(7)
                .with_stroke(Stroke::Dashed),
        );
        Ok(Panel::new(title, "along P2's direction [mm]", y_label, series)
            .equal_axes()
            .note("clearance: the backbone's smallest distance to the ball's surface (negative: inside)"))
    };
    let (without, with) =
        (c_free.iter().copied().fold(f64::INFINITY, f64::min), c_among.iter().copied().fold(f64::INFINITY, f64::min));
    let panels = [
        panel(&free, &c_free, format!("without the scene: collides ({without:.1} mm), side view"), &side, "z [mm]")?,
        panel(
            &among,
            &c_among,
            format!("with the scene: keeps {MARGIN} mm ({with:.1} mm), side view"),
            &side,
            "z [mm]",
        )?,
        panel(&free, &c_free, "without the scene, from above".into(), &top, "across [mm]")?,
        panel(
            &among,
            &c_among,
            "with the scene, from above (the tip passes over and beside it)".into(),
            &top,
            "across [mm]",
        )?,
    ];
    let png = out.join("obstacles.png");
    line_chart_rows(&png, &panels, 2, 1500, &[900, 430])?;
    Ok(BallScenario { files: [csv_path, png], without_scene_mm: without, with_scene_mm: with })
}
