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
