//! The description itself: plain data, every number resolved (mm, rad).

use crate::vocabulary::{DEFAULT_DELTA, DEFAULT_MAX_BENDING};
use crate::{CoordinateLayout, DescriptionError, JointSpec, Mechanics};

/// How a section's bending is parametrised.
///
/// ```
/// use cc_description::Coordinates;
/// assert_eq!(Coordinates::parse("uv"), Some(Coordinates::BendingVector));
/// assert_eq!(Coordinates::PhiDelta.word(), "phi_delta");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Coordinates {
    /// The paper's bending angle `phi >= 0` and bending-plane angle `delta` (from the base x
    /// axis, about z). Singular at `phi = 0`: `delta` does nothing there.
    #[default]
    PhiDelta,
    /// The bending vector `(u, v) = phi (cos delta, sin delta)`: analytic everywhere,
    /// straight included.
    BendingVector,
}

impl Coordinates {
    /// The word of the vocabulary: `phi_delta` or `uv`.
    ///
    /// ```
    /// assert_eq!(cc_description::Coordinates::BendingVector.word(), "uv");
    /// ```
    #[must_use]
    pub fn word(self) -> &'static str {
        match self {
            Self::PhiDelta => "phi_delta",
            Self::BendingVector => "uv",
        }
    }

    /// Parses `phi_delta` or `uv`.
    ///
    /// ```
    /// assert_eq!(cc_description::Coordinates::parse("phi-delta"), None); // the old spelling
    /// ```
    #[must_use]
    pub fn parse(word: &str) -> Option<Self> {
        match word {
            "phi_delta" => Some(Self::PhiDelta),
            "uv" => Some(Self::BendingVector),
            _ => None,
        }
    }
}

/// How a section's tendons run.
///
/// ```
/// use cc_description::Routing;
/// assert_eq!(Routing::default(), Routing::PerSection);
/// assert_eq!(Routing::parse("through"), Some(Routing::Through));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Routing {
    /// The paper's model: a section's tendons change length only with that section.
    #[default]
    PerSection,
    /// As in real robots: the tendons run through every proximal section, so their
    /// shortening sums over all sections they pass.
    Through,
}

impl Routing {
    /// The word of the vocabulary: `per_section` or `through`.
    ///
    /// ```
    /// assert_eq!(cc_description::Routing::PerSection.word(), "per_section");
    /// ```
    #[must_use]
    pub fn word(self) -> &'static str {
        match self {
            Self::PerSection => "per_section",
            Self::Through => "through",
        }
    }

    /// Parses `per_section` or `through`.
    ///
    /// ```
    /// assert_eq!(cc_description::Routing::parse("per-section"), None); // the old spelling
    /// ```
    #[must_use]
    pub fn parse(word: &str) -> Option<Self> {
        match word {
            "per_section" => Some(Self::PerSection),
            "through" => Some(Self::Through),
            _ => None,
        }
    }
}

/// `count` angles at even spacing, the first on the x axis (rad). The count is checked
/// against [`MAX_TENDONS`](crate::MAX_TENDONS) before anything is allocated.
///
/// ```
/// let a = cc_description::evenly_spaced_angles(4).unwrap();
/// assert_eq!(a[1], std::f64::consts::FRAC_PI_2);
/// assert!(cc_description::evenly_spaced_angles(usize::MAX).is_err());
/// ```
pub fn evenly_spaced_angles(count: usize) -> Result<Vec<f64>, DescriptionError> {
    crate::validate::check_tendon_count(count, "tendons")?;
    if count == 0 {
        return Ok(Vec::new());
    }
    let step = std::f64::consts::TAU / count as f64;
    Ok((0..count).map(|j| j as f64 * step).collect())
}

/// The tendons of one section: their angles around the backbone, radius, routing and
/// travel limit.
///
/// ```
/// use cc_description::TendonLayout;
/// let t = TendonLayout::evenly_spaced(4, 10.0).unwrap();
/// assert_eq!(t.angles.len(), 4);
/// assert!(TendonLayout::evenly_spaced(2, 10.0).is_err());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct TendonLayout {
    /// Angle of each tendon (rad), about z from the section's x axis (`sigma_j`).
    pub angles: Vec<f64>,
    /// Distance of the tendons from the backbone (mm).
    pub radius: f64,
    /// Per section or through all proximal sections.
    pub routing: Routing,
    /// Largest allowed shortening or lengthening of any tendon (mm), for constrained IK.
    pub max_travel: Option<f64>,
}

