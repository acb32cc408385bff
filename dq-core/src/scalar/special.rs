//! Special functions of the kinematics, exact in value and derivative at zero.
//!
//! Every function here is an even analytic function written in terms of the *squared*
//! argument `s`. For small `s` it is evaluated as a truncated power series in `s` (Horner),
//! using only `+` and `*` of the generic scalar, so that forward-mode AD differentiates the
//! polynomial exactly; no square root of zero is ever formed. For larger `s` the closed form
//! is used. The switch is at `s = 1/4` (argument `1/2`), where the first omitted term of
//! each series is below 1e-18 (relative) and the closed form has lost no accuracy yet: the
//! branch changes a result by no more than rounding.

use crate::scalar::Scalar;

/// Above this value of the squared argument the closed forms are used.
pub const SERIES_LIMIT: f64 = 0.25;

/// Number of series terms: at the limit the first omitted term is `0.25^8 / 16! < 1e-18`
/// (for `cos`; smaller for the others), also for the derivatives of the series.
const TERMS: usize = 8;

/// `1 / (2k+1)!` for `k = 0..TERMS`, signs alternating: `sinc(x) = sum c_k x^(2k)`.
pub(crate) const SINC: [f64; TERMS] = series(1);
/// `1 / (2k)!` with alternating signs: `cos(x) = sum c_k x^(2k)`.
pub(crate) const COS: [f64; TERMS] = series(0);
/// `(-1)^(k+1) 2(k+1) / (2k+3)!`: `(cos x - sinc x) / x^2 = sum g_k x^(2k)`, each coefficient
/// computed directly (not as a difference) so that `g(0) = -1/3` is correctly rounded.
pub(crate) const G: [f64; TERMS] = g_series();

const fn g_series() -> [f64; TERMS] {
    let mut c = [0.0; TERMS];
    let mut k = 0;
    while k < TERMS {
        let mut fact = 1.0;
        let mut i = 2;
        while i <= 2 * k as u64 + 3 {
            fact *= i as f64;
            i += 1;
        }
        let v = 2.0 * (k as f64 + 1.0) / fact;
        c[k] = if k % 2 == 0 { -v } else { v };
        k += 1;
    }
    c
}

/// Alternating series coefficients `(-1)^k / (2k + offset)!`.
const fn series(offset: u64) -> [f64; TERMS] {
    let mut c = [0.0; TERMS];
    let mut k = 0;
    while k < TERMS {
        let mut fact = 1.0;
        let mut i = 2;
        while i <= 2 * k as u64 + offset {
            fact *= i as f64;
            i += 1;
        }
        c[k] = if k % 2 == 0 { 1.0 / fact } else { -1.0 / fact };
        k += 1;
    }
    c
}

/// Horner evaluation of `sum c_k s^k`.
#[inline]
fn horner<S: Scalar>(coefficients: &[f64], s: S) -> S {
    let mut acc = S::zero();
    for &c in coefficients.iter().rev() {
        acc = acc * s + S::from_f64(c);
    }
    acc
}

/// `sin(x) / x`, `1` at `x = 0`, exact in value and all derivatives there.
///
/// ```
/// use dq_core::special::sinc;
/// assert_eq!(sinc(0.0_f64), 1.0);
/// assert!((sinc(0.5_f64) - 0.5_f64.sin() / 0.5).abs() < 1e-16);
/// ```
#[must_use]
pub fn sinc<S: Scalar>(x: S) -> S {
    let s = x * x;
    if s.re() < SERIES_LIMIT { horner(&SINC, s) } else { x.sin() / x }
}

/// `sinc(x)` reusing an already computed `sin(x)` (saves a sine in the hot path); same
/// branch and series as [`sinc`].
///
/// ```
/// use dq_core::special::{sinc, sinc_with_sin};
/// let x = 0.8_f64;
/// assert_eq!(sinc_with_sin(x, x.sin()), sinc(x));
/// ```
#[inline]
#[must_use]
pub fn sinc_with_sin<S: Scalar>(x: S, sin_x: S) -> S {
    let s = x * x;
    if s.re() < SERIES_LIMIT { horner(&SINC, s) } else { sin_x / x }
}

