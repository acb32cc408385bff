//! AVX2 registers as the lanes of the batches: [`Avx`] implements [`LaneVector`] with
//! 256-bit instructions, so `Lanes<Avx>` runs the chains' generic pose on four
//! configurations per instruction, in one register where baseline x86-64 needs two.
//!
//! Soundness: `Avx` is private to this module and only created inside [`poses_in_groups`]'s
//! AVX2 copy, which runs after `has_avx2_fma()`; every `unsafe` block below relies on that.
//! The operations are those of `wide`'s SSE2 lanes, lane by lane in the same order, so both
//! give the same bits (the batches' tests compare them).

use std::arch::x86_64::{
    __m256d, _CMP_LT_OQ, _mm256_add_epi64, _mm256_add_pd, _mm256_and_pd, _mm256_and_si256, _mm256_andnot_pd,
    _mm256_blendv_pd, _mm256_castpd_si256, _mm256_castsi256_pd, _mm256_cmp_pd, _mm256_div_pd, _mm256_movemask_pd,
    _mm256_mul_pd, _mm256_set1_epi64x, _mm256_set1_pd, _mm256_setzero_si256, _mm256_slli_epi64, _mm256_sqrt_pd,
    _mm256_sub_epi64, _mm256_sub_pd, _mm256_xor_pd,
};
use std::ops::{Add, Div, Mul, Neg, Sub};

use dq_core::DualQuaternion;
use dq_core::simd::{LaneVector, Lanes};

use super::lanes::{LANE_DOF, groups_of_four};
use crate::chain::Chain;
use crate::cpu::has_avx2_fma;
use crate::error::RobotError;

/// An AVX2 instruction, on a CPU that has AVX2 (see the module's soundness note).
macro_rules! avx {
    ($e:expr) => {
        // SAFETY: `Avx` values exist only in code that runs after `has_avx2_fma()`
        unsafe { $e }
    };
}

/// Four `f64` lanes in one AVX register.
#[derive(Clone, Copy, Debug)]
struct Avx(__m256d);

macro_rules! binary {
    ($($tr:ident $method:ident $intrinsic:ident),*) => {$(
        impl $tr for Avx {
            type Output = Self;
            #[inline(always)]
            fn $method(self, rhs: Self) -> Self {
                Self(avx!($intrinsic(self.0, rhs.0)))
            }
        }
    )*};
}
binary!(Add add _mm256_add_pd, Sub sub _mm256_sub_pd, Mul mul _mm256_mul_pd, Div div _mm256_div_pd);

impl Neg for Avx {
    type Output = Self;
    /// `0 - x`, as `wide`'s lanes negate (so `-(+0)` is `+0`, unlike `f64`'s).
    #[inline(always)]
    fn neg(self) -> Self {
        Self(avx!(_mm256_sub_pd(_mm256_set1_pd(0.0), self.0)))
    }
}

impl Avx {
    /// The lanes where `self < other`, all ones.
    #[inline(always)]
    fn lt(self, other: Self) -> __m256d {
        avx!(_mm256_cmp_pd::<_CMP_LT_OQ>(self.0, other.0))
    }
}

impl LaneVector for Avx {
    #[inline(always)]
    fn splat(value: f64) -> Self {
        Self(avx!(_mm256_set1_pd(value)))
    }
    // the lanes in memory: no instruction of their own, so these inline into any caller
    #[inline(always)]
    fn from_array(lanes: [f64; 4]) -> Self {
        // SAFETY: `__m256d` is four `f64`s, and every bit pattern is valid
        Self(unsafe { std::mem::transmute::<[f64; 4], __m256d>(lanes) })
    }
    #[inline(always)]
    fn to_array(self) -> [f64; 4] {
        // SAFETY: as in `from_array`
        unsafe { std::mem::transmute::<__m256d, [f64; 4]>(self.0) }
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Self(avx!(_mm256_andnot_pd(_mm256_set1_pd(-0.0), self.0)))
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        Self(avx!(_mm256_sqrt_pd(self.0)))
    }
    #[inline(always)]
    fn any_lt(self, other: Self) -> bool {
        avx!(_mm256_movemask_pd(self.lt(other))) != 0
    }
    #[inline(always)]
    fn all_lt(self, other: Self) -> bool {
        avx!(_mm256_movemask_pd(self.lt(other))) == 0b1111
    }
    #[inline(always)]
    fn select_lt(self, other: Self, t: Self, f: Self) -> Self {
        Self(avx!(_mm256_blendv_pd(f.0, t.0, self.lt(other))))
    }
    #[inline(always)]
    fn apply_quadrant(t: Self, x: Self, s: Self, c: Self) -> (Self, Self) {
        // as `wide`'s lanes do it (see `LaneVector for wide::f64x4`)
        avx!({
            let bits = _mm256_castpd_si256(t.0);
            let one = _mm256_set1_epi64x(1);
            let swap = _mm256_castsi256_pd(_mm256_sub_epi64(_mm256_setzero_si256(), _mm256_and_si256(bits, one)));
            let sign = _mm256_set1_pd(-0.0);
            let sin_sign = _mm256_and_pd(_mm256_xor_pd(_mm256_castsi256_pd(_mm256_slli_epi64::<62>(bits)), x.0), sign);
            let cos_bits = _mm256_and_si256(_mm256_add_epi64(bits, one), _mm256_set1_epi64x(2));
            let cos_sign = _mm256_castsi256_pd(_mm256_slli_epi64::<62>(cos_bits));
            let sin = _mm256_xor_pd(_mm256_blendv_pd(s.0, c.0, swap), sin_sign);
            let cos = _mm256_xor_pd(_mm256_blendv_pd(c.0, s.0, swap), cos_sign);
            (Self(sin), Self(cos))
        })
    }
}

