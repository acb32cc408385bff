//! The minimum-norm rate law along a path and its exact time derivative.

use dq_core::{Dual, DualQuaternion, DualVec, Quaternion, Scalar};

use cc_robot::{InBendingVector, Kinematics};

use super::points::TrajectoryPoint;

use crate::error::PlanError;

/// The model's Jacobian at `q` by columns: position rows, or all six (`[v; w]`).
pub(super) fn jacobian_columns<K: Kinematics>(model: &K, q: &[f64], rows: usize) -> Result<Vec<[f64; 6]>, PlanError> {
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

/// The minimum-norm rate law `qd = S (J S)+ v` in the coordinates scaled by `scales` (`S`,
/// a section's rest length for its arc length, 1 for angles: the solvers' pricing of a
/// millimetre against a radian), and its exact time derivative along itself for a task
/// rate `v(t)` with derivative `vd`,
///
/// `qdd = S [ (J S)+ (vd - Jd qd) + (I - (J S)+ (J S)) (Jd S)^T y ]`, `y = ((J S)(J S)^T)+ v`,
///
/// where `Jd` is the time derivative of the Jacobian along `qd` (nested duals: exact). The
/// second term is the derivative of the pseudo-inverse itself; it lies in the null space of
/// `J`, so it is zero on a non-redundant task. Both are exact where `J` keeps its rank; at a
/// point where the rank drops (a position task at the straight configuration) the
/// pseudo-inverse has no derivative.
pub(super) fn rates<K: Kinematics>(
    model: &K,
    q: &[f64],
    rows: usize,
    scales: &[f64],
    v: &[f64; 6],
    vd: &[f64; 6],
) -> Result<(Vec<f64>, Vec<f64>), PlanError> {
    let n = q.len();
    let mut cols = jacobian_columns(model, q, rows)?;
    scale_columns(&mut cols, scales);
    let y = crate::ik::min_norm_multipliers_public(rows, &cols, v);
    let qd: Vec<f64> = cols.iter().zip(scales).map(|(c, s)| s * (0..rows).map(|i| c[i] * y[i]).sum::<f64>()).collect();
    let mut jd = jacobian_rate(model, q, &qd)?;
    // Jd qd (unscaled columns), then Jd S for the null-space term
    let bias: [f64; 6] = std::array::from_fn(|i| (0..n).map(|j| jd[j][i] * qd[j]).sum());
    scale_columns(&mut jd, scales);
    let z: Vec<f64> = jd.iter().map(|c| (0..rows).map(|i| c[i] * y[i]).sum()).collect();
    let corrected: [f64; 6] = std::array::from_fn(|i| vd[i] - bias[i]);
    let mut qdd = vec![0.0; n];
    crate::ik::min_norm_step_public(rows, &cols, &corrected, &mut qdd);
    // (I - J+ J) z, in the scaled coordinates
    let jz: [f64; 6] = std::array::from_fn(|i| if i < rows { (0..n).map(|j| cols[j][i] * z[j]).sum() } else { 0.0 });
    let mut projected = vec![0.0; n];
    crate::ik::min_norm_step_public(rows, &cols, &jz, &mut projected);
    for (((a, zi), p), s) in qdd.iter_mut().zip(&z).zip(&projected).zip(scales) {
        *a = s * (*a + zi - p);
    }
    Ok((qd, qdd))
}

/// `qd = S (J S)+ v` from the unscaled Jacobian columns `cols` (scaled in place).
pub(super) fn scaled_min_norm(rows: usize, scales: &[f64], cols: &mut [[f64; 6]], v: &[f64; 6], qd: &mut [f64]) {
    scale_columns(cols, scales);
    crate::ik::min_norm_step_public(rows, cols, v, qd);
    for (d, s) in qd.iter_mut().zip(scales) {
        *d *= s;
    }
}

/// Multiplies column `j` by `scales[j]`.
fn scale_columns(cols: &mut [[f64; 6]], scales: &[f64]) {
    for (c, s) in cols.iter_mut().zip(scales) {
        if *s != 1.0 {
            for v in c.iter_mut() {
                *v *= s;
            }
        }
    }
}

pub(super) type D2 = DualVec<Dual<f64>, 1>;

/// First and second derivatives, along the nested tangent, of a pose computed on [`D2`]:
/// `(p', p'', w, w')` with `w = 2 vec(r' r*)` the angular velocity in the base frame and
/// `w' = 2 vec(r'' r* + r' r'*)` its derivative.
pub(super) fn pose_jets(x: &DualQuaternion<D2>) -> ([f64; 3], [f64; 3], [f64; 3], [f64; 3]) {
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
pub(super) fn jacobian_rate<K: Kinematics>(model: &K, q: &[f64], qd: &[f64]) -> Result<Vec<[f64; 6]>, PlanError> {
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

/// Converts a point planned in the bending-vector form `uv` to the model's coordinates,
/// with exact time derivatives (second-order nested duals through `hypot` and `atan2`).
pub(super) fn to_model_coordinates<K: Kinematics>(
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
