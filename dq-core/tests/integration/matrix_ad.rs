//! The nalgebra AD helpers against central differences, fixed-size against dynamic-size.

use dq_core::Scalar;
use dq_core::ad::matrix::{gradient, gradient_dyn, hessian, hessian_dyn, jacobian, jacobian_dyn};
use nalgebra::{DVector, SVector};

/// A function with couplings between all coordinates, across the chunk boundary.
fn f<S: Scalar>(x: &[S]) -> S {
    let mut acc = S::zero();
    for (i, &v) in x.iter().enumerate() {
        let next = x[(i + 1) % x.len()];
        acc += (v * next).sin() * 0.5 + v * v * (i as f64 + 1.0) - (v * v + 3.0).recip() * 2.0;
    }
    acc
}

fn g<S: Scalar>(x: &[S]) -> Vec<S> {
    (0..x.len()).map(|i| (x[i] * 2.0).cos() * x[(i + 3) % x.len()] + x[i]).collect()
}

const N: usize = 11; // more than one chunk of 8 tangents

fn point() -> [f64; N] {
    std::array::from_fn(|i| 0.3 * i as f64 - 1.1)
}

fn central(h: f64, x: &[f64], i: usize, eval: impl Fn(&[f64]) -> f64) -> f64 {
    let (mut a, mut b) = (x.to_vec(), x.to_vec());
    a[i] += h;
    b[i] -= h;
    (eval(&a) - eval(&b)) / (2.0 * h)
}

#[test]
fn gradients_fixed_and_dynamic_match_central_differences() {
    let x = point();
    let (v, gf) = gradient(|d| f(d.as_slice()), &SVector::from(x));
    let (vd, gd) = gradient_dyn(|d| f(d.as_slice()), &DVector::from_row_slice(&x));
    assert_eq!(v, f(&x));
    assert_eq!(vd, v);
    for i in 0..N {
        let fd = central(1e-6, &x, i, f);
        assert!((gf[i] - fd).abs() < 1e-7, "d f / d x{i}: {} vs {fd}", gf[i]);
        assert_eq!(gd[i], gf[i]);
    }
}

#[test]
fn jacobians_fixed_and_dynamic_match_central_differences() {
    let x = point();
    let (y, jf) = jacobian::<N, N>(|d| SVector::from_iterator(g(d.as_slice())), &SVector::from(x));
    let (yd, jd) = jacobian_dyn(|d| DVector::from_vec(g(d.as_slice())), &DVector::from_row_slice(&x));
    assert_eq!(y.as_slice(), g(&x).as_slice());
    assert_eq!(yd.as_slice(), y.as_slice());
    for r in 0..N {
        for c in 0..N {
            let fd = central(1e-6, &x, c, |p| g(p)[r]);
            assert!((jf[(r, c)] - fd).abs() < 1e-7, "J[{r},{c}] = {} vs {fd}", jf[(r, c)]);
            assert_eq!(jd[(r, c)], jf[(r, c)]);
        }
    }
}

#[test]
fn hessians_fixed_and_dynamic_match_differences_of_the_gradient() {
    let x = point();
    let (_, _, hf) = hessian(|d| f(d.as_slice()), &SVector::from(x));
    let (_, gd, hd) = hessian_dyn(|d| f(d.as_slice()), &DVector::from_row_slice(&x));
    let grad = |p: &[f64], k: usize| gradient_dyn(|d| f(d.as_slice()), &DVector::from_row_slice(p)).1[k];
    for r in 0..N {
        assert!((gd[r] - central(1e-6, &x, r, f)).abs() < 1e-7);
        for c in 0..N {
            let fd = central(1e-5, &x, c, |p| grad(p, r));
            assert!((hf[(r, c)] - fd).abs() < 1e-6, "H[{r},{c}] = {} vs {fd}", hf[(r, c)]);
            assert!((hd[(r, c)] - hf[(r, c)]).abs() < 1e-12);
            assert!((hf[(r, c)] - hf[(c, r)]).abs() < 1e-12);
        }
    }
}
