//! `ccrobot reproduce`: the paper's Table 1, Fig. 5 and Fig. 6 on its built-in robot.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Duration;

use cc_robot::{Chain, DEFAULT_TAYLOR_ORDER, DhModel, Kinematics, presets, reference};

use crate::plot::{HeatMap, Panel, Series, heat_maps};
use planners::trajectory::{PlanOptions, Trajectory, plan_task_space};
use planners::{AnyModel, IkOptions, IkTarget, ModelKind, Solver, solve};

use crate::AppError;

/// Where the DH model starts: it is 0/0 at the straight configuration, so (as the paper
/// must have) we start it at a tiny bend of 1e-3 rad in both sections.
pub const DH_START: [f64; 4] = [1e-3, 0.0, 1e-3, 0.0];

/// The paper's Table 1: (model, solver, reached position, iterations, seconds).
pub const PAPER_TABLE1: [(&str, &str, [f64; 3], usize, f64); 12] = [
    ("dh", "ga", [369.8147, 345.8322, 702.9025], 25, 3.43),
    ("dh", "sa", [369.8150, 345.8317, 702.9021], 5500, 62.15),
    ("dh", "numerical", [369.8143, 345.8315, 702.9017], 32, 1.15),
    ("dh", "pso", [369.8125, 345.8306, 702.9003], 225, 3.36),
    ("dh-taylor", "ga", [372.2827, 347.7579, 706.3873], 400, 4.50),
    ("dh-taylor", "sa", [369.8165, 345.8329, 702.9044], 7700, 52.30),
    ("dh-taylor", "numerical", [369.8146, 345.8319, 702.9018], 31, 0.41),
    ("dh-taylor", "pso", [369.8101, 345.8311, 702.8985], 380, 4.60),
    ("dq", "ga", [369.8161, 345.8352, 702.9070], 350, 2.39),
    ("dq", "sa", [369.8118, 345.8293, 702.8986], 3900, 28.50),
    ("dq", "numerical", [369.8146, 345.8319, 702.9018], 32, 0.45),
    ("dq", "pso", [366.5362, 345.7464, 701.7661], 85, 1.18),
];

/// Settings of the reproduction.
///
/// ```
/// let o = ccrobot::reproduce::ReproduceOptions::default();
/// assert_eq!(o.out, std::path::PathBuf::from("results"));
/// ```
#[derive(Debug, Clone)]
pub struct ReproduceOptions {
    /// Output folder.
    pub out: PathBuf,
    /// Timed repetitions of each gradient solve (the median is reported).
    pub repeats: usize,
    /// Timed repetitions of each metaheuristic solve.
    pub meta_repeats: usize,
    /// Seed of the metaheuristics.
    pub seed: u64,
    /// Shorten the long comparisons: Till's dynamics at his settings only (800 nodes and
    /// 12.5 ms: 2 s optimised, a minute unoptimised, as the tests build it), SoRoSim's tip
    /// releases over their first 0.25 s (the ten 10 s runs take about 3.5 s optimised).
    pub quick: bool,
}

impl Default for ReproduceOptions {
    fn default() -> Self {
        Self { out: PathBuf::from("results"), repeats: 51, meta_repeats: 5, seed: 1, quick: false }
    }
}

/// One row of our Table 1.
#[derive(Debug, Clone, PartialEq)]
pub struct Table1Row {
    /// `dh`, `dh-taylor`, `dq`.
    pub model: &'static str,
    /// `ga`, `sa`, `numerical`, `pso`, `qp`.
    pub solver: &'static str,
    /// Reached position as the model computes it (mm).
    pub position: [f64; 3],
    /// Distance from P2 of the configuration evaluated by the exact dual-quaternion model (mm).
    pub error_mm: f64,
    /// Iterations.
    pub iterations: usize,
    /// Median wall time (s).
    pub time_s: f64,
    /// Whether the solver met its tolerance.
    pub converged: bool,
}

/// What the reproduction produced.
#[derive(Debug, Clone)]
pub struct Report {
    /// Our Table 1.
    pub table: Vec<Table1Row>,
    /// The files written.
    pub files: Vec<PathBuf>,
    /// Largest tracking error of the Fig. 6 trajectory (mm).
    pub figure6_max_error: f64,
    /// Largest FK disagreement of the DQ model over the Fig. 5 grid (mm).
    pub figure5_max_dq_error: f64,
    /// Statics of the peer robot against the peer implementation (beyond the paper).
    pub statics: crate::statics_plot::PeerComparison,
    /// P2 behind a ball, planned without and with the scene (beyond the paper).
    pub obstacles: crate::obstacles_plot::BallScenario,
    /// SoRoSim's 500 equilibria of a steel rod under gravity and two wrenches (beyond the
    /// paper).
    pub sorosim: crate::sorosim::SorosimReport,
    /// The FTDCR v4 hardware calibrated on its training recording, judged on validation
    /// (beyond the paper).
    pub calibration: crate::calibration_plot::Hardware,
    /// Till's tendon robot in time against his solver (beyond the paper).
    pub till: crate::till::TillReport,
    /// SoRoSim's ten tip releases of the steel rod (beyond the paper).
    pub release: crate::sorosim_release::ReleaseReport,
}

