//! Jacobians by forward-mode AD through the model's own `pose`: no second derivation.

use dq_core::{DualQuaternion, DualVec, Quaternion, Scalar};
use nalgebra::SMatrix;

use crate::error::RobotError;
use crate::kinematics::Kinematics;

/// Tangents per AD pass for runtime-sized robots.
const CHUNK: usize = 4;
/// Robots with up to this many coordinates are differentiated without heap allocation.
const STACK_DOF: usize = 32;

/// The AD scalar of a pass over base scalar `T` (`f64`, or a dual for second derivatives).
pub(crate) type D<T = f64> = DualVec<T, CHUNK>;

/// Runs `pass(start, tangents)` for each block of `CHUNK` coordinates, with those seeded,
/// in a stack buffer sized to the robot (heap only beyond `STACK_DOF` coordinates).
pub(crate) fn chunked<K: Kinematics, T: Scalar, O>(
    model: &K,
    q: &[T],
    eval: impl Fn(&K, &[D<T>]) -> Result<O, RobotError>,
    pass: impl FnMut(usize, &O),
) -> Result<(), RobotError> {
    let zero = D::constant(T::zero());
    match q.len() {
        0..=4 => chunked_in(&mut [zero; 4], model, q, eval, pass),
        5..=8 => chunked_in(&mut [zero; 8], model, q, eval, pass),
        9..=16 => chunked_in(&mut [zero; 16], model, q, eval, pass),
        17..=STACK_DOF => chunked_in(&mut [zero; STACK_DOF], model, q, eval, pass),
        n => chunked_in(&mut vec![zero; n], model, q, eval, pass),
    }
}

#[inline]
fn chunked_in<K: Kinematics, T: Scalar, O>(
    buffer: &mut [D<T>],
    model: &K,
    q: &[T],
    eval: impl Fn(&K, &[D<T>]) -> Result<O, RobotError>,
    mut pass: impl FnMut(usize, &O),
) -> Result<(), RobotError> {
    let n = q.len();
    let buf = &mut buffer[..n];
    let mut start = 0;
    loop {
        for (i, (d, &x)) in buf.iter_mut().zip(q).enumerate() {
            *d = if (start..start + CHUNK).contains(&i) { D::seeded(x, i - start) } else { D::constant(x) };
        }
        let out = eval(model, buf)?;
        pass(start, &out);
        start += CHUNK;
        if start >= n {
            return Ok(());
        }
    }
}

/// The value and the columns `d y / d q_j` of any `R`-vector function `eval` of the
/// configuration (a pose's components, a backbone point), by forward AD over base scalar
/// `T`; no heap for up to 32 coordinates.
pub(crate) fn vector_columns<K: Kinematics, T: Scalar, const R: usize>(
    model: &K,
    q: &[T],
    columns: &mut [[T; R]],
    eval: impl Fn(&K, &[D<T>]) -> Result<[D<T>; R], RobotError>,
) -> Result<[T; R], RobotError> {
    check_columns(columns.len(), q.len())?;
    let mut value = [T::zero(); R];
    chunked(model, q, eval, |start, y| {
        value = y.map(|c| c.re);
        for k in 0..CHUNK.min(q.len() - start) {
            columns[start + k] = y.map(|c| c.eps[k]);
        }
    })?;
    Ok(value)
}

/// The value and the Jacobian (rows of the output, columns of `q`) of a function whose
/// output length is known only at run time (the tendons).
pub(crate) fn dynamic_rows<K: Kinematics, T: Scalar>(
    model: &K,
    q: &[T],
    eval: impl Fn(&K, &[D<T>]) -> Result<Vec<D<T>>, RobotError>,
) -> Result<(Vec<T>, Vec<Vec<T>>), RobotError> {
    let (mut value, mut rows) = (Vec::new(), Vec::new());
    chunked(model, q, eval, |start, y| {
        if start == 0 {
            value = y.iter().map(|c| c.re).collect();
            rows = vec![vec![T::zero(); q.len()]; y.len()];
        }
        let width = CHUNK.min(q.len() - start);
        for (row, c) in rows.iter_mut().zip(y) {
            row[start..start + width].copy_from_slice(&c.eps[..width]);
        }
    })?;
    Ok((value, rows))
}

