//! What every model has besides its pose: the coordinates, their meaning and limits, and
//! the tendons. Built once from a robot description; models hand it out by reference.

use cc_description::{LinkSpec, RobotSpec};
use dq_core::Scalar;

use crate::{CoordinateKind, CoordinateRole, Coordinates, LimitViolation, RobotError, Section, TendonRow};

/// Tolerance of the limit checks (rad or mm).
pub const LIMIT_TOLERANCE: f64 = 1e-12;

/// The configuration space of a robot: its sections with the index of their first
/// coordinate, the meaning, label and box limits of every coordinate, and every tendon as
/// an affine function of the bending (see [`TendonRow`]).
///
/// Every [`Kinematics`](crate::Kinematics) model returns one from
/// [`space`](crate::Kinematics::space); solvers read limits and tendons from it and
/// evaluate the model only through its own `pose`.
///
/// ```
/// use cc_robot::{Kinematics, presets};
/// let space = presets::paper_robot().space().clone();
/// assert_eq!(space.labels(), ["phi1", "delta1", "phi2", "delta2"]);
/// assert!(space.check(&[0.1, 0.0, 0.2, 0.0]).is_ok());
/// assert!(space.check(&[2.0, 0.0, 0.2, 0.0]).unwrap_err().to_string().contains("phi1"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ConfigurationSpace {
    sections: Vec<(usize, Section)>,
    kinds: Vec<CoordinateKind>,
    labels: Vec<String>,
    limits: Vec<[f64; 2]>,
    tendon_rows: Vec<TendonRow>,
    /// The turn about the backbone of the offsets before each section (rad).
    turns: Vec<f64>,
    /// `[sin, cos]` of each turn, computed once.
    turn_sin_cos: Vec<[f64; 2]>,
}

impl ConfigurationSpace {
    /// The space of a validated description.
    pub(crate) fn new(spec: &RobotSpec) -> Self {
        let mut sections = Vec::new();
        let mut start = 0;
        // the turn about the backbone accumulated by offsets before each section
        let mut turn = 0.0;
        let mut turns = Vec::new();
        for link in &spec.links {
            match link {
                LinkSpec::Section(s) => {
                    let section = Section::from_valid(s.clone());
                    let dof = section.dof();
                    sections.push((start, section));
                    turns.push(turn);
                    start += dof;
                }
                LinkSpec::Offset(p) => turn += p.turn_about_backbone().unwrap_or(0.0),
            }
        }
        let tendon_rows = crate::tendon_map::rows(&sections, &turns);
        Self::from_parts(sections, tendon_rows, turns)
    }

    /// The space of these sections and tendons: the meaning, label and limits of every
    /// coordinate follow from the sections.
    fn from_parts(sections: Vec<(usize, Section)>, tendon_rows: Vec<TendonRow>, turns: Vec<f64>) -> Self {
        let kinds: Vec<CoordinateKind> =
            sections.iter().enumerate().flat_map(|(i, (_, s))| s.coordinate_kinds(i)).collect();
        let labels = kinds.iter().map(|k| k.label()).collect();
        let limits = sections.iter().flat_map(|(_, s)| s.limits()).collect();
        let turn_sin_cos = turns.iter().map(|t| <[f64; 2]>::from(t.sin_cos())).collect();
        Self { sections, kinds, labels, limits, tendon_rows, turns, turn_sin_cos }
    }

    /// Number of coordinates.
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// assert_eq!(presets::paper_robot().space().dof(), 4);
    /// ```
    #[must_use]
    pub fn dof(&self) -> usize {
        self.kinds.len()
    }

    /// The turn about the backbone (rad) of the offsets before each section.
    pub(crate) fn turns(&self) -> &[f64] {
        &self.turns
    }

    /// `[sin, cos]` of each of [`turns`](Self::turns).
    pub(crate) fn turn_sin_cos(&self) -> &[[f64; 2]] {
        &self.turn_sin_cos
    }

    /// Every section with the index of its first coordinate, base first.
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// let starts: Vec<usize> = presets::paper_robot().space().sections().iter().map(|(i, _)| *i).collect();
    /// assert_eq!(starts, [0, 2]);
    /// ```
    #[must_use]
    pub fn sections(&self) -> &[(usize, Section)] {
        &self.sections
    }

    /// The meaning of every coordinate.
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// assert_eq!(presets::paper_robot().space().kinds().len(), 4);
    /// ```
    #[must_use]
    pub fn kinds(&self) -> &[CoordinateKind] {
        &self.kinds
    }

    /// Labels of the coordinates (`phi1, delta1, ...`).
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// assert_eq!(presets::paper_robot().space().labels()[2], "phi2");
    /// ```
    #[must_use]
    pub fn labels(&self) -> &[String] {
        &self.labels
    }

    /// Box limits of every coordinate (see [`SectionSpec::limits`](cc_description::SectionSpec::limits)).
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// assert_eq!(presets::paper_robot().space().limits().len(), 4);
    /// ```
    #[must_use]
    pub fn limits(&self) -> &[[f64; 2]] {
        &self.limits
    }