fn write(path: &Path, text: &str) -> Result<(), AppError> {
    std::fs::write(path, text)
        .map_err(|e| AppError::Output { path: path.display().to_string(), message: e.to_string() })
}

fn median(mut v: Vec<Duration>) -> f64 {
    v.sort();
    v.get(v.len() / 2).map_or(0.0, Duration::as_secs_f64)
}

/// Runs everything and writes the nineteen files into `options.out` (the last, `robot.html`,
/// is the page of `ccrobot view` for the paper robot); `progress(done, total, what)`
/// is called as work proceeds.
///
/// ```no_run
/// let report = ccrobot::reproduce::run(&Default::default(), &mut |_, _, _| {}).unwrap();
/// assert_eq!(report.files.len(), 19);
/// ```
pub fn run(options: &ReproduceOptions, progress: &mut dyn FnMut(usize, usize, &str)) -> Result<Report, AppError> {
    std::fs::create_dir_all(&options.out)
        .map_err(|e| AppError::Output { path: options.out.display().to_string(), message: e.to_string() })?;
    let robot = presets::paper_robot();
    let total = 15 + 8;
    let table = table1(&robot, options, &mut |done, what| progress(done, total, what))?;
    let mut files = Vec::new();
    let csv = options.out.join("table1.csv");
    write(&csv, &table1_csv(&table))?;
    files.push(csv);
    let md = options.out.join("table1.md");
    write(&md, &table1_markdown(&table))?;
    files.push(md);
    progress(15, total, "figure 5");
    let (f5_csv, f5_png, figure5_max_dq_error) = figure5(&robot, &options.out)?;
    files.extend([f5_csv, f5_png]);
    progress(16, total, "figure 6");
    let (f6_csv, f6_png, figure6_max_error) = figure6(&robot, &options.out)?;
    files.extend([f6_csv, f6_png]);
    progress(17, total, "statics (peer robot)");
    let statics = crate::statics_plot::peer_comparison(&options.out)?;
    files.extend(statics.files.clone());
    progress(18, total, "obstacles");
    let obstacles = crate::obstacles_plot::ball_scenario(&options.out)?;
    files.extend(obstacles.files.clone());
    progress(19, total, "statics (SoRoSim steel rod)");
    let sorosim = crate::sorosim::reproduce(&options.out)?;
    files.extend(sorosim.files.clone());
    progress(20, total, "calibration (FTDCR v4 hardware)");
    let calibration = crate::calibration_plot::hardware(&options.out)?;
    files.extend(calibration.files.clone());
    progress(21, total, "dynamics (Till's tendon robot)");
    let till = crate::till::reproduce(&options.out, !options.quick)?;
    files.extend(till.files.clone());
    progress(22, total, "dynamics (SoRoSim tip releases)");
    let release = crate::sorosim_release::reproduce(&options.out, options.quick)?;
    files.extend(release.files.clone());
    let page = options.out.join("robot.html");
    write(&page, &crate::view::page(&robot, None, None)?)?;
    files.push(page);
    progress(23, total, "done");
    Ok(Report {
        table,
        files,
        figure6_max_error,
        figure5_max_dq_error,
        statics,
        obstacles,
        sorosim,
        calibration,
        till,
        release,
    })
}

fn table1(
    robot: &Chain,
    options: &ReproduceOptions,
    progress: &mut dyn FnMut(usize, &str),
) -> Result<Vec<Table1Row>, AppError> {
    let target = IkTarget::position(presets::PAPER_P2);
    let ik = IkOptions { seed: options.seed, ..IkOptions::default() };
    let mut rows = Vec::new();
    let solvers =
        [("ga", Solver::Ga), ("sa", Solver::Sa), ("numerical", Solver::Pinv), ("pso", Solver::Pso), ("qp", Solver::Qp)];
    for kind in ModelKind::ALL {
        let model = AnyModel::new(robot, kind, DEFAULT_TAYLOR_ORDER)?;
        let start: Option<&[f64]> = if kind == ModelKind::Dh { Some(&DH_START) } else { None };
        for (name, solver) in solvers {
            progress(rows.len(), &format!("table 1: {} {name}", kind.name()));
            let repeats = if solver.is_gradient_based() { options.repeats } else { options.meta_repeats }.max(1);
            let first = solve(&model, &target, start, solver, &ik)?;
            let mut times = vec![first.time];
            for _ in 1..repeats {
                times.push(solve(&model, &target, start, solver, &ik)?.time);
            }
            let exact = robot.position(&first.q)?;
            let error_mm = dq_core::vec3::distance(exact, presets::PAPER_P2);
            rows.push(Table1Row {
                model: kind.name(),
                solver: name,
                position: first.position,
                error_mm,
                iterations: first.iterations,
                time_s: median(times),
                converged: first.converged,
            });
        }
    }
    Ok(rows)
}

