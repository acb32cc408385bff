//! Exponential, logarithm, powers, angle and SLERP of quaternions: finite and accurate at
//! the identity, at tiny angles and at a half turn.

use crate::algebra::quaternion::{dot3, scale};
use crate::algebra::{Quaternion, Vec3};
use crate::error::DqError;
use crate::scalar::Scalar;

impl<S: Scalar> Quaternion<S> {
    /// `exp(q) = e^w (cos|v|, v sinc|v|)`, exact (value and derivative) at `v = 0`.
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let q = Quaternion::pure([0.0, 0.0, std::f64::consts::FRAC_PI_4]).exp();
    /// assert!((q.w - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn exp(self) -> Self {
        let v = self.vector();
        let s = dot3(v, v);
        let e = self.w.exp();
        let k = e * s.sinc_sqrt();
        Self::new(e * s.cos_sqrt(), v[0] * k, v[1] * k, v[2] * k)
    }

    /// The principal logarithm `(ln|q|, (v/|v|) atan2(|v|, w))`, finite at the identity
    /// (where it is `0`) and at half turns. Errors: [`DqError::ZeroNorm`] for `q = 0` and
    /// [`DqError::LogOfNegativeReal`] for a negative real `q` (no unique axis).
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// assert_eq!(Quaternion::<f64>::identity().ln().unwrap(), Quaternion::zero());
    /// let q = Quaternion::from_axis_angle([0.0, 1.0, 0.0], 0.6_f64);
    /// assert!((q.ln().unwrap().y - 0.3).abs() < 1e-15);
    /// ```
    pub fn ln(self) -> Result<Self, DqError> {
        let v = self.vector();
        let s = dot3(v, v);
        let n2 = self.norm_squared();
        if n2.re() == 0.0 {
            return Err(DqError::ZeroNorm);
        }
        let k = crate::scalar::special::atan2_sqrt_over_sqrt(s, self.w).ok_or(DqError::LogOfNegativeReal)?;
        Ok(Self::new(n2.ln() * S::from_f64(0.5), v[0] * k, v[1] * k, v[2] * k))
    }

    /// The rotation angle in `[0, 2 pi]` of a unit quaternion: `2 atan2(|v|, w)`; exactly 0
    /// at the identity (no `acos` of a rounded 1, no NaN).
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let q = Quaternion::from_axis_angle([1.0, 0.0, 0.0], 1e-12_f64);
    /// assert!((q.rotation_angle() - 1e-12).abs() < 1e-27);
    /// assert_eq!(Quaternion::<f64>::identity().rotation_angle(), 0.0);
    /// ```
    #[must_use]
    pub fn rotation_angle(self) -> S {
        let v = self.vector();
        dot3(v, v).sqrt().atan2(self.w) * S::from_f64(2.0)
    }

    /// The rotation vector `angle * axis` with `angle` in `[0, pi]` (the shorter of `q`, `-q`).
    /// Zero at the identity; finite at a half turn.
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let q = Quaternion::from_axis_angle([0.0, 0.0, 1.0], 0.5_f64);
    /// assert!((q.rotation_vector()[2] - 0.5).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn rotation_vector(self) -> Vec3<S> {
        let q = if self.w.re() < 0.0 { -self } else { self };
        let v = q.vector();
        // w >= 0 here, so the factor exists unless q = 0 (then v = 0 too).
        let k = crate::scalar::special::atan2_sqrt_over_sqrt(dot3(v, v), q.w).unwrap_or(S::zero());
        scale(v, k * S::from_f64(2.0))
    }

    /// `q^t = exp(t ln q)` for a unit quaternion.
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let q = Quaternion::from_axis_angle([0.0, 0.0, 1.0], 1.0_f64);
    /// let h = q.powf(0.5).unwrap();
    /// assert!((h.rotation_angle() - 0.5).abs() < 1e-15);
    /// ```
    pub fn powf(self, t: S) -> Result<Self, DqError> {
        Ok(self.ln()?.scale(t).exp())
    }

    /// Spherical linear interpolation of unit quaternions along the shorter arc:
    /// `q0 (q0* q1)^t`, `t` in `[0, 1]`.
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let a = Quaternion::<f64>::identity();
    /// let b = Quaternion::from_axis_angle([1.0, 0.0, 0.0], 2.0);
    /// let m = a.slerp(b, 0.5).unwrap();
    /// assert!((m.rotation_angle() - 1.0).abs() < 1e-14);
    /// ```
    pub fn slerp(self, other: Self, t: S) -> Result<Self, DqError> {
        let mut rel = self.conj() * other;
        if rel.w.re() < 0.0 {
            rel = -rel;
        }
        Ok(self * rel.powf(t)?)
    }
}
