//! The one scalar trait of the project: `f64`, the forward-mode AD types and the symbolic
//! expressions (SIMD lanes implement it too).
//!
//! Owns [`Scalar`] with its `f32` and `f64` implementations, and the special functions of
//! the kinematics ([`special`]: `sinc` and functions of a squared angle, exact in value and
//! derivative at zero), written once on the trait. May use: `error` only; every other
//! folder of the crate is built on this one.

use core::fmt::Debug;
use core::ops::{Add, Div, Mul, Neg, Sub};

use num_traits::{Num, NumAssignOps};

pub mod special;

/// A number the kinematics can compute with: `f64`, a dual number of forward-mode
/// automatic differentiation ([`DualVec`](crate::DualVec)), nested to any depth, or a
/// symbolic expression ([`Expr`](crate::symbolic::Expr)).
///
/// **Mixed arithmetic with `f64`.** Every scalar adds, subtracts, multiplies and divides by
/// an `f64` constant (`x * 2.0`, `x + 0.5`), in generic code too: the bounds are part of the
/// trait. On every concrete scalar type the constant may also come first (`2.0 * x`); in
/// generic code Rust cannot imply that bound from `S: Scalar`, so write `x * 2.0` there.
/// (`f32` is not a `Scalar` for that reason: `f32 * f64` cannot be defined outside `std`.)
///
/// ```
/// use dq_core::{Dual, Scalar};
/// fn twice_plus_one<S: Scalar>(x: S) -> S {
///     x * 2.0 + 1.0
/// }
/// let y = twice_plus_one(Dual::variable(3.0_f64));
/// assert_eq!((y.re, y.eps[0]), (7.0, 2.0));
/// let z = 2.0 * Dual::variable(3.0_f64) - 1.0; // constant first, on a concrete type
/// assert_eq!((z.re, z.eps[0]), (5.0, 2.0));
/// ```
///
/// Besides arithmetic (from `num-traits`) it provides the elementary functions and the
/// special functions of the kinematics. The special functions ([`Scalar::sinc`],
/// [`Scalar::cos_sqrt`], [`Scalar::sinc_sqrt`], ...) are exact in value *and* derivative at
/// zero: near zero they are evaluated as power series in the squared argument, so no
/// `sqrt` of zero is ever differentiated.
///
/// ```
/// use dq_core::{Dual, Scalar};
/// // d/dx sinc(x) at 0 is exactly 0, and the value is exactly 1.
/// let x = Dual::variable(0.0_f64);
/// let y = x.sinc();
/// assert_eq!((y.re, y.eps[0]), (1.0, 0.0));
/// ```
pub trait Scalar:
    Copy
    + Debug
    + PartialEq
    + PartialOrd
    + Num
    + NumAssignOps
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
    + 'static
{
    /// A constant of this type.
    #[must_use]
    fn from_f64(value: f64) -> Self;
    /// The value part (the real number underneath every tangent), as `f64`.
    #[must_use]
    fn re(self) -> f64;
    /// `true` when the value and every derivative are finite.
    #[must_use]
    fn is_finite(self) -> bool;
    /// `true` when every value of `values` is [finite](Self::is_finite): the check of a
    /// configuration on every forward kinematics call, so `f64`'s has no branch per value.
    ///
    /// ```
    /// use dq_core::Scalar;
    /// assert!(f64::all_finite(&[0.0, -1e308, 5e-324]));
    /// assert!(!f64::all_finite(&[0.0, f64::NAN]) && !f64::all_finite(&[f64::NEG_INFINITY]));
    /// ```
    #[must_use]
    fn all_finite(values: &[Self]) -> bool {
        values.iter().all(|v| v.is_finite())
    }

    /// Sine.
    #[must_use]
    fn sin(self) -> Self;
    /// Cosine.
    #[must_use]
    fn cos(self) -> Self;
    /// Sine and cosine at once.
    #[must_use]
    fn sin_cos(self) -> (Self, Self) {
        (self.sin(), self.cos())
    }
    /// Tangent.
    #[must_use]
    fn tan(self) -> Self;
    /// Arc sine.
    #[must_use]
    fn asin(self) -> Self;
    /// Arc cosine.
    #[must_use]
    fn acos(self) -> Self;
    /// Arc tangent.
    #[must_use]
    fn atan(self) -> Self;
    /// Four-quadrant arc tangent of `self / x` (`self` is `y`).
    #[must_use]
    fn atan2(self, x: Self) -> Self;
    /// Square root (its derivative is infinite at 0: use the special functions there).
    #[must_use]
    fn sqrt(self) -> Self;
    /// Exponential.
    #[must_use]
    fn exp(self) -> Self;
    /// Natural logarithm.
    #[must_use]
    fn ln(self) -> Self;
    /// Integer power.
    #[must_use]
    fn powi(self, n: i32) -> Self;
    /// Real power.
    #[must_use]
    fn powf(self, n: Self) -> Self;
    /// Absolute value (derivative `signum(x)`, taken as `+1` at `+0`).
    #[must_use]
    fn abs(self) -> Self;
    /// `sqrt(self^2 + other^2)` without overflow.
    #[must_use]
    fn hypot(self, other: Self) -> Self;
    /// `1 / self`.
    #[must_use]
    fn recip(self) -> Self {
        Self::one() / self
    }

    /// `sin(x) / x`, with `sinc(0) = 1`; exact value and derivatives at 0.
    #[must_use]
    fn sinc(self) -> Self {
        special::sinc(self)
    }
    /// `sinc(x)` given `sin(x)` already computed (saves a sine); same value as [`sinc`](Self::sinc).
    #[must_use]
    fn sinc_given_sin(self, sin: Self) -> Self {
        special::sinc_with_sin(self, sin)
    }
    /// `sinc(x)` given `sin(x)` and `cos(x)` already computed: the same value as
    /// [`sinc`](Self::sinc), and for duals a derivative that needs no further sine or cosine.
    ///
    /// ```
    /// use dq_core::{Dual, Scalar};
    /// let x = Dual::variable(0.8_f64);
    /// let (s, c) = x.sin_cos();
    /// let (a, b) = (x.sinc_given_sin_cos(s, c), x.sinc());
    /// assert!((a.re - b.re).abs() < 1e-16 && (a.eps[0] - b.eps[0]).abs() < 1e-16);
    /// ```
    #[must_use]
    fn sinc_given_sin_cos(self, sin: Self, cos: Self) -> Self {
        let _ = cos;
        self.sinc_given_sin(sin)
    }
    /// `cos(sqrt(s))` as an analytic function of `s` (for `s >= 0`); exact at `s = 0`.
    #[must_use]
    fn cos_sqrt(self) -> Self {
        special::cos_sqrt(self)
    }
    /// `sinc(sqrt(s))` as an analytic function of `s` (for `s >= 0`); exact at `s = 0`.
    #[must_use]
    fn sinc_sqrt(self) -> Self {
        special::sinc_sqrt(self)
    }
    /// `(cos(sqrt(s)), sinc(sqrt(s)))` at once (one square root, one `sin_cos`).
    #[must_use]
    fn cos_sinc_sqrt(self) -> (Self, Self) {
        special::cos_sinc_sqrt(self)
    }
    /// `sinc'(x) = (cos(x) - sinc(x)) / x`, exact at 0 and finite where `x^2` overflows
    /// ([`special::sinc_slope`]); the derivative rules of `sinc` use it.
    ///
    /// ```
    /// use dq_core::Scalar;
    /// assert_eq!(0.0_f64.sinc_slope(), 0.0);
    /// assert!(1e300_f64.sinc_slope().is_finite());
    /// ```
    #[must_use]
    fn sinc_slope(self) -> Self {
        special::sinc_slope(self)
    }
    /// [`sinc_slope`](Self::sinc_slope) given `cos(x)` and `sinc(x)` already computed
    /// ([`special::sinc_slope_given`]); the derivative rule of
    /// [`sinc_given_sin_cos`](Self::sinc_given_sin_cos) uses it.
    ///
    /// ```
    /// use dq_core::Scalar;
    /// let x = 0.8_f64;
    /// assert!((x.sinc_slope_given(x.cos(), x.sinc()) - x.sinc_slope()).abs() < 1e-16);
    /// ```
    #[must_use]
    fn sinc_slope_given(self, cos: Self, sinc: Self) -> Self {
        special::sinc_slope_given(self, cos, sinc)
    }
    /// `(cos(r), sinc(r))` of the norm `r = |(a, b)|`, as functions of `r^2 = a^2 + b^2`
    /// (analytic, and exact at 0 in value and derivative, as
    /// [`cos_sinc_sqrt`](Self::cos_sinc_sqrt)), and still finite where `a^2 + b^2`
    /// overflows (`r > 1.3e154`), from a scaled norm.
    ///
    /// ```
    /// use dq_core::Scalar;
    /// assert_eq!(f64::cos_sinc_norm(0.0, 0.0), (1.0, 1.0));
    /// let (c, k) = f64::cos_sinc_norm(3e200, 4e200);
    /// assert!(c.is_finite() && k.is_finite() && k.abs() <= 1.0 / 5e200);
    /// ```
    #[must_use]
    fn cos_sinc_norm(a: Self, b: Self) -> (Self, Self) {
        let s = a * a + b * b;
        if s.re().is_finite() {
            s.cos_sinc_sqrt()
        } else {
            let r = a.hypot(b);
            let (sn, c) = r.sin_cos();
            (c, sn / r)
        }
    }
    /// `g(s) = (cos(sqrt(s)) - sinc(sqrt(s))) / s`, entire, `-1/3` at `s = 0`: twice the slope
    /// of `sinc(sqrt(s))`, and `sinc'(x) = x g(x^2)`. The derivative rules use it.
    #[must_use]
    fn sinc_sqrt_slope(self) -> Self {
        special::cos_minus_sinc_over_sq(self)
    }
    /// [`sinc_sqrt_slope`](Self::sinc_sqrt_slope) given `c = cos(sqrt(s))` and
    /// `k = sinc(sqrt(s))` already computed (`(c - k) / s` away from 0, the series near it).
    #[must_use]
    fn sinc_sqrt_slope_given(self, c: Self, k: Self) -> Self {
        if self.re() < special::SERIES_LIMIT { special::cos_minus_sinc_over_sq(self) } else { (c - k) / self }
    }
}

