//! The configuration space of a robot: what its coordinates mean, their limits, and its
//! tendons.
//!
//! Owns [`ConfigurationSpace`] (labels, kinds, box limits, bending discs, conversion between
//! `(phi, delta)` and `(u, v)`, the straight configuration, limit checks) and the tendon map
//! (`tendons`: tendon shortenings and their Jacobian from a configuration, and the
//! configuration from measured shortenings, for independent and through-routed tendons).
//!
//! May use: `model` (a section's coordinates and tendon layout) and `error`. It knows
//! nothing of how sections are chained: a chain holds its space, not the other way round.

mod tendons;

pub use tendons::{TendonMotion, TendonRow, TendonSolution};

mod limits;

pub use limits::{LIMIT_TOLERANCE, wrap_angle};

use cc_description::{LinkSpec, RobotSpec};
use dq_core::Scalar;

use crate::error::RobotError;
use crate::model::{CoordinateKind, CoordinateRole, Coordinates, Joint, Section};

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
    /// Every joint with the index of its coordinate.
    joints: Vec<(usize, Joint)>,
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
        let mut joints = Vec::new();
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
                LinkSpec::Joint(j) => {
                    joints.push((start, Joint::from_valid(j.clone())));
                    start += 1;
                }
            }
        }
        let tendon_rows = crate::space::tendons::rows(&sections, &turns);
        Self::from_parts(sections, joints, tendon_rows, turns)
    }

    /// The space of these sections, joints and tendons: the meaning, label and limits of
    /// every coordinate follow from the sections and joints, in the order of their starts.
    fn from_parts(
        sections: Vec<(usize, Section)>,
        joints: Vec<(usize, Joint)>,
        tendon_rows: Vec<TendonRow>,
        turns: Vec<f64>,
    ) -> Self {
        let dof = sections.iter().map(|(_, s)| s.dof()).sum::<usize>() + joints.len();
        let placeholder = CoordinateKind { section: 0, role: CoordinateRole::Angle };
        let (mut kinds, mut labels, mut limits) =
            (vec![placeholder; dof], vec![String::new(); dof], vec![[0.0; 2]; dof]);
        for (i, (at, s)) in sections.iter().enumerate() {
            for (k, (kind, limit)) in s.coordinate_kinds(i).zip(s.limits()).enumerate() {
                (kinds[at + k], labels[at + k], limits[at + k]) = (kind, kind.label(), limit);
            }
        }
        for (i, (at, j)) in joints.iter().enumerate() {
            let spec = j.spec();
            (kinds[*at], labels[*at], limits[*at]) =
                (CoordinateKind { section: i, role: spec.motion.role() }, spec.name.clone(), spec.limits);
        }
        let turn_sin_cos = turns.iter().map(|t| <[f64; 2]>::from(t.sin_cos())).collect();
        Self { sections, joints, kinds, labels, limits, tendon_rows, turns, turn_sin_cos }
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
        Self::from_parts(sections, self.joints.clone(), self.tendon_rows.clone(), self.turns.clone())
    }

    /// The straight configuration: no bending, no twist, rest lengths; every joint at 0 (or at
    /// its limit nearer to 0).
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// assert_eq!(presets::paper_robot().space().straight(), vec![0.0; 4]);
    /// ```
    #[must_use]
    pub fn straight(&self) -> Vec<f64> {
        let mut q = vec![0.0; self.dof()];
        let mut section = Vec::with_capacity(4);
        for (at, s) in &self.sections {
            section.clear();
            s.push_from_bending_vector(0.0, 0.0, s.length, 0.0, &mut section);
            q[*at..at + section.len()].copy_from_slice(&section);
        }
        // a joint at 0, or at the limit nearer to it
        for (at, j) in &self.joints {
            let [lo, hi] = j.spec().limits;
            q[*at] = 0.0_f64.clamp(lo, hi);
        }
        q
    }

    /// The scale of coordinate `j` in the solvers' steps: a section's rest length (mm) for its
    /// arc length, the span of its limits (mm, at least 1) for a prismatic joint, 1 for
    /// angles. Solvers step in `x = q / scale`, so that a millimetre of extension or of
    /// insertion does not cost as much as a radian of bending in a minimum-norm step
    /// (without it, targets that need extension crawl along a valley).
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// let space = presets::paper_robot().space().clone();
    /// assert_eq!(space.scale(0), 1.0);
    /// ```
    #[must_use]
    pub fn scale(&self, j: usize) -> f64 {
        let kind = self.kinds[j];
        match kind.role {
            CoordinateRole::Length => self.sections[kind.section].1.length,
            CoordinateRole::Displacement => (self.limits[j][1] - self.limits[j][0]).max(1.0),
            _ => 1.0,
        }
    }

    /// Every joint with the index of its coordinate, base first.
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// assert!(presets::paper_robot().space().joints().is_empty());
    /// ```
    #[must_use]
    pub fn joints(&self) -> &[(usize, Joint)] {
        &self.joints
    }

    /// Checks the length and finiteness of a configuration.
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// assert!(presets::paper_robot().space().check_configuration(&[0.0, f64::NAN, 0.0, 0.0]).is_err());
    /// ```
    pub fn check_configuration(&self, q: &[f64]) -> Result<(), RobotError> {
        crate::error::check_configuration(q, self.dof())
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
            && self.sections.iter().zip(&target.sections).all(|((ia, a), (ib, b))| {
                ia == ib && a.layout().with_coordinates(b.coordinates) == b.layout() && a.length == b.length
            })
            && self.joints == target.joints;
        if !same {
            return Err(RobotError::Description(cc_description::DescriptionError::new(
                "target",
                "the target space must have the same sections as the source",
            )));
        }
        // joints keep their values; each section is converted in place
        let mut out = q.to_vec();
        let mut section = Vec::with_capacity(4);
        for (k, ((at, s), (_, t))) in self.sections.iter().zip(&target.sections).enumerate() {
            let (u, v, length) = self.bending(q, k);
            section.clear();
            t.push_from_bending_vector(u, v, length, s.twist_of(&q[*at..at + s.dof()]), &mut section);
            out[*at..at + section.len()].copy_from_slice(&section);
        }
        Ok(out)
    }
}
