//! Quintic trajectory planning (the paper's Fig. 6).
//!
//! - [`quintic`]: the time scaling `s = 10 t^3 - 15 t^4 + 6 t^5` (zero velocity and
//!   acceleration at both ends).
//! - [`plan_joint_space`]: `q(t) = q0 + (q1 - q0) s(t/T)`, derivatives analytic.
//! - [`plan_task_space`]: the tip follows the dual-quaternion screw path from the start pose
//!   to the goal (ScLERP `x0 (x0* x1)^s`; for a position-only goal the straight line, which
//!   is the ScLERP of the translations), time-scaled by the quintic; IK at every point, warm
//!   started from the previous one. Joint rates are the minimum-norm rates
//!   `qd = J+ xd = J^T y` and the accelerations their exact time derivative
//!   `qdd = J+ (xdd - Jd qd) + (I - J+ J) Jd^T y` (the last term, the derivative of `J+`,
//!   lies in the null space: it matters on redundant robots), with `xd, xdd` differentiated
//!   through the ScLERP and `Jd` from the mixed second derivatives of the model (nested dual
//!   numbers): no finite differences. Where the task Jacobian loses rank (a position task
//!   at the straight configuration) `J+` has no derivative: the rates there are those of
//!   the pseudo-inverse at a singular point, and near it the true accelerations grow like
//!   `t^(-1/2)`.

use dq_core::{Dual, DualQuaternion, DualVec, Quaternion, Scalar, vec3};

use cc_robot::{CoordinateRole, InBendingVector, Kinematics, wrap_angle};

use crate::ik::{IkOptions, IkTarget, IkWorkspace, Solver, check_start};
use crate::{IkResult, PlanError};

/// Quintic time scaling on `t in [0, 1]`: `(s, ds/dt, d2s/dt2)`.
///
/// ```
/// let (s, v, a) = planners::trajectory::quintic(0.5);
/// assert_eq!((s, v), (0.5, 1.875));
/// assert_eq!(a, 0.0);
/// assert_eq!(planners::trajectory::quintic(1.0), (1.0, 0.0, 0.0));
/// ```
#[must_use]
pub fn quintic(t: f64) -> (f64, f64, f64) {
    let t = t.clamp(0.0, 1.0);
    let (t2, t3) = (t * t, t * t * t);
    (t3 * (10.0 - 15.0 * t + 6.0 * t2), 30.0 * t2 * (1.0 - 2.0 * t + t2), 60.0 * t * (1.0 - 3.0 * t + 2.0 * t2))
}

/// Settings of a planned trajectory.
///
/// ```
/// let o = planners::trajectory::PlanOptions::default();
/// assert_eq!(o.steps, 50);
/// assert_eq!(o.ik.damping, planners::trajectory::TRACKING_DAMPING);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PlanOptions {
    /// Number of trajectory points, both ends included (the paper: 50).
    pub steps: usize,
    /// Duration (s) of the motion.
    pub duration: f64,
    /// IK solver at every point.
    pub solver: Solver,
    /// IK settings. The default starts the damping at [`TRACKING_DAMPING`]: every solve
    /// starts from a second-order prediction of its point, where the undamped step
    /// converges fastest (the damping still grows after a step that fails).
    pub ik: IkOptions,
}

/// The initial damping of a plan's IK solves by default (relative, see
/// [`IkOptions::damping`]): nearly Gauss-Newton, against the stand-alone default `1e-3`.
pub const TRACKING_DAMPING: f64 = 1e-9;

impl Default for PlanOptions {
    fn default() -> Self {
        let ik = IkOptions { damping: TRACKING_DAMPING, ..IkOptions::default() };
        Self { steps: 50, duration: 1.0, solver: Solver::Dls, ik }
    }
}

