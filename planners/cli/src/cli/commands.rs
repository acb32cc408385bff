//! The commands.

use std::path::PathBuf;

use cc_robot::Kinematics;
use clap::Args;
use dq_core::Quaternion;
use serde_json::{Value, json};

use super::CliError;
use super::args::{Common, exactly, numbers};
use planners::trajectory::{PlanOptions, plan_task_space};
use planners::{IkOptions, IkTarget, Solver, solve};

/// `fk` and `jacobian`.
#[derive(Debug, Args)]
pub struct FkArgs {
    #[command(flatten)]
    common: Common,
    /// The configuration, comma-separated (phi1,delta1,phi2,delta2,... in rad; mm for lengths).
    #[arg(long, allow_hyphen_values = true, value_name = "v1,v2,...")]
    q: String,
}

fn configuration<K: Kinematics>(model: &K, text: &str) -> Result<Vec<f64>, CliError> {
    exactly(text, model.dof(), "--q")
}

/// `ccrobot fk`.
pub fn fk(a: &FkArgs) -> Result<i32, CliError> {
    let model = a.common.model()?;
    let q = configuration(&model, &a.q)?;
    let x = model.pose(&q)?;
    if !x.is_finite() {
        return Err(CliError::Input(format!(
            "the {} model is undefined at this configuration (it computes NaN; the literal DH model divides 0 by 0 at phi = 0)",
            model.model_name()
        )));
    }
    let p = x.translation();
    let m = x.to_matrix4();
    let rows: Vec<Vec<f64>> = (0..4).map(|i| (0..4).map(|j| m[(i, j)]).collect()).collect();
    if a.common.json {
        println!(
            "{}",
            json!({"position": p, "rotation": x.real.to_array(), "dual_quaternion": x.to_array(), "matrix": rows})
        );
    } else {
        println!("model {}, q = {:?}", model.model_name(), q);
        println!("position [mm]      {:>14.6} {:>14.6} {:>14.6}", p[0], p[1], p[2]);
        let r = x.real;
        println!("rotation [w x y z] {:>14.9} {:>14.9} {:>14.9} {:>14.9}", r.w, r.x, r.y, r.z);
        println!("matrix");
        for row in rows {
            println!("  {:>12.6} {:>12.6} {:>12.6} {:>14.6}", row[0], row[1], row[2], row[3]);
        }
    }
    Ok(0)
}

/// `ccrobot jacobian`.
pub fn jacobian(a: &FkArgs) -> Result<i32, CliError> {
    let model = a.common.model()?;
    let q = configuration(&model, &a.q)?;
    let j = model.geometric_jacobian(&q)?;
    if j.iter().any(|v| !v.is_finite()) {
        return Err(CliError::Input(format!(
            "the Jacobian of the {} model is not finite at this configuration",
            model.model_name()
        )));
    }
    let rows: Vec<Vec<f64>> = (0..6).map(|i| (0..q.len()).map(|k| j[(i, k)]).collect()).collect();
    if a.common.json {
        println!("{}", json!({"jacobian": rows}));
    } else {
        let labels = model.space().labels().to_vec();
        println!("geometric Jacobian [J_v (mm/rad); J_w (rad/rad)], model {}", model.model_name());
        println!("    {}", labels.iter().map(|l| format!("{l:>13}")).collect::<String>());
        for (name, row) in ["vx", "vy", "vz", "wx", "wy", "wz"].iter().zip(&rows) {
            println!("{name:>3} {}", row.iter().map(|v| format!("{v:>13.6}")).collect::<String>());
        }
    }
    Ok(0)
}

/// `tendons`.
#[derive(Debug, Args)]
pub struct TendonArgs {
    #[command(flatten)]
    common: Common,
    /// A configuration: prints every tendon's shortening (mm, positive = shorter).
    #[arg(long, allow_hyphen_values = true, value_name = "v1,v2,...", conflicts_with = "shortening")]
    q: Option<String>,
    /// Tendon shortenings (mm), sections separated by ';': prints the configuration.
    #[arg(long, allow_hyphen_values = true, value_name = "a,b,c,d;e,f,g,h")]
    shortening: Option<String>,
}

