//! Value-and-derivative helpers on top of [`DualVec`].

use crate::ad::{Dual, DualVec};
use crate::scalar::Scalar;

/// The `N` independent variables at `x`: `x[i]` seeded with the tangent `e_i`.
///
/// ```
/// let [a, b] = dq_core::variables([1.0_f64, 2.0]);
/// assert_eq!((a.eps, b.eps), ([1.0, 0.0], [0.0, 1.0]));
/// ```
#[must_use]
pub fn variables<T: Scalar, const N: usize>(x: [T; N]) -> [DualVec<T, N>; N] {
    let mut i = 0;
    x.map(|xi| {
        let d = DualVec::seeded(xi, i);
        i += 1;
        d
    })
}

/// `x` as duals whose unknowns `first..first + N` are seeded (`x[first + k]` with the tangent
/// `e_k`) and the others constants: one pass of a Jacobian taken `N` columns at a time, for
/// any number of unknowns.
///
/// ```
/// let x = dq_core::variables_from::<f64, 2>(&[1.0, 2.0, 3.0], 1);
/// assert_eq!((x[0].eps, x[1].eps, x[2].eps), ([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]));
/// ```
#[must_use]
pub fn variables_from<T: Scalar, const N: usize>(x: &[T], first: usize) -> Vec<DualVec<T, N>> {
    x.iter()
        .enumerate()
        .map(|(i, &xi)| match i.checked_sub(first).filter(|k| *k < N) {
            Some(k) => DualVec::seeded(xi, k),
            None => DualVec::constant(xi),
        })
        .collect()
}

/// Value and derivative of a scalar function of one variable.
///
/// ```
/// use dq_core::Scalar;
/// let (y, dy) = dq_core::derivative(|x| x.sin() * x, 0.5_f64);
/// assert!((dy - (0.5_f64.cos() * 0.5 + 0.5_f64.sin())).abs() < 1e-15);
/// # let _ = y;
/// ```
#[must_use]
pub fn derivative<T: Scalar>(f: impl Fn(Dual<T>) -> Dual<T>, x: T) -> (T, T) {
    let y = f(Dual::variable(x));
    (y.re, y.eps[0])
}

/// Value and gradient of a scalar function of `N` variables.
///
/// ```
/// let (f, g) = dq_core::gradient(|[x, y]| x * x * y, [3.0_f64, 2.0]);
/// assert_eq!((f, g), (18.0, [12.0, 9.0]));
/// ```
#[must_use]
pub fn gradient<T: Scalar, const N: usize>(f: impl Fn([DualVec<T, N>; N]) -> DualVec<T, N>, x: [T; N]) -> (T, [T; N]) {
    let y = f(variables(x));
    (y.re, y.eps)
}

/// Value and Jacobian (`M` rows of `N`) of a function `[T; N] -> [T; M]`, in one pass.
///
/// ```
/// let (y, j) = dq_core::jacobian(|[x, y]| [x * y, x + y, x], [2.0_f64, 5.0]);
/// assert_eq!(y, [10.0, 7.0, 2.0]);
/// assert_eq!(j, [[5.0, 2.0], [1.0, 1.0], [1.0, 0.0]]);
/// ```
#[must_use]
pub fn jacobian<T: Scalar, const N: usize, const M: usize>(
    f: impl Fn([DualVec<T, N>; N]) -> [DualVec<T, N>; M],
    x: [T; N],
) -> ([T; M], [[T; N]; M]) {
    let y = f(variables(x));
    (y.map(|yi| yi.re), y.map(|yi| yi.eps))
}
