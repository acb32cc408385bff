//! `ccrobot calibrate`: a robot's parameters fitted to a recording of the real robot, judged
//! on another; and the identification of which actuator pulls which way from a
//! one-tendon-at-a-time recording.

use std::path::PathBuf;

use clap::Args;
use planners::calibration::{
    Calibration, CalibrationError, CalibrationOptions, ColumnMap, Errors, Group, Loss, MeasurementModel, Recording,
    Report,
};
use serde_json::json;

use super::CliError;
use super::args::exactly;

/// `calibrate`.
#[derive(Debug, Args)]
pub struct CalibrateArgs {
    /// The robot file (or built-in robot) to calibrate: sections joined end to end.
    #[arg(long, value_name = "FILE")]
    robot: PathBuf,
    /// The training recording (CSV: a header, then a row per sample).
    #[arg(long, value_name = "train.csv")]
    data: PathBuf,
    /// A validation recording, used only for the report.
    #[arg(long, value_name = "val.csv")]
    validate: Option<PathBuf>,
    /// Which column drives which tendon, each value a pull in mm (`servo_4_mm=l1.1,...`;
    /// `-servo_4_mm=l1.1` where the hardware counts a pull negative).
    #[arg(long, value_name = "col=label,...", allow_hyphen_values = true)]
    columns: String,
    /// The three columns of the measured point (mm).
    #[arg(long, default_value = "tip_x,tip_y,tip_z", value_name = "x,y,z")]
    measured: String,
    /// The measurement model: cc (the tendon map's inverse) or cc-slack (tendons that only
    /// pull, least elastic energy).
    #[arg(long, default_value = "cc-slack", value_name = "cc|cc-slack")]
    model: String,
    /// The parameter groups to fit: lengths, angles, tendon_angles, radius, offsets, base,
    /// marker, compliance (cc-slack only). Default: angles,radius,offsets,base,marker, and
    /// for cc-slack compliance.
    #[arg(long, value_name = "groups")]
    fit: Option<String>,
    /// The marker's offset from the tip before the fit (mm, tip frame).
    #[arg(long, default_value = "0,0,0", allow_hyphen_values = true, value_name = "x,y,z")]
    marker: String,
    /// The loss: squared, or huber:K (K mm) against outliers.
    #[arg(long, default_value = "squared", value_name = "squared|huber:K")]
    loss: String,
    /// Most Levenberg-Marquardt iterations.
    #[arg(long, default_value_t = 100, value_name = "N")]
    max_iterations: usize,
    /// Write the calibrated robot file here (lengths, tendon angles and radii, the
    /// measurement frame as its base, the marker as its tool).
    #[arg(long, value_name = "calibrated.toml")]
    out: Option<PathBuf>,
    /// Draw the measured and predicted points (validation, else training) to this PNG.
    #[arg(long, value_name = "FILE.png")]
    plot: Option<PathBuf>,
    /// Print one JSON object on stdout instead of a table.
    #[arg(long)]
    json: bool,
}

/// `identify`'s arguments are part of `calibrate`'s command: see [`IdentifyArgs`].
#[derive(Debug, Args)]
pub struct IdentifyArgs {
    /// A recording that pulls one actuator at a time (`pattern_label` names each pull).
    #[arg(long, value_name = "tendon_pull.csv")]
    data: PathBuf,
    /// The actuator columns to look at (comma-separated).
    #[arg(long, value_name = "col,...")]
    columns: String,
    /// The three columns of the measured point (mm).
    #[arg(long, default_value = "tip_x,tip_y,tip_z", value_name = "x,y,z")]
    measured: String,
}

impl From<CalibrationError> for CliError {
    fn from(e: CalibrationError) -> Self {
        Self::Input(e.to_string())
    }
}

fn read(path: &PathBuf) -> Result<String, CliError> {
    std::fs::read_to_string(path).map_err(|e| CliError::Input(format!("cannot read {}: {e}", path.display())))
}

fn three<'a>(text: &'a str, flag: &str) -> Result<[&'a str; 3], CliError> {
    let v: Vec<&str> = text.split(',').map(str::trim).collect();
    <[&str; 3]>::try_from(v.as_slice())
        .map_err(|_| CliError::Input(format!("{flag} needs three comma-separated column names, got {text:?}")))
}

/// `ccrobot calibrate`.
pub fn calibrate(a: &CalibrateArgs) -> Result<i32, CliError> {
    let model = MeasurementModel::parse(&a.model)
        .ok_or_else(|| CliError::Input(format!("--model must be cc or cc-slack, got {:?}", a.model)))?;
    let loss = Loss::parse(&a.loss).ok_or_else(|| {
        CliError::Input(format!("--loss must be squared or huber:K with K > 0 (mm), got {:?}", a.loss))
    })?;
    let marker = exactly(&a.marker, 3, "--marker")?;
    let options = CalibrationOptions {
        model,
        groups: match &a.fit {
            Some(text) => Group::parse_list(text)?,
            None => Group::defaults(model),
        },
        marker: [marker[0], marker[1], marker[2]],
        loss,
        max_iterations: a.max_iterations.max(1),
    };
    let robot = super::args::robot(&a.robot)?;
    let calibration = Calibration::new(&robot, &options)?;
    let map = ColumnMap::parse_list(&a.columns)?;
    let measured = three(&a.measured, "--measured")?;
    let load = |path: &PathBuf| -> Result<Recording, CliError> {
        Recording::from_csv(&read(path)?, &map, measured, calibration.tendon_labels())
            .map_err(|e| CliError::Input(format!("{}: {e}", path.display())))
    };
    let train = load(&a.data)?;
    let validate = a.validate.as_ref().map(load).transpose()?;
    let quiet = a.json;
    let mut progress = |iteration: usize, loss: f64| {
        if !quiet {
            eprint!("\rccrobot: iteration {iteration:>3}, loss {loss:.6e} mm^2");
        }
    };
    let start = std::time::Instant::now();
    let report = calibration.fit(&train, validate.as_ref(), &mut progress)?;
    let time_s = start.elapsed().as_secs_f64();
    if !quiet {
        eprintln!();
    }
    if let Some(path) = &a.out {
        let calibrated = calibration.calibrated_robot(&robot, &report)?;
        std::fs::write(path, calibrated.to_toml())
            .map_err(|e| CliError::Input(format!("cannot write {}: {e}", path.display())))?;
    }
    if let Some(path) = &a.plot {
        let title = if validate.is_some() { "validation" } else { "training" };
        crate::calibration_plot::calibration_png(path, title, &report).map_err(|e| CliError::Input(e.to_string()))?;
    }
    print(a.json, &report, time_s);
    Ok(0)
}