/// `table1.csv`.
fn table1_csv(rows: &[Table1Row]) -> String {
    let mut s = String::from("model,solver,x,y,z,error_mm,iterations,time_s\n");
    for r in rows {
        let _ = writeln!(
            s,
            "{},{},{:.10},{:.10},{:.10},{:e},{},{:e}",
            r.model, r.solver, r.position[0], r.position[1], r.position[2], r.error_mm, r.iterations, r.time_s
        );
    }
    s
}

fn machine() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines().find(|l| l.starts_with("model name")).map(|l| l.split(':').nth(1).unwrap_or("").trim().to_owned())
        })
        .unwrap_or_else(|| "unknown CPU".to_owned())
}

/// `table1.md`: ours beside the paper's.
fn table1_markdown(rows: &[Table1Row]) -> String {
    let mut s = String::from("# Table 1: P1 = (0, 0, 960) mm to P2 = (369.8146, 345.8315, 702.9017) mm\n\n");
    let _ = writeln!(
        s,
        "Ours: Rust (release), {} ({} cores), median wall time over repeated runs. Paper: MATLAB, Intel Xeon W-2245 @ 3.9 GHz.\n",
        machine(),
        std::thread::available_parallelism().map_or(1, usize::from)
    );
    s.push_str("`error` is the distance from P2 of the returned configuration evaluated by the exact dual-quaternion model, so the DH-Taylor truncation shows; `reached` is as the model itself computes it. The DH model starts at a 1e-3 rad bend (it is 0/0 at the straight start). Metaheuristics stop at 0.01 mm, the gradient solvers at 1e-9 mm.\n\n");
    s.push_str("| model | solver | reached (ours) [mm] | error [mm] | iterations | time [s] | paper: reached [mm] | paper: iterations | paper: time [s] | paper time / ours |\n");
    s.push_str("|---|---|---|---|---|---|---|---|---|---|\n");
    for r in rows {
        let paper = PAPER_TABLE1.iter().find(|p| p.0 == r.model && p.1 == r.solver);
        let (pp, pi, pt, ratio) = match paper {
            Some(p) => (
                format!("[{:.4}, {:.4}, {:.4}]", p.2[0], p.2[1], p.2[2]),
                p.3.to_string(),
                format!("{:.2}", p.4),
                format!("{:.0}", p.4 / r.time_s.max(1e-12)),
            ),
            None => ("(not in the paper)".into(), "-".into(), "-".into(), "-".into()),
        };
        let _ = writeln!(
            s,
            "| {} | {} | [{:.4}, {:.4}, {:.4}] | {:.2e} | {} | {:.2e} | {} | {} | {} | {} |",
            r.model,
            r.solver,
            r.position[0],
            r.position[1],
            r.position[2],
            r.error_mm,
            r.iterations,
            r.time_s,
            pp,
            pi,
            pt,
            ratio
        );
    }
    s
}

fn distance(a: [f64; 3], m: &cc_robot::reference::Matrix4<f64>) -> f64 {
    dq_core::vec3::distance(a, [m[(0, 3)], m[(1, 3)], m[(2, 3)]])
}

