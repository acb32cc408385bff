/// `(sin(x), cos(x))` without a call: `x` reduced by `n pi/2`, with `pi/2` split into two
/// 33-bit parts and a remainder (good to 118 bits, enough near every multiple), then fdlibm's
/// polynomials of sine and cosine on `[-pi/4, pi/4]` and the quadrant `n mod 4`.
/// Within 1 ulp of the math library's `sin` and `cos`; `|x| >= 1e6`, NaN and infinities
/// are left to them.
#[inline(always)]
fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() < 1.0e6 {
        // adding 1.5 * 2^52 rounds to an integer, which the low bits then hold
        let shifted = x * std::f64::consts::FRAC_2_PI + 6_755_399_441_055_744.0;
        let n = shifted - 6_755_399_441_055_744.0;
        // x - n pi/2 = y + tail; n times each part of pi/2 is exact for |n| < 2^20
        let t = x - n * 1.570_796_326_734_125_6;
        let w = n * 6.077_100_506_303_966e-11;
        let r = t - w;
        let w = n * 2.022_266_248_795_950_6e-21 - ((t - r) - w);
        let y = r - w;
        let tail = (r - y) - w;
        // the polynomials in z = y^2 by Estrin's scheme (in powers of z^2): shorter chains
        let z = y * y;
        let v = z * y;
        let zz = z * z;
        let p = (8.333_333_333_322_49e-3 + z * -1.984_126_982_985_795e-4)
            + zz * ((2.755_731_370_707_006_8e-6 + z * -2.505_076_025_340_686_3e-8) + zz * 1.589_690_995_211_55e-10);
        let sin = y - ((z * (0.5 * tail - v * p) - tail) - v * (-0.166_666_666_666_666_32));
        let p = z * ((0.041_666_666_666_666_6 + z * -0.001_388_888_888_887_411) + zz * 2.480_158_728_947_673e-5)
            + zz * zz
                * ((-2.755_731_435_139_066_3e-7 + z * 2.087_572_321_298_175e-9) + zz * (-1.135_964_755_778_819_5e-11));
        let half = 0.5 * z;
        let w = 1.0 - half;
        let cos = w + (((1.0 - w) - half) + (z * p - y * tail));
        let quadrant = shifted.to_bits() & 3;
        let (sin, cos) = if quadrant & 1 == 0 { (sin, cos) } else { (cos, -sin) };
        if quadrant & 2 == 0 { (sin, cos) } else { (-sin, -cos) }
    } else {
        (x.sin(), x.cos())
    }
}

/// [`sin_cos`] of `N` arguments: four at a time with AVX2 when `AVX2` (the caller is
/// compiled for it), else one by one; the same bits either way.
#[inline(always)]
fn sin_cos_lanes<const AVX2: bool, const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
    let (mut sines, mut cosines) = ([0.0; N], [0.0; N]);
    #[cfg(target_arch = "x86_64")]
    if AVX2 {
        for start in (0..N).step_by(4) {
            let lanes: [f64; 4] = std::array::from_fn(|j| if start + j < N { x[start + j] } else { 0.0 });
            // SAFETY: `AVX2` says the CPU has AVX2
            let (s, c) = unsafe { sin_cos_avx2(lanes) };
            for j in 0..4.min(N - start) {
                (sines[start + j], cosines[start + j]) = (s[j], c[j]);
            }
        }
        return (sines, cosines);
    }
    for i in 0..N {
        (sines[i], cosines[i]) = sin_cos(x[i]);
    }
    (sines, cosines)
}

