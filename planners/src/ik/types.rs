//! Targets, options and results of inverse kinematics.

use std::time::Duration;

use dq_core::{DualQuaternion, Quaternion, vec3};

use crate::error::PlanError;

/// Where the tip should go: a position (mm), and optionally an orientation (full pose) or a
/// pointing direction of the tool axis (its z axis; the rotation about it is free), with
/// weights.
///
/// ```
/// use planners::IkTarget;
/// let t = IkTarget::position([1.0, 2.0, 3.0]);
/// assert!(t.orientation.is_none() && t.direction.is_none());
/// let d = IkTarget::pointing([0.0, 0.0, 900.0], [0.0, 3.0, 4.0]).unwrap();
/// assert_eq!(d.direction, Some([0.0, 0.6, 0.8]));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct IkTarget {
    /// Target tip position (mm, base frame).
    pub position: [f64; 3],
    /// Target tip orientation (unit quaternion), if any.
    pub orientation: Option<Quaternion<f64>>,
    /// Target direction of the tool's z axis (unit vector, base frame), if any; excludes
    /// `orientation`.
    pub direction: Option<[f64; 3]>,
    /// Weight of the position error (dimensionless, default 1) in the solvers' least squares.
    pub position_weight: f64,
    /// Weight of the orientation or direction error (mm per rad, default 100) against the
    /// position error.
    pub orientation_weight: f64,
}

impl IkTarget {
    /// A position-only target.
    ///
    /// ```
    /// assert_eq!(planners::IkTarget::position([0.0, 0.0, 1.0]).position[2], 1.0);
    /// ```
    #[must_use]
    pub fn position(position: [f64; 3]) -> Self {
        Self { position, orientation: None, direction: None, position_weight: 1.0, orientation_weight: 100.0 }
    }

    /// A full-pose target (orientation normalised on validation).
    ///
    /// ```
    /// use dq_core::DualQuaternion;
    /// let t = planners::IkTarget::pose(&DualQuaternion::from_translation([0.0, 0.0, 900.0]));
    /// assert!(t.orientation.is_some());
    /// ```
    #[must_use]
    pub fn pose(pose: &DualQuaternion<f64>) -> Self {
        Self { orientation: Some(pose.real), ..Self::position(pose.translation()) }
    }

    /// A position with a pointing direction of the tool's z axis (normalised here); the
    /// rotation about that axis is free.
    ///
    /// Errors: a direction that is zero or not finite.
    ///
    /// ```
    /// assert!(planners::IkTarget::pointing([0.0; 3], [0.0; 3]).is_err());
    /// ```
    pub fn pointing(position: [f64; 3], direction: [f64; 3]) -> Result<Self, PlanError> {
        let n = vec3::norm(direction);
        if !(n.is_finite() && n > 0.0) {
            return Err(PlanError::InvalidTarget {
                field: "direction",
                message: format!("must be a finite, non-zero vector, got {direction:?}"),
            });
        }
        Ok(Self { direction: Some(direction.map(|c| c / n)), ..Self::position(position) })
    }

    /// The same target with weights on the position (dimensionless) and orientation or
    /// direction errors (mm per rad).
    ///
    /// ```
    /// let t = planners::IkTarget::position([0.0; 3]).with_weights(2.0, 50.0);
    /// assert_eq!((t.position_weight, t.orientation_weight), (2.0, 50.0));
    /// ```
    #[must_use]
    pub fn with_weights(self, position: f64, orientation: f64) -> Self {
        Self { position_weight: position, orientation_weight: orientation, ..self }
    }

