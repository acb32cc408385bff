//! Gradients, Jacobians and Hessians of functions of nalgebra vectors, by forward AD.
//!
//! Write the function once, generic over [`Scalar`](crate::Scalar), and pass it here:
//!
//! - fixed size (`SVector<_, N>`): one pass with `N` tangents ([`gradient`], [`jacobian`]),
//!   or one pass of nested duals ([`hessian`]); no heap.
//! - dynamic size (`DVector`, e.g. a robot read from a file): passes of [`DYN_CHUNK`]
//!   tangents at a time, the function evaluated on [`DynDual`] ([`gradient_dyn`],
//!   [`jacobian_dyn`]) or [`DynHyperDual`] ([`hessian_dyn`]).
//!
//! The containers are nalgebra's: these helpers only hold values, so no linear algebra
//! library is faster here, and the results plug into the rest of the nalgebra API.

use nalgebra::{DMatrix, DVector, SMatrix, SVector};

use crate::ad::{Dual, DualVec};

/// Tangents per pass of the dynamic-size helpers.
pub const DYN_CHUNK: usize = 8;

/// The scalar the dynamic-size [`gradient_dyn`] and [`jacobian_dyn`] evaluate on.
pub type DynDual = DualVec<f64, DYN_CHUNK>;

/// The scalar [`hessian_dyn`] evaluates on: one inner tangent (a column of the Hessian),
/// [`DYN_CHUNK`] outer ones (rows).
pub type DynHyperDual = DualVec<Dual<f64>, DYN_CHUNK>;

fn seeded_vector<const N: usize>(x: &SVector<f64, N>) -> SVector<DualVec<f64, N>, N> {
    SVector::from_fn(|i, _| DualVec::seeded(x[i], i))
}

/// Value and gradient of `f: R^N -> R`, in one pass with `N` tangents.
///
/// ```
/// use dq_core::{Scalar, ad::matrix::gradient};
/// use nalgebra::{SVector, Vector2};
/// fn f<S: Scalar>(x: &SVector<S, 2>) -> S {
///     x[0] * x[0] * x[1] + x[1].sin()
/// }
/// let (v, g) = gradient(|x| f(x), &Vector2::new(3.0, 0.0));
/// assert_eq!((v, g), (0.0, Vector2::new(0.0, 10.0)));
/// ```
#[must_use]
pub fn gradient<const N: usize>(
    f: impl Fn(&SVector<DualVec<f64, N>, N>) -> DualVec<f64, N>,
    x: &SVector<f64, N>,
) -> (f64, SVector<f64, N>) {
    let y = f(&seeded_vector(x));
    (y.re, SVector::from(y.eps))
}

/// Value and Jacobian (`M x N`) of `f: R^N -> R^M`, in one pass with `N` tangents.
///
/// ```
/// use dq_core::{Scalar, ad::matrix::jacobian};
/// use nalgebra::{Matrix2, SVector, Vector2};
/// fn polar<S: Scalar>(x: &SVector<S, 2>) -> SVector<S, 2> {
///     SVector::from([x[0] * x[1].cos(), x[0] * x[1].sin()])
/// }
/// let (y, j) = jacobian(|x| polar(x), &Vector2::new(2.0, 0.0));
/// assert_eq!(y, Vector2::new(2.0, 0.0));
/// assert_eq!(j, Matrix2::new(1.0, 0.0, 0.0, 2.0));
/// ```
#[must_use]
pub fn jacobian<const N: usize, const M: usize>(
    f: impl Fn(&SVector<DualVec<f64, N>, N>) -> SVector<DualVec<f64, N>, M>,
    x: &SVector<f64, N>,
) -> (SVector<f64, M>, SMatrix<f64, M, N>) {
    let y = f(&seeded_vector(x));
    (y.map(|v| v.re), SMatrix::from_fn(|i, j| y[i].eps[j]))
}

/// Value, gradient and Hessian of `f: R^N -> R`, in one pass of nested duals
/// (`N` tangents of `N` tangents; the Hessian is symmetric to rounding).
///
/// ```
/// use dq_core::{Scalar, ad::matrix::hessian};
/// use nalgebra::{Matrix2, SVector, Vector2};
/// fn f<S: Scalar>(x: &SVector<S, 2>) -> S {
///     x[0] * x[0] * x[1]
/// }
/// let (v, g, h) = hessian(|x| f(x), &Vector2::new(3.0, 2.0));
/// assert_eq!((v, g), (18.0, Vector2::new(12.0, 9.0)));
/// assert_eq!(h, Matrix2::new(4.0, 6.0, 6.0, 0.0));
/// ```
#[must_use]
#[allow(clippy::type_complexity)]
pub fn hessian<const N: usize>(
    f: impl Fn(&SVector<DualVec<DualVec<f64, N>, N>, N>) -> DualVec<DualVec<f64, N>, N>,
    x: &SVector<f64, N>,
) -> (f64, SVector<f64, N>, SMatrix<f64, N, N>) {
    let seeded = SVector::from_fn(|i, _| {
        let mut eps = [DualVec::constant(0.0); N];
        eps[i] = DualVec::constant(1.0);
        DualVec::new(DualVec::seeded(x[i], i), eps)
    });
    let y = f(&seeded);
    (y.re.re, SVector::from(y.re.eps), SMatrix::from_fn(|i, j| y.eps[i].eps[j]))
}

