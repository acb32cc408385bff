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
//! `sinc(phi/2)` evaluated as functions of `phi^2` ([`cos_sinc_half_sqrt`]) the pose is
//! analytic in `(u, v, L)` everywhere.

use dq_core::{DualQuaternion, Quaternion, Scalar};

/// The four non-zero numbers of an arc's dual quaternion: real part `(c, a, b, 0)`, dual part
/// `(0, 0, 0, e)`. Products with it exploit the zeros (28 multiplications instead of 48).
///
/// ```
/// use cc_robot::arc::{ArcPose, arc_pose_phi_delta};
/// let arc = ArcPose::phi_delta(0.7_f64, 0.4, 480.0);
/// assert_eq!(arc.pose(), arc_pose_phi_delta(0.7, 0.4, 480.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArcPose<S> {
    /// `cos(phi/2)`.
    pub c: S,
    /// `-sin(delta) sin(phi/2)`.
    pub a: S,
    /// `cos(delta) sin(phi/2)`.
    pub b: S,
    /// `(L/2) sinc(phi/2)`.
    pub e: S,
}

impl<S: Scalar> ArcPose<S> {
    /// In bending-vector coordinates (exact at `u = v = 0`, finite for any finite `(u, v)`).
    ///
    /// ```
    /// let arc = cc_robot::arc::ArcPose::uv(0.0_f64, 0.0, 100.0);
    /// assert_eq!((arc.c, arc.e), (1.0, 50.0));
    /// assert!(cc_robot::arc::ArcPose::uv(1e155_f64, 1e155, 100.0).pose().is_finite());
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn uv(u: S, v: S, length: S) -> Self {
        // cos(phi/2), sinc(phi/2) as functions of phi^2 / 4, finite where phi^2 overflows
        let (c, k) = S::cos_sinc_norm(u * 0.5, v * 0.5);
        let hk = k * 0.5;
        Self { c, a: -(v * hk), b: u * hk, e: length * hk }
    }

    /// In the paper's `(phi, delta)` coordinates.
    ///
    /// ```
    /// let arc = cc_robot::arc::ArcPose::phi_delta(0.0_f64, 2.0, 100.0);
    /// assert_eq!((arc.c, arc.e), (1.0, 50.0));
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn phi_delta(phi: S, delta: S, length: S) -> Self {
        let half_phi = phi * 0.5;
        let (sh, ch) = half_phi.sin_cos();
        let (sd, cd) = delta.sin_cos();
        let e = length * half_phi.sinc_given_sin_cos(sh, ch) * 0.5;
        Self { c: ch, a: -(sd * sh), b: cd * sh, e }
    }

    /// As a dual quaternion.
    ///
    /// ```
    /// let x = cc_robot::arc::ArcPose::uv(0.0_f64, 0.0, 100.0).pose();
    /// assert_eq!(x.translation(), [0.0, 0.0, 100.0]);
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn pose(&self) -> DualQuaternion<S> {
        let zero = S::zero();
        DualQuaternion::new(Quaternion::new(self.c, self.a, self.b, zero), Quaternion::new(zero, zero, zero, self.e))
    }

    /// `x * self.pose()`, using the zeros of the arc.
    ///
    /// ```
    /// use cc_robot::arc::ArcPose;
    /// let x = ArcPose::phi_delta(0.3_f64, 1.0, 200.0).pose();
    /// let arc = ArcPose::uv(0.2_f64, -0.4, 150.0);
    /// let (a, b) = (arc.after(&x), x * arc.pose());
    /// assert!(a.to_array().iter().zip(b.to_array()).all(|(p, q)| (p - q).abs() < 1e-12));
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn after(&self, x: &DualQuaternion<S>) -> DualQuaternion<S> {
        let (r, d) = (&x.real, &x.dual);
        let e = self.e;
        // r (0, 0, 0, e) = (-z e, y e, -x e, w e)
        let re = Quaternion::new(-(r.z * e), r.y * e, -(r.x * e), r.w * e);
        DualQuaternion::new(self.times(r), re + self.times(d))
    }

    /// `self.pose() * next.pose()`: the product of two arcs, using the zeros of both (14
    /// multiplications instead of 28).
    ///
    /// ```
    /// use cc_robot::arc::ArcPose;
    /// let (a, b) = (ArcPose::phi_delta(0.3_f64, 1.0, 200.0), ArcPose::uv(0.2_f64, -0.4, 150.0));
    /// let (x, y) = (a.then(&b), a.pose() * b.pose());
    /// assert!(x.to_array().iter().zip(y.to_array()).all(|(p, q)| (p - q).abs() < 1e-12));
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn then(&self, next: &ArcPose<S>) -> DualQuaternion<S> {
        let (c1, a1, b1, e1) = (self.c, self.a, self.b, self.e);
        let (c2, a2, b2, e2) = (next.c, next.a, next.b, next.e);
        DualQuaternion::new(
            Quaternion::new(c1 * c2 - a1 * a2 - b1 * b2, c1 * a2 + a1 * c2, c1 * b2 + b1 * c2, a1 * b2 - b1 * a2),
            Quaternion::new(S::zero(), b1 * e2 - b2 * e1, a2 * e1 - a1 * e2, c1 * e2 + c2 * e1),
        )
    }

