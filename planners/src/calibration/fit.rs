//! Levenberg-Marquardt on the measurement residuals: bounds by projection, an optional
//! Huber loss by iteratively reweighted least squares, and the standard error of each
//! parameter from the Gauss-Newton covariance. Deterministic (no random starts).

use nalgebra::{DMatrix, DVector};

/// The loss on each sample's error (mm).
///
/// ```
/// use planners::calibration::Loss;
/// assert_eq!(Loss::parse("huber:2").unwrap(), Loss::Huber(2.0));
/// assert_eq!(Loss::parse("squared").unwrap(), Loss::Squared);
/// assert!(Loss::parse("huber:-1").is_none());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Loss {
    /// Least squares.
    Squared,
    /// Huber with threshold `k` mm: quadratic below, linear above (mocap outliers).
    Huber(f64),
}

impl Loss {
    /// `squared` or `huber:K` (K mm, positive).
    #[must_use]
    pub fn parse(text: &str) -> Option<Self> {
        match text.split_once(':') {
            None if text == "squared" => Some(Self::Squared),
            Some(("huber", k)) => k.parse::<f64>().ok().filter(|k| k.is_finite() && *k > 0.0).map(Self::Huber),
            _ => None,
        }
    }

    /// The IRLS weight of a sample whose error is `e` mm.
    fn weight(self, e: f64) -> f64 {
        match self {
            Self::Squared => 1.0,
            Self::Huber(k) => {
                if e <= k {
                    1.0
                } else {
                    k / e
                }
            }
        }
    }

    /// The loss of a sample whose error is `e` mm.
    fn of(self, e: f64) -> f64 {
        match self {
            Self::Squared => e * e,
            Self::Huber(k) => {
                if e <= k {
                    e * e
                } else {
                    k * (2.0 * e - k)
                }
            }
        }
    }
}

/// What the fit needs from the problem: residuals (three per sample) and their Jacobian.
pub(crate) trait Residuals {
    /// The residuals at `x`.
    fn residuals(&self, x: &[f64]) -> Vec<f64>;
    /// The residuals and their Jacobian at `x`.
    fn jacobian(&self, x: &[f64]) -> (Vec<f64>, DMatrix<f64>);
}

/// The outcome of a fit.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Fitted {
    pub x: Vec<f64>,
    pub standard_errors: Vec<f64>,
    pub iterations: usize,
    pub converged: bool,
}

