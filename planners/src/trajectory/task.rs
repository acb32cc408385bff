//! Task-space quintics along the screw path, as one motion: the integral of the rate law
//! that the plan reports.

use dq_core::{DualQuaternion, Quaternion, vec3};

use cc_robot::{CoordinateRole, InBendingVector, Kinematics};

use super::limits;
use super::points::{PlanFailure, Trajectory, TrajectoryPoint, point, tendon_labels};
use super::rates::{jacobian_columns, rates, scaled_min_norm, to_model_coordinates};
use super::screw::ScrewPath;
use super::{PlanOptions, check, quintic};
use crate::error::PlanError;
use crate::ik::{IkOptions, IkTarget, IkWorkspace, Problem, Solver, StepSolver, check_start, constrained_step};

/// Most sub-steps between two reported points; where the integration with this many still
/// leaves the tip off the path (at a singularity of the task, such as the straight start
/// of a position task), the point is corrected onto the path by the QP's IK from the
/// integrated configuration, and the plan stops if that fails too.
pub const MAX_SUBSTEPS: usize = 256;

/// The velocity damper of the limits, relative to the plan's gain: a limit at distance `d`
/// is approached at most at `LIMIT_GAIN K d`. The tracking gain itself: a softer damper (a
/// fifth of it) holds limits so early that the Snake, whose three distal tendons reach their
/// travel together on the way to a reachable target, can no longer follow the path (the test
/// `a_tendon_limit_that_engages_mid_motion_is_followed_within_the_limits`). With it the rates
/// turn within about `1 / (K LIMIT_GAIN)` (0.04 s in a 2 s plan) where a limit engages.
const LIMIT_GAIN: f64 = 1.0;

/// The relative damping of the velocity-level QP near limits (nearly undamped: the task
/// change it is asked for is one sub-step's).
const QP_DAMPING: f64 = 1e-4;

