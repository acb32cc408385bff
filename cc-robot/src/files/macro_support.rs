//! Items used by the code that [`continuum_robot!`](crate::continuum_robot) expands to.
//! Not a stable API: use the generated types instead.
#![doc(hidden)]

pub use std::sync::LazyLock;

pub use cc_description::{
    Coordinates, DhRow, JointMotion, JointPlacement, JointSpec, LinkSpec, Mechanics, PoseSpec, RobotSpec, Routing,
    SectionSpec, TendonLayout,
};
pub use dq_core::{DualQuaternion, Scalar};

use crate::chain::Chain;
use crate::error::RobotError;
pub use crate::model::arc::{ArcPose, twist_pose};
pub use crate::model::joint::{prismatic, revolute};
use crate::space::ConfigurationSpace;

/// Length and finiteness check of a configuration.
#[inline]
pub fn check_configuration<S: Scalar>(q: &[S], dof: usize) -> Result<(), RobotError> {
    crate::error::check_configuration(q, dof)
}

/// The chain of a description that the macro validated at compile time (with the same
/// rules of `cc-description`, reported with spans).
#[must_use]
pub fn chain_from_validated(spec: RobotSpec) -> Chain {
    Chain::from_valid_spec(spec)
}

/// The configuration space of a description that the macro validated at compile time.
#[must_use]
pub fn space_from_validated(spec: &RobotSpec) -> ConfigurationSpace {
    ConfigurationSpace::new(spec)
}

/// The error a declaration with compile errors would return (never runs: the crate does
/// not compile).
#[must_use]
pub fn declaration_error() -> RobotError {
    cc_description::DescriptionError::new("continuum_robot!", "the declaration has errors").into()
}

/// The space of no coordinates (the type a declaration with errors still emits).
#[must_use]
pub fn empty_space() -> &'static ConfigurationSpace {
    static EMPTY: LazyLock<ConfigurationSpace> = LazyLock::new(|| {
        ConfigurationSpace::new(&RobotSpec {
            name: String::new(),
            base: PoseSpec::IDENTITY,
            links: Vec::new(),
            tool: PoseSpec::IDENTITY,
        })
    });
    &EMPTY
}
