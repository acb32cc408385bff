//! One constant-curvature section: a validated [`SectionSpec`] with its kinematics.

use std::ops::Deref;

use cc_description::{CoordinateLayout, Mechanics, SectionSpec};
use dq_core::{DualQuaternion, Scalar};

use crate::error::RobotError;
use crate::model::arc::{ArcPose, twist_pose};
use crate::model::{CoordinateKind, Coordinates, uv_to_phi_delta};
use cc_description::TendonLayout;

/// A constant-curvature section: an arc of rest length `length` (mm) bent by its tendons.
///
/// A `Section` is a [`SectionSpec`] that passed every rule of the description; its fields
/// are read through `Deref` (`section.length`, `section.tendons.radius`) and changed only
/// through the validating `with_*` methods. Its coordinates follow its
/// [`CoordinateLayout`]: the bending pair (`phi, delta` or `u, v`), then the arc length `L`
/// (mm) if it is extensible, then the twist `tau` (rad) if it twists.
///
/// ```
/// use cc_robot::{Section, TendonLayout};
/// let s = Section::new("proximal", 480.0, TendonLayout::evenly_spaced(4, 10.0).unwrap()).unwrap()
///     .with_extension(400.0, 500.0).unwrap();
/// assert_eq!(s.dof(), 3);
/// let tip = s.pose(&[0.0_f64, 0.0, 450.0]).unwrap().translation();
/// assert_eq!(tip, [0.0, 0.0, 450.0]);
/// assert!(s.pose(&[0.0_f64, 0.0]).is_err()); // too few coordinates
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    spec: SectionSpec,
    layout: CoordinateLayout,
}

impl Deref for Section {
    type Target = SectionSpec;

    fn deref(&self) -> &SectionSpec {
        &self.spec
    }
}

impl Section {
    /// A section with the defaults of the description (`phi_delta` coordinates,
    /// `max_bending = pi/2`, `delta = [-pi, pi]`), neither extensible nor twisting.
    ///
    /// ```
    /// use cc_robot::{Section, TendonLayout};
    /// assert!(Section::new("s", 0.0, TendonLayout::evenly_spaced(4, 1.0).unwrap()).is_err());
    /// ```
    pub fn new(name: impl Into<String>, length: f64, tendons: TendonLayout) -> Result<Self, RobotError> {
        Self::from_spec(SectionSpec::new(name, length, tendons))
    }

    /// A section from a description, validated.
    ///
    /// ```
    /// use cc_robot::{Section, TendonLayout};
    /// use cc_robot::description::SectionSpec;
    /// let mut spec = SectionSpec::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap());
    /// spec.delta = [1.0, -1.0];
    /// assert!(Section::from_spec(spec).unwrap_err().to_string().contains("section.delta"));
    /// ```
    pub fn from_spec(spec: SectionSpec) -> Result<Self, RobotError> {
        spec.validate("section")?;
        Ok(Self::from_valid(spec))
    }

    pub(crate) fn from_valid(spec: SectionSpec) -> Self {
        let layout = spec.layout();
        Self { spec, layout }
    }

    fn changed(&self, change: impl FnOnce(&mut SectionSpec)) -> Result<Self, RobotError> {
        let mut spec = self.spec.clone();
        change(&mut spec);
        Self::from_spec(spec)
    }

    /// The description.
    ///
    /// ```
    /// let s = cc_robot::presets::paper_robot().sections().next().unwrap().clone();
    /// assert_eq!(s.spec().length, 480.0);
    /// ```
    #[must_use]
    pub fn spec(&self) -> &SectionSpec {
        &self.spec
    }

    /// The coordinate layout.
    ///
    /// ```
    /// let s = cc_robot::presets::paper_robot().sections().next().unwrap().clone();
    /// assert_eq!(s.layout().dof(), 2);
    /// ```
    #[must_use]
    pub fn layout(&self) -> CoordinateLayout {
        self.layout
    }

    /// The same section in other coordinates.
    ///
    /// ```
    /// use cc_robot::{Coordinates, presets};
    /// let s = presets::paper_robot().sections().next().unwrap().clone();
    /// assert_eq!(s.with_coordinates(Coordinates::BendingVector).coordinates, Coordinates::BendingVector);
    /// ```
    #[must_use]
    pub fn with_coordinates(&self, coordinates: Coordinates) -> Self {
        let mut spec = self.spec.clone();
        spec.coordinates = coordinates;
        Self::from_valid(spec)
    }

