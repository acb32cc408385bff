//! Constrained IK: each step solves a QP with clarabel.
//!
//! ```text
//! minimise   1/2 |J dq - e|^2 + 1/2 mu d |dq|^2
//! subject to lo - q <= dq <= hi - q                    (boxes: phi, delta, L, tau)
//!            |(u + du, v + dv)| <= phi_max             (second-order cone, per uv section)
//!            n_k . (u + du, v + dv) >= 0               (bending-plane wedge, two half-planes)
//!            |c + a . (x + dx)| <= max_travel          (tendons, linear in (u, v, L))
//!            J_d dq >= -eta (d - margin)               (clearance, each pair within influence)
//! ```
//!
//! The last rows are the vector-field inequalities of a scene (DQ Robotics' name): each
//! sample point within the influence distance of an obstacle may close at most the share
//! `eta` of its gap to the margin per step (`J_d` its distance Jacobian,
//! [`Scene::distance_jacobians`](cc_robot::Scene::distance_jacobians)); every iterate is
//! then checked to keep the margin exactly, as it is checked against the limits.
//!
//! The solver iterates in `(u, v)`. A `delta` range of width at most `pi` is a convex wedge,
//! the intersection of the half-planes left of the ray at `delta_min` and right of the ray
//! at `delta_max`; a wider range (not convex) is split at its bisector into two such
//! wedges, and each step is held to the one that contains the current bend (or, at
//! straight, the direction of the unconstrained step): a convex subset of the allowed set
//! that contains the iterate, so every iterate stays inside the limits.
//!
//! The damping `mu` adapts as in Levenberg-Marquardt. When the unconstrained step already
//! satisfies every limit, it is taken without calling clarabel (the QP's solution would be
//! the same); otherwise clarabel solves the step, the result is projected onto the boxes and
//! cones (clarabel is accurate to ~1e-8), and shortened if a tendon limit is still exceeded,
//! so every iterate lies within the limits.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};

use super::newton::{damped, trial};
use super::problem::Problem;
use super::{IkOptions, Outcome, Solver};
use crate::error::PlanError;
use cc_robot::{CoordinateRole, Kinematics};

pub(crate) fn solve<K: Kinematics>(
    p: &Problem<'_, K>,
    start: &[f64],
    o: &IkOptions,
    qp: &mut StepSolver,
) -> Result<Outcome, PlanError> {
    damped(p, start, o, Solver::Qp, |q, cols, e, lambda2, w| {
        if p.feasible(&w.trial) {
            return Ok(()); // the unconstrained step is the QP's solution
        }
        // on a failed QP (e.g. the start sits exactly on a limit) fall back to the
        // unconstrained step, projected and shortened below
        let dq = qp_step(p, q, cols, e, lambda2, qp).unwrap_or_else(|_| w.dq.clone());
        trial(q, &dq, 1.0, &mut w.trial);
        p.project(&mut w.trial);
        let mut alpha = 1.0;
        while !p.feasible(&w.trial) && alpha > 1e-12 {
            alpha *= 0.5;
            trial(q, &dq, alpha, &mut w.trial);
            p.project(&mut w.trial);
        }
        if !p.feasible(&w.trial) {
            w.trial.copy_from_slice(q);
        }
        Ok(())
    })
}

/// One step under every limit: the `dq` (in the model's coordinates) that best achieves the
/// task change `e` (rows of `p`) in the least-squares sense with the relative damping
/// `damping`, such that `q + dq` satisfies every limit (boxes, bending discs and wedges,
/// tendon travel). The planner's velocity-level law near limits: `qd = dq / h` for the
/// task change `e` over a sub-step `h`. The step is the QP's, projected onto the limits and
/// shortened while a tendon limit is still exceeded; zero if nothing feasible is found.
/// With `shortcut`, the unconstrained minimiser of the same objective is taken without
/// calling clarabel where it satisfies every constraint of the QP (the limits, the margin
/// and the clearance rows): it is then the QP's solution (to the QP's 1e-9 tightening).
pub(crate) fn constrained_step<K: Kinematics>(
    p: &Problem<'_, K>,
    q: &[f64],
    e: &[f64; 6],
    damping: f64,
    qp: &mut StepSolver,
    shortcut: bool,
) -> Result<Vec<f64>, PlanError> {
    let n = q.len();
    let mut cols = vec![[0.0; 6]; n];
    let mut scratch = vec![[0.0; 3]; n];
    p.jacobian(q, &mut cols, &mut scratch)?;
    let m = p.rows();
    let mean_diagonal = cols.iter().map(|c| c[..m].iter().map(|v| v * v).sum::<f64>()).sum::<f64>() / n.max(1) as f64;
    let lambda2 = damping * mean_diagonal.max(f64::MIN_POSITIVE);
    if shortcut {
        let mut dq = vec![0.0; n];
        super::linalg::min_norm_step(m, &cols, e, lambda2, &mut dq);
        p.unscale(&mut dq);
        let trial: Vec<f64> = q.iter().zip(&dq).map(|(a, d)| a + d).collect();
        let rows_hold = match p.scene {
            Some(scene) => scene
                .rows(q)?
                .iter()
                .all(|(gradient, bound)| gradient.iter().zip(&dq).map(|(g, d)| g * d).sum::<f64>() >= *bound),
            None => true,
        };
        if rows_hold && p.feasible(&trial) {
            return Ok(dq);
        }
    }
    let dq = qp_step(p, q, &cols, e, lambda2, qp)?;
    let mut trial = vec![0.0; n];
    let mut alpha = 1.0;
    loop {
        for ((t, a), d) in trial.iter_mut().zip(q).zip(&dq) {
            *t = a + alpha * d;
        }
        p.project(&mut trial);
        if p.feasible(&trial) {
            return Ok(trial.iter().zip(q).map(|(t, a)| t - a).collect());
        }
        if alpha < 1e-12 {
            return Ok(vec![0.0; n]);
        }
        alpha *= 0.5;
    }
}

