//! The constant-curvature arc as a unit dual quaternion (the paper's Eq. 10, corrected).
//!
//! Base frame to tip frame: `Rz(delta) [Ry(phi), p] Rz(-delta)` with
//! `p = (L/phi)(1 - cos phi)(cos delta, sin delta, 0) + (0, 0, (L/phi) sin phi)`, i.e.
//!
//! ```text
//! r   = (cos(phi/2), -sin(delta) sin(phi/2), cos(delta) sin(phi/2), 0)
//! q_d = (0, 0, 0, (L/2) sinc(phi/2))              x = r + eps q_d
//! ```
//!
//! In the bending vector `(u, v)`, `phi^2 = u^2 + v^2` and
//! `r = (cos(phi/2), -(v/2) sinc(phi/2), (u/2) sinc(phi/2), 0)`: with `cos(phi/2)` and
//! `sinc(phi/2)` evaluated as functions of `phi^2` ([`Scalar::cos_half_sqrt`],
//! [`Scalar::sinc_half_sqrt`]) the pose is analytic in `(u, v, L)` everywhere.

use dq_core::{DualQuaternion, Quaternion, Scalar};

/// The arc pose in bending-vector coordinates: exact, and exactly differentiable, at `u = v = 0`.
///
/// ```
/// use cc_robot::arc::arc_pose_uv;
/// let x = arc_pose_uv(0.0_f64, 0.0, 480.0);
/// assert_eq!(x.translation(), [0.0, 0.0, 480.0]);
/// ```
#[inline]
#[must_use]
pub fn arc_pose_uv<S: Scalar>(u: S, v: S, length: S) -> DualQuaternion<S> {
    let s = u * u + v * v;
    let (c, k) = s.cos_sinc_half_sqrt();
    let half = S::from_f64(0.5);
    let zero = S::zero();
    DualQuaternion::new(
        Quaternion::new(c, -(v * k * half), u * k * half, zero),
        Quaternion::new(zero, zero, zero, length * k * half),
    )
}

/// The arc pose in the paper's `(phi, delta)` coordinates (Eq. 10 with `rho sin(phi/2)`
/// written as `(L/2) sinc(phi/2)`, finite at `phi = 0`).
///
/// ```
/// use cc_robot::arc::arc_pose_phi_delta;
/// let p = arc_pose_phi_delta(0.7_f64, 0.4, 480.0).translation();
/// assert!((p[0] - 148.52207227).abs() < 1e-7);
/// ```
#[inline]
#[must_use]
pub fn arc_pose_phi_delta<S: Scalar>(phi: S, delta: S, length: S) -> DualQuaternion<S> {
    let half_phi = phi * S::from_f64(0.5);
    let (sh, ch) = half_phi.sin_cos();
    let (sd, cd) = delta.sin_cos();
    let zero = S::zero();
    DualQuaternion::new(
        Quaternion::new(ch, -(sd * sh), cd * sh, zero),
        Quaternion::new(zero, zero, zero, length * S::from_f64(0.5) * dq_core::special::sinc_with_sin(half_phi, sh)),
    )
}

/// A rotation by `tau` about the local z axis (the section's twist, applied at its tip).
///
/// ```
/// let x = cc_robot::arc::twist_pose(0.0_f64);
/// assert_eq!(x, dq_core::DualQuaternion::identity());
/// ```
#[inline]
#[must_use]
pub fn twist_pose<S: Scalar>(tau: S) -> DualQuaternion<S> {
    let (s, c) = (tau * S::from_f64(0.5)).sin_cos();
    DualQuaternion::from_rotation(Quaternion::new(c, S::zero(), S::zero(), s))
}
