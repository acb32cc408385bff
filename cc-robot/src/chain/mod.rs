//! A chain: a base pose, sections and rigid offsets in order, and a tool pose.
//!
//! Owns [`Chain`] and [`Link`] (the dual-quaternion model's data, built from a validated
//! description and holding its configuration space), [`ChainBuilder`], the composition of
//! the links into poses (`compose`: the general fold and the plain-chain path that the
//! batches compile twice), and the geometry along the backbone, generic over the scalar:
//! points, tip lines (`backbone`) and frames at any arc fraction (`frames`).
//!
//! May use: `space`, `model` and `error`. The [`Kinematics`](crate::Kinematics) trait sits
//! above: it is implemented for chains in `kinematics`, on top of what this folder composes.

use cc_description::{LinkSpec, PoseSpec, RobotSpec};
use dq_core::DualQuaternion;

use crate::error::RobotError;
use crate::model::{Coordinates, Joint, Section};
use crate::space::ConfigurationSpace;

mod backbone;
mod builder;
mod compose;
mod frames;
mod link_frames;

pub use backbone::{BackbonePoint, MAX_BACKBONE_POINTS};
pub use builder::ChainBuilder;
pub use frames::BackboneFrame;
pub use link_frames::{LinkFrame, LinkKind};

/// One element of a chain.
///
/// ```
/// use cc_robot::Link;
/// let spacer = Link::Offset(dq_core::DualQuaternion::from_translation([0.0, 0.0, 20.0]));
/// assert!(matches!(spacer, Link::Offset(_)));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum Link {
    /// A bending section.
    Section(Section),
    /// A rigid offset (spacer, connector) between sections.
    Offset(DualQuaternion<f64>),
    /// An actuated rigid joint (one coordinate).
    Joint(Joint),
}

/// A continuum robot as a runtime chain: `x_tip = x_base x_1 x_2 ... x_n x_tool`.
///
/// Implements [`Kinematics`](crate::Kinematics) (the dual-quaternion model). Built with [`Chain::builder`],
/// from a description ([`Chain::from_spec`]), loaded from a TOML robot file
/// ([`Chain::from_toml`]), or taken from [`presets`](crate::presets).
///
/// ```
/// use cc_robot::{Chain, Kinematics, Section, TendonLayout};
/// let tendons = TendonLayout::evenly_spaced(4, 10.0).unwrap();
/// let robot = Chain::builder("two sections")
///     .section(Section::new("proximal", 480.0, tendons.clone()).unwrap())
///     .section(Section::new("distal", 480.0, tendons).unwrap())
///     .build()
///     .unwrap();
/// assert_eq!(robot.position(&[0.0; 4]).unwrap(), [0.0, 0.0, 960.0]);
/// ```
///
/// Two chains are equal (`==`) when they are the same robot: the same base, links (with
/// their coordinates' and sections' names) and tool. The robot's own [`name`](Self::name) is
/// a label and is not compared, so a macro robot `Catheter` equals the preset `catheter`:
///
/// ```
/// use cc_robot::{examples::Catheter, presets};
/// assert_eq!(Catheter.to_chain(), presets::catheter());
/// assert_ne!(Catheter.to_chain().name(), presets::catheter().name());
/// ```
#[derive(Debug, Clone)]
pub struct Chain {
    spec: RobotSpec,
    base: DualQuaternion<f64>,
    links: Vec<Link>,
    tool: DualQuaternion<f64>,
    space: ConfigurationSpace,
    /// `space` with every section in `(u, v)`, built once for the solvers.
    bending_vector_space: ConfigurationSpace,
    /// `(coordinates, rest length)` of every section when the chain has only sections of
    /// two coordinates (no offsets, extensions or twists): `pose` then composes the arcs
    /// without interpreting the links.
    plain_sections: Option<Vec<(Coordinates, f64)>>,
    /// A plain chain of two sections in the same coordinates from an identity base (the
    /// paper robot's shape, and most tendon-driven robots'): `pose` composes its two arcs
    /// with every size and kind known at compile time.
    two_sections: Option<TwoSections>,
    base_is_identity: bool,
    tool_is_identity: bool,
}

impl PartialEq for Chain {
    fn eq(&self, other: &Self) -> bool {
        // everything else is built from the description
        let (a, b) = (&self.spec, &other.spec);
        a.base == b.base && a.links == b.links && a.tool == b.tool
    }
}

/// See [`Chain::two_sections`]: the two sections' shared coordinates and rest lengths.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct TwoSections {
    pub(crate) coordinates: Coordinates,
    pub(crate) lengths: [f64; 2],
}

impl Chain {
    /// A chain from a description, validated.
    ///
    /// ```
    /// let spec = cc_robot::presets::paper_robot().spec().clone();
    /// assert_eq!(cc_robot::Chain::from_spec(spec).unwrap(), cc_robot::presets::paper_robot());
    /// ```
    pub fn from_spec(spec: RobotSpec) -> Result<Self, RobotError> {
        if let Some(e) = spec.validate().into_iter().next() {
            return Err(e.into());
        }
        Ok(Self::from_valid_spec(spec))
    }

