//! ``Robot.calibrate``: the robot's parameters fitted to a recording of the real robot, and
//! the report.

use std::path::PathBuf;

use planners::calibration::{
    Calibration, CalibrationOptions, ColumnMap, Errors, Group, Loss, MeasurementModel, Recording, Report,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::fixed;
use crate::errors::{Failure, Outcome};
use crate::robot::Robot;

/// What ``Robot.calibrate`` found.
#[pyclass(frozen, module = "continuum_dq", name = "CalibrationReport")]
#[derive(Debug, Clone)]
pub struct CalibrationReport {
    report: Report,
}

fn errors_dict<'py>(py: Python<'py>, e: &Errors) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("rmse", e.rmse)?;
    d.set_item("rmse_plain", e.rmse_plain)?;
    d.set_item("max", e.max)?;
    Ok(d)
}

#[pymethods]
impl CalibrationReport {
    /// ``cc`` or ``cc-slack``.
    #[getter]
    fn model(&self) -> &'static str {
        self.report.model.name()
    }
    /// The training RMSE after the fit (mm, the mean offset removed).
    #[getter]
    fn train_rmse(&self) -> f64 {
        self.report.train.rmse
    }
    /// The validation RMSE after the fit (mm, the mean offset removed), or ``None``.
    #[getter]
    fn validate_rmse(&self) -> Option<f64> {
        self.report.validate.map(|(_, after)| after.rmse)
    }
    /// Training errors after the fit: ``rmse``, ``rmse_plain``, ``max`` (mm).
    #[getter]
    fn train<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        errors_dict(py, &self.report.train)
    }
    /// Training errors before the fit.
    #[getter]
    fn train_before<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        errors_dict(py, &self.report.train_before)
    }
    /// Validation errors after the fit, or ``None``.
    #[getter]
    fn validate<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        self.report.validate.map(|(_, after)| errors_dict(py, &after)).transpose()
    }
    /// Every fitted parameter: ``name``, ``unit``, ``initial``, ``value``, ``standard_error``
    /// (``inf`` where the data do not determine it).
    #[getter]
    fn parameters<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.report
            .parameters
            .iter()
            .map(|p| {
                let d = PyDict::new(py);
                d.set_item("name", &p.parameter.name)?;
                d.set_item("unit", p.parameter.unit)?;
                d.set_item("initial", p.parameter.initial)?;
                d.set_item("value", p.value)?;
                d.set_item("standard_error", p.standard_error)?;
                Ok(d)
            })
            .collect()
    }
    /// Levenberg-Marquardt iterations.
    #[getter]
    fn iterations(&self) -> usize {
        self.report.iterations
    }
    /// Whether the fit stopped at a minimum.
    #[getter]
    fn converged(&self) -> bool {
        self.report.converged
    }
    fn __repr__(&self) -> String {
        let v = self.report.validate.map_or(String::new(), |(_, a)| format!(", validate_rmse={}", a.rmse));
        format!("CalibrationReport(model={:?}, train_rmse={}{v})", self.report.model.name(), self.report.train.rmse)
    }
}

fn read(path: &PathBuf) -> Outcome<String> {
    std::fs::read_to_string(path)
        .map_err(|e| Failure::new(crate::errors::Kind::File, format!("cannot read {}: {e}", path.display())))
}

#[pymethods]
impl Robot {
    /// The robot's parameters fitted to the recording ``data`` (a CSV file: a header, then a
    /// row per sample) and judged on ``validate`` (another, optional). ``columns`` maps
    /// actuator columns to tendon labels, each value a pull in mm: a dict ``{column: label}``
    /// or the text ``"servo_4_mm=l1.1,-servo_3_mm=l1.2"`` (``-``: the hardware counts a pull
    /// negative). ``measured``: the three columns of the measured point (mm). ``model``:
    /// ``cc`` or ``cc-slack``; ``fit``: the parameter groups (``lengths``, ``angles``,
    /// ``tendon_angles``, ``radius``, ``offsets``, ``base``, ``marker``, ``compliance``;
    /// default: all but lengths and tendon_angles, compliance for cc-slack only); ``marker``: its
    /// offset from the tip before the fit (mm); ``loss``: ``squared`` or ``huber:K``.
    /// Returns the calibrated robot and the report.
    #[pyo3(signature = (data, columns, *, validate = None, measured = None, model = "cc-slack",
        fit = None, marker = None, loss = "squared", max_iterations = 100))]
    #[allow(clippy::too_many_arguments)] // Python keywords, each with a default
    fn calibrate(
        &self,
        py: Python<'_>,
        data: PathBuf,
        columns: &Bound<'_, PyAny>,
        validate: Option<PathBuf>,
        measured: Option<Vec<String>>,
        model: &str,
        fit: Option<&str>,
        marker: Option<&Bound<'_, PyAny>>,
        loss: &str,
        max_iterations: usize,
    ) -> Outcome<(Robot, CalibrationReport)> {
        let model =
            MeasurementModel::parse(model).ok_or_else(|| Failure::unknown("model", model, "\"cc\" or \"cc-slack\""))?;
        let loss =
            Loss::parse(loss).ok_or_else(|| Failure::unknown("loss", loss, "\"squared\" or \"huber:K\" (K > 0 mm)"))?;
        let marker = marker.map(|m| fixed::<3>(m, "marker")).transpose()?.unwrap_or_default();
        let options = CalibrationOptions {
            model,
            groups: match fit {
                Some(text) => Group::parse_list(text)?,
                None => Group::defaults(model),
            },
            marker,
            loss,
            max_iterations: max_iterations.max(1),
        };
        let map = match columns.cast::<PyDict>() {
            Ok(dict) => {
                let pairs: Vec<String> = dict
                    .iter()
                    .map(|(k, v)| Ok(format!("{}={}", k.extract::<String>()?, v.extract::<String>()?)))
                    .collect::<PyResult<_>>()
                    .map_err(|_| Failure::shape("columns", "a dict needs str columns and str tendon labels"))?;
                ColumnMap::parse_list(&pairs.join(","))?
            }
            Err(_) => {
                let text: String = columns.extract().map_err(|_| Failure::shape("columns", "a dict or a str"))?;
                ColumnMap::parse_list(&text)?
            }
        };
        let measured = measured.unwrap_or_else(|| ["tip_x", "tip_y", "tip_z"].map(String::from).to_vec());
        let [x, y, z] =
            <[String; 3]>::try_from(measured).map_err(|_| Failure::shape("measured", "needs three column names"))?;
        let calibration = Calibration::new(&self.chain, &options)?;
        let load = |path: &PathBuf| -> Outcome<Recording> {
            Ok(Recording::from_csv(&read(path)?, &map, [&x, &y, &z], calibration.tendon_labels())?)
        };
        let train = load(&data)?;
        let validate = validate.as_ref().map(load).transpose()?;
        let report = py.detach(|| calibration.fit(&train, validate.as_ref(), &mut |_, _| {}))?;
        let calibrated = calibration.calibrated_robot(&self.chain, &report)?;
        Ok((Robot { chain: calibrated }, CalibrationReport { report }))
    }
}
