//! A chain: a base pose, sections and rigid offsets in order, and a tool pose.

use std::borrow::Cow;

use dq_core::{DualQuaternion, Scalar};

use crate::kinematics::check_configuration;
use crate::{CoordinateKind, Coordinates, Kinematics, RobotError, Section};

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
/// loaded from a TOML robot file ([`Chain::from_toml`]), or taken from
/// [`presets`](crate::presets).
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
    name: String,
    base: DualQuaternion<f64>,
    links: Vec<Link>,
    tool: DualQuaternion<f64>,
    dof: usize,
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

    /// Validates and builds: at least one section, valid sections, unit base, offsets and
    /// tool poses (to 1e-9), unique section names.
    ///
    /// ```
    /// # use cc_robot::*;
    /// let s = Section::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap()).unwrap();
    /// let e = Chain::builder("r").section(s.clone()).section(s).build().unwrap_err();
    /// assert!(e.to_string().contains("name"));
    /// ```
    pub fn build(self) -> Result<Chain, RobotError> {
        let mut dof = 0;
        let mut names: Vec<&str> = Vec::new();
        check_rigid(&self.base, "base")?;
        check_rigid(&self.tool, "tool")?;
        for (i, link) in self.links.iter().enumerate() {
            match link {
                Link::Section(s) => {
                    s.validate(&format!("links[{i}]"))?;
                    if names.contains(&s.name.as_str()) {
                        return Err(RobotError::invalid(
                            format!("links[{i}].name"),
                            format!("section name {:?} is used twice; names must be unique", s.name),
                        ));
                    }
                    names.push(&s.name);
                    dof += s.dof();
                }
                Link::Offset(x) => check_rigid(x, &format!("links[{i}]"))?,
            }
        }
        if dof == 0 {
            return Err(RobotError::invalid("links", "a robot needs at least one section"));
        }
        Ok(Chain { name: self.name, base: self.base, links: self.links, tool: self.tool, dof })
    }
}

fn check_rigid(x: &DualQuaternion<f64>, field: &str) -> Result<(), RobotError> {
    if x.is_unit(1e-9) {
        Ok(())
    } else {
        Err(RobotError::invalid(
            field,
            format!("must be a rigid motion (unit dual quaternion), deviation {:e}", x.unit_deviation()),
        ))
    }
}

impl Chain {
    /// A chain of already validated sections with identity base and tool (for presets).
    pub(crate) fn from_valid_sections(name: &str, sections: Vec<Section>) -> Self {
        let links = sections.into_iter().map(Link::Section).collect();
        Self::from_validated_parts(name, DualQuaternion::identity(), links, DualQuaternion::identity())
    }

    /// A chain from validated parts (presets, macro expansions).
    pub(crate) fn from_validated_parts(
        name: &str,
        base: DualQuaternion<f64>,
        links: Vec<Link>,
        tool: DualQuaternion<f64>,
    ) -> Self {
        let dof = links.iter().map(|l| if let Link::Section(s) = l { s.dof() } else { 0 }).sum();
        Self { name: name.to_owned(), base, links, tool, dof }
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
        &self.name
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

    /// Each section with the index of its first coordinate in `q`.
    ///
    /// ```
    /// let starts: Vec<usize> = cc_robot::presets::paper_robot().sections_with_offsets().map(|(i, _)| i).collect();
    /// assert_eq!(starts, [0, 2]);
    /// ```
    pub fn sections_with_offsets(&self) -> impl Iterator<Item = (usize, &Section)> + '_ {
        let mut start = 0;
        self.sections().map(move |s| {
            let at = start;
            start += s.dof();
            (at, s)
        })
    }

    /// The same robot with every section in the given coordinates.
    ///
    /// ```
    /// use cc_robot::{Coordinates, CoordinateKind, presets};
    /// let uv = presets::paper_robot().with_coordinates(Coordinates::BendingVector);
    /// assert_eq!(uv.coordinate_kinds()[0], CoordinateKind::U { section: 0 });
    /// ```
    #[must_use]
    pub fn with_coordinates(&self, coordinates: Coordinates) -> Self {
        let mut c = self.clone();
        for link in &mut c.links {
            if let Link::Section(s) = link {
                s.coordinates = coordinates;
            }
        }
        c
    }

