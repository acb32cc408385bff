//! Four `f64` lanes as one [`Scalar`]: the same generic code on four configurations.

use core::cmp::Ordering;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, RemAssign, Sub, SubAssign};

use num_traits::{Num, One, Zero};
use wide::f64x4;

use super::lane_vector::LaneVector;
use crate::scalar::Scalar;

/// Four lanes of a [`LaneVector`] `V`, a [`Scalar`].
///
/// ```
/// use dq_core::{Scalar, simd::Lanes};
/// let x: Lanes<wide::f64x4> = Lanes::new([0.0, 1.0, 2.0, 3.0]);
/// assert_eq!((x * 2.0 + 1.0).to_array(), [1.0, 3.0, 5.0, 7.0]);
/// assert_eq!(x.cos().to_array()[0], 1.0);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Lanes<V>(pub V);

/// Four `f64` lanes on `wide`'s register type, a [`Scalar`].
pub type F64x4 = Lanes<f64x4>;

impl<V: LaneVector> Lanes<V> {
    /// The four lanes.
    ///
    /// ```
    /// let x = dq_core::simd::F64x4::new([1.0, 2.0, 3.0, 4.0]);
    /// assert_eq!(x.to_array(), [1.0, 2.0, 3.0, 4.0]);
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn new(lanes: [f64; 4]) -> Self {
        Self(V::from_array(lanes))
    }

    /// The same value in every lane.
    ///
    /// ```
    /// assert_eq!(dq_core::simd::F64x4::splat(2.0).to_array(), [2.0; 4]);
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn splat(value: f64) -> Self {
        Self(V::splat(value))
    }

    /// The lanes as an array.
    ///
    /// ```
    /// assert_eq!(dq_core::simd::F64x4::splat(1.0).to_array()[3], 1.0);
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn to_array(self) -> [f64; 4] {
        self.0.to_array()
    }

    /// `f` applied lane by lane.
    #[inline(always)]
    fn lanes(self, f: impl Fn(f64) -> f64) -> Self {
        Self::new(self.to_array().map(f))
    }

    /// `f` applied lane by lane to two arguments.
    #[inline(always)]
    fn lanes2(self, other: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        let (a, b) = (self.to_array(), other.to_array());
        Self::new(std::array::from_fn(|i| f(a[i], b[i])))
    }

    /// `f` applied lane by lane to three arguments.
    #[inline(always)]
    fn lanes3(self, b: Self, c: Self, f: impl Fn(f64, f64, f64) -> f64) -> Self {
        let (a, b, c) = (self.to_array(), b.to_array(), c.to_array());
        Self::new(std::array::from_fn(|i| f(a[i], b[i], c[i])))
    }

    /// `sinc(x)` given `sin(x)`, vectorised: the series of `f64`'s [`Scalar::sinc`] where
    /// `x^2` is below its limit, `sin(x) / x` elsewhere, lane by lane (the same choice and
    /// the same values as `f64`).
    #[inline(always)]
    fn sinc_from_sin(self, sin: Self) -> Self {
        let s = self.0 * self.0;
        let limit = V::splat(crate::scalar::special::SERIES_LIMIT);
        if !s.any_lt(limit) {
            return Self(sin.0 / self.0); // no lane needs the series
        }
        let mut series = V::splat(0.0);
        for c in crate::scalar::special::SINC.iter().rev() {
            series = series * s + V::splat(*c);
        }
        if s.all_lt(limit) {
            return Self(series); // no lane needs the quotient
        }
        // where small, divide by 1 instead (the quotient is discarded)
        let safe = s.select_lt(limit, V::splat(1.0), self.0);
        Self(s.select_lt(limit, series, sin.0 / safe))
    }

    /// A pair-valued `f` applied lane by lane.
    #[inline(always)]
    fn lanes_pair(self, f: impl Fn(f64) -> (f64, f64)) -> (Self, Self) {
        let pairs = self.to_array().map(f);
        (Self::new(pairs.map(|p| p.0)), Self::new(pairs.map(|p| p.1)))
    }
}

impl<V: LaneVector> PartialEq for Lanes<V> {
    /// Lane 0 (see the module documentation).
    fn eq(&self, other: &Self) -> bool {
        self.re() == other.re()
    }
}

impl<V: LaneVector> PartialOrd for Lanes<V> {
    /// Lane 0 (see the module documentation).
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        self.re().partial_cmp(&other.re())
    }
}

impl<V: LaneVector> Zero for Lanes<V> {
    fn zero() -> Self {
        Self::splat(0.0)
    }
    fn is_zero(&self) -> bool {
        self.to_array().iter().all(|v| *v == 0.0)
    }
}

impl<V: LaneVector> One for Lanes<V> {
    fn one() -> Self {
        Self::splat(1.0)
    }
}

impl<V: LaneVector> Num for Lanes<V> {
    type FromStrRadixErr = <f64 as Num>::FromStrRadixErr;
    fn from_str_radix(str: &str, radix: u32) -> Result<Self, Self::FromStrRadixErr> {
        f64::from_str_radix(str, radix).map(Self::splat)
    }
}

