//! Task-space quintics along the screw path, IK at every point, exact rates.

use dq_core::{Dual, DualQuaternion, DualVec, Quaternion, Scalar, vec3};

use cc_robot::{CoordinateRole, InBendingVector, Kinematics};

use super::points::{PlanFailure, Trajectory, TrajectoryPoint, point, tendon_labels};
use super::rates::{D2, rates};
use super::screw::ScrewPath;
use super::{PlanOptions, check, quintic};
use crate::error::PlanError;
use crate::ik::{IkResult, IkTarget, IkWorkspace, Solver, check_start};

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
