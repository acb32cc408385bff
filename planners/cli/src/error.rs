//! Errors of the application: the libraries' errors, and files it could not write.

use cc_robot::RobotError;
use planners::PlanError;
use thiserror::Error;

/// What can go wrong in the application.
///
/// ```
/// let e = ccrobot::AppError::Output { path: "out/x.png".into(), message: "disk full".into() };
/// assert_eq!(e.to_string(), "cannot write out/x.png: disk full");
/// ```
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum AppError {
    /// A solver or planner failed.
    #[error(transparent)]
    Plan(#[from] PlanError),
    /// The model rejected its input.
    #[error(transparent)]
    Robot(#[from] RobotError),
    /// A statics model rejected its input or did not converge.
    #[error(transparent)]
    Statics(#[from] cc_robot::statics::StaticsError),
    /// A scene rejected its obstacles.
    #[error(transparent)]
    Scene(#[from] cc_robot::SceneError),
    /// Input that does not fit (a plan for another robot, say); the message says what.
    #[error("{0}")]
    Input(String),
    /// A scenario the reproduction plans did not come out as it must (a plan around an
    /// obstacle failed).
    #[error("{0}")]
    Scenario(String),
    /// A reference data file that does not read as documented.
    #[error("{0}")]
    Data(String),
    /// Writing an output file or drawing a figure failed.
    #[error("cannot write {path}: {message}")]
    Output {
        /// The path.
        path: String,
        /// Why.
        message: String,
    },
}
