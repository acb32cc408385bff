//! Calibration: a robot's parameters fitted to measurements of the real thing.
//!
//! The parameters (section lengths, tendon angles, tendon radii, tendon zeros, the
//! measurement frame, a marker's offset) enter the measurement model ([`MeasurementModel`])
//! as scalars of the solve, so forward AD through the one pose code gives the exact Jacobian
//! of every predicted point with respect to every parameter; Levenberg-Marquardt fits them
//! on a training recording and the report judges them on a validation recording.
//!
//! ```
//! use planners::calibration::{Calibration, CalibrationOptions, ColumnMap, Group, Recording};
//! let robot = cc_robot::presets::paper_robot();
//! // a recording made by the robot itself: the nominal parameters fit it exactly
//! let options = CalibrationOptions { groups: vec![Group::Radius, Group::Base], ..Default::default() };
//! let truth = Calibration::new(&robot, &options).unwrap();
//! let labels = truth.tendon_labels().to_vec();
//! let mut csv = String::from("a,b,x,y,z\n");
//! for (a, b) in [(1.0, 0.0), (0.0, 2.0), (-1.5, 1.0), (2.0, 2.0), (0.5, -2.0), (3.0, 1.0)] {
//!     let mut d = vec![0.0; labels.len()];
//!     d[0] = a;
//!     d[1] = b;
//!     let p = truth.predict(&d);
//!     csv.push_str(&format!("{a},{b},{},{},{}\n", p[0], p[1], p[2]));
//! }
//! let map = ColumnMap::parse_list("a=l1.1,b=l1.2").unwrap();
//! let data = Recording::from_csv(&csv, &map, ["x", "y", "z"], &labels).unwrap();
//! let report = truth.fit(&data, None, &mut |_, _| {}).unwrap();
//! assert!(report.train.rmse < 1e-6);
//! ```

mod fit;
mod model;
mod parameters;
mod recording;

use dq_core::{DualVec, Scalar};
use nalgebra::DMatrix;
use thiserror::Error;

pub use fit::Loss;
pub use model::MeasurementModel;
pub use parameters::{Group, Parameter, Slot};
pub use recording::{ColumnMap, Recording};

use model::{Geometry, Taut, Values, predict};

/// What can go wrong in a calibration.
///
/// ```
/// let e = planners::calibration::CalibrationError::Input("no samples".into());
/// assert_eq!(e.to_string(), "no samples");
/// ```
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum CalibrationError {
    /// Input that does not fit: a column or label that does not exist, NaN in the data, too
    /// few samples; the message says what.
    #[error("{0}")]
    Input(String),
}

/// How to calibrate.
///
/// ```
/// let o = planners::calibration::CalibrationOptions::default();
/// assert_eq!(o.model, planners::calibration::MeasurementModel::CcSlack);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct CalibrationOptions {
    /// The measurement model.
    pub model: MeasurementModel,
    /// The parameter groups to fit.
    pub groups: Vec<Group>,
    /// The marker's offset from the tip before the fit (mm, tip frame).
    pub marker: [f64; 3],
    /// The loss on each sample's error.
    pub loss: Loss,
    /// Most Levenberg-Marquardt iterations.
    pub max_iterations: usize,
}

impl Default for CalibrationOptions {
    fn default() -> Self {
        Self {
            model: MeasurementModel::CcSlack,
            groups: Group::defaults(MeasurementModel::CcSlack),
            marker: [0.0; 3],
            loss: Loss::Squared,
            max_iterations: 100,
        }
    }
}

/// The errors of a parameter set on a recording (mm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Errors {
    /// Root mean square of the distances, after removing the mean offset between predicted
    /// and measured points (the peer's measure).
    pub rmse: f64,
    /// Root mean square of the distances as they are.
    pub rmse_plain: f64,
    /// The largest distance (after removing the mean offset).
    pub max: f64,
}

/// A fitted parameter with its value and standard error.
#[derive(Debug, Clone, PartialEq)]
pub struct Fitted {
    /// The parameter.
    pub parameter: Parameter,
    /// Its fitted value.
    pub value: f64,
    /// Its standard error (from the Gauss-Newton covariance at the solution).
    pub standard_error: f64,
}