    /// Makes the arc length a coordinate in `[min, max]` mm (which must contain the rest length).
    ///
    /// ```
    /// use cc_robot::{Section, TendonLayout};
    /// let s = Section::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap()).unwrap();
    /// assert!(s.with_extension(110.0, 120.0).is_err());
    /// ```
    pub fn with_extension(&self, min: f64, max: f64) -> Result<Self, RobotError> {
        self.changed(|s| s.extension = Some([min, max]))
    }

    /// Adds a twist coordinate about the backbone in `[min, max]` rad.
    ///
    /// ```
    /// use cc_robot::{Section, TendonLayout};
    /// let s = Section::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap()).unwrap()
    ///     .with_twist(-0.5, 0.5).unwrap();
    /// assert_eq!(s.dof(), 3);
    /// ```
    pub fn with_twist(&self, min: f64, max: f64) -> Result<Self, RobotError> {
        self.changed(|s| s.twist = Some([min, max]))
    }

    /// Sets the largest bending angle (rad), in `(0, pi]`.
    ///
    /// ```
    /// use cc_robot::{Section, TendonLayout};
    /// let s = Section::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap()).unwrap();
    /// assert!(s.with_max_bending(4.0).is_err());
    /// ```
    pub fn with_max_bending(&self, phi_max: f64) -> Result<Self, RobotError> {
        self.changed(|s| s.max_bending = phi_max)
    }

    /// The same section under another name.
    ///
    /// ```
    /// let s = cc_robot::presets::paper_robot().sections().next().unwrap().with_name("tip").unwrap();
    /// assert_eq!(s.name, "tip");
    /// ```
    pub fn with_name(&self, name: impl Into<String>) -> Result<Self, RobotError> {
        let name = name.into();
        self.changed(|s| s.name = name)
    }

    /// Sets a travel limit (mm) on every tendon of the section.
    ///
    /// ```
    /// let s = cc_robot::presets::paper_robot().sections().next().unwrap().with_max_travel(5.0).unwrap();
    /// assert_eq!(s.tendons.max_travel, Some(5.0));
    /// ```
    pub fn with_max_travel(&self, max_travel: f64) -> Result<Self, RobotError> {
        self.changed(|s| s.tendons.max_travel = Some(max_travel))
    }

    /// Sets the backbone's mechanics (for statics), validated.
    ///
    /// ```
    /// use cc_robot::{Mechanics, Section, TendonLayout};
    /// let s = Section::new("s", 200.0, TendonLayout::evenly_spaced(3, 10.0).unwrap()).unwrap();
    /// let m = Mechanics::from_poisson(54_000.0, 0.3, 0.7, 10).unwrap();
    /// assert_eq!(s.with_mechanics(m).unwrap().mechanics, Some(m));
    /// assert!(s.with_mechanics(Mechanics { disks: 0, ..m }).is_err());
    /// ```
    pub fn with_mechanics(&self, mechanics: Mechanics) -> Result<Self, RobotError> {
        self.changed(|s| s.mechanics = Some(mechanics))
    }

    /// Sets the allowed bending-plane angles `[min, max]` (rad).
    ///
    /// ```
    /// use cc_robot::{Section, TendonLayout};
    /// let s = Section::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap()).unwrap();
    /// assert_eq!(s.with_delta(-1.0, 1.0).unwrap().delta, [-1.0, 1.0]);
    /// ```
    pub fn with_delta(&self, min: f64, max: f64) -> Result<Self, RobotError> {
        self.changed(|s| s.delta = [min, max])
    }

    /// Number of coordinates: 2, plus 1 if extensible, plus 1 if twisting.
    ///
    /// ```
    /// assert_eq!(cc_robot::presets::paper_robot().sections().next().unwrap().dof(), 2);
    /// ```
    #[must_use]
    pub fn dof(&self) -> usize {
        self.layout.dof()
    }

    fn check_len<S>(&self, q: &[S]) -> Result<(), RobotError> {
        if q.len() == self.dof() { Ok(()) } else { Err(RobotError::WrongDof { expected: self.dof(), got: q.len() }) }
    }

