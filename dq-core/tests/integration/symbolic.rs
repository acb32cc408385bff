//! The symbolic scalar against `f64`: the same generic code, traced and evaluated, gives the
//! same numbers; folding never changes a value; branches are reported.

use crate::common;

use approx::relative_eq;
use common::*;
use dq_core::symbolic::{Expr, Function, trace};
use dq_core::{DualQuaternion, Scalar};
use proptest::prelude::*;

fn symbolic_dq(first: u32) -> DualQuaternion<Expr> {
    DualQuaternion::from_array(std::array::from_fn(|i| Expr::variable(first + i as u32)))
}

proptest! {
    #[test]
    fn traced_products_evaluate_like_f64(a in dual_quaternion(), b in dual_quaternion()) {
        let traced = trace(|| (symbolic_dq(0) * symbolic_dq(8)).to_array()).unwrap();
        let inputs: Vec<f64> = a.to_array().into_iter().chain(b.to_array()).collect();
        let expected = (a * b).to_array();
        for (e, v) in traced.iter().zip(expected) {
            prop_assert!(relative_eq!(e.evaluate(&inputs), v, epsilon = 1e-12, max_relative = 1e-12));
        }
    }

    #[test]
    fn special_functions_evaluate_like_f64(x in -3.0..3.0_f64) {
        let v = Expr::variable(0);
        let s = x * x;
        let pairs = [
            (v.sinc(), x.sinc()),
            ((v * v).cos_sqrt(), s.cos_sqrt()),
            ((v * v).sinc_sqrt(), s.sinc_sqrt()),
            ((v * v).sinc_sqrt_slope(), s.sinc_sqrt_slope()),
            ((v * v).sinc_sqrt_slope_given(v.cos(), v.sinc()), s.sinc_sqrt_slope()),
            (v.sinc_slope_given(v.cos(), v.sinc()), x.sinc_slope()),
            (v.sin() * v.cos() + v.exp() / (v * v + Expr::from_f64(1.0)), x.sin() * x.cos() + x.exp() / (s + 1.0)),
        ];
        for (e, expected) in pairs {
            prop_assert!(relative_eq!(e.evaluate(&[x]), expected, epsilon = 1e-14, max_relative = 1e-14));
        }
    }

    #[test]
    fn folding_keeps_values(c in -5.0..5.0_f64, x in -5.0..5.0_f64) {
        let v = Expr::variable(0);
        let k = Expr::from_f64(c);
        let folded = [k * (Expr::from_f64(2.0) * -v), -(k * v) + Expr::from_f64(0.0), (v - v) * k + v * Expr::from_f64(1.0)];
        let expected = [c * 2.0 * -x, -(c * x), x];
        for (e, want) in folded.iter().zip(expected) {
            prop_assert!(relative_eq!(e.evaluate(&[x]), want, epsilon = 1e-12, max_relative = 1e-12));
        }
    }
}

#[test]
fn common_subexpressions_are_shared_and_branches_refused() {
    let [x, y] = Expr::variables::<2>();
    assert_eq!(x.sin() * y, y * x.sin()); // commutative nodes are one node
    let f = Function::new("f", 2, vec![x.sin() * y, x.sin() + y, x.sin()]);
    assert_eq!(f.rust().matches(".sin()").count(), 1);
    assert!(trace(|| x < y).is_err());
    assert!(trace(|| x.re()).is_err());
    assert!(trace(|| x.abs()).is_err());
    assert!(trace(|| (x * x).sinc_sqrt()).is_ok());
}

/// Every local `tK` of generated Rust is defined before it is read.
fn defined_before_use(rust: &str) {
    let mut defined = std::collections::HashSet::new();
    for line in rust.lines().map(str::trim).filter(|l| l.starts_with("let ") || l.starts_with('[')) {
        let (lhs, rhs) = line.split_once(" = ").unwrap_or(("", line));
        let locals = |text: &str| -> Vec<String> {
            text.split(|c: char| !c.is_ascii_alphanumeric() && c != '_')
                .filter(|w| w.len() > 1 && w.starts_with('t') && w[1..].chars().all(|c| c.is_ascii_digit()))
                .map(str::to_owned)
                .collect()
        };
        for used in locals(rhs) {
            assert!(defined.contains(&used), "{used} read before its definition in `{line}`");
        }
        defined.extend(locals(lhs));
    }
}

/// The sines and cosines of arguments that need none are one batch (`sin_cos_lanes`), after
/// the locals of their arguments; a sine of a sine, and a cosine of a `sinc` (which may read
/// a sine), are computed on their own after it.
#[test]
fn generated_rust_batches_the_angles_and_orders_what_depends_on_them() {
    let f = trace(|| {
        let [x, y, z] = Expr::variables::<3>();
        let half = x * 0.5;
        let outputs = vec![
            half.sin() * y.cos(),
            half.cos(),
            (z * 2.0).sin(),
            half.sin().sin(),
            x.sinc().cos(),
            y.sin() + half.sinc(),
        ];
        Function::new("f", 3, outputs)
    })
    .unwrap();
    let rust = f.rust();
    assert!(rust.contains("let ([t1, t10, t6], [t4, t2, _]) = sin_cos_lanes::<AVX2, 3>([t0, q[1], t5]);"), "{rust}");
    assert!(rust.contains("fn sin_cos_avx2(") && rust.contains("fn sin_cos("));
    let lone: Vec<&str> = rust.lines().filter(|l| l.contains("= sin_cos(t")).map(str::trim).collect();
    assert_eq!(lone, ["let t7 = sin_cos(t1).0;", "let t9 = sin_cos(t8).1;"], "{rust}");
    defined_before_use(&rust);
    // the cosine of a sinc that reads a batched sine comes after the batch
    let g = trace(|| {
        let [x, y] = Expr::variables::<2>();
        Function::new("g", 2, vec![x.sin() * y.cos(), x.sinc().cos()])
    })
    .unwrap();
    let rust = g.rust();
    assert!(rust.contains("sinc_with_sin(q[0], t") && rust.contains("sin_cos_lanes::<AVX2, 2>("), "{rust}");
    defined_before_use(&rust);
    // a single angle needs no batch, and no lanes are emitted
    let one = trace(|| Function::new("g", 1, vec![Expr::variable(0).sin() * Expr::variable(0).cos()])).unwrap().rust();
    assert!(one.contains("let (t0, t1) = sin_cos(q[0]);") && !one.contains("sin_cos_lanes"), "{one}");
}