/// The task-space quintic along the dual-quaternion screw path from the pose at `q0`
/// (default: straight) to `target`, as one motion, with every point's tendon shortenings,
/// rates and accelerations. A pointing-direction target is planned as the pose that turns
/// the start's tool axis onto the direction by the shortest rotation.
///
/// **One motion.** The configuration path is the solution of closed-loop inverse kinematics,
/// `qd = S (J S)+ (xd_path + K e)` (`e` the tip's error from the path, `K` =
/// [`PlanOptions::gain`] / duration, `S` the solvers' scales: a section's rest length for its
/// arc length), integrated by the classical Runge-Kutta method with sub-steps between the
/// reported points, as many as keep the tip within [`PlanOptions::tolerance`] of the path
/// at every point (doubled where it is not, up to [`MAX_SUBSTEPS`]; where even that many
/// leave it off, at a singularity of the task such as the straight start of a position task,
/// the point is corrected onto the path by the QP's IK from the integrated configuration).
/// Where a sub-step of that
/// law would leave the limits, the sub-step is the velocity-level QP instead: the step that
/// best reaches the path's next pose with every coordinate box, bending disc, bending-plane
/// wedge and tendon travel kept. The reported `q` are samples of that integral, `qd` the law
/// at them and `qdd` its exact time derivative (nested duals; after a QP sub-step, the
/// difference of its last two rates), so positions, rates and tendon motion agree at
/// every point. A plan that cannot follow its path (a limit or a singularity holds the tip
/// off it) stops there: the points so far, `converged = false`, and the failure's point,
/// time and reason; it never jumps.
///
/// Dual-quaternion models are planned in their bending-vector coordinates (where the rate
/// law is smooth through the straight configuration) and converted back, positions and
/// their time derivatives exactly. At the straight start of a position task the Jacobian has
/// rank 2 (the tip's z moves only at second order), so the rates there grow from zero like
/// `t^(1/2)`. A `delta` at a straight section (undefined) is shown as the value it takes at
/// the next point, with zero rates.
///
/// ```
/// use cc_robot::presets;
/// use planners::trajectory::{PlanOptions, plan_task_space};
/// let robot = presets::paper_robot();
/// let target = planners::IkTarget::position(presets::PAPER_P2);
/// let t = plan_task_space(&robot, None, &target, &PlanOptions::default()).unwrap();
/// assert!(t.converged);
/// let last = t.points.last().unwrap();
/// assert!((last.reached[0] - presets::PAPER_P2[0]).abs() < 1e-6);
/// assert!(t.max_error() < 1e-6);
/// ```
pub fn plan_task_space<K: Kinematics>(
    model: &K,
    q0: Option<&[f64]>,
    target: &IkTarget,
    options: &PlanOptions,
) -> Result<Trajectory, PlanError> {
    check(options)?;
    target.validate()?;
    let space = model.space();
    let start = q0.map_or_else(|| space.straight(), <[f64]>::to_vec);
    check_start(space, &start)?;
    if let Some(scene) = &options.scene {
        crate::ik::check_start_clear(model, scene, &start)?;
    }
    let (mut points, mut failure) = match space.has_phi_delta().then(|| InBendingVector::new(model)).flatten() {
        Some(uv) => {
            let (pts, failure) = Motion::new(&uv, &uv.from_model(&start)?, target, options)?.run()?;
            let mut converted = Vec::with_capacity(pts.len());
            for p in pts {
                converted.push(to_model_coordinates(&uv, p)?);
            }
            (converted, failure)
        }
        None => Motion::new(model, &start, target, options)?.run()?,
    };
    finish(model, &mut points)?;
    if let Some(scene) = &options.scene {
        // the straight path, checked; where it is blocked, the controller's way around
        let blocked = match &failure {
            Some(f) => Some(f.clone()),
            None => super::detour::check_points(model, scene, &points)?,
        };
        if let Some(first) = blocked {
            match super::detour::detour(model, &start, target, options, scene)? {
                Ok(mut around) => {
                    finish(model, &mut around)?;
                    failure = super::detour::check_points(model, scene, &around)?;
                    points = around;
                }
                // the straight path's first blocked point, and why no way around was found
                Err(why) => {
                    failure = Some(PlanFailure { reason: format!("{}; {}", first.reason, why.reason), ..first });
                }
            }
        }
    }
    Ok(Trajectory {
        labels: space.labels().to_vec(),
        units: space.kinds().iter().map(|k| k.role.unit()).collect(),
        tendon_labels: tendon_labels(space),
        points,
        converged: failure.is_none(),
        failure,
    })
}

/// The reached positions and errors as the model computes them, and a `delta` where a
/// section is straight (undefined) shown as the value it takes next.
fn finish<K: Kinematics>(model: &K, points: &mut [TrajectoryPoint]) -> Result<(), PlanError> {
    for p in points.iter_mut() {
        p.reached = model.position(&p.q)?;
        p.error = vec3::distance(p.planned, p.reached);
    }
    for (i, kind) in model.space().kinds().iter().enumerate() {
        if kind.role == CoordinateRole::Delta {
            for k in (0..points.len().saturating_sub(1)).rev() {
                if points[k].q[i - 1] == 0.0 {
                    points[k].q[i] = points[k + 1].q[i];
                }
            }
        }
    }
    Ok(())
}

/// The closed-loop rate law of a task-space plan on `model` (in its own coordinates), and
/// its integration.
struct Motion<'a, K> {
    model: &'a K,
    start: Vec<f64>,
    path: ScrewPath,
    /// Whether the orientation is planned too (6 task rows, else 3).
    oriented: bool,
    rows: usize,
    /// The orientation the target asks for, for the position-only path's IK targets.
    target: IkTarget,
    options: PlanOptions,
    /// The feedback gain `K` (1/s).
    gain: f64,
    scales: Vec<f64>,
    cols: Vec<[f64; 6]>,
    /// Scratch of the position Jacobian.
    position_cols: Vec<[f64; 3]>,
    /// For a position task: the straight line `p0 + s (p1 - p0)` and the start's rotation
    /// (the screw path's translation; evaluated without the path's exponential).
    line: Option<([f64; 3], [f64; 3], Quaternion<f64>)>,
    qp: StepSolver,
    /// The corrector's IK (its clarabel setup kept across points).
    ik: IkWorkspace,
}

