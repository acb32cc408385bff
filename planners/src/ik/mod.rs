//! Inverse kinematics on any [`Kinematics`] model.
//!
//! | solver | method |
//! |---|---|
//! | [`Solver::Pinv`] | the paper's iteration `q += J+ e`, `J+ = J^T (J J^T)^-1` (Eq. 36) |
//! | [`Solver::Dls`] | damped least squares / Levenberg-Marquardt with adaptive damping |
//! | [`Solver::Qp`] | a clarabel QP per step under coordinate, bending-cone and tendon limits |
//! | [`Solver::Ga`], [`Solver::Sa`], [`Solver::Pso`] | the paper's metaheuristic baselines, seeded |
//!
//! **The straight start.** In `(phi, delta)` the Jacobian is singular at the straight
//! configuration (the paper's start): the `delta` columns vanish. For models with a
//! bending-vector form ([`Kinematics::has_bending_vector_form`]: chains and macro robots)
//! the gradient solvers therefore iterate internally in the bending vector `(u, v)`
//! ([`cc_robot::InBendingVector`], evaluating the model's own code), where the model is
//! analytic and the `delta` columns do not vanish, and convert the result back. For the DH baselines, which exist only in
//! `(phi, delta)`, the pseudo-inverse is the Moore-Penrose one (rank-revealing), which
//! equals Eq. 36 wherever `J J^T` is invertible and stays defined where it is not.
//!
//! Owns the targets, options and results (`types`), the problem as the solvers see it
//! (`problem`: residual, Jacobian, cost, limits), the gradient solvers (`newton`: pinv and
//! DLS, with the small dense solves of `linalg`; `qp`: a clarabel QP per step) and the
//! metaheuristics (`metaheuristics`). May use: `error`, `rng` and the models of `cc-robot`;
//! the planner (`trajectory`) is built on it, never the other way round.
//!
//! ```
//! use cc_robot::presets;
//! use planners::{IkOptions, IkTarget, Solver, solve};
//! let robot = presets::paper_robot();
//! let r = solve(&robot, &IkTarget::position(presets::PAPER_P2), None, Solver::Pinv, &IkOptions::default()).unwrap();
//! assert!(r.converged && r.position_error < 1e-9);
//! ```

mod clearance;
mod linalg;
mod metaheuristics;
mod newton;
mod problem;
mod qp;
mod types;

pub use clearance::{CLEARANCE_BUFFER, DEFAULT_CLEARANCE_GAIN, DEFAULT_INFLUENCE};
pub(crate) use clearance::{SceneConstraint, chain_of, nearest, on_margin};
pub(crate) use problem::Problem;
pub(crate) use qp::{StepSolver, constrained_step};
pub(crate) use types::pointing_error;
pub use types::{IkOptions, IkResult, IkTarget, Solver, StopReason};

/// `J^T (J J^T)^+ v` for a 3- or 6-row Jacobian given by columns (Moore-Penrose).
pub(crate) fn min_norm_step_public(rows: usize, cols: &[[f64; 6]], v: &[f64; 6], out: &mut [f64]) {
    linalg::min_norm_step(rows, cols, v, 0.0, out);
}

/// `true` when the 3- or 6-row Jacobian given by columns has a singular value below 1e-6
/// of its largest (`J J^T` an eigenvalue below 1e-12 of its largest).
pub(crate) fn rank_deficient(rows: usize, cols: &[[f64; 6]]) -> bool {
    linalg::rank_deficient(rows, cols)
}

/// `(J J^T)^+ v`: the multipliers `y` of the minimum-norm solution `J^T y` of `J dq = v`.
pub(crate) fn min_norm_multipliers_public(rows: usize, cols: &[[f64; 6]], v: &[f64; 6]) -> [f64; 6] {
    linalg::min_norm_multipliers(rows, cols, v, 0.0)
}

use std::time::Instant;

use cc_robot::{InBendingVector, Kinematics};

use crate::error::PlanError;