/// `2 qdot r*`'s vector part: the angular velocity in the base frame of the tangent `k`.
#[inline]
pub(crate) fn angular<T: Scalar, const N: usize>(r: &Quaternion<DualVec<T, N>>, r0: Quaternion<T>, k: usize) -> [T; 3] {
    let dr = Quaternion::new(r.w.eps[k], r.x.eps[k], r.y.eps[k], r.z.eps[k]);
    let w = dr * r0.conj();
    let two = T::from_f64(2.0);
    [two * w.x, two * w.y, two * w.z]
}

fn value<const N: usize>(x: &DualQuaternion<DualVec<f64, N>>) -> DualQuaternion<f64> {
    DualQuaternion::from_array(x.to_array().map(|c| c.re))
}

/// Evaluates the pose chunk by chunk and fills column `j` with `column(x, pose, k)` for the
/// tangent `k` of coordinate `j`; returns the pose.
fn pose_columns<K: Kinematics, const R: usize>(
    model: &K,
    q: &[f64],
    columns: &mut [[f64; R]],
    column: impl Fn(&DualQuaternion<D>, &DualQuaternion<f64>, usize) -> [f64; R],
) -> Result<DualQuaternion<f64>, RobotError> {
    check_columns(columns.len(), q.len())?;
    let mut pose = DualQuaternion::identity();
    chunked(
        model,
        q,
        |m, d| m.pose(d),
        |start, x| {
            pose = value(x);
            for k in 0..CHUNK.min(q.len() - start) {
                columns[start + k] = column(x, &pose, k);
            }
        },
    )?;
    Ok(pose)
}

pub(crate) fn geometric_into<K: Kinematics>(
    model: &K,
    q: &[f64],
    columns: &mut [[f64; 6]],
) -> Result<DualQuaternion<f64>, RobotError> {
    pose_columns(model, q, columns, |x, pose, k| {
        let p = x.translation();
        let w = angular(&x.real, pose.real, k);
        [p[0].eps[k], p[1].eps[k], p[2].eps[k], w[0], w[1], w[2]]
    })
}

pub(crate) fn position_into<K: Kinematics>(
    model: &K,
    q: &[f64],
    columns: &mut [[f64; 3]],
) -> Result<[f64; 3], RobotError> {
    vector_columns(model, q, columns, |m, d| m.position(d))
}

pub(crate) fn dual_quaternion_into<K: Kinematics>(
    model: &K,
    q: &[f64],
    columns: &mut [[f64; 8]],
) -> Result<DualQuaternion<f64>, RobotError> {
    pose_columns(model, q, columns, |x, _, k| x.to_array().map(|c| c.eps[k]))
}

pub(crate) fn geometric_fixed<K: Kinematics, const N: usize>(
    model: &K,
    q: &[f64; N],
) -> Result<(DualQuaternion<f64>, SMatrix<f64, 6, N>), RobotError> {
    let x = model.pose(&dq_core::variables(*q))?;
    let pose = value(&x);
    let p = x.translation();
    let mut j = SMatrix::<f64, 6, N>::zeros();
    for k in 0..N {
        let w = angular(&x.real, pose.real, k);
        for (row, v) in [p[0].eps[k], p[1].eps[k], p[2].eps[k], w[0], w[1], w[2]].into_iter().enumerate() {
            j[(row, k)] = v;
        }
    }
    Ok((pose, j))
}

pub(crate) fn check_columns(columns: usize, dof: usize) -> Result<(), RobotError> {
    if columns == dof { Ok(()) } else { Err(RobotError::OutputSize { expected: dof, got: columns }) }
}