/// Where the squared argument is below this, a sinc computed for its value only (never
/// differentiated: `f64`, `f32`, generated code) switches from `sin(x) / x` to the first two
/// terms of its series; the first one omitted is below `1e-8^2 / 120 < 1e-18` (relative), and
/// `sin(x) / x` is accurate to rounding down to there.
pub const VALUE_SERIES_LIMIT: f64 = 1e-8;

/// `sinc(x)` from an already computed `sin(x)`, for a scalar that is not differentiated:
/// `sin(x) / x` down to `x^2 =` [`VALUE_SERIES_LIMIT`], `1 - x^2 / 6` below (exact at 0). The
/// same value as [`sinc_with_sin`] to rounding, with one division instead of a series of
/// eight terms; `f64`'s [`Scalar::sinc_given_sin`] uses it (a dual's derivative rules keep
/// the series of the slope, [`sinc_slope_given`]).
///
/// ```
/// use dq_core::special::{sinc, sinc_value_given_sin};
/// assert_eq!(sinc_value_given_sin(0.0_f64, 0.0), 1.0);
/// for x in [1e-9_f64, 1e-5, 0.3, 0.49, 2.0] {
///     assert!((sinc_value_given_sin(x, x.sin()) - sinc(x)).abs() <= 2.0 * f64::EPSILON);
/// }
/// ```
#[inline]
#[must_use]
pub fn sinc_value_given_sin<S: Scalar>(x: S, sin_x: S) -> S {
    let s = x * x;
    if s.re() < VALUE_SERIES_LIMIT { S::one() + s * SINC[1] } else { sin_x / x }
}

/// `(cos(sqrt(s)), sinc(sqrt(s)))` with one square root and one `sin_cos`.
///
/// ```
/// use dq_core::special::{cos_sinc_sqrt, cos_sqrt, sinc_sqrt};
/// assert_eq!(cos_sinc_sqrt(2.0_f64), (cos_sqrt(2.0), sinc_sqrt(2.0)));
/// assert_eq!(cos_sinc_sqrt(0.0_f64), (1.0, 1.0));
/// ```
#[inline]
#[must_use]
pub fn cos_sinc_sqrt<S: Scalar>(s: S) -> (S, S) {
    if s.re() < SERIES_LIMIT {
        (horner(&COS, s), horner(&SINC, s))
    } else {
        let x = s.sqrt();
        let (sn, c) = x.sin_cos();
        (c, sn / x)
    }
}

/// `cos(sqrt(s))`, an entire function of `s`; exact at `s = 0` with derivative `-1/2`.
///
/// ```
/// use dq_core::special::cos_sqrt;
/// assert_eq!(cos_sqrt(0.0_f64), 1.0);
/// assert!((cos_sqrt(4.0_f64) - 2.0_f64.cos()).abs() < 1e-15);
/// ```
#[must_use]
pub fn cos_sqrt<S: Scalar>(s: S) -> S {
    if s.re() < SERIES_LIMIT { horner(&COS, s) } else { s.sqrt().cos() }
}

/// `sinc(sqrt(s)) = sin(sqrt(s)) / sqrt(s)`, entire in `s`; exact at `s = 0` (derivative `-1/6`).
///
/// ```
/// use dq_core::special::sinc_sqrt;
/// assert_eq!(sinc_sqrt(0.0_f64), 1.0);
/// assert!((sinc_sqrt(1.0_f64) - 1.0_f64.sin()).abs() < 1e-15);
/// ```
#[must_use]
pub fn sinc_sqrt<S: Scalar>(s: S) -> S {
    if s.re() < SERIES_LIMIT {
        horner(&SINC, s)
    } else {
        let x = s.sqrt();
        x.sin() / x
    }
}