/// `ccrobot tendons`.
pub fn tendons(a: &TendonArgs) -> Result<i32, CliError> {
    let chain = a.common.chain()?;
    match (&a.q, &a.shortening) {
        (Some(q), None) => {
            let q = exactly(q, chain.dof(), "--q")?;
            let dl = chain.tendon_shortening(&q)?;
            let radius: Vec<f64> = chain.sections().map(|s| s.tendons.radius).collect();
            // sparse by rows: a tendon depends only on the sections it passes, so the output
            // grows linearly with the sections (a dense matrix would grow quadratically)
            let rows = chain.space().tendon_jacobian_rows(&q)?;
            if rows.iter().flatten().any(|(_, v)| !v.is_finite()) {
                return Err(CliError::Input("the tendon Jacobian is not finite at this configuration".into()));
            }
            let tendons = chain.space().tendon_rows();
            if tendons.is_empty() && !a.common.json {
                let why = if chain.sections().next().is_none() {
                    "it has no sections"
                } else {
                    "its sections are plain rods (tendons = 0)"
                };
                println!("the robot has no tendons: {why}");
                return Ok(0);
            }
            if a.common.json {
                let jacobian: Vec<Value> = rows
                    .iter()
                    .zip(tendons)
                    .map(|(row, t)| {
                        let (columns, values): (Vec<usize>, Vec<f64>) = row.iter().copied().unzip();
                        json!({"tendon": t.label(), "columns": columns, "values": values})
                    })
                    .collect();
                println!("{}", json!({"shortening": dl, "tendon_radius": radius, "jacobian": jacobian}));
            } else {
                for (i, (d, r)) in dl.iter().zip(&radius).enumerate() {
                    let values: Vec<String> = d.iter().map(|v| format!("{v:.6}")).collect();
                    println!("section {} (R = {r} mm): shortening [mm] {}", i + 1, values.join(", "));
                }
                let labels = chain.space().labels();
                println!("tendon Jacobian d l / d q, one row per tendon (the coordinates of the sections it passes)");
                for (row, tendon) in rows.iter().zip(tendons) {
                    let entries: Vec<String> = row.iter().map(|&(c, v)| format!("{}={v:.6}", labels[c])).collect();
                    println!("{:>6}  {}", tendon.label(), entries.join("  "));
                }
            }
        }
        (None, Some(text)) => {
            let groups: Result<Vec<Vec<f64>>, CliError> = text.split(';').map(|g| numbers(g, "--shortening")).collect();
            let sol = chain.configuration_from_tendons(&groups?)?;
            let labels = chain.space().labels().to_vec();
            if a.common.json {
                let undetermined: Vec<&String> = sol.undetermined.iter().map(|&i| &labels[i]).collect();
                println!("{}", json!({"q": sol.q, "residual": sol.residual, "undetermined": undetermined}));
            } else {
                for (i, (l, v)) in labels.iter().zip(&sol.q).enumerate() {
                    let note =
                        if sol.undetermined.contains(&i) { "  (not set by the tendons: straight value)" } else { "" };
                    println!("{l:>8} = {v:.9}{note}");
                }
                println!("residual = {:.3e} mm", sol.residual);
            }
        }
        _ => return Err(CliError::Input("tendons needs --q=... or --shortening=\"a,b,c,d;e,f,g,h\"".into())),
    }
    Ok(0)
}

/// A target: a position, optionally with an orientation or a pointing direction, or a pose.
#[derive(Debug, Args)]
pub struct TargetArgs {
    /// Target tip position x,y,z (mm).
    #[arg(long, allow_hyphen_values = true, value_name = "x,y,z", required_unless_present = "target_pose")]
    target: Option<String>,
    /// Target orientation as a unit quaternion w,x,y,z (a plan then follows a screw path).
    #[arg(long, allow_hyphen_values = true, value_name = "w,x,y,z", conflicts_with = "direction")]
    orientation: Option<String>,
    /// Target pose: position (mm) and unit quaternion, x,y,z,w,qx,qy,qz.
    #[arg(long, allow_hyphen_values = true, value_name = "x,y,z,w,qx,qy,qz", conflicts_with_all = ["target", "orientation", "direction"])]
    target_pose: Option<String>,
    /// Pointing direction dx,dy,dz of the tool's z axis (normalised; the rotation about it is free).
    #[arg(long, allow_hyphen_values = true, value_name = "dx,dy,dz")]
    direction: Option<String>,
    /// Weight of the orientation or direction error (mm per rad).
    #[arg(long, allow_hyphen_values = true, default_value_t = 100.0)]
    orientation_weight: f64,
}