/// Solves the inverse kinematics of `model` for `target`, from `q0` (default: straight).
///
/// Errors: a NaN or infinite target, a start of the wrong length
/// ([`RobotError::WrongDof`](cc_robot::RobotError::WrongDof)) or outside the limits
/// ([`PlanError::StartOutsideLimits`]), invalid options. An unreachable target is not an
/// error: the result has `converged = false` and the closest configuration found. Neither
/// is a solution outside the limits (`pinv` and `dls` do not enforce them): the result
/// has `converged = false` and names the limit in `violation`.
///
/// ```
/// use cc_robot::{DhModel, presets};
/// use planners::{IkOptions, IkTarget, Solver, solve};
/// let dh = DhModel::taylor(&presets::paper_robot(), 4).unwrap();
/// let r = solve(&dh, &IkTarget::position([0.0, 0.0, 2000.0]), None, Solver::Dls, &IkOptions::default()).unwrap();
/// assert!(!r.converged); // out of reach: the closest configuration is returned
/// ```
pub fn solve<K: Kinematics>(
    model: &K,
    target: &IkTarget,
    q0: Option<&[f64]>,
    solver: Solver,
    options: &IkOptions,
) -> Result<IkResult, PlanError> {
    IkWorkspace::new().solve(model, target, q0, solver, options)
}

/// Memory kept from one IK solve to the next: the QP solver's clarabel setup (its KKT
/// system and factorisation), updated in place by the next solve whose step QP has the
/// same sparsity pattern and cones (the same robot and limits) and rebuilt otherwise.
/// For many solves in a row (a trajectory, a servo loop); each result is the one
/// [`solve`] gives (a test checks that they are identical).
///
/// ```
/// use cc_robot::presets;
/// use planners::{IkOptions, IkTarget, IkWorkspace, Solver};
/// let robot = presets::paper_robot();
/// let mut ws = IkWorkspace::new();
/// for target in [presets::PAPER_P1, presets::PAPER_P2] {
///     let r = ws.solve(&robot, &IkTarget::position(target), None, Solver::Qp, &IkOptions::default()).unwrap();
///     assert!(r.converged);
/// }
/// ```
#[derive(Default)]
pub struct IkWorkspace {
    qp: qp::StepSolver,
}

impl std::fmt::Debug for IkWorkspace {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("IkWorkspace").field("qp_setups", &self.qp_setups()).finish()
    }
}

impl IkWorkspace {
    /// An empty workspace (the first QP solve sets clarabel up).
    ///
    /// ```
    /// let ws = planners::IkWorkspace::new();
    /// assert_eq!(format!("{ws:?}"), "IkWorkspace { qp_setups: 0 }");
    /// ```
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// How many times this workspace set clarabel's solver up (the other constrained steps
    /// updated it in place).
    ///
    /// ```
    /// assert_eq!(planners::IkWorkspace::new().qp_setups(), 0);
    /// ```
    #[must_use]
    pub fn qp_setups(&self) -> usize {
        self.qp.setups()
    }