/// One point of a trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct TrajectoryPoint {
    /// Time (s).
    pub t: f64,
    /// Coordinates.
    pub q: Vec<f64>,
    /// Coordinate velocities (per s).
    pub qd: Vec<f64>,
    /// Coordinate accelerations (per s^2).
    pub qdd: Vec<f64>,
    /// The planned tip position (mm).
    pub planned: [f64; 3],
    /// The tip position the configuration reaches (mm).
    pub reached: [f64; 3],
    /// `|planned - reached|` (mm).
    pub error: f64,
    /// Tendon shortenings (mm), in the order of `ccrobot tendons` (section by section).
    pub tendons: Vec<f64>,
    /// Their rates (mm/s), `J_l qd`, exact.
    pub tendons_d: Vec<f64>,
    /// Their accelerations (mm/s^2), `J_l qdd + J_l_dot qd`, exact.
    pub tendons_dd: Vec<f64>,
}

/// A planned trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// Coordinate labels (`phi1, delta1, ...`).
    pub labels: Vec<String>,
    /// Tendon labels (`l1.1, l1.2, ...`: section.tendon, from 1), the order of the points'
    /// tendon values.
    pub tendon_labels: Vec<String>,
    /// The points, in time order.
    pub points: Vec<TrajectoryPoint>,
    /// Whether every IK solve converged (within the limits: every point always is).
    pub converged: bool,
    /// The first point whose IK did not converge, and why.
    pub failure: Option<PlanFailure>,
}

/// Where and why a task-space plan could not follow its path.
///
/// ```
/// let f = planners::trajectory::PlanFailure { point: 7, t: 0.14, reason: "the closest configuration within the limits is 1.2 mm away".into() };
/// assert_eq!(f.to_string(), "point 7 (t = 0.14 s): the closest configuration within the limits is 1.2 mm away");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PlanFailure {
    /// The point's index (0 is the start).
    pub point: usize,
    /// Its time (s).
    pub t: f64,
    /// What the IK found there.
    pub reason: String,
}

impl std::fmt::Display for PlanFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "point {} (t = {} s): {}", self.point, self.t, self.reason)
    }
}

impl Trajectory {
    /// The largest tracking error (mm).
    ///
    /// ```
    /// use cc_robot::presets;
    /// use planners::trajectory::{PlanOptions, plan_task_space};
    /// let robot = presets::paper_robot();
    /// let t = plan_task_space(&robot, None, &planners::IkTarget::position(presets::PAPER_P2), &PlanOptions::default()).unwrap();
    /// assert!(t.max_error() < 1e-9);
    /// ```
    #[must_use]
    pub fn max_error(&self) -> f64 {
        self.points.iter().map(|p| p.error).fold(0.0, f64::max)
    }

    /// CSV text with a header: `step,t`, the coordinates by label (`phi1,delta1,...`), their
    /// rates (`phi1_d,...`) and accelerations (`phi1_dd,...`), the planned and reached
    /// positions, `error_mm`, and every tendon's shortening, rate and acceleration
    /// (`l1.1,...`, `l1.1_d,...`, `l1.1_dd,...`: section.tendon).
    ///
    /// ```
    /// use cc_robot::presets;
    /// use planners::trajectory::{PlanOptions, plan_task_space};
    /// let t = plan_task_space(&presets::paper_robot(), None, &planners::IkTarget::position(presets::PAPER_P2), &PlanOptions::default()).unwrap();
    /// let csv = t.to_csv();
    /// assert!(csv.starts_with("step,t,phi1,delta1,phi2,delta2,phi1_d"));
    /// assert!(csv.lines().next().unwrap().ends_with("l2.4_dd"));
    /// assert_eq!(csv.lines().count(), 51);
    /// ```
    #[must_use]
    pub fn to_csv(&self) -> String {
        let mut header = vec!["step".to_owned(), "t".to_owned()];
        for suffix in ["", "_d", "_dd"] {
            header.extend(self.labels.iter().map(|l| format!("{l}{suffix}")));
        }
        header.extend(["planned_x", "planned_y", "planned_z", "x", "y", "z", "error_mm"].map(String::from));
        for suffix in ["", "_d", "_dd"] {
            header.extend(self.tendon_labels.iter().map(|l| format!("{l}{suffix}")));
        }
        let mut out = header.join(",");
        out.push('\n');
        for (k, p) in self.points.iter().enumerate() {
            let mut row = vec![k.to_string(), format!("{}", p.t)];
            row.extend(p.q.iter().chain(&p.qd).chain(&p.qdd).map(|v| format!("{v}")));
            row.extend(p.planned.iter().chain(&p.reached).map(|v| format!("{v}")));
            row.push(format!("{:e}", p.error));
            row.extend(p.tendons.iter().chain(&p.tendons_d).chain(&p.tendons_dd).map(|v| format!("{v}")));
            out.push_str(&row.join(","));
            out.push('\n');
        }
        out
    }
}