macro_rules! impl_real_scalar {
    ($t:ty) => {
        impl Scalar for $t {
            #[inline]
            fn from_f64(value: f64) -> Self {
                value as $t
            }
            #[inline]
            fn re(self) -> f64 {
                f64::from(self)
            }
            #[inline]
            fn is_finite(self) -> bool {
                <$t>::is_finite(self)
            }
            #[inline]
            fn all_finite(values: &[Self]) -> bool {
                // a value is not finite when its exponent bits are all ones: adding one unit
                // of the exponent to them then carries into the sign bit. The OR of those
                // sums over the values needs no branch (and vectorises).
                const EXPONENT: u64 = 0x7ff0_0000_0000_0000;
                const UNIT: u64 = 0x0010_0000_0000_0000;
                let carries = values.iter().fold(0_u64, |acc, v| acc | ((f64::from(*v).to_bits() & EXPONENT) + UNIT));
                carries >> 63 == 0
            }
            #[inline]
            fn sin(self) -> Self {
                <$t>::sin(self)
            }
            #[inline]
            fn cos(self) -> Self {
                <$t>::cos(self)
            }
            #[inline]
            fn sin_cos(self) -> (Self, Self) {
                <$t>::sin_cos(self)
            }
            #[inline]
            fn tan(self) -> Self {
                <$t>::tan(self)
            }
            #[inline]
            fn asin(self) -> Self {
                <$t>::asin(self)
            }
            #[inline]
            fn acos(self) -> Self {
                <$t>::acos(self)
            }
            #[inline]
            fn atan(self) -> Self {
                <$t>::atan(self)
            }
            #[inline]
            fn atan2(self, x: Self) -> Self {
                <$t>::atan2(self, x)
            }
            #[inline]
            fn sqrt(self) -> Self {
                <$t>::sqrt(self)
            }
            #[inline]
            fn exp(self) -> Self {
                <$t>::exp(self)
            }
            #[inline]
            fn ln(self) -> Self {
                <$t>::ln(self)
            }
            #[inline]
            fn powi(self, n: i32) -> Self {
                <$t>::powi(self, n)
            }
            #[inline]
            fn powf(self, n: Self) -> Self {
                <$t>::powf(self, n)
            }
            #[inline]
            fn abs(self) -> Self {
                <$t>::abs(self)
            }
            #[inline]
            fn hypot(self, other: Self) -> Self {
                <$t>::hypot(self, other)
            }
            #[inline]
            fn recip(self) -> Self {
                <$t>::recip(self)
            }
            /// One division (never differentiated: a dual's rules keep the slope's series).
            #[inline]
            fn sinc_given_sin(self, sin: Self) -> Self {
                special::sinc_value_given_sin(self, sin)
            }
            #[inline]
            fn sinc_given_sin_cos(self, sin: Self, _cos: Self) -> Self {
                special::sinc_value_given_sin(self, sin)
            }
        }
    };
}

impl_real_scalar!(f64);
