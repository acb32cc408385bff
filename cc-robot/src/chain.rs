//! A chain: a base pose, sections and rigid offsets in order, and a tool pose.

use std::borrow::Cow;

use cc_description::{DescriptionError, LinkSpec, PoseSpec, RobotSpec};
use dq_core::{DualQuaternion, Scalar};

use crate::kinematics::check_configuration;
use crate::{ConfigurationSpace, Coordinates, Kinematics, RobotError, Section};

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
}

/// A continuum robot as a runtime chain: `x_tip = x_base x_1 x_2 ... x_n x_tool`.
///
/// Implements [`Kinematics`] (the dual-quaternion model). Built with [`Chain::builder`],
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
#[derive(Debug, Clone, PartialEq)]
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
    base_is_identity: bool,
    tool_is_identity: bool,
}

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
        Ok(PoseSpec { translation: x.translation(), rotation: x.real.to_array() })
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
            })
            .collect();
        let space = ConfigurationSpace::new(&spec);
        let plain_sections = links
            .iter()
            .map(|link| match link {
                Link::Section(s) if s.dof() == 2 => Some((s.coordinates, s.length)),
                _ => None,
            })
            .collect();
        Self {
            plain_sections,
            base: pose(&spec.base),
            tool: pose(&spec.tool),
            base_is_identity: spec.base.is_identity(),
            tool_is_identity: spec.tool.is_identity(),
            links,
            bending_vector_space: space.in_coordinates(crate::Coordinates::BendingVector),
            space,
            spec,
        }
    }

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
            Link::Offset(_) => None,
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

    /// Evaluates the chain with every section read in `coordinates` (its own when `None`),
    /// calling `visit` with the frame after every link. `q` has the right length.
    #[inline]
    pub(crate) fn fold_links<S: Scalar>(
        &self,
        q: &[S],
        coordinates: Option<Coordinates>,
        mut visit: impl FnMut(&Link, &DualQuaternion<S>),
    ) -> DualQuaternion<S> {
        let mut x = self.base.map(S::from_f64);
        let mut first = self.base_is_identity;
        // `Some(arc)` while `x` is exactly that untwisted arc: the next section then
        // composes arc by arc, with the zeros of both
        let mut pending: Option<crate::arc::ArcPose<S>> = None;
        let mut at = 0;
        for link in &self.links {
            match link {
                Link::Section(s) => {
                    let n = s.dof();
                    let qs = &q[at..at + n];
                    let (arc, twist) = s.arc(qs, coordinates.unwrap_or(s.coordinates));
                    // skip the product with an identity base (the usual case)
                    let bent = match (first, pending) {
                        (true, _) => arc.pose(),
                        (false, Some(previous)) => previous.then(&arc),
                        (false, None) => arc.after(&x),
                    };
                    pending = if first && twist.is_none() { Some(arc) } else { None };
                    x = crate::section::twisted(bent, twist);
                    at += n;
                }
                Link::Offset(o) => {
                    x = x * o.map(S::from_f64);
                    pending = None;
                }
            }
            first = false;
            visit(link, &x);
        }
        self.with_tool(x)
    }
}

impl Chain {
    /// `(coordinates, rest length)` of every section of a plain chain (see `plain_pose`).
    pub(crate) fn plain_sections(&self) -> Option<&[(Coordinates, f64)]> {
        self.plain_sections.as_deref()
    }

    /// Whether the base is the identity (its product is skipped).
    pub(crate) fn base_is_identity(&self) -> bool {
        self.base_is_identity
    }

    /// Whether the tool is the identity (its product is skipped).
    pub(crate) fn tool_is_identity(&self) -> bool {
        self.tool_is_identity
    }

    /// [`fold_links`](Self::fold_links) for a chain of plain sections (see
    /// `plain_sections`), with the same products in the same order. Every section read in
    /// bending-vector coordinates if `UV` (as `fold_links` reads them when asked to).
    /// Inlined whole, arcs included, so that the batches' AVX2 copy compiles all of it.
    #[inline(always)]
    fn plain_pose<S: Scalar, const UV: bool>(&self, q: &[S], plain: &[(Coordinates, f64)]) -> DualQuaternion<S> {
        let x = self.compose_plain(
            plain.len(),
            #[inline(always)]
            |k: usize| {
                let (coordinates, length) = plain[k];
                let coordinates = if UV { Coordinates::BendingVector } else { coordinates };
                crate::section::arc_in(coordinates, q[2 * k], q[2 * k + 1], S::from_f64(length))
            },
            |_, _| {},
        );
        self.with_tool(x)
    }

