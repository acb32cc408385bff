//! `ccrobot statics`: the shape of a robot under tendon tensions and a tip load.

use std::path::PathBuf;
use std::time::Instant;

use cc_robot::presets;
use cc_robot::statics::{Load, Shape, Statics, StaticsError, StaticsModel, StaticsOptions};
use clap::Args;
use serde_json::json;

use super::CliError;
use super::args::{exactly, numbers};

/// `statics`.
#[derive(Debug, Args)]
pub struct StaticsArgs {
    /// A TOML robot file with mechanics, or a built-in robot by name (default: peer, the
    /// benchmark robot of Rao et al. 2021, `cc-robot/robots/peer.toml`).
    #[arg(long, value_name = "FILE")]
    robot: Option<PathBuf>,
    /// Tendon tensions (N, at least 0): every tendon's in the order of `ccrobot tendons`
    /// (`2,0,0,0,1,0`), or some by label, the others 0 N (`l1.1=2,l2.2=1`).
    #[arg(long, allow_hyphen_values = true, value_name = "t1,t2,...|l1.1=t,...")]
    tensions: String,
    /// Force at the end of the backbone (N, base frame).
    #[arg(long, allow_hyphen_values = true, value_name = "fx,fy,fz")]
    tip_force: Option<String>,
    /// Moment at the end of the backbone (N mm, base frame).
    #[arg(long, allow_hyphen_values = true, value_name = "mx,my,mz")]
    tip_moment: Option<String>,
    /// The model: cc (constant curvature) or cosserat (Cosserat rod).
    #[arg(long, default_value = "cosserat", value_name = "cc|cosserat")]
    model: String,
    /// Print one JSON object on stdout instead of a table.
    #[arg(long)]
    json: bool,
    /// Also draw the backbone of both models (x-z and y-z projections) to this PNG.
    #[arg(long, value_name = "FILE.png")]
    plot: Option<PathBuf>,
}

impl From<StaticsError> for CliError {
    fn from(e: StaticsError) -> Self {
        Self::Input(e.to_string())
    }
}

fn vector(text: Option<&str>, what: &str) -> Result<[f64; 3], CliError> {
    match text {
        None => Ok([0.0; 3]),
        Some(t) => {
            let v = exactly(t, 3, what)?;
            Ok([v[0], v[1], v[2]])
        }
    }
}

/// `--tensions`: a flat list, or `label=value` pairs.
fn tensions(statics: &Statics, text: &str) -> Result<Vec<f64>, CliError> {
    if !text.contains('=') {
        return numbers(text, "--tensions");
    }
    let mut named = Vec::new();
    for item in text.split(',') {
        let (label, value) = item.split_once('=').ok_or_else(|| {
            CliError::Input(format!(
                "--tensions: {item:?} has no `=`: give every tension by label (l1.1=2,l2.2=1) or none (2,0,0,...)"
            ))
        })?;
        let label = label.trim();
        named.push((label, exactly(value, 1, &format!("--tensions {label}="))?[0]));
    }
    Ok(statics.tensions_by_label(&named)?)
}

/// `ccrobot statics`.
pub fn statics(a: &StaticsArgs) -> Result<i32, CliError> {
    let model = StaticsModel::parse(&a.model)
        .ok_or_else(|| CliError::Input(format!("--model must be cc or cosserat, got {:?}", a.model)))?;
    let chain = match &a.robot {
        Some(path) => super::args::robot(path)?,
        None => presets::peer_robot(),
    };
    let statics = Statics::new(&chain)?;
    let load = Load::tensions(tensions(&statics, &a.tensions)?)
        .with_tip_force(vector(a.tip_force.as_deref(), "--tip-force")?)
        .with_tip_moment(vector(a.tip_moment.as_deref(), "--tip-moment")?);
    load.check(statics.tendons())?;
    let options = StaticsOptions::default();
    let start = Instant::now();
    let outcome = statics.solve(&load, model, &options);
    let time_s = start.elapsed().as_secs_f64();
    let shape = match outcome {
        Ok(shape) => shape,
        Err(e @ StaticsError::NotConverged { iterations, residual, reached, .. }) => {
            if a.json {
                let mut out = json!({
                    "converged": false, "model": model.name(), "iterations": iterations,
                    "load_fraction_solved": reached, "time_s": time_s,
                });
                if residual.is_finite() {
                    out["residual"] = json!(residual);
                }
                println!("{out}");
            }
            eprintln!("ccrobot: {e}");
            return Ok(3);
        }
        Err(e) => return Err(e.into()),
    };
    if let Some(path) = &a.plot {
        let other = match model {
            StaticsModel::Cosserat => StaticsModel::ConstantCurvature,
            StaticsModel::ConstantCurvature => StaticsModel::Cosserat,
        };
        // the other model is drawn where it converges too (this one did)
        let mut shapes = vec![shape.clone()];
        match statics.solve(&load, other, &options) {
            Ok(s) => shapes.push(s),
            Err(e) => eprintln!("ccrobot: warning: the plot shows only the {} model: {e}", model.name()),
        }
        let label = crate::statics_plot::tension_label(&load.tensions, load.tip_force);
        crate::statics_plot::backbone_png(path, &[(label, shapes, None)])?;
    }
    print(a.json, &shape, time_s);
    Ok(0)
}

fn print(as_json: bool, shape: &Shape, time_s: f64) {
    let tip = shape.tip_position();
    let rotation = shape.tip.real.to_array();
    let disks = shape.disk_positions();
    if as_json {
        let mut out = json!({
            "converged": true, "model": shape.model.name(), "tip_position": tip, "tip_rotation": rotation,
            "disks": disks, "iterations": shape.iterations, "residual": shape.residual, "time_s": time_s,
        });
        if let Some(q) = &shape.configuration {
            out["configuration"] = json!(q);
        }
        if let (Some(f), Some(m)) = (shape.base_force, shape.base_moment) {
            out["base_force"] = json!(f);
            out["base_moment"] = json!(m);
        }
        println!("{out}");
        return;
    }
    println!(
        "model {}: converged in {} Newton iterations (residual {:.1e}, {:.3} ms)",
        shape.model.name(),
        shape.iterations,
        shape.residual,
        time_s * 1e3
    );
    println!("tip position [mm]      {:>12.6} {:>12.6} {:>12.6}", tip[0], tip[1], tip[2]);
    println!(
        "tip rotation [w x y z] {:>12.9} {:>12.9} {:>12.9} {:>12.9}",
        rotation[0], rotation[1], rotation[2], rotation[3]
    );
    if let (Some(f), Some(m)) = (shape.base_force, shape.base_moment) {
        println!("base force [N]         {:>12.6} {:>12.6} {:>12.6}", f[0], f[1], f[2]);
        println!("base moment [N mm]     {:>12.6} {:>12.6} {:>12.6}", m[0], m[1], m[2]);
    }
    println!("disks [mm]");
    for (i, d) in disks.iter().enumerate() {
        println!("  {i:>3} {:>12.6} {:>12.6} {:>12.6}", d[0], d[1], d[2]);
    }
}
