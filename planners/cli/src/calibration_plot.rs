//! Calibration's figure (measured and predicted points in three projections, to scale, and
//! each sample's error) and the hardware result of `ccrobot reproduce`: the FTDCR v4 of
//! opencr-mujoco (MIT; its data in `data/ftdcr-v4/`), fitted on `train` and judged on `val`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use planners::calibration::{Calibration, CalibrationOptions, ColumnMap, Group, MeasurementModel, Recording, Report};

use crate::AppError;
use crate::plot::{Marker, Panel, Series, Stroke, line_charts};

/// The robot of the hardware data, as its description says before calibration.
pub const FTDCR_TOML: &str = include_str!("../../../cc-robot/robots/ftdcr_v4.toml");
/// Its training recording (1620 samples).
pub const TRAIN_CSV: &str = include_str!("../data/ftdcr-v4/train.csv");
/// Its validation recording (443 samples), used for nothing but the report.
pub const VAL_CSV: &str = include_str!("../data/ftdcr-v4/val.csv");
/// Which servo column drives which tendon: the K-th column drives tendon K of the data's
/// labels, three per segment from the base (identified from `tendon_pull.csv`: each pull
/// moves the tip towards the tendon's nominal angle, and a proximal tendon's pull moves it
/// the most).
pub const FTDCR_COLUMNS: &str = "servo_4_mm=l1.1,servo_3_mm=l1.2,servo_9_mm=l1.3,servo_5_mm=l2.1,servo_2_mm=l2.2,servo_8_mm=l2.3,servo_6_mm=l3.1,servo_1_mm=l3.2,servo_7_mm=l3.3";
/// The marker before calibration: 8 mm beyond the tip (the peer's pipeline's value).
pub const FTDCR_MARKER: [f64; 3] = [0.0, 0.0, 8.0];

/// Measured (circles) and predicted (crosses) points in the x-y, x-z and y-z projections,
/// and each sample's error, to `path`.
pub fn calibration_png(path: &Path, title: &str, report: &Report) -> Result<(), AppError> {
    let projection = |a: usize, b: usize, names: (&str, &str), named: bool| {
        let pick = |p: &[f64; 3]| (p[a], p[b]);
        let name = |t: &str| if named { t.to_owned() } else { String::new() };
        let measured = Series::new(name("measured"), report.points.iter().map(|(_, m)| pick(m)).collect())
            .with_color(0)
            .with_stroke(Stroke::None)
            .with_marker(Marker::Circle);
        let predicted = Series::new(name("predicted"), report.points.iter().map(|(p, _)| pick(p)).collect())
            .with_color(1)
            .with_stroke(Stroke::None)
            .with_marker(Marker::Cross);
        Panel::new(
            format!("{title}: {}-{} projection", names.0, names.1),
            format!("{} [mm]", names.0),
            format!("{} [mm]", names.1),
            vec![measured, predicted],
        )
        .equal_axes()
    };
    let errors = Series::new(
        "distance after the fit (mean offset removed)",
        report.sample_errors.iter().enumerate().map(|(i, e)| (i as f64, *e)).collect(),
    );
    let panels = [
        projection(0, 1, ("x", "y"), true),
        projection(0, 2, ("x", "z"), false),
        projection(1, 2, ("y", "z"), false),
        Panel::new("error per sample", "sample", "error [mm]", vec![errors]),
    ];
    line_charts(path, &panels, 2, (1500, 1300))
}

/// What the hardware calibration found, per model.
#[derive(Debug, Clone, PartialEq)]
pub struct Hardware {
    /// One report per model: `cc`, then `cc-slack`.
    pub reports: Vec<Report>,
    /// Wall time of each fit (s).
    pub times_s: Vec<f64>,
    /// `calibration.csv`, `calibration.png`.
    pub files: Vec<PathBuf>,
}

/// The recordings of the hardware data for `calibration`.
pub fn recordings(calibration: &Calibration) -> Result<(Recording, Recording), AppError> {
    let map = ColumnMap::parse_list(FTDCR_COLUMNS).map_err(|e| AppError::Data(e.to_string()))?;
    let read = |text: &str| {
        Recording::from_csv(text, &map, ["tip_x", "tip_y", "tip_z"], calibration.tendon_labels())
            .map_err(|e| AppError::Data(e.to_string()))
    };
    Ok((read(TRAIN_CSV)?, read(VAL_CSV)?))
}

/// Calibrates the FTDCR v4 with both models on `train`, reports on `val`, and writes
/// `calibration.csv` (a row per model and parameter, then the errors) and `calibration.png`
/// (the better model's validation points) into `out`.
pub fn hardware(out: &Path) -> Result<Hardware, AppError> {
    let robot = cc_robot::Chain::from_toml(FTDCR_TOML)?;
    let mut reports = Vec::new();
    let mut times_s = Vec::new();
    for model in [MeasurementModel::Cc, MeasurementModel::CcSlack] {
        let options = CalibrationOptions {
            model,
            groups: Group::defaults(model),
            marker: FTDCR_MARKER,
            ..CalibrationOptions::default()
        };
        let calibration = Calibration::new(&robot, &options).map_err(|e| AppError::Data(e.to_string()))?;
        let (train, val) = recordings(&calibration)?;
        let start = std::time::Instant::now();
        let report = calibration.fit(&train, Some(&val), &mut |_, _| {}).map_err(|e| AppError::Data(e.to_string()))?;
        times_s.push(start.elapsed().as_secs_f64());
        reports.push(report);
    }
    let mut csv = String::from("model,parameter,unit,initial,value,standard_error\n");
    for r in &reports {
        for p in &r.parameters {
            let _ = writeln!(
                csv,
                "{},{},{},{},{},{}",
                r.model.name(),
                p.parameter.name,
                p.parameter.unit,
                p.parameter.initial,
                p.value,
                p.standard_error
            );
        }
    }
    csv.push_str("model,recording,when,rmse_mm,rmse_plain_mm,max_mm\n");
    for r in &reports {
        let mut rows = vec![("train", "before", r.train_before), ("train", "after", r.train)];
        if let Some((b, a)) = r.validate {
            rows.extend([("val", "before", b), ("val", "after", a)]);
        }
        for (recording, when, e) in rows {
            let _ = writeln!(csv, "{},{recording},{when},{},{},{}", r.model.name(), e.rmse, e.rmse_plain, e.max);
        }
    }
    let csv_path = out.join("calibration.csv");
    std::fs::write(&csv_path, csv)
        .map_err(|e| AppError::Output { path: csv_path.display().to_string(), message: e.to_string() })?;
    let png_path = out.join("calibration.png");
    let best = &reports[reports.len() - 1];
    calibration_png(&png_path, "FTDCR v4 validation, cc-slack", best)?;
    Ok(Hardware { reports, times_s, files: vec![csv_path, png_path] })
}
