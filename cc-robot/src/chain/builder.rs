//! Building a chain link by link.

use cc_description::{DescriptionError, LinkSpec, PoseSpec, RobotSpec};
use dq_core::DualQuaternion;

use super::{Chain, Link};
use crate::error::RobotError;
use crate::model::{Joint, Section};

/// Builds a [`Chain`]; [`build`](ChainBuilder::build) validates it.
///
/// ```
/// let b = cc_robot::Chain::builder("empty");
/// assert!(b.build().is_err()); // no sections
/// ```
#[derive(Debug, Clone)]
pub struct ChainBuilder {
    name: String,
    base: DualQuaternion<f64>,
    links: Vec<Link>,
    tool: DualQuaternion<f64>,
}

fn pose_spec(x: &DualQuaternion<f64>, path: &str) -> Result<PoseSpec, RobotError> {
    if x.is_unit(1e-9) {
        // the rotation as a robot file reads it back (see `PoseSpec::unit_rotation`)
        let rotation = x.real.to_array();
        Ok(PoseSpec {
            translation: x.translation(),
            rotation: PoseSpec::unit_rotation(rotation).map_or(rotation, |(r, _)| r),
        })
    } else {
        Err(DescriptionError::new(
            path,
            format!("must be a rigid motion (unit dual quaternion), deviation {:e}", x.unit_deviation()),
        )
        .into())
    }
}

impl ChainBuilder {
    /// Sets the base pose (the robot's mounting in the world frame).
    ///
    /// ```
    /// let b = cc_robot::Chain::builder("r").base(dq_core::DualQuaternion::from_translation([0.0, 0.0, 100.0]));
    /// # let _ = b;
    /// ```
    #[must_use]
    pub fn base(mut self, base: DualQuaternion<f64>) -> Self {
        self.base = base;
        self
    }

    /// Appends a section.
    ///
    /// ```
    /// # use cc_robot::*;
    /// let s = Section::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap()).unwrap();
    /// assert!(Chain::builder("r").section(s).build().is_ok());
    /// ```
    #[must_use]
    pub fn section(mut self, section: Section) -> Self {
        self.links.push(Link::Section(section));
        self
    }

    /// Appends a rigid offset.
    ///
    /// ```
    /// # use cc_robot::*;
    /// let s = Section::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap()).unwrap();
    /// let r = Chain::builder("r").section(s)
    ///     .offset(dq_core::DualQuaternion::from_translation([0.0, 0.0, 10.0])).build().unwrap();
    /// assert_eq!(r.position(&[0.0, 0.0]).unwrap()[2], 110.0);
    /// ```
    #[must_use]
    pub fn offset(mut self, offset: DualQuaternion<f64>) -> Self {
        self.links.push(Link::Offset(offset));
        self
    }

    /// Appends an actuated rigid joint.
    ///
    /// ```
    /// # use cc_robot::*;
    /// use cc_description::{JointMotion, JointSpec};
    /// let stage = Joint::new(JointSpec::new("insertion", JointMotion::Prismatic, [0.0, 250.0])).unwrap();
    /// let s = Section::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap()).unwrap();
    /// let r = Chain::builder("r").joint(stage).section(s).build().unwrap();
    /// assert_eq!(r.position(&[30.0, 0.0, 0.0]).unwrap()[2], 130.0);
    /// ```
    #[must_use]
    pub fn joint(mut self, joint: Joint) -> Self {
        self.links.push(Link::Joint(joint));
        self
    }

    /// Appends any link.
    ///
    /// ```
    /// let b = cc_robot::Chain::builder("r").link(cc_robot::Link::Offset(Default::default()));
    /// assert!(b.build().is_err()); // a zero dual quaternion is no rigid offset
    /// ```
    #[must_use]
    pub fn link(mut self, link: Link) -> Self {
        self.links.push(link);
        self
    }

    /// Sets the tool pose (the end effector in the last section's tip frame).
    ///
    /// ```
    /// let b = cc_robot::Chain::builder("r").tool(dq_core::DualQuaternion::from_translation([0.0, 0.0, 5.0]));
    /// # let _ = b;
    /// ```
    #[must_use]
    pub fn tool(mut self, tool: DualQuaternion<f64>) -> Self {
        self.tool = tool;
        self
    }

    /// Validates and builds, with every rule of the description: at least one section,
    /// unique section names, rigid base, offsets and tool (unit to 1e-9), and offsets that
    /// through-routed tendons can follow.
    ///
    /// ```
    /// # use cc_robot::*;
    /// let s = Section::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap()).unwrap();
    /// let e = Chain::builder("r").section(s.clone()).section(s).build().unwrap_err();
    /// assert!(e.to_string().contains("links[1].name"));
    /// ```
    pub fn build(self) -> Result<Chain, RobotError> {
        let mut links = Vec::with_capacity(self.links.len());
        for (i, link) in self.links.iter().enumerate() {
            links.push(match link {
                Link::Section(s) => LinkSpec::Section(s.spec().clone()),
                Link::Offset(x) => LinkSpec::Offset(pose_spec(x, &format!("links[{i}]"))?),
                Link::Joint(j) => LinkSpec::Joint(j.spec().clone()),
            });
        }
        Chain::from_spec(RobotSpec {
            name: self.name,
            base: pose_spec(&self.base, "base")?,
            links,
            tool: pose_spec(&self.tool, "tool")?,
        })
    }
}

impl Chain {
    /// Starts a chain with an identity base and tool.
    ///
    /// ```
    /// let b = cc_robot::Chain::builder("my robot");
    /// # let _ = b;
    /// ```
    #[must_use]
    pub fn builder(name: impl Into<String>) -> ChainBuilder {
        ChainBuilder {
            name: name.into(),
            base: DualQuaternion::identity(),
            links: Vec::new(),
            tool: DualQuaternion::identity(),
        }
    }
}