/// `x` as [`DynDual`]s with the coordinates `start..start + DYN_CHUNK` seeded.
fn seeded_chunk(x: &DVector<f64>, start: usize) -> DVector<DynDual> {
    DVector::from_fn(x.len(), |i, _| DynDual::seeded(x[i], i.wrapping_sub(start)))
}

/// Value and gradient of `f: R^n -> R` for a size known only at run time, in
/// `ceil(n / DYN_CHUNK)` passes.
///
/// ```
/// use dq_core::{Scalar, ad::matrix::gradient_dyn};
/// use nalgebra::DVector;
/// fn sum_of_squares<S: Scalar>(x: &DVector<S>) -> S {
///     x.iter().fold(S::zero(), |acc, &v| acc + v * v)
/// }
/// let x = DVector::from_fn(20, |i, _| i as f64);
/// let (v, g) = gradient_dyn(|x| sum_of_squares(x), &x);
/// assert_eq!(v, 2470.0);
/// assert_eq!(g, x * 2.0);
/// ```
#[must_use]
pub fn gradient_dyn(f: impl Fn(&DVector<DynDual>) -> DynDual, x: &DVector<f64>) -> (f64, DVector<f64>) {
    let (y, j) = jacobian_dyn(|d| DVector::from_element(1, f(d)), x);
    (y[0], j.row(0).transpose())
}

/// Value and Jacobian (`m x n`) of `f: R^n -> R^m` for sizes known only at run time, in
/// `ceil(n / DYN_CHUNK)` passes (`m` is read from the first pass).
///
/// ```
/// use dq_core::{Scalar, ad::matrix::jacobian_dyn};
/// use nalgebra::{DMatrix, DVector};
/// fn cumulative<S: Scalar>(x: &DVector<S>) -> DVector<S> {
///     let mut acc = S::zero();
///     x.map(|v| { acc += v; acc })
/// }
/// let (y, j) = jacobian_dyn(|x| cumulative(x), &DVector::from_element(12, 1.0));
/// assert_eq!(y[11], 12.0);
/// assert_eq!(j, DMatrix::from_fn(12, 12, |i, k| if k <= i { 1.0 } else { 0.0 }));
/// ```
#[must_use]
pub fn jacobian_dyn(
    f: impl Fn(&DVector<DynDual>) -> DVector<DynDual>,
    x: &DVector<f64>,
) -> (DVector<f64>, DMatrix<f64>) {
    let n = x.len();
    let first = f(&seeded_chunk(x, 0));
    let value = first.map(|v| v.re);
    let mut j = DMatrix::zeros(first.len(), n);
    let mut fill = |y: &DVector<DynDual>, start: usize| {
        for (i, yi) in y.iter().enumerate().take(j.nrows()) {
            for k in 0..DYN_CHUNK.min(n - start) {
                j[(i, start + k)] = yi.eps[k];
            }
        }
    };
    fill(&first, 0);
    for start in (DYN_CHUNK..n).step_by(DYN_CHUNK) {
        fill(&f(&seeded_chunk(x, start)), start);
    }
    (value, j)
}

/// Value, gradient and Hessian of `f: R^n -> R` for a size known only at run time: one
/// pass per column and [`DYN_CHUNK`] rows, `n ceil(n / DYN_CHUNK)` passes.
///
/// ```
/// use dq_core::{Scalar, ad::matrix::hessian_dyn};
/// use nalgebra::{DMatrix, DVector};
/// fn f<S: Scalar>(x: &DVector<S>) -> S {
///     x[0] * x[1] + x[2] * x[2] * 0.5
/// }
/// let (v, g, h) = hessian_dyn(|x| f(x), &DVector::from_vec(vec![2.0, 3.0, 4.0]));
/// assert_eq!((v, g.as_slice()), (14.0, &[3.0, 2.0, 4.0][..]));
/// assert_eq!(h, DMatrix::from_row_slice(3, 3, &[0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]));
/// ```
#[must_use]
pub fn hessian_dyn(
    f: impl Fn(&DVector<DynHyperDual>) -> DynHyperDual,
    x: &DVector<f64>,
) -> (f64, DVector<f64>, DMatrix<f64>) {
    let n = x.len();
    let (mut value, mut grad, mut h) = (0.0, DVector::zeros(n), DMatrix::zeros(n, n));
    for col in 0..n {
        for start in (0..n.max(1)).step_by(DYN_CHUNK) {
            let seeded = DVector::from_fn(n, |i, _| {
                let inner = if i == col { Dual::variable(x[i]) } else { Dual::constant(x[i]) };
                DynHyperDual::seeded(inner, i.wrapping_sub(start))
            });
            let y = f(&seeded);
            value = y.re.re;
            grad[col] = y.re.eps[0];
            for k in 0..DYN_CHUNK.min(n - start) {
                h[(start + k, col)] = y.eps[k].eps[0];
            }
        }
    }
    if n == 0 {
        value = f(&DVector::zeros(0)).re.re;
    }
    (value, grad, h)
}