/// `ik`.
#[derive(Debug, Args)]
pub struct IkArgs {
    #[command(flatten)]
    common: Common,
    #[command(flatten)]
    goal: TargetArgs,
    /// Solver: pinv, dls, qp, ga, sa or pso.
    #[arg(long, default_value = "qp")]
    solver: String,
    /// Start configuration (default: straight).
    #[arg(long, allow_hyphen_values = true, value_name = "v1,v2,...")]
    q0: Option<String>,
    /// Position tolerance (mm); default 1e-9 (gradient solvers) or 1e-2 (metaheuristics).
    #[arg(long, allow_hyphen_values = true)]
    tol: Option<f64>,
    /// Iteration limit.
    #[arg(long)]
    max_iter: Option<usize>,
    /// Seed of the metaheuristics.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// A scene file (TOML): the backbone keeps its margin from the obstacles (qp only).
    #[arg(long, value_name = "FILE")]
    scene: Option<PathBuf>,
}

/// The target of `goal` (bad input exits 2).
pub fn target(goal: &TargetArgs) -> Result<IkTarget, CliError> {
    let mut t = match (&goal.target, &goal.target_pose) {
        (_, Some(pose)) => {
            let v = exactly(pose, 7, "--target-pose")?;
            let mut t = IkTarget::position([v[0], v[1], v[2]]);
            t.orientation = Some(Quaternion::new(v[3], v[4], v[5], v[6]));
            t
        }
        (Some(p), None) => {
            let p = exactly(p, 3, "--target")?;
            IkTarget::position([p[0], p[1], p[2]])
        }
        (None, None) => {
            return Err(CliError::Input("a target is needed: --target=x,y,z or --target-pose=x,y,z,w,qx,qy,qz".into()));
        }
    };
    if let Some(o) = &goal.orientation {
        let r = exactly(o, 4, "--orientation")?;
        t.orientation = Some(Quaternion::new(r[0], r[1], r[2], r[3]));
    }
    if let Some(d) = &goal.direction {
        let d = exactly(d, 3, "--direction")?;
        t = IkTarget::pointing(t.position, [d[0], d[1], d[2]])?;
    }
    t.orientation_weight = goal.orientation_weight;
    t.validate()?;
    Ok(t)
}

fn solver(name: &str) -> Result<Solver, CliError> {
    Solver::parse(name)
        .ok_or_else(|| CliError::Input(format!("--solver must be pinv, dls, qp, ga, sa or pso, got {name:?}")))
}

/// A solve's start where the model is defined: the exact DH model is 0/0 at a straight
/// section, so a start there is refused with that cause (not a NaN further on).
fn defined_start(model: &planners::AnyModel, q0: Option<&[f64]>) -> Result<(), CliError> {
    let q = q0.map_or_else(|| model.straight_configuration(), <[f64]>::to_vec);
    let finite = model.pose(&q).is_ok_and(|x| x.to_array().iter().all(|v| v.is_finite()));
    if finite {
        return Ok(());
    }
    let start = if q0.is_some() { "--q0" } else { "the straight start" };
    Err(CliError::Input(format!(
        "--model {} is undefined at {start} {q:?}: the paper's DH table has rho = L / phi, 0/0 at phi = 0; start \
         bent with --q0, or use --model dq (exact everywhere) or dh-taylor",
        model.model_name()
    )))
}

/// `ccrobot ik`.
pub fn ik(a: &IkArgs) -> Result<i32, CliError> {
    let model = a.common.model()?;
    let t = target(&a.goal)?;
    let s = solver(&a.solver)?;
    let q0 = a.q0.as_ref().map(|q| exactly(q, model.dof(), "--q0")).transpose()?;
    defined_start(&model, q0.as_deref())?;
    let scene = a.scene.as_deref().map(super::obstacles::scene).transpose()?;
    let options = IkOptions {
        tolerance: a.tol,
        max_iterations: a.max_iter,
        seed: a.seed,
        scene: scene.clone(),
        ..IkOptions::default()
    };
    let r = solve(&model, &t, q0.as_deref(), s, &options)?;
    if a.common.json {
        let mut out = json!({
            "q": r.q, "position": r.position, "error": r.position_error,
            "orientation_error": r.orientation_error, "iterations": r.iterations,
            "converged": r.converged, "stop": r.stop.name(), "within_limits": r.within_limits(),
            "solver": s.name(), "model": model.model_name(), "time_s": r.time.as_secs_f64(),
        });
        if let Some(v) = &r.violation {
            out["violation"] = json!(v.to_string());
        }
        if let (Some(scene), Some(n)) = (&scene, &r.nearest) {
            out["nearest"] = super::obstacles::pair_json(scene, n);
        }
        println!("{out}");
    } else {
        let labels = model.space().labels().to_vec();
        println!(
            "solver {}, model {}: {} after {} iterations in {:.3e} s",
            s.name(),
            model.model_name(),
            if r.converged {
                "converged".to_owned()
            } else {
                format!("NOT converged ({})", r.stop.name().replace('_', " "))
            },
            r.iterations,
            r.time.as_secs_f64()
        );
        for (l, v) in labels.iter().zip(&r.q) {
            println!("{l:>8} = {v:.9}");
        }
        println!(
            "position [mm] = [{:.6}, {:.6}, {:.6}], error {:.3e} mm",
            r.position[0], r.position[1], r.position[2], r.position_error
        );
        if t.orientation.is_some() || t.direction.is_some() {
            println!("orientation error {:.3e} rad", r.orientation_error);
        }
        if let Some(v) = &r.violation {
            println!("outside the limits: {v}");
        }
        if let (Some(scene), Some(n)) = (&scene, &r.nearest) {
            println!("nearest: {}", super::obstacles::pair_line(scene, n));
        }
    }
    Ok(if r.converged { 0 } else { 3 })
}

