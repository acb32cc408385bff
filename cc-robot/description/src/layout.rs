//! A section's coordinates, in order: the bending pair, then `L` if extensible, then `tau`
//! if it twists. Written here once; every model and the macro read it from here.

use crate::Coordinates;

/// What one coordinate of a section means.
///
/// ```
/// use cc_description::CoordinateRole;
/// assert_eq!(CoordinateRole::Length.word(), "length");
/// assert_eq!(CoordinateRole::Length.unit(), "mm");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CoordinateRole {
    /// Bending angle `phi` (rad).
    Phi,
    /// Bending-plane angle `delta` (rad).
    Delta,
    /// First bending-vector component `u = phi cos delta` (rad).
    U,
    /// Second bending-vector component `v = phi sin delta` (rad).
    V,
    /// Arc length `L` (mm) of an extensible section.
    Length,
    /// Twist `tau` about the backbone (rad).
    Twist,
    /// The angle of a revolute joint (rad).
    Angle,
    /// The displacement of a prismatic joint (mm).
    Displacement,
}

impl CoordinateRole {
    /// The word used in generated field names (`proximal_phi`, `distal_length`).
    ///
    /// ```
    /// assert_eq!(cc_description::CoordinateRole::Twist.word(), "twist");
    /// ```
    #[must_use]
    pub fn word(self) -> &'static str {
        match self {
            Self::Phi => "phi",
            Self::Delta => "delta",
            Self::U => "u",
            Self::V => "v",
            Self::Length => "length",
            Self::Twist => "twist",
            Self::Angle => "angle",
            Self::Displacement => "displacement",
        }
    }

    /// The symbol used in positional labels (`phi1`, `L2`, `tau1`).
    ///
    /// ```
    /// assert_eq!(cc_description::CoordinateRole::Length.symbol(), "L");
    /// ```
    #[must_use]
    pub fn symbol(self) -> &'static str {
        match self {
            Self::Length => "L",
            Self::Twist => "tau",
            Self::Angle | Self::Displacement => "q",
            other => other.word(),
        }
    }

    /// `mm` for an arc length or a joint's displacement, `rad` for the others.
    ///
    /// ```
    /// assert_eq!(cc_description::CoordinateRole::U.unit(), "rad");
    /// assert_eq!(cc_description::CoordinateRole::Displacement.unit(), "mm");
    /// ```
    #[must_use]
    pub fn unit(self) -> &'static str {
        if matches!(self, Self::Length | Self::Displacement) { "mm" } else { "rad" }
    }

    /// `true` for the coordinates of a joint.
    ///
    /// ```
    /// assert!(cc_description::CoordinateRole::Angle.is_joint());
    /// ```
    #[must_use]
    pub fn is_joint(self) -> bool {
        matches!(self, Self::Angle | Self::Displacement)
    }
}

/// The coordinate layout of one section.
///
/// ```
/// use cc_description::{CoordinateLayout, CoordinateRole, Coordinates};
/// let l = CoordinateLayout { coordinates: Coordinates::BendingVector, extensible: true, twists: true };
/// assert_eq!(l.dof(), 4);
/// assert_eq!((l.length_index(), l.twist_index()), (Some(2), Some(3)));
/// assert_eq!(l.roles().collect::<Vec<_>>(), [CoordinateRole::U, CoordinateRole::V, CoordinateRole::Length, CoordinateRole::Twist]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct CoordinateLayout {
    /// The bending pair.
    pub coordinates: Coordinates,
    /// Whether the arc length is a coordinate.
    pub extensible: bool,
    /// Whether the twist is a coordinate.
    pub twists: bool,
}

impl CoordinateLayout {
    /// Index of the first and second bending coordinate.
    pub const BENDING: [usize; 2] = [0, 1];

    /// Number of coordinates: 2, plus 1 if extensible, plus 1 if twisting.
    ///
    /// ```
    /// let l = cc_description::CoordinateLayout { coordinates: Default::default(), extensible: false, twists: true };
    /// assert_eq!(l.dof(), 3);
    /// ```
    #[must_use]
    pub const fn dof(self) -> usize {
        2 + self.extensible as usize + self.twists as usize
    }

    /// Index of the arc length among the section's coordinates.
    ///
    /// ```
    /// let l = cc_description::CoordinateLayout { coordinates: Default::default(), extensible: false, twists: true };
    /// assert_eq!(l.length_index(), None);
    /// ```
    #[must_use]
    pub const fn length_index(self) -> Option<usize> {
        if self.extensible { Some(2) } else { None }
    }

    /// Index of the twist among the section's coordinates.
    ///
    /// ```
    /// let l = cc_description::CoordinateLayout { coordinates: Default::default(), extensible: false, twists: true };
    /// assert_eq!(l.twist_index(), Some(2));
    /// ```
    #[must_use]
    pub const fn twist_index(self) -> Option<usize> {
        if self.twists { Some(2 + self.extensible as usize) } else { None }
    }

    /// The meaning of each coordinate, in order.
    ///
    /// ```
    /// let l = cc_description::CoordinateLayout { coordinates: Default::default(), extensible: false, twists: false };
    /// assert_eq!(l.roles().count(), 2);
    /// ```
    pub fn roles(self) -> impl Iterator<Item = CoordinateRole> {
        let pair = match self.coordinates {
            Coordinates::PhiDelta => [CoordinateRole::Phi, CoordinateRole::Delta],
            Coordinates::BendingVector => [CoordinateRole::U, CoordinateRole::V],
        };
        pair.into_iter()
            .chain(self.extensible.then_some(CoordinateRole::Length))
            .chain(self.twists.then_some(CoordinateRole::Twist))
    }

    /// The same layout with another bending pair.
    ///
    /// ```
    /// use cc_description::{CoordinateLayout, Coordinates};
    /// let l = CoordinateLayout { coordinates: Coordinates::PhiDelta, extensible: true, twists: false };
    /// assert_eq!(l.with_coordinates(Coordinates::BendingVector).dof(), 3);
    /// ```
    #[must_use]
    pub const fn with_coordinates(self, coordinates: Coordinates) -> Self {
        Self { coordinates, ..self }
    }
}