/// Where a sub-step integration ended: the configuration, and the rates of its last two
/// sub-steps if the last one was a QP sub-step (the rate law there is the QP's).
struct Advanced {
    q: Vec<f64>,
    limited: Option<(Vec<f64>, Vec<f64>)>,
}

impl<'a, K: Kinematics> Motion<'a, K> {
    fn new(model: &'a K, start: &[f64], target: &IkTarget, options: &PlanOptions) -> Result<Self, PlanError> {
        let x0 = model.pose(start)?;
        // a direction target is planned as the pose that turns the start's tool axis onto it
        // by the shortest rotation (its rotation about the axis stays the start's): a pose
        // path, which needs six coordinates or more to be followed
        let goal_rotation = match (target.orientation, target.direction) {
            (Some(r), _) => r,
            (None, Some(d)) => {
                let w = crate::ik::pointing_error(&x0.real, d);
                Quaternion::from_rotation_vector(w) * x0.real
            }
            (None, None) => x0.real,
        };
        let oriented = target.orientation.is_some() || target.direction.is_some();
        let goal = DualQuaternion::from_rotation_translation(goal_rotation, target.position);
        let space = model.space();
        let scales = (0..start.len()).map(|j| space.scale(j)).collect();
        Ok(Self {
            model,
            start: start.to_vec(),
            path: ScrewPath::new(x0, goal)?,
            oriented,
            rows: if oriented { 6 } else { 3 },
            target: IkTarget { direction: None, ..target.clone() },
            gain: options.gain / options.duration,
            options: options.clone(),
            scales,
            cols: vec![[0.0; 6]; start.len()],
            position_cols: vec![[0.0; 3]; start.len()],
            line: (!oriented).then(|| {
                let p0 = x0.translation();
                (p0, std::array::from_fn(|i| target.position[i] - p0[i]), x0.real)
            }),
            qp: StepSolver::precise(),
            ik: IkWorkspace::new(),
        })
    }

    /// The path's pose at time `t` and its velocity and acceleration `[p; w]` in time.
    fn desired(&self, t: f64) -> (DualQuaternion<f64>, [f64; 6], [f64; 6]) {
        let total = self.options.duration;
        let (s, sd, sdd) = quintic(t / total);
        if let Some((p0, delta, r0)) = &self.line {
            let p = std::array::from_fn(|i| p0[i] + s * delta[i]);
            let xd = std::array::from_fn(|i| if i < 3 { delta[i] * sd / total } else { 0.0 });
            let xdd = std::array::from_fn(|i| if i < 3 { delta[i] * sdd / (total * total) } else { 0.0 });
            return (DualQuaternion::from_rotation_translation(*r0, p), xd, xdd);
        }
        let (x, dx, ddx) = self.path.at(s);
        let xd = std::array::from_fn(|i| dx[i] * sd / total);
        let xdd = std::array::from_fn(|i| (ddx[i] * sd * sd + dx[i] * sdd) / (total * total));
        (x, xd, xdd)
    }

    /// The tip's error from the path's pose `goal`: `[p* - p; rotvec(r* r^-1)]` (the
    /// rotation rows zero for a position task).
    fn error(&self, goal: &DualQuaternion<f64>, q: &[f64]) -> Result<[f64; 6], PlanError> {
        let mut e = [0.0; 6];
        let p = if self.oriented {
            let x = self.model.pose(q)?;
            let w = (goal.real * x.real.conj()).rotation_vector();
            e[3..].copy_from_slice(&w);
            x.translation()
        } else {
            self.model.position(q)?
        };
        let pd = goal.translation();
        for i in 0..3 {
            e[i] = pd[i] - p[i];
        }
        Ok(e)
    }