/// The clarabel solver of an [`IkWorkspace`](super::IkWorkspace), set up by the first
/// constrained step and updated in place (`update_P`, `update_q`, `update_A`, `update_b`)
/// by the next ones, of this solve or later ones, while the QP keeps its sparsity pattern
/// and cones (it does unless a bending-plane wedge changes half, or the robot changes);
/// rebuilt otherwise.
#[derive(Default)]
pub(crate) struct StepSolver {
    solver: Option<(DefaultSolver<f64>, Pattern)>,
    /// How many times clarabel's solver was set up.
    setups: usize,
    /// Solve to clarabel's default tolerances (1e-8) with iterative refinement, for steps
    /// that are taken as they are (the planner's velocity-level QP), instead of the IK's
    /// looser ones (its steps are projected and accepted only when they lower the error).
    precise: bool,
}

/// What must stay equal for an update in place.
#[derive(PartialEq)]
struct Pattern {
    p: (Vec<usize>, Vec<usize>),
    a: (Vec<usize>, Vec<usize>),
    cones: Vec<SupportedConeT<f64>>,
}

/// The data of a step QP: `min 1/2 x'Px + c'x` subject to `Ax + s = b`, `s` in `cones`.
struct StepQp {
    pm: CscMatrix<f64>,
    c: Vec<f64>,
    am: CscMatrix<f64>,
    b: Vec<f64>,
    cones: Vec<SupportedConeT<f64>>,
}

impl StepSolver {
    /// A solver of precise steps (see the field `precise`).
    pub(crate) fn precise() -> Self {
        Self { precise: true, ..Self::default() }
    }

    /// How many times clarabel's solver was set up.
    pub(crate) fn setups(&self) -> usize {
        self.setups
    }

    /// Solves the QP and returns `x`.
    fn solve(&mut self, qp: StepQp) -> Result<Vec<f64>, PlanError> {
        let StepQp { pm, c, am, b, cones } = qp;
        let pattern =
            Pattern { p: (pm.colptr.clone(), pm.rowval.clone()), a: (am.colptr.clone(), am.rowval.clone()), cones };
        let mut reusable = self.solver.take().filter(|(_, old)| *old == pattern);
        if let Some((solver, _)) = &mut reusable
            && update(solver, &pm, &c, &am, &b).is_err()
        {
            reusable = None;
        }
        let kept = match reusable {
            Some(kept) => kept,
            None => {
                self.setups += 1;
                let solver = DefaultSolver::new(
                    &pm,
                    &c,
                    &am,
                    &b,
                    &pattern.cones,
                    if self.precise { precise_settings() } else { settings() },
                )
                .map_err(|e| PlanError::Qp { status: format!("{e:?}") })?;
                (solver, pattern)
            }
        };
        let (solver, _) = self.solver.insert(kept);
        solver.solve();
        match solver.solution.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => Ok(solver.solution.x.clone()),
            status => Err(PlanError::Qp { status: format!("{status:?}") }),
        }
    }
}

/// Overwrites the data of `solver` (same sparsity pattern and cones).
fn update(
    solver: &mut DefaultSolver<f64>,
    pm: &CscMatrix<f64>,
    c: &Vec<f64>,
    am: &CscMatrix<f64>,
    b: &Vec<f64>,
) -> Result<(), clarabel::solver::DataUpdateError> {
    solver.update_P(&pm.nzval)?;
    solver.update_q(c)?;
    solver.update_A(&am.nzval)?;
    solver.update_b(b)
}