/// [`sin_cos`] of four arguments in the lanes of AVX2 registers: lane by lane the same
/// operations in the same order (no fused product and sum), so the same bits.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
fn sin_cos_avx2(x: [f64; 4]) -> ([f64; 4], [f64; 4]) {
    use std::arch::x86_64::{
        __m256d, _CMP_LT_OQ, _mm256_add_epi64, _mm256_add_pd as add, _mm256_and_si256, _mm256_andnot_pd,
        _mm256_blendv_pd, _mm256_castpd_si256, _mm256_castsi256_pd, _mm256_cmp_pd, _mm256_cmpeq_epi64,
        _mm256_movemask_pd, _mm256_mul_pd as mul, _mm256_set_pd, _mm256_set1_epi64x, _mm256_set1_pd as splat,
        _mm256_slli_epi64, _mm256_storeu_pd, _mm256_sub_pd as sub, _mm256_xor_pd,
    };
    let v = _mm256_set_pd(x[3], x[2], x[1], x[0]);
    let shifted = add(mul(v, splat(std::f64::consts::FRAC_2_PI)), splat(6_755_399_441_055_744.0));
    let n = sub(shifted, splat(6_755_399_441_055_744.0));
    let t = sub(v, mul(n, splat(1.570_796_326_734_125_6)));
    let w = mul(n, splat(6.077_100_506_303_966e-11));
    let r = sub(t, w);
    let w = sub(mul(n, splat(2.022_266_248_795_950_6e-21)), sub(sub(t, r), w));
    let y = sub(r, w);
    let tail = sub(sub(r, y), w);
    let z = mul(y, y);
    let cube = mul(z, y);
    let zz = mul(z, z);
    let p = add(
        add(splat(8.333_333_333_322_49e-3), mul(z, splat(-1.984_126_982_985_795e-4))),
        mul(
            zz,
            add(
                add(splat(2.755_731_370_707_006_8e-6), mul(z, splat(-2.505_076_025_340_686_3e-8))),
                mul(zz, splat(1.589_690_995_211_55e-10)),
            ),
        ),
    );
    let sin = sub(
        y,
        sub(sub(mul(z, sub(mul(splat(0.5), tail), mul(cube, p))), tail), mul(cube, splat(-0.166_666_666_666_666_32))),
    );
    let p = add(
        mul(
            z,
            add(
                add(splat(0.041_666_666_666_666_6), mul(z, splat(-0.001_388_888_888_887_411))),
                mul(zz, splat(2.480_158_728_947_673e-5)),
            ),
        ),
        mul(
            mul(zz, zz),
            add(
                add(splat(-2.755_731_435_139_066_3e-7), mul(z, splat(2.087_572_321_298_175e-9))),
                mul(zz, splat(-1.135_964_755_778_819_5e-11)),
            ),
        ),
    );
    let half = mul(splat(0.5), z);
    let w = sub(splat(1.0), half);
    let cos = add(w, add(sub(sub(splat(1.0), w), half), sub(mul(z, p), mul(y, tail))));
    // quadrant n mod 4 = 1, 2, 3: (cos, -sin), (-sin, -cos), (-cos, sin)
    let quadrant = _mm256_castpd_si256(shifted);
    let one = _mm256_set1_epi64x(1);
    let two = _mm256_set1_epi64x(2);
    let odd = _mm256_castsi256_pd(_mm256_cmpeq_epi64(_mm256_and_si256(quadrant, one), one));
    // the sign bits: bit 1 of n for the sine, of n + 1 for the cosine, moved to bit 63
    let sin_sign = _mm256_castsi256_pd(_mm256_slli_epi64::<62>(_mm256_and_si256(quadrant, two)));
    let cos_sign = _mm256_castsi256_pd(_mm256_slli_epi64::<62>(_mm256_and_si256(_mm256_add_epi64(quadrant, one), two)));
    let sin_out: __m256d = _mm256_xor_pd(_mm256_blendv_pd(sin, cos, odd), sin_sign);
    let cos_out: __m256d = _mm256_xor_pd(_mm256_blendv_pd(cos, sin, odd), cos_sign);
    let (mut sines, mut cosines) = ([0.0; 4], [0.0; 4]);
    // SAFETY: each store writes the four doubles of an array of four
    unsafe {
        _mm256_storeu_pd(sines.as_mut_ptr(), sin_out);
        _mm256_storeu_pd(cosines.as_mut_ptr(), cos_out);
    }
    let abs = _mm256_andnot_pd(splat(-0.0), v);
    if _mm256_movemask_pd(_mm256_cmp_pd::<_CMP_LT_OQ>(abs, splat(1.0e6))) != 0b1111 {
        // |x| >= 1e6, NaN or infinite in some lane: the math library there
        for j in 0..4 {
            if x[j].abs() >= 1.0e6 || x[j].is_nan() {
                (sines[j], cosines[j]) = (x[j].sin(), x[j].cos());
            }
        }
    }
    (sines, cosines)
}