    /// [`solve`], reusing this workspace's memory.
    ///
    /// ```
    /// use cc_robot::presets;
    /// use planners::{IkOptions, IkTarget, IkWorkspace, Solver};
    /// let mut ws = IkWorkspace::new();
    /// let target = IkTarget::position(presets::PAPER_P2);
    /// let r = ws.solve(&presets::paper_robot(), &target, None, Solver::Qp, &IkOptions::default()).unwrap();
    /// assert!(r.converged && r.violation.is_none());
    /// ```
    pub fn solve<K: Kinematics>(
        &mut self,
        model: &K,
        target: &IkTarget,
        q0: Option<&[f64]>,
        solver: Solver,
        options: &IkOptions,
    ) -> Result<IkResult, PlanError> {
        let started = Instant::now();
        target.validate()?;
        options.validate()?;
        let space = model.space();
        let start = match q0 {
            Some(q) => q.to_vec(),
            None => space.straight(),
        };
        check_start(space, &start)?;
        // gradient solvers iterate in (u, v), where the Jacobian has no columns that vanish at
        // straight; bending-plane limits are a wedge there (the QP's half-planes)
        let wanted = solver.is_gradient_based() && space.has_phi_delta();
        let scene = match &options.scene {
            Some(scene) => {
                if solver != Solver::Qp {
                    return Err(PlanError::InvalidOption {
                        name: "scene",
                        message: format!(
                            "the {} solver does not keep clearance from obstacles; the qp solver does",
                            solver.name()
                        ),
                    });
                }
                let chain = chain_of(model)?;
                check_start_clear(model, scene, &start)?;
                Some(SceneConstraint::new(scene, chain, wanted, options.clearance_gain, options.influence)?)
            }
            None => None,
        };
        // (the bending-vector space is built only when wanted: it allocates)
        let attempt = |ws: &mut Self, start: &[f64]| -> Result<Outcome, PlanError> {
            Ok(match wanted.then(|| InBendingVector::new(model)).flatten() {
                Some(uv) => {
                    let mut out = run(ws, &uv, target, &uv.from_model(start)?, solver, options, scene.as_ref())?;
                    out.q = uv.to_model(&out.q)?;
                    out
                }
                None => run(ws, model, target, start, solver, options, scene.as_ref())?,
            })
        };
        let mut outcome = attempt(self, &start)?;
        // from the default straight start, a target on the backbone's axis has no gradient
        // (the tip's motion along the backbone is second order in the bending): a solve that
        // stalled there starts again a hair off straight, and the better end is kept
        if q0.is_none() && outcome.stop == StopReason::Stalled {
            let off = off_straight(space);
            let clear = match &options.scene {
                Some(scene) => check_start_clear(model, scene, &off).is_ok(),
                None => true,
            };
            if space.check(&off).is_ok() && clear {
                let retry = attempt(self, &off)?;
                let error = |q: &[f64]| model.pose(q).map(|x| target.errors(&x).0).unwrap_or(f64::INFINITY);
                if error(&retry.q) < error(&outcome.q) {
                    outcome = Outcome { iterations: outcome.iterations + retry.iterations, ..retry };
                }
            }
        }
        space.canonicalize(&mut outcome.q);
        // report the pose as the model itself computes it
        let pose = model.pose(&outcome.q)?;
        let (position_error, orientation_error) = target.errors(&pose);
        if !position_error.is_finite() {
            return Err(PlanError::InvalidTarget {
                field: "position",
                message: format!(
                    "{:?} mm is too far from the robot to measure (the distance overflows)",
                    target.position
                ),
            });
        }
        let tol = options.tolerance_for(solver);
        let violation = space.violation(&outcome.q);
        let met = position_error <= tol && orientation_error <= options.orientation_tolerance_for(solver);
        let nearest = match &options.scene {
            Some(scene) => Some(clearance::nearest(model, scene, &outcome.q)?),
            None => None,
        };
        let blocked = on_margin(options.scene.as_ref(), nearest.as_ref());
        let clear = match (&options.scene, &nearest) {
            (Some(scene), Some(n)) => n.distance >= scene.margin(),
            _ => true,
        };
        let stop = match (met, &violation, outcome.stop) {
            (true, None, _) if !clear => StopReason::Obstructed,
            (true, None, _) => StopReason::Converged,
            (false, None, _) if blocked => StopReason::Obstructed,
            (true, Some(_), _) => StopReason::LimitsActive,
            (false, _, StopReason::MaxIterations) => StopReason::MaxIterations,
            // an unconstrained solver (pinv, dls) that ended outside the limits short of the
            // target was not stopped by them: it stalled, and `violation` says where it is
            (false, Some(_), _) => StopReason::Stalled,
            (false, None, _) if space.on_limit(&outcome.q, ACTIVE_MARGIN) => StopReason::LimitsActive,
            (false, None, _) => StopReason::Stalled,
        };
        let converged = stop == StopReason::Converged;
        Ok(IkResult {
            position: pose.translation(),
            pose,
            q: outcome.q,
            position_error,
            orientation_error,
            iterations: outcome.iterations,
            converged,
            violation,
            stop,
            nearest,
            solver,
            time: started.elapsed(),
        })
    }
}

/// A start that keeps the scene's margin ([`PlanError::StartObstructed`] names the pair).
pub(crate) fn check_start_clear<K: Kinematics>(model: &K, scene: &cc_robot::Scene, q: &[f64]) -> Result<(), PlanError> {
    if scene.keeps_margin(chain_of(model)?, q)? {
        return Ok(());
    }
    // (the nearest pair is then inside the margin: both agree, a test checks it)
    let n = clearance::nearest(model, scene, q)?;
    let (section, s) = n.point.section_and_s();
    Err(PlanError::StartObstructed {
        obstacle: n.obstacle,
        kind: scene.obstacles()[n.obstacle].kind(),
        section,
        s,
        distance: n.distance,
        margin: scene.margin(),
    })
}

/// A start configuration of the right length, finite, and inside every limit
/// ([`PlanError::StartOutsideLimits`] names the limit it breaks).
pub(crate) fn check_start(space: &cc_robot::ConfigurationSpace, q: &[f64]) -> Result<(), PlanError> {
    space.check_configuration(q)?;
    space.violation(q).map_or(Ok(()), |v| Err(PlanError::StartOutsideLimits(v)))
}