/// The poses of the groups of four configurations of `q4` into `o4` on AVX2 lanes, if
/// this CPU has AVX2 and FMA and `chain` is plain (its pose is then compiled into the AVX2
/// copy whole); `None`, with nothing done, otherwise.
pub(crate) fn poses_in_groups<'a>(
    chain: &Chain,
    q4: std::slice::ChunksExact<'a, f64>,
    o4: std::slice::ChunksExactMut<'a, DualQuaternion<f64>>,
) -> Option<Result<(), RobotError>> {
    if !has_avx2_fma() || chain.plain_sections().is_none() {
        return None;
    }
    // SAFETY: the CPU has AVX2 and FMA
    Some(unsafe { poses_avx2(chain, q4, o4) })
}

/// [`groups_of_four`] on AVX lanes, compiled for AVX2 (the chain's pose inlined into it).
#[target_feature(enable = "avx2,fma")]
fn poses_avx2<'a>(
    chain: &Chain,
    q4: std::slice::ChunksExact<'a, f64>,
    o4: std::slice::ChunksExactMut<'a, DualQuaternion<f64>>,
) -> Result<(), RobotError> {
    groups_of_four(chain, q4, o4, &mut [Lanes(Avx::splat(0.0)); LANE_DOF])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Coordinates, Section};
    use cc_description::TendonLayout;
    use dq_core::Scalar;
    use dq_core::simd::F64x4;
    use dq_core::{Quaternion, simd};

    /// The bits of four lanes.
    fn bits<V: LaneVector>(x: Lanes<V>) -> [u64; 4] {
        x.to_array().map(f64::to_bits)
    }

    #[test]
    fn avx_lanes_give_the_bits_of_the_sse2_lanes() {
        if !has_avx2_fma() {
            return; // nothing to compare on this CPU
        }
        // sine, cosine and sinc over every quadrant, signed zeros, non-finite lanes and
        // lanes beyond the reduction limit
        // points of the golden-ratio sequence in [-1, 1), scaled
        let point = |i: usize| 2.0 * (i as f64 * 0.618_033_988_749_894_9).fract() - 1.0;
        let mut groups: Vec<[f64; 4]> = vec![[0.0, -0.0, f64::NAN, f64::INFINITY], [1e-9, -3e-5, 0.2, 2e6]];
        for (k, scale) in [1e-3, 1.0, 10.0, 1e4, 1e7].into_iter().enumerate() {
            groups.extend((0..2000).map(|g| std::array::from_fn(|l| point(1 + 4 * (2000 * k + g) + l) * scale)));
        }
        for g in groups {
            let (a, b) = (F64x4::new(g), Lanes(Avx::from_array(g)));
            let ((sa, ca), (sb, cb)) = (a.sin_cos(), b.sin_cos());
            assert_eq!((bits(sa), bits(ca)), (bits(sb), bits(cb)), "sin_cos {g:?}");
            assert_eq!(bits(a.sinc_given_sin(sa)), bits(b.sinc_given_sin(sb)), "sinc {g:?}");
            assert_eq!(bits(a.sqrt().abs() - a), bits(b.sqrt().abs() - b), "arithmetic {g:?}");
            assert_eq!(bits(-a / 3.0), bits(-b / 3.0), "arithmetic {g:?}");
        }
    }

    #[test]
    fn avx_poses_give_the_bits_of_the_sse2_poses() {
        if !has_avx2_fma() {
            return;
        }
        let frame = |angle: f64| {
            DualQuaternion::from_rotation_translation(
                Quaternion::from_axis_angle([0.6, 0.8, 0.0], angle),
                [5.0, -7.0, 9.0],
            )
        };
        for n in [1, 2, 3, 6] {
            for framed in [false, true] {
                let mut b = Chain::builder("lanes");
                if framed {
                    b = b.base(frame(0.3)).tool(frame(-1.1));
                }
                for k in 0..n {
                    let mut s = Section::new(
                        format!("s{k}"),
                        150.0 + 40.0 * k as f64,
                        TendonLayout::evenly_spaced(4, 9.0).unwrap(),
                    )
                    .unwrap();
                    if k % 2 == 1 {
                        s = s.with_coordinates(Coordinates::BendingVector);
                    }
                    b = b.section(s);
                }
                let chain = b.build().unwrap();
                let dof = 2 * n;
                // groups that mix straight, tiny and large bends; the last one is rejected
                let mut qs: Vec<f64> = (0..64 * dof).map(|i| ((i * 7919 % 1000) as f64 * 0.0131).sin() * 3.0).collect();
                qs[..dof].fill(0.0);
                qs[dof] = 1e-7;
                qs[63 * dof] = f64::NAN;
                let run = |avx: bool| {
                    let mut out = vec![DualQuaternion::identity(); 64];
                    let (q4, o4) = (qs.chunks_exact(4 * dof), out.chunks_exact_mut(4));
                    let result = if avx {
                        poses_in_groups(&chain, q4, o4).unwrap()
                    } else {
                        groups_of_four(&chain, q4, o4, &mut [simd::F64x4::splat(0.0); LANE_DOF])
                    };
                    (
                        result.map_err(|e| e.to_string()),
                        out.iter().flat_map(|x| x.to_array().map(f64::to_bits)).collect::<Vec<_>>(),
                    )
                };
                let (avx, sse2) = (run(true), run(false));
                assert!(avx.0.is_err(), "the NaN configuration is rejected");
                assert_eq!(avx, sse2, "{n} sections, framed {framed}");
            }
        }
    }
}
