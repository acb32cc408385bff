//! A small dense solve over any scalar, for the rod's 6 x 6 system (nalgebra's
//! decompositions need `RealField`, which the AD duals are not).

use dq_core::Scalar;

/// Solves `a x = b` for a symmetric positive definite `a` by `L D L^T` (no square roots, so
/// it runs on any [`Scalar`], duals included). Only the lower triangle of `a` is read.
pub(crate) fn solve_spd<S: Scalar, const N: usize>(mut a: [[S; N]; N], mut b: [S; N]) -> [S; N] {
    // factor in place: a[i][j] (j < i) = L_ij, a[i][i] = D_i
    for j in 0..N {
        for k in 0..j {
            let l = a[j][k];
            a[j][j] -= l * l * a[k][k];
        }
        for i in j + 1..N {
            let mut s = a[i][j];
            for k in 0..j {
                s -= a[i][k] * a[j][k] * a[k][k];
            }
            a[i][j] = s / a[j][j];
        }
    }
    for i in 0..N {
        for k in 0..i {
            let l = a[i][k];
            b[i] -= l * b[k];
        }
    }
    for i in (0..N).rev() {
        b[i] /= a[i][i];
        for k in i + 1..N {
            let l = a[k][i];
            b[i] -= l * b[k];
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::solve_spd;

    #[test]
    fn solves_a_symmetric_positive_definite_system() {
        let a = [[4.0, 1.0, 0.5], [1.0, 3.0, -0.2], [0.5, -0.2, 2.0]];
        let x = [1.0, -2.0, 0.5];
        let b: [f64; 3] = std::array::from_fn(|i| (0..3).map(|j| a[i][j] * x[j]).sum());
        let y = solve_spd(a, b);
        for i in 0..3 {
            assert!((y[i] - x[i]).abs() < 1e-14, "{y:?}");
        }
    }
}
