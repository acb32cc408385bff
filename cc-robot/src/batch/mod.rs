//! Many configurations at once: tip poses, positions and geometric Jacobians of a flat slice
//! of configurations (`dof` values each), on one core or on every core (rayon), for any
//! model.
//!
//! Owns the batch functions and their dispatch (this file), four configurations per
//! instruction on SSE2 lanes (`lanes`), and the same on AVX2 registers (`avx`, which uses
//! `lanes`; the dispatch picks it at run time). May use: `kinematics`, `chain`, `error` and
//! `cpu`.
//! For chains and declared robots, poses and positions run four configurations per
//! instruction: the chain's generic `pose` (a declared robot's chain) on SIMD lanes, equal
//! to the one-by-one results to rounding (the lanes' sine and cosine are within 2 ulps of
//! `std`'s). The lanes are [`F64x4`] (two SSE2 registers), or, on CPUs with AVX2 and FMA,
//! one AVX register (`avx`) for chains of plain sections, with the same bits. Other
//! models (the DH baselines, whose matrix-to-quaternion conversion branches on values) run
//! one configuration at a time. Each configuration is checked as the single-configuration
//! methods do, with the same errors.

use dq_core::DualQuaternion;
use dq_core::simd::F64x4;
use rayon::prelude::*;

#[cfg(target_arch = "x86_64")]
mod avx;
mod lanes;

use lanes::{LANE_DOF, groups_of_four};

use crate::chain::Chain;
use crate::error::RobotError;
use crate::kinematics::Kinematics;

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

/// Checks the sizes, then runs `task(configurations, outputs)` on tasks of [`TASK`]
/// configurations, on one core or on rayon's pool.
fn dispatch<T: Send>(
    dof: usize,
    qs: &[f64],
    out: &mut [T],
    parallelism: Parallelism,
    task: impl Fn(&[f64], &mut [T]) -> Result<(), RobotError> + Sync,
) -> Result<(), RobotError> {
    check_sizes(qs.len(), dof, out.len())?;
    let task = |(q, o): (&[f64], &mut [T])| task(q, o);
    match parallelism {
        Parallelism::OneCore => qs.chunks(dof * TASK).zip(out.chunks_mut(TASK)).try_for_each(task),
        Parallelism::AllCores => qs.par_chunks(dof * TASK).zip(out.par_chunks_mut(TASK)).try_for_each(task),
    }
}

/// The poses of a task: for chains and declared robots (whose generic poses do not branch
/// on values), groups of four on lanes, the rest one by one. A chain of plain sections runs
/// on AVX2 registers where the CPU has them (a declared robot of plain sections too, through
/// its chain: the same bits as the chain, and the fastest path measured); otherwise a chain
/// runs its own pose on SSE2 lanes and a declared robot its generated code.
fn poses_in<K: Kinematics>(model: &K, qs: &[f64], out: &mut [DualQuaternion<f64>]) -> Result<(), RobotError> {
    let dof = model.dof();
    // lanes need code that does not branch on values: the chains' and declared robots'
    // poses; the DH baselines convert a matrix to a quaternion by cases
    let Some(chain) = model.as_chain().filter(|_| dof <= LANE_DOF) else {
        for (q, o) in qs.chunks_exact(dof).zip(out.iter_mut()) {
            *o = model.pose(q)?;
        }
        return Ok(());
    };
    // a chain's `as_chain` is itself; a declared robot's is its description's chain
    let is_the_chain = std::ptr::addr_eq(model as *const K, chain as *const Chain);
    let q4 = qs.chunks_exact(4 * dof);
    let rest = q4.remainder();
    let n4 = out.len() / 4 * 4;
    let (grouped, tail) = out.split_at_mut(n4);
    #[cfg(target_arch = "x86_64")]
    let done = avx::poses_in_groups(chain, q4.clone(), grouped.chunks_exact_mut(4));
    #[cfg(not(target_arch = "x86_64"))]
    let done = None;
    // one scratch for the task (not one per group of four)
    let mut lanes = [F64x4::splat(0.0); LANE_DOF];
    match done {
        Some(result) => result?,
        None if is_the_chain => groups_of_four(chain, q4, grouped.chunks_exact_mut(4), &mut lanes)?,
        None => groups_of_four(model, q4, grouped.chunks_exact_mut(4), &mut lanes)?,
    }
    for (q, o) in rest.chunks_exact(dof).zip(tail) {
        *o = model.pose(q)?;
    }
    Ok(())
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
    dispatch(model.dof(), qs, out, parallelism, |q, o| poses_in(model, q, o))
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
    let dof = model.dof();
    dispatch(dof, qs, out, parallelism, |q, o| {
        let mut poses = [DualQuaternion::identity(); 64];
        for (qc, oc) in q.chunks(dof * 64).zip(o.chunks_mut(64)) {
            let n = oc.len();
            poses_in(model, qc, &mut poses[..n])?;
            for (p, x) in oc.iter_mut().zip(&poses[..n]) {
                *p = x.translation();
            }
        }
        Ok(())
    })
}

