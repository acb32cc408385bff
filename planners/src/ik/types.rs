//! Targets, options and results of inverse kinematics.

use std::time::Duration;

use dq_core::{DualQuaternion, Quaternion, vec3};

use crate::PlanError;

/// Where the tip should go: a position (mm), optionally an orientation, with weights.
///
/// ```
/// use planners::IkTarget;
/// let t = IkTarget::position([1.0, 2.0, 3.0]);
/// assert!(t.orientation.is_none());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct IkTarget {
    /// Target tip position (mm, base frame).
    pub position: [f64; 3],
    /// Target tip orientation (unit quaternion), if any.
    pub orientation: Option<Quaternion<f64>>,
    /// Weight of the orientation error (mm per rad) against the position error.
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
        Self { position, orientation: None, orientation_weight: 100.0 }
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
        Self { position: pose.translation(), orientation: Some(pose.real), orientation_weight: 100.0 }
    }

    /// Checks that the target is finite and the orientation a unit quaternion (to 1e-6).
    ///
    /// ```
    /// use planners::IkTarget;
    /// let mut t = IkTarget::position([0.0; 3]);
    /// t.orientation = Some(dq_core::Quaternion::new(2.0, 0.0, 0.0, 0.0));
    /// assert!(t.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<(), PlanError> {
        if self.position.iter().any(|v| !v.is_finite()) {
            return Err(PlanError::InvalidTarget {
                field: "position",
                message: format!("must be finite mm, got {:?}", self.position),
            });
        }
        if let Some(r) = self.orientation
            && (!r.is_finite() || (r.norm() - 1.0).abs() > 1e-6)
        {
            return Err(PlanError::InvalidTarget {
                field: "orientation",
                message: format!("must be a unit quaternion [w, x, y, z], got {:?} (norm {})", r.to_array(), r.norm()),
            });
        }
        if !(self.orientation_weight.is_finite() && self.orientation_weight > 0.0) {
            return Err(PlanError::InvalidTarget {
                field: "orientation weight",
                message: format!("must be positive (mm per rad), got {}", self.orientation_weight),
            });
        }
        Ok(())
    }

    /// `(position error in mm, orientation error in rad)` of a tip pose.
    ///
    /// ```
    /// use dq_core::DualQuaternion;
    /// let t = planners::IkTarget::position([0.0, 0.0, 3.0]);
    /// assert_eq!(t.errors(&DualQuaternion::from_translation([0.0, 4.0, 3.0])), (4.0, 0.0));
    /// ```
    #[must_use]
    pub fn errors(&self, pose: &DualQuaternion<f64>) -> (f64, f64) {
        let p = pose.translation();
        let dp = vec3::distance(self.position, p);
        let dr = match self.orientation {
            Some(r) => {
                let v = (r * pose.real.conj()).rotation_vector();
                vec3::norm(v)
            }
            None => 0.0,
        };
        (dp, dr)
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
}

impl Default for IkOptions {
    fn default() -> Self {
        Self { tolerance: None, orientation_tolerance: None, max_iterations: None, seed: 1, damping: 1e-3 }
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
    pub fn validate(&self) -> Result<(), crate::PlanError> {
        let bad = |name, message: String| Err(crate::PlanError::InvalidOption { name, message });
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
        Ok(())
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
