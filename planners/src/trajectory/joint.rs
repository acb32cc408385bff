//! Joint-space quintics: every coordinate from its start to its goal, analytic derivatives.

use cc_robot::{Kinematics, wrap_angle};

use crate::ik::check_start;

use super::points::{Trajectory, point, tendon_labels};
use super::{PlanOptions, check, quintic};
use crate::error::PlanError;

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
    if let Some(scene) = &options.scene {
        crate::ik::check_start_clear(model, scene, q0)?;
    }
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
    // with a scene: checked (a joint-space plan has no other way to go)
    let failure = match &options.scene {
        Some(scene) => super::detour::check_points(model, scene, &points)?,
        None => None,
    };
    Ok(Trajectory {
        labels: space.labels().to_vec(),
        units: space.kinds().iter().map(|k| k.role.unit()).collect(),
        tendon_labels: tendon_labels(space),
        points,
        converged: failure.is_none(),
        failure,
    })
}