/// What a fit found.
#[derive(Debug, Clone, PartialEq)]
pub struct Report {
    /// The model.
    pub model: MeasurementModel,
    /// The parameters, fitted.
    pub parameters: Vec<Fitted>,
    /// The errors on the training recording before the fit.
    pub train_before: Errors,
    /// The errors on the training recording after the fit.
    pub train: Errors,
    /// The errors on the validation recording before and after the fit, if one was given.
    pub validate: Option<(Errors, Errors)>,
    /// Levenberg-Marquardt iterations.
    pub iterations: usize,
    /// Whether the fit stopped at a minimum (else at the iteration budget).
    pub converged: bool,
    /// Per validation (else training) sample: its distance after the fit (mean offset
    /// removed), in order.
    pub sample_errors: Vec<f64>,
    /// Per validation (else training) sample: the predicted and the measured point.
    pub points: Vec<PointPair>,
}

/// A predicted point and the measured one (mm).
pub type PointPair = ([f64; 3], [f64; 3]);

/// A robot prepared for calibration: its nominal geometry and the parameters to fit.
#[derive(Debug, Clone)]
pub struct Calibration {
    geometry: Geometry,
    parameters: Vec<Parameter>,
    options: CalibrationOptions,
    /// The values of the parameters (fitted or not) before the fit.
    nominal: Values<f64>,
}

/// The problem on one recording, with each sample's last taut tendons (the first guess of
/// the next evaluation: most samples keep theirs from step to step).
struct Problem<'a> {
    calibration: &'a Calibration,
    data: &'a Recording,
    taut: std::cell::RefCell<Vec<Vec<bool>>>,
}

impl<'a> Problem<'a> {
    fn new(calibration: &'a Calibration, data: &'a Recording) -> Self {
        Self { calibration, data, taut: std::cell::RefCell::new(vec![Vec::new(); data.len()]) }
    }

    /// The residuals at `x` on `f64`, and each sample's taut tendons (remembered).
    fn evaluate(&self, x: &[f64]) -> Vec<f64> {
        let c = self.calibration;
        let values = c.values(x);
        let mut taut = self.taut.borrow_mut();
        let mut r = Vec::with_capacity(3 * self.data.len());
        for ((d, m), t) in self.data.displacements.iter().zip(&self.data.measured).zip(taut.iter_mut()) {
            let (p, a) = predict(c.options.model, &c.geometry, &values, d, Taut::Try(t));
            r.extend([p[0] - m[0], p[1] - m[1], p[2] - m[2]]);
            *t = a;
        }
        r
    }
}

impl fit::Residuals for Problem<'_> {
    fn residuals(&self, x: &[f64]) -> Vec<f64> {
        self.evaluate(x)
    }

    fn jacobian(&self, x: &[f64]) -> (Vec<f64>, DMatrix<f64>) {
        const CHUNK: usize = 8;
        let n = x.len();
        let c = self.calibration;
        // the taut tendons per sample, once on f64
        let r = self.evaluate(x);
        let active = self.taut.borrow().clone();
        let mut jacobian = DMatrix::zeros(r.len(), n);
        for first in (0..n).step_by(CHUNK) {
            let seeded: Vec<DualVec<f64, CHUNK>> = dq_core::variables_from(x, first);
            let values = c.values(&seeded);
            for (s, d) in self.data.displacements.iter().enumerate() {
                let (p, _) = predict(c.options.model, &c.geometry, &values, d, Taut::Given(&active[s]));
                for (axis, pa) in p.iter().enumerate() {
                    for k in 0..CHUNK.min(n - first) {
                        jacobian[(3 * s + axis, first + k)] = pa.eps[k];
                    }
                }
            }
        }
        (r, jacobian)
    }
}

