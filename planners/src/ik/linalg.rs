//! The small dense solves of an IK step: `dq = J^T (J J^T + lambda^2 I)^+ e`, with `J J^T`
//! of size 3x3 or 6x6 (nalgebra, on the stack) whatever the number of coordinates.

use nalgebra::{SMatrix, SVector};

/// Writes the minimum-norm (damped) step into `dq`. With `lambda2 = 0` this is the
/// Moore-Penrose pseudo-inverse (the paper's Eq. 36 where `J J^T` is invertible),
/// computed from the symmetric eigendecomposition of `J J^T` with eigenvalues below
/// `1e-12 * max` treated as zero.
pub(crate) fn min_norm_step(rows: usize, cols: &[[f64; 6]], e: &[f64; 6], lambda2: f64, dq: &mut [f64]) {
    match rows {
        3 => step::<3>(cols, e, lambda2, dq),
        _ => step::<6>(cols, e, lambda2, dq),
    }
}

macro_rules! pseudo_inverse_for {
    ($name:ident, $m:literal) => {
        fn $name(a: SMatrix<f64, $m, $m>, rhs: SVector<f64, $m>) -> SVector<f64, $m> {
            let eig = a.symmetric_eigen();
            let max = eig.eigenvalues.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            let mut y = SVector::<f64, $m>::zeros();
            for k in 0..$m {
                let lambda = eig.eigenvalues[k];
                if lambda > 1e-12 * max && lambda > 0.0 {
                    let v = eig.eigenvectors.column(k);
                    y += v * (v.dot(&rhs) / lambda);
                }
            }
            y
        }
    };
}
pseudo_inverse_for!(pseudo_inverse_3, 3);
pseudo_inverse_for!(pseudo_inverse_6, 6);

/// The Moore-Penrose solve `A^+ rhs` of a symmetric positive semi-definite 3x3 or 6x6 matrix.
trait PseudoInverse<const M: usize> {
    fn pseudo_solve(a: SMatrix<f64, M, M>, rhs: SVector<f64, M>) -> SVector<f64, M>;
}
struct Eigen;
impl PseudoInverse<3> for Eigen {
    fn pseudo_solve(a: SMatrix<f64, 3, 3>, rhs: SVector<f64, 3>) -> SVector<f64, 3> {
        pseudo_inverse_3(a, rhs)
    }
}
impl PseudoInverse<6> for Eigen {
    fn pseudo_solve(a: SMatrix<f64, 6, 6>, rhs: SVector<f64, 6>) -> SVector<f64, 6> {
        pseudo_inverse_6(a, rhs)
    }
}

/// `true` when `J J^T` (3x3 or 6x6) has an eigenvalue below `1e-12` of its largest: the
/// pseudo-inverse drops a direction there.
pub(crate) fn rank_deficient(rows: usize, cols: &[[f64; 6]]) -> bool {
    macro_rules! check {
        ($m:literal) => {{
            let eig = gram::<$m>(cols).symmetric_eigen();
            let max = eig.eigenvalues.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            eig.eigenvalues.iter().any(|v| *v <= 1e-12 * max)
        }};
    }
    match rows {
        3 => check!(3),
        _ => check!(6),
    }
}

/// The multipliers `y = (J J^T + lambda2 I)^+ e` of the minimum-norm step `dq = J^T y`
/// (padded to 6 entries).
pub(crate) fn min_norm_multipliers(rows: usize, cols: &[[f64; 6]], e: &[f64; 6], lambda2: f64) -> [f64; 6] {
    let mut out = [0.0; 6];
    match rows {
        3 => out[..3].copy_from_slice(multipliers::<3>(cols, e, lambda2).as_slice()),
        _ => out.copy_from_slice(multipliers::<6>(cols, e, lambda2).as_slice()),
    }
    out
}