    /// The tip frame in the base frame of the section for its coordinates `q` (exactly
    /// [`dof`](Self::dof) of them).
    ///
    /// ```
    /// use cc_robot::presets;
    /// let s = presets::paper_robot().sections().next().unwrap().clone();
    /// let p = s.pose(&[0.7_f64, 0.4]).unwrap().translation();
    /// assert!((p[2] - 441.74927125).abs() < 1e-7);
    /// ```
    pub fn pose<S: Scalar>(&self, q: &[S]) -> Result<DualQuaternion<S>, RobotError> {
        self.check_len(q)?;
        Ok(self.pose_in(q, self.coordinates))
    }

    /// The pose with `q` read in `coordinates` (`q.len() == dof()`, checked by the caller).
    #[inline(always)]
    pub(crate) fn pose_in<S: Scalar>(&self, q: &[S], coordinates: Coordinates) -> DualQuaternion<S> {
        let (arc, twist) = self.arc(q, coordinates);
        twisted(arc.pose(), twist)
    }

    /// The arc of configuration `q` and the twist angle, if the section twists.
    #[inline(always)]
    pub(crate) fn arc<S: Scalar>(&self, q: &[S], coordinates: Coordinates) -> (ArcPose<S>, Option<S>) {
        let [a, b] = CoordinateLayout::BENDING.map(|i| q[i]);
        (arc_in(coordinates, a, b, self.length_of(q)), self.layout.twist_index().map(|i| q[i]))
    }

    /// The arc length at `q`: the coordinate if extensible, else the rest length.
    #[inline(always)]
    pub(crate) fn length_of<S: Scalar>(&self, q: &[S]) -> S {
        self.layout.length_index().map_or_else(|| S::from_f64(self.length), |i| q[i])
    }

    /// The part of the section from its base up to the fraction `s` in `[0, 1]` of its
    /// length: the exact power `x^s` of the section's screw (the arc is a zero-pitch screw
    /// about its axis of curvature), i.e. the same arc with the bending, length and twist
    /// scaled by `s`; ScLERP from the base frame to the tip frame.
    ///
    /// ```
    /// use cc_robot::presets;
    /// let sec = presets::paper_robot().sections().next().unwrap().clone();
    /// let half = sec.partial_pose(&[0.0_f64, 0.0], 0.5).unwrap().translation();
    /// assert_eq!(half, [0.0, 0.0, 240.0]);
    /// assert!(sec.partial_pose(&[0.0_f64, 0.0], 1.5).is_err());
    /// ```
    pub fn partial_pose<S: Scalar>(&self, q: &[S], s: S) -> Result<DualQuaternion<S>, RobotError> {
        self.check_len(q)?;
        check_fraction(s.re())?;
        // phi scales with s in both coordinates; delta does not, (u, v) does
        let b = if self.coordinates == Coordinates::BendingVector { q[1] * s } else { q[1] };
        let arc = arc_in(self.coordinates, q[0] * s, b, self.length_of(q) * s);
        Ok(twisted(arc.pose(), self.layout.twist_index().map(|i| q[i] * s)))
    }

    /// The position (mm, in the section's base frame) of the backbone point at fraction `s`:
    /// the translation of [`partial_pose`](Self::partial_pose), without its rotation (the
    /// twist turns the frame about the tangent and does not move the point).
    ///
    /// Errors: those of `partial_pose`.
    ///
    /// ```
    /// use cc_robot::presets;
    /// let sec = presets::paper_robot().sections().next().unwrap().clone();
    /// let (p, x) = (sec.partial_translation(&[0.7, 0.4], 0.3).unwrap(), sec.partial_pose(&[0.7, 0.4], 0.3).unwrap());
    /// assert!(p.iter().zip(x.translation()).all(|(a, b)| (a - b).abs() < 1e-12));
    /// ```
    pub fn partial_translation<S: Scalar>(&self, q: &[S], s: S) -> Result<[S; 3], RobotError> {
        self.check_len(q)?;
        check_fraction(s.re())?;
        let b = if self.coordinates == Coordinates::BendingVector { q[1] * s } else { q[1] };
        Ok(arc_in(self.coordinates, q[0] * s, b, self.length_of(q) * s).translation())
    }

