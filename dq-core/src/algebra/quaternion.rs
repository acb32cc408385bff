//! Quaternions `w + x i + y j + z k` over any [`Scalar`].

use core::ops::{Add, Mul, Neg, Sub};

use crate::algebra::Vec3;
use crate::error::DqError;
use crate::scalar::Scalar;

/// A quaternion `w + x i + y j + z k`, Hamilton convention (`ij = k`), over any scalar.
///
/// The product is the paper's Grassmann product (Eq. 2):
/// `(r1, v1)(r2, v2) = (r1 r2 - v1.v2, r1 v2 + r2 v1 + v1 x v2)`.
///
/// ```
/// use dq_core::Quaternion;
/// let i = Quaternion::new(0.0, 1.0, 0.0, 0.0);
/// let j = Quaternion::new(0.0, 0.0, 1.0, 0.0);
/// assert_eq!(i * j, Quaternion::new(0.0, 0.0, 0.0, 1.0)); // ij = k
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Quaternion<S> {
    /// Scalar part.
    pub w: S,
    /// `i` component.
    pub x: S,
    /// `j` component.
    pub y: S,
    /// `k` component.
    pub z: S,
}

impl<S: Scalar> Quaternion<S> {
    /// The quaternion `w + x i + y j + z k`.
    ///
    /// ```
    /// let q = dq_core::Quaternion::new(1.0, 2.0, 3.0, 4.0);
    /// assert_eq!(q.to_array(), [1.0, 2.0, 3.0, 4.0]);
    /// ```
    #[inline]
    #[must_use]
    pub const fn new(w: S, x: S, y: S, z: S) -> Self {
        Self { w, x, y, z }
    }