/// The tendon labels `l<section>.<tendon>` (from 1), in the order of the tendon rows.
fn tendon_labels(space: &cc_robot::ConfigurationSpace) -> Vec<String> {
    space.tendon_rows().iter().map(|r| format!("l{}.{}", r.section + 1, r.tendon + 1)).collect()
}

/// A point with its tendon shortenings, rates and accelerations from `q`, `qd`, `qdd`
/// (`space` is the space of those coordinates); `error` is `|planned - reached|`.
fn point(
    space: &cc_robot::ConfigurationSpace,
    t: f64,
    (q, qd, qdd): (Vec<f64>, Vec<f64>, Vec<f64>),
    planned: [f64; 3],
    reached: [f64; 3],
) -> Result<TrajectoryPoint, PlanError> {
    let m = space.tendon_motion(&q, &qd, &qdd)?;
    Ok(TrajectoryPoint {
        t,
        q,
        qd,
        qdd,
        planned,
        reached,
        error: vec3::distance(planned, reached),
        tendons: m.shortening,
        tendons_d: m.rate,
        tendons_dd: m.acceleration,
    })
}

/// Most points a plan may have (a larger request is refused before anything is allocated).
pub const MAX_STEPS: usize = 1_000_000;

fn check(options: &PlanOptions) -> Result<(), PlanError> {
    if !(2..=MAX_STEPS).contains(&options.steps) {
        return Err(PlanError::InvalidOption {
            name: "steps",
            message: format!("needs 2 to {MAX_STEPS} points, got {}", options.steps),
        });
    }
    if !(options.duration.is_finite() && options.duration > 0.0) {
        return Err(PlanError::InvalidOption {
            name: "duration",
            message: format!("must be positive seconds, got {}", options.duration),
        });
    }
    Ok(())
}

/// A joint-space quintic from `q0` to `q1` (analytic derivatives), with the tendons' motion.
/// A `delta` of a section that bends in every plane takes the short way round (from 3.0 to
/// -3.0 through pi, 0.28 rad, not 6.0), wrapped into `(-pi, pi]`; with a narrower range it
/// moves inside the range.
///
/// ```
/// use cc_robot::presets;
/// use planners::trajectory::{PlanOptions, plan_joint_space};
/// let robot = presets::paper_robot();
/// let t = plan_joint_space(&robot, &[0.0; 4], &[0.5, 0.8, 1.0, 0.6], &PlanOptions::default()).unwrap();
/// assert_eq!(t.points.len(), 50);
/// assert_eq!(t.points[49].qd, vec![0.0; 4]);
/// assert_eq!(t.points[49].tendons.len(), 8);
/// ```
pub fn plan_joint_space<K: Kinematics>(
    model: &K,
    q0: &[f64],
    q1: &[f64],
    options: &PlanOptions,
) -> Result<Trajectory, PlanError> {
    check(options)?;
    let n = model.dof();
    let space = model.space();
    check_start(space, q0)?;
    space.check(q1)?;
    let t_total = options.duration;
    // the change of every coordinate; the short way round for a delta that may take any value
    let mut change: Vec<f64> = (0..n).map(|i| q1[i] - q0[i]).collect();
    let mut wraps = vec![false; n];
    for (at, s) in space.sections() {
        if s.coordinates == cc_robot::Coordinates::PhiDelta && s.bends_in_every_plane() {
            let i = at + 1;
            change[i] = wrap_angle(change[i]);
            wraps[i] = true;
        }
    }
    let mut points = Vec::with_capacity(options.steps);
    for k in 0..options.steps {
        let tau = k as f64 / (options.steps - 1) as f64;
        let (s, sd, sdd) = quintic(tau);
        let q: Vec<f64> = (0..n)
            .map(|i| match (wraps[i], k + 1 == options.steps) {
                (_, true) => q1[i],
                (true, false) => wrap_angle(q0[i] + change[i] * s),
                (false, false) => q0[i] + change[i] * s,
            })
            .collect();
        let qd = (0..n).map(|i| change[i] * sd / t_total).collect();
        let qdd = (0..n).map(|i| change[i] * sdd / (t_total * t_total)).collect();
        let reached = model.position(&q)?;
        points.push(point(space, tau * t_total, (q, qd, qdd), reached, reached)?);
    }
    Ok(Trajectory {
        labels: space.labels().to_vec(),
        tendon_labels: tendon_labels(space),
        points,
        converged: true,
        failure: None,
    })
}