impl TendonLayout {
    /// `count` evenly spaced tendons (the first on the x axis) at `radius` mm, validated.
    ///
    /// ```
    /// assert!(cc_description::TendonLayout::evenly_spaced(3, 0.0).is_err());
    /// ```
    pub fn evenly_spaced(count: usize, radius: f64) -> Result<Self, DescriptionError> {
        Self::new(evenly_spaced_angles(count)?, radius)
    }

    /// No tendons: the section is a plain rod, shaped by its loads alone (statics).
    ///
    /// ```
    /// let t = cc_description::TendonLayout::none();
    /// assert!(t.angles.is_empty());
    /// assert!(t.validate("tendons").is_ok());
    /// ```
    #[must_use]
    pub fn none() -> Self {
        Self { angles: Vec::new(), radius: 0.0, routing: Routing::PerSection, max_travel: None }
    }

    /// Tendons at the given angles (rad), validated: at least 3, not all on one line
    /// through the backbone, a positive radius.
    ///
    /// ```
    /// use cc_description::TendonLayout;
    /// assert!(TendonLayout::new(vec![0.0, 2.0, 4.0], 5.0).is_ok());
    /// assert!(TendonLayout::new(vec![0.0, std::f64::consts::PI, 0.0], 5.0).is_err());
    /// ```
    pub fn new(angles: Vec<f64>, radius: f64) -> Result<Self, DescriptionError> {
        let layout = Self { angles, radius, routing: Routing::PerSection, max_travel: None };
        layout.validate("tendons")?;
        Ok(layout)
    }

    /// The same layout with another routing.
    ///
    /// ```
    /// use cc_description::{Routing, TendonLayout};
    /// let t = TendonLayout::evenly_spaced(3, 8.0).unwrap().with_routing(Routing::Through);
    /// assert_eq!(t.routing, Routing::Through);
    /// ```
    #[must_use]
    pub fn with_routing(mut self, routing: Routing) -> Self {
        self.routing = routing;
        self
    }

    /// The same layout with a travel limit (mm), validated.
    ///
    /// ```
    /// let t = cc_description::TendonLayout::evenly_spaced(4, 10.0).unwrap();
    /// assert_eq!(t.clone().with_max_travel(15.0).unwrap().max_travel, Some(15.0));
    /// assert!(t.with_max_travel(-1.0).is_err());
    /// ```
    pub fn with_max_travel(mut self, max_travel: f64) -> Result<Self, DescriptionError> {
        self.max_travel = Some(max_travel);
        self.validate("tendons")?;
        Ok(self)
    }

    /// Checks the layout; `path` prefixes the error's field path.
    ///
    /// ```
    /// let mut t = cc_description::TendonLayout::evenly_spaced(4, 10.0).unwrap();
    /// t.radius = -1.0;
    /// assert_eq!(t.validate("links[0]").unwrap_err().path, "links[0].radius");
    /// ```
    pub fn validate(&self, path: &str) -> Result<(), DescriptionError> {
        crate::validate::tendons(self, path).into_iter().next().map_or(Ok(()), Err)
    }

    /// `(R cos sigma_j, R sin sigma_j)`: each tendon's shortening per unit of `u` and `v`.
    ///
    /// ```
    /// let t = cc_description::TendonLayout::evenly_spaced(4, 2.0).unwrap();
    /// assert_eq!(t.coefficients().next(), Some((2.0, 0.0)));
    /// ```
    pub fn coefficients(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.angles.iter().map(|a| {
            let (s, c) = a.sin_cos();
            (self.radius * c, self.radius * s)
        })
    }
}

/// One constant-curvature section, every number resolved (mm, rad).
///
/// ```
/// use cc_description::{SectionSpec, TendonLayout};
/// let s = SectionSpec::new("proximal", 480.0, TendonLayout::evenly_spaced(4, 10.0).unwrap());
/// assert_eq!(s.max_bending, std::f64::consts::FRAC_PI_2); // the default
/// assert_eq!(s.layout().dof(), 2);
/// assert!(s.validate("section").is_ok());
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SectionSpec {
    /// A name, unique in its robot.
    pub name: String,
    /// Rest arc length (mm).
    pub length: f64,
    /// How the bending is parametrised.
    pub coordinates: Coordinates,
    /// Largest bending angle `phi_max` (rad), in `(0, pi]`.
    pub max_bending: f64,
    /// Allowed bending-plane angles `[min, max]` (rad).
    pub delta: [f64; 2],
    /// Allowed arc lengths `[min, max]` (mm) when the section is extensible.
    pub extension: Option<[f64; 2]>,
    /// Allowed twist `[min, max]` (rad) when the section twists.
    pub twist: Option<[f64; 2]>,
    /// The tendons.
    pub tendons: TendonLayout,
    /// The backbone's material and disks, for statics (`None`: kinematics only).
    pub mechanics: Option<Mechanics>,
}