    /// Every tendon, section by section (see [`TendonRow`]).
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// assert_eq!(presets::paper_robot().space().tendon_rows().len(), 8);
    /// ```
    #[must_use]
    pub fn tendon_rows(&self) -> &[TendonRow] {
        &self.tendon_rows
    }

    /// `true` when some section is in `(phi, delta)` coordinates.
    ///
    /// ```
    /// use cc_robot::{Coordinates, Kinematics, presets};
    /// assert!(presets::paper_robot().space().has_phi_delta());
    /// assert!(!presets::paper_robot().with_coordinates(Coordinates::BendingVector).space().has_phi_delta());
    /// ```
    #[must_use]
    pub fn has_phi_delta(&self) -> bool {
        self.sections.iter().any(|(_, s)| s.coordinates == Coordinates::PhiDelta)
    }

    /// The same space with every section in `coordinates`.
    ///
    /// ```
    /// use cc_robot::{Coordinates, Kinematics, presets};
    /// let uv = presets::paper_robot().space().in_coordinates(Coordinates::BendingVector);
    /// assert_eq!(uv.labels()[0], "u1");
    /// ```
    #[must_use]
    pub fn in_coordinates(&self, coordinates: Coordinates) -> Self {
        let sections = self.sections.iter().map(|(at, s)| (*at, s.with_coordinates(coordinates))).collect();
        Self::from_parts(sections, self.tendon_rows.clone(), self.turns.clone())
    }

    /// The straight configuration: no bending, no twist, rest lengths.
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// assert_eq!(presets::paper_robot().space().straight(), vec![0.0; 4]);
    /// ```
    #[must_use]
    pub fn straight(&self) -> Vec<f64> {
        let mut q = Vec::with_capacity(self.dof());
        for (_, s) in &self.sections {
            s.push_from_bending_vector(0.0, 0.0, s.length, 0.0, &mut q);
        }
        q
    }

    /// Checks the length and finiteness of a configuration.
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// assert!(presets::paper_robot().space().check_configuration(&[0.0, f64::NAN, 0.0, 0.0]).is_err());
    /// ```
    pub fn check_configuration(&self, q: &[f64]) -> Result<(), RobotError> {
        crate::kinematics::check_configuration(q, self.dof())
    }

    /// The bending vector `(u, v)` and arc length `L` of section `k` at `q` (`q` of this
    /// space's length, `k` below the number of sections).
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// assert_eq!(presets::paper_robot().space().bending(&[0.5, 0.0, 0.2, 0.0], 1), (0.2, 0.0, 480.0));
    /// ```
    #[inline]
    #[must_use]
    pub fn bending<S: Scalar>(&self, q: &[S], k: usize) -> (S, S, S) {
        let (at, s) = &self.sections[k];
        s.bending_vector_of(&q[*at..at + s.dof()])
    }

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
        for (k, (_, s)) in self.sections.iter().enumerate() {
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
            matches!(kind.role, CoordinateRole::Length | CoordinateRole::Twist)
                && (*v <= lo + margin || *v >= hi - margin)
        });
        let bent = self.sections.iter().enumerate().any(|(k, (_, s))| {
            let (u, v, _) = self.bending(q, k);
            let phi = u.hypot(v);
            phi >= s.max_bending - margin
                || (!s.bends_in_every_plane() && phi > margin && s.plane_excess(u, v) >= -margin)
        });
        let mut pulled = false;
        self.for_each_tendon_shortening(q, |_, row, dl: f64| {
            pulled |= row.max_travel.is_some_and(|m| dl.abs() >= m - margin);
        });
        boxed || bent || pulled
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

    /// Converts `q` of this space into `target`, a space of the same sections in possibly
    /// other coordinates, section by section.
    ///
    /// ```
    /// use cc_robot::{Coordinates, Kinematics, presets};
    /// let space = presets::paper_robot().space().clone();
    /// let uv = space.in_coordinates(Coordinates::BendingVector);
    /// let q = uv.convert(&[0.0, -1.0, 0.5, 0.0], &space).unwrap();
    /// assert!((q[0] - 1.0).abs() < 1e-15 && (q[2] - 0.5).abs() < 1e-15);
    /// ```
    pub fn convert(&self, q: &[f64], target: &ConfigurationSpace) -> Result<Vec<f64>, RobotError> {
        self.check_configuration(q)?;
        let same = self.sections.len() == target.sections.len()
            && self.sections.iter().zip(&target.sections).all(|((_, a), (_, b))| {
                a.layout().with_coordinates(b.coordinates) == b.layout() && a.length == b.length
            });
        if !same {
            return Err(RobotError::Description(cc_description::DescriptionError::new(
                "target",
                "the target space must have the same sections as the source",
            )));
        }
        let mut out = Vec::with_capacity(target.dof());
        for (k, ((at, s), (_, t))) in self.sections.iter().zip(&target.sections).enumerate() {
            let (u, v, length) = self.bending(q, k);
            t.push_from_bending_vector(u, v, length, s.twist_of(&q[*at..at + s.dof()]), &mut out);
        }
        Ok(out)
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
