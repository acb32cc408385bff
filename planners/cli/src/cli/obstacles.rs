//! `ccrobot clearance` and `ccrobot control`: the backbone among a scene's obstacles.

use std::path::{Path, PathBuf};

use cc_robot::{Kinematics, PairDistance, Scene};
use clap::Args;
use planners::{ControlOptions, Controller};
use serde_json::{Value, json};

use super::CliError;
use super::args::{Common, exactly};
use super::commands::{TargetArgs, target};

/// The scene of `--scene FILE` (bad files exit 2 with `FILE:LINE: ...`).
pub fn scene(path: &Path) -> Result<Scene, CliError> {
    Scene::from_file(path).map_err(|e| CliError::Input(e.to_string()))
}

/// A pair as JSON: `min_clearance` (mm), `obstacle`, its `kind`, and the point's `section`,
/// `s` and `point` (`backbone`, `tool` or `crossing`).
pub fn pair_json(scene: &Scene, n: &PairDistance<f64>) -> Value {
    let (section, s) = n.point.section_and_s();
    json!({"min_clearance": n.distance, "obstacle": n.obstacle, "kind": scene.obstacles()[n.obstacle].kind(),
           "section": section, "s": s, "point": n.point.name(), "margin": scene.margin(),
           "keeps_margin": n.distance >= scene.margin()})
}

/// One line naming a pair.
pub fn pair_line(scene: &Scene, n: &PairDistance<f64>) -> String {
    let (section, s) = n.point.section_and_s();
    format!(
        "{:.3} mm from obstacle {} ({}) at section {section}, s = {s:.3} ({}), margin {} mm",
        n.distance,
        n.obstacle,
        scene.obstacles()[n.obstacle].kind(),
        n.point.name(),
        scene.margin()
    )
}

/// `clearance`.
#[derive(Debug, Args)]
pub struct ClearanceArgs {
    #[command(flatten)]
    common: Common,
    /// The configuration, comma-separated (rad; mm for lengths and prismatic joints).
    #[arg(long, allow_hyphen_values = true, value_name = "v1,v2,...")]
    q: String,
    /// The scene file (TOML: margin, points_per_section, [[obstacles]]).
    #[arg(long, value_name = "FILE")]
    scene: PathBuf,
}

/// `ccrobot clearance`: exit 0 when every sample point keeps the margin, 3 otherwise.
pub fn clearance(a: &ClearanceArgs) -> Result<i32, CliError> {
    let chain = a.common.chain()?;
    let scene = scene(&a.scene)?;
    let q = exactly(&a.q, chain.dof(), "--q")?;
    chain.space().check_configuration(&q)?;
    let c = scene.clearance(&chain, &q)?;
    let per = c.per_obstacle(scene.obstacles().len());
    let points = scene.sample_count(&chain);
    if a.common.json {
        let mut out = pair_json(&scene, &c.nearest);
        out["points_per_section"] = json!(points);
        out["sampling_error_bound_mm"] = json!(scene.sampling_error(&chain, points));
        out["per_obstacle"] = json!(
            per.iter()
                .enumerate()
                .map(|(k, d)| json!({"obstacle": k, "kind": scene.obstacles()[k].kind(), "min_clearance": d}))
                .collect::<Vec<_>>()
        );
        println!("{out}");
    } else {
        println!("nearest: {}", pair_line(&scene, &c.nearest));
        for (k, d) in per.iter().enumerate() {
            println!("obstacle {k} ({}): {d:.3} mm", scene.obstacles()[k].kind());
        }
        println!(
            "{points} sample points per section (sampled clearance within {:.3} mm of the true one)",
            scene.sampling_error(&chain, points)
        );
    }
    Ok(if c.keeps_margin(&scene) { 0 } else { 3 })
}

/// `control`.
#[derive(Debug, Args)]
pub struct ControlArgs {
    #[command(flatten)]
    common: Common,
    #[command(flatten)]
    goal: TargetArgs,
    /// The scene file (TOML), if any.
    #[arg(long, value_name = "FILE")]
    scene: Option<PathBuf>,
    /// Start configuration (default: straight).
    #[arg(long, allow_hyphen_values = true, value_name = "v1,v2,...")]
    q0: Option<String>,
    /// The most control periods.
    #[arg(long, default_value_t = 500)]
    steps: usize,
    /// The control period (s).
    #[arg(long, allow_hyphen_values = true, default_value_t = ControlOptions::default().dt)]
    dt: f64,
    /// The feedback gain (1/s).
    #[arg(long, allow_hyphen_values = true, default_value_t = ControlOptions::default().gain)]
    gain: f64,
}

/// `ccrobot control`: exit 0 when the target is reached, 3 otherwise.
pub fn control(a: &ControlArgs) -> Result<i32, CliError> {
    let chain = a.common.chain()?;
    let t = target(&a.goal)?;
    let scene = a.scene.as_deref().map(scene).transpose()?;
    let q0 = match &a.q0 {
        Some(q) => exactly(q, chain.dof(), "--q0")?,
        None => chain.space().straight(),
    };
    if !(1..=1_000_000).contains(&a.steps) {
        return Err(CliError::Input(format!("--steps must be 1 to 1000000, got {}", a.steps)));
    }
    let options = ControlOptions { dt: a.dt, gain: a.gain, scene: scene.clone(), ..ControlOptions::default() };
    let run = Controller::new(&chain, t, &options)?.run(&q0, a.steps)?;
    let last = run.states.last().map(|s| s.position).unwrap_or_default();
    if a.common.json {
        let steps: Vec<Value> = run
            .states
            .iter()
            .map(|s| {
                let mut v = json!({"q": s.q, "position": s.position});
                if let Some(c) = s.min_clearance {
                    v["min_clearance"] = json!(c);
                }
                v
            })
            .collect();
        let mut out = json!({"steps": steps, "stop": run.stop.name(), "dt": a.dt, "final_position": last});
        if let (Some(scene), Some(n)) = (&scene, &run.nearest) {
            out["nearest"] = pair_json(scene, n);
        }
        println!("{out}");
    } else {
        println!(
            "{} after {} periods of {} s: tip at [{:.6}, {:.6}, {:.6}] mm",
            run.stop.name().replace('_', " "),
            run.states.len() - 1,
            a.dt,
            last[0],
            last[1],
            last[2]
        );
        if let (Some(scene), Some(n)) = (&scene, &run.nearest) {
            println!("nearest: {}", pair_line(scene, n));
        }
    }
    Ok(if run.stop == planners::StopReason::Converged { 0 } else { 3 })
}