/// The QP solve, restarted where a bending-plane range can hold it at a feasible local
/// minimum on the range's edge: when the first solve does not converge and some section's
/// `delta` is limited, the solve is repeated from straight and from the start with each such
/// section's bend turned onto the other edge of its wedge, and the best end (converged
/// first, then the smallest error) is returned, with every solve's iterations counted.
fn qp_with_restarts<K: Kinematics>(
    p: &Problem<'_, K>,
    start: &[f64],
    options: &IkOptions,
    qp: &mut qp::StepSolver,
) -> Result<Outcome, PlanError> {
    let first = qp::solve(p, start, options, qp)?;
    let limited: Vec<(usize, [f64; 2], f64)> = p
        .sections()
        .iter()
        .filter(|(_, s)| s.coordinates == cc_robot::Coordinates::BendingVector && !s.bends_in_every_plane())
        .map(|(at, s)| (*at, s.delta, s.max_bending))
        .collect();
    if first.stop == StopReason::Converged || limited.is_empty() {
        return Ok(first);
    }
    // (straight only where it keeps the scene's margin)
    let mut starts: Vec<Vec<f64>> = Some(p.space().straight()).into_iter().filter(|s| p.feasible(s)).collect();
    let mut turned = first.q.clone();
    for &(at, [lo, hi], max) in &limited {
        let (u, v) = (first.q[at], first.q[at + 1]);
        let angle = v.atan2(u);
        let gap = |bound: f64| cc_robot::wrap_angle(angle - bound).abs();
        let other = if gap(lo) <= gap(hi) { hi } else { lo };
        let phi = u.hypot(v).max(0.25 * max).min(max);
        turned[at] = phi * other.cos();
        turned[at + 1] = phi * other.sin();
    }
    p.project(&mut turned);
    if p.feasible(&turned) {
        starts.push(turned);
    }
    let rank = |o: &Outcome| (o.stop != StopReason::Converged, p.cost(&o.q));
    let mut best = first;
    let mut iterations = best.iterations;
    for s in starts {
        let o = qp::solve(p, &s, options, qp)?;
        iterations += o.iterations;
        if rank(&o) < rank(&best) {
            best = o;
        }
    }
    best.iterations = iterations;
    Ok(best)
}

/// How close to a limit (rad or mm) counts as on it, for [`StopReason::LimitsActive`].
pub(crate) const ACTIVE_MARGIN: f64 = 1e-6;

/// What a solver core returns: where it stopped, and why (`Converged` when its own test of
/// the tolerances passed; `solve` decides the final reason).
pub(crate) struct Outcome {
    pub q: Vec<f64>,
    pub iterations: usize,
    pub stop: StopReason,
}

/// A start a hair off the straight configuration: every section bent by 1e-3 rad (half its
/// largest bend if that is smaller) in the middle of its bending planes, the rest straight.
fn off_straight(space: &cc_robot::ConfigurationSpace) -> Vec<f64> {
    let mut q = space.straight();
    let mut local = Vec::with_capacity(4);
    for (start, s) in space.sections() {
        let bend = 1e-3_f64.min(0.5 * s.max_bending);
        let plane = 0.5 * (s.delta[0] + s.delta[1]);
        local.clear();
        s.push_from_bending_vector(bend * plane.cos(), bend * plane.sin(), s.length, 0.0, &mut local);
        q[*start..start + 2].copy_from_slice(&local[..2]);
    }
    q
}

fn run<K: Kinematics>(
    ws: &mut IkWorkspace,
    model: &K,
    target: &IkTarget,
    start: &[f64],
    solver: Solver,
    options: &IkOptions,
    scene: Option<&SceneConstraint<'_>>,
) -> Result<Outcome, PlanError> {
    let problem = Problem::new(model, target, options.tolerance_for(solver), options.orientation_tolerance_for(solver))
        .with_scene(scene);
    match solver {
        Solver::Pinv => newton::pinv(&problem, start, options),
        Solver::Dls => newton::dls(&problem, start, options),
        Solver::Qp => qp_with_restarts(&problem, start, options, &mut ws.qp),
        Solver::Ga => metaheuristics::genetic(&problem, start, options),
        Solver::Sa => metaheuristics::annealing(&problem, start, options),
        Solver::Pso => metaheuristics::swarm(&problem, start, options),
    }
}