impl Calibration {
    /// Prepares `robot` (sections joined end to end, their tendons as its description has
    /// them) for the fit `options` describes.
    ///
    /// ```
    /// use planners::calibration::{Calibration, CalibrationOptions};
    /// let c = Calibration::new(&cc_robot::presets::paper_robot(), &CalibrationOptions::default()).unwrap();
    /// assert!(c.parameters().iter().any(|p| p.name == "radius.proximal"));
    /// assert!(Calibration::new(&cc_robot::presets::by_name("lwr4").unwrap(), &CalibrationOptions::default()).is_err());
    /// ```
    pub fn new(robot: &cc_robot::Chain, options: &CalibrationOptions) -> Result<Self, CalibrationError> {
        let geometry = Geometry::of(robot)?;
        let sections = geometry.lengths.len();
        let tendons = geometry.tendons.len();
        let nominal = Values {
            lengths: geometry.lengths.clone(),
            radius: geometry.radius.clone(),
            angles: geometry.tendons.iter().map(|t| t.angle).collect(),
            offsets: vec![0.0; tendons],
            // 0.01 mm/N to start a fit of it (a tenth of a millimetre at 10 N)
            compliance: (options.model == MeasurementModel::CcSlack && options.groups.contains(&Group::Compliance))
                .then(|| vec![0.01; sections]),
            rotation: [0.0; 3],
            translation: [0.0; 3],
            marker: options.marker,
        };
        let mut parameters = Vec::new();
        let mut add = |name: String, unit, slot, initial: f64, bounds| {
            parameters.push(Parameter { name, unit, slot, initial, bounds });
        };
        let fits = |g: Group| options.groups.contains(&g);
        for k in 0..sections {
            let name = &geometry.names[k];
            let l = geometry.lengths[k];
            if fits(Group::Lengths) {
                add(format!("length.{name}"), "mm", Slot::Length(k), l, [0.5 * l, 1.5 * l]);
            }
            if fits(Group::Angles) && k > 0 {
                let pi = std::f64::consts::PI;
                add(format!("angle.{name}"), "rad", Slot::AngleOffset(k), 0.0, [-pi, pi]);
            }
            if fits(Group::Radius) {
                let r = geometry.radius[k];
                add(format!("radius.{name}"), "mm", Slot::Radius(k), r, [0.2 * r, 5.0 * r]);
            }
            if fits(Group::Compliance) {
                if options.model != MeasurementModel::CcSlack {
                    return Err(CalibrationError::Input(
                        "tendon compliance is a parameter of the cc-slack model only (cc has no tensions)".to_owned(),
                    ));
                }
                add(format!("compliance.{name}"), "mm/N", Slot::Compliance(k), 0.01, [1e-6, 100.0]);
            }
        }
        for i in 0..tendons {
            let label = &geometry.labels[i];
            if fits(Group::TendonAngles) {
                add(format!("angle.{label}"), "rad", Slot::TendonAngle(i), 0.0, [-0.5, 0.5]);
            }
            // in `cc` the common mode absorbs an equal zero of a section's tendons: the first
            // tendon of each section is the gauge
            let first_of_section =
                geometry.tendons.iter().position(|t| t.section == geometry.tendons[i].section) == Some(i);
            if fits(Group::Offsets) && !(options.model == MeasurementModel::Cc && first_of_section) {
                add(format!("offset.{label}"), "mm", Slot::Offset(i), 0.0, [-20.0, 20.0]);
            }
        }
        if fits(Group::Base) {
            let about_z = !fits(Group::Angles);
            for (a, axis) in ["x", "y", "z"].iter().enumerate() {
                if a < 2 || about_z {
                    add(format!("base.r{axis}"), "rad", Slot::BaseRotation(a), 0.0, [-0.5, 0.5]);
                }
            }
            for (a, axis) in ["x", "y", "z"].iter().enumerate() {
                add(format!("base.t{axis}"), "mm", Slot::BaseTranslation(a), 0.0, [-1e4, 1e4]);
            }
        }
        if fits(Group::Marker) {
            for (a, axis) in ["x", "y", "z"].iter().enumerate() {
                add(format!("marker.{axis}"), "mm", Slot::Marker(a), options.marker[a], [-100.0, 100.0]);
            }
        }
        Ok(Self { geometry, parameters, options: options.clone(), nominal })
    }