fn step<const M: usize>(cols: &[[f64; 6]], e: &[f64; 6], lambda2: f64, dq: &mut [f64])
where
    Eigen: PseudoInverse<M>,
{
    let y = multipliers::<M>(cols, e, lambda2);
    for (d, c) in dq.iter_mut().zip(cols) {
        *d = (0..M).map(|i| c[i] * y[i]).sum();
    }
}

/// `J J^T` (M x M) of the first `M` rows of the Jacobian given by columns.
fn gram<const M: usize>(cols: &[[f64; 6]]) -> SMatrix<f64, M, M> {
    let mut a = SMatrix::<f64, M, M>::zeros();
    for c in cols {
        for i in 0..M {
            for j in 0..M {
                a[(i, j)] += c[i] * c[j];
            }
        }
    }
    a
}

fn multipliers<const M: usize>(cols: &[[f64; 6]], e: &[f64; 6], lambda2: f64) -> SVector<f64, M>
where
    Eigen: PseudoInverse<M>,
{
    let mut a = gram::<M>(cols);
    let rhs = SVector::<f64, M>::from_fn(|i, _| e[i]);
    if lambda2 > 0.0 {
        for i in 0..M {
            a[(i, i)] += lambda2;
        }
        match a.cholesky() {
            Some(ch) => ch.solve(&rhs),
            None => Eigen::pseudo_solve(a, rhs),
        }
    } else {
        // a well-conditioned J J^T is inverted by Cholesky (the same result as the
        // pseudo-inverse, several times cheaper); a near-singular one by its eigenvalues
        match a.cholesky() {
            Some(ch) if well_conditioned(ch.l_dirty()) => ch.solve(&rhs),
            _ => Eigen::pseudo_solve(a, rhs),
        }
    }
}

/// `true` when the Cholesky factor's diagonal shows a condition number of `L L^T` below
/// `1e8` (its squared ratio of largest to smallest diagonal entry is a lower bound on the
/// condition number; far from the eigen path's `1e12` cut-off, so both paths agree).
fn well_conditioned<const M: usize>(l: &SMatrix<f64, M, M>) -> bool {
    let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
    for i in 0..M {
        let d = l[(i, i)].abs();
        lo = lo.min(d);
        hi = hi.max(d);
    }
    lo > 0.0 && (hi / lo).powi(2) < 1e8
}

/// The mean of the diagonal of `J J^T` (sets the scale of the damping).
pub(crate) fn mean_diagonal(rows: usize, cols: &[[f64; 6]]) -> f64 {
    let total: f64 = cols.iter().map(|c| c[..rows].iter().map(|v| v * v).sum::<f64>()).sum();
    (total / rows as f64).max(f64::MIN_POSITIVE)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pseudo_inverse_of_a_rank_deficient_jacobian_is_minimum_norm() {
        // J = [[1, 0], [0, 0], [0, 0]]: only x is reachable; J+ e = (e_x, 0)
        let cols = [[1.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.0; 6]];
        let mut dq = [0.0; 2];
        min_norm_step(3, &cols, &[2.0, 5.0, 0.0, 0.0, 0.0, 0.0], 0.0, &mut dq);
        assert_eq!(dq, [2.0, 0.0]);
    }

    #[test]
    fn full_rank_pseudo_inverse_solves_exactly() {
        let cols = [[2.0, 0.0, 1.0, 0.0, 0.0, 0.0], [0.0, 3.0, 0.0, 0.0, 0.0, 0.0], [1.0, 1.0, 4.0, 0.0, 0.0, 0.0]];
        let e = [1.0, 2.0, 3.0, 0.0, 0.0, 0.0];
        let mut dq = [0.0; 3];
        min_norm_step(3, &cols, &e, 0.0, &mut dq);
        for i in 0..3 {
            let jdq: f64 = (0..3).map(|j| cols[j][i] * dq[j]).sum();
            assert!((jdq - e[i]).abs() < 1e-12);
        }
    }
}
