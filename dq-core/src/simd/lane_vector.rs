//! The four-lane register operations that the lanes and their sine and cosine are built from.

use core::ops::{Add, Div, Mul, Neg, Sub};

use wide::{CmpLt, f64x4, i64x4};

/// Four `f64` lanes in a register: the operations that [`Lanes`](super::Lanes) (and its sine and cosine)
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