impl SectionSpec {
    /// A section with the defaults: `phi_delta` coordinates, `max_bending = pi/2`,
    /// `delta = [-pi, pi]`, neither extensible nor twisting. Not yet validated.
    ///
    /// ```
    /// let s = cc_description::SectionSpec::new("s", -1.0, cc_description::TendonLayout::evenly_spaced(3, 1.0).unwrap());
    /// assert!(s.validate("s").is_err());
    /// ```
    #[must_use]
    pub fn new(name: impl Into<String>, length: f64, tendons: TendonLayout) -> Self {
        Self {
            name: name.into(),
            length,
            coordinates: Coordinates::PhiDelta,
            max_bending: DEFAULT_MAX_BENDING,
            delta: DEFAULT_DELTA,
            extension: None,
            twist: None,
            tendons,
            mechanics: None,
        }
    }

    /// The section's coordinate layout.
    ///
    /// ```
    /// use cc_description::{SectionSpec, TendonLayout};
    /// let mut s = SectionSpec::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap());
    /// s.extension = Some([90.0, 110.0]);
    /// assert_eq!(s.layout().length_index(), Some(2));
    /// ```
    #[must_use]
    pub fn layout(&self) -> CoordinateLayout {
        CoordinateLayout {
            coordinates: self.coordinates,
            extensible: self.extension.is_some(),
            twists: self.twist.is_some(),
        }
    }

