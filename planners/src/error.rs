//! Errors of the solvers and planners.

use cc_robot::{LimitViolation, RobotError};
use dq_core::DqError;
use thiserror::Error;

/// What can go wrong when solving or planning. An unreachable target is *not* an error:
/// the solver returns its closest configuration with `converged = false`.
///
/// ```
/// use planners::{IkTarget, PlanError};
/// let e = IkTarget::position([f64::NAN, 0.0, 0.0]).validate().unwrap_err();
/// assert!(matches!(e, PlanError::InvalidTarget { .. }));
/// ```
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum PlanError {
    /// The model rejected a configuration (wrong length, non-finite) or a description.
    #[error(transparent)]
    Robot(#[from] RobotError),
    /// An error of the algebra (a path between poses that cannot be interpolated).
    #[error(transparent)]
    Algebra(#[from] DqError),
    /// A NaN or infinite target, or a bad orientation or weight.
    #[error("invalid target {field}: {message}")]
    InvalidTarget {
        /// The part of the target (`position`, `orientation`, `orientation weight`).
        field: &'static str,
        /// What was wrong and what is allowed.
        message: String,
    },
    /// The start configuration is outside the robot's limits.
    #[error("the start configuration is outside the limits: {0}")]
    StartOutsideLimits(#[source] LimitViolation),

    /// The start does not keep the scene's margin.
    #[error(
        "the start configuration is {distance:.3} mm from obstacle {obstacle} ({kind}) at section {section}, s = {s:.3}, inside the scene's margin of {margin} mm"
    )]
    StartObstructed {
        /// The obstacle's index in the scene.
        obstacle: usize,
        /// Its kind.
        kind: &'static str,
        /// The section of the point.
        section: usize,
        /// The arc fraction of the point.
        s: f64,
        /// The point's distance (mm).
        distance: f64,
        /// The scene's margin (mm).
        margin: f64,
    },
    /// An option outside its allowed range.
    #[error("invalid option {name}: {message}")]
    InvalidOption {
        /// The option.
        name: &'static str,
        /// What is allowed.
        message: String,
    },
    /// The QP solver failed on a step (numerical trouble, not infeasibility of the target).
    #[error("the QP step failed: clarabel stopped with status {status}")]
    Qp {
        /// Clarabel's status or setup error.
        status: String,
    },
}