/// The pose Jacobian `d vec8(x) / d q` (8 rows `rw ... dz`, DQ Robotics' `pose_jacobian`)
/// of every configuration of `qs`, columns in order, `dof` columns per configuration in `out`
/// (flat); see [`poses_batch`].
///
/// ```
/// use cc_robot::{Parallelism, pose_jacobians_batch, presets};
/// let mut cols = vec![[0.0; 8]; 8];
/// pose_jacobians_batch(&presets::paper_robot(), &[0.0; 8], &mut cols, Parallelism::AllCores).unwrap();
/// assert_eq!(cols[4][2], 0.5); // d r_y / d phi_1 at straight, second configuration
/// ```
pub fn pose_jacobians_batch<K: Kinematics + Sync>(
    model: &K,
    qs: &[f64],
    out: &mut [[f64; 8]],
    parallelism: Parallelism,
) -> Result<(), RobotError> {
    column_batch(model, qs, out, parallelism, |q, cols| model.dual_quaternion_jacobian_into(q, cols).map(drop))
}

/// The tendon Jacobian `d l / d q` (one row per tendon, in the order of
/// [`ConfigurationSpace::tendon_rows`](crate::space::ConfigurationSpace::tendon_rows); mm
/// per coordinate unit) of every configuration of `qs`, each an `m x dof` row-major block
/// of `out` (flat); see [`poses_batch`].
///
/// ```
/// use cc_robot::{Parallelism, tendon_jacobians_batch, presets};
/// let robot = presets::paper_robot(); // 8 tendons, 4 coordinates
/// let mut out = vec![0.0; 2 * 8 * 4];
/// tendon_jacobians_batch(&robot, &[0.0; 8], &mut out, Parallelism::OneCore).unwrap();
/// assert_eq!(out[0], 10.0); // tendon l1.1 on +x: R per unit of u_1
/// ```
pub fn tendon_jacobians_batch<K: Kinematics + Sync>(
    model: &K,
    qs: &[f64],
    out: &mut [f64],
    parallelism: Parallelism,
) -> Result<(), RobotError> {
    let dof = model.dof();
    let block = model.space().tendon_rows().len() * dof;
    if block == 0 || !out.len().is_multiple_of(block) {
        return Err(RobotError::OutputSize { expected: qs.len() / dof.max(1) * block, got: out.len() });
    }
    let mut grouped: Vec<&mut [f64]> = out.chunks_mut(block).collect();
    dispatch(dof, qs, &mut grouped, parallelism, |q, o| {
        for (qi, matrix) in q.chunks_exact(dof).zip(o.iter_mut()) {
            matrix.fill(0.0);
            for (i, row) in model.space().tendon_jacobian_rows(qi)?.iter().enumerate() {
                for &(c, v) in row {
                    matrix[i * dof + c] = v;
                }
            }
        }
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
    column_batch(model, qs, out, parallelism, |q, cols| model.geometric_jacobian_into(q, cols).map(drop))
}

/// A Jacobian batch of `R` rows: `columns(q, cols)` writes the `dof` columns of one
/// configuration, `out` holds `dof` columns per configuration.
fn column_batch<K: Kinematics + Sync, const R: usize>(
    model: &K,
    qs: &[f64],
    out: &mut [[f64; R]],
    parallelism: Parallelism,
    columns: impl Fn(&[f64], &mut [[f64; R]]) -> Result<(), RobotError> + Sync,
) -> Result<(), RobotError> {
    let dof = model.dof();
    if dof == 0 || !out.len().is_multiple_of(dof) {
        return Err(RobotError::OutputSize { expected: qs.len(), got: out.len() });
    }
    // one "entry" per configuration: its dof columns
    let mut grouped: Vec<&mut [[f64; R]]> = out.chunks_mut(dof).collect();
    dispatch(dof, qs, &mut grouped, parallelism, |q, o| {
        for (qi, cols) in q.chunks_exact(dof).zip(o.iter_mut()) {
            columns(qi, cols)?;
        }
        Ok(())
    })
}
