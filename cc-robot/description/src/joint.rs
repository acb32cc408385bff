//! Actuated rigid joints: a revolute or prismatic motion along an axis of the link frame, or
//! a row of a Denavit-Hartenberg table (standard or modified), with the joint's limits.

use crate::PoseSpec;

/// What a joint does: turn about its axis (rad) or slide along it (mm).
///
/// ```
/// use cc_description::JointMotion;
/// assert_eq!(JointMotion::parse("prismatic"), Some(JointMotion::Prismatic));
/// assert_eq!(JointMotion::Revolute.word(), "revolute");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum JointMotion {
    /// A rotation about the axis; the coordinate is the angle (rad).
    Revolute,
    /// A translation along the axis; the coordinate is the displacement (mm).
    Prismatic,
}

impl JointMotion {
    /// The word of the vocabulary: `revolute` or `prismatic`.
    ///
    /// ```
    /// assert_eq!(cc_description::JointMotion::Prismatic.word(), "prismatic");
    /// ```
    #[must_use]
    pub fn word(self) -> &'static str {
        match self {
            Self::Revolute => "revolute",
            Self::Prismatic => "prismatic",
        }
    }

    /// Parses `revolute` or `prismatic`.
    ///
    /// ```
    /// assert_eq!(cc_description::JointMotion::parse("rotary"), None);
    /// ```
    #[must_use]
    pub fn parse(word: &str) -> Option<Self> {
        match word {
            "revolute" => Some(Self::Revolute),
            "prismatic" => Some(Self::Prismatic),
            _ => None,
        }
    }

    /// The role of the joint's coordinate.
    ///
    /// ```
    /// use cc_description::{CoordinateRole, JointMotion};
    /// assert_eq!(JointMotion::Prismatic.role(), CoordinateRole::Displacement);
    /// ```
    #[must_use]
    pub fn role(self) -> crate::CoordinateRole {
        match self {
            Self::Revolute => crate::CoordinateRole::Angle,
            Self::Prismatic => crate::CoordinateRole::Displacement,
        }
    }

    /// The unit of the coordinate and of the limits: `rad` or `mm`.
    ///
    /// ```
    /// assert_eq!(cc_description::JointMotion::Revolute.unit(), "rad");
    /// ```
    #[must_use]
    pub fn unit(self) -> &'static str {
        match self {
            Self::Revolute => "rad",
            Self::Prismatic => "mm",
        }
    }
}

/// One row of a Denavit-Hartenberg table: `theta` and `alpha` (rad), `d` and `a` (mm). The
/// joint's coordinate adds to `theta` (revolute) or to `d` (prismatic).
///
/// ```
/// let row = cc_description::DhRow { theta: 0.0, d: 310.0, a: 0.0, alpha: std::f64::consts::FRAC_PI_2 };
/// assert_eq!(row.d, 310.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DhRow {
    /// Rotation about z (rad), the revolute joint's offset.
    pub theta: f64,
    /// Translation along z (mm), the prismatic joint's offset.
    pub d: f64,
    /// Translation along x (mm).
    pub a: f64,
    /// Rotation about x (rad).
    pub alpha: f64,
}

/// Where a joint's axis is, in the frame of the link before it.
///
/// - `Axis(e)`: along the unit vector `e` through the frame's origin; the joint's frame is
///   the link frame moved by the joint.
/// - `Dh(row)`: standard DH (as DQ Robotics' `DQ_SerialManipulatorDH`): `Rz(theta) Tz(d)
///   Tx(a) Rx(alpha)`, the joint along z at the start of the row.
/// - `ModifiedDh(row)`: modified DH (Craig; DQ Robotics' `DQ_SerialManipulatorMDH`):
///   `Rx(alpha) Tx(a) Rz(theta) Tz(d)`, the joint along the z reached after `Rx Tx`.
/// - `Origin { origin, axis }`: URDF's joint, a fixed `origin` pose of the link frame (its
///   `<origin xyz rpy>`) then the motion along the unit vector `axis` of the moved frame.
///
/// ```
/// use cc_description::{DhRow, JointPlacement};
/// let p = JointPlacement::ModifiedDh(DhRow { theta: 0.0, d: 333.0, a: 0.0, alpha: 0.0 });
/// assert_eq!(p.convention(), Some("mdh"));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JointPlacement {
    /// An axis through the link frame's origin.
    Axis([f64; 3]),
    /// A row of a standard DH table.
    Dh(DhRow),
    /// A row of a modified (Craig) DH table.
    ModifiedDh(DhRow),
    /// A fixed pose, then an axis through its origin (URDF's `<origin>` and `<axis>`).
    Origin {
        /// The pose of the joint's frame in the link frame before it (mm).
        origin: PoseSpec,
        /// The unit axis of the motion, in the joint's frame.
        axis: [f64; 3],
    },
}

impl JointPlacement {
    /// `Some("dh")` or `Some("mdh")` for a DH row, the vocabulary's `convention` word.
    ///
    /// ```
    /// assert_eq!(cc_description::JointPlacement::Axis([0.0, 0.0, 1.0]).convention(), None);
    /// ```
    #[must_use]
    pub fn convention(&self) -> Option<&'static str> {
        match self {
            Self::Axis(_) | Self::Origin { .. } => None,
            Self::Dh(_) => Some("dh"),
            Self::ModifiedDh(_) => Some("mdh"),
        }
    }
}