    /// Checks that the target is finite, the orientation a unit quaternion and the direction
    /// a unit vector (to 1e-6), not both given, and the weights positive.
    ///
    /// ```
    /// use planners::IkTarget;
    /// let mut t = IkTarget::position([0.0; 3]);
    /// t.orientation = Some(dq_core::Quaternion::new(2.0, 0.0, 0.0, 0.0));
    /// assert!(t.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<(), PlanError> {
        let bad = |field, message| Err(PlanError::InvalidTarget { field, message });
        if self.position.iter().any(|v| !v.is_finite()) {
            return bad("position", format!("must be finite mm, got {:?}", self.position));
        }
        if let Some(r) = self.orientation
            && (!r.is_finite() || (r.norm() - 1.0).abs() > 1e-6)
        {
            return bad(
                "orientation",
                format!("must be a unit quaternion [w, x, y, z], got {:?} (norm {})", r.to_array(), r.norm()),
            );
        }
        if let Some(d) = self.direction {
            if self.orientation.is_some() {
                return bad("direction", "a target has an orientation or a direction, not both".into());
            }
            let n = vec3::norm(d);
            if !(n.is_finite() && (n - 1.0).abs() <= 1e-6) {
                return bad("direction", format!("must be a unit vector, got {d:?} (norm {n})"));
            }
        }
        for (field, w, unit) in [
            ("position weight", self.position_weight, ""),
            ("orientation weight", self.orientation_weight, " (mm per rad)"),
        ] {
            if !(w.is_finite() && w > 0.0) {
                return bad(field, format!("must be positive{unit}, got {w}"));
            }
        }
        Ok(())
    }

    /// `(position error in mm, orientation error in rad)` of a tip pose; for a direction
    /// target, the angle between the tool's z axis and the direction.
    ///
    /// ```
    /// use dq_core::DualQuaternion;
    /// let t = planners::IkTarget::position([0.0, 0.0, 3.0]);
    /// assert_eq!(t.errors(&DualQuaternion::from_translation([0.0, 4.0, 3.0])), (4.0, 0.0));
    /// let d = planners::IkTarget::pointing([0.0; 3], [1.0, 0.0, 0.0]).unwrap();
    /// assert!((d.errors(&DualQuaternion::identity()).1 - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn errors(&self, pose: &DualQuaternion<f64>) -> (f64, f64) {
        let p = pose.translation();
        let dp = vec3::distance(self.position, p);
        let dr = match (self.orientation, self.direction) {
            (Some(r), _) => vec3::norm((r * pose.real.conj()).rotation_vector()),
            (None, Some(d)) => vec3::norm(pointing_error(&pose.real, d)),
            (None, None) => 0.0,
        };
        (dp, dr)
    }
}

/// The rotation vector (rad) of the shortest rotation that turns the tool's z axis (of
/// rotation `r`) onto the unit direction `d`: perpendicular to both, as long as the angle.
/// When they are opposite, it turns about the tool's x axis.
pub(crate) fn pointing_error(r: &Quaternion<f64>, d: [f64; 3]) -> [f64; 3] {
    let z = r.rotate([0.0, 0.0, 1.0]);
    let axis = vec3::cross(z, d);
    let (sin, cos) = (vec3::norm(axis), vec3::dot(z, d));
    let angle = sin.atan2(cos);
    if sin > 0.0 {
        axis.map(|c| c * angle / sin)
    } else if cos >= 0.0 {
        [0.0; 3]
    } else {
        r.rotate([1.0, 0.0, 0.0]).map(|c| c * angle)
    }
}

/// Which solver.
///
/// ```
/// assert_eq!(planners::Solver::parse("qp"), Some(planners::Solver::Qp));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Solver {
    /// The paper's pseudo-inverse iteration (Eq. 36).
    Pinv,
    /// Damped least squares (Levenberg-Marquardt).
    Dls,
    /// A clarabel QP per step, under the limits.
    Qp,
    /// Genetic algorithm.
    Ga,
    /// Simulated annealing.
    Sa,
    /// Particle swarm optimisation.
    Pso,
}

impl Solver {
    /// Every solver.
    pub const ALL: [Solver; 6] = [Solver::Pinv, Solver::Dls, Solver::Qp, Solver::Ga, Solver::Sa, Solver::Pso];

    /// The name used on the command line.
    ///
    /// ```
    /// assert_eq!(planners::Solver::Pso.name(), "pso");
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Pinv => "pinv",
            Self::Dls => "dls",
            Self::Qp => "qp",
            Self::Ga => "ga",
            Self::Sa => "sa",
            Self::Pso => "pso",
        }
    }

    /// Parses a name (`pinv`, `dls`, `qp`, `ga`, `sa`, `pso`).
    ///
    /// ```
    /// assert_eq!(planners::Solver::parse("newton"), None);
    /// ```
    #[must_use]
    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }

    /// `true` for the gradient-based solvers (pinv, dls, qp).
    ///
    /// ```
    /// assert!(planners::Solver::Dls.is_gradient_based());
    /// ```
    #[must_use]
    pub fn is_gradient_based(self) -> bool {
        matches!(self, Self::Pinv | Self::Dls | Self::Qp)
    }
}

