//! The limits of a configuration: boxes, bending discs, bending-plane ranges and tendon
//! travel; checks, the first violation, and the canonical form of a configuration.

use crate::error::{LimitViolation, RobotError};
use crate::model::{CoordinateKind, CoordinateRole, Coordinates, Section};

use super::ConfigurationSpace;

/// Tolerance of the limit checks (rad or mm).
pub const LIMIT_TOLERANCE: f64 = 1e-12;

impl ConfigurationSpace {
    /// The first limit that `q` (of this space's length) breaks, without allocating.
    fn find_violation(&self, q: &[f64]) -> Option<Broken> {
        let tol = LIMIT_TOLERANCE;
        // the delta box is the range of the bending plane: checked below, modulo 2 pi and
        // only where the section is bent
        let outside = |(v, ([lo, hi], kind)): (&f64, (&[f64; 2], &CoordinateKind))| {
            kind.role != CoordinateRole::Delta && !(*v >= lo - tol && *v <= hi + tol)
        };
        if let Some(i) = q.iter().zip(self.limits.iter().zip(&self.kinds)).position(outside) {
            return Some(Broken::Box(i));
        }
        if let Some(i) = q.iter().position(|v| !v.is_finite()) {
            return Some(Broken::Box(i)); // a NaN or infinite delta too, which the box skips
        }
        for (k, (at, s)) in self.sections.iter().enumerate() {
            // in (phi, delta), with every bending plane allowed, the bend is phi itself: no
            // sine or cosine (samplers call this once per draw)
            if s.coordinates == Coordinates::PhiDelta && s.bends_in_every_plane() {
                let phi = q[*at].abs();
                if phi > s.max_bending + tol {
                    return Some(Broken::Bending { section: k, phi });
                }
                continue;
            }
            let (u, v, _) = self.bending(q, k);
            // squares first (no hypot on the common path), with a margin below rounding so
            // that hypot decides every close case
            let bound = s.max_bending + tol;
            if u * u + v * v > bound * bound * (1.0 - 1e-14) {
                let phi = u.hypot(v);
                if phi > bound {
                    return Some(Broken::Bending { section: k, phi });
                }
            }
            if s.plane_excess(u, v) > tol {
                return Some(Broken::Plane { section: k, delta: v.atan2(u) });
            }
        }
        if !self.has_travel_limits() {
            return None;
        }
        let mut broken = None;
        self.for_each_tendon_shortening(q, |r, row, dl| {
            if broken.is_none() && row.max_travel.is_some_and(|m| dl.abs() > m + tol || dl.is_nan()) {
                broken = Some(Broken::Tendon { row: r, shortening: dl });
            }
        });
        broken
    }

    /// `true` when some limit of `q` (of this space's length) is active: an arc length's or
    /// a twist's box bound, a section's largest bend, the edge
    /// of its bending-plane range (where it bends), or a tendon's travel within `margin`
    /// (rad or mm) of binding, or beyond it.
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// let space = presets::paper_robot().space().clone();
    /// let phi_max = space.sections()[0].1.max_bending;
    /// assert!(space.on_limit(&[phi_max, 0.0, 0.2, 0.0], 1e-9));
    /// assert!(!space.on_limit(&[0.5, 0.0, 0.2, 0.0], 1e-9));
    /// ```
    #[must_use]
    pub fn on_limit(&self, q: &[f64], margin: f64) -> bool {
        let boxed = q.iter().zip(self.limits.iter().zip(&self.kinds)).any(|(v, ([lo, hi], kind))| {
            matches!(
                kind.role,
                CoordinateRole::Length | CoordinateRole::Twist | CoordinateRole::Angle | CoordinateRole::Displacement
            ) && (*v <= lo + margin || *v >= hi - margin)
        });
        let bent = self.sections.iter().enumerate().any(|(k, (_, s))| {
            let (u, v, _) = self.bending(q, k);
            let phi = u.hypot(v);
            phi >= s.max_bending - margin
                || (!s.bends_in_every_plane() && phi > margin && s.plane_excess(u, v) >= -margin)
        });
        let mut pulled = false;
        if self.has_travel_limits() {
            self.for_each_tendon_shortening(q, |_, row, dl: f64| {
                pulled |= row.max_travel.is_some_and(|m| dl.abs() >= m - margin);
            });
        }
        boxed || bent || pulled
    }

    /// Whether some tendon has a travel limit: the tendon pass of the limit checks (a sine
    /// and a cosine per section for the shortenings) is skipped otherwise.
    fn has_travel_limits(&self) -> bool {
        self.tendon_rows.iter().any(|r| r.max_travel.is_some())
    }

    /// `true` when `q` (of this space's length) satisfies every limit of
    /// [`violation`](Self::violation); no allocation, for solvers' inner loops.
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// assert!(presets::paper_robot().space().within_limits(&[0.1, 0.0, 0.2, 0.0]));
    /// ```
    #[must_use]
    pub fn within_limits(&self, q: &[f64]) -> bool {
        self.find_violation(q).is_none()
    }

