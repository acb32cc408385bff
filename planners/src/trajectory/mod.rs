//! Quintic trajectory planning (the paper's Fig. 6).
//!
//! - [`quintic`]: the time scaling `s = 10 t^3 - 15 t^4 + 6 t^5` (zero velocity and
//!   acceleration at both ends).
//! - [`plan_joint_space`]: `q(t) = q0 + (q1 - q0) s(t/T)`, derivatives analytic.
//! - [`plan_task_space`]: the tip follows the dual-quaternion screw path from the start pose
//!   to the goal (ScLERP `x0 (x0* x1)^s`; for a position-only goal the straight line, which
//!   is the ScLERP of the translations), time-scaled by the quintic, as one motion: the
//!   integral of closed-loop IK `qd = S (J S)+ (xd + K e)` (RK4 with sub-steps), whose rates
//!   are reported with their exact time derivative
//!   `qdd = J+ (vd - Jd qd) + (I - J+ J) Jd^T y` (the last term, the derivative of `J+`, lies
//!   in the null space: it matters on redundant robots), `Jd` from the mixed second
//!   derivatives of the model (nested dual numbers): no finite differences. Where the task
//!   Jacobian loses rank (a position task at the straight configuration) `J+` has no
//!   derivative: the rates there are those of the pseudo-inverse at a singular point, and
//!   near it the true accelerations grow like `t^(-1/2)`.
//!
//! Owns the options and the quintic (this file), the points and trajectories (`points`), the
//! joint-space plan (`joint`), the task-space plan (`task`) along the screw path (`screw`) as
//! the integral of its rate law (`rates`: the minimum-norm law and its exact derivative;
//! `limits`: the limits that bind it). May use: `ik` (the velocity-level QP, the corrector
//! at a singular start), `error`, and the models of `cc-robot`.

use crate::error::PlanError;

mod detour;
mod joint;
mod limits;
mod points;
mod rates;
mod screw;
mod task;

pub use detour::{DETOUR_SLACK, DETOUR_WAYPOINTS};
pub use joint::plan_joint_space;
pub use points::{PlanFailure, Trajectory, TrajectoryPoint};
pub use task::{MAX_SUBSTEPS, plan_task_space};

/// Quintic time scaling on `t in [0, 1]`: `(s, ds/dt, d2s/dt2)`.
///
/// ```
/// let (s, v, a) = planners::trajectory::quintic(0.5);
/// assert_eq!((s, v), (0.5, 1.875));
/// assert_eq!(a, 0.0);
/// assert_eq!(planners::trajectory::quintic(1.0), (1.0, 0.0, 0.0));
/// ```
#[must_use]
pub fn quintic(t: f64) -> (f64, f64, f64) {
    let t = t.clamp(0.0, 1.0);
    let (t2, t3) = (t * t, t * t * t);
    (t3 * (10.0 - 15.0 * t + 6.0 * t2), 30.0 * t2 * (1.0 - 2.0 * t + t2), 60.0 * t * (1.0 - 3.0 * t + 2.0 * t2))
}

/// Settings of a planned trajectory.
///
/// ```
/// let o = planners::trajectory::PlanOptions::default();
/// assert_eq!((o.steps, o.duration, o.tolerance, o.gain), (50, 1.0, 1e-6, 50.0));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PlanOptions {
    /// Number of trajectory points, both ends included (the paper: 50).
    pub steps: usize,
    /// Duration (s) of the motion.
    pub duration: f64,
    /// How far (mm) the tip may be from the task-space path at a reported point; the
    /// integration takes sub-steps until it is within.
    pub tolerance: f64,
    /// The same for the orientation (rad), for pose and pointing targets.
    pub orientation_tolerance: f64,
    /// The closed-loop gain of a task-space plan, per duration: the rate law pulls the tip
    /// back to the path with `K = gain / duration` (1/s).
    pub gain: f64,
    /// Obstacles every point keeps clear of by the scene's margin (checked at ten times the
    /// scene's sample density); a task-space plan whose straight path is blocked takes the
    /// controller's way around them (see `DETOUR_SLACK`).
    pub scene: Option<cc_robot::Scene>,
}

impl Default for PlanOptions {
    fn default() -> Self {
        Self { steps: 50, duration: 1.0, tolerance: 1e-6, orientation_tolerance: 1e-6, gain: 50.0, scene: None }
    }
}

/// Most points a plan may have (a larger request is refused before anything is allocated).
pub const MAX_STEPS: usize = 1_000_000;

/// The shortest duration of a plan (s): rates and accelerations divide by it and its square.
pub const MIN_DURATION: f64 = 1e-6;
/// The longest duration of a plan (s), a bit over 31 years.
pub const MAX_DURATION: f64 = 1e9;
/// The largest closed-loop gain (per duration); more needs more sub-steps than it helps.
pub const MAX_GAIN: f64 = 1e4;

fn check(options: &PlanOptions) -> Result<(), PlanError> {
    if !(2..=MAX_STEPS).contains(&options.steps) {
        return Err(PlanError::InvalidOption {
            name: "steps",
            message: format!("needs 2 to {MAX_STEPS} points, got {}", options.steps),
        });
    }
    // the duration's square divides accelerations: it must stay a normal number
    if !(options.duration.is_finite() && options.duration >= MIN_DURATION && options.duration <= MAX_DURATION) {
        return Err(PlanError::InvalidOption {
            name: "duration",
            message: format!("must be {MIN_DURATION:e} to {MAX_DURATION:e} s, got {}", options.duration),
        });
    }
    for (name, value, unit) in
        [("tolerance", options.tolerance, "mm"), ("orientation tolerance", options.orientation_tolerance, "rad")]
    {
        if !(value.is_finite() && value > 0.0) {
            return Err(PlanError::InvalidOption {
                name,
                message: format!("must be a positive number of {unit}, got {value}"),
            });
        }
    }
    if !(options.gain.is_finite() && options.gain > 0.0 && options.gain <= MAX_GAIN) {
        return Err(PlanError::InvalidOption {
            name: "gain",
            message: format!("must be positive and at most {MAX_GAIN} (per duration), got {}", options.gain),
        });
    }
    Ok(())
}