    /// Box limits `[min, max]` of each coordinate, in layout order. In `uv` coordinates the
    /// box is `[-phi_max, phi_max]` per component; the exact limit is the disc
    /// `|(u, v)| <= phi_max`.
    ///
    /// ```
    /// use cc_description::{SectionSpec, TendonLayout};
    /// let s = SectionSpec::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap());
    /// assert_eq!(s.limits().next(), Some([0.0, std::f64::consts::FRAC_PI_2]));
    /// ```
    pub fn limits(&self) -> impl Iterator<Item = [f64; 2]> + '_ {
        let m = self.max_bending;
        let pair = match self.coordinates {
            Coordinates::PhiDelta => [[0.0, m], self.delta],
            Coordinates::BendingVector => [[-m, m], [-m, m]],
        };
        pair.into_iter().chain(self.extension).chain(self.twist)
    }

    /// The straight configuration of the section: no bending, no twist, the rest length.
    ///
    /// ```
    /// use cc_description::{SectionSpec, TendonLayout};
    /// let mut s = SectionSpec::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap());
    /// s.extension = Some([90.0, 110.0]);
    /// assert_eq!(s.straight().collect::<Vec<_>>(), [0.0, 0.0, 100.0]);
    /// ```
    pub fn straight(&self) -> impl Iterator<Item = f64> + '_ {
        [0.0, 0.0].into_iter().chain(self.extension.map(|_| self.length)).chain(self.twist.map(|_| 0.0))
    }

    /// `true` when the `delta` range spans the whole circle: every bending plane is allowed.
    ///
    /// ```
    /// use cc_description::{SectionSpec, TendonLayout};
    /// let mut s = SectionSpec::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap());
    /// assert!(s.bends_in_every_plane()); // the default [-pi, pi]
    /// s.delta = [2.0, 4.0];
    /// assert!(!s.bends_in_every_plane());
    /// ```
    #[must_use]
    pub fn bends_in_every_plane(&self) -> bool {
        self.delta[1] - self.delta[0] >= std::f64::consts::TAU
    }

    /// How far (rad of bending) the bending vector `(u, v)` lies outside the allowed bending
    /// planes: 0 inside. A `delta` range limits the plane of a *bent* section, modulo `2 pi`
    /// (`[2, 4]` allows 3.5 and -2.78 alike); a straight section has no bending plane and
    /// satisfies every range. In `(u, v)` the allowed set is the wedge of the rays at
    /// `delta_min` and `delta_max`, and this is the distance from it, so a tiny bend is
    /// never far outside.
    ///
    /// ```
    /// use cc_description::{SectionSpec, TendonLayout};
    /// let mut s = SectionSpec::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap());
    /// s.delta = [0.0, 1.0];
    /// assert_eq!(s.plane_excess(0.0, 0.0), 0.0); // straight
    /// assert_eq!(s.plane_excess(0.5, 0.2), 0.0);
    /// assert!((s.plane_excess(0.0, -0.3) - 0.3).abs() < 1e-15); // 0.3 below the ray delta = 0
    /// ```
    #[must_use]
    pub fn plane_excess(&self, u: f64, v: f64) -> f64 {
        if self.bends_in_every_plane() || (u == 0.0 && v == 0.0) {
            return 0.0;
        }
        if self.delta_in_range(v.atan2(u)).is_some() {
            return 0.0;
        }
        let to_ray = |angle: f64| {
            let (s, c) = angle.sin_cos();
            let along = u * c + v * s;
            if along >= 0.0 { (u * s - v * c).abs() } else { u.hypot(v) }
        };
        to_ray(self.delta[0]).min(to_ray(self.delta[1]))
    }

    /// The representation of the bending-plane angle `delta` (rad) inside the `delta` range,
    /// modulo `2 pi`, if it has one.
    ///
    /// ```
    /// use cc_description::{SectionSpec, TendonLayout};
    /// let mut s = SectionSpec::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap());
    /// s.delta = [2.0, 4.0];
    /// assert!((s.delta_in_range(-2.5).unwrap() - (-2.5 + std::f64::consts::TAU)).abs() < 1e-15);
    /// assert_eq!(s.delta_in_range(0.0), None);
    /// ```
    #[must_use]
    pub fn delta_in_range(&self, delta: f64) -> Option<f64> {
        let [lo, hi] = self.delta;
        if self.bends_in_every_plane() {
            return Some(delta);
        }
        let d = lo + (delta - lo).rem_euclid(std::f64::consts::TAU);
        if d <= hi {
            Some(d)
        } else if d - std::f64::consts::TAU >= lo - 1e-12 {
            Some(lo) // within rounding below lo
        } else {
            None
        }
    }

    /// Checks every rule; `path` prefixes the field paths (`links[1]`).
    ///
    /// ```
    /// use cc_description::{SectionSpec, TendonLayout};
    /// let mut s = SectionSpec::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap());
    /// s.delta = [1.0, -1.0];
    /// assert_eq!(s.validate("links[0]").unwrap_err().path, "links[0].delta");
    /// ```
    pub fn validate(&self, path: &str) -> Result<(), DescriptionError> {
        crate::validate::section(self, path).into_iter().next().map_or(Ok(()), Err)
    }
}

/// A rigid pose: a translation (mm) after a rotation (unit quaternion `[w, x, y, z]`).
///
/// ```
/// let p = cc_description::PoseSpec::from_axis_angle([0.0, 0.0, 10.0], [0.0, 0.0, 2.0], std::f64::consts::PI).unwrap();
/// assert!((p.rotation[3] - 1.0).abs() < 1e-15);
/// assert_eq!(p.turn_about_backbone(), Some(std::f64::consts::PI));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseSpec {
    /// Translation (mm).
    pub translation: [f64; 3],
    /// Rotation as a unit quaternion `[w, x, y, z]`.
    pub rotation: [f64; 4],
}

impl Default for PoseSpec {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl PoseSpec {
    /// No motion.
    pub const IDENTITY: Self = Self { translation: [0.0; 3], rotation: [1.0, 0.0, 0.0, 0.0] };

    /// A pure translation (mm).
    ///
    /// ```
    /// assert_eq!(cc_description::PoseSpec::translation([0.0, 0.0, 5.0]).translation[2], 5.0);
    /// ```
    #[must_use]
    pub fn translation(translation: [f64; 3]) -> Self {
        Self { translation, rotation: [1.0, 0.0, 0.0, 0.0] }
    }

