//! Errors of the robot model.

use thiserror::Error;

/// What can be wrong with a robot description or with the input to a model.
///
/// ```
/// use cc_robot::{Kinematics, RobotError, presets};
/// let robot = presets::paper_robot();
/// let err = robot.position(&[0.1, 0.2]).unwrap_err();
/// assert_eq!(err, RobotError::WrongDof { expected: 4, got: 2 });
/// assert!(err.to_string().contains("4 coordinates"));
/// ```
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RobotError {
    /// A configuration vector of the wrong length.
    #[error("expected {expected} coordinates, got {got}")]
    WrongDof {
        /// The robot's number of coordinates.
        expected: usize,
        /// The number given.
        got: usize,
    },
    /// A NaN or infinite input.
    #[error("{what} must be finite, got {value}")]
    NonFinite {
        /// Which input.
        what: String,
        /// Its value.
        value: f64,
    },
    /// A description parameter outside its allowed range.
    #[error("{field}: {message}")]
    Invalid {
        /// The offending field, as a path (`links[1].tendons.radius`).
        field: String,
        /// What was wrong and what is allowed.
        message: String,
    },
    /// A tendon vector that does not match the layout.
    #[error("tendon input: {0}")]
    Tendons(String),
    /// A robot file that could not be read or parsed.
    #[error("robot file: {0}")]
    File(String),
}

impl RobotError {
    /// Shorthand for [`RobotError::Invalid`].
    ///
    /// ```
    /// let e = cc_robot::RobotError::invalid("length", "must be > 0 mm, got -1");
    /// assert_eq!(e.to_string(), "length: must be > 0 mm, got -1");
    /// ```
    #[must_use]
    pub fn invalid(field: impl Into<String>, message: impl Into<String>) -> Self {
        Self::Invalid { field: field.into(), message: message.into() }
    }
}

/// Checks that every coordinate is finite.
pub(crate) fn check_finite(q: &[f64], what: &str) -> Result<(), RobotError> {
    match q.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(RobotError::NonFinite { what: format!("{what}[{i}]"), value: q[i] }),
        None => Ok(()),
    }
}
