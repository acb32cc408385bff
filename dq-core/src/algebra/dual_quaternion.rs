//! Dual quaternions `q = q_r + eps q_d`: rigid motions, points and lines.

use core::ops::{Add, Mul, Neg, Sub};

use crate::ad::Dual;
use crate::algebra::quaternion::{add, cross};
use crate::algebra::{Quaternion, Vec3};
use crate::error::DqError;
use crate::scalar::Scalar;

/// A dual quaternion `real + eps dual` (`eps^2 = 0`), the paper's `q = q_r + eps q_d`.
///
/// A unit dual quaternion is a rigid motion: rotation `r` then translation `t`,
/// `x = r + eps (1/2) t r` (the convention of DQ Robotics and nalgebra), so that
/// `x1 * x2` is "first `x1`, then `x2` in the frame of `x1`", like 4x4 matrices.
///
/// ```
/// use dq_core::{DualQuaternion, Quaternion};
/// let x = DualQuaternion::from_rotation_translation(
///     Quaternion::from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2),
///     [1.0, 2.0, 3.0],
/// );
/// let p = x.transform_point([1.0, 0.0, 0.0]);
/// assert!((p[0] - 1.0).abs() < 1e-15 && (p[1] - 3.0).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct DualQuaternion<S> {
    /// The real part `q_r` (the rotation, for a unit dual quaternion).
    pub real: Quaternion<S>,
    /// The dual part `q_d = (1/2) t q_r` (for a unit dual quaternion).
    pub dual: Quaternion<S>,
}

impl<S: Scalar> DualQuaternion<S> {
    /// `real + eps dual`.
    ///
    /// ```
    /// use dq_core::{DualQuaternion, Quaternion};
    /// let x = DualQuaternion::new(Quaternion::identity(), Quaternion::<f64>::zero());
    /// assert_eq!(x, DualQuaternion::identity());
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(real: Quaternion<S>, dual: Quaternion<S>) -> Self {
        Self { real, dual }
    }

    /// The identity motion `1 + eps 0`.
    ///
    /// ```
    /// let x = dq_core::DualQuaternion::<f64>::identity();
    /// assert_eq!(x.translation(), [0.0; 3]);
    /// ```
    #[inline]
    #[must_use]
    pub fn identity() -> Self {
        Self::new(Quaternion::identity(), Quaternion::zero())
    }

    /// From `[rw, rx, ry, rz, dw, dx, dy, dz]`.
    ///
    /// ```
    /// let x = dq_core::DualQuaternion::from_array([1.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0]);
    /// assert_eq!(x.translation(), [1.0, 0.0, 0.0]);
    /// ```
    #[must_use]
    pub fn from_array(a: [S; 8]) -> Self {
        Self::new(Quaternion::new(a[0], a[1], a[2], a[3]), Quaternion::new(a[4], a[5], a[6], a[7]))
    }

    /// As `[rw, rx, ry, rz, dw, dx, dy, dz]`.
    ///
    /// ```
    /// assert_eq!(dq_core::DualQuaternion::<f64>::identity().to_array()[0], 1.0);
    /// ```
    #[must_use]
    pub fn to_array(self) -> [S; 8] {
        let (r, d) = (self.real, self.dual);
        [r.w, r.x, r.y, r.z, d.w, d.x, d.y, d.z]
    }

    /// The pure translation `1 + eps t/2`.
    ///
    /// ```
    /// let x = dq_core::DualQuaternion::from_translation([0.0, 0.0, 5.0]);
    /// assert_eq!(x.transform_point([0.0; 3]), [0.0, 0.0, 5.0]);
    /// ```
    #[must_use]
    pub fn from_translation(t: Vec3<S>) -> Self {
        let h = S::from_f64(0.5);
        Self::new(Quaternion::identity(), Quaternion::new(S::zero(), t[0] * h, t[1] * h, t[2] * h))
    }

    /// The pure rotation `r + eps 0`.
    ///
    /// ```
    /// use dq_core::{DualQuaternion, Quaternion};
    /// let x = DualQuaternion::from_rotation(Quaternion::from_axis_angle([0.0, 0.0, 1.0], 1.0_f64));
    /// assert_eq!(x.translation(), [0.0; 3]);
    /// ```
    #[must_use]
    pub fn from_rotation(r: Quaternion<S>) -> Self {
        Self::new(r, Quaternion::zero())
    }