    /// The base followed by the `n` arcs `arc(k)` of a plain chain (the tool not yet):
    /// the first two arc by arc when the base is the identity, then each arc after the
    /// pose so far. `visit(k, x)` sees the pose after the first `k` arcs.
    #[inline(always)]
    pub(crate) fn compose_plain<S: Scalar>(
        &self,
        n: usize,
        arc: impl Fn(usize) -> crate::arc::ArcPose<S>,
        mut visit: impl FnMut(usize, &DualQuaternion<S>),
    ) -> DualQuaternion<S> {
        let (mut x, mut k) = (self.base.map(S::from_f64), 0);
        if self.base_is_identity && n > 0 {
            let first = arc(0);
            x = first.pose();
            visit(1, &x);
            k = 1;
            if n > 1 {
                x = first.then(&arc(1));
                visit(2, &x);
                k = 2;
            }
        }
        while k < n {
            x = arc(k).after(&x);
            k += 1;
            visit(k, &x);
        }
        x
    }

    /// `x` followed by the tool (skipped when it is the identity).
    #[inline(always)]
    pub(crate) fn with_tool<S: Scalar>(&self, x: DualQuaternion<S>) -> DualQuaternion<S> {
        if self.tool_is_identity { x } else { x * self.tool.map(S::from_f64) }
    }
}

impl Kinematics for Chain {
    fn model_name(&self) -> &str {
        "dq"
    }

    fn space(&self) -> &ConfigurationSpace {
        &self.space
    }

    fn bending_vector_space(&self) -> Cow<'_, ConfigurationSpace> {
        Cow::Borrowed(&self.bending_vector_space)
    }

    #[inline(always)]
    fn pose<S: Scalar>(&self, q: &[S]) -> Result<DualQuaternion<S>, RobotError> {
        check_configuration(q, self.space.dof())?;
        Ok(match &self.plain_sections {
            Some(plain) => self.plain_pose::<S, false>(q, plain),
            None => self.fold_links(q, None, |_, _| {}),
        })
    }

    fn has_bending_vector_form(&self) -> bool {
        true
    }

    fn as_chain(&self) -> Option<&Chain> {
        Some(self)
    }

    /// Plain chains (sections of two coordinates, no offsets, up to 16 sections) arc by arc,
    /// from each arc's twist; other chains by forward AD through the chain up to 32
    /// coordinates, section by section (`O(n)`) beyond. No heap on any path.
    fn geometric_jacobian_into(&self, q: &[f64], columns: &mut [[f64; 6]]) -> Result<DualQuaternion<f64>, RobotError> {
        if let Some(x) = self.plain_geometric_into(q, columns, None)? {
            return Ok(x);
        }
        if q.len() > crate::long_chain::SECTIONWISE_DOF {
            self.sectionwise_geometric_into(q, columns)
        } else {
            crate::jacobian::geometric_into(self, q, columns)
        }
    }

    /// As the trait's, but a plain chain (sections of two coordinates, no offsets) takes the
    /// arcs' twists (see `geometric_jacobian_into`).
    #[inline]
    fn geometric_jacobian_fixed<const N: usize>(
        &self,
        q: &[f64; N],
    ) -> Result<(DualQuaternion<f64>, nalgebra::SMatrix<f64, 6, N>), RobotError> {
        let mut m = nalgebra::SMatrix::<f64, 6, N>::zeros();
        match self.plain_geometric_fixed(q, &mut m)? {
            Some(x) => Ok((x, m)),
            None => crate::jacobian::geometric_fixed(self, q),
        }
    }

    /// As [`geometric_jacobian_into`](Self::geometric_jacobian_into), position rows.
    fn position_jacobian_into(&self, q: &[f64], columns: &mut [[f64; 3]]) -> Result<[f64; 3], RobotError> {
        if let Some(p) = self.plain_position_into(q, columns, None)? {
            return Ok(p);
        }
        if q.len() > crate::long_chain::SECTIONWISE_DOF {
            let mut full = vec![[0.0; 6]; columns.len()];
            let x = self.sectionwise_geometric_into(q, &mut full)?;
            for (c, f) in columns.iter_mut().zip(&full) {
                *c = [f[0], f[1], f[2]];
            }
            Ok(x.translation())
        } else {
            crate::jacobian::position_into(self, q, columns)
        }
    }

    /// As [`geometric_jacobian_into`](Self::geometric_jacobian_into), the 8 rows of `d x / d q`.
    fn dual_quaternion_jacobian_into(
        &self,
        q: &[f64],
        columns: &mut [[f64; 8]],
    ) -> Result<DualQuaternion<f64>, RobotError> {
        match self.plain_dual_quaternion_into(q, columns, None)? {
            Some(x) => Ok(x),
            None => crate::jacobian::dual_quaternion_into(self, q, columns),
        }
    }

    #[inline]
    fn pose_bending_vector<S: Scalar>(&self, q: &[S]) -> Result<DualQuaternion<S>, RobotError> {
        check_configuration(q, self.space.dof())?;
        Ok(match &self.plain_sections {
            Some(plain) => self.plain_pose::<S, true>(q, plain),
            None => self.fold_links(q, Some(Coordinates::BendingVector), |_, _| {}),
        })
    }
}