    /// `robot` with the fitted values of `report` written into its description: section
    /// lengths, tendon angles and radii, the measurement frame as its `base` (so that its
    /// kinematics predicts the measured point) and the marker as its `tool` (a translation).
    /// The tendons' zeros are not part of a description: they stay in the report.
    ///
    /// Errors: a robot other than the one this calibration was made for.
    ///
    /// ```
    /// use planners::calibration::{Calibration, CalibrationOptions, Recording};
    /// let robot = cc_robot::presets::paper_robot();
    /// let c = Calibration::new(&robot, &CalibrationOptions::default()).unwrap();
    /// // a report of the nominal values (no data needed to write them back)
    /// let d: Vec<Vec<f64>> = (0..10).map(|k| vec![f64::from(k) * 0.3; 8]).collect();
    /// let data = Recording { measured: d.iter().map(|d| c.predict(d)).collect(), displacements: d, patterns: vec![] };
    /// let report = c.fit(&data, None, &mut |_, _| {}).unwrap();
    /// let calibrated = c.calibrated_robot(&robot, &report).unwrap();
    /// assert!(calibrated.name().ends_with("(calibrated)"));
    /// ```
    pub fn calibrated_robot(
        &self,
        robot: &cc_robot::Chain,
        report: &Report,
    ) -> Result<cc_robot::Chain, CalibrationError> {
        use cc_robot::description::{LinkSpec, PoseSpec};
        let x: Vec<f64> = report.parameters.iter().map(|p| p.value).collect();
        let values = self.values(&x);
        let mut spec = robot.spec().clone();
        let mut tendon = 0;
        for (k, link) in spec.links.iter_mut().enumerate() {
            let LinkSpec::Section(s) = link else {
                return Err(CalibrationError::Input(format!("links[{k}] is not a section")));
            };
            s.length = values.lengths[k];
            s.tendons.radius = values.radius[k];
            for angle in &mut s.tendons.angles {
                // the row's angle is the layout's angle plus the section's turn (none here)
                *angle = values.angles[tendon];
                tendon += 1;
            }
        }
        let frame = dq_core::DualQuaternion::from_rotation_translation(
            dq_core::Quaternion::from_rotation_vector(values.rotation),
            values.translation,
        ) * self.geometry.base;
        let r = frame.rotation();
        spec.base = PoseSpec { translation: frame.translation(), rotation: [r.w, r.x, r.y, r.z] };
        spec.tool = PoseSpec { translation: values.marker, rotation: [1.0, 0.0, 0.0, 0.0] };
        spec.name = format!("{} (calibrated)", spec.name);
        cc_robot::Chain::from_spec(spec)
            .map_err(|e| CalibrationError::Input(format!("the calibrated robot is not valid: {e}")))
    }

    /// The parameters the fit varies, in order.
    ///
    /// ```
    /// use planners::calibration::{Calibration, CalibrationOptions, Group};
    /// let o = CalibrationOptions { groups: vec![Group::Marker], ..Default::default() };
    /// let c = Calibration::new(&cc_robot::presets::paper_robot(), &o).unwrap();
    /// assert_eq!(c.parameters().iter().map(|p| p.name.as_str()).collect::<Vec<_>>(), ["marker.x", "marker.y", "marker.z"]);
    /// ```
    #[must_use]
    pub fn parameters(&self) -> &[Parameter] {
        &self.parameters
    }

    /// The tendon labels, in the order of a recording's displacements.
    ///
    /// ```
    /// use planners::calibration::{Calibration, CalibrationOptions};
    /// let c = Calibration::new(&cc_robot::presets::paper_robot(), &CalibrationOptions::default()).unwrap();
    /// assert_eq!(c.tendon_labels()[4], "l2.1");
    /// ```
    #[must_use]
    pub fn tendon_labels(&self) -> &[String] {
        &self.geometry.labels
    }

    /// The model's values with the parameters `x` (one per [`parameters`](Self::parameters)).
    fn values<S: Scalar>(&self, x: &[S]) -> Values<S> {
        let lift = |v: &[f64]| v.iter().map(|&f| S::from_f64(f)).collect::<Vec<S>>();
        let n = &self.nominal;
        let mut v = Values {
            lengths: lift(&n.lengths),
            radius: lift(&n.radius),
            angles: lift(&n.angles),
            offsets: lift(&n.offsets),
            compliance: n.compliance.as_ref().map(|c| lift(c)),
            rotation: n.rotation.map(S::from_f64),
            translation: n.translation.map(S::from_f64),
            marker: n.marker.map(S::from_f64),
        };
        for (p, &xi) in self.parameters.iter().zip(x) {
            match p.slot {
                Slot::Length(k) => v.lengths[k] = xi,
                Slot::AngleOffset(k) => {
                    for (i, t) in self.geometry.tendons.iter().enumerate() {
                        if t.section == k {
                            v.angles[i] += xi;
                        }
                    }
                }
                Slot::TendonAngle(i) => v.angles[i] += xi,
                Slot::Radius(k) => v.radius[k] = xi,
                Slot::Offset(i) => v.offsets[i] = xi,
                Slot::BaseRotation(a) => v.rotation[a] = xi,
                Slot::BaseTranslation(a) => v.translation[a] = xi,
                Slot::Marker(a) => v.marker[a] = xi,
                Slot::Compliance(k) => {
                    if let Some(c) = v.compliance.as_mut() {
                        c[k] = xi;
                    }
                }
            }
        }
        v
    }

