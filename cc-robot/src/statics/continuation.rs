//! Load continuation, shared by both models: Newton on the whole load first; where it fails,
//! on growing fractions of the load, each started from a secant prediction through the last
//! two solutions, the step doubled after a success and halved after a failure.

use super::{Load, StaticsOptions};

/// A Newton solve of one load from a start: the solution, iterations and scaled residual,
/// or the iterations spent and the best residual.
pub(crate) type Solve = Result<(Vec<f64>, usize, f64), (usize, f64)>;

/// A failed continuation: iterations spent, the best residual at the full load, and the
/// largest load fraction solved.
pub(crate) type Failure = (usize, f64, f64);

/// Newton iterations allowed per load step of the continuation (a step that needs more is
/// halved instead).
const STEP_ITERATIONS: usize = 12;

/// The backtracking line search of both models' Newton steps: the largest `alpha` in
/// `1, 1/2, ..., 1/64` whose point `x + alpha dx` lowers `size` by the Armijo fraction of
/// `current`, or `None`.
pub(crate) fn backtrack(x: &[f64], dx: &[f64], current: f64, size: impl Fn(&[f64]) -> f64) -> Option<(Vec<f64>, f64)> {
    let mut alpha = 1.0;
    while alpha >= 1.0 / 64.0 {
        let trial: Vec<f64> = x.iter().zip(dx).map(|(a, d)| a + alpha * d).collect();
        let at = size(&trial);
        if at < (1.0 - 1e-4 * alpha) * current {
            return Some((trial, at));
        }
        alpha /= 2.0;
    }
    None
}

/// Solves `load` with `newton` from `start` (the solution for the whole load) and `rest`
/// (the solution for no load), by continuation where needed.
pub(crate) fn solve_with_continuation(
    load: &Load,
    options: &StaticsOptions,
    start: Vec<f64>,
    rest: Vec<f64>,
    newton: impl Fn(&Load, Vec<f64>, usize) -> Solve,
) -> Result<(Vec<f64>, usize, f64), Failure> {
    let (mut iterations, mut best) = match newton(load, start, options.max_iterations) {
        Ok(solution) => return Ok(solution),
        Err(failure) => failure,
    };
    let budget = options.max_iterations.min(STEP_ITERATIONS);
    let (mut done, mut step) = (0.0_f64, 0.25_f64);
    let (mut x, mut previous): (Vec<f64>, Option<(f64, Vec<f64>)>) = (rest, None);
    for _ in 0..options.max_load_steps {
        let target = (done + step).min(1.0);
        // secant predictor through the last two solutions
        let guess = match &previous {
            Some((at, before)) if done > *at => {
                let k = (target - done) / (done - at);
                x.iter().zip(before).map(|(a, b)| a + k * (a - b)).collect()
            }
            _ => x.clone(),
        };
        match newton(&load.scaled(target), guess, budget) {
            Ok((solution, spent, residual)) => {
                iterations += spent;
                previous = Some((done, std::mem::replace(&mut x, solution)));
                done = target;
                if done >= 1.0 {
                    return Ok((x, iterations, residual));
                }
                step *= 2.0;
            }
            Err((spent, size)) => {
                iterations += spent;
                if target >= 1.0 {
                    best = best.min(size);
                }
                step /= 2.0;
            }
        }
    }
    Err((iterations, best, done))
}