impl<V: LaneVector> Neg for Lanes<V> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self(-self.0)
    }
}

macro_rules! ops {
    ($($tr:ident $method:ident $assign_tr:ident $assign:ident $op:tt),*) => {$(
        impl<V: LaneVector> $tr for Lanes<V> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, rhs: Self) -> Self {
                Self(self.0 $op rhs.0)
            }
        }
        impl<V: LaneVector> $tr<f64> for Lanes<V> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, rhs: f64) -> Self {
                Self(self.0 $op V::splat(rhs))
            }
        }
        impl<V: LaneVector> $tr<Lanes<V>> for f64 {
            type Output = Lanes<V>;
            #[inline(always)]
            fn $method(self, rhs: Lanes<V>) -> Lanes<V> {
                Lanes(V::splat(self) $op rhs.0)
            }
        }
        impl<V: LaneVector> $assign_tr for Lanes<V> {
            #[inline(always)]
            fn $assign(&mut self, rhs: Self) {
                self.0 = self.0 $op rhs.0;
            }
        }
    )*};
}
ops!(Add add AddAssign add_assign +, Sub sub SubAssign sub_assign -, Mul mul MulAssign mul_assign *, Div div DivAssign div_assign /);

impl<V: LaneVector> Rem for Lanes<V> {
    type Output = Self;
    fn rem(self, rhs: Self) -> Self {
        self.lanes2(rhs, |a, b| a % b)
    }
}

impl<V: LaneVector> RemAssign for Lanes<V> {
    fn rem_assign(&mut self, rhs: Self) {
        *self = *self % rhs;
    }
}

impl<V: LaneVector> Scalar for Lanes<V> {
    #[inline(always)]
    fn from_f64(value: f64) -> Self {
        Self::splat(value)
    }
    /// Lane 0.
    #[inline(always)]
    fn re(self) -> f64 {
        self.to_array()[0]
    }
    /// Every lane finite.
    #[inline(always)]
    fn is_finite(self) -> bool {
        self.to_array().iter().all(|v| v.is_finite())
    }
    #[inline(always)]
    fn sin(self) -> Self {
        self.sin_cos().0
    }
    #[inline(always)]
    fn cos(self) -> Self {
        self.sin_cos().1
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = super::trig::sin_cos(self.0);
        (Self(s), Self(c))
    }
    fn tan(self) -> Self {
        self.lanes(f64::tan)
    }
    fn asin(self) -> Self {
        self.lanes(f64::asin)
    }
    fn acos(self) -> Self {
        self.lanes(f64::acos)
    }
    fn atan(self) -> Self {
        self.lanes(f64::atan)
    }
    fn atan2(self, x: Self) -> Self {
        self.lanes2(x, f64::atan2)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Self(self.0.sqrt())
    }
    fn exp(self) -> Self {
        self.lanes(f64::exp)
    }
    fn ln(self) -> Self {
        self.lanes(f64::ln)
    }
    fn powi(self, n: i32) -> Self {
        self.lanes(|v| v.powi(n))
    }
    fn powf(self, n: Self) -> Self {
        self.lanes2(n, f64::powf)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Self(self.0.abs())
    }
    fn hypot(self, other: Self) -> Self {
        self.lanes2(other, f64::hypot)
    }
    // the special functions lane by lane: each lane picks its own series or closed form
    #[inline(always)]
    fn sinc(self) -> Self {
        self.lanes(Scalar::sinc)
    }
    #[inline(always)]
    fn sinc_given_sin(self, sin: Self) -> Self {
        self.sinc_from_sin(sin)
    }
    #[inline(always)]
    fn sinc_given_sin_cos(self, sin: Self, _cos: Self) -> Self {
        self.sinc_from_sin(sin)
    }
    fn cos_sqrt(self) -> Self {
        self.lanes(Scalar::cos_sqrt)
    }
    fn sinc_sqrt(self) -> Self {
        self.lanes(Scalar::sinc_sqrt)
    }
    #[inline(always)]
    fn cos_sinc_sqrt(self) -> (Self, Self) {
        self.lanes_pair(Scalar::cos_sinc_sqrt)
    }
    fn sinc_slope(self) -> Self {
        self.lanes(Scalar::sinc_slope)
    }
    fn sinc_slope_given(self, cos: Self, sinc: Self) -> Self {
        self.lanes3(cos, sinc, Scalar::sinc_slope_given)
    }
    #[inline(always)]
    fn cos_sinc_norm(a: Self, b: Self) -> (Self, Self) {
        let (a, b) = (a.to_array(), b.to_array());
        let pairs: [(f64, f64); 4] = std::array::from_fn(|i| f64::cos_sinc_norm(a[i], b[i]));
        (Self::new(pairs.map(|p| p.0)), Self::new(pairs.map(|p| p.1)))
    }
    fn sinc_sqrt_slope(self) -> Self {
        self.lanes(Scalar::sinc_sqrt_slope)
    }
    fn sinc_sqrt_slope_given(self, c: Self, k: Self) -> Self {
        self.lanes3(c, k, Scalar::sinc_sqrt_slope_given)
    }
}
