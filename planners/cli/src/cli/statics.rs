//! `ccrobot statics`: the shape of a robot under tendon tensions or displacements, gravity
//! and point wrenches.

use std::path::PathBuf;
use std::time::Instant;

use cc_robot::presets;
use cc_robot::statics::{Load, LoadFrame, PointLoad, Shape, Statics, StaticsError, StaticsModel, StaticsOptions};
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
    /// (`2,0,0,0,1,0`), or some by label, the others 0 N (`l1.1=2,l2.2=1`). Not given: every
    /// tendon not driven by `--displacements` carries 0 N (a robot without tendons needs none).
    #[arg(long, allow_hyphen_values = true, value_name = "t1,t2,...|l1.1=t,...")]
    tensions: Option<String>,
    /// Tendons driven by displacement (mm, pull positive), by label (`l1.1=5,l1.3=-2`): the
    /// solver finds their tensions (each at least 0; a tendon that would have to push goes
    /// slack). Cosserat model only.
    #[arg(long, allow_hyphen_values = true, value_name = "l1.1=d,...")]
    displacements: Option<String>,
    /// Gravity (m/s^2, base frame), e.g. `0,0,-9.81`; every section needs a `density` (kg/m^3).
    #[arg(long, allow_hyphen_values = true, value_name = "gx,gy,gz")]
    gravity: Option<String>,
    /// A force (N/mm) and moment (N mm/mm) per length over the whole backbone, base frame
    /// (wind, a fluid's drag, a magnetic field's torque).
    #[arg(long, allow_hyphen_values = true, value_name = "fx,fy,fz,mx,my,mz")]
    distributed: Option<String>,
    /// A point wrench fixed in the base frame: arc length s (mm from the base), force (N),
    /// moment (N mm). Repeatable.
    #[arg(long = "load", allow_hyphen_values = true, value_name = "s,fx,fy,fz,mx,my,mz")]
    loads: Vec<String>,
    /// A point wrench following the backbone (in its frame at s): s (mm), force (N), moment
    /// (N mm). Repeatable.
    #[arg(long = "body-load", allow_hyphen_values = true, value_name = "s,fx,fy,fz,mx,my,mz")]
    body_loads: Vec<String>,
    /// Report the backbone's position and rotation at these arc lengths (mm from the base).
    #[arg(long, allow_hyphen_values = true, value_name = "s1,s2,...")]
    stations: Option<String>,
    /// RK4 steps between consecutive disks (Cosserat).
    #[arg(long, default_value_t = 2, value_name = "N")]
    steps_per_disk: usize,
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

/// `label=value` pairs (`l1.1=2,l2.2=1`) of `flag`.
fn by_label<'a>(text: &'a str, flag: &str) -> Result<Vec<(&'a str, f64)>, CliError> {
    let mut named = Vec::new();
    for item in text.split(',') {
        let (label, value) = item.split_once('=').ok_or_else(|| {
            CliError::Input(format!("{flag}: {item:?} has no `=`: give each value by tendon label (l1.1=2,l2.2=1)"))
        })?;
        let label = label.trim();
        named.push((label, exactly(value, 1, &format!("{flag} {label}="))?[0]));
    }
    Ok(named)
}

/// `--tensions`: a flat list, or `label=value` pairs.
fn tensions(statics: &Statics, text: &str) -> Result<Vec<f64>, CliError> {
    if !text.contains('=') {
        return numbers(text, "--tensions");
    }
    Ok(statics.tensions_by_label(&by_label(text, "--tensions")?)?)
}

/// `--load` or `--body-load`: `s,fx,fy,fz,mx,my,mz`.
fn point_load(text: &str, frame: LoadFrame, flag: &str) -> Result<PointLoad, CliError> {
    let v = exactly(text, 7, flag)?;
    Ok(PointLoad::new(v[0], [v[1], v[2], v[3]], [v[4], v[5], v[6]]).in_frame(frame))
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
    let given = match &a.tensions {
        Some(text) => tensions(&statics, text)?,
        None => vec![0.0; statics.tendons()],
    };
    let mut load = Load::tensions(given)
        .with_tip_force(vector(a.tip_force.as_deref(), "--tip-force")?)
        .with_tip_moment(vector(a.tip_moment.as_deref(), "--tip-moment")?)
        .with_gravity(vector(a.gravity.as_deref(), "--gravity")?);
    if let Some(text) = &a.distributed {
        let v = exactly(text, 6, "--distributed")?;
        load = load.with_distributed([v[0], v[1], v[2]], [v[3], v[4], v[5]]);
    }
    for text in &a.loads {
        load = load.with_point_load(point_load(text, LoadFrame::Base, "--load")?);
    }
    for text in &a.body_loads {
        load = load.with_point_load(point_load(text, LoadFrame::Body, "--body-load")?);
    }
    if let Some(text) = &a.displacements {
        let driven = statics.displacements_by_label(&by_label(text, "--displacements")?)?;
        load = load.try_with_displacements(driven)?;
    }
    load.check(statics.tendons(), statics.length())?;
    let stations = match &a.stations {
        Some(text) => numbers(text, "--stations")?,
        None => Vec::new(),
    };
    if !(1..=10_000).contains(&a.steps_per_disk) {
        return Err(CliError::Input(format!("--steps-per-disk must be 1 to 10000, got {}", a.steps_per_disk)));
    }
    let options = StaticsOptions { steps_per_disk: a.steps_per_disk, ..StaticsOptions::default() };
    let start = Instant::now();
    let outcome = statics.solve_with_stations(&load, model, &options, &stations);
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
    print(a.json, &shape, &statics.tendon_labels(), time_s);
    Ok(0)
}

fn print(as_json: bool, shape: &Shape, labels: &[String], time_s: f64) {
    let tip = shape.tip_position();
    let rotation = shape.tip.real.to_array();
    let disks = shape.disk_positions();
    let slack: Vec<&str> = shape.slack.iter().map(|(i, _)| labels[*i].as_str()).collect();
    if as_json {
        let stations: Vec<_> = shape
            .stations
            .iter()
            .map(|s| json!({"s": s.s, "position": s.position(), "rotation": s.rotation()}))
            .collect();
        let mut out = json!({
            "converged": true, "model": shape.model.name(), "tip_position": tip, "tip_rotation": rotation,
            "disks": disks, "iterations": shape.iterations, "residual": shape.residual, "time_s": time_s,
            "tensions": shape.tensions, "tendons": labels, "slack": slack, "stations": stations,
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
    if !labels.is_empty() {
        println!("tensions [N]");
        for (label, t) in labels.iter().zip(&shape.tensions) {
            let state = match shape.slack.iter().find(|(i, _)| labels[*i] == *label) {
                Some((_, gap)) => format!("  slack by {gap:.6} mm"),
                None => String::new(),
            };
            println!("  {label:>6} {t:>12.6}{state}");
        }
    }
    if !shape.stations.is_empty() {
        println!("stations [mm; w x y z]");
        for s in &shape.stations {
            let (p, q) = (s.position(), s.rotation());
            println!(
                "  s {:>10.3} {:>12.6} {:>12.6} {:>12.6}   {:>10.7} {:>10.7} {:>10.7} {:>10.7}",
                s.s, p[0], p[1], p[2], q[0], q[1], q[2], q[3]
            );
        }
    }
    println!("disks [mm]");
    for (i, d) in disks.iter().enumerate() {
        println!("  {i:>3} {:>12.6} {:>12.6} {:>12.6}", d[0], d[1], d[2]);
    }
}
