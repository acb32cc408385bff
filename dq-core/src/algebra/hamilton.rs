//! The 8x8 Hamilton (left- and right-product) matrices: `a b = H+(a) vec(b) = H-(b) vec(a)`,
//! `vec` = `[rw, rx, ry, rz, dw, dx, dy, dz]`.

use nalgebra::{SMatrix, SVector};

use crate::algebra::{DualQuaternion, Quaternion};
use crate::scalar::Scalar;

/// An 8x8 matrix over the scalar.
pub type Matrix8<S> = SMatrix<S, 8, 8>;
/// An 8-vector over the scalar.
pub type Vector8<S> = SVector<S, 8>;

/// `H+(q)` of a quaternion: `q p = H+(q) p`.
#[must_use]
fn quaternion_left<S: Scalar>(q: Quaternion<S>) -> [[S; 4]; 4] {
    let (w, x, y, z) = (q.w, q.x, q.y, q.z);
    [[w, -x, -y, -z], [x, w, -z, y], [y, z, w, -x], [z, -y, x, w]]
}

/// `H-(q)` of a quaternion: `p q = H-(q) p`.
#[must_use]
fn quaternion_right<S: Scalar>(q: Quaternion<S>) -> [[S; 4]; 4] {
    let (w, x, y, z) = (q.w, q.x, q.y, q.z);
    [[w, -x, -y, -z], [x, w, z, -y], [y, -z, w, x], [z, y, -x, w]]
}

/// `[[A, 0], [B, A]]` from two 4x4 blocks.
fn dual_block<S: Scalar>(a: [[S; 4]; 4], b: [[S; 4]; 4]) -> Matrix8<S> {
    Matrix8::from_fn(|i, j| match (i / 4, j / 4) {
        (0, 0) | (1, 1) => a[i % 4][j % 4],
        (1, 0) => b[i % 4][j % 4],
        _ => S::zero(),
    })
}

impl<S: Scalar> DualQuaternion<S> {
    /// The left-product matrix: `self * y = H+(self) vec(y)`.
    ///
    /// ```
    /// use dq_core::{DualQuaternion, Quaternion};
    /// let a = DualQuaternion::from_rotation_translation(
    ///     Quaternion::from_axis_angle([1.0, 0.0, 0.0], 0.3), [1.0, 2.0, 3.0]);
    /// let b = DualQuaternion::from_translation([0.0, 1.0, 0.0]);
    /// let lhs = (a * b).to_vector8();
    /// assert!((a.left_matrix() * b.to_vector8() - lhs).norm() < 1e-15);
    /// ```
    #[must_use]
    pub fn left_matrix(&self) -> Matrix8<S> {
        dual_block(quaternion_left(self.real), quaternion_left(self.dual))
    }

    /// The right-product matrix: `x * self = H-(self) vec(x)`.
    ///
    /// ```
    /// use dq_core::{DualQuaternion, Quaternion};
    /// let a = DualQuaternion::from_translation([1.0, 0.0, 0.0]);
    /// let b = DualQuaternion::from_rotation(Quaternion::from_axis_angle([0.0, 0.0, 1.0], 1.0));
    /// assert!((b.right_matrix() * a.to_vector8() - (a * b).to_vector8()).norm() < 1e-15);
    /// ```
    #[must_use]
    pub fn right_matrix(&self) -> Matrix8<S> {
        dual_block(quaternion_right(self.real), quaternion_right(self.dual))
    }

    /// As an nalgebra 8-vector `[rw, rx, ry, rz, dw, dx, dy, dz]`.
    ///
    /// ```
    /// assert_eq!(dq_core::DualQuaternion::<f64>::identity().to_vector8()[0], 1.0);
    /// ```
    #[must_use]
    pub fn to_vector8(&self) -> Vector8<S> {
        Vector8::from_row_slice(&self.to_array())
    }
}