    /// A rotation by `angle` rad about `axis` (any non-zero finite length; normalised with a
    /// scaled norm, so `1e-200` and `1e200` axes work) followed by `translation`.
    ///
    /// ```
    /// use cc_description::PoseSpec;
    /// assert!(PoseSpec::from_axis_angle([0.0; 3], [1e200, 0.0, 0.0], 1.0).is_ok());
    /// assert!(PoseSpec::from_axis_angle([0.0; 3], [0.0, 0.0, 0.0], 1.0).is_err());
    /// ```
    pub fn from_axis_angle(translation: [f64; 3], axis: [f64; 3], angle: f64) -> Result<Self, String> {
        let scale = axis.iter().fold(0.0_f64, |m, a| m.max(a.abs()));
        if !(scale.is_finite() && scale > 0.0) {
            return Err(format!("`axis` must be a non-zero finite vector, got {axis:?}"));
        }
        if !angle.is_finite() {
            return Err(format!("`angle` must be finite (rad), got {angle}"));
        }
        let a = axis.map(|v| v / scale);
        let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        let (s, c) = (angle / 2.0).sin_cos();
        let rotation = [c, s * a[0] / n, s * a[1] / n, s * a[2] / n];
        Ok(Self { translation, rotation: Self::unit_rotation(rotation).map_or(rotation, |(r, _)| r) })
    }

    /// `r / |r|` (a scaled norm, so tiny and huge `r` work) and `|r|`; an `r` whose norm is
    /// within 8 ulps of 1 is returned as it is. The result's norm is within that window, so
    /// normalising it again gives the same bits: a rotation written to a robot file reads
    /// back exactly. `None` unless `r` is finite and non-zero.
    ///
    /// ```
    /// use cc_description::PoseSpec;
    /// let (r, n) = PoseSpec::unit_rotation([2.0, 0.0, 0.0, 0.0]).unwrap();
    /// assert_eq!((r, n), ([1.0, 0.0, 0.0, 0.0], 2.0));
    /// let h = 0.5_f64.sqrt();
    /// let (once, _) = PoseSpec::unit_rotation([h, 0.0, 0.0, h]).unwrap();
    /// assert_eq!(PoseSpec::unit_rotation(once).unwrap().0, once);
    /// assert!(PoseSpec::unit_rotation([0.0; 4]).is_none());
    /// ```
    #[must_use]
    pub fn unit_rotation(r: [f64; 4]) -> Option<([f64; 4], f64)> {
        let norm = |r: &[f64; 4]| {
            let scale = r.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            scale * r.iter().map(|v| (v / scale).powi(2)).sum::<f64>().sqrt()
        };
        let n = norm(&r);
        if !(n.is_finite() && n > 0.0) {
            return None;
        }
        // a quaternion that is unit to rounding is kept as it is: dividing by a norm of
        // 1 +- a few ulps would only move its last bits (and do so again on every read)
        if (n - 1.0).abs() <= 8.0 * f64::EPSILON {
            return Some((r, n));
        }
        let unit = r.map(|v| v / n);
        Some((unit, n))
    }

    /// `true` for the identity (exactly).
    ///
    /// ```
    /// assert!(cc_description::PoseSpec::IDENTITY.is_identity());
    /// ```
    #[must_use]
    pub fn is_identity(&self) -> bool {
        *self == Self::IDENTITY
    }

    /// The 8 components `[rw, rx, ry, rz, dw, dx, dy, dz]` of the unit dual quaternion
    /// `x = r + eps t r / 2`.
    ///
    /// ```
    /// let c = cc_description::PoseSpec::translation([2.0, 0.0, 0.0]).components();
    /// assert_eq!(c, [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
    /// ```
    #[must_use]
    pub fn components(&self) -> [f64; 8] {
        let [w, x, y, z] = self.rotation;
        let t = self.translation;
        let v = [x, y, z];
        let cross = [t[1] * v[2] - t[2] * v[1], t[2] * v[0] - t[0] * v[2], t[0] * v[1] - t[1] * v[0]];
        let dot = t[0] * v[0] + t[1] * v[1] + t[2] * v[2];
        [w, x, y, z, -dot / 2.0, (w * t[0] + cross[0]) / 2.0, (w * t[1] + cross[1]) / 2.0, (w * t[2] + cross[2]) / 2.0]
    }