/// The task-space quintic along the dual-quaternion screw path from the pose at `q0`
/// (default: straight) to `target`, with IK at every point, and every point's tendon
/// shortenings, rates and accelerations. A pointing-direction target is planned as the pose
/// that turns the start's tool axis onto the direction by the shortest rotation.
///
/// Dual-quaternion models are planned in their bending-vector coordinates (where the
/// minimum-norm rate path is smooth through the straight configuration) and converted back,
/// positions and their time derivatives exactly; each IK solve is warm-started from the
/// second-order prediction `q + qd dt + qdd dt^2 / 2`, so the discrete IK path follows the
/// rate path whose derivatives are reported. A `delta` at a straight section (undefined)
/// is shown as the value it takes at the next point, with zero rates.
///
/// ```
/// use cc_robot::presets;
/// use planners::trajectory::{PlanOptions, plan_task_space};
/// let robot = presets::paper_robot();
/// let target = planners::IkTarget::position(presets::PAPER_P2);
/// let t = plan_task_space(&robot, None, &target, &PlanOptions::default()).unwrap();
/// let last = t.points.last().unwrap();
/// assert!((last.reached[0] - presets::PAPER_P2[0]).abs() < 1e-9);
/// assert!(last.qd.iter().chain(&last.qdd).all(|v| v.abs() < 1e-9));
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
    let (mut points, failure) = match space.has_phi_delta().then(|| InBendingVector::new(model)).flatten() {
        Some(uv) => {
            let (pts, ok) = plan_points(&uv, &uv.from_model(&start)?, target, options)?;
            let mut converted = Vec::with_capacity(pts.len());
            for p in pts {
                converted.push(to_model_coordinates(&uv, p)?);
            }
            (converted, ok)
        }
        None => plan_points(model, &start, target, options)?,
    };
    for p in &mut points {
        p.reached = model.position(&p.q)?;
        p.error = vec3::distance(p.planned, p.reached);
    }
    // delta is undefined where a section is straight: show the value it takes next
    for (i, kind) in space.kinds().iter().enumerate() {
        if kind.role == CoordinateRole::Delta {
            for k in (0..points.len().saturating_sub(1)).rev() {
                if points[k].q[i - 1] == 0.0 {
                    points[k].q[i] = points[k + 1].q[i];
                }
            }
        }
    }
    Ok(Trajectory {
        labels: space.labels().to_vec(),
        tendon_labels: tendon_labels(space),
        points,
        converged: failure.is_none(),
        failure,
    })
}

