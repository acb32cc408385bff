//! Many configurations at once: tip poses, positions and geometric Jacobians of a flat slice
//! of configurations (`dof` values each), on one core or on every core (rayon), for any
//! model. Each call checks its configuration as the single-configuration methods do.

use dq_core::DualQuaternion;
use rayon::prelude::*;

use crate::{Kinematics, RobotError};

/// Configurations per parallel task.
const TASK: usize = 1024;

/// How a batch runs.
///
/// ```
/// assert_ne!(cc_robot::Parallelism::OneCore, cc_robot::Parallelism::AllCores);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parallelism {
    /// On the calling thread.
    OneCore,
    /// On rayon's thread pool (every core by default).
    AllCores,
}

fn check_sizes(configurations: usize, dof: usize, out: usize) -> Result<usize, RobotError> {
    if dof == 0 || !configurations.is_multiple_of(dof) {
        return Err(RobotError::InvalidArgument {
            name: "configurations",
            message: format!("needs a multiple of {dof} values ({dof} per configuration), got {configurations}"),
        });
    }
    let n = configurations / dof;
    if out != n {
        return Err(RobotError::OutputSize { expected: n, got: out });
    }
    Ok(n)
}

/// Runs `f(q, out)` for every configuration, in tasks of [`TASK`] configurations.
fn run<T: Send>(
    dof: usize,
    qs: &[f64],
    out: &mut [T],
    parallelism: Parallelism,
    f: impl Fn(&[f64], &mut T) -> Result<(), RobotError> + Sync,
) -> Result<(), RobotError> {
    check_sizes(qs.len(), dof, out.len())?;
    let task = |(q, o): (&[f64], &mut [T])| -> Result<(), RobotError> {
        for (qi, oi) in q.chunks_exact(dof).zip(o.iter_mut()) {
            f(qi, oi)?;
        }
        Ok(())
    };
    match parallelism {
        Parallelism::OneCore => qs.chunks(dof * TASK).zip(out.chunks_mut(TASK)).try_for_each(task),
        Parallelism::AllCores => qs.par_chunks(dof * TASK).zip(out.par_chunks_mut(TASK)).try_for_each(task),
    }
}

/// The tip pose of every configuration of `qs` (flat, `model.dof()` values each) into `out`.
///
/// Errors: a length that is not a multiple of the DOF, `out` not one entry per
/// configuration, and the first error of any configuration.
///
/// ```
/// use cc_robot::{Parallelism, poses_batch, presets};
/// let robot = presets::paper_robot();
/// let qs = [0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0];
/// let mut out = [dq_core::DualQuaternion::identity(); 2];
/// poses_batch(&robot, &qs, &mut out, Parallelism::AllCores).unwrap();
/// assert_eq!(out[0].translation(), [0.0, 0.0, 960.0]);
/// ```
pub fn poses_batch<K: Kinematics + Sync>(
    model: &K,
    qs: &[f64],
    out: &mut [DualQuaternion<f64>],
    parallelism: Parallelism,
) -> Result<(), RobotError> {
    run(model.dof(), qs, out, parallelism, |q, o| {
        *o = model.pose(q)?;
        Ok(())
    })
}

/// The tip position (mm) of every configuration of `qs` into `out`; see [`poses_batch`].
///
/// ```
/// use cc_robot::{Parallelism, positions_batch, presets};
/// let mut out = [[0.0; 3]; 1];
/// positions_batch(&presets::paper_robot(), &[0.0; 4], &mut out, Parallelism::OneCore).unwrap();
/// assert_eq!(out[0], [0.0, 0.0, 960.0]);
/// ```
pub fn positions_batch<K: Kinematics + Sync>(
    model: &K,
    qs: &[f64],
    out: &mut [[f64; 3]],
    parallelism: Parallelism,
) -> Result<(), RobotError> {
    run(model.dof(), qs, out, parallelism, |q, o| {
        *o = model.position(q)?;
        Ok(())
    })
}

/// The geometric Jacobian `[J_v; J_w]` of every configuration of `qs`, columns in order,
/// `dof` columns per configuration in `out` (flat); see [`poses_batch`].
///
/// ```
/// use cc_robot::{Parallelism, jacobians_batch, presets};
/// let mut cols = vec![[0.0; 6]; 8];
/// jacobians_batch(&presets::paper_robot(), &[0.0; 8], &mut cols, Parallelism::AllCores).unwrap();
/// assert_eq!(cols[4][0], 720.0); // d x / d phi_1 at straight, second configuration
/// ```
pub fn jacobians_batch<K: Kinematics + Sync>(
    model: &K,
    qs: &[f64],
    out: &mut [[f64; 6]],
    parallelism: Parallelism,
) -> Result<(), RobotError> {
    let dof = model.dof();
    if dof == 0 || !out.len().is_multiple_of(dof) {
        return Err(RobotError::OutputSize { expected: qs.len(), got: out.len() });
    }
    // one "entry" per configuration: its dof columns
    let mut grouped: Vec<&mut [[f64; 6]]> = out.chunks_mut(dof).collect();
    run(dof, qs, &mut grouped, parallelism, |q, cols| {
        model.geometric_jacobian_into(q, cols)?;
        Ok(())
    })
}