/// Fig. 5: FK disagreement of DQ, DH and DH-Taylor against the independent matrix model.
///
/// The paper's caption swaps the ranges; we sweep `phi1 in [0, pi/2]`, `delta1 in [-pi, pi]`
/// with `delta2 = 0.5` and `phi2 = 0` (the caption's straight distal section, where the
/// literal DH model is 0/0 everywhere) and `phi2 = 0.5`; and the error against
/// `phi = phi1 = phi2` from 1e-12 to pi/2 on a log axis.
fn figure5(robot: &Chain, out: &Path) -> Result<(PathBuf, PathBuf, f64), AppError> {
    let dh = DhModel::exact(robot);
    let taylor = DhModel::taylor(robot, DEFAULT_TAYLOR_ORDER)?;
    let phis: Vec<f64> = (0..=45).map(|i| i as f64 / 45.0 * std::f64::consts::FRAC_PI_2).collect();
    let deltas: Vec<f64> = (0..=60).map(|j| -std::f64::consts::PI + j as f64 / 60.0 * std::f64::consts::TAU).collect();
    let mut csv = String::from("phi1,delta1,phi2,delta2,err_dq_mm,err_dh_mm,err_dh_taylor_mm\n");
    let mut maps = [
        vec![vec![0.0; deltas.len()]; phis.len()],
        vec![vec![0.0; deltas.len()]; phis.len()],
        vec![vec![0.0; deltas.len()]; phis.len()],
    ];
    let mut max_dq: f64 = 0.0;
    for phi2 in [0.0, 0.5] {
        for (i, &phi1) in phis.iter().enumerate() {
            for (j, &delta1) in deltas.iter().enumerate() {
                let q = [phi1, delta1, phi2, 0.5];
                let r = reference::tip_matrix(robot, &q)?;
                let errs = [
                    distance(robot.position(&q)?, &r),
                    distance(dh.position(&q)?, &r),
                    distance(taylor.position(&q)?, &r),
                ];
                max_dq = max_dq.max(errs[0]);
                let _ = writeln!(csv, "{phi1},{delta1},{phi2},0.5,{:e},{:e},{:e}", errs[0], errs[1], errs[2]);
                if phi2 > 0.0 {
                    for k in 0..3 {
                        maps[k][i][j] = errs[k];
                    }
                }
            }
        }
    }
    // error against the bending angle, both sections bent alike
    let sweep: Vec<f64> =
        (0..=60).map(|k| 10f64.powf(-12.0 + k as f64 / 60.0 * (12.0 + std::f64::consts::FRAC_PI_2.log10()))).collect();
    let mut curves: Vec<Series> = Vec::new();
    let models: Vec<(String, AnyModel)> = vec![
        ("dual quaternion".into(), AnyModel::Dq(robot.clone())),
        ("DH".into(), AnyModel::Dh(dh.clone())),
        ("DH-Taylor order 2".into(), AnyModel::Dh(DhModel::taylor(robot, 2)?)),
        ("DH-Taylor order 4".into(), AnyModel::Dh(taylor.clone())),
        ("DH-Taylor order 8".into(), AnyModel::Dh(DhModel::taylor(robot, 8)?)),
    ];
    for (name, m) in &models {
        let mut points = Vec::new();
        for &phi in &sweep {
            let q = [phi, 0.7, phi, -0.4];
            let e = distance(m.position(&q)?, &reference::tip_matrix(robot, &q)?);
            points.push((phi, e));
        }
        let i = curves.len();
        curves.push(Series::new(name.clone(), points).styled(i));
    }
    for &phi in std::iter::once(&0.0).chain(&sweep) {
        let q = [phi, 0.7, phi, -0.4];
        let r = reference::tip_matrix(robot, &q)?;
        let errs =
            [distance(robot.position(&q)?, &r), distance(dh.position(&q)?, &r), distance(taylor.position(&q)?, &r)];
        let _ = writeln!(csv, "{phi},0.7,{phi},-0.4,{:e},{:e},{:e}", errs[0], errs[1], errs[2]);
    }
    let csv_path = out.join("figure5.csv");
    write(&csv_path, &csv)?;
    let titles = ["dual quaternion", "DH (literal ρ = L/φ)", "DH-Taylor (order 4)"];
    let heat: Vec<HeatMap> = maps
        .into_iter()
        .zip(titles)
        .map(|(values, t)| HeatMap {
            title: format!("{t} against the matrix model"),
            x_label: "φ1 [rad]  (φ2 = 0.5, δ2 = 0.5)".into(),
            y_label: "δ1 [rad]".into(),
            xs: phis.clone(),
            ys: deltas.clone(),
            values,
        })
        .collect();
    let panel = Panel::new(
        "tip position error against the matrix model, φ1 = φ2 = φ, δ = (0.7, -0.4)",
        "φ [rad] (log)",
        "|p - p_ref| [mm] (log)",
        curves,
    )
    .log_x()
    .log_y()
    .zero_floor(1e-16)
    .note("DH is NaN at φ = 0 (ρ = L/φ)");
    let png = out.join("figure5.png");
    heat_maps(&png, &heat, "mm", &[panel], (1500, 1000))?;
    Ok((csv_path, png, max_dq))
}

/// Fig. 6: the 50-point quintic task-space trajectory from P1 to P2.
fn figure6(robot: &Chain, out: &Path) -> Result<(PathBuf, PathBuf, f64), AppError> {
    let t: Trajectory = plan_task_space(robot, None, &IkTarget::position(presets::PAPER_P2), &PlanOptions::default())?;
    let csv = out.join("figure6.csv");
    write(&csv, &t.to_csv())?;
    let png = out.join("figure6.png");
    crate::trajectory_plot::trajectory_figure(&t, robot, &png, "P1 -> P2")?;
    Ok((csv, png, t.max_error()))
}