/// An actuated rigid joint: one coordinate, labelled by its name.
///
/// ```
/// use cc_description::{JointMotion, JointPlacement, JointSpec};
/// let stage = JointSpec::new("insertion", JointMotion::Prismatic, [0.0, 250.0]);
/// assert_eq!(stage.placement, JointPlacement::Axis([0.0, 0.0, 1.0]));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct JointSpec {
    /// The joint's name (its coordinate's label).
    pub name: String,
    /// Revolute or prismatic.
    pub motion: JointMotion,
    /// Its axis, or its DH row.
    pub placement: JointPlacement,
    /// `[min, max]` of the coordinate (rad or mm).
    pub limits: [f64; 2],
}

impl JointSpec {
    /// A joint along z of the link frame.
    ///
    /// ```
    /// let roll = cc_description::JointSpec::new("roll", cc_description::JointMotion::Revolute, [-3.0, 3.0]);
    /// assert_eq!(roll.limits, [-3.0, 3.0]);
    /// ```
    #[must_use]
    pub fn new(name: impl Into<String>, motion: JointMotion, limits: [f64; 2]) -> Self {
        Self { name: name.into(), motion, placement: JointPlacement::Axis([0.0, 0.0, 1.0]), limits }
    }

    /// The joint's axis in its own frame and the fixed poses before and after its motion
    /// (`None` for the identity): `x(q) = before exp(q s / 2) after`. An axis joint moves
    /// about `axis` with no fixed parts, an origin joint after its `origin`; a standard DH row is `Rz(q) [Rz(theta) Tz(d) Tx(a)
    /// Rx(alpha)]` (`Tz(q)` first when prismatic), a modified one `[Rx(alpha) Tx(a)] Rz(q)
    /// [Rz(theta) Tz(d)]`: the motion commutes with the turn and shift along its own axis.
    ///
    /// ```
    /// use cc_description::{DhRow, JointMotion, JointPlacement, JointSpec};
    /// let row = DhRow { theta: 0.0, d: 333.0, a: 82.5, alpha: 0.0 };
    /// let j = JointSpec::new("a", JointMotion::Revolute, [-1.0, 1.0]).with_placement(JointPlacement::ModifiedDh(row));
    /// let (axis, before, after) = j.parts();
    /// assert_eq!(axis, [0.0, 0.0, 1.0]);
    /// assert_eq!(before.unwrap().translation, [82.5, 0.0, 0.0]);
    /// assert_eq!(after.unwrap().translation, [0.0, 0.0, 333.0]);
    /// ```
    #[must_use]
    pub fn parts(&self) -> ([f64; 3], Option<PoseSpec>, Option<PoseSpec>) {
        let some = |p: PoseSpec| (!p.is_identity()).then_some(p);
        // half-angle sines and cosines of a turn about z, then about x
        let half = |a: f64| (a / 2.0).sin_cos();
        match self.placement {
            JointPlacement::Axis(axis) => (axis, None, None),
            JointPlacement::Origin { origin, axis } => (axis, some(origin), None),
            JointPlacement::Dh(DhRow { theta, d, a, alpha }) => {
                // Rz(theta) Tz(d) Tx(a) Rx(alpha)
                let ((st, ct), (sa, ca)) = (half(theta), half(alpha));
                let (s, c) = theta.sin_cos();
                let rotation = [ct * ca, ct * sa, st * sa, st * ca];
                (Z, None, some(PoseSpec { translation: [a * c, a * s, d], rotation }))
            }
            JointPlacement::ModifiedDh(DhRow { theta, d, a, alpha }) => {
                // [Rx(alpha) Tx(a)] and [Rz(theta) Tz(d)]
                let ((st, ct), (sa, ca)) = (half(theta), half(alpha));
                let before = PoseSpec { translation: [a, 0.0, 0.0], rotation: [ca, sa, 0.0, 0.0] };
                let after = PoseSpec { translation: [0.0, 0.0, d], rotation: [ct, 0.0, 0.0, st] };
                (Z, some(before), some(after))
            }
        }
    }

    /// Checks the joint's rules (fields under `path`): the first error.
    ///
    /// ```
    /// use cc_description::{JointMotion, JointPlacement, JointSpec};
    /// let j = JointSpec::new("j", JointMotion::Prismatic, [0.0, 1.0]).with_placement(JointPlacement::Axis([1.0, 1.0, 0.0]));
    /// assert_eq!(j.validate("links[0]").unwrap_err().path, "links[0].axis");
    /// ```
    pub fn validate(&self, path: &str) -> Result<(), crate::DescriptionError> {
        crate::validate::joint(self, path).into_iter().next().map_or(Ok(()), Err)
    }

    /// The same joint with another placement.
    ///
    /// ```
    /// use cc_description::{JointMotion, JointPlacement, JointSpec};
    /// let j = JointSpec::new("x", JointMotion::Prismatic, [0.0, 1.0]).with_placement(JointPlacement::Axis([1.0, 0.0, 0.0]));
    /// assert_eq!(j.placement, JointPlacement::Axis([1.0, 0.0, 0.0]));
    /// ```
    #[must_use]
    pub fn with_placement(mut self, placement: JointPlacement) -> Self {
        self.placement = placement;
        self
    }
}

const Z: [f64; 3] = [0.0, 0.0, 1.0];

/// The largest span of a revolute joint's limits (rad): four turns.
pub const MAX_REVOLUTE_SPAN: f64 = 8.0 * std::f64::consts::PI;
/// The largest absolute limit of a prismatic joint (mm): 100 m.
pub const MAX_PRISMATIC_TRAVEL: f64 = 1e5;