    /// A chain from a description that passed validation (presets, macro expansions).
    pub(crate) fn from_valid_spec(spec: RobotSpec) -> Self {
        let pose = |p: &PoseSpec| DualQuaternion::from_array(p.components());
        let links: Vec<Link> = spec
            .links
            .iter()
            .map(|l| match l {
                LinkSpec::Section(s) => Link::Section(Section::from_valid(s.clone())),
                LinkSpec::Offset(p) => Link::Offset(pose(p)),
                LinkSpec::Joint(j) => Link::Joint(Joint::from_valid(j.clone())),
            })
            .collect();
        let space = ConfigurationSpace::new(&spec);
        let plain_sections: Option<Vec<(Coordinates, f64)>> = links
            .iter()
            .map(|link| match link {
                Link::Section(s) if s.dof() == 2 => Some((s.coordinates, s.length)),
                _ => None,
            })
            .collect();
        let two_sections = match plain_sections.as_deref() {
            Some(&[(c0, l0), (c1, l1)]) if c0 == c1 && spec.base.is_identity() => {
                Some(TwoSections { coordinates: c0, lengths: [l0, l1] })
            }
            _ => None,
        };
        Self {
            plain_sections,
            two_sections,
            base: pose(&spec.base),
            tool: pose(&spec.tool),
            base_is_identity: spec.base.is_identity(),
            tool_is_identity: spec.tool.is_identity(),
            links,
            bending_vector_space: space.in_coordinates(Coordinates::BendingVector),
            space,
            spec,
        }
    }

    /// The configuration space (the trait's `space`, for this folder and `kinematics`).
    pub(crate) fn configuration_space(&self) -> &ConfigurationSpace {
        &self.space
    }

    /// The configuration space with every section in `(u, v)`, built once for the solvers.
    pub(crate) fn configuration_space_uv(&self) -> &ConfigurationSpace {
        &self.bending_vector_space
    }

    /// The robot's name.
    ///
    /// ```
    /// assert_eq!(cc_robot::presets::paper_robot().name(), "paper");
    /// ```
    #[must_use]
    pub fn name(&self) -> &str {
        &self.spec.name
    }

    /// The description the chain was built from.
    ///
    /// ```
    /// assert_eq!(cc_robot::presets::paper_robot().spec().links.len(), 2);
    /// ```
    #[must_use]
    pub fn spec(&self) -> &RobotSpec {
        &self.spec
    }

    /// The base pose.
    ///
    /// ```
    /// assert!(cc_robot::presets::paper_robot().base().is_unit(0.0));
    /// ```
    #[must_use]
    pub fn base(&self) -> &DualQuaternion<f64> {
        &self.base
    }

    /// The tool pose.
    ///
    /// ```
    /// assert!(cc_robot::presets::paper_robot().tool().is_unit(0.0));
    /// ```
    #[must_use]
    pub fn tool(&self) -> &DualQuaternion<f64> {
        &self.tool
    }

    /// The links, base first.
    ///
    /// ```
    /// assert_eq!(cc_robot::presets::paper_robot().links().len(), 2);
    /// ```
    #[must_use]
    pub fn links(&self) -> &[Link] {
        &self.links
    }

    /// The sections, base first.
    ///
    /// ```
    /// assert_eq!(cc_robot::presets::paper_robot().sections().count(), 2);
    /// ```
    pub fn sections(&self) -> impl Iterator<Item = &Section> + '_ {
        self.links.iter().filter_map(|l| match l {
            Link::Section(s) => Some(s),
            Link::Offset(_) | Link::Joint(_) => None,
        })
    }

    /// The same robot with every section in the given coordinates.
    ///
    /// ```
    /// use cc_robot::{Coordinates, Kinematics, presets};
    /// let uv = presets::paper_robot().with_coordinates(Coordinates::BendingVector);
    /// assert_eq!(uv.space().labels()[0], "u1");
    /// ```
    #[must_use]
    pub fn with_coordinates(&self, coordinates: Coordinates) -> Self {
        let mut spec = self.spec.clone();
        for link in &mut spec.links {
            if let LinkSpec::Section(s) = link {
                s.coordinates = coordinates;
            }
        }
        Self::from_valid_spec(spec)
    }

    /// Converts a configuration of this chain into the same configuration in `coordinates`.
    ///
    /// ```
    /// use cc_robot::{Coordinates, presets};
    /// let uv = presets::paper_robot().convert_configuration(&[2.0, 0.0, 0.0, 0.0], Coordinates::BendingVector).unwrap();
    /// assert_eq!(uv, vec![2.0, 0.0, 0.0, 0.0]);
    /// ```
    pub fn convert_configuration(&self, q: &[f64], coordinates: Coordinates) -> Result<Vec<f64>, RobotError> {
        self.space.convert(q, &self.space.in_coordinates(coordinates))
    }
}

/// A test chain of `n` plain sections (`200 + 50 k` mm, three tendons), each in
/// `coordinates`, or phi-delta and (u, v) in turn when `None`; with a turned and shifted base
/// and tool when `framed`. The fast paths' tests share it.
#[cfg(test)]
pub(crate) fn plain_test_chain(n: usize, coordinates: Option<Coordinates>, framed: bool) -> Chain {
    let frame = |angle: f64| {
        DualQuaternion::from_rotation_translation(
            dq_core::Quaternion::from_axis_angle([0.6, 0.8, 0.0], angle),
            [10.0, -20.0, 30.0],
        )
    };
    let mut b = Chain::builder("plain");
    if framed {
        b = b.base(frame(0.7)).tool(frame(-0.4));
    }
    for k in 0..n {
        let layout = cc_description::TendonLayout::evenly_spaced(3, 8.0).unwrap();
        let alternating = if k % 2 == 1 { Coordinates::BendingVector } else { Coordinates::PhiDelta };
        let section = Section::new(format!("s{k}"), 200.0 + 50.0 * k as f64, layout).unwrap();
        b = b.section(section.with_coordinates(coordinates.unwrap_or(alternating)));
    }
    b.build().unwrap()
}