/// `(cos(x) - sinc(x)) / x^2` at `x = sqrt(s)`: the factor of the differential of the
/// quaternion exponential. Entire in `s`, `-1/3` at `s = 0`.
///
/// ```
/// use dq_core::special::cos_minus_sinc_over_sq;
/// assert!((cos_minus_sinc_over_sq(0.0_f64) + 1.0 / 3.0).abs() < 1e-16);
/// let x = 1.2_f64;
/// let closed = (x.cos() - x.sin() / x) / (x * x);
/// assert!((cos_minus_sinc_over_sq(x * x) - closed).abs() < 1e-15);
/// ```
#[must_use]
pub fn cos_minus_sinc_over_sq<S: Scalar>(s: S) -> S {
    if s.re() < SERIES_LIMIT {
        horner(&G, s)
    } else {
        let x = s.sqrt();
        (x.cos() - x.sin() / x) / s
    }
}

/// `sinc'(x) = (cos(x) - sinc(x)) / x`: `x g(x^2)` with the series of `g` near 0 (exact
/// there: `sinc'(0) = 0`), the direct formula elsewhere, so it stays finite where `x^2`
/// overflows (`|x| > 1.3e154`). The derivative rules of `sinc` use it.
///
/// ```
/// use dq_core::special::sinc_slope;
/// assert_eq!(sinc_slope(0.0_f64), 0.0);
/// let x = 2.0_f64;
/// assert!((sinc_slope(x) - (x.cos() - x.sin() / x) / x).abs() < 1e-15);
/// assert!(sinc_slope(1e200_f64).is_finite());
/// ```
#[inline]
#[must_use]
pub fn sinc_slope<S: Scalar>(x: S) -> S {
    let s = x * x;
    if s.re() < SERIES_LIMIT { x * horner(&G, s) } else { (x.cos() - x.sin() / x) / x }
}

/// [`sinc_slope`] given `cos(x)` and `sinc(x)` already computed: the series near 0, else
/// `(cos(x) - sinc(x)) / x` with no further trigonometric call.
///
/// ```
/// use dq_core::special::{sinc_slope, sinc_slope_given};
/// let x = 0.8_f64;
/// assert!((sinc_slope_given(x, x.cos(), x.sin() / x) - sinc_slope(x)).abs() < 1e-16);
/// assert_eq!(sinc_slope_given(0.0_f64, 1.0, 1.0), 0.0);
/// ```
#[inline]
#[must_use]
pub fn sinc_slope_given<S: Scalar>(x: S, cos_x: S, sinc_x: S) -> S {
    let s = x * x;
    if s.re() < SERIES_LIMIT { x * horner(&G, s) } else { (cos_x - sinc_x) / x }
}

/// `atan2(sqrt(s), w) / sqrt(s)`: the angle-over-sine factor of the quaternion logarithm
/// (`s` the squared norm of the vector part, `w` the scalar part). Analytic at `s = 0` for
/// `w > 0`, where it equals `1 / w`. Returns `None` at `s = 0, w <= 0` (no unique axis).
///
/// ```
/// use dq_core::special::atan2_sqrt_over_sqrt;
/// assert_eq!(atan2_sqrt_over_sqrt(0.0_f64, 1.0), Some(1.0));
/// let f = atan2_sqrt_over_sqrt(0.25_f64, 0.0).unwrap();
/// assert!((f - std::f64::consts::FRAC_PI_2 / 0.5).abs() < 1e-15);
/// assert_eq!(atan2_sqrt_over_sqrt(0.0_f64, -1.0), None);
/// ```
#[must_use]
pub fn atan2_sqrt_over_sqrt<S: Scalar>(s: S, w: S) -> Option<S> {
    let (sr, wr) = (s.re(), w.re());
    if wr > 0.0 && sr < 0.01 * wr * wr {
        // atan(z)/z = sum (-1)^k z^(2k) / (2k+1), z^2 = s / w^2 < 0.01: 8 terms, rest < 1e-17.
        let z2 = s / (w * w);
        let mut c = [0.0; TERMS];
        for (k, ck) in c.iter_mut().enumerate() {
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            *ck = sign / (2 * k + 1) as f64;
        }
        Some(horner(&c, z2) / w)
    } else if sr > 0.0 {
        let n = s.sqrt();
        Some(n.atan2(w) / n)
    } else {
        None
    }
}