    /// The identity rotation `1`.
    ///
    /// ```
    /// assert_eq!(dq_core::Quaternion::<f64>::identity().w, 1.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn identity() -> Self {
        Self::new(S::one(), S::zero(), S::zero(), S::zero())
    }

    /// The zero quaternion.
    ///
    /// ```
    /// assert_eq!(dq_core::Quaternion::<f64>::zero().norm(), 0.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn zero() -> Self {
        Self::new(S::zero(), S::zero(), S::zero(), S::zero())
    }

    /// From `[w, x, y, z]`.
    ///
    /// ```
    /// let q = dq_core::Quaternion::from_array([1.0, 0.0, 0.0, 0.0]);
    /// assert_eq!(q, dq_core::Quaternion::identity());
    /// ```
    #[inline]
    #[must_use]
    pub fn from_array([w, x, y, z]: [S; 4]) -> Self {
        Self::new(w, x, y, z)
    }

    /// As `[w, x, y, z]`.
    ///
    /// ```
    /// assert_eq!(dq_core::Quaternion::<f64>::identity().to_array(), [1.0, 0.0, 0.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn to_array(self) -> [S; 4] {
        [self.w, self.x, self.y, self.z]
    }

    /// The pure quaternion `0 + v`.
    ///
    /// ```
    /// let p = dq_core::Quaternion::pure([1.0, 2.0, 3.0]);
    /// assert_eq!(p.to_array(), [0.0, 1.0, 2.0, 3.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn pure(v: Vec3<S>) -> Self {
        Self::new(S::zero(), v[0], v[1], v[2])
    }

    /// The vector part `(x, y, z)`.
    ///
    /// ```
    /// assert_eq!(dq_core::Quaternion::new(1.0, 2.0, 3.0, 4.0).vector(), [2.0, 3.0, 4.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn vector(self) -> Vec3<S> {
        [self.x, self.y, self.z]
    }

    /// The rotation by `angle` (radians, right hand) about the unit `axis`:
    /// `(cos(angle/2), sin(angle/2) axis)`. The axis is used as given (not normalised).
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let q = Quaternion::from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2);
    /// let v = q.rotate([1.0, 0.0, 0.0]);
    /// assert!((v[1] - 1.0).abs() < 1e-15 && v[0].abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn from_axis_angle(axis: Vec3<S>, angle: S) -> Self {
        let (s, c) = (angle * S::from_f64(0.5)).sin_cos();
        Self::new(c, axis[0] * s, axis[1] * s, axis[2] * s)
    }

    /// The rotation `exp(theta / 2)` of the rotation vector `theta = angle * axis`; exact and
    /// differentiable at `theta = 0`.
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let q = Quaternion::from_rotation_vector([0.0, 0.0, 0.0_f64]);
    /// assert_eq!(q, Quaternion::identity());
    /// ```
    #[must_use]
    pub fn from_rotation_vector(theta: Vec3<S>) -> Self {
        Self::pure(scale(theta, S::from_f64(0.5))).exp()
    }

    /// The conjugate `(w, -v)` (the paper's `q*`).
    ///
    /// ```
    /// let q = dq_core::Quaternion::new(1.0, 2.0, 3.0, 4.0);
    /// assert_eq!(q.conj().to_array(), [1.0, -2.0, -3.0, -4.0]);
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn conj(self) -> Self {
        Self::new(self.w, -self.x, -self.y, -self.z)
    }

    /// `w^2 + x^2 + y^2 + z^2`.
    ///
    /// ```
    /// assert_eq!(dq_core::Quaternion::new(1.0, 2.0, 3.0, 4.0).norm_squared(), 30.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn norm_squared(self) -> S {
        self.dot(self)
    }

    /// The Euclidean norm.
    ///
    /// ```
    /// assert_eq!(dq_core::Quaternion::new(0.0, 3.0, 0.0, 4.0).norm(), 5.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn norm(self) -> S {
        self.norm_squared().sqrt()
    }

    /// The 4-vector dot product.
    ///
    /// ```
    /// let q = dq_core::Quaternion::new(1.0, 2.0, 0.0, 0.0);
    /// assert_eq!(q.dot(q), 5.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn dot(self, other: Self) -> S {
        self.w * other.w + self.x * other.x + self.y * other.y + self.z * other.z
    }

    /// Multiplication by a scalar.
    ///
    /// ```
    /// let q = dq_core::Quaternion::new(1.0, 2.0, 3.0, 4.0).scale(2.0);
    /// assert_eq!(q.w, 2.0);
    /// ```
    #[inline]
    #[must_use]
    pub fn scale(self, k: S) -> Self {
        Self::new(self.w * k, self.x * k, self.y * k, self.z * k)
    }

    /// The unit quaternion `q / |q|`, or [`DqError::ZeroNorm`].
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let q = Quaternion::new(0.0_f64, 0.0, 3.0, 4.0).try_normalize().unwrap();
    /// assert_eq!(q.y, 0.6);
    /// assert!(Quaternion::<f64>::zero().try_normalize().is_err());
    /// ```
    pub fn try_normalize(self) -> Result<Self, DqError> {
        let n = self.norm();
        if n.re() > 0.0 && n.is_finite() {
            Ok(Self::new(self.w / n, self.x / n, self.y / n, self.z / n))
        } else if n.re() == 0.0 {
            Err(DqError::ZeroNorm)
        } else {
            Err(DqError::NonFinite { what: "quaternion" })
        }
    }

    /// The inverse `q* / |q|^2`, or [`DqError::ZeroNorm`].
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let q = Quaternion::new(1.0_f64, 1.0, 0.0, 0.0);
    /// let p = q * q.try_inverse().unwrap();
    /// assert!((p.w - 1.0).abs() < 1e-15 && p.x.abs() < 1e-15);
    /// ```
    pub fn try_inverse(self) -> Result<Self, DqError> {
        let n2 = self.norm_squared();
        if n2.re() == 0.0 { Err(DqError::ZeroNorm) } else { Ok(self.conj().scale(n2.recip())) }
    }

    /// `true` when `| |q| - 1 | <= tol`.
    ///
    /// ```
    /// assert!(dq_core::Quaternion::<f64>::identity().is_unit(1e-12));
    /// ```
    #[must_use]
    pub fn is_unit(self, tol: f64) -> bool {
        (self.norm_squared().re() - 1.0).abs() <= 2.0 * tol
    }

    /// Rotates `v` by this unit quaternion: the vector part of `q v q*`.
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let q = Quaternion::from_axis_angle([1.0, 0.0, 0.0], std::f64::consts::PI);
    /// let v = q.rotate([0.0, 1.0, 0.0]);
    /// assert!((v[1] + 1.0).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn rotate(self, v: Vec3<S>) -> Vec3<S> {
        // v' = v + 2 w (u x v) + 2 u x (u x v), u the vector part (unit q).
        let u = self.vector();
        let t = scale(cross(u, v), S::from_f64(2.0));
        add(add(v, scale(t, self.w)), cross(u, t))
    }

    /// The 3x3 rotation matrix (row-major) of this unit quaternion.
    ///
    /// ```
    /// let m = dq_core::Quaternion::<f64>::identity().to_rotation_matrix();
    /// assert_eq!(m[1], [0.0, 1.0, 0.0]);
    /// ```
    #[must_use]
    pub fn to_rotation_matrix(self) -> [[S; 3]; 3] {
        let two = S::from_f64(2.0);
        let (w, x, y, z) = (self.w, self.x, self.y, self.z);
        let one = S::one();
        [
            [one - two * (y * y + z * z), two * (x * y - w * z), two * (x * z + w * y)],
            [two * (x * y + w * z), one - two * (x * x + z * z), two * (y * z - w * x)],
            [two * (x * z - w * y), two * (y * z + w * x), one - two * (x * x + y * y)],
        ]
    }

    /// The unit quaternion of a rotation matrix (row-major), by Shepperd's method: the
    /// largest of `w, x, y, z` is taken from the diagonal, so no square root of a number near
    /// zero is formed (finite derivatives for AD); `w >= 0` when `w` is the largest.
    ///
    /// ```
    /// use dq_core::Quaternion;
    /// let q = Quaternion::from_axis_angle([0.0, 1.0, 0.0], 2.5_f64);
    /// let back = Quaternion::from_rotation_matrix(q.to_rotation_matrix());
    /// assert!((back.dot(q).abs() - 1.0).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn from_rotation_matrix(m: [[S; 3]; 3]) -> Self {
        let one = S::one();
        let (m00, m11, m22) = (m[0][0], m[1][1], m[2][2]);
        let trace = m00 + m11 + m22;
        let (t, d) = (trace.re(), [m00.re(), m11.re(), m22.re()]);
        if t >= d[0] && t >= d[1] && t >= d[2] {
            let r = (one + trace).sqrt(); // r = 2w
            let k = S::from_f64(0.5) / r; // 1/(4w)
            Self::new(r * S::from_f64(0.5), (m[2][1] - m[1][2]) * k, (m[0][2] - m[2][0]) * k, (m[1][0] - m[0][1]) * k)
        } else if d[0] >= d[1] && d[0] >= d[2] {
            let r = (one + m00 - m11 - m22).sqrt(); // 2x; k = 1/(4x)
            let k = S::from_f64(0.5) / r;
            Self::new((m[2][1] - m[1][2]) * k, r * S::from_f64(0.5), (m[0][1] + m[1][0]) * k, (m[0][2] + m[2][0]) * k)
        } else if d[1] >= d[2] {
            let r = (one + m11 - m00 - m22).sqrt(); // 2y
            let k = S::from_f64(0.5) / r;
            Self::new((m[0][2] - m[2][0]) * k, (m[0][1] + m[1][0]) * k, r * S::from_f64(0.5), (m[1][2] + m[2][1]) * k)
        } else {
            let r = (one + m22 - m00 - m11).sqrt(); // 2z
            let k = S::from_f64(0.5) / r;
            Self::new((m[1][0] - m[0][1]) * k, (m[0][2] + m[2][0]) * k, (m[1][2] + m[2][1]) * k, r * S::from_f64(0.5))
        }
    }

    /// Converts every component to another scalar type through `f`.
    ///
    /// ```
    /// use dq_core::{Dual, Quaternion};
    /// let q = Quaternion::new(1.0_f64, 0.0, 0.0, 0.0).map(Dual::constant);
    /// assert_eq!(q.w.re, 1.0);
    /// ```
    #[must_use]
    pub fn map<T: Scalar>(self, f: impl Fn(S) -> T) -> Quaternion<T> {
        Quaternion::new(f(self.w), f(self.x), f(self.y), f(self.z))
    }

    /// `true` when every component is finite.
    ///
    /// ```
    /// assert!(dq_core::Quaternion::<f64>::identity().is_finite());
    /// ```
    #[must_use]
    pub fn is_finite(self) -> bool {
        self.to_array().iter().all(|c| c.is_finite())
    }
}

