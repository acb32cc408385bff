//! Errors of the solvers and planners.

use cc_robot::RobotError;
use thiserror::Error;

/// What can go wrong when solving or planning. An unreachable target is *not* an error:
/// the solver returns its closest configuration with `converged = false`.
///
/// ```
/// use planners::{IkTarget, PlanError};
/// let e = IkTarget::position([f64::NAN, 0.0, 0.0]).validate().unwrap_err();
/// assert!(matches!(e, PlanError::InvalidTarget(_)));
/// ```
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlanError {
    /// The model rejected a configuration or description.
    #[error(transparent)]
    Robot(#[from] RobotError),
    /// A NaN or infinite target, or a bad orientation or weight.
    #[error("invalid target: {0}")]
    InvalidTarget(String),
    /// The start configuration is outside the robot's limits.
    #[error("start configuration outside the limits: {0}")]
    StartOutsideLimits(String),
    /// An option outside its allowed range.
    #[error("invalid option {name}: {message}")]
    InvalidOption {
        /// The option.
        name: &'static str,
        /// What is allowed.
        message: String,
    },
    /// The QP solver failed on a step (numerical trouble, not infeasibility of the target).
    #[error("the QP step failed: {0}")]
    Qp(String),
    /// Writing an output file failed.
    #[error("cannot write {path}: {message}")]
    Output {
        /// The path.
        path: String,
        /// Why.
        message: String,
    },
}
