//! SIMD lanes as a [`Scalar`]: [`F64x4`] holds four `f64`s (four configurations) and runs the
//! same generic kinematics on all four at once (`wide`'s lanes), with vectorised sine and
//! cosine within 2 ulps of `std`'s (a test checks). [`Lanes`] is the same scalar on any
//! four-lane register type that implements [`LaneVector`]: `cc-robot`'s batches run it on
//! AVX2 registers where the CPU has them.
//!
//! Comparisons (`==`, `<`) and [`Scalar::re`] look at lane 0, like a dual number's look at
//! its value. Generic code must therefore not branch on values; the kinematics does not,
//! except inside the special functions, which this type evaluates lane by lane (each lane
//! takes its own series or closed form, exactly as `f64` does).
//!
//! ```
//! use dq_core::{Scalar, simd::F64x4};
//! let x = F64x4::new([0.0, 0.5, 1.0, 2.0]);
//! let y = (x * 0.5).sinc();
//! assert_eq!(y.to_array()[0], 1.0);
//! assert_eq!(y.to_array()[3], 1.0_f64.sin());
//! ```

use core::cmp::Ordering;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, RemAssign, Sub, SubAssign};

use num_traits::{Num, One, Zero};
use wide::{CmpLt, f64x4, i64x4};

use crate::Scalar;

/// Four `f64` lanes in a register: the operations that [`Lanes`] (and its sine and cosine)
/// are built from. `wide::f64x4` implements it with baseline x86-64 (SSE2) instructions;
/// another implementation gives the same bits if every operation is the same IEEE
/// operation lane by lane (note that `wide` negates as `0 - x`, so `-(+0)` is `+0`).
///
/// ```
/// use dq_core::simd::LaneVector;
/// let x = <wide::f64x4 as LaneVector>::from_array([1.0, -2.0, 3.0, -4.0]);
/// assert_eq!(x.abs().to_array(), [1.0, 2.0, 3.0, 4.0]);
/// ```
pub trait LaneVector:
    Copy
    + core::fmt::Debug
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + 'static
{
    /// `value` in every lane.
    fn splat(value: f64) -> Self;
    /// The register holding `lanes`.
    fn from_array(lanes: [f64; 4]) -> Self;
    /// The lanes.
    fn to_array(self) -> [f64; 4];
    /// `|x|` lane by lane.
    #[must_use]
    fn abs(self) -> Self;
    /// The square root lane by lane.
    #[must_use]
    fn sqrt(self) -> Self;
    /// Whether `self < other` in some lane.
    fn any_lt(self, other: Self) -> bool;
    /// Whether `self < other` in every lane.
    fn all_lt(self, other: Self) -> bool;
    /// `t` in the lanes where `self < other`, `f` in the others.
    #[must_use]
    fn select_lt(self, other: Self, t: Self, f: Self) -> Self;
    /// The last step of the sine and cosine of `x` (see `simd_trig`): `t` is the rounding
    /// sum whose low bits hold the quadrant `k`, `s` and `c` the sine and cosine of the
    /// reduced argument; returns `(sin x, cos x)`, swapped for odd `k` and signed.
    fn apply_quadrant(t: Self, x: Self, s: Self, c: Self) -> (Self, Self);
}

impl LaneVector for f64x4 {
    #[inline(always)]
    fn splat(value: f64) -> Self {
        f64x4::splat(value)
    }
    #[inline(always)]
    fn from_array(lanes: [f64; 4]) -> Self {
        f64x4::new(lanes)
    }
    #[inline(always)]
    fn to_array(self) -> [f64; 4] {
        f64x4::to_array(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64x4::abs(self)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64x4::sqrt(self)
    }
    #[inline(always)]
    fn any_lt(self, other: Self) -> bool {
        self.cmp_lt(other).any()
    }
    #[inline(always)]
    fn all_lt(self, other: Self) -> bool {
        self.cmp_lt(other).all()
    }
    #[inline(always)]
    fn select_lt(self, other: Self, t: Self, f: Self) -> Self {
        self.cmp_lt(other).blend(t, f)
    }
    #[inline(always)]
    fn apply_quadrant(t: Self, x: Self, s: Self, c: Self) -> (Self, Self) {
        // odd k swaps sine and cosine; the sine's sign is bit 1 of k (and the sign of x),
        // the cosine's is bit 1 of k + 1
        let bits: i64x4 = bytemuck::cast(t);
        let swap: f64x4 = bytemuck::cast(i64x4::splat(0) - (bits & i64x4::splat(1)));
        let sign = i64x4::splat(i64::MIN);
        let sin_sign: f64x4 = bytemuck::cast(((bits << 62) ^ bytemuck::cast::<f64x4, i64x4>(x)) & sign);
        let cos_sign: f64x4 = bytemuck::cast(((bits + i64x4::splat(1)) & i64x4::splat(2)) << 62);
        (swap.blend(c, s) ^ sin_sign, swap.blend(s, c) ^ cos_sign)
    }
}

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
        let limit = V::splat(crate::special::SERIES_LIMIT);
        if !s.any_lt(limit) {
            return Self(sin.0 / self.0); // no lane needs the series
        }
        let mut series = V::splat(0.0);
        for c in crate::special::SINC.iter().rev() {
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
        let (s, c) = crate::simd_trig::sin_cos(self.0);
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
