//! The sine and cosine the generated Rust computes inline (`src/symbolic/sin_cos.rs`, the
//! text the generator emits) against the math library: within 1 ulp everywhere, exact where
//! the library is exact, the library itself beyond the kernel's range.

include!("../../src/symbolic/sin_cos.rs");

/// Whether `a` is `b` or a neighbouring double of the same sign.
fn within_one_ulp(a: f64, b: f64) -> bool {
    a == b || (a.is_sign_negative() == b.is_sign_negative() && a.to_bits().abs_diff(b.to_bits()) <= 1)
}

fn check(x: f64) {
    let (sin, cos) = sin_cos(x);
    assert!(within_one_ulp(sin, x.sin()), "sin({x:e}) = {sin:e}, the library {:e}", x.sin());
    assert!(within_one_ulp(cos, x.cos()), "cos({x:e}) = {cos:e}, the library {:e}", x.cos());
}

#[test]
fn the_inline_sine_and_cosine_are_within_one_ulp_of_the_math_library() {
    // a xorshift sequence: magnitudes from 1e-300 to 1e6 (log-uniform) and uniform in +-10
    let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..100_000 {
        let sign = if next() < 0.5 { -1.0 } else { 1.0 };
        check(sign * 10f64.powf(-300.0 + 306.0 * next()));
        check(20.0 * next() - 10.0);
    }
}

#[test]
fn the_inline_sine_and_cosine_are_accurate_next_to_multiples_of_half_pi() {
    // where x - n pi/2 cancels most bits: the doubles nearest n pi/2 and their neighbours
    for n in (1..2000).chain([10_000, 100_000, 600_000]) {
        let x = n as f64 * std::f64::consts::FRAC_PI_2;
        for step in -3i64..=3 {
            let near = f64::from_bits(x.to_bits().wrapping_add_signed(step));
            check(near);
            check(-near);
        }
    }
}

#[test]
fn the_inline_sine_and_cosine_leave_the_rest_to_the_math_library() {
    for x in [0.0, -0.0, 5e-324, 1e-300, 1e6, -1e6, 3.5e6, 1e300, f64::MAX] {
        let (sin, cos) = sin_cos(x);
        assert_eq!((sin.to_bits(), cos.to_bits()), (x.sin().to_bits(), x.cos().to_bits()), "{x:e}");
    }
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let (sin, cos) = sin_cos(x);
        assert!(sin.is_nan() && cos.is_nan(), "{x}");
    }
}

/// `sin_cos_lanes` of `N` arguments, with and without AVX2, as bits.
fn lanes_bits<const N: usize>(x: [f64; N], avx2: bool) -> Vec<u64> {
    let (sines, cosines) = if avx2 {
        // SAFETY: the caller checked that the CPU has AVX2
        unsafe { lanes_avx2(x) }
    } else {
        sin_cos_lanes::<false, N>(x)
    };
    sines.iter().chain(&cosines).map(|v| v.to_bits()).collect()
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn lanes_avx2<const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
    sin_cos_lanes::<true, N>(x)
}

fn one_by_one_bits<const N: usize>(x: [f64; N]) -> Vec<u64> {
    let pairs = x.map(sin_cos);
    pairs.iter().map(|p| p.0.to_bits()).chain(pairs.iter().map(|p| p.1.to_bits())).collect()
}

/// Several arguments at once, in AVX2 lanes or not, give the bits of one at a time, in
/// every quadrant and when some lanes are left to the math library.
#[test]
fn the_lanes_give_the_bits_of_one_argument_at_a_time() {
    let avx2 = std::arch::is_x86_feature_detected!("avx2");
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    for k in 0..2_000 {
        let x: [f64; 4] = std::array::from_fn(|_| 20.0 * next() - 10.0);
        let y: [f64; 7] = std::array::from_fn(|i| match (k + i) % 9 {
            0 => f64::NAN,
            1 => 3.0e6 * (next() - 0.5),
            _ => 8.0 * next() - 4.0,
        });
        let z = [1e-3 * next()];
        assert_eq!(lanes_bits(x, false), one_by_one_bits(x), "{x:?}");
        assert_eq!(lanes_bits(y, false), one_by_one_bits(y), "{y:?}");
        assert_eq!(lanes_bits(z, false), one_by_one_bits(z), "{z:?}");
        if avx2 {
            assert_eq!(lanes_bits(x, true), one_by_one_bits(x), "AVX2 {x:?}");
            assert_eq!(lanes_bits(y, true), one_by_one_bits(y), "AVX2 {y:?}");
            assert_eq!(lanes_bits(z, true), one_by_one_bits(z), "AVX2 {z:?}");
        }
    }
}