/// The total loss of residuals `r` (three per sample).
fn total(loss: Loss, r: &[f64]) -> f64 {
    r.chunks(3).map(|e| loss.of((e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt())).sum()
}

/// Levenberg-Marquardt from `x0` within `bounds`, at most `max_iterations`, reporting each
/// iteration to `progress(iteration, loss)`.
pub(crate) fn levenberg_marquardt(
    problem: &impl Residuals,
    x0: &[f64],
    bounds: &[[f64; 2]],
    loss: Loss,
    max_iterations: usize,
    progress: &mut dyn FnMut(usize, f64),
) -> Fitted {
    let clamp = |x: &mut [f64]| {
        for (v, b) in x.iter_mut().zip(bounds) {
            *v = v.clamp(b[0], b[1]);
        }
    };
    let mut x = x0.to_vec();
    clamp(&mut x);
    let n = x.len();
    let mut damping = 1e-3;
    let mut converged = false;
    let mut iterations = 0;
    let (mut r, mut jacobian) = problem.jacobian(&x);
    let mut cost = total(loss, &r);
    for iteration in 1..=max_iterations {
        iterations = iteration;
        progress(iteration, cost);
        // the IRLS weights of this iteration
        let weights: Vec<f64> =
            r.chunks(3).map(|e| loss.weight((e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt()).sqrt()).collect();
        let mut jw = jacobian.clone();
        let mut rw = DVector::from_vec(r.clone());
        for (row, w) in (0..r.len()).map(|i| (i, weights[i / 3])) {
            rw[row] *= w;
            for c in 0..n {
                jw[(row, c)] *= w;
            }
        }
        let a = jw.transpose() * &jw;
        let g = jw.transpose() * &rw;
        let mut improved = false;
        for _ in 0..12 {
            let mut m = a.clone();
            for i in 0..n {
                m[(i, i)] += damping * a[(i, i)].max(1e-12);
            }
            let Some(dx) = m.cholesky().map(|c| c.solve(&-&g)) else {
                damping *= 4.0;
                continue;
            };
            let mut trial: Vec<f64> = x.iter().zip(dx.iter()).map(|(a, d)| a + d).collect();
            clamp(&mut trial);
            let rt = problem.residuals(&trial);
            let ct = total(loss, &rt);
            if ct.is_finite() && ct < cost {
                let relative = (cost - ct) / cost.max(f64::MIN_POSITIVE);
                let step = trial.iter().zip(&x).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
                x = trial;
                cost = ct;
                damping = (damping / 3.0).max(1e-12);
                improved = true;
                if relative < 1e-10 || step < 1e-12 {
                    converged = true;
                }
                break;
            }
            damping *= 4.0;
        }
        (r, jacobian) = problem.jacobian(&x);
        if !improved || converged {
            // no step lowers the loss: a minimum (to the damping's resolution)
            converged = true;
            break;
        }
    }
    let dof = (r.len() as f64 - n as f64).max(1.0);
    let sigma2 = r.iter().map(|v| v * v).sum::<f64>() / dof;
    // the covariance sigma^2 (J^T J)^-1 by the SVD of J scaled to unit columns: a direction
    // the data do not determine (a singular value below 1e-10 of the largest) makes every
    // parameter it involves not identifiable (infinite standard error)
    let norms: Vec<f64> = (0..n).map(|c| jacobian.column(c).norm().max(f64::MIN_POSITIVE)).collect();
    let mut scaled = jacobian.clone();
    for (c, norm) in norms.iter().enumerate() {
        scaled.column_mut(c).scale_mut(1.0 / norm);
    }
    let svd = scaled.svd(false, true);
    let largest = svd.singular_values.iter().fold(0.0_f64, |m, v| m.max(*v));
    let mut standard_errors = vec![0.0; n];
    if let Some(vt) = &svd.v_t {
        for (k, &sv) in svd.singular_values.iter().enumerate() {
            for (c, se) in standard_errors.iter_mut().enumerate() {
                let v = vt[(k, c)];
                if sv <= 1e-10 * largest {
                    if v.abs() > 1e-6 {
                        *se = f64::INFINITY;
                    }
                } else {
                    *se += (v / sv).powi(2);
                }
            }
        }
    }
    let standard_errors = standard_errors.iter().zip(&norms).map(|(var, norm)| (sigma2 * var).sqrt() / norm).collect();
    Fitted { x, standard_errors, iterations, converged }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Points `(t, a + b t, 0)` measured at `t = 0..20`, one of them 100 mm off: the fit of
    /// `(a, b)`.
    struct Line {
        measured: Vec<[f64; 3]>,
    }

    impl Residuals for Line {
        fn residuals(&self, x: &[f64]) -> Vec<f64> {
            self.measured.iter().enumerate().flat_map(|(t, m)| [0.0, x[0] + x[1] * t as f64 - m[1], -m[2]]).collect()
        }
        fn jacobian(&self, x: &[f64]) -> (Vec<f64>, DMatrix<f64>) {
            let r = self.residuals(x);
            let mut j = DMatrix::zeros(r.len(), 2);
            for t in 0..self.measured.len() {
                j[(3 * t + 1, 0)] = 1.0;
                j[(3 * t + 1, 1)] = t as f64;
            }
            (r, j)
        }
    }

    fn line() -> Line {
        let mut measured: Vec<[f64; 3]> = (0..20).map(|t| [0.0, 2.0 + 0.5 * f64::from(t), 0.0]).collect();
        measured[7][1] += 100.0;
        Line { measured }
    }

    #[test]
    fn huber_resists_an_outlier_that_least_squares_follows() {
        let bounds = [[-1e3, 1e3]; 2];
        let squared = levenberg_marquardt(&line(), &[0.0, 0.0], &bounds, Loss::Squared, 100, &mut |_, _| {});
        let huber = levenberg_marquardt(&line(), &[0.0, 0.0], &bounds, Loss::Huber(1.0), 100, &mut |_, _| {});
        assert!(squared.converged && huber.converged);
        assert!((squared.x[0] - 2.0).abs() > 1.0, "least squares is pulled: {:?}", squared.x);
        assert!((huber.x[0] - 2.0).abs() < 0.5 && (huber.x[1] - 0.5).abs() < 0.05, "{:?}", huber.x);
    }

    #[test]
    fn bounds_hold_and_standard_errors_are_those_of_linear_least_squares() {
        let clean = Line { measured: (0..20).map(|t| [0.0, 2.0 + 0.5 * f64::from(t), 0.0]).collect() };
        let bounded =
            levenberg_marquardt(&clean, &[0.0, 0.0], &[[-1.0, 1.0], [-1.0, 1.0]], Loss::Squared, 100, &mut |_, _| {});
        assert!(bounded.x[0] <= 1.0 && bounded.x[1] <= 1.0);
        // an exact fit: no residual, no uncertainty
        let free = levenberg_marquardt(&clean, &[0.0, 0.0], &[[-1e3, 1e3]; 2], Loss::Squared, 100, &mut |_, _| {});
        assert!((free.x[0] - 2.0).abs() < 1e-9 && (free.x[1] - 0.5).abs() < 1e-9);
        assert!(free.standard_errors.iter().all(|s| *s < 1e-6));
        // with the outlier: sigma^2 (J^T J)^-1 of the straight-line fit, by hand
        let noisy = levenberg_marquardt(&line(), &[0.0, 0.0], &[[-1e3, 1e3]; 2], Loss::Squared, 100, &mut |_, _| {});
        let (n, st, stt) = (20.0, (0..20).sum::<i32>() as f64, (0..20).map(|t| t * t).sum::<i32>() as f64);
        let r = line().residuals(&noisy.x);
        let sigma2 = r.iter().map(|v| v * v).sum::<f64>() / (60.0 - 2.0);
        let det = n * stt - st * st;
        let (se_a, se_b) = ((sigma2 * stt / det).sqrt(), (sigma2 * n / det).sqrt());
        assert!((noisy.standard_errors[0] - se_a).abs() < 1e-9 * se_a, "{:?} vs {se_a}", noisy.standard_errors);
        assert!((noisy.standard_errors[1] - se_b).abs() < 1e-9 * se_b);
    }
}