/// Solver settings. Tolerances default per solver: 1e-9 mm (and 1e-9 rad) for the gradient
/// solvers, 1e-2 mm (1e-3 rad) for the metaheuristics, which are baselines.
///
/// ```
/// let o = planners::IkOptions::default();
/// assert_eq!(o.tolerance_for(planners::Solver::Pinv), 1e-9);
/// assert_eq!(o.tolerance_for(planners::Solver::Ga), 1e-2);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct IkOptions {
    /// Position tolerance (mm); `None` for the solver's default.
    pub tolerance: Option<f64>,
    /// Orientation tolerance (rad); `None` for the solver's default.
    pub orientation_tolerance: Option<f64>,
    /// Iteration limit (`None`: 100 for pinv/dls/qp, 3000 GA generations, 60000 SA steps, 3000 PSO iterations).
    pub max_iterations: Option<usize>,
    /// Seed of the metaheuristics.
    pub seed: u64,
    /// Initial Levenberg-Marquardt damping (relative to the mean of `diag(J J^T)`).
    pub damping: f64,
    /// Obstacles the whole backbone keeps clear of, by the scene's margin (the QP solver
    /// only: the others refuse a scene).
    pub scene: Option<cc_robot::Scene>,
    /// The gain `eta` in `(0, 1]` of the clearance inequality `J_d dq >= -eta (d - margin)`.
    pub clearance_gain: f64,
    /// Pairs within this distance (mm) of the margin add an inequality to the step.
    pub influence: f64,
}

impl Default for IkOptions {
    fn default() -> Self {
        Self {
            tolerance: None,
            orientation_tolerance: None,
            max_iterations: None,
            seed: 1,
            damping: 1e-3,
            scene: None,
            clearance_gain: super::clearance::DEFAULT_CLEARANCE_GAIN,
            influence: super::clearance::DEFAULT_INFLUENCE,
        }
    }
}

impl IkOptions {
    /// The position tolerance used by `solver` (mm).
    ///
    /// ```
    /// let o = planners::IkOptions { tolerance: Some(1e-6), ..Default::default() };
    /// assert_eq!(o.tolerance_for(planners::Solver::Sa), 1e-6);
    /// ```
    #[must_use]
    pub fn tolerance_for(&self, solver: Solver) -> f64 {
        self.tolerance.unwrap_or(if solver.is_gradient_based() { 1e-9 } else { 1e-2 })
    }

    /// The orientation tolerance used by `solver` (rad).
    ///
    /// ```
    /// assert_eq!(planners::IkOptions::default().orientation_tolerance_for(planners::Solver::Qp), 1e-9);
    /// ```
    #[must_use]
    pub fn orientation_tolerance_for(&self, solver: Solver) -> f64 {
        self.orientation_tolerance.unwrap_or(if solver.is_gradient_based() { 1e-9 } else { 1e-3 })
    }

    /// The iteration limit used by `solver`.
    ///
    /// ```
    /// assert_eq!(planners::IkOptions::default().max_iterations_for(planners::Solver::Pinv), 100);
    /// ```
    #[must_use]
    pub fn max_iterations_for(&self, solver: Solver) -> usize {
        self.max_iterations.unwrap_or(match solver {
            Solver::Pinv | Solver::Dls | Solver::Qp => 100,
            Solver::Ga | Solver::Pso => 3000,
            Solver::Sa => 60_000,
        })
    }

    /// Checks the options.
    ///
    /// ```
    /// let o = planners::IkOptions { tolerance: Some(-1.0), ..Default::default() };
    /// assert!(o.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<(), crate::error::PlanError> {
        let bad = |name, message: String| Err(crate::error::PlanError::InvalidOption { name, message });
        if let Some(t) = self.tolerance
            && !(t.is_finite() && t > 0.0)
        {
            return bad("tolerance", format!("must be a positive number of mm, got {t}"));
        }
        if let Some(t) = self.orientation_tolerance
            && !(t.is_finite() && t > 0.0)
        {
            return bad("orientation tolerance", format!("must be a positive number of rad, got {t}"));
        }
        if self.max_iterations == Some(0) {
            return bad("max iterations", "must be at least 1".into());
        }
        if !(self.damping.is_finite() && self.damping > 0.0) {
            return bad("damping", format!("must be positive, got {}", self.damping));
        }
        super::clearance::check_settings(self.clearance_gain, self.influence)
    }
}