    /// The tip's position in the base frame, `2 vec(q_d r*) = 2 e (b, -a, c)`.
    ///
    /// ```
    /// use cc_robot::arc::ArcPose;
    /// let arc = ArcPose::phi_delta(0.7_f64, 0.4, 480.0);
    /// let (p, q) = (arc.translation(), arc.pose().translation());
    /// assert!(p.iter().zip(q).all(|(u, v)| (u - v).abs() < 1e-12));
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn translation(&self) -> [S; 3] {
        let twice_e = self.e + self.e;
        [twice_e * self.b, -(twice_e * self.a), twice_e * self.c]
    }

    /// The rotation as a row-major 3 x 3 matrix (the quaternion `(c, a, b, 0)`'s).
    ///
    /// ```
    /// use cc_robot::arc::ArcPose;
    /// let arc = ArcPose::uv(0.3_f64, -0.5, 200.0);
    /// assert_eq!(arc.rotation_matrix(), arc.pose().real.to_rotation_matrix());
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn rotation_matrix(&self) -> [[S; 3]; 3] {
        let (w, x, y) = (self.c, self.a, self.b);
        let two = S::from_f64(2.0);
        let one = S::one();
        [
            [one - two * (y * y), two * (x * y), two * (w * y)],
            [two * (x * y), one - two * (x * x), -(two * (w * x))],
            [-(two * (w * y)), two * (w * x), one - two * (x * x + y * y)],
        ]
    }

    /// `q (c, a, b, 0)`.
    #[inline(always)]
    fn times(&self, q: &Quaternion<S>) -> Quaternion<S> {
        let (c, a, b) = (self.c, self.a, self.b);
        Quaternion::new(
            q.w * c - q.x * a - q.y * b,
            q.w * a + q.x * c - q.z * b,
            q.w * b + q.y * c + q.z * a,
            q.x * b - q.y * a + q.z * c,
        )
    }
}

/// The arc pose in bending-vector coordinates: exact, and exactly differentiable, at `u = v = 0`.
///
/// ```
/// use cc_robot::arc::arc_pose_uv;
/// let x = arc_pose_uv(0.0_f64, 0.0, 480.0);
/// assert_eq!(x.translation(), [0.0, 0.0, 480.0]);
/// ```
#[inline(always)]
#[must_use]
pub fn arc_pose_uv<S: Scalar>(u: S, v: S, length: S) -> DualQuaternion<S> {
    ArcPose::uv(u, v, length).pose()
}

/// The arc pose in the paper's `(phi, delta)` coordinates (Eq. 10 with `rho sin(phi/2)`
/// written as `(L/2) sinc(phi/2)`, finite at `phi = 0`).
///
/// ```
/// use cc_robot::arc::arc_pose_phi_delta;
/// let p = arc_pose_phi_delta(0.7_f64, 0.4, 480.0).translation();
/// assert!((p[0] - 148.52207227).abs() < 1e-7);
/// ```
#[inline(always)]
#[must_use]
pub fn arc_pose_phi_delta<S: Scalar>(phi: S, delta: S, length: S) -> DualQuaternion<S> {
    ArcPose::phi_delta(phi, delta, length).pose()
}

/// A rotation by `tau` about the local z axis (the section's twist, applied at its tip).
///
/// ```
/// let x = cc_robot::arc::twist_pose(0.0_f64);
/// assert_eq!(x, dq_core::DualQuaternion::identity());
/// ```
#[inline(always)]
#[must_use]
pub fn twist_pose<S: Scalar>(tau: S) -> DualQuaternion<S> {
    let (s, c) = (tau * 0.5).sin_cos();
    DualQuaternion::from_rotation(Quaternion::new(c, S::zero(), S::zero(), s))
}

/// `(cos(sqrt(s) / 2), sinc(sqrt(s) / 2))`: the real part of a section's rotation and its
/// axis-and-translation factor as analytic functions of `s = u^2 + v^2 = phi^2`, exact in
/// value and derivative at `s = 0`.
///
/// ```
/// use dq_core::{Dual, Scalar};
/// let (c, k) = cc_robot::arc::cos_sinc_half_sqrt(Dual::variable(0.0_f64));
/// assert_eq!((c.re, c.eps[0], k.re), (1.0, -0.125, 1.0)); // d cos(sqrt(s)/2)/ds = -1/8 at 0
/// ```
#[inline(always)]
#[must_use]
pub fn cos_sinc_half_sqrt<S: Scalar>(s: S) -> (S, S) {
    (s * 0.25).cos_sinc_sqrt()
}
