//! What can go wrong in statics: a robot the models cannot describe, a bad load, or a solve
//! that did not converge.

use thiserror::Error;

/// An error of the statics models.
///
/// ```
/// let e = cc_robot::statics::StaticsError::TensionCount { expected: 6, got: 2 };
/// assert_eq!(e.to_string(), "the robot has 6 tendons, got 2 tensions");
/// ```
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum StaticsError {
    /// A section without mechanics (`youngs_modulus`, `backbone_radius`, `disks`, ...).
    #[error(
        "section `{section}` has no mechanics: statics needs `youngs_modulus`, `poisson` or `shear_modulus`, `backbone_radius` and `disks` on every section"
    )]
    NoMechanics {
        /// The section's name.
        section: String,
    },
    /// A robot the statics models do not describe.
    #[error("{0}")]
    Unsupported(String),
    /// Tensions for the wrong number of tendons.
    #[error("the robot has {expected} tendons, got {got} tensions")]
    TensionCount {
        /// Tendons of the robot (in the order of `ccrobot tendons`).
        expected: usize,
        /// Tensions given.
        got: usize,
    },
    /// A negative or non-finite tension.
    #[error("tension {index} = {value} N: tensions must be finite and at least 0 N (a tendon cannot push)")]
    Tension {
        /// The tendon (from 1).
        index: usize,
        /// The value given.
        value: f64,
    },
    /// A non-finite tip force or moment.
    #[error("the {what} must be finite, got {value:?}")]
    Load {
        /// `tip force (N)` or `tip moment (N mm)`.
        what: &'static str,
        /// The value given.
        value: [f64; 3],
    },
    /// The equations were not solved to the tolerance: no shape is returned.
    #[error(
        "the {model} model did not converge: residual {residual:e} after {iterations} Newton iterations (tolerance {tolerance:e})"
    )]
    NotConverged {
        /// `cc` or `cosserat`.
        model: &'static str,
        /// Newton iterations spent.
        iterations: usize,
        /// The smallest scaled residual reached.
        residual: f64,
        /// The tolerance asked for.
        tolerance: f64,
    },
}
