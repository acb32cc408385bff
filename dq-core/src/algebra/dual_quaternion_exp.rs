//! Exponential, screw logarithm, powers and ScLERP of dual quaternions, finite and exact at
//! the identity (the converged state of a solver), at tiny angles and at half turns.

use crate::algebra::quaternion::{add, dot3, scale};
use crate::algebra::{DualQuaternion, Quaternion};
use crate::error::DqError;
use crate::scalar::Scalar;
use crate::scalar::special::cos_minus_sinc_over_sq;

/// Tolerance on [`DualQuaternion::unit_deviation`] for the operations defined on rigid motions.
pub const UNIT_TOLERANCE: f64 = 1e-9;

impl<S: Scalar> DualQuaternion<S> {
    /// `exp(A)` for any dual quaternion `A = (a0 + a) + eps (b0 + b)`. For a pure `A`
    /// (a dual vector, half a twist) it is the screw motion `exp(a) + eps D exp(a)[b]`, with
    /// `D exp(a)[b] = -(a.b) sinc|a| + b sinc|a| + a (a.b) (cos|a| - sinc|a|)/|a|^2`,
    /// all evaluated as functions of `|a|^2`: exact at `a = 0`.
    ///
    /// ```
    /// use dq_core::{DualQuaternion, Quaternion};
    /// // exp(eps t/2) is the translation by t
    /// let x = DualQuaternion::new(Quaternion::zero(), Quaternion::pure([0.5, 0.0, 1.0])).exp();
    /// assert_eq!(x.translation(), [1.0, 0.0, 2.0]);
    /// ```
    #[must_use]
    pub fn exp(self) -> Self {
        let (a, b) = (self.real.vector(), self.dual.vector());
        let s = dot3(a, a);
        let ab = dot3(a, b);
        let (c, k) = (s.cos_sqrt(), s.sinc_sqrt());
        let g = cos_minus_sinc_over_sq(s);
        let real = Quaternion::new(c, a[0] * k, a[1] * k, a[2] * k);
        let dual = Quaternion::new(-ab * k, S::zero(), S::zero(), S::zero())
            + Quaternion::pure(add(scale(b, k), scale(a, ab * g)));
        // scalar parts commute with everything: exp(a0 + eps b0) = e^a0 (1 + eps b0)
        let e = self.real.w.exp();
        let pure = Self::new(real, dual);
        let scalar = Self::new(
            Quaternion::new(e, S::zero(), S::zero(), S::zero()),
            Quaternion::new(e * self.dual.w, S::zero(), S::zero(), S::zero()),
        );
        scalar * pure
    }

    /// The screw logarithm of a unit dual quaternion: the dual vector `a + eps b` (half the
    /// twist) with `exp(a + eps b) = x`, rotation part `|a| <= pi/2` (`x` and `-x` are the
    /// same motion; the shorter screw is returned). Finite and exact at the identity
    /// (`log 1 = 0`) and at half turns.
    ///
    /// Errors: [`DqError::NotUnit`] when `x` is not a rigid motion.
    ///
    /// ```
    /// use dq_core::DualQuaternion;
    /// let l = DualQuaternion::<f64>::identity().ln().unwrap();
    /// assert_eq!(l, DualQuaternion::new(Default::default(), Default::default()));
    /// let x = DualQuaternion::from_translation([2.0, 0.0, 0.0]);
    /// assert_eq!(x.ln().unwrap().dual.x, 1.0);
    /// ```
    pub fn ln(self) -> Result<Self, DqError> {
        let deviation = self.unit_deviation();
        if deviation.is_nan() || deviation > UNIT_TOLERANCE {
            return Err(DqError::NotUnit { deviation });
        }
        let x = if self.real.w.re() < 0.0 { -self } else { self };
        let v = x.real.vector();
        let k = crate::scalar::special::atan2_sqrt_over_sqrt(dot3(v, v), x.real.w).ok_or(DqError::ZeroNorm)?;
        let a = scale(v, k);
        let s = dot3(a, a);
        // with w >= 0, |a| <= pi/2 and sinc|a| >= 2/pi: the divisions below are safe.
        let sinc = s.sinc_sqrt();
        let g = cos_minus_sinc_over_sq(s);
        let ab = -x.dual.w / sinc;
        let b = scale(add(x.dual.vector(), scale(a, -(ab * g))), sinc.recip());
        Ok(Self::new(Quaternion::pure(a), Quaternion::pure(b)))
    }

    /// `x^t = exp(t ln x)` for a unit dual quaternion: the screw motion a fraction `t` of
    /// the way (`t` may be any real).
    ///
    /// ```
    /// use dq_core::DualQuaternion;
    /// let x = DualQuaternion::from_translation([2.0, 0.0, 0.0]);
    /// assert_eq!(x.powf(0.25).unwrap().translation(), [0.5, 0.0, 0.0]);
    /// ```
    pub fn powf(self, t: S) -> Result<Self, DqError> {
        Ok(self.ln()?.scale(t).exp())
    }

    /// Screw linear interpolation from `self` (at `t = 0`) to `other` (at `t = 1`) of unit
    /// dual quaternions: `x0 (x0* x1)^t`, a screw motion of constant speed in `t`.
    ///
    /// ```
    /// use dq_core::{DualQuaternion, Quaternion};
    /// let a = DualQuaternion::<f64>::identity();
    /// let b = DualQuaternion::from_rotation_translation(
    ///     Quaternion::from_axis_angle([0.0, 0.0, 1.0], 1.0), [0.0, 0.0, 4.0]);
    /// let m = a.sclerp(&b, 0.5).unwrap();
    /// assert!((m.translation()[2] - 2.0).abs() < 1e-14);
    /// assert!((m.real.rotation_angle() - 0.5).abs() < 1e-14);
    /// ```
    pub fn sclerp(&self, other: &Self, t: S) -> Result<Self, DqError> {
        Ok(*self * (self.conj() * *other).powf(t)?)
    }
}