/// clarabel's settings for the step QP, measured on the P2 step (6 interior-point
/// iterations instead of 9 with the defaults, 24% fewer instructions per IK solve than
/// with only the first two changes):
/// - presolve off: there are no infinite bounds to remove, and it would forbid updates in
///   place;
/// - equilibration off: the variables are already the scaled steps (see [`Problem::scale`]);
/// - a step fraction of 0.995 (default 0.99) towards the cones' boundary;
/// - no iterative refinement of the linear solves: the step is projected onto the limits
///   and taken only if it lowers the error, so the interior point's own tolerance is enough;
/// - for the same reason, gap and feasibility tolerances of 1e-5 (default 1e-8): the P2
///   solve ends at the same configuration to 1e-13 with 9% less time per solve.
fn settings() -> DefaultSettings<f64> {
    DefaultSettings {
        verbose: false,
        max_iter: 100,
        presolve_enable: false,
        equilibrate_enable: false,
        max_step_fraction: 0.995,
        iterative_refinement_enable: false,
        tol_gap_abs: 1e-5,
        tol_gap_rel: 1e-5,
        tol_feas: 1e-5,
        ..DefaultSettings::default()
    }
}

/// [`settings`] with clarabel's default tolerances and iterative refinement back on.
fn precise_settings() -> DefaultSettings<f64> {
    let d = DefaultSettings::<f64>::default();
    DefaultSettings {
        iterative_refinement_enable: true,
        tol_gap_abs: d.tol_gap_abs,
        tol_gap_rel: d.tol_gap_rel,
        tol_feas: d.tol_feas,
        ..settings()
    }
}

/// Builds and solves the step QP in the scaled step `dx` (`cols` are the scaled Jacobian's,
/// see [`Problem::scale`]) and returns `dq`. Constraints are tightened by a small margin so
/// that clarabel's tolerance does not leave the true limits.
fn qp_step<K: Kinematics>(
    p: &Problem<'_, K>,
    q: &[f64],
    cols: &[[f64; 6]],
    e: &[f64; 6],
    lambda2: f64,
    qp: &mut StepSolver,
) -> Result<Vec<f64>, PlanError> {
    let n = q.len();
    let m = p.rows();
    let margin = 1e-9;
    // P = J^T J + lambda2 I (upper triangle), c = -J^T e
    let (mut pi, mut pj, mut pv) = (Vec::new(), Vec::new(), Vec::new());
    for j in 0..n {
        for i in 0..=j {
            let mut v: f64 = (0..m).map(|r| cols[i][r] * cols[j][r]).sum();
            if i == j {
                v += lambda2;
            }
            pi.push(i);
            pj.push(j);
            pv.push(v);
        }
    }
    let c: Vec<f64> = (0..n).map(|j| -(0..m).map(|r| cols[j][r] * e[r]).sum::<f64>()).collect();

    // A dq + s = b: first the non-negative rows, then one 3-row cone per uv section
    let (mut ai, mut aj, mut av, mut b) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut row = 0;
    // the variables are the scaled step dx (dq_j = scale_j dx_j): constraints on dq_j
    // take the coefficient times scale_j
    let mut push = |coeffs: &[(usize, f64)], rhs: f64, row: &mut usize| {
        for &(j, v) in coeffs {
            ai.push(*row);
            aj.push(j);
            av.push(v * p.scale(j));
        }
        b.push(rhs);
        *row += 1;
    };
    let kinds = p.kinds();
    for (j, (kind, [lo, hi])) in kinds.iter().zip(p.limits()).enumerate() {
        if matches!(kind.role, CoordinateRole::U | CoordinateRole::V) {
            continue; // the cone below is the exact limit
        }
        push(&[(j, 1.0)], hi - q[j] - margin * (1.0 + hi.abs()), &mut row);
        push(&[(j, -1.0)], q[j] - lo - margin * (1.0 + lo.abs()), &mut row);
    }
    let all_uv = kinds.iter().all(|k| !matches!(k.role, CoordinateRole::Phi | CoordinateRole::Delta));
    if all_uv {
        let space = p.space();
        let mut shortenings = vec![0.0; space.tendon_rows().len()];
        space.for_each_tendon_shortening(q, |i, _, dl| shortenings[i] = dl);
        for (r, now) in space.tendon_rows().iter().zip(shortenings) {
            let Some(max) = r.max_travel.map(|m| m * (1.0 - margin)) else { continue };
            let coeffs = space.tendon_gradient(r);
            push(&coeffs, max - now, &mut row);
            let neg: Vec<(usize, f64)> = coeffs.iter().map(|&(j, v)| (j, -v)).collect();
            push(&neg, max + now, &mut row);
        }
    }
    for (at, s) in p.sections() {
        if s.coordinates != cc_robot::Coordinates::BendingVector {
            continue;
        }
        let at = *at;
        for [nu, nv] in wedge_normals(s, q[at], q[at + 1], preferred(cols, e, at)) {
            // n . (p + dp) >= margin  <=>  -n . dp + s = n . p - margin
            push(&[(at, -nu), (at + 1, -nv)], nu * q[at] + nv * q[at + 1] - margin, &mut row);
        }
    }
    if let Some(scene) = p.scene {
        // J_d dq >= bound  <=>  -J_d dq + s = -bound - margin
        for (gradient, bound) in scene.rows(q)? {
            let coeffs: Vec<(usize, f64)> = gradient.iter().enumerate().map(|(j, g)| (j, -g)).collect();
            push(&coeffs, -bound - margin, &mut row);
        }
    }
    let nonnegative = row;
    let mut cones = vec![SupportedConeT::NonnegativeConeT(nonnegative)];
    for (at, s) in p.sections() {
        let at = *at;
        if s.coordinates == cc_robot::Coordinates::BendingVector {
            // s = (phi_max, u + du, v + dv) in the second-order cone
            push(&[], s.max_bending * (1.0 - margin), &mut row);
            push(&[(at, -1.0)], q[at], &mut row);
            push(&[(at + 1, -1.0)], q[at + 1], &mut row);
            cones.push(SupportedConeT::SecondOrderConeT(3));
        }
    }
    if nonnegative == 0 {
        cones.remove(0);
    }
    let pm = CscMatrix::new_from_triplets(n, n, pi, pj, pv);
    let am = CscMatrix::new_from_triplets(row, n, ai, aj, av);
    let mut dq = qp.solve(StepQp { pm, c, am, b, cones })?;
    p.unscale(&mut dq);
    Ok(dq)
}