/// The points of a task-space plan in the coordinates of `model`, and the first failure.
/// Every point lies within the limits: where the plan's solver returns a configuration
/// outside them (`pinv` and `dls` do not enforce limits), the point is solved again by the
/// QP from the last point.
fn plan_points<K: Kinematics>(
    model: &K,
    start: &[f64],
    target: &IkTarget,
    options: &PlanOptions,
) -> Result<(Vec<TrajectoryPoint>, Option<PlanFailure>), PlanError> {
    let x0 = model.pose(start)?;
    // a direction target is planned as the pose that turns the start's tool axis onto it by
    // the shortest rotation (its rotation about the axis stays the start's): a pose path,
    // which needs six coordinates or more to be followed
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
    let path = ScrewPath::new(x0, goal)?;
    let t_total = options.duration;
    let dt = t_total / (options.steps - 1) as f64;
    let rows = if oriented { 6 } else { 3 };
    let space = model.space();
    let mut q = start.to_vec();
    let (mut qd, mut qdd) = (vec![0.0; q.len()], vec![0.0; q.len()]);
    let mut points = Vec::with_capacity(options.steps);
    let mut failure = None;
    // one workspace for every point's solve (the QP fallback's clarabel setup is kept)
    let mut ws = IkWorkspace::new();
    for k in 0..options.steps {
        let tau = k as f64 / (options.steps - 1) as f64;
        let (s, sd, sdd) = quintic(tau);
        let (x, dx, ddx) = path.at(s);
        let planned = x.translation();
        if k > 0 {
            let point_target = IkTarget {
                position: planned,
                orientation: oriented.then_some(x.real),
                direction: None,
                ..target.clone()
            };
            let mut guess: Vec<f64> = (0..q.len()).map(|i| q[i] + qd[i] * dt + 0.5 * qdd[i] * dt * dt).collect();
            if space.violation(&guess).is_some() {
                guess.clone_from(&q);
            }
            let mut r: IkResult = ws.solve(model, &point_target, Some(&guess), options.solver, &options.ik)?;
            if !r.within_limits() {
                r = ws.solve(model, &point_target, Some(&q), Solver::Qp, &options.ik)?;
            }
            if !r.converged && failure.is_none() {
                let reason = match &r.violation {
                    Some(v) => format!("no configuration within the limits found ({v})"),
                    None if oriented => format!(
                        "the closest configuration within the limits found is {:.3e} mm and {:.3e} rad from the path",
                        r.position_error, r.orientation_error
                    ),
                    None => format!(
                        "the closest configuration within the limits found is {:.3e} mm from the path",
                        r.position_error
                    ),
                };
                failure = Some(PlanFailure { point: k, t: tau * t_total, reason });
            }
            q = r.q;
        }
        // task velocity and acceleration in time: d/dt = sd/T d/ds
        let xd: [f64; 6] = std::array::from_fn(|i| dx[i] * sd / t_total);
        let xdd: [f64; 6] = std::array::from_fn(|i| (ddx[i] * sd * sd + dx[i] * sdd) / (t_total * t_total));
        (qd, qdd) = rates(model, &q, rows, &xd, &xdd)?;
        // tendons in the planning coordinates (the bending vector for chains): analytic at
        // straight; the reached position is filled in by the caller
        points.push(point(space, tau * t_total, (q.clone(), qd.clone(), qdd.clone()), planned, planned)?);
    }
    Ok((points, failure))
}

/// Converts a point planned in the bending-vector form `uv` to the model's coordinates,
/// with exact time derivatives (second-order nested duals through `hypot` and `atan2`).
fn to_model_coordinates<K: Kinematics>(
    uv: &InBendingVector<'_, K>,
    p: TrajectoryPoint,
) -> Result<TrajectoryPoint, PlanError> {
    let q = uv.to_model(&p.q)?;
    let (mut qd, mut qdd) = (p.qd.clone(), p.qdd.clone());
    for ((at, s), (_, target)) in uv.space().sections().iter().zip(uv.model().space().sections()) {
        let at = *at;
        if target.coordinates != cc_robot::Coordinates::PhiDelta {
            continue;
        }
        let jet =
            |i: usize| DualVec::new(Dual::new(p.q[at + i], [p.qd[at + i]]), [Dual::new(p.qd[at + i], [p.qdd[at + i]])]);
        let (u, v): (D2, D2) = (jet(0), jet(1));
        let moving = p.qd[at] != 0.0 || p.qd[at + 1] != 0.0 || p.qdd[at] != 0.0 || p.qdd[at + 1] != 0.0;
        if p.q[at] == 0.0 && p.q[at + 1] == 0.0 && !moving {
            // at rest and straight: delta is undefined, every rate is zero
            for i in 0..2 {
                qd[at + i] = 0.0;
                qdd[at + i] = 0.0;
            }
            continue;
        }
        let phi = u.hypot(v);
        let delta = v.atan2(u);
        qd[at] = phi.re.eps[0];
        qdd[at] = phi.eps[0].eps[0];
        qd[at + 1] = delta.re.eps[0];
        qdd[at + 1] = delta.eps[0].eps[0];
        debug_assert!(s.dof() >= 2);
    }
    Ok(TrajectoryPoint { q, qd, qdd, ..p })
}

