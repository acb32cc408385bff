//! The two coordinate systems of a bending section, and the meaning of each coordinate.

pub use cc_description::{CoordinateRole, Coordinates};

/// `(phi, delta) -> (u, v) = phi (cos delta, sin delta)`.
///
/// ```
/// let (u, v) = cc_robot::phi_delta_to_uv(2.0, std::f64::consts::FRAC_PI_2);
/// assert!(u.abs() < 1e-15 && (v - 2.0).abs() < 1e-15);
/// ```
#[must_use]
pub fn phi_delta_to_uv(phi: f64, delta: f64) -> (f64, f64) {
    let (s, c) = delta.sin_cos();
    (phi * c, phi * s)
}

/// `(u, v) -> (phi, delta)` with `phi >= 0` and `delta` in `(-pi, pi]` (0 when straight).
///
/// ```
/// let (phi, delta) = cc_robot::uv_to_phi_delta(0.0, -1.0);
/// assert_eq!(phi, 1.0);
/// assert!((delta + std::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// ```
#[must_use]
pub fn uv_to_phi_delta(u: f64, v: f64) -> (f64, f64) {
    (u.hypot(v), v.atan2(u))
}

/// What one entry of a configuration vector means: a role in a section.
///
/// ```
/// use cc_robot::{CoordinateKind, CoordinateRole, Kinematics, presets};
/// let kinds = presets::paper_robot().space().kinds().to_vec();
/// assert_eq!(kinds[3], CoordinateKind { section: 1, role: CoordinateRole::Delta });
/// assert_eq!(kinds[3].label(), "delta2");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct CoordinateKind {
    /// The section (0-based, among sections, base first).
    pub section: usize,
    /// What the coordinate is.
    pub role: CoordinateRole,
}

impl CoordinateKind {
    /// A short label: `phi1`, `delta2`, `u1`, `v1`, `L3`, `tau1` (sections numbered from 1).
    ///
    /// ```
    /// use cc_robot::{CoordinateKind, CoordinateRole};
    /// assert_eq!(CoordinateKind { section: 2, role: CoordinateRole::Length }.label(), "L3");
    /// ```
    #[must_use]
    pub fn label(self) -> String {
        format!("{}{}", self.role.symbol(), self.section + 1)
    }
}
