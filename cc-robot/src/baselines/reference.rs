//! An independent reference model for validation: each section as a 4x4 homogeneous matrix
//! `Rz(delta) [Ry(phi), p] Rz(-delta) Rz(tau)` built with nalgebra rotations, with
//! `p = (L/phi)(1 - cos phi)(cos delta, sin delta, 0) + (0, 0, (L/phi) sin phi)` written as
//! `1 - cos phi = 2 sin^2(phi/2)` (so tiny angles keep full accuracy) and its limit at
//! `phi = 0`; each joint as its rotation, translation or DH product
//! ([`joint_matrix`]). It shares no code with the dual-quaternion model; tests and the Fig. 5
//! reproduction compare against it.
//!
//! ```
//! use cc_robot::reference::section_matrix;
//! let m = section_matrix(0.7, 0.4, 480.0, 0.0);
//! assert!((m[(0, 3)] - 148.52207227).abs() < 1e-7);
//! ```

use cc_description::{JointMotion, JointPlacement, JointSpec};
pub use nalgebra::Matrix4;
use nalgebra::{Rotation3, Unit, Vector3};

use crate::chain::{Chain, Link};
use crate::error::RobotError;
use crate::kinematics::Kinematics;

/// The section transform as a homogeneous matrix (mm, rad).
///
/// ```
/// let m = cc_robot::reference::section_matrix(0.0, 1.0, 100.0, 0.0);
/// assert_eq!(m[(2, 3)], 100.0);
/// ```
#[must_use]
pub fn section_matrix(phi: f64, delta: f64, length: f64, twist: f64) -> Matrix4<f64> {
    let rz = |a: f64| Rotation3::from_axis_angle(&Vector3::z_axis(), a);
    let ry = Rotation3::from_axis_angle(&Vector3::y_axis(), phi);
    let (radial, axial) = if phi == 0.0 {
        (0.0, length)
    } else {
        let h = (phi / 2.0).sin();
        (length / phi * 2.0 * h * h, length / phi * phi.sin())
    };
    let p = Vector3::new(radial * delta.cos(), radial * delta.sin(), axial);
    let r = rz(delta) * ry * rz(-delta) * rz(twist);
    let mut m = Matrix4::identity();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(r.matrix());
    m.fixed_view_mut::<3, 1>(0, 3).copy_from(&p);
    m
}

/// A joint's transform at coordinate `q` (rad or mm) as a homogeneous matrix, from its
/// description: a rotation about (or translation along) its axis by nalgebra, or its DH row
/// as the product of four elementary motions, standard `Rz(theta) Tz(d) Tx(a) Rx(alpha)` or
/// modified `Rx(alpha) Tx(a) Rz(theta) Tz(d)`, the coordinate added to `theta` or `d`.
///
/// ```
/// use cc_description::{DhRow, JointMotion, JointPlacement, JointSpec};
/// let row = DhRow { theta: 0.0, d: 310.0, a: 0.0, alpha: std::f64::consts::FRAC_PI_2 };
/// let spec = JointSpec::new("a1", JointMotion::Revolute, [-3.0, 3.0]).with_placement(JointPlacement::Dh(row));
/// let m = cc_robot::reference::joint_matrix(&spec, 0.0);
/// assert_eq!(m[(2, 3)], 310.0);
/// ```
#[must_use]
pub fn joint_matrix(spec: &JointSpec, q: f64) -> Matrix4<f64> {
    let rotation =
        |axis: Vector3<f64>, angle: f64| Rotation3::from_axis_angle(&Unit::new_normalize(axis), angle).to_homogeneous();
    let translation = |v: Vector3<f64>| Matrix4::new_translation(&v);
    let (x, z) = (Vector3::x(), Vector3::z());
    let revolute = spec.motion == JointMotion::Revolute;
    match spec.placement {
        JointPlacement::Axis(a) => {
            let a = Vector3::from(a);
            if revolute { rotation(a, q) } else { translation(a * q) }
        }
        JointPlacement::Origin { origin, axis } => {
            // the origin's translation, then its rotation (a unit quaternion [w, x, y, z])
            let [w, i, j, k] = origin.rotation;
            let turn = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, i, j, k));
            let fixed = translation(Vector3::from(origin.translation)) * turn.to_homogeneous();
            let a = Vector3::from(axis);
            fixed * if revolute { rotation(a, q) } else { translation(a * q) }
        }
        JointPlacement::Dh(row) | JointPlacement::ModifiedDh(row) => {
            let (theta, d) = if revolute { (row.theta + q, row.d) } else { (row.theta, row.d + q) };
            let (rz, tz, tx, rx) =
                (rotation(z, theta), translation(z * d), translation(x * row.a), rotation(x, row.alpha));
            if matches!(spec.placement, JointPlacement::Dh(_)) { rz * tz * tx * rx } else { rx * tx * rz * tz }
        }
    }
}

/// The tip of `chain` at `q` (any coordinates), as a homogeneous matrix.
///
/// ```
/// use cc_robot::{presets, reference};
/// let m = reference::tip_matrix(&presets::paper_robot(), &[0.0; 4]).unwrap();
/// assert_eq!(m[(2, 3)], 960.0);
/// ```
pub fn tip_matrix(chain: &Chain, q: &[f64]) -> Result<Matrix4<f64>, RobotError> {
    if q.len() != chain.dof() {
        return Err(RobotError::WrongDof { expected: chain.dof(), got: q.len() });
    }
    let mut m = chain.base().to_matrix4();
    let mut at = 0;
    for link in chain.links() {
        match link {
            Link::Section(s) => {
                let qs = &q[at..at + s.dof()];
                let (u, v, length) = s.bending_vector(qs)?;
                m *= section_matrix(u.hypot(v), v.atan2(u), length, s.twist_of(qs));
                at += s.dof();
            }
            Link::Offset(o) => m *= o.to_matrix4(),
            Link::Joint(j) => {
                m *= joint_matrix(j.spec(), q[at]);
                at += 1;
            }
        }
    }
    Ok(m * chain.tool().to_matrix4())
}