    /// The law without limits at `(t, q)`, `qd = S (J S)+ v`, into `qd`; returns the task
    /// rate `v = xd_path + K e` and leaves the scaled Jacobian in `self.cols`. One Jacobian
    /// walk gives both the Jacobian and the tip (for the error).
    fn free_law(&mut self, t: f64, q: &[f64], qd: &mut [f64]) -> Result<[f64; 6], PlanError> {
        let (goal, xd, _) = self.desired(t);
        let mut e = [0.0; 6];
        let p = if self.oriented {
            let x = self.model.geometric_jacobian_into(q, &mut self.cols)?;
            e[3..].copy_from_slice(&(goal.real * x.real.conj()).rotation_vector());
            x.translation()
        } else {
            let p = self.model.position_jacobian_into(q, &mut self.position_cols)?;
            for (c, s) in self.cols.iter_mut().zip(&self.position_cols) {
                *c = [s[0], s[1], s[2], 0.0, 0.0, 0.0];
            }
            p
        };
        let pd = goal.translation();
        for i in 0..3 {
            e[i] = pd[i] - p[i];
        }
        let v: [f64; 6] = std::array::from_fn(|i| xd[i] + self.gain * e[i]);
        scaled_min_norm(self.rows, &self.scales, &mut self.cols, &v, qd);
        Ok(v)
    }

    /// The rate law at `(t, q)`, into `qd`; `true` when a limit binds it (see `limits`).
    fn law(&mut self, t: f64, q: &[f64], qd: &mut [f64]) -> Result<bool, PlanError> {
        Ok(self.bound_law(t, q, qd)?.is_some())
    }

    /// [`law`](Self::law), with the limits that bind it (their descriptions).
    fn bound_law(&mut self, t: f64, q: &[f64], qd: &mut [f64]) -> Result<Option<Vec<String>>, PlanError> {
        let v = self.free_law(t, q, qd)?;
        let free: Vec<f64> = qd.iter().zip(&self.scales).map(|(d, s)| d / s).collect();
        let gain = LIMIT_GAIN * self.gain;
        let near = limits::near(self.model.space(), q, &self.scales, &free, gain);
        if near.is_empty() {
            return Ok(None);
        }
        match limits::constrained_rate(self.rows, &self.cols, &v, &near, gain, &free) {
            Some((x, active)) => {
                for ((d, x), s) in qd.iter_mut().zip(x).zip(&self.scales) {
                    *d = x * s;
                }
                Ok(Some(active.into_iter().map(|i| near[i].describe(self.model.space())).collect()))
            }
            None => Ok(None),
        }
    }

    fn feasible(&self, q: &[f64]) -> bool {
        // finiteness, boxes, bending discs, plane ranges and tendon travel, to the tolerance
        self.model.space().within_limits(q)
    }

