//! The one trait every kinematic model implements, with exact AD Jacobians for free.

use std::borrow::Cow;

use dq_core::{DualQuaternion, Scalar};
use nalgebra::{Matrix6xX, SMatrix};

use crate::jacobian;
use crate::{Chain, RobotError};

/// A forward-kinematics model of a continuum robot: the dual-quaternion [`Chain`], robots
/// declared with [`continuum_robot!`](crate::continuum_robot), and the DH and DH-Taylor
/// baselines ([`DhModel`](crate::DhModel)).
///
/// Implementors write [`pose`](Self::pose) once, generic over the scalar; the same code
/// then gives values (`f64`) and exact Jacobians (forward-mode AD), with no heap
/// allocation for chains of up to 32 coordinates.
///
/// ```
/// use cc_robot::{Kinematics, presets};
/// let robot = presets::paper_robot();
/// let q = [0.50077283_f64, 0.84570048, 1.037373, 0.63563323];
/// let p = robot.position(&q).unwrap();
/// assert!((p[0] - 369.8146).abs() < 1e-3);
/// let j = robot.geometric_jacobian(&q).unwrap(); // 6 x 4: [J_v; J_w]
/// assert_eq!(j.shape(), (6, 4));
/// ```
pub trait Kinematics {
    /// Number of coordinates.
    fn dof(&self) -> usize;

    /// The model's name: `dq`, `dh`, `dh-taylor`, or a declared robot's type name.
    fn model_name(&self) -> &str;

    /// The tip frame in the base frame, for coordinates `q` (length [`dof`](Self::dof)).
    ///
    /// Errors: [`RobotError::WrongDof`] for a wrong length, [`RobotError::NonFinite`] for NaN
    /// or infinite coordinates.
    fn pose<S: Scalar>(&self, q: &[S]) -> Result<DualQuaternion<S>, RobotError>;

    /// The tip position (mm) in the base frame. Models whose native output is a matrix
    /// override this to skip the conversion to a dual quaternion.
    fn position<S: Scalar>(&self, q: &[S]) -> Result<[S; 3], RobotError> {
        Ok(self.pose(q)?.translation())
    }

    /// The runtime description of the robot: sections, tendons, limits, coordinates.
    fn description(&self) -> Cow<'_, Chain>;

    /// The same model in singularity-free bending-vector coordinates, if this model is the
    /// dual-quaternion model of its description (solvers iterate there and convert back).
    /// The DH baselines return `None`: they exist only in `(phi, delta)`.
    fn bending_vector_model(&self) -> Option<Chain> {
        None
    }

    /// The geometric Jacobian `J = [J_v; J_w]` (6 x n, columns in the order of the
    /// coordinates): tip linear velocity over angular velocity, both in the base frame.
    /// Writes column `j` to `columns[j]` and returns the pose; no heap allocation for up to
    /// 32 coordinates.
    fn geometric_jacobian_into(&self, q: &[f64], columns: &mut [[f64; 6]]) -> Result<DualQuaternion<f64>, RobotError>
    where
        Self: Sized,
    {
        jacobian::geometric_into(self, q, columns)
    }

    /// The geometric Jacobian as a 6 x n nalgebra matrix.
    fn geometric_jacobian(&self, q: &[f64]) -> Result<Matrix6xX<f64>, RobotError>
    where
        Self: Sized,
    {
        let mut cols = vec![[0.0; 6]; q.len()];
        self.geometric_jacobian_into(q, &mut cols)?;
        Ok(Matrix6xX::from_fn(q.len(), |i, j| cols[j][i]))
    }

    /// The geometric Jacobian of a robot with a compile-time number of coordinates, in one
    /// AD pass with `N` tangents: no heap at all.
    fn geometric_jacobian_fixed<const N: usize>(
        &self,
        q: &[f64; N],
    ) -> Result<(DualQuaternion<f64>, SMatrix<f64, 6, N>), RobotError>
    where
        Self: Sized,
    {
        jacobian::geometric_fixed(self, q)
    }

    /// The 3 x n position Jacobian `d p / d q` (columns to `columns`); returns the position.
    fn position_jacobian_into(&self, q: &[f64], columns: &mut [[f64; 3]]) -> Result<[f64; 3], RobotError>
    where
        Self: Sized,
    {
        jacobian::position_into(self, q, columns)
    }

    /// The 8 x n dual-quaternion Jacobian `d x / d q` (the paper's Eq. 24-27 stacked:
    /// rows `rw, rx, ry, rz, dw, dx, dy, dz`); returns the pose.
    fn dual_quaternion_jacobian_into(
        &self,
        q: &[f64],
        columns: &mut [[f64; 8]],
    ) -> Result<DualQuaternion<f64>, RobotError>
    where
        Self: Sized,
    {
        jacobian::dual_quaternion_into(self, q, columns)
    }
}

/// Checks the length and finiteness of a configuration.
pub(crate) fn check_configuration<S: Scalar>(q: &[S], dof: usize) -> Result<(), RobotError> {
    if q.len() != dof {
        return Err(RobotError::WrongDof { expected: dof, got: q.len() });
    }
    match q.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(RobotError::NonFinite { what: format!("q[{i}]"), value: q[i].re() }),
        None => Ok(()),
    }
}