    /// Rotation `r` then translation `t` (in the base frame): `r + eps (1/2) t r`.
    ///
    /// ```
    /// use dq_core::{DualQuaternion, Quaternion};
    /// let r = Quaternion::from_axis_angle([1.0, 0.0, 0.0], 0.3_f64);
    /// let x = DualQuaternion::from_rotation_translation(r, [1.0, 2.0, 3.0]);
    /// let t = x.translation();
    /// assert!((t[2] - 3.0).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn from_rotation_translation(r: Quaternion<S>, t: Vec3<S>) -> Self {
        Self::new(r, (Quaternion::pure(t) * r).scale(S::from_f64(0.5)))
    }

    /// The rotation part (the real part) of a unit dual quaternion.
    ///
    /// ```
    /// assert_eq!(dq_core::DualQuaternion::<f64>::identity().rotation().w, 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn rotation(self) -> Quaternion<S> {
        self.real
    }

    /// The translation `t = 2 q_d q_r*` of a unit dual quaternion.
    ///
    /// ```
    /// let x = dq_core::DualQuaternion::from_translation([1.0, -2.0, 0.5]);
    /// assert_eq!(x.translation(), [1.0, -2.0, 0.5]);
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn translation(self) -> Vec3<S> {
        let t = self.dual * self.real.conj();
        let two = S::from_f64(2.0);
        [t.x * two, t.y * two, t.z * two]
    }

    /// Quaternion conjugate of both parts, `q_r* + eps q_d*` (the paper's Eq. 3). For a unit
    /// dual quaternion it is the inverse motion.
    ///
    /// ```
    /// let x = dq_core::DualQuaternion::from_translation([1.0, 0.0, 0.0]);
    /// assert_eq!((x * x.conj()).translation(), [0.0; 3]);
    /// ```
    #[inline]
    #[must_use]
    pub fn conj(self) -> Self {
        Self::new(self.real.conj(), self.dual.conj())
    }

    /// Dual conjugate `q_r - eps q_d`.
    ///
    /// ```
    /// let x = dq_core::DualQuaternion::from_translation([2.0, 0.0, 0.0]);
    /// assert_eq!(x.dual_conj().translation(), [-2.0, 0.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn dual_conj(self) -> Self {
        Self::new(self.real, -self.dual)
    }

    /// Both conjugates, `q_r* - eps q_d*` (used to act on points).
    ///
    /// ```
    /// let x = dq_core::DualQuaternion::from_translation([2.0, 0.0, 0.0]);
    /// assert_eq!(x.combined_conj().dual.x, 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn combined_conj(self) -> Self {
        Self::new(self.real.conj(), -self.dual.conj())
    }

    /// The dual-number norm `|q| = |q_r| + eps (q_r . q_d) / |q_r|` (`q q* = |q|^2`).
    ///
    /// ```
    /// let n = dq_core::DualQuaternion::<f64>::identity().norm();
    /// assert_eq!((n.re, n.eps[0]), (1.0, 0.0));
    /// ```
    #[must_use]
    pub fn norm(self) -> Dual<S> {
        let nr = self.real.norm();
        Dual::new(nr, [self.real.dot(self.dual) / nr])
    }

    /// How far from unit: `| |q_r|^2 - 1 | + 2 |q_r . q_d|` (0 for a rigid motion).
    ///
    /// ```
    /// assert_eq!(dq_core::DualQuaternion::<f64>::identity().unit_deviation(), 0.0);
    /// ```
    #[must_use]
    pub fn unit_deviation(self) -> f64 {
        (self.real.norm_squared().re() - 1.0).abs() + 2.0 * self.real.dot(self.dual).re().abs()
    }

    /// `true` when [`unit_deviation`](Self::unit_deviation) is at most `tol`.
    ///
    /// ```
    /// assert!(dq_core::DualQuaternion::from_translation([1.0, 2.0, 3.0]).is_unit(1e-12));
    /// ```
    #[must_use]
    pub fn is_unit(self, tol: f64) -> bool {
        self.unit_deviation() <= tol
    }

    /// Multiplication by a real scalar.
    ///
    /// ```
    /// let x = dq_core::DualQuaternion::<f64>::identity().scale(2.0);
    /// assert_eq!(x.real.w, 2.0);
    /// ```
    #[must_use]
    pub fn scale(self, k: S) -> Self {
        Self::new(self.real.scale(k), self.dual.scale(k))
    }

    /// The same rotation with the translation scaled by `k`: the dual part times `k` (it is
    /// `t r / 2`). A change of length unit: `k = 1e-3` from millimetres to metres.
    ///
    /// ```
    /// use dq_core::{DualQuaternion, Quaternion};
    /// let x = DualQuaternion::from_rotation_translation(Quaternion::from_axis_angle([0.0, 0.0, 1.0], 0.5), [100.0, 0.0, 250.0]);
    /// let y = x.scale_translation(1e-3);
    /// assert!((y.translation()[2] - 0.25).abs() < 1e-15 && y.real == x.real);
    /// ```
    #[must_use]
    pub fn scale_translation(self, k: S) -> Self {
        Self::new(self.real, self.dual.scale(k))
    }

    /// The pose with its translation from millimetres (this library's unit) to metres (DQ
    /// Robotics', Pinocchio's, URDF's): [`scale_translation`](Self::scale_translation)`(1e-3)`.
    ///
    /// ```
    /// let x = dq_core::DualQuaternion::from_translation([0.0, 0.0, 960.0]);
    /// assert!((x.to_metres().translation()[2] - 0.96).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn to_metres(self) -> Self {
        self.scale_translation(S::from_f64(1e-3))
    }

    /// The pose with its translation from metres back to millimetres:
    /// [`scale_translation`](Self::scale_translation)`(1e3)`.
    ///
    /// ```
    /// let x = dq_core::DualQuaternion::from_translation([0.0, 0.0, 0.96]);
    /// assert!((x.to_millimetres().translation()[2] - 960.0).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn to_millimetres(self) -> Self {
        self.scale_translation(S::from_f64(1e3))
    }

    /// The unit dual quaternion `q / |q|` (dual-number division), or [`DqError::ZeroNorm`].
    ///
    /// ```
    /// use dq_core::DualQuaternion;
    /// let x = DualQuaternion::from_translation([1.0, 2.0, 3.0]).scale(3.0);
    /// let u = x.try_normalize().unwrap();
    /// assert!(u.is_unit(1e-15));
    /// assert!(DualQuaternion::<f64>::default().try_normalize().is_err());
    /// ```
    pub fn try_normalize(self) -> Result<Self, DqError> {
        let n2 = self.real.norm_squared();
        if n2.re() == 0.0 {
            return Err(DqError::ZeroNorm);
        }
        if !n2.is_finite() {
            return Err(DqError::NonFinite { what: "dual quaternion" });
        }
        let inv = n2.sqrt().recip();
        let rd = self.real.dot(self.dual) / n2;
        Ok(Self::new(self.real.scale(inv), (self.dual - self.real.scale(rd)).scale(inv)))
    }

    /// The inverse `q* / |q|^2` (dual-number division), or [`DqError::ZeroNorm`].
    ///
    /// ```
    /// use dq_core::DualQuaternion;
    /// let x = DualQuaternion::from_translation([1.0_f64, 2.0, 3.0]).scale(2.0);
    /// let e = x * x.try_inverse().unwrap();
    /// assert!((e.real.w - 1.0).abs() < 1e-15 && e.dual.norm() < 1e-15);
    /// ```
    pub fn try_inverse(self) -> Result<Self, DqError> {
        let n0 = self.real.norm_squared();
        if n0.re() == 0.0 {
            return Err(DqError::ZeroNorm);
        }
        let n1 = self.real.dot(self.dual) * S::from_f64(2.0);
        let inv0 = n0.recip();
        let c = self.conj();
        Ok(Self::new(c.real.scale(inv0), c.dual.scale(inv0) - c.real.scale(n1 * inv0 * inv0)))
    }

    /// Applies the rigid motion to a point: `R p + t` (equal to the dual part of
    /// `q (1 + eps p) q~` with the combined conjugate; see [`transform_point_algebraic`]).
    ///
    /// [`transform_point_algebraic`]: Self::transform_point_algebraic
    ///
    /// ```
    /// let x = dq_core::DualQuaternion::from_translation([1.0, 0.0, 0.0]);
    /// assert_eq!(x.transform_point([0.0, 1.0, 0.0]), [1.0, 1.0, 0.0]);
    /// ```
    #[must_use]
    pub fn transform_point(self, p: Vec3<S>) -> Vec3<S> {
        add(self.real.rotate(p), self.translation())
    }

    /// The same as [`transform_point`](Self::transform_point), computed as the textbook
    /// sandwich `q (1 + eps p) q~`, `q~ = q_r* - eps q_d*`. Slower; kept to show and test the
    /// algebra.
    ///
    /// ```
    /// use dq_core::{DualQuaternion, Quaternion};
    /// let x = DualQuaternion::from_rotation_translation(
    ///     Quaternion::from_axis_angle([0.0, 1.0, 0.0], 0.4_f64), [1.0, 2.0, 3.0]);
    /// let (a, b) = (x.transform_point([1.0, 1.0, 1.0]), x.transform_point_algebraic([1.0, 1.0, 1.0]));
    /// assert!((0..3).all(|i| (a[i] - b[i]).abs() < 1e-14));
    /// ```
    #[must_use]
    pub fn transform_point_algebraic(self, p: Vec3<S>) -> Vec3<S> {
        let point = Self::new(Quaternion::identity(), Quaternion::pure(p));
        (self * point * self.combined_conj()).dual.vector()
    }

    /// The paper's sandwich `q* A q` (Eq. 4, 11, 12): the motion *inverse* to `q` applied to
    /// the line or dual vector `A`; equivalently, `A` (given in the base frame) expressed in
    /// the frame `q`. The usual active form is `q A q*` ([`Line::transform`](crate::Line::transform)).
    ///
    /// ```
    /// use dq_core::{DualQuaternion, Line};
    /// let x = DualQuaternion::from_translation([1.0_f64, 0.0, 0.0]);
    /// let z_axis = Line::through([0.0; 3], [0.0, 0.0, 1.0]).unwrap();
    /// // the base z axis seen from a frame shifted by +x passes through x = -1
    /// let seen = Line::from_dual_quaternion(x.sandwich_conj_first(z_axis.to_dual_quaternion()));
    /// assert!((seen.closest_point_to_origin()[0] + 1.0).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn sandwich_conj_first(self, a: Self) -> Self {
        self.conj() * a * self
    }

    /// Converts every component to another scalar type through `f`.
    ///
    /// ```
    /// use dq_core::{Dual, DualQuaternion};
    /// let x = DualQuaternion::<f64>::identity().map(Dual::constant);
    /// assert_eq!(x.real.w.re, 1.0);
    /// ```
    #[must_use]
    pub fn map<T: Scalar>(self, f: impl Fn(S) -> T + Copy) -> DualQuaternion<T> {
        DualQuaternion::new(self.real.map(f), self.dual.map(f))
    }

    /// `true` when every component is finite.
    ///
    /// ```
    /// assert!(dq_core::DualQuaternion::<f64>::identity().is_finite());
    /// ```
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.real.is_finite() && self.dual.is_finite()
    }
}

impl<S: Scalar> Mul for DualQuaternion<S> {
    type Output = Self;
    /// `(a_r + eps a_d)(b_r + eps b_d) = a_r b_r + eps (a_r b_d + a_d b_r)`.
    #[inline(always)]
    fn mul(self, r: Self) -> Self {
        Self::new(self.real * r.real, self.real * r.dual + self.dual * r.real)
    }
}

impl<S: Scalar> Add for DualQuaternion<S> {
    type Output = Self;
    #[inline(always)]
    fn add(self, r: Self) -> Self {
        Self::new(self.real + r.real, self.dual + r.dual)
    }
}

impl<S: Scalar> Sub for DualQuaternion<S> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, r: Self) -> Self {
        Self::new(self.real - r.real, self.dual - r.dual)
    }
}

impl<S: Scalar> Neg for DualQuaternion<S> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self::new(-self.real, -self.dual)
    }
}

/// `t x v` with the point-translation convention, used by lines.
#[inline(always)]
pub(crate) fn moment_shift<S: Scalar>(m: Vec3<S>, t: Vec3<S>, l: Vec3<S>) -> Vec3<S> {
    add(m, cross(t, l))
}