/// `plan`.
#[derive(Debug, Args)]
pub struct PlanArgs {
    #[command(flatten)]
    common: Common,
    #[command(flatten)]
    goal: TargetArgs,
    /// Number of trajectory points.
    #[arg(long, default_value_t = 50)]
    steps: usize,
    /// Duration of the motion (s).
    #[arg(long, allow_hyphen_values = true, default_value_t = 1.0)]
    duration: f64,
    /// Start configuration (default: straight).
    #[arg(long, allow_hyphen_values = true, value_name = "v1,v2,...")]
    q0: Option<String>,
    /// How far the tip may be from the path at a point (mm); the integration refines until it is.
    #[arg(long, allow_hyphen_values = true, default_value_t = PlanOptions::default().tolerance)]
    tolerance: f64,
    /// Output folder for trajectory.csv and trajectory.png.
    #[arg(long, default_value = "results")]
    out: PathBuf,
    /// A scene file (TOML): every point keeps its margin from the obstacles (checked at ten
    /// times its sample density; a blocked straight path detours along the controller's).
    #[arg(long, value_name = "FILE")]
    scene: Option<PathBuf>,
}

/// `ccrobot plan`.
pub fn plan(a: &PlanArgs) -> Result<i32, CliError> {
    let chain = a.common.chain()?;
    let model = a.common.model_of(&chain)?;
    let t = target(&a.goal)?;
    let q0 = a.q0.as_ref().map(|q| exactly(q, model.dof(), "--q0")).transpose()?;
    defined_start(&model, q0.as_deref())?;
    let scene = a.scene.as_deref().map(super::obstacles::scene).transpose()?;
    let options = PlanOptions {
        steps: a.steps,
        duration: a.duration,
        tolerance: a.tolerance,
        scene: scene.clone(),
        ..PlanOptions::default()
    };
    let traj = plan_task_space(&model, q0.as_deref(), &t, &options)?;
    std::fs::create_dir_all(&a.out).map_err(|e| CliError::Input(format!("cannot create {}: {e}", a.out.display())))?;
    let csv = a.out.join("trajectory.csv");
    std::fs::write(&csv, traj.to_csv()).map_err(|e| CliError::Input(format!("cannot write {}: {e}", csv.display())))?;
    let png = a.out.join("trajectory.png");
    crate::trajectory_plot::trajectory_figure(&traj, &chain, &png, "to target")?;
    let last = traj.points.last().map(|p| p.reached).unwrap_or_default();
    if a.common.json {
        let column = |f: fn(&planners::trajectory::TrajectoryPoint) -> &Vec<f64>| -> Vec<&Vec<f64>> {
            traj.points.iter().map(f).collect()
        };
        let mut out = json!({"points": traj.points.len(), "converged": traj.converged, "max_error_mm": traj.max_error(),
                   "final_position": last, "csv": csv, "png": png,
                   "labels": traj.labels, "tendon_labels": traj.tendon_labels,
                   "t": traj.points.iter().map(|p| p.t).collect::<Vec<_>>(),
                   "q": column(|p| &p.q), "qd": column(|p| &p.qd), "qdd": column(|p| &p.qdd),
                   "tendons": column(|p| &p.tendons), "tendons_d": column(|p| &p.tendons_d),
                   "tendons_dd": column(|p| &p.tendons_dd),
                   "position": traj.points.iter().map(|p| p.reached).collect::<Vec<_>>()});
        if let Some(f) = &traj.failure {
            out["failure"] = json!({"point": f.point, "t": f.t, "reason": f.reason});
        }
        if let (Some(scene), Some(model)) = (&scene, cc_robot::Kinematics::as_chain(&model)) {
            let nearest = traj
                .points
                .iter()
                .map(|p| scene.nearest(model, &p.q))
                .collect::<Result<Vec<_>, _>>()?
                .into_iter()
                .reduce(|a, b| if b.distance < a.distance { b } else { a });
            if let Some(n) = nearest {
                out["nearest"] = super::obstacles::pair_json(scene, &n);
            }
        }
        println!("{out}");
    } else {
        println!(
            "{} points, {}, max tracking error {:.3e} mm, final position [{:.6}, {:.6}, {:.6}] mm",
            traj.points.len(),
            if traj.converged { "on the path at every point" } else { "STOPPED before the end" },
            traj.max_error(),
            last[0],
            last[1],
            last[2]
        );
        println!("wrote {}\nwrote {}", csv.display(), png.display());
    }
    if let Some(f) = &traj.failure {
        eprintln!("ccrobot: the plan stops at {f}");
    }
    Ok(if traj.converged { 0 } else { 3 })
}