    /// The meaning of every coordinate, in order.
    ///
    /// ```
    /// assert_eq!(cc_robot::presets::paper_robot().coordinate_kinds().len(), 4);
    /// ```
    #[must_use]
    pub fn coordinate_kinds(&self) -> Vec<CoordinateKind> {
        self.sections().enumerate().flat_map(|(i, s)| s.coordinate_kinds(i)).collect()
    }

    /// Labels of the coordinates (`phi1, delta1, ...`).
    ///
    /// ```
    /// assert_eq!(cc_robot::presets::paper_robot().coordinate_labels()[2], "phi2");
    /// ```
    #[must_use]
    pub fn coordinate_labels(&self) -> Vec<String> {
        self.coordinate_kinds().into_iter().map(CoordinateKind::label).collect()
    }

    /// Box limits of every coordinate (see [`Section::limits`]).
    ///
    /// ```
    /// assert_eq!(cc_robot::presets::paper_robot().limits().len(), 4);
    /// ```
    #[must_use]
    pub fn limits(&self) -> Vec<[f64; 2]> {
        self.sections().flat_map(Section::limits).collect()
    }

    /// The straight configuration: no bending, no twist, rest lengths.
    ///
    /// ```
    /// assert_eq!(cc_robot::presets::paper_robot().straight_configuration(), vec![0.0; 4]);
    /// ```
    #[must_use]
    pub fn straight_configuration(&self) -> Vec<f64> {
        self.sections().flat_map(|s| s.from_bending_vector(0.0, 0.0, s.length, 0.0)).collect()
    }

    /// Converts a configuration of this chain into the same configuration in `coordinates`
    /// (the coordinates of `self.with_coordinates(coordinates)`).
    ///
    /// ```
    /// use cc_robot::{Coordinates, presets};
    /// let robot = presets::paper_robot();
    /// let uv = robot.convert_configuration(&[2.0, 0.0, 0.0, 0.0], Coordinates::BendingVector).unwrap();
    /// assert_eq!(uv, vec![2.0, 0.0, 0.0, 0.0]);
    /// ```
    pub fn convert_configuration(&self, q: &[f64], coordinates: Coordinates) -> Result<Vec<f64>, RobotError> {
        self.convert_configuration_to(q, &self.with_coordinates(coordinates))
    }

    /// Converts a configuration of this chain into the coordinates of `target`, a chain of
    /// the same sections in possibly other coordinates (section by section).
    ///
    /// ```
    /// use cc_robot::{Coordinates, presets};
    /// let robot = presets::paper_robot();
    /// let uv = robot.with_coordinates(Coordinates::BendingVector);
    /// let q = uv.convert_configuration_to(&[0.0, -1.0, 0.5, 0.0], &robot).unwrap();
    /// assert!((q[0] - 1.0).abs() < 1e-15 && (q[2] - 0.5).abs() < 1e-15);
    /// assert!(robot.convert_configuration_to(&[0.0; 4], &presets::paper_robot().with_coordinates(Coordinates::PhiDelta)).is_ok());
    /// ```
    pub fn convert_configuration_to(&self, q: &[f64], target: &Chain) -> Result<Vec<f64>, RobotError> {
        check_configuration(q, self.dof)?;
        let same = self.sections().count() == target.sections().count()
            && self.sections().zip(target.sections()).all(|(a, b)| a.dof() == b.dof() && a.length == b.length);
        if !same {
            return Err(RobotError::invalid("target chain", "must have the same sections as the source chain"));
        }
        Ok(self
            .sections_with_offsets()
            .zip(target.sections())
            .flat_map(|((at, s), t)| {
                let qs = &q[at..at + s.dof()];
                let (u, v, length) = s.bending_vector(qs);
                t.from_bending_vector(u, v, length, s.twist_of(qs))
            })
            .collect())
    }

