//! Errors of the algebra.

use thiserror::Error;

/// What can go wrong in an algebraic operation on user data.
///
/// ```
/// use dq_core::{DqError, Quaternion};
/// let zero = Quaternion::<f64>::zero();
/// assert_eq!(zero.try_normalize(), Err(DqError::ZeroNorm));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum DqError {
    /// Normalising or inverting a (dual) quaternion whose real part has zero norm.
    #[error("the quaternion has zero norm: it cannot be normalised or inverted")]
    ZeroNorm,
    /// The logarithm of a negative real quaternion has no unique axis.
    #[error("the logarithm of a negative real quaternion is not unique (any axis of a half turn)")]
    LogOfNegativeReal,
    /// An operation defined only for unit dual quaternions got another one.
    #[error("expected a unit dual quaternion (|real| = 1, real . dual = 0), got norm deviation {deviation:e}")]
    NotUnit {
        /// How far the input is from the unit condition.
        deviation: f64,
    },
    /// A 4x4 matrix that is not a rigid transform (orthonormal rotation, last row 0 0 0 1).
    #[error("the matrix is not a rigid transform: {reason}")]
    NotRigid {
        /// What is wrong with it.
        reason: &'static str,
    },
    /// A value that must be finite is NaN or infinite.
    #[error("non-finite input: {what}")]
    NonFinite {
        /// Which input was not finite.
        what: &'static str,
    },
}