    /// The point predicted for pulls `d` (mm, one per tendon) with the parameters before the
    /// fit.
    ///
    /// ```
    /// use planners::calibration::{Calibration, CalibrationOptions};
    /// let c = Calibration::new(&cc_robot::presets::paper_robot(), &CalibrationOptions::default()).unwrap();
    /// assert_eq!(c.predict(&[0.0; 8]), [0.0, 0.0, 960.0]);
    /// ```
    #[must_use]
    pub fn predict(&self, d: &[f64]) -> [f64; 3] {
        let x: Vec<f64> = self.parameters.iter().map(|p| p.initial).collect();
        self.predict_with(&x, d)
    }

    fn predict_with(&self, x: &[f64], d: &[f64]) -> [f64; 3] {
        predict(self.options.model, &self.geometry, &self.values(x), d, Taut::Find).0
    }

    /// The errors of parameters `x` on `data`, and each sample's (mean offset removed).
    fn errors(&self, x: &[f64], data: &Recording) -> (Errors, Vec<f64>, Vec<PointPair>) {
        let points: Vec<PointPair> =
            data.displacements.iter().zip(&data.measured).map(|(d, m)| (self.predict_with(x, d), *m)).collect();
        let n = points.len().max(1) as f64;
        let mut mean = [0.0; 3];
        for (p, m) in &points {
            for a in 0..3 {
                mean[a] += (p[a] - m[a]) / n;
            }
        }
        let distance = |p: &[f64; 3], m: &[f64; 3], shift: [f64; 3]| {
            ((0..3).map(|a| (p[a] - m[a] - shift[a]).powi(2)).sum::<f64>()).sqrt()
        };
        let aligned: Vec<f64> = points.iter().map(|(p, m)| distance(p, m, mean)).collect();
        let rms = |v: &[f64]| (v.iter().map(|e| e * e).sum::<f64>() / n).sqrt();
        let plain: Vec<f64> = points.iter().map(|(p, m)| distance(p, m, [0.0; 3])).collect();
        let errors =
            Errors { rmse: rms(&aligned), rmse_plain: rms(&plain), max: aligned.iter().copied().fold(0.0, f64::max) };
        (errors, aligned, points)
    }