    /// The first limit that `q` breaks, if any (no allocation unless it breaks one): box
    /// limits, the bending discs `phi <= max_bending`, the bending-plane ranges (`delta`,
    /// modulo `2 pi`, for bent sections only: see
    /// [`SectionSpec::plane_excess`](cc_description::SectionSpec::plane_excess)), and tendon
    /// travel (`max_travel`), to [`LIMIT_TOLERANCE`].
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// let space = presets::paper_robot().space().clone();
    /// assert!(space.violation(&[0.1, 0.0, 0.2, 0.0]).is_none());
    /// assert_eq!(space.violation(&[2.0, 0.0, 0.2, 0.0]).unwrap().quantity, "phi1");
    /// ```
    #[must_use]
    pub fn violation(&self, q: &[f64]) -> Option<LimitViolation> {
        Some(match self.find_violation(q)? {
            Broken::Box(i) => {
                let [min, max] = self.limits[i];
                LimitViolation {
                    quantity: self.labels[i].clone(),
                    value: q[i],
                    min,
                    max,
                    unit: self.kinds[i].role.unit(),
                }
            }
            Broken::Bending { section, phi } => LimitViolation {
                quantity: format!("bending angle of section {}", section + 1),
                value: phi,
                min: 0.0,
                max: self.sections[section].1.max_bending,
                unit: "rad",
            },
            Broken::Plane { section, delta } => {
                let [min, max] = self.sections[section].1.delta;
                LimitViolation {
                    quantity: format!("bending plane delta of section {}", section + 1),
                    value: delta,
                    min,
                    max,
                    unit: "rad",
                }
            }
            Broken::Tendon { row, shortening } => {
                let r = &self.tendon_rows[row];
                let m = r.max_travel.unwrap_or(f64::INFINITY);
                LimitViolation {
                    quantity: format!("tendon {} of section {}", r.tendon + 1, r.section + 1),
                    value: shortening,
                    min: -m,
                    max: m,
                    unit: "mm",
                }
            }
        })
    }

    /// Checks `q`: its length, finiteness and every limit (see [`violation`](Self::violation)).
    ///
    /// ```
    /// use cc_robot::{Kinematics, RobotError, presets};
    /// let e = presets::paper_robot().space().check(&[0.1, 0.0, 2.0, 0.0]).unwrap_err();
    /// assert!(matches!(e, RobotError::OutsideLimits(v) if v.quantity == "phi2"));
    /// ```
    pub fn check(&self, q: &[f64]) -> Result<(), RobotError> {
        self.check_configuration(q)?;
        self.violation(q).map_or(Ok(()), |v| Err(RobotError::OutsideLimits(v)))
    }

    /// Brings `phi-delta` coordinates to their canonical range: `phi >= 0` (a negative
    /// `phi` is the same arc as `(-phi, delta + pi)`) and `delta` in `(-pi, pi]`, or, for a
    /// section with a narrower `delta` range, its representation inside that range where it
    /// has one (modulo `2 pi`); a bend within [`LIMIT_TOLERANCE`] of the range (a tiny `phi`)
    /// has its `delta` moved onto the nearer end of the range. A straight section's `delta` is 0, or the value of the range
    /// nearest 0 when the range excludes 0. A `q` of the wrong length is left as it is.
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// let mut q = [-0.5, 0.0, 0.2, 4.0];
    /// presets::paper_robot().space().canonicalize(&mut q);
    /// assert!((q[0] - 0.5).abs() < 1e-15 && (q[1] - std::f64::consts::PI).abs() < 1e-15);
    /// assert!((q[3] - (4.0 - std::f64::consts::TAU)).abs() < 1e-15);
    /// ```
    pub fn canonicalize(&self, q: &mut [f64]) {
        if q.len() != self.dof() {
            return;
        }
        for (at, s) in &self.sections {
            if s.coordinates == Coordinates::PhiDelta {
                if q[*at] < 0.0 {
                    q[*at] = -q[*at];
                    q[at + 1] += std::f64::consts::PI;
                }
                let wrapped = wrap_angle(q[at + 1]);
                q[at + 1] = if s.bends_in_every_plane() { wrapped } else { plane_in_range(s, q[*at], wrapped) };
                if q[*at] == 0.0 {
                    q[at + 1] = 0.0_f64.clamp(s.delta[0], s.delta[1]);
                }
            }
        }
    }
}

/// Which limit a configuration breaks (found without allocating).
enum Broken {
    /// The box limit of coordinate `i`.
    Box(usize),
    /// The bending disc of a section.
    Bending { section: usize, phi: f64 },
    /// The bending-plane range of a bent section.
    Plane { section: usize, delta: f64 },
    /// The travel limit of a tendon row.
    Tendon { row: usize, shortening: f64 },
}

/// `delta` inside the range of `s` (modulo `2 pi`); moved onto the nearer end of the range
/// when the bend `phi` is within the limit tolerance of it; else unchanged.
fn plane_in_range(s: &Section, phi: f64, delta: f64) -> f64 {
    if let Some(d) = s.delta_in_range(delta) {
        return d;
    }
    let (sn, cs) = delta.sin_cos();
    if s.plane_excess(phi * cs, phi * sn) > LIMIT_TOLERANCE {
        return delta;
    }
    let gap = |bound: f64| wrap_angle(delta - bound).abs();
    if gap(s.delta[0]) <= gap(s.delta[1]) { s.delta[0] } else { s.delta[1] }
}

/// Wraps an angle into `(-pi, pi]`.
///
/// ```
/// use std::f64::consts::PI;
/// assert_eq!(cc_robot::wrap_angle(-PI), PI);
/// assert!((cc_robot::wrap_angle(-3.0 - 3.0) - (2.0 * PI - 6.0)).abs() < 1e-15);
/// ```
#[must_use]
pub fn wrap_angle(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let w = a - TAU * ((a + PI) / TAU).floor();
    if w <= -PI { w + TAU } else { w }
}