    /// Brings `phi-delta` coordinates to their canonical range: `phi >= 0` (a negative
    /// `phi` is the same arc as `(-phi, delta + pi)`) and `delta` in `(-pi, pi]`.
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// let mut q = [-0.5, 0.0, 0.2, 4.0];
    /// robot.canonicalize(&mut q);
    /// assert!((q[0] - 0.5).abs() < 1e-15 && (q[1] - std::f64::consts::PI).abs() < 1e-15);
    /// assert!((q[3] - (4.0 - std::f64::consts::TAU)).abs() < 1e-15);
    /// ```
    pub fn canonicalize(&self, q: &mut [f64]) {
        if q.len() != self.dof {
            return;
        }
        for (at, s) in self.sections_with_offsets() {
            if s.coordinates == Coordinates::PhiDelta {
                if q[at] < 0.0 {
                    q[at] = -q[at];
                    q[at + 1] += std::f64::consts::PI;
                }
                q[at + 1] = wrap_angle(q[at + 1]);
                if q[at] == 0.0 {
                    q[at + 1] = 0.0;
                }
            }
        }
    }

    /// Checks `q` against the limits (to 1e-12); the error names the first coordinate outside.
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// assert!(robot.check_limits(&[0.1, 0.0, 0.2, 0.0]).is_ok());
    /// assert!(robot.check_limits(&[2.0, 0.0, 0.2, 0.0]).unwrap_err().to_string().contains("phi1"));
    /// ```
    pub fn check_limits(&self, q: &[f64]) -> Result<(), RobotError> {
        check_configuration(q, self.dof)?;
        let tol = 1e-12;
        let labels = self.coordinate_labels();
        for (i, (v, [lo, hi])) in q.iter().zip(self.limits()).enumerate() {
            if *v < lo - tol || *v > hi + tol {
                return Err(RobotError::invalid(labels[i].clone(), format!("{v} is outside its limits [{lo}, {hi}]")));
            }
        }
        for (k, (at, s)) in self.sections_with_offsets().enumerate() {
            let (u, v, _) = s.bending_vector(&q[at..]);
            let phi = u.hypot(v);
            if phi > s.max_bending + tol {
                return Err(RobotError::invalid(
                    format!("section {}", k + 1),
                    format!("bending angle {phi} rad exceeds max_bending {} rad", s.max_bending),
                ));
            }
        }
        Ok(())
    }

    /// Evaluates the chain, calling `visit` with the frame after every link.
    #[inline]
    pub(crate) fn fold_links<S: Scalar>(
        &self,
        q: &[S],
        mut visit: impl FnMut(&Link, &DualQuaternion<S>),
    ) -> DualQuaternion<S> {
        let identity = DualQuaternion::identity();
        let mut x = self.base.map(S::from_f64);
        let mut first = self.base == identity;
        let mut at = 0;
        for link in &self.links {
            match link {
                Link::Section(s) => {
                    let qs = &q[at..at + s.dof()];
                    // skip the product with an identity base (the usual case)
                    x = if first { s.pose(qs) } else { s.pose_after(&x, qs) };
                    at += s.dof();
                }
                Link::Offset(o) => x = x * o.map(S::from_f64),
            }
            first = false;
            visit(link, &x);
        }
        if self.tool == identity { x } else { x * self.tool.map(S::from_f64) }
    }
}

/// Wraps an angle into `(-pi, pi]`.
#[must_use]
pub(crate) fn wrap_angle(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let w = a - TAU * ((a + PI) / TAU).floor();
    if w <= -PI { w + TAU } else { w }
}

impl Kinematics for Chain {
    fn dof(&self) -> usize {
        self.dof
    }

    fn model_name(&self) -> &str {
        "dq"
    }

    #[inline]
    fn pose<S: Scalar>(&self, q: &[S]) -> Result<DualQuaternion<S>, RobotError> {
        check_configuration(q, self.dof)?;
        Ok(self.fold_links(q, |_, _| {}))
    }

    fn description(&self) -> Cow<'_, Chain> {
        Cow::Borrowed(self)
    }

    fn bending_vector_model(&self) -> Option<Chain> {
        Some(self.with_coordinates(Coordinates::BendingVector))
    }
}