    /// The angle of the turn about the backbone (z) if the pose is such a turn plus a shift
    /// along z, else `None` (tolerances 1e-12 on the rotation, 1e-9 mm on the shift).
    /// Through-routed tendons can cross only such offsets.
    ///
    /// ```
    /// use cc_description::PoseSpec;
    /// assert_eq!(PoseSpec::translation([0.0, 0.0, 20.0]).turn_about_backbone(), Some(0.0));
    /// assert_eq!(PoseSpec::translation([1.0, 0.0, 20.0]).turn_about_backbone(), None);
    /// ```
    #[must_use]
    pub fn turn_about_backbone(&self) -> Option<f64> {
        let [w, x, y, z] = self.rotation;
        let [tx, ty, _] = self.translation;
        (x.abs() <= 1e-12 && y.abs() <= 1e-12 && tx.abs() <= 1e-9 && ty.abs() <= 1e-9).then(|| 2.0 * z.atan2(w))
    }
}

/// One link of a chain: a bending section or a rigid offset.
///
/// ```
/// let l = cc_description::LinkSpec::Offset(cc_description::PoseSpec::translation([0.0, 0.0, 20.0]));
/// assert!(matches!(l, cc_description::LinkSpec::Offset(_)));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum LinkSpec {
    /// A bending section.
    Section(SectionSpec),
    /// A rigid offset (spacer, connector).
    Offset(PoseSpec),
    /// An actuated rigid joint (an insertion stage, a roll joint, an arm's axis).
    Joint(JointSpec),
}

/// A whole robot: `x_tip = base x_1 x_2 ... x_n tool`.
///
/// ```
/// use cc_description::{LinkSpec, PoseSpec, RobotSpec, SectionSpec, TendonLayout};
/// let s = SectionSpec::new("s", 100.0, TendonLayout::evenly_spaced(4, 5.0).unwrap());
/// let robot = RobotSpec { name: "one".into(), base: PoseSpec::IDENTITY, links: vec![LinkSpec::Section(s)], tool: PoseSpec::IDENTITY };
/// assert!(robot.validate().is_empty());
/// assert_eq!(robot.dof(), 2);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RobotSpec {
    /// The robot's name.
    pub name: String,
    /// Base pose (the mounting in the world frame).
    pub base: PoseSpec,
    /// Sections and offsets, base first.
    pub links: Vec<LinkSpec>,
    /// Tool pose (in the last link's tip frame).
    pub tool: PoseSpec,
}

impl RobotSpec {
    /// The sections, base first.
    ///
    /// ```
    /// # use cc_description::*;
    /// let r = RobotSpec { name: "x".into(), base: PoseSpec::IDENTITY, links: vec![], tool: PoseSpec::IDENTITY };
    /// assert_eq!(r.sections().count(), 0);
    /// ```
    pub fn sections(&self) -> impl Iterator<Item = &SectionSpec> + '_ {
        self.links.iter().filter_map(|l| match l {
            LinkSpec::Section(s) => Some(s),
            LinkSpec::Offset(_) | LinkSpec::Joint(_) => None,
        })
    }

    /// The joints, base first.
    ///
    /// ```
    /// # use cc_description::*;
    /// let stage = JointSpec::new("insertion", JointMotion::Prismatic, [0.0, 250.0]);
    /// let r = RobotSpec { name: "x".into(), base: PoseSpec::IDENTITY, links: vec![LinkSpec::Joint(stage)], tool: PoseSpec::IDENTITY };
    /// assert_eq!(r.joints().count(), 1);
    /// assert_eq!(r.dof(), 1);
    /// ```
    pub fn joints(&self) -> impl Iterator<Item = &JointSpec> + '_ {
        self.links.iter().filter_map(|l| match l {
            LinkSpec::Joint(j) => Some(j),
            LinkSpec::Offset(_) | LinkSpec::Section(_) => None,
        })
    }

    /// Number of coordinates.
    ///
    /// ```
    /// # use cc_description::*;
    /// let r = RobotSpec { name: "x".into(), base: PoseSpec::IDENTITY, links: vec![], tool: PoseSpec::IDENTITY };
    /// assert_eq!(r.dof(), 0);
    /// ```
    #[must_use]
    pub fn dof(&self) -> usize {
        self.sections().map(|s| s.layout().dof()).sum::<usize>() + self.joints().count()
    }

    /// Every rule, every error (empty when valid): sections, unique names, at least one
    /// section, unit poses, and offsets crossed by through-routed tendons.
    ///
    /// ```
    /// # use cc_description::*;
    /// let r = RobotSpec { name: "x".into(), base: PoseSpec::IDENTITY, links: vec![], tool: PoseSpec::IDENTITY };
    /// assert_eq!(r.validate()[0].path, "links");
    /// ```
    #[must_use]
    pub fn validate(&self) -> Vec<DescriptionError> {
        crate::validate::robot(self)
    }
}