    /// The bending vector `(u, v)` and arc length `L` of configuration `q`.
    ///
    /// ```
    /// use cc_robot::presets;
    /// let s = presets::paper_robot().sections().next().unwrap().clone();
    /// assert_eq!(s.bending_vector(&[1.0, 0.0]).unwrap(), (1.0, 0.0, 480.0));
    /// assert!(s.bending_vector(&[1.0]).is_err());
    /// ```
    pub fn bending_vector(&self, q: &[f64]) -> Result<(f64, f64, f64), RobotError> {
        self.check_len(q)?;
        Ok(self.bending_vector_of(q))
    }

    /// [`bending_vector`](Self::bending_vector) for `q` of the right length (checked by the caller).
    #[inline]
    pub(crate) fn bending_vector_of<S: Scalar>(&self, q: &[S]) -> (S, S, S) {
        let (u, v) = match self.coordinates {
            Coordinates::PhiDelta => {
                let (sin, cos) = q[1].sin_cos();
                (q[0] * cos, q[0] * sin)
            }
            Coordinates::BendingVector => (q[0], q[1]),
        };
        (u, v, self.length_of(q))
    }

    /// The section's coordinates from a bending vector, length and twist (pushed to `out`).
    ///
    /// ```
    /// use cc_robot::presets;
    /// let s = presets::paper_robot().sections().next().unwrap().clone();
    /// let mut q = Vec::new();
    /// s.push_from_bending_vector(0.0, 2.0, 480.0, 0.0, &mut q);
    /// assert_eq!(q[0], 2.0);
    /// ```
    pub fn push_from_bending_vector(&self, u: f64, v: f64, length: f64, twist: f64, out: &mut Vec<f64>) {
        match self.coordinates {
            Coordinates::PhiDelta => {
                let (phi, delta) = uv_to_phi_delta(u, v);
                out.extend([phi, delta]);
            }
            Coordinates::BendingVector => out.extend([u, v]),
        }
        if self.layout.extensible {
            out.push(length);
        }
        if self.layout.twists {
            out.push(twist);
        }
    }

    /// The twist coordinate of `q` (0 if the section does not twist).
    #[must_use]
    pub(crate) fn twist_of(&self, q: &[f64]) -> f64 {
        self.layout.twist_index().map_or(0.0, |i| q[i])
    }

    /// The meaning of each coordinate, for the section with index `index`.
    ///
    /// ```
    /// use cc_robot::{CoordinateKind, CoordinateRole, presets};
    /// let s = presets::paper_robot().sections().next().unwrap().clone();
    /// assert_eq!(s.coordinate_kinds(0).nth(1), Some(CoordinateKind { section: 0, role: CoordinateRole::Delta }));
    /// ```
    pub fn coordinate_kinds(&self, index: usize) -> impl Iterator<Item = CoordinateKind> {
        self.layout.roles().map(move |role| CoordinateKind { section: index, role })
    }
}

/// The arc of the bending pair `(a, b)` read in `coordinates`, with arc length `length`.
#[inline(always)]
pub(crate) fn arc_in<S: Scalar>(coordinates: Coordinates, a: S, b: S, length: S) -> ArcPose<S> {
    match coordinates {
        Coordinates::PhiDelta => ArcPose::phi_delta(a, b, length),
        Coordinates::BendingVector => ArcPose::uv(a, b, length),
    }
}

/// An arc fraction `s` in `[0, 1]`, or the limit it breaks.
fn check_fraction(s: f64) -> Result<(), RobotError> {
    if (0.0..=1.0).contains(&s) {
        Ok(())
    } else {
        Err(RobotError::OutsideLimits(crate::error::LimitViolation {
            quantity: "arc fraction s".into(),
            value: s,
            min: 0.0,
            max: 1.0,
            unit: "",
        }))
    }
}

/// `x` followed by the section's twist at its tip, if it twists.
#[inline(always)]
pub(crate) fn twisted<S: Scalar>(x: DualQuaternion<S>, twist: Option<S>) -> DualQuaternion<S> {
    match twist {
        Some(tau) => x * twist_pose(tau),
        None => x,
    }
}
