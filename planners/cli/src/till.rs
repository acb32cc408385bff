//! Till's tendon-robot dynamics (ContinuumRobotExamples, MIT), run here with his C++ at his
//! settings and at finer ones (`data/till-dynamics/`, how it was made is in the README
//! there), against this project's [`Simulation`] of the same scenario
//! (`cc-robot/scenarios/till_tendon.toml`).

use std::path::Path;

use cc_robot::Chain;
use cc_robot::dynamics::{Scenario, ScenarioFile, Simulation, Snapshot};

use crate::AppError;

/// His tip at his settings (200 nodes, 50 ms), compiled in.
pub const TIP_N200: &str = include_str!("../data/till-dynamics/tip_n200.csv");
/// His tip at 800 nodes and 12.5 ms.
pub const TIP_N800: &str = include_str!("../data/till-dynamics/tip_n800.csv");
/// The scenario at his settings.
pub const SCENARIO_TOML: &str = include_str!("../../../cc-robot/scenarios/till_tendon.toml");
/// The robot.
pub const ROBOT_TOML: &str = include_str!("../../../cc-robot/robots/till_dynamics.toml");

/// One row of his output: time (s), tip (mm), tension (N).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TillState {
    /// Time (s).
    pub t: f64,
    /// Tip position (mm).
    pub tip: [f64; 3],
    /// Tension (N).
    pub tension: f64,
}

/// Reads one of his files.
///
/// ```
/// let his = ccrobot::till::read(ccrobot::till::TIP_N200).unwrap();
/// assert_eq!(his.len(), 500);
/// assert!((his[0].tip[0] + 149.3).abs() < 0.1); // sagging
/// ```
pub fn read(text: &str) -> Result<Vec<TillState>, AppError> {
    text.lines()
        .skip(1)
        .enumerate()
        .map(|(i, line)| {
            let v: Vec<f64> = line.split(',').filter_map(|c| c.trim().parse().ok()).collect();
            match v[..] {
                [t, x, y, z, tension] => Ok(TillState { t, tip: [x, y, z], tension }),
                _ => Err(AppError::Data(format!("Till's dynamics, line {}: five numbers expected", i + 2))),
            }
        })
        .collect()
}

/// The robot and the scenario at his settings, or with `nodes` and `dt` changed.
///
/// ```
/// let (_, s) = ccrobot::till::scenario(None).unwrap();
/// assert_eq!((s.nodes, s.dt, s.steps()), (200, 0.05, 500));
/// ```
pub fn scenario(finer: Option<(usize, f64)>) -> Result<(Chain, Scenario), AppError> {
    let chain = Chain::from_toml(ROBOT_TOML)?;
    let mut s = ScenarioFile::from_toml(SCENARIO_TOML).map_err(|e| AppError::Data(e.to_string()))?.scenario;
    if let Some((nodes, dt)) = finer {
        (s.nodes, s.dt) = (nodes, dt);
    }
    Ok((chain, s))
}

/// This project's run against his, state by state (his `i`-th row is the state at
/// `i dt`): the largest and the RMS tip distance (mm), and the run's wall time (s).
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// This project's states.
    pub ours: Vec<Snapshot>,
    /// His.
    pub his: Vec<TillState>,
    /// Largest tip distance over the run (mm).
    pub worst: f64,
    /// RMS tip distance (mm).
    pub rms: f64,
    /// Wall time of the simulation (s).
    pub seconds: f64,
}

/// Runs the scenario (at his settings or `finer`) and compares it with `his`.
pub fn compare(finer: Option<(usize, f64)>, his: Vec<TillState>) -> Result<Comparison, AppError> {
    let (chain, scenario) = scenario(finer)?;
    let start = std::time::Instant::now();
    let mut sim = Simulation::new(&chain, &scenario).map_err(|e| AppError::Data(e.to_string()))?;
    let ours = sim.run().map_err(|e| AppError::Data(e.to_string()))?;
    let seconds = start.elapsed().as_secs_f64();
    let d: Vec<f64> = his.iter().zip(&ours).map(|(h, o)| dq_core::vec3::distance(h.tip, o.tip_position())).collect();
    let worst = d.iter().copied().fold(0.0, f64::max);
    let rms = (d.iter().map(|x| x * x).sum::<f64>() / d.len().max(1) as f64).sqrt();
    Ok(Comparison { ours, his, worst, rms, seconds })
}