    /// Integrates from `(t0, q0)` to `t1` in `m` sub-steps.
    fn advance(&mut self, t0: f64, q0: &[f64], t1: f64, m: usize) -> Result<Advanced, PlanError> {
        let n = q0.len();
        let h = (t1 - t0) / m as f64;
        let mut q = q0.to_vec();
        let (mut k1, mut k2, mut k3, mut k4) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let mut stage = vec![0.0; n];
        let mut next = vec![0.0; n];
        let mut last_rate = vec![0.0; n];
        let mut limited = None;
        for i in 0..m {
            let t = t0 + i as f64 * h;
            self.law(t, &q, &mut k1)?;
            for j in 0..n {
                stage[j] = q[j] + 0.5 * h * k1[j];
            }
            self.law(t + 0.5 * h, &stage, &mut k2)?;
            for j in 0..n {
                stage[j] = q[j] + 0.5 * h * k2[j];
            }
            self.law(t + 0.5 * h, &stage, &mut k3)?;
            for j in 0..n {
                stage[j] = q[j] + h * k3[j];
            }
            self.law(t + h, &stage, &mut k4)?;
            for j in 0..n {
                next[j] = q[j] + h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
            let rate_now: Vec<f64>;
            if self.feasible(&next) {
                rate_now = (0..n).map(|j| (next[j] - q[j]) / h).collect();
                limited = None;
            } else {
                // the velocity-level QP: the step that best reaches the path's next pose
                let (goal, _, _) = self.desired(t + h);
                let target = IkTarget {
                    position: goal.translation(),
                    orientation: self.oriented.then_some(goal.real),
                    ..self.target.clone()
                };
                let problem =
                    Problem::new(self.model, &target, self.options.tolerance, self.options.orientation_tolerance);
                let e = problem.residual(&q)?;
                let dq = constrained_step(&problem, &q, &e, QP_DAMPING, &mut self.qp, false)?;
                for j in 0..n {
                    next[j] = q[j] + dq[j];
                }
                rate_now = dq.iter().map(|d| d / h).collect();
                limited = Some((last_rate.clone(), rate_now.clone()));
            }
            last_rate = rate_now;
            q.copy_from_slice(&next);
        }
        Ok(Advanced { q, limited })
    }

    /// Whether the tip at `q` is within the plan's tolerances of the path's pose at `t`.
    fn on_path(&self, t: f64, q: &[f64]) -> Result<(bool, f64, f64), PlanError> {
        let (x, _, _) = self.desired(t);
        let e = self.error(&x, q)?;
        let position = vec3::norm([e[0], e[1], e[2]]);
        let rotation = vec3::norm([e[3], e[4], e[5]]);
        let ok = position <= self.options.tolerance && rotation <= self.options.orientation_tolerance;
        Ok((ok, position, rotation))
    }

    /// The reported point at `(t, q)`: the rate law and its exact derivative there, or the
    /// QP's last rates after a QP sub-step.
    fn point_at(
        &mut self,
        t: f64,
        q: &[f64],
        limited: Option<(Vec<f64>, Vec<f64>)>,
        h: f64,
    ) -> Result<TrajectoryPoint, PlanError> {
        let (qd, qdd) = match limited {
            Some((before, last)) => {
                let qdd = last.iter().zip(&before).map(|(a, b)| (a - b) / h).collect();
                (last, qdd)
            }
            None if self.law(t, q, &mut vec![0.0; q.len()])? => {
                // a limit binds the law here: its rate, and the derivative of the law along
                // the motion by a central difference (the bound law has no exact one)
                let n = q.len();
                let mut qd = vec![0.0; n];
                self.law(t, q, &mut qd)?;
                let delta = 1e-6 * self.options.duration;
                let (mut after, mut before) = (vec![0.0; n], vec![0.0; n]);
                let ahead: Vec<f64> = q.iter().zip(&qd).map(|(a, d)| a + d * delta).collect();
                let behind: Vec<f64> = q.iter().zip(&qd).map(|(a, d)| a - d * delta).collect();
                self.law(t + delta, &ahead, &mut after)?;
                self.law(t - delta, &behind, &mut before)?;
                let qdd = after.iter().zip(&before).map(|(a, b)| (a - b) / (2.0 * delta)).collect();
                (qd, qdd)
            }
            None => {
                let mut qd = vec![0.0; q.len()];
                let v = self.free_law(t, q, &mut qd)?;
                let (_, xd, xdd) = self.desired(t);
                // d/dt (xd + K e) = xdd + K (xd - J qd); `cols` holds J S
                let cols = &self.cols;
                let jqd: [f64; 6] = std::array::from_fn(|i| {
                    cols.iter().zip(&qd).zip(&self.scales).map(|((c, d), s)| c[i] * d / s).sum()
                });
                let vd: [f64; 6] = std::array::from_fn(|i| xdd[i] + self.gain * (xd[i] - jqd[i]));
                rates(self.model, q, self.rows, &self.scales, &v, &vd)?
            }
        };
        let (x, _, _) = self.desired(t);
        let planned = x.translation();
        point(self.model.space(), t, (q.to_vec(), qd, qdd), planned, planned)
    }

    /// The reported points and the first failure (the points stop there).
    fn run(mut self) -> Result<(Vec<TrajectoryPoint>, Option<PlanFailure>), PlanError> {
        let steps = self.options.steps;
        let total = self.options.duration;
        let time = |k: usize| total * k as f64 / (steps - 1) as f64;
        // enough sub-steps that K h <= 1/2 (the closed loop is then well inside the
        // Runge-Kutta method's stability region)
        let least = ((2.0 * self.options.gain / (steps - 1) as f64).ceil() as usize).clamp(1, MAX_SUBSTEPS);
        let mut m = least;
        // leaving a singular start the rates grow like t^(1/2): the first point is corrected
        // onto the path after a few sub-step doublings (nowhere else: a failure is reported)
        let singular_start = self.start_is_singular()?;
        let mut q = self.start.clone();
        let mut points = Vec::with_capacity(steps);
        points.push(self.point_at(0.0, &q, None, total)?);
        for k in 1..steps {
            let (t0, t1) = (time(k - 1), time(k));
            loop {
                let advanced = self.advance(t0, &q, t1, m)?;
                let (ok, position, rotation) = self.on_path(t1, &advanced.q)?;
                if ok {
                    let h = (t1 - t0) / m as f64;
                    points.push(self.point_at(t1, &advanced.q, advanced.limited, h)?);
                    q = advanced.q;
                    // try fewer sub-steps next time when well within the tolerance
                    if position <= 0.01 * self.options.tolerance
                        && rotation <= 0.01 * self.options.orientation_tolerance
                    {
                        m = (m / 2).max(least);
                    }
                    break;
                }
                let leaving_singular_start = k == 1 && singular_start;
                let cap = if leaving_singular_start { (4 * least).min(MAX_SUBSTEPS) } else { MAX_SUBSTEPS };
                if m >= cap {
                    if let Some(corrected) = self.correct(t1, &advanced.q)?.filter(|_| leaving_singular_start) {
                        let h = (t1 - t0) / m as f64;
                        points.push(self.point_at(t1, &corrected, None, h)?);
                        q = corrected;
                        break;
                    }
                    let why = if self.oriented {
                        format!("the tip stays {position:.3e} mm and {rotation:.3e} rad off the path")
                    } else {
                        format!("the tip stays {position:.3e} mm off the path")
                    };
                    let held = match self.bound_law(t1, &advanced.q, &mut vec![0.0; advanced.q.len()])? {
                        Some(bound) => format!("a limit holds it ({})", bound.join(", ")),
                        None => "the rate law cannot follow it (a singularity or the edge of the workspace)".to_owned(),
                    };
                    let failure = PlanFailure { point: k, t: t1, reason: format!("{why} with {m} sub-steps: {held}") };
                    return Ok((points, Some(failure)));
                }
                m = (m * 2).min(MAX_SUBSTEPS);
            }
        }
        Ok((points, None))
    }

    /// Whether the task Jacobian at the start loses rank (a position task at the straight
    /// configuration: the tip's z moves only at second order).
    fn start_is_singular(&self) -> Result<bool, PlanError> {
        let cols = jacobian_columns(self.model, &self.start, self.rows)?;
        let scaled: Vec<[f64; 6]> = cols.iter().zip(&self.scales).map(|(c, s)| c.map(|v| v * s)).collect();
        Ok(crate::ik::rank_deficient(self.rows, &scaled))
    }

    /// The configuration on the path at `t` nearest `q` (the QP's IK from `q`, every limit
    /// kept), or `None` if the IK does not reach it.
    fn correct(&mut self, t: f64, q: &[f64]) -> Result<Option<Vec<f64>>, PlanError> {
        let (goal, _, _) = self.desired(t);
        let target = IkTarget {
            position: goal.translation(),
            orientation: self.oriented.then_some(goal.real),
            ..self.target.clone()
        };
        let options = IkOptions {
            tolerance: Some(0.1 * self.options.tolerance),
            orientation_tolerance: Some(0.1 * self.options.orientation_tolerance),
            damping: 1e-9,
            ..IkOptions::default()
        };
        let r = self.ik.solve(self.model, &target, Some(q), Solver::Qp, &options)?;
        if !r.converged {
            return Ok(None);
        }
        Ok(Some(r.q))
    }
}
