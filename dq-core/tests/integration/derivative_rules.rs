//! Every derivative rule against the analytic derivative and central differences.

use dq_core::{Dual, DualVec, Scalar};
use proptest::prelude::*;

type D = Dual<f64>;

/// Central difference with step h.
fn central(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
    (f(x + h) - f(x - h)) / (2.0 * h)
}

/// The derivative of `sin x / x`: the closed form away from 0, and its series below
/// |x| = 0.1, where `x cos x - sin x` cancels (at x = 3e-6 the closed form is off by 1e-5
/// relative, which once failed this test's 1e-12).
fn sinc_derivative(x: f64) -> f64 {
    if x.abs() < 0.1 {
        let x2 = x * x;
        x * (-1.0 / 3.0 + x2 * (1.0 / 30.0 + x2 * (-1.0 / 840.0 + x2 * (1.0 / 45360.0 - x2 / 3991680.0))))
    } else {
        (x * x.cos() - x.sin()) / (x * x)
    }
}

/// (name, AD function, f64 function, analytic derivative)
#[allow(clippy::type_complexity)]
fn rules() -> Vec<(&'static str, fn(D) -> D, fn(f64) -> f64, fn(f64) -> f64)> {
    vec![
        ("sin", |x| x.sin(), f64::sin, f64::cos),
        ("cos", |x| x.cos(), f64::cos, |x| -x.sin()),
        ("tan", |x| x.tan(), f64::tan, |x| 1.0 / (x.cos() * x.cos())),
        ("asin", |x| (x * D::from_f64(0.3)).asin(), |x| (0.3 * x).asin(), |x| 0.3 / (1.0 - 0.09 * x * x).sqrt()),
        ("acos", |x| (x * D::from_f64(0.3)).acos(), |x| (0.3 * x).acos(), |x| -0.3 / (1.0 - 0.09 * x * x).sqrt()),
        ("atan", |x| x.atan(), f64::atan, |x| 1.0 / (1.0 + x * x)),
        ("sqrt", |x| (x * x + D::from_f64(1.0)).sqrt(), |x| (x * x + 1.0).sqrt(), |x| x / (x * x + 1.0).sqrt()),
        ("exp", |x| x.exp(), f64::exp, f64::exp),
        ("ln", |x| (x * x + D::from_f64(1.0)).ln(), |x| (x * x + 1.0).ln(), |x| 2.0 * x / (x * x + 1.0)),
        ("powi", |x| x.powi(3), |x| x.powi(3), |x| 3.0 * x * x),
        (
            "powf",
            |x| (x * x + D::from_f64(1.0)).powf(D::from_f64(1.5)),
            |x| (x * x + 1.0).powf(1.5),
            |x| 3.0 * x * (x * x + 1.0).sqrt(),
        ),
        ("abs", |x| (x - D::from_f64(0.05)).abs(), |x| (x - 0.05).abs(), |x| (x - 0.05).signum()),
        (
            "recip",
            |x| (x * x + D::from_f64(1.0)).recip(),
            |x| 1.0 / (x * x + 1.0),
            |x| -2.0 * x / (x * x + 1.0).powi(2),
        ),
        (
            "div",
            |x| x.sin() / (x * x + D::from_f64(2.0)),
            |x| x.sin() / (x * x + 2.0),
            |x| (x.cos() * (x * x + 2.0) - 2.0 * x * x.sin()) / (x * x + 2.0).powi(2),
        ),
        ("sinc", |x| x.sinc(), |x| if x == 0.0 { 1.0 } else { x.sin() / x }, sinc_derivative),
        ("cos_sqrt", |x| (x * x).cos_sqrt(), |x| x.abs().cos(), |x| -x.abs().sin() * x.signum()),
        (
            "sinc_sqrt of a quarter square",
            |x| (x * x * D::from_f64(0.25)).sinc_sqrt(),
            |x| if x == 0.0 { 1.0 } else { (x / 2.0).sin() / (x / 2.0) },
            |x| 0.5 * sinc_derivative(x / 2.0),
        ),
    ]
}

