//! Conversions to and from nalgebra (`f64`): `UnitDualQuaternion`, `Isometry3`,
//! `Matrix4`, `UnitQuaternion`. nalgebra stores quaternions as `[x, y, z, w]`; these
//! conversions take care of the order. Both libraries use `x = r + eps (1/2) t r`.

use nalgebra::{
    Isometry3, Matrix4, Quaternion as NaQuaternion, RealField, Translation3, UnitDualQuaternion, UnitQuaternion,
};

use crate::algebra::{DualQuaternion, Quaternion};
use crate::error::DqError;
use crate::scalar::Scalar;

impl<S: Scalar + RealField> From<Quaternion<S>> for NaQuaternion<S> {
    fn from(q: Quaternion<S>) -> Self {
        NaQuaternion::new(q.w, q.x, q.y, q.z)
    }
}

impl<S: Scalar + RealField> From<NaQuaternion<S>> for Quaternion<S> {
    fn from(q: NaQuaternion<S>) -> Self {
        Quaternion::new(q.w, q.i, q.j, q.k)
    }
}

impl<S: Scalar + RealField> DualQuaternion<S> {
    /// As nalgebra's `UnitDualQuaternion` (renormalised by nalgebra).
    ///
    /// ```
    /// let x = dq_core::DualQuaternion::from_translation([1.0, 2.0, 3.0]);
    /// let n = x.to_nalgebra();
    /// assert!((n.translation().vector.z - 3.0_f64).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn to_nalgebra(&self) -> UnitDualQuaternion<S> {
        UnitDualQuaternion::from_isometry(&self.to_isometry())
    }

    /// From nalgebra's `UnitDualQuaternion`.
    ///
    /// ```
    /// use nalgebra::{Isometry3, UnitDualQuaternion, Vector3};
    /// let n = UnitDualQuaternion::from_isometry(&Isometry3::translation(1.0, 0.0, 0.0));
    /// let x = dq_core::DualQuaternion::from_nalgebra(&n);
    /// assert!((x.translation()[0] - 1.0_f64).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn from_nalgebra(x: &UnitDualQuaternion<S>) -> Self {
        let q = x.as_ref();
        Self::new(q.real.into(), q.dual.into())
    }

    /// As an `Isometry3` (rotation, then translation).
    ///
    /// ```
    /// let iso = dq_core::DualQuaternion::from_translation([0.0, 0.0, 2.0_f64]).to_isometry();
    /// assert_eq!(iso.translation.vector.z, 2.0);
    /// ```
    #[must_use]
    pub fn to_isometry(&self) -> Isometry3<S> {
        let t = self.translation();
        let r = UnitQuaternion::new_normalize(self.real.into());
        Isometry3::from_parts(Translation3::new(t[0], t[1], t[2]), r)
    }

    /// From an `Isometry3`.
    ///
    /// ```
    /// let iso = nalgebra::Isometry3::translation(1.0, 2.0, 3.0_f64);
    /// let x = dq_core::DualQuaternion::from_isometry(&iso);
    /// assert_eq!(x.translation(), [1.0, 2.0, 3.0]);
    /// ```
    #[must_use]
    pub fn from_isometry(iso: &Isometry3<S>) -> Self {
        let v = iso.translation.vector;
        Self::from_rotation_translation((*iso.rotation.quaternion()).into(), [v.x, v.y, v.z])
    }

    /// As a 4x4 homogeneous matrix.
    ///
    /// ```
    /// let m = dq_core::DualQuaternion::from_translation([1.0, 2.0, 3.0_f64]).to_matrix4();
    /// assert_eq!(m[(1, 3)], 2.0);
    /// ```
    #[must_use]
    pub fn to_matrix4(&self) -> Matrix4<S> {
        let r = self.real.to_rotation_matrix();
        let t = self.translation();
        let (zero, one) = (S::zero(), S::one());
        Matrix4::new(
            r[0][0], r[0][1], r[0][2], t[0], //
            r[1][0], r[1][1], r[1][2], t[1], //
            r[2][0], r[2][1], r[2][2], t[2], //
            zero, zero, zero, one,
        )
    }

    /// From a 4x4 homogeneous matrix; [`DqError::NotRigid`] unless the upper-left block is a
    /// rotation (orthonormal, determinant +1, to 1e-9) and the last row is `0 0 0 1`.
    ///
    /// ```
    /// use dq_core::DualQuaternion;
    /// let x = DualQuaternion::from_translation([1.0, 2.0, 3.0_f64]);
    /// let back = DualQuaternion::from_matrix4(&x.to_matrix4()).unwrap();
    /// assert_eq!(back.translation(), [1.0, 2.0, 3.0]);
    /// assert!(DualQuaternion::from_matrix4(&nalgebra::Matrix4::<f64>::zeros()).is_err());
    /// ```
    pub fn from_matrix4(m: &Matrix4<S>) -> Result<Self, DqError> {
        let tol = 1e-9;
        let last = [m[(3, 0)], m[(3, 1)], m[(3, 2)], m[(3, 3)]];
        if last.iter().zip([0.0, 0.0, 0.0, 1.0]).any(|(a, b)| (a.re() - b).abs() > tol) {
            return Err(DqError::NotRigid { reason: "the last row must be 0 0 0 1" });
        }
        let r = m.fixed_view::<3, 3>(0, 0).into_owned();
        if (r.transpose() * r - nalgebra::Matrix3::identity()).iter().any(|e| e.re().abs() > tol) {
            return Err(DqError::NotRigid { reason: "the rotation block is not orthonormal" });
        }
        if r.determinant().re() < 0.0 {
            return Err(DqError::NotRigid { reason: "the rotation block is a reflection (det < 0)" });
        }
        let q = UnitQuaternion::from_matrix(&r);
        Ok(Self::from_rotation_translation((*q.quaternion()).into(), [m[(0, 3)], m[(1, 3)], m[(2, 3)]]))
    }
}