/// What `ccrobot reproduce` found: the summary lines and the files.
#[derive(Debug, Clone, PartialEq)]
pub struct TillReport {
    /// Largest tip distance at his settings (mm).
    pub worst_mm: f64,
    /// Largest tip distance at 800 nodes and 12.5 ms (mm), unless skipped.
    pub fine_worst_mm: Option<f64>,
    /// Lines for the terminal.
    pub lines: Vec<String>,
    /// `till.csv`, `till.png`.
    pub files: Vec<std::path::PathBuf>,
}

/// `ccrobot reproduce`'s part: the comparison at his settings and (with `fine`) at 800
/// nodes and 12.5 ms; `till.csv` (time, his and our tip x and z and tension at his
/// settings) and `till.png` (tip x against time, his over ours).
pub fn reproduce(out: &Path, fine: bool) -> Result<TillReport, AppError> {
    let his = compare(None, read(TIP_N200)?)?;
    let finer = if fine { Some(compare(Some((800, 0.0125)), read(TIP_N800)?)?) } else { None };
    let mut csv =
        String::from("t_s,till_tip_x_mm,ours_tip_x_mm,till_tip_z_mm,ours_tip_z_mm,till_tension_N,ours_tension_N\n");
    for (h, o) in his.his.iter().zip(&his.ours) {
        let p = o.tip_position();
        csv.push_str(&format!("{},{},{},{},{},{},{}\n", h.t, h.tip[0], p[0], h.tip[2], p[2], h.tension, o.tensions[0]));
    }
    let csv_path = out.join("till.csv");
    crate::simulation_output::write(&csv_path, &csv)?;
    let png = out.join("till.png");
    plot(&png, &his, finer.as_ref())?;
    let mut line = format!(
        "dynamics (Till's tendon robot, 25 s): at his settings (200 nodes, 50 ms) the tip within {:.2} mm of his C++ at every step (RMS {:.2} mm), {:.0} ms ({:.0}x faster than real time)",
        his.worst,
        his.rms,
        his.seconds * 1e3,
        25.0 / his.seconds
    );
    if let Some(f) = &finer {
        line.push_str(&format!("; at 800 nodes and 12.5 ms within {:.2} mm of his at the same settings", f.worst));
    }
    Ok(TillReport {
        worst_mm: his.worst,
        fine_worst_mm: finer.as_ref().map(|f| f.worst),
        lines: vec![line],
        files: vec![csv_path, png],
    })
}

fn plot(path: &Path, his: &Comparison, fine: Option<&Comparison>) -> Result<(), AppError> {
    use crate::plot::{Marker, Panel, Series, Stroke, line_charts};
    let series = |c: &Comparison, who: &str| {
        vec![
            Series::new(format!("Till, {who}"), c.his.iter().map(|h| (h.t, h.tip[0])).collect())
                .styled(0)
                .with_stroke(Stroke::Dashed),
            Series::new(format!("this project, {who}"), c.ours.iter().map(|o| (o.t, o.tip_position()[0])).collect())
                .styled(1)
                .with_stroke(Stroke::Dashed)
                .with_marker(Marker::None),
        ]
    };
    let mut panels = vec![
        Panel::new("tip x at his settings (200 nodes, 50 ms)", "t [s]", "tip x [mm]", series(his, "200 nodes"))
            .note(format!("largest distance {:.2} mm", his.worst)),
    ];
    if let Some(fine) = fine {
        panels.push(
            Panel::new("tip x at 800 nodes, 12.5 ms", "t [s]", "tip x [mm]", series(fine, "800 nodes"))
                .note(format!("largest distance {:.2} mm", fine.worst)),
        );
    }
    let columns = panels.len();
    line_charts(path, &panels, columns, (750 * columns as u32, 550))
}