/// The model's Jacobian at `q` by columns: position rows, or all six (`[v; w]`).
fn jacobian_columns<K: Kinematics>(model: &K, q: &[f64], rows: usize) -> Result<Vec<[f64; 6]>, PlanError> {
    let mut cols = vec![[0.0; 6]; q.len()];
    if rows == 3 {
        let mut p = vec![[0.0; 3]; q.len()];
        model.position_jacobian_into(q, &mut p)?;
        for (c, s) in cols.iter_mut().zip(&p) {
            *c = [s[0], s[1], s[2], 0.0, 0.0, 0.0];
        }
    } else {
        model.geometric_jacobian_into(q, &mut cols)?;
    }
    Ok(cols)
}

/// The minimum-norm rate law `qd = J+ xd` and its exact time derivative along itself,
///
/// `qdd = J+ (xdd - Jd qd) + (I - J+ J) Jd^T y`, with `qd = J^T y`, `y = (J J^T)^+ xd`,
///
/// where `Jd` is the time derivative of the Jacobian along `qd` (nested duals: exact). The
/// second term is the derivative of `J+` itself; it lies in the null space of `J`, so it is
/// zero on a non-redundant task and the tip's acceleration is the same with or without it.
/// Both are exact where `J` keeps its rank; at a point where the rank drops (a position task
/// at the straight configuration) `J+` has no derivative.
fn rates<K: Kinematics>(
    model: &K,
    q: &[f64],
    rows: usize,
    xd: &[f64; 6],
    xdd: &[f64; 6],
) -> Result<(Vec<f64>, Vec<f64>), PlanError> {
    let n = q.len();
    let cols = jacobian_columns(model, q, rows)?;
    let y = crate::ik::min_norm_multipliers_public(rows, &cols, xd);
    let qd: Vec<f64> = cols.iter().map(|c| (0..rows).map(|i| c[i] * y[i]).sum()).collect();
    let jd = jacobian_rate(model, q, &qd)?;
    // Jd qd, and Jd^T y
    let bias: [f64; 6] = std::array::from_fn(|i| (0..n).map(|j| jd[j][i] * qd[j]).sum());
    let z: Vec<f64> = jd.iter().map(|c| (0..rows).map(|i| c[i] * y[i]).sum()).collect();
    let corrected: [f64; 6] = std::array::from_fn(|i| xdd[i] - bias[i]);
    let mut qdd = vec![0.0; n];
    crate::ik::min_norm_step_public(rows, &cols, &corrected, &mut qdd);
    // (I - J+ J) z
    let jz: [f64; 6] = std::array::from_fn(|i| if i < rows { (0..n).map(|j| cols[j][i] * z[j]).sum() } else { 0.0 });
    let mut projected = vec![0.0; n];
    crate::ik::min_norm_step_public(rows, &cols, &jz, &mut projected);
    for ((a, zi), p) in qdd.iter_mut().zip(&z).zip(&projected) {
        *a += zi - p;
    }
    Ok((qd, qdd))
}

type D2 = DualVec<Dual<f64>, 1>;

/// First and second derivatives, along the nested tangent, of a pose computed on [`D2`]:
/// `(p', p'', w, w')` with `w = 2 vec(r' r*)` the angular velocity in the base frame and
/// `w' = 2 vec(r'' r* + r' r'*)` its derivative.
fn pose_jets(x: &DualQuaternion<D2>) -> ([f64; 3], [f64; 3], [f64; 3], [f64; 3]) {
    let comp = |c: D2| (c.re.re, c.re.eps[0], c.eps[0].eps[0]);
    let p = x.translation().map(comp);
    let r = x.real.to_array().map(comp);
    let r0 = Quaternion::new(r[0].0, r[1].0, r[2].0, r[3].0);
    let r1 = Quaternion::new(r[0].1, r[1].1, r[2].1, r[3].1);
    let r2 = Quaternion::new(r[0].2, r[1].2, r[2].2, r[3].2);
    let w = (r1 * r0.conj()).vector().map(|v| 2.0 * v);
    let wd = (r2 * r0.conj() + r1 * r1.conj()).vector().map(|v| 2.0 * v);
    (p.map(|c| c.1), p.map(|c| c.2), w, wd)
}