/// `reproduce`.
#[derive(Debug, Args)]
pub struct ReproduceArgs {
    /// Output folder.
    #[arg(long, default_value = "results")]
    out: PathBuf,
    /// Timed repetitions of each gradient solve (median reported).
    #[arg(long, default_value_t = 51)]
    repeats: usize,
    /// Seed of the metaheuristics.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Shorten the long comparisons: Till's dynamics at his settings only (not at 800
    /// nodes), SoRoSim's tip releases over their first 0.25 s (not 10 s).
    #[arg(long)]
    quick: bool,
}

/// `ccrobot reproduce`.
pub fn reproduce(a: &ReproduceArgs) -> Result<i32, CliError> {
    use indicatif::{ProgressBar, ProgressStyle};
    let options = crate::reproduce::ReproduceOptions {
        out: a.out.clone(),
        repeats: a.repeats.max(1),
        seed: a.seed,
        quick: a.quick,
        ..Default::default()
    };
    // indicatif draws only when stderr is a terminal
    let bar = ProgressBar::new(22);
    bar.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} {msg}").unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let report = crate::reproduce::run(&options, &mut |done, _, what| {
        bar.set_position(done as u64);
        bar.set_message(what.to_owned());
    })?;
    bar.finish_and_clear();
    println!("Table 1 (P1 -> P2 on the paper's robot; error by the exact DQ model; median time):");
    println!(
        "{:10} {:10} {:>38} {:>11} {:>6} {:>11}",
        "model", "solver", "reached [mm]", "error [mm]", "iter", "time [s]"
    );
    for r in &report.table {
        println!(
            "{:10} {:10} [{:>11.4}, {:>11.4}, {:>11.4}] {:>11.2e} {:>6} {:>11.2e}",
            r.model, r.solver, r.position[0], r.position[1], r.position[2], r.error_mm, r.iterations, r.time_s
        );
    }
    println!("Fig. 5: largest DQ disagreement with the matrix model {:.2e} mm", report.figure5_max_dq_error);
    println!("Fig. 6: 50 points, largest tracking error {:.2e} mm", report.figure6_max_error);
    println!(
        "statics (peer robot): Cosserat tip within {:.4} mm of the peer's; under tendon loads alone, cc within {:.4} mm of Cosserat",
        report.statics.max_peer_error_mm, report.statics.max_cc_gap_mm
    );
    println!(
        "obstacles: P1 -> P2 past a ball, smallest clearance {:.1} mm without the scene (inside the ball), {:.2} mm with it (margin {} mm)",
        report.obstacles.without_scene_mm,
        report.obstacles.with_scene_mm,
        crate::obstacles_plot::MARGIN
    );
    let sorosim = &report.sorosim;
    println!(
        "statics (SoRoSim steel rod, gravity and two wrenches): {} equilibria, 14 stations each: largest error {:.3} mm, median {:.3} mm ({} equilibria with a station beyond 0.5 mm), {:.3} ms per equilibrium",
        sorosim.equilibria,
        sorosim.max_error_mm,
        sorosim.median_error_mm,
        sorosim.over_half_mm,
        sorosim.median_time_s * 1e3
    );
    for (r, t) in report.calibration.reports.iter().zip(&report.calibration.times_s) {
        if let Some((before, after)) = &r.validate {
            println!(
                "calibration (FTDCR v4 hardware, {}): validation RMSE {:.2} mm (before {:.2}), training {:.2} mm, {} parameters, {:.2} s",
                r.model.name(),
                after.rmse,
                before.rmse,
                r.train.rmse,
                r.parameters.len(),
                t
            );
        }
    }
    for line in report.till.lines.iter().chain(&report.release.lines) {
        println!("{line}");
    }
    for f in &report.files {
        println!("wrote {}", f.display());
    }
    Ok(0)
}
