//! A model seen in bending-vector coordinates, where it is analytic at straight.

use std::borrow::Cow;

use dq_core::{DualQuaternion, Scalar};

use crate::error::RobotError;
use crate::kinematics::Kinematics;
use crate::model::Coordinates;
use crate::space::ConfigurationSpace;

/// A model with every section read in `(u, v)`, evaluated by the model's own
/// [`pose_bending_vector`](Kinematics::pose_bending_vector) (a macro robot's generated code,
/// a chain's own fold). The gradient solvers iterate here: in `(phi, delta)` the Jacobian
/// loses the `delta` columns at the straight configuration, in `(u, v)` it does not.
///
/// ```
/// use cc_robot::{InBendingVector, Kinematics, presets};
/// let robot = presets::paper_robot();
/// let uv = InBendingVector::new(&robot).unwrap();
/// assert_eq!(uv.space().labels()[0], "u1");
/// let q = uv.from_model(&[0.5, 0.0, 0.0, 0.0]).unwrap();
/// assert_eq!(uv.pose(&q).unwrap(), robot.pose(&[0.5, 0.0, 0.0, 0.0]).unwrap());
/// assert!(InBendingVector::new(&cc_robot::DhModel::exact(&robot)).is_none());
/// ```
#[derive(Debug, Clone)]
pub struct InBendingVector<'a, K> {
    model: &'a K,
    space: Cow<'a, ConfigurationSpace>,
}

impl<'a, K: Kinematics> InBendingVector<'a, K> {
    /// The model in `(u, v)`, if it has that form.
    #[must_use]
    pub fn new(model: &'a K) -> Option<Self> {
        model.has_bending_vector_form().then(|| Self { model, space: model.bending_vector_space() })
    }

    /// The wrapped model.
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// assert_eq!(cc_robot::InBendingVector::new(&robot).unwrap().model(), &robot);
    /// ```
    #[must_use]
    pub fn model(&self) -> &'a K {
        self.model
    }

    /// A configuration of the model in `(u, v)` coordinates.
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// let uv = cc_robot::InBendingVector::new(&robot).unwrap();
    /// assert_eq!(uv.from_model(&[2.0, 0.0, 0.0, 0.0]).unwrap(), vec![2.0, 0.0, 0.0, 0.0]);
    /// ```
    pub fn from_model(&self, q: &[f64]) -> Result<Vec<f64>, RobotError> {
        self.model.space().convert(q, &self.space)
    }

    /// A `(u, v)` configuration in the model's own coordinates.
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// let uv = cc_robot::InBendingVector::new(&robot).unwrap();
    /// let q = uv.to_model(&[0.0, 2.0, 0.0, 0.0]).unwrap();
    /// assert!((q[0] - 2.0).abs() < 1e-15 && (q[1] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// ```
    pub fn to_model(&self, q: &[f64]) -> Result<Vec<f64>, RobotError> {
        self.space.convert(q, self.model.space())
    }
}

/// Every section read in bending-vector coordinates.
const UV: Option<Coordinates> = Some(Coordinates::BendingVector);

impl<K: Kinematics> Kinematics for InBendingVector<'_, K> {
    fn model_name(&self) -> &str {
        self.model.model_name()
    }

    fn space(&self) -> &ConfigurationSpace {
        &self.space
    }

    #[inline]
    fn pose<S: Scalar>(&self, q: &[S]) -> Result<DualQuaternion<S>, RobotError> {
        self.model.pose_bending_vector(q)
    }

    fn has_bending_vector_form(&self) -> bool {
        true
    }

    #[inline]
    fn pose_bending_vector<S: Scalar>(&self, q: &[S]) -> Result<DualQuaternion<S>, RobotError> {
        self.model.pose_bending_vector(q)
    }

    /// A chain's or declared robot's (`as_chain`) as the chain computes its own (plain chains
    /// arc by arc); other models by forward AD.
    fn geometric_jacobian_into(&self, q: &[f64], columns: &mut [[f64; 6]]) -> Result<DualQuaternion<f64>, RobotError> {
        match self.model.as_chain().map(|c| c.plain_geometric_into(q, columns, UV)).transpose()?.flatten() {
            Some(x) => Ok(x),
            None => crate::kinematics::ad::geometric_into(self, q, columns),
        }
    }

    /// As [`geometric_jacobian_into`](Self::geometric_jacobian_into), position rows.
    fn position_jacobian_into(&self, q: &[f64], columns: &mut [[f64; 3]]) -> Result<[f64; 3], RobotError> {
        match self.model.as_chain().map(|c| c.plain_position_into(q, columns, UV)).transpose()?.flatten() {
            Some(p) => Ok(p),
            None => crate::kinematics::ad::position_into(self, q, columns),
        }
    }

    /// As [`geometric_jacobian_into`](Self::geometric_jacobian_into), the 8 rows of `d x / d q`.
    fn dual_quaternion_jacobian_into(
        &self,
        q: &[f64],
        columns: &mut [[f64; 8]],
    ) -> Result<DualQuaternion<f64>, RobotError> {
        match self.model.as_chain().map(|c| c.plain_dual_quaternion_into(q, columns, UV)).transpose()?.flatten() {
            Some(x) => Ok(x),
            None => crate::kinematics::ad::dual_quaternion_into(self, q, columns),
        }
    }
}
