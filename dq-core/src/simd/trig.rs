//! Sine and cosine of four lanes at once, with operations that baseline x86-64 (SSE2) has:
//! Cody-Waite reduction by `pi/2`, the Cephes polynomials on `[-pi/4, pi/4]` (as in `wide`
//! and Agner Fog's vector class library), and the quadrant read from the bits of the
//! rounding sum instead of an integer conversion and 64-bit compares, which SSE2 lacks and
//! `wide` emulates lane by lane. Lanes beyond [`REDUCTION_LIMIT`] (where the three-part
//! reduction loses digits) take `std`'s sine and cosine; NaN and infinities give NaN as
//! `std` does.

use super::lane_vector::LaneVector;
#[cfg(test)]
use wide::f64x4;

/// Largest `|x|` reduced here.
pub(crate) const REDUCTION_LIMIT: f64 = 1.0e6;

/// `1.5 * 2^52`: added to `|x| * 2/pi` it rounds to the nearest integer `k`, which then
/// sits in the low bits of the sum.
const ROUNDING: f64 = 6_755_399_441_055_744.0;

/// `pi/2` in three parts (the first two with trailing zeros, so `k * part` is exact for
/// the `k` reduced here); the values of `wide`'s and the vector class library's constants.
const PIO2: [f64; 3] = [1.5707963109016418, 1.5893254712295857e-8, 6.123233995736766e-17];
/// Cephes' `sin` polynomial in `r^2` (`sin r = r + r^3 P(r^2)`).
const SIN: [f64; 6] = [
    -0.1666666666666663,
    0.008333333333322118,
    -0.0001984126982958954,
    2.7557313621385722e-6,
    -2.5050747762857807e-8,
    1.5896230157654656e-10,
];
/// Cephes' `cos` polynomial in `r^2` (`cos r = 1 - r^2/2 + r^4 Q(r^2)`).
const COS: [f64; 6] = [
    0.041666666666666595,
    -0.0013888888888873056,
    2.4801587288851704e-5,
    -2.755731417929674e-7,
    2.087570084197473e-9,
    -1.1358536521387682e-11,
];

#[inline(always)]
fn splat<V: LaneVector>(v: f64) -> V {
    V::splat(v)
}

/// `c[0] + c[1] z + ... + c[5] z^5`.
#[inline(always)]
fn polynomial<V: LaneVector>(z: V, c: &[f64; 6]) -> V {
    let mut p = splat(c[5]);
    for k in (0..5).rev() {
        p = p * z + splat(c[k]);
    }
    p
}

/// `(sin x, cos x)` lane by lane.
#[inline(always)]
pub(crate) fn sin_cos<V: LaneVector>(x: V) -> (V, V) {
    let xa = x.abs();
    if splat::<V>(REDUCTION_LIMIT).any_lt(xa) {
        let lanes = x.to_array().map(f64::sin_cos);
        return (V::from_array(lanes.map(|p| p.0)), V::from_array(lanes.map(|p| p.1)));
    }
    let t = xa * splat(core::f64::consts::FRAC_2_PI) + splat(ROUNDING);
    let k = t - splat(ROUNDING);
    let r = xa - k * splat(PIO2[0]) - k * splat(PIO2[1]) - k * splat(PIO2[2]);
    let r2 = r * r;
    let s = r + r * r2 * polynomial(r2, &SIN);
    let c = (splat::<V>(1.0) - r2 * splat(0.5)) + r2 * r2 * polynomial(r2, &COS);
    // quadrant k mod 4, from the low bits of t
    V::apply_quadrant(t, x, s, c)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ulps(a: f64, b: f64) -> u64 {
        if a == b {
            return 0;
        }
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    /// Within 2 ulps of `std` (or 1e-16 absolute near the zeros), for 120 000 arguments up to
    /// the reduction limit and beyond, with the signs of zero and the non-finite cases.
    #[test]
    fn lanes_match_std() {
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for scale in [1.0, 4.0, 100.0, 1e4, 1e6, 1e9] {
            for _ in 0..5000 {
                let lanes: [f64; 4] = std::array::from_fn(|_| (2.0 * next() - 1.0) * scale);
                let (s, c) = sin_cos(f64x4::new(lanes));
                for (i, x) in lanes.iter().enumerate() {
                    let (es, ec) = x.sin_cos();
                    let (gs, gc) = (s.to_array()[i], c.to_array()[i]);
                    assert!(ulps(gs, es) <= 2 || (gs - es).abs() < 1e-16, "sin {x}: {gs} vs {es}");
                    assert!(ulps(gc, ec) <= 2 || (gc - ec).abs() < 1e-16, "cos {x}: {gc} vs {ec}");
                }
            }
        }
        let (s, c) = sin_cos(f64x4::new([0.0, -0.0, f64::NAN, f64::INFINITY]));
        let (s, c) = (s.to_array(), c.to_array());
        assert_eq!((s[0].to_bits(), s[1].to_bits(), c[0], c[1]), (0.0_f64.to_bits(), (-0.0_f64).to_bits(), 1.0, 1.0));
        assert!(s[2].is_nan() && c[2].is_nan() && s[3].is_nan() && c[3].is_nan());
    }
}
