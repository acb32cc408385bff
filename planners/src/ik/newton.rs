//! The pseudo-inverse iteration (the paper's Eq. 36) and damped least squares.

use super::linalg::{mean_diagonal, min_norm_step};
use super::problem::Problem;
use super::{IkOptions, Outcome, Solver, StopReason};
use crate::error::PlanError;
use cc_robot::Kinematics;

/// Working memory of a Newton-type solve, allocated once per solve (never per iteration).
pub(crate) struct Workspace {
    pub cols: Vec<[f64; 6]>,
    pub scratch: Vec<[f64; 3]>,
    pub dq: Vec<f64>,
    pub trial: Vec<f64>,
}

impl Workspace {
    pub fn new(n: usize) -> Self {
        Self { cols: vec![[0.0; 6]; n], scratch: vec![[0.0; 3]; n], dq: vec![0.0; n], trial: vec![0.0; n] }
    }
}

/// `q += J+ e` until converged. A step that would increase the error, or make an arc length
/// zero or negative, is halved (at most 30 times) before it is taken; steps that decrease
/// it are the paper's iteration unchanged.
pub(crate) fn pinv<K: Kinematics>(p: &Problem<'_, K>, start: &[f64], o: &IkOptions) -> Result<Outcome, PlanError> {
    let mut q = start.to_vec();
    let mut w = Workspace::new(q.len());
    let mut iterations = 0;
    let mut e = p.residual(&q)?;
    let mut cost = norm(&e);
    let mut stop = StopReason::MaxIterations;
    while iterations < o.max_iterations_for(Solver::Pinv) {
        if p.converged(&e) {
            stop = StopReason::Converged;
            break;
        }
        p.jacobian(&q, &mut w.cols, &mut w.scratch)?;
        min_norm_step(p.rows(), &w.cols, &e, 0.0, &mut w.dq);
        p.unscale(&mut w.dq);
        let mut alpha = 1.0;
        // the trial's residual, evaluated once and kept when the step is taken
        let mut accepted = None;
        for _ in 0..30 {
            trial(&q, &w.dq, alpha, &mut w.trial);
            let (et, c) = p.residual_and_cost(&w.trial);
            if c < cost && p.lengths_positive(&w.trial) {
                accepted = et.map(|et| (et, c));
                break;
            }
            alpha *= 0.5;
        }
        iterations += 1;
        let Some((et, c)) = accepted else {
            stop = StopReason::Stalled; // no descent along the pseudo-inverse direction: a local minimum
            break;
        };
        q.copy_from_slice(&w.trial);
        (e, cost) = (et, c);
    }
    if stop == StopReason::MaxIterations && p.converged(&e) {
        stop = StopReason::Converged;
    }
    Ok(Outcome { q, iterations, stop })
}

/// An accepted step that lowers the error by less than this fraction counts as a stall.
const STALL: f64 = 1e-10;
/// Consecutive stalled steps that end a damped solve.
const STALL_STEPS: usize = 3;

/// Levenberg-Marquardt: `dq = J^T (J J^T + mu d I)^-1 e`, `d` the mean of `diag(J J^T)`;
/// `mu` shrinks by 3 after a successful step and grows by 4 after a failed one.
pub(crate) fn dls<K: Kinematics>(p: &Problem<'_, K>, start: &[f64], o: &IkOptions) -> Result<Outcome, PlanError> {
    damped(p, start, o, Solver::Dls, |_, _, _, _, _| Ok(()))
}

/// The damped iteration shared by [`dls`] and the QP solver: after the damped step is put
/// in `w.trial`, `adjust(q, cols, e, lambda2, w)` may replace it (the QP does, to respect
/// the limits); the step is accepted if it lowers the error, else the damping grows.
pub(crate) fn damped<K: Kinematics>(
    p: &Problem<'_, K>,
    start: &[f64],
    o: &IkOptions,
    solver: Solver,
    mut adjust: impl FnMut(&[f64], &[[f64; 6]], &[f64; 6], f64, &mut Workspace) -> Result<(), PlanError>,
) -> Result<Outcome, PlanError> {
    let mut q = start.to_vec();
    let mut w = Workspace::new(q.len());
    let mut iterations = 0;
    let mut mu = o.damping;
    let mut e = p.residual(&q)?;
    let mut cost = norm(&e);
    let mut fresh_jacobian = true;
    let mut stalled = 0;
    let mut stop = StopReason::MaxIterations;
    while iterations < o.max_iterations_for(solver) {
        if p.converged(&e) {
            stop = StopReason::Converged;
            break;
        }
        if mu >= 1e12 {
            stop = StopReason::Stalled; // no step lowers the error, however damped
            break;
        }
        if fresh_jacobian {
            p.jacobian(&q, &mut w.cols, &mut w.scratch)?;
        }
        let lambda2 = mu * mean_diagonal(p.rows(), &w.cols);
        min_norm_step(p.rows(), &w.cols, &e, lambda2, &mut w.dq);
        p.unscale(&mut w.dq);
        trial(&q, &w.dq, 1.0, &mut w.trial);
        let cols = std::mem::take(&mut w.cols);
        adjust(&q, &cols, &e, lambda2, &mut w)?;
        w.cols = cols;
        iterations += 1;
        let (et, c) = p.residual_and_cost(&w.trial);
        // a step that makes an arc length zero or negative fails like one that raises the
        // error: the damping grows and the step shrinks
        if let Some(et) = et.filter(|_| c < cost && p.lengths_positive(&w.trial)) {
            // a stall: accepted steps that no longer lower the error (a local minimum, often
            // on an active limit) end the solve instead of spending the budget
            stalled = if cost - c <= STALL * cost { stalled + 1 } else { 0 };
            q.copy_from_slice(&w.trial);
            if stalled >= STALL_STEPS {
                stop = StopReason::Stalled;
                break;
            }
            e = et;
            cost = c;
            mu = (mu / 3.0).max(1e-15);
            fresh_jacobian = true;
        } else {
            mu *= 4.0;
            fresh_jacobian = false;
        }
    }
    if stop == StopReason::MaxIterations && p.converged(&e) {
        stop = StopReason::Converged;
    }
    Ok(Outcome { q, iterations, stop })
}

pub(crate) fn trial(q: &[f64], dq: &[f64], alpha: f64, out: &mut [f64]) {
    for ((o, a), d) in out.iter_mut().zip(q).zip(dq) {
        *o = a + alpha * d;
    }
}

pub(crate) fn norm(e: &[f64; 6]) -> f64 {
    e.iter().map(|v| v * v).sum::<f64>().sqrt()
}