fn errors_json(e: &Errors) -> serde_json::Value {
    json!({"rmse": e.rmse, "rmse_plain": e.rmse_plain, "max": e.max})
}

fn print(as_json: bool, report: &Report, time_s: f64) {
    let value = |v: f64| if v.is_finite() { json!(v) } else { json!("not identifiable") };
    if as_json {
        let parameters: Vec<_> = report
            .parameters
            .iter()
            .map(|p| {
                json!({"name": p.parameter.name, "unit": p.parameter.unit, "initial": p.parameter.initial,
                       "value": p.value, "standard_error": value(p.standard_error)})
            })
            .collect();
        let mut out = json!({
            "model": report.model.name(), "converged": report.converged, "iterations": report.iterations,
            "train_rmse": report.train.rmse, "train": errors_json(&report.train),
            "train_before": errors_json(&report.train_before), "parameters": parameters, "time_s": time_s,
        });
        if let Some((before, after)) = &report.validate {
            out["validate_rmse"] = json!(after.rmse);
            out["validate"] = errors_json(after);
            out["validate_before"] = errors_json(before);
        }
        println!("{out}");
        return;
    }
    println!(
        "model {}: {} Levenberg-Marquardt iterations ({}), {:.2} s",
        report.model.name(),
        report.iterations,
        if report.converged { "converged" } else { "stopped at the iteration budget" },
        time_s
    );
    println!("{:<18} {:>12} {:>12} {:>12}  unit", "parameter", "before", "after", "std. error");
    for p in &report.parameters {
        let se = if p.standard_error.is_finite() {
            format!("{:>12.4}", p.standard_error)
        } else {
            "not identif.".to_owned()
        };
        println!("{:<18} {:>12.4} {:>12.4} {se}  {}", p.parameter.name, p.parameter.initial, p.value, p.parameter.unit);
    }
    println!("errors [mm]           RMSE (mean offset removed)   RMSE (plain)   largest");
    let row = |name: &str, e: &Errors| println!("  {name:<22} {:>12.3} {:>20.3} {:>10.3}", e.rmse, e.rmse_plain, e.max);
    row("train, before", &report.train_before);
    row("train, after", &report.train);
    if let Some((before, after)) = &report.validate {
        row("validation, before", before);
        row("validation, after", after);
    }
}

/// `ccrobot identify`: per pull of a one-actuator-at-a-time recording, the actuator that
/// moved most, how far, and where the measured point went.
pub fn identify(a: &IdentifyArgs) -> Result<i32, CliError> {
    let text = read(&a.data)?;
    let columns: Vec<&str> = a.columns.split(',').map(str::trim).collect();
    let measured = three(&a.measured, "--measured")?;
    // every column as a tendon of its own, so that the recording reads them all
    let labels: Vec<String> = (0..columns.len()).map(|i| format!("c{i}")).collect();
    let map: Vec<ColumnMap> = columns
        .iter()
        .zip(&labels)
        .map(|(c, l)| ColumnMap { column: (*c).to_owned(), tendon: l.clone(), sign: 1.0 })
        .collect();
    let r = Recording::from_csv(&text, &map, measured, &labels)?;
    println!(
        "{:<34} {:>14} {:>14} {:>24} {:>10}",
        "pull (pattern)", "actuator", "pulled [mm]", "point moved [mm]", "towards"
    );
    let mut start = 0;
    while start < r.len() {
        let end = (start..r.len()).find(|&i| r.patterns[i] != r.patterns[start]).unwrap_or(r.len());
        // the actuator whose value rose most within the pattern, and the sample of its peak
        let rise =
            |c: usize| (start..end).map(|i| r.displacements[i][c] - r.displacements[start][c]).fold(f64::MIN, f64::max);
        let c = (0..columns.len()).max_by(|&x, &y| rise(x).total_cmp(&rise(y))).unwrap_or(0);
        if rise(c) <= 0.0 {
            println!("{:<34} {:>14}", r.patterns[start], "(no actuator rose)");
            start = end;
            continue;
        }
        let peak =
            (start..end).max_by(|&x, &y| r.displacements[x][c].total_cmp(&r.displacements[y][c])).unwrap_or(start);
        let moved = dq_core::vec3::sub(r.measured[peak], r.measured[start]);
        let towards = moved[1].atan2(moved[0]).to_degrees();
        println!(
            "{:<34} {:>14} {:>14.2} {:>8.1} {:>7.1} {:>7.1} {:>8.1} deg",
            r.patterns[start],
            columns[c],
            rise(c),
            moved[0],
            moved[1],
            moved[2],
            towards
        );
        start = end;
    }
    Ok(0)
}