/// Why an IK solve stopped.
///
/// ```
/// assert_eq!(planners::StopReason::LimitsActive.name(), "limits_active");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    /// Every tolerance met, inside every limit.
    Converged,
    /// No more progress (the error stopped decreasing: a local minimum, or an unreachable
    /// target) with no limit holding the solve. An unconstrained solver (pinv, dls) may stall
    /// outside the limits, which it does not know: [`IkResult::violation`] then says where.
    Stalled,
    /// The iteration limit was reached while the error was still decreasing.
    MaxIterations,
    /// The limits stop the solve: it stalled inside every limit with one active (on its
    /// boundary), or an unconstrained solver (pinv, dls) met the tolerances only outside the
    /// limits (see [`IkResult::violation`]).
    LimitsActive,
    /// An obstacle of the scene stops the solve: it ended short of the target with a sample
    /// point on the margin ([`IkResult::nearest`] names the obstacle and the point).
    Obstructed,
}

impl StopReason {
    /// The name in the CLI's JSON (`"stop"`): `converged`, `stalled`, `max_iterations`,
    /// `limits_active`, `obstructed`.
    ///
    /// ```
    /// assert_eq!(planners::StopReason::MaxIterations.name(), "max_iterations");
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Converged => "converged",
            Self::Stalled => "stalled",
            Self::MaxIterations => "max_iterations",
            Self::LimitsActive => "limits_active",
            Self::Obstructed => "obstructed",
        }
    }
}

/// The outcome of an IK solve.
///
/// ```
/// use cc_robot::presets;
/// use planners::{IkOptions, IkTarget, Solver, solve};
/// let r = solve(&presets::paper_robot(), &IkTarget::position([0.0, 0.0, 960.0]), None, Solver::Dls, &IkOptions::default()).unwrap();
/// assert_eq!(r.iterations, 0); // already there
/// assert!(r.converged && r.within_limits());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct IkResult {
    /// The configuration, in the model's coordinates.
    pub q: Vec<f64>,
    /// The tip position it reaches, as the model computes it (mm).
    pub position: [f64; 3],
    /// The tip pose, as the model computes it.
    pub pose: DualQuaternion<f64>,
    /// Distance from the target position (mm).
    pub position_error: f64,
    /// Angle from the target orientation (rad; 0 for position targets).
    pub orientation_error: f64,
    /// Iterations (generations for GA, steps for SA).
    pub iterations: usize,
    /// Whether the tolerances were met *and* `q` lies inside every limit (an unconstrained
    /// solver can reach the target outside them: that is not converged).
    pub converged: bool,
    /// The first limit `q` breaks (box, bending disc, tendon travel), if any.
    pub violation: Option<cc_robot::LimitViolation>,
    /// Why the solve stopped; [`StopReason::Converged`] exactly when `converged`.
    pub stop: StopReason,
    /// With a scene: the sample point nearest to an obstacle at `q` (its distance in mm, the
    /// margin not subtracted); `converged` implies it keeps the margin.
    pub nearest: Option<cc_robot::PairDistance<f64>>,
    /// The solver used.
    pub solver: Solver,
    /// Wall time of the solve.
    pub time: Duration,
}

impl IkResult {
    /// `true` when `q` lies inside every limit of the model.
    ///
    /// ```
    /// use cc_robot::presets;
    /// use planners::{IkOptions, IkTarget, Solver, solve};
    /// // pinv ignores limits: with phi limited to 0.3 rad it reaches P2 outside them
    /// let section = presets::paper_robot().sections().next().unwrap().with_max_bending(0.3).unwrap();
    /// let robot = cc_robot::Chain::builder("tight").section(section.clone()).section(section.with_name("b").unwrap()).build().unwrap();
    /// let r = solve(&robot, &IkTarget::position([100.0, 50.0, 900.0]), None, Solver::Pinv, &IkOptions::default()).unwrap();
    /// assert!(r.position_error < 1e-6 && !r.within_limits() && !r.converged);
    /// ```
    #[must_use]
    pub fn within_limits(&self) -> bool {
        self.violation.is_none()
    }
}