    /// Fits the parameters on `train` and reports on `validate` (or on `train`), calling
    /// `progress(iteration, loss)` as the fit proceeds. The measurement frame's translation,
    /// when fitted, starts at the mean offset between measured and predicted points.
    ///
    /// Errors: fewer measured coordinates than parameters, a recording with another number
    /// of tendons. (The module's example fits a recording.)
    ///
    /// ```
    /// use planners::calibration::{Calibration, CalibrationOptions, Recording};
    /// let c = Calibration::new(&cc_robot::presets::paper_robot(), &CalibrationOptions::default()).unwrap();
    /// let one = Recording { displacements: vec![vec![0.0; 8]], measured: vec![[0.0; 3]], patterns: vec![] };
    /// assert!(c.fit(&one, None, &mut |_, _| {}).unwrap_err().to_string().contains("cannot determine"));
    /// ```
    pub fn fit(
        &self,
        train: &Recording,
        validate: Option<&Recording>,
        progress: &mut dyn FnMut(usize, f64),
    ) -> Result<Report, CalibrationError> {
        let tendons = self.geometry.tendons.len();
        for data in std::iter::once(train).chain(validate) {
            if let Some(s) = data.displacements.iter().position(|d| d.len() != tendons) {
                return Err(CalibrationError::Input(format!(
                    "sample {} has {} displacements, the robot has {tendons} tendons",
                    s + 1,
                    data.displacements[s].len()
                )));
            }
        }
        if 3 * train.len() <= self.parameters.len() {
            return Err(CalibrationError::Input(format!(
                "{} samples ({} measured coordinates) cannot determine {} parameters",
                train.len(),
                3 * train.len(),
                self.parameters.len()
            )));
        }
        let mut x0: Vec<f64> = self.parameters.iter().map(|p| p.initial).collect();
        // start the translation at the mean offset
        let (before, _, points) = self.errors(&x0, train);
        let n = points.len() as f64;
        for (p, x) in self.parameters.iter().zip(x0.iter_mut()) {
            if let Slot::BaseTranslation(a) = p.slot {
                *x = points.iter().map(|(p, m)| m[a] - p[a]).sum::<f64>() / n;
            }
        }
        let bounds: Vec<[f64; 2]> = self.parameters.iter().map(|p| p.bounds).collect();
        let problem = Problem::new(self, train);
        let fitted =
            fit::levenberg_marquardt(&problem, &x0, &bounds, self.options.loss, self.options.max_iterations, progress);
        let (train_after, train_samples, train_points) = self.errors(&fitted.x, train);
        let (validate, sample_errors, points) = match validate {
            Some(v) => {
                let (b, _, _) = self.errors(&x0, v);
                let (a, s, p) = self.errors(&fitted.x, v);
                (Some((b, a)), s, p)
            }
            None => (None, train_samples, train_points),
        };
        let parameters = self
            .parameters
            .iter()
            .zip(fitted.x.iter().zip(&fitted.standard_errors))
            .map(|(p, (&value, &se))| Fitted { parameter: p.clone(), value, standard_error: se })
            .collect();
        Ok(Report {
            model: self.options.model,
            parameters,
            train_before: before,
            train: train_after,
            validate,
            iterations: fitted.iterations,
            converged: fitted.converged,
            sample_errors,
            points,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::fit::Residuals;
    use super::*;

    fn ftdcr() -> cc_robot::Chain {
        cc_robot::Chain::from_toml(include_str!("../../../cc-robot/robots/ftdcr_v4.toml")).unwrap()
    }

    #[test]
    fn the_parameter_jacobian_is_the_finite_difference_one() {
        for model in [MeasurementModel::Cc, MeasurementModel::CcSlack] {
            let groups: Vec<Group> = Group::ALL
                .map(|(g, _)| g)
                .into_iter()
                .filter(|g| model == MeasurementModel::CcSlack || *g != Group::Compliance)
                .collect();
            let options = CalibrationOptions { model, groups, marker: [0.5, -0.3, 8.0], ..Default::default() };
            let c = Calibration::new(&ftdcr(), &options).unwrap();
            let pulls = [
                vec![2.0, -1.0, 0.5, 1.0, 0.0, -3.0, 0.3, 2.5, -1.0],
                vec![-2.0, 3.0, 0.0, -1.0, 2.0, 1.0, 0.0, -2.0, 4.0],
            ];
            let data = Recording { displacements: pulls.to_vec(), measured: vec![[0.0; 3]; 2], patterns: vec![] };
            let problem = Problem::new(&c, &data);
            let mut x: Vec<f64> = c.parameters().iter().map(|p| p.initial).collect();
            // off the nominal values, so that no derivative vanishes by symmetry
            for (i, v) in x.iter_mut().enumerate() {
                let k = (i % 5) as f64 - 2.0;
                match c.parameters()[i].slot {
                    // a compliance stays positive
                    Slot::Compliance(_) => *v *= 1.0 + 0.1 * k,
                    _ => *v += 0.01 * k,
                }
            }
            let (_, jacobian) = problem.jacobian(&x);
            for col in 0..x.len() {
                let h = 1e-6;
                let (mut xp, mut xm) = (x.clone(), x.clone());
                xp[col] += h;
                xm[col] -= h;
                let (rp, rm) = (problem.residuals(&xp), problem.residuals(&xm));
                for row in 0..rp.len() {
                    let fd = (rp[row] - rm[row]) / (2.0 * h);
                    let ad = jacobian[(row, col)];
                    assert!(
                        (fd - ad).abs() <= 1e-5 * (1.0 + ad.abs()),
                        "{} {}: row {row}: AD {ad} vs FD {fd}",
                        model.name(),
                        c.parameters()[col].name
                    );
                }
            }
        }
    }
}
