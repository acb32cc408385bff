//! Four configurations per instruction: the chain's generic pose on SIMD lanes.

use dq_core::DualQuaternion;
use dq_core::simd::{LaneVector, Lanes};

use crate::error::RobotError;
use crate::kinematics::Kinematics;

/// Chains with up to this many coordinates run on SIMD lanes (a stack buffer of lanes).
pub(crate) const LANE_DOF: usize = 32;

/// The poses of four configurations (`q4`: four times `dof` values) on SIMD lanes, by a
/// model whose generic pose does not branch on values (a chain, a declared robot's
/// generated code); one by one where a lane is rejected, so that the error is that
/// configuration's own.
/// `lanes` is scratch of at least `dof` lanes.
#[inline(always)]
fn four_poses<K: Kinematics, V: LaneVector>(
    chain: &K,
    q4: &[f64],
    lanes: &mut [Lanes<V>],
    out: &mut [DualQuaternion<f64>],
) -> Result<(), RobotError> {
    let dof = chain.dof();
    for (j, lane) in lanes[..dof].iter_mut().enumerate() {
        *lane = Lanes::new([q4[j], q4[dof + j], q4[2 * dof + j], q4[3 * dof + j]]);
    }
    match chain.pose(&lanes[..dof]) {
        Ok(x) => {
            let parts = x.to_array().map(Lanes::to_array);
            for (lane, o) in out.iter_mut().enumerate() {
                *o = DualQuaternion::from_array(parts.map(|p| p[lane]));
            }
            Ok(())
        }
        Err(_) => {
            for (q, o) in q4.chunks_exact(dof).zip(out.iter_mut()) {
                *o = chain.pose(q)?;
            }
            Ok(())
        }
    }
}

/// [`four_poses`] over every group of four, with `lanes` as scratch.
#[inline(always)]
pub(crate) fn groups_of_four<K: Kinematics, V: LaneVector>(
    chain: &K,
    q4: std::slice::ChunksExact<'_, f64>,
    o4: std::slice::ChunksExactMut<'_, DualQuaternion<f64>>,
    lanes: &mut [Lanes<V>],
) -> Result<(), RobotError> {
    for (q, o) in q4.zip(o4) {
        four_poses(chain, q, lanes, o)?;
    }
    Ok(())
}