/// The columns of `Jd`, the time derivative of the Jacobian `[v; w]` along `qd`: column `j`
/// is the mixed second derivative of the pose along `e_j` and `qd` (nested duals: exact),
/// `(d/dqd dp/dq_j, 2 vec(r_jt r* + r_j r_t*))`.
fn jacobian_rate<K: Kinematics>(model: &K, q: &[f64], qd: &[f64]) -> Result<Vec<[f64; 6]>, PlanError> {
    // RATE_CHUNK columns per pass: the outer tangents are e_j, the inner one is qd
    let mut out = Vec::with_capacity(q.len());
    let mut qq: Vec<DualVec<Dual<f64>, RATE_CHUNK>> = Vec::with_capacity(q.len());
    for first in (0..q.len()).step_by(RATE_CHUNK) {
        qq.clear();
        qq.extend(q.iter().zip(qd).enumerate().map(|(i, (&a, &b))| {
            let seed = std::array::from_fn(|k| Dual::constant(if i == first + k { 1.0 } else { 0.0 }));
            DualVec::new(Dual::new(a, [b]), seed)
        }));
        let x = model.pose(&qq)?;
        let p = x.translation();
        let r = x.real.to_array();
        let part = |f: &dyn Fn(&DualVec<Dual<f64>, RATE_CHUNK>) -> f64| {
            Quaternion::new(f(&r[0]), f(&r[1]), f(&r[2]), f(&r[3]))
        };
        let (r0, rt) = (part(&|c| c.re.re), part(&|c| c.re.eps[0]));
        for k in 0..RATE_CHUNK.min(q.len() - first) {
            let (rj, rjt) = (part(&|c| c.eps[k].re), part(&|c| c.eps[k].eps[0]));
            let w = (rjt * r0.conj() + rj * rt.conj()).vector();
            let pj = p.map(|c| c.eps[k].eps[0]);
            out.push([pj[0], pj[1], pj[2], 2.0 * w[0], 2.0 * w[1], 2.0 * w[2]]);
        }
    }
    Ok(out)
}

/// Columns of `Jd` per nested-dual pass in [`jacobian_rate`].
const RATE_CHUNK: usize = 4;

/// A pose on the path with its first and second derivatives `[p; w]` in the path parameter.
type PathJet = (DualQuaternion<f64>, [f64; 6], [f64; 6]);

/// The ScLERP screw path `x(s) = x0 (x0* x1)^s` with exact first and second derivatives in
/// `s` of the position and the angular velocity `[p; w]` (from `x' = x l` and `x'' = x l l`,
/// `l = ln(x0* x1)`).
struct ScrewPath {
    x0: DualQuaternion<f64>,
    /// `ln(x0* x1)`, half the screw's twist, computed once.
    log: DualQuaternion<f64>,
}

impl ScrewPath {
    fn new(x0: DualQuaternion<f64>, x1: DualQuaternion<f64>) -> Result<Self, PlanError> {
        let log = (x0.conj() * x1).ln()?;
        Ok(Self { x0, log })
    }

    /// `(x(s), [p'; w] per unit s, [p''; w'] per unit s^2)`.
    fn at(&self, s: f64) -> PathJet {
        // x(s) = x0 (x0* x1)^s = x0 exp(s l), l = ln(x0* x1) taken once in `new`; exp(s l)
        // commutes with l, so x' = x l and x'' = x l l: exact, three products
        let value = self.x0 * self.log.map(|v| s * v).exp();
        let first = value * self.log;
        let second = first * self.log;
        let (x, xd, xdd) = (value.to_array(), first.to_array(), second.to_array());
        let jet = |i: usize| DualVec::new(Dual::new(x[i], [xd[i]]), [Dual::new(xd[i], [xdd[i]])]);
        let x: DualQuaternion<D2> = DualQuaternion::from_array(std::array::from_fn(jet));
        let (pd, pdd, w, wd) = pose_jets(&x);
        (value, [pd[0], pd[1], pd[2], w[0], w[1], w[2]], [pdd[0], pdd[1], pdd[2], wd[0], wd[1], wd[2]])
    }
}
