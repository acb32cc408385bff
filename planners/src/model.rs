//! A kinematic model chosen at run time (the CLI's `--model`).

use std::borrow::Cow;

use cc_robot::{Chain, ConfigurationSpace, DhModel, Kinematics, RobotError};
use dq_core::{DualQuaternion, Scalar};

/// Which model the CLI evaluates.
///
/// ```
/// assert_eq!(planners::ModelKind::parse("dh-taylor"), Some(planners::ModelKind::DhTaylor));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModelKind {
    /// The dual-quaternion chain.
    Dq,
    /// The literal DH baseline.
    Dh,
    /// The Taylor-expanded DH baseline.
    DhTaylor,
}

impl ModelKind {
    /// Every model, in the order of the paper's Table 1.
    pub const ALL: [ModelKind; 3] = [ModelKind::Dh, ModelKind::DhTaylor, ModelKind::Dq];

    /// `dq`, `dh`, `dh-taylor`.
    ///
    /// ```
    /// assert_eq!(planners::ModelKind::Dq.name(), "dq");
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Dq => "dq",
            Self::Dh => "dh",
            Self::DhTaylor => "dh-taylor",
        }
    }

    /// Parses a name.
    ///
    /// ```
    /// assert_eq!(planners::ModelKind::parse("matrix"), None);
    /// ```
    #[must_use]
    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// Any of the models, behind one [`Kinematics`] implementation.
///
/// ```
/// use cc_robot::{Kinematics, presets};
/// use planners::{AnyModel, ModelKind};
/// let m = AnyModel::new(&presets::paper_robot(), ModelKind::Dh, 4).unwrap();
/// assert_eq!(m.model_name(), "dh");
/// ```
#[derive(Debug, Clone)]
pub enum AnyModel {
    /// The dual-quaternion chain.
    Dq(Chain),
    /// A DH baseline.
    Dh(DhModel),
}

impl AnyModel {
    /// Builds the model of `chain` (`taylor_order` is used by `dh-taylor`).
    ///
    /// ```
    /// use planners::{AnyModel, ModelKind};
    /// assert!(AnyModel::new(&cc_robot::presets::paper_robot(), ModelKind::DhTaylor, 99).is_err());
    /// ```
    pub fn new(chain: &Chain, kind: ModelKind, taylor_order: u32) -> Result<Self, RobotError> {
        Ok(match kind {
            ModelKind::Dq => Self::Dq(chain.clone()),
            ModelKind::Dh => Self::Dh(DhModel::exact(chain)),
            ModelKind::DhTaylor => Self::Dh(DhModel::taylor(chain, taylor_order)?),
        })
    }
}

impl Kinematics for AnyModel {
    fn space(&self) -> &ConfigurationSpace {
        match self {
            Self::Dq(m) => m.space(),
            Self::Dh(m) => m.space(),
        }
    }

    fn model_name(&self) -> &str {
        match self {
            Self::Dq(m) => m.model_name(),
            Self::Dh(m) => m.model_name(),
        }
    }

    fn pose<S: Scalar>(&self, q: &[S]) -> Result<DualQuaternion<S>, RobotError> {
        match self {
            Self::Dq(m) => m.pose(q),
            Self::Dh(m) => m.pose(q),
        }
    }

    fn position<S: Scalar>(&self, q: &[S]) -> Result<[S; 3], RobotError> {
        match self {
            Self::Dq(m) => m.position(q),
            Self::Dh(m) => m.position(q),
        }
    }

    fn as_chain(&self) -> Option<&Chain> {
        match self {
            Self::Dq(m) => Some(m),
            Self::Dh(_) => None,
        }
    }

    fn has_bending_vector_form(&self) -> bool {
        match self {
            Self::Dq(m) => m.has_bending_vector_form(),
            Self::Dh(m) => m.has_bending_vector_form(),
        }
    }

    fn pose_bending_vector<S: Scalar>(&self, q: &[S]) -> Result<DualQuaternion<S>, RobotError> {
        match self {
            Self::Dq(m) => m.pose_bending_vector(q),
            Self::Dh(m) => m.pose_bending_vector(q),
        }
    }

    // the models' own Jacobians (a chain's arc-by-arc and O(n) section-by-section walks),
    // not the trait's default AD pass through this wrapper

    fn bending_vector_space(&self) -> Cow<'_, ConfigurationSpace> {
        match self {
            Self::Dq(m) => m.bending_vector_space(),
            Self::Dh(m) => m.bending_vector_space(),
        }
    }

    fn geometric_jacobian_into(&self, q: &[f64], columns: &mut [[f64; 6]]) -> Result<DualQuaternion<f64>, RobotError> {
        match self {
            Self::Dq(m) => m.geometric_jacobian_into(q, columns),
            Self::Dh(m) => m.geometric_jacobian_into(q, columns),
        }
    }

    fn position_jacobian_into(&self, q: &[f64], columns: &mut [[f64; 3]]) -> Result<[f64; 3], RobotError> {
        match self {
            Self::Dq(m) => m.position_jacobian_into(q, columns),
            Self::Dh(m) => m.position_jacobian_into(q, columns),
        }
    }

    fn dual_quaternion_jacobian_into(
        &self,
        q: &[f64],
        columns: &mut [[f64; 8]],
    ) -> Result<DualQuaternion<f64>, RobotError> {
        match self {
            Self::Dq(m) => m.dual_quaternion_jacobian_into(q, columns),
            Self::Dh(m) => m.dual_quaternion_jacobian_into(q, columns),
        }
    }
}
