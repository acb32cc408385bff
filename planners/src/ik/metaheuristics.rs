//! The paper's metaheuristic baselines: genetic algorithm, simulated annealing and particle
//! swarm optimisation. Seeded and deterministic; they search the coordinate boxes (and
//! bending discs), with tendon-limit violations penalised, and stop at the tolerance.

use super::problem::Problem;
use super::{IkOptions, Outcome, Solver, StopReason};
use crate::error::PlanError;
use crate::rng::Rng;
use cc_robot::Kinematics;

/// Cost with a penalty for exceeded tendon travel.
fn fitness<K: Kinematics>(p: &Problem<'_, K>, q: &[f64]) -> f64 {
    p.cost(q) + 1e3 * p.tendon_violation(q)
}

fn random_point<K: Kinematics>(p: &Problem<'_, K>, rng: &mut Rng) -> Vec<f64> {
    let mut q: Vec<f64> = p.limits().iter().map(|[lo, hi]| rng.range(*lo, *hi)).collect();
    p.project(&mut q);
    q
}

fn widths<K: Kinematics>(p: &Problem<'_, K>) -> Vec<f64> {
    p.limits().iter().map(|[lo, hi]| (hi - lo).max(1e-9)).collect()
}

/// A real-coded GA: tournament selection, blend crossover, Gaussian mutation whose scale
/// shrinks as the population converges, and elitism.
pub(crate) fn genetic<K: Kinematics>(p: &Problem<'_, K>, start: &[f64], o: &IkOptions) -> Result<Outcome, PlanError> {
    const POPULATION: usize = 60;
    let mut rng = Rng::new(o.seed);
    let width = widths(p);
    let mut pop: Vec<(f64, Vec<f64>)> = (0..POPULATION)
        .map(|i| {
            let q = if i == 0 { start.to_vec() } else { random_point(p, &mut rng) };
            (fitness(p, &q), q)
        })
        .collect();
    let mut sigma = 0.1;
    let mut generation = 0;
    let tol = p.tolerance;
    while generation < o.max_iterations_for(Solver::Ga) {
        pop.sort_by(|a, b| a.0.total_cmp(&b.0));
        if pop[0].0 <= tol {
            break;
        }
        generation += 1;
        let mut next: Vec<(f64, Vec<f64>)> = pop[..2].to_vec();
        while next.len() < POPULATION {
            let pick = |rng: &mut Rng| {
                let (a, b) = (rng.index(POPULATION), rng.index(POPULATION));
                if pop[a].0 < pop[b].0 { a } else { b }
            };
            let (a, b) = (pick(&mut rng), pick(&mut rng));
            let mut child: Vec<f64> = pop[a]
                .1
                .iter()
                .zip(&pop[b].1)
                .enumerate()
                .map(|(j, (x, y))| {
                    let t = rng.range(-0.25, 1.25);
                    let mut v = x + t * (y - x);
                    if rng.uniform() < 0.3 {
                        v += sigma * width[j] * rng.normal();
                    }
                    v
                })
                .collect();
            p.project(&mut child);
            next.push((fitness(p, &child), child));
        }
        let improved = next[2..].iter().any(|c| c.0 < pop[0].0);
        sigma = if improved { (sigma * 0.98).max(1e-9) } else { (sigma * 0.9).max(1e-9) };
        pop = next;
    }
    pop.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(Outcome {
        q: pop.swap_remove(0).1,
        iterations: generation,
        stop: budget(generation, o.max_iterations_for(Solver::Ga)),
    })
}

/// Simulated annealing from the start: Gaussian proposals whose size adapts to keep about a
/// fifth of them accepted, geometric cooling.
pub(crate) fn annealing<K: Kinematics>(p: &Problem<'_, K>, start: &[f64], o: &IkOptions) -> Result<Outcome, PlanError> {
    let mut rng = Rng::new(o.seed);
    let width = widths(p);
    let mut q = start.to_vec();
    let mut f = fitness(p, &q);
    if !f.is_finite() {
        // an undefined start (DH at phi = 0): begin at a random point instead
        q = random_point(p, &mut rng);
        f = fitness(p, &q);
    }
    let (mut best, mut best_f) = (q.clone(), f);
    let mut temperature = f.clamp(1.0, 1e3);
    let mut step = 0.05;
    let mut k = 0;
    let mut candidate = q.clone();
    while k < o.max_iterations_for(Solver::Sa) && best_f > p.tolerance {
        k += 1;
        for j in 0..q.len() {
            candidate[j] = q[j] + step * width[j] * rng.normal();
        }
        p.project(&mut candidate);
        let fc = fitness(p, &candidate);
        let accept = fc < f || rng.uniform() < (-(fc - f) / temperature).exp();
        if accept {
            q.copy_from_slice(&candidate);
            f = fc;
            step = (step * 1.2).min(0.5);
            if f < best_f {
                best.copy_from_slice(&q);
                best_f = f;
            }
        } else {
            step = (step * 0.95).max(1e-12);
        }
        temperature = (temperature * 0.999).max(1e-12);
    }
    Ok(Outcome { q: best, iterations: k, stop: budget(k, o.max_iterations_for(Solver::Sa)) })
}

/// Particle swarm with inertia decreasing from 0.9 to 0.4 and c1 = c2 = 1.5.
pub(crate) fn swarm<K: Kinematics>(p: &Problem<'_, K>, start: &[f64], o: &IkOptions) -> Result<Outcome, PlanError> {
    const PARTICLES: usize = 40;
    let mut rng = Rng::new(o.seed);
    let width = widths(p);
    let n = start.len();
    let max_iter = o.max_iterations_for(Solver::Pso);
    let mut x: Vec<Vec<f64>> =
        (0..PARTICLES).map(|i| if i == 0 { start.to_vec() } else { random_point(p, &mut rng) }).collect();
    let mut v: Vec<Vec<f64>> =
        (0..PARTICLES).map(|_| (0..n).map(|j| 0.1 * width[j] * rng.range(-1.0, 1.0)).collect()).collect();
    let mut best: Vec<(f64, Vec<f64>)> = x.iter().map(|q| (fitness(p, q), q.clone())).collect();
    let mut global = best.iter().min_by(|a, b| a.0.total_cmp(&b.0)).cloned().unwrap_or((f64::INFINITY, start.to_vec()));
    let mut it = 0;
    while it < max_iter && global.0 > p.tolerance {
        it += 1;
        let inertia = 0.9 - 0.5 * (it as f64 / max_iter as f64);
        for i in 0..PARTICLES {
            for j in 0..n {
                let (r1, r2) = (rng.uniform(), rng.uniform());
                v[i][j] = inertia * v[i][j] + 1.5 * r1 * (best[i].1[j] - x[i][j]) + 1.5 * r2 * (global.1[j] - x[i][j]);
                v[i][j] = v[i][j].clamp(-0.2 * width[j], 0.2 * width[j]);
                x[i][j] += v[i][j];
            }
            p.project(&mut x[i]);
            let f = fitness(p, &x[i]);
            if f < best[i].0 {
                best[i] = (f, x[i].clone());
                if f < global.0 {
                    global = (f, x[i].clone());
                }
            }
        }
    }
    Ok(Outcome { q: global.1, iterations: it, stop: budget(it, max_iter) })
}

/// A metaheuristic stops on its tolerance or at its budget.
fn budget(iterations: usize, max: usize) -> StopReason {
    if iterations >= max { StopReason::MaxIterations } else { StopReason::Converged }
}