/// The inward normals of the convex wedge of allowed bending planes that holds the bend
/// `(u, v)` (at straight, or on the ray shared by the two halves of a wide range: the one
/// towards `towards`), empty for a section that bends in every plane.
pub(crate) fn wedge_normals(s: &cc_robot::Section, u: f64, v: f64, towards: (f64, f64)) -> Vec<[f64; 2]> {
    if s.bends_in_every_plane() {
        return Vec::new();
    }
    let [lo, hi] = s.delta;
    let (lo, hi) = if hi - lo <= std::f64::consts::PI {
        (lo, hi)
    } else {
        // split at the bisector; keep the half of the current bend
        let mid = 0.5 * (lo + hi);
        let angle_of = |(a, b): (f64, f64)| s.delta_in_range(b.atan2(a)).unwrap_or(mid);
        let mut angle = angle_of(if u == 0.0 && v == 0.0 { towards } else { (u, v) });
        if (angle - mid).abs() < 1e-9 {
            // on the ray shared by the halves: the half the step wants to enter
            angle = angle_of(towards);
        }
        if angle <= mid { (lo, mid) } else { (mid, hi) }
    };
    let (sl, cl) = lo.sin_cos();
    let (sh, ch) = hi.sin_cos();
    // left of the ray at lo, right of the ray at hi
    vec![[-sl, cl], [sh, -ch]]
}

/// The unconstrained Gauss-Newton direction of section coordinates `at, at + 1`, `J^T e`.
fn preferred(cols: &[[f64; 6]], e: &[f64; 6], at: usize) -> (f64, f64) {
    let dot = |c: &[f64; 6]| c.iter().zip(e).map(|(a, b)| a * b).sum::<f64>();
    (dot(&cols[at]), dot(&cols[at + 1]))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `min 1/2 x'Px + c.x` under `|x - center| <= 1` (a 3-row second-order cone).
    fn problem(scale: f64, shift: f64) -> StepQp {
        StepQp {
            pm: CscMatrix::new_from_triplets(2, 2, vec![0, 0, 1], vec![0, 1, 1], vec![scale, 0.1, 2.0 * scale]),
            c: vec![-3.0 * scale, 1.0],
            am: CscMatrix::new_from_triplets(3, 2, vec![1, 2], vec![0, 1], vec![-1.0, -1.0]),
            b: vec![1.0, shift, -shift],
            cones: vec![SupportedConeT::SecondOrderConeT(3)],
        }
    }

    #[test]
    fn an_updated_solver_gives_the_fresh_solvers_answer() {
        let mut kept = StepSolver::default();
        let first = kept.solve(problem(1.0, 0.0)).unwrap();
        let updated = kept.solve(problem(4.0, 0.5)).unwrap();
        let fresh = StepSolver::default().solve(problem(4.0, 0.5)).unwrap();
        assert_eq!(kept.setups, 1, "the second QP updated the first one's solver");
        assert!(first.iter().zip(&updated).any(|(a, b)| (a - b).abs() > 1e-3), "the data changed the answer");
        for (u, f) in updated.iter().zip(&fresh) {
            assert!((u - f).abs() < 1e-7, "{updated:?} vs {fresh:?}");
        }
    }
}