impl<S: Scalar> Add for Quaternion<S> {
    type Output = Self;
    #[inline(always)]
    fn add(self, r: Self) -> Self {
        Self::new(self.w + r.w, self.x + r.x, self.y + r.y, self.z + r.z)
    }
}

impl<S: Scalar> Sub for Quaternion<S> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, r: Self) -> Self {
        Self::new(self.w - r.w, self.x - r.x, self.y - r.y, self.z - r.z)
    }
}

impl<S: Scalar> Neg for Quaternion<S> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self::new(-self.w, -self.x, -self.y, -self.z)
    }
}

impl<S: Scalar> Mul for Quaternion<S> {
    type Output = Self;
    /// The Grassmann (Hamilton) product, the paper's Eq. 2.
    #[inline(always)]
    fn mul(self, r: Self) -> Self {
        let (a, b) = (self, r);
        Self::new(
            a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
            a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
        )
    }
}

/// `a x b`.
#[inline(always)]
pub(crate) fn cross<S: Scalar>(a: Vec3<S>, b: Vec3<S>) -> Vec3<S> {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// `a . b`.
#[inline(always)]
pub(crate) fn dot3<S: Scalar>(a: Vec3<S>, b: Vec3<S>) -> S {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `a + b`.
#[inline(always)]
pub(crate) fn add<S: Scalar>(a: Vec3<S>, b: Vec3<S>) -> Vec3<S> {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `k a`.
#[inline(always)]
pub(crate) fn scale<S: Scalar>(a: Vec3<S>, k: S) -> Vec3<S> {
    [a[0] * k, a[1] * k, a[2] * k]
}