proptest! {
    #[test]
    fn every_rule_matches_analytic_and_central_differences(x in -1.5..1.5_f64) {
        for (name, ad, f, df) in rules() {
            let y = ad(D::variable(x));
            prop_assert!((y.re - f(x)).abs() < 1e-14 * (1.0 + f(x).abs()), "{name} value at {x}");
            let exact = df(x);
            prop_assert!((y.eps[0] - exact).abs() < 1e-12 * (1.0 + exact.abs()), "{name}' at {x}: {} vs {exact}", y.eps[0]);
            if name != "abs" || (x - 0.05).abs() > 1e-3 {
                let fd = central(f, x, 1e-6);
                prop_assert!((y.eps[0] - fd).abs() < 1e-7 * (1.0 + exact.abs()), "{name}' vs FD at {x}");
            }
        }
    }

    #[test]
    fn two_argument_rules(y in -2.0..2.0_f64, x in 0.1..2.0_f64) {
        let [dy, dx] = dq_core::variables([y, x]);
        let a = dy.atan2(dx);
        let r2 = x * x + y * y;
        prop_assert!((a.re - y.atan2(x)).abs() < 1e-15);
        prop_assert!((a.eps[0] - x / r2).abs() < 1e-14 && (a.eps[1] + y / r2).abs() < 1e-14);
        let h = dy.hypot(dx);
        let n = y.hypot(x);
        prop_assert!((h.eps[0] - y / n).abs() < 1e-14 && (h.eps[1] - x / n).abs() < 1e-14);
        // atan2 in all four quadrants
        let neg = (-dy).atan2(-dx);
        prop_assert!((neg.re - (-y).atan2(-x)).abs() < 1e-15);
    }

    #[test]
    fn special_functions_are_continuous_across_the_series_switch(d in -1e-9..1e-9_f64) {
        // the switch is at s = 1/4; both branches agree to rounding there, in value and slope
        let s = 0.25 + d;
        let v = Dual::variable(s);
        for (a, b) in [(v.cos_sqrt(), (s.sqrt()).cos()), (v.sinc_sqrt(), s.sqrt().sin() / s.sqrt())] {
            prop_assert!((a.re - b).abs() < 2e-16);
        }
        let slope = v.sinc_sqrt().eps[0];
        let x = s.sqrt();
        let exact = (x.cos() - x.sin() / x) / (2.0 * s);
        prop_assert!((slope - exact).abs() < 1e-14);
    }
}

#[test]
fn special_functions_are_exact_at_zero() {
    let zero = D::variable(0.0);
    let s = zero.sinc();
    assert_eq!((s.re, s.eps[0]), (1.0, 0.0));
    let c = zero.cos_sqrt();
    assert_eq!((c.re, c.eps[0]), (1.0, -0.5));
    let k = zero.sinc_sqrt();
    assert_eq!(k.re, 1.0);
    assert!((k.eps[0] + 1.0 / 6.0).abs() < 1e-17);
    let quarter = zero * D::from_f64(0.25);
    let ch = quarter.cos_sqrt();
    assert!((ch.eps[0] + 1.0 / 8.0).abs() < 1e-17);
    let kh = quarter.sinc_sqrt();
    assert!((kh.eps[0] + 1.0 / 24.0).abs() < 1e-17);
    assert!(s.is_finite() && c.is_finite() && k.is_finite());
}

#[test]
fn naive_sqrt_of_a_dual_is_not_finite_at_zero() {
    // the reason the special functions exist: d sqrt(u^2+v^2) is 0/0 at the origin
    let [u, v] = dq_core::variables([0.0_f64, 0.0]);
    let phi = (u * u + v * v).sqrt();
    assert!(!phi.is_finite());
    // while the bending-vector form is exact there
    let k = ((u * u + v * v) * dq_core::DualVec::from_f64(0.25)).sinc_sqrt();
    assert_eq!((k.re, k.eps), (1.0, [0.0, 0.0]));
}

#[test]
fn nested_duals_give_second_derivatives() {
    // f = sin(x) x at 0.7: f'' = 2 cos x - x sin x
    let x = 0.7_f64;
    let inner = Dual::variable(x);
    let outer: Dual<Dual<f64>> = DualVec::new(inner, [Dual::constant(1.0)]);
    let f = outer.sin() * outer;
    let second = f.eps[0].eps[0];
    assert!((second - (2.0 * x.cos() - x * x.sin())).abs() < 1e-14);
    // second derivative of sinc at 0 is -1/3, exactly from the series
    let z: Dual<Dual<f64>> = DualVec::new(Dual::variable(0.0), [Dual::constant(1.0)]);
    assert!((z.sinc().eps[0].eps[0] + 1.0 / 3.0).abs() < 1e-16);
}

