//! Items used by the code that [`continuum_robot!`](crate::continuum_robot) expands to.
//! Not a stable API: use the generated types instead.
#![doc(hidden)]

pub use std::borrow::Cow;

pub use dq_core::{DualQuaternion, Scalar};

pub use crate::arc::{Arc, arc_pose_phi_delta, arc_pose_uv, twist_pose};
use crate::{Chain, Link, RobotError};

/// Length and finiteness check of a configuration.
#[inline]
pub fn check_configuration<S: Scalar>(q: &[S], dof: usize) -> Result<(), RobotError> {
    crate::kinematics::check_configuration(q, dof)
}

/// Builds a chain from parts the macro has validated at compile time (every check of
/// [`ChainBuilder::build`](crate::ChainBuilder::build) was made there, with spans).
#[must_use]
pub fn chain_from_validated_parts(
    name: &str,
    base: DualQuaternion<f64>,
    links: Vec<Link>,
    tool: DualQuaternion<f64>,
) -> Chain {
    Chain::from_validated_parts(name, base, links, tool)
}

/// The error a declaration with compile errors would return (never runs: the crate does
/// not compile).
#[must_use]
pub fn declaration_error() -> RobotError {
    RobotError::invalid("continuum_robot!", "the declaration has errors")
}