#[test]
fn jacobian_helper_matches_central_differences() {
    let f = |[a, b, c]: [DualVec<f64, 3>; 3]| [a * b.sin() + c, (a * c).exp() - b, (a * a + b * b + c * c).sqrt()];
    let x = [0.3, -0.8, 1.1];
    let (_, j) = dq_core::jacobian(f, x);
    let plain = |x: [f64; 3]| f(x.map(DualVec::constant)).map(|d| d.re);
    for col in 0..3 {
        let (mut xp, mut xm) = (x, x);
        xp[col] += 1e-6;
        xm[col] -= 1e-6;
        let (fp, fm) = (plain(xp), plain(xm));
        for row in 0..3 {
            let fd = (fp[row] - fm[row]) / 2e-6;
            assert!((j[row][col] - fd).abs() < 1e-8, "J[{row}][{col}] = {} vs {fd}", j[row][col]);
        }
    }
}

/// `x op c` and `c op x` with an `f64` constant agree with the all-dual expression, on
/// plain, nested and symbolic scalars.
#[test]
fn f64_constants_mix_with_every_scalar_on_both_sides() {
    fn generic<S: dq_core::Scalar>(x: S) -> S {
        (x * 3.0 + 1.5) / 2.0 - 0.25
    }
    let x = Dual::variable(0.7_f64);
    let c = |v: f64| Dual::constant(v);
    let full = (x * c(3.0) + c(1.5)) / c(2.0) - c(0.25);
    let mixed = generic(x);
    assert_eq!((mixed.re, mixed.eps), (full.re, full.eps));
    let left = 2.0 / x + 3.0 * x - (1.0 - x) + (4.0 + x);
    let left_full = c(2.0) / x + c(3.0) * x - (c(1.0) - x) + (c(4.0) + x);
    assert_eq!((left.re, left.eps), (left_full.re, left_full.eps));
    // nested: the second derivative of 2 / x at 0.7 is 4 / x^3
    let xx = dq_core::DualVec::<Dual<f64>, 1>::new(Dual::variable(0.7), [Dual::constant(1.0)]);
    let y = 2.0 / xx;
    assert!((y.eps[0].eps[0] - 4.0 / 0.7_f64.powi(3)).abs() < 1e-12);
    // symbolic: the constant is a node
    let e = dq_core::symbolic::trace(|| generic(dq_core::symbolic::Expr::variable(0)).evaluate(&[0.7])).unwrap();
    assert_eq!(e, generic(0.7));
    let e = dq_core::symbolic::trace(|| (2.0 * dq_core::symbolic::Expr::variable(0)).evaluate(&[0.7])).unwrap();
    assert_eq!(e, 1.4);
}

#[test]
fn nested_norms_are_differentiable_where_only_inner_components_vanish() {
    // |(x, y, z)| = hypot(hypot(x, y), z): at (0, 0, 2) its gradient is (0, 0, 1), not NaN
    let v: [dq_core::DualVec<f64, 3>; 3] = dq_core::variables([0.0, 0.0, 2.0]);
    let n = dq_core::vec3::norm(v);
    assert_eq!((n.re, n.eps), (2.0, [0.0, 0.0, 1.0]));
    let m = dq_core::vec3::norm(dq_core::variables([0.0, 0.0, -3.0]));
    assert_eq!(m.eps, [0.0, 0.0, -1.0]);
}

/// The rules at fixed points near 0, the failing input of a past run among them.
#[test]
fn every_rule_matches_its_derivative_near_zero() {
    for x in [-2.928_256_230_820_933_6e-6, 1e-9, 0.0, 0.099_999, 0.100_001] {
        for (name, ad, _, df) in rules() {
            let (got, exact) = (ad(D::variable(x)).eps[0], df(x));
            assert!((got - exact).abs() < 1e-12 * (1.0 + exact.abs()), "{name}' at {x}: {got} vs {exact}");
        }
    }
}
