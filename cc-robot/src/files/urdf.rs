//! URDF import: the rigid joints of a URDF file, from a base link to a tip link, as links of
//! the one description.
//!
//! A URDF joint is `T(xyz) R(rpy)` (its `<origin>`, metres and radians, `R = Rz(yaw)
//! Ry(pitch) Rx(roll)`) followed by the motion along its `<axis>` (default `1 0 0`, normalised
//! as URDF's readers do). Each joint on the path becomes one link:
//!
//! | URDF `type` | link |
//! |---|---|
//! | `revolute` | a revolute joint, `limits = [lower, upper]` (rad; `<limit>` is required) |
//! | `continuous` | a revolute joint within `[-4 pi, 4 pi]`, the widest span a joint may have |
//! | `prismatic` | a prismatic joint, `limits` in mm (`<limit>` is required) |
//! | `fixed` | a rigid offset |
//! | `floating`, `planar` | refused: they are not one coordinate |
//!
//! Lengths are converted from metres to mm on the file's decimal digits (the decimal point
//! moved three places, then rounded once: `0.3` becomes exactly `300`). A joint with `<mimic>` is refused (its
//! coordinate is not free). `<link>` contents (visual, collision, inertial) and every other
//! element (`<transmission>`, `<gazebo>`, `<material>`) are not read; no joint is ignored. An
//! error names the element and its line.
//!
//! ```
//! let urdf = r#"<robot name="arm">
//!   <link name="base"/> <link name="upper"/>
//!   <joint name="shoulder" type="revolute">
//!     <parent link="base"/> <child link="upper"/>
//!     <origin xyz="0 0 0.3" rpy="0 0 0"/> <axis xyz="0 0 1"/>
//!     <limit lower="-2" upper="2"/>
//!   </joint>
//! </robot>"#;
//! let arm = cc_robot::Chain::from_urdf_str(urdf, None, "upper").unwrap();
//! assert_eq!(arm.spec().links.len(), 1); // one joint, its origin 300 mm up
//! let p = cc_robot::Kinematics::position(&arm, &[1.0]).unwrap();
//! assert!(p[0].abs() < 1e-12 && (p[2] - 300.0).abs() < 1e-12);
//! ```

use std::collections::HashMap;
use std::f64::consts::PI;
use std::path::Path;

use cc_description::{JointMotion, JointPlacement, JointSpec, LinkSpec, PoseSpec, RobotSpec};
use roxmltree::{Document, Node};

use crate::chain::Chain;
use crate::error::RobotError;

/// Millimetres per metre as a power of ten: URDF is in metres, this library in mm.
const MM_PER_M: i32 = 3;

/// The joints of a URDF file on the path from a base link to a tip link.
///
/// ```
/// let urdf = r#"<robot name="r"><link name="a"/><link name="b"/>
///   <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint></robot>"#;
/// let path = cc_robot::urdf::UrdfChain::parse(urdf, "<text>", None, "b").unwrap();
/// assert_eq!((path.name.as_str(), path.links.len()), ("r", 1));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct UrdfChain {
    /// The robot's `name` attribute.
    pub name: String,
    /// One link per joint on the path, base first.
    pub links: Vec<LinkSpec>,
}

/// An error at a node of the file.
fn at(doc: &Document<'_>, node: Node<'_, '_>, file: &str, message: impl Into<String>) -> RobotError {
    let line = doc.text_pos_at(node.range().start).row as usize;
    RobotError::Urdf { file: file.to_owned(), line, message: message.into() }
}

/// A child element of `node` by tag name, at most once.
fn child<'a, 'input>(
    doc: &Document<'_>,
    node: Node<'a, 'input>,
    tag: &str,
    file: &str,
) -> Result<Option<Node<'a, 'input>>, RobotError> {
    let mut found = node.children().filter(|c| c.has_tag_name(tag));
    let first = found.next();
    if let Some(second) = found.next() {
        return Err(at(doc, second, file, format!("<{tag}> is given twice in <{}>", node.tag_name().name())));
    }
    Ok(first)
}

/// The number a decimal `word` stands for times `10^shift`, rounded once: `0.3` metres is
/// `300` mm exactly, where `0.3 * 1000.0` is `300.00000000000006`.
fn decimal(word: &str, shift: i32) -> Option<f64> {
    let (mantissa, exponent) = match word.find(['e', 'E']) {
        Some(i) => (&word[..i], word[i + 1..].parse::<i32>().ok()?),
        None => (word, 0),
    };
    format!("{mantissa}e{}", exponent.checked_add(shift)?).parse().ok()
}

/// The `N` numbers of attribute `key` (`default` when absent), times `10^shift`.
fn numbers<const N: usize>(
    doc: &Document<'_>,
    node: Node<'_, '_>,
    (key, shift): (&str, i32),
    default: Option<[f64; N]>,
    file: &str,
) -> Result<[f64; N], RobotError> {
    let tag = node.tag_name().name();
    let Some(text) = node.attribute(key) else {
        return default.ok_or_else(|| at(doc, node, file, format!("<{tag}> needs its `{key}` attribute")));
    };
    let bad = || at(doc, node, file, format!("<{tag} {key}=\"{text}\">: expected {N} finite numbers"));
    let mut out = [0.0; N];
    let mut words = text.split_whitespace();
    for slot in &mut out {
        let x = decimal(words.next().ok_or_else(bad)?, shift).ok_or_else(bad)?;
        if !x.is_finite() {
            return Err(bad());
        }
        *slot = x;
    }
    if words.next().is_some() {
        return Err(bad());
    }
    Ok(out)
}

/// The rotation `Rz(yaw) Ry(pitch) Rx(roll)` as a unit quaternion `[w, x, y, z]`.
fn rpy_quaternion([roll, pitch, yaw]: [f64; 3]) -> [f64; 4] {
    let ((sr, cr), (sp, cp), (sy, cy)) = ((roll / 2.0).sin_cos(), (pitch / 2.0).sin_cos(), (yaw / 2.0).sin_cos());
    [cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy]
}

/// A joint's `<origin>` in mm (identity when absent).
fn origin(doc: &Document<'_>, joint: Node<'_, '_>, file: &str) -> Result<PoseSpec, RobotError> {
    let Some(o) = child(doc, joint, "origin", file)? else { return Ok(PoseSpec::IDENTITY) };
    let xyz = numbers::<3>(doc, o, ("xyz", MM_PER_M), Some([0.0; 3]), file)?;
    let rpy = numbers::<3>(doc, o, ("rpy", 0), Some([0.0; 3]), file)?;
    Ok(PoseSpec { translation: xyz, rotation: rpy_quaternion(rpy) })
}

/// One joint of the file, parsed but not yet placed on a path.
struct Parsed<'a, 'input> {
    node: Node<'a, 'input>,
    name: &'input str,
    parent: &'input str,
}

/// A joint's link of the description.
fn link(doc: &Document<'_>, joint: Node<'_, '_>, name: &str, file: &str) -> Result<LinkSpec, RobotError> {
    let kind = joint.attribute("type").ok_or_else(|| at(doc, joint, file, format!("joint `{name}` needs a `type`")))?;
    if let Some(m) = child(doc, joint, "mimic", file)? {
        return Err(at(
            doc,
            m,
            file,
            format!(
                "joint `{name}` mimics another joint: a mimic joint has no coordinate of its own and is not supported"
            ),
        ));
    }
    let pose = origin(doc, joint, file)?;
    let motion = match kind {
        "fixed" => return Ok(LinkSpec::Offset(pose)),
        "revolute" | "continuous" => JointMotion::Revolute,
        "prismatic" => JointMotion::Prismatic,
        "floating" | "planar" => {
            return Err(at(
                doc,
                joint,
                file,
                format!(
                    "joint `{name}` is {kind}: only revolute, continuous, prismatic and fixed joints (one coordinate \
                     or none) are supported"
                ),
            ));
        }
        other => {
            return Err(at(
                doc,
                joint,
                file,
                format!("joint `{name}` has type `{other}`; allowed: revolute, continuous, prismatic, fixed"),
            ));
        }
    };
    let axis_node = child(doc, joint, "axis", file)?;
    let axis = match axis_node {
        Some(a) => numbers::<3>(doc, a, ("xyz", 0), Some([1.0, 0.0, 0.0]), file)?,
        None => [1.0, 0.0, 0.0],
    };
    let norm = axis.iter().map(|v| v * v).sum::<f64>().sqrt();
    if norm == 0.0 {
        return Err(at(doc, axis_node.unwrap_or(joint), file, format!("joint `{name}` has a zero axis")));
    }
    let axis = axis.map(|v| v / norm);
    let limits = if kind == "continuous" {
        [-4.0 * PI, 4.0 * PI]
    } else {
        let l = child(doc, joint, "limit", file)?.ok_or_else(|| {
            at(doc, joint, file, format!("{kind} joint `{name}` needs <limit lower=\"..\" upper=\"..\">"))
        })?;
        // URDF's defaults: lower and upper are 0 when not given
        let shift = if motion == JointMotion::Prismatic { MM_PER_M } else { 0 };
        let [lower] = numbers::<1>(doc, l, ("lower", shift), Some([0.0]), file)?;
        let [upper] = numbers::<1>(doc, l, ("upper", shift), Some([0.0]), file)?;
        [lower, upper]
    };
    let spec = JointSpec::new(name, motion, limits).with_placement(JointPlacement::Origin { origin: pose, axis });
    spec.validate("joint").map_err(|e| at(doc, joint, file, format!("joint `{name}`: {}", e.message)))?;
    Ok(LinkSpec::Joint(spec))
}

/// `names` as a short list for messages.
fn listing(mut names: Vec<&str>) -> String {
    names.sort_unstable();
    let more = names.len().saturating_sub(12);
    names.truncate(12);
    let mut text = names.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ");
    if more > 0 {
        text.push_str(&format!(" and {more} more"));
    }
    text
}

impl UrdfChain {
    /// Parses URDF text (`file` names it in errors) and takes the joints from `base_link`
    /// (the tree's root when `None`) to `tip_link`.
    ///
    /// # Errors
    ///
    /// [`RobotError::Urdf`] with the line: XML that does not parse, a root that is not
    /// `<robot>`, a joint without its name, type, parent or child, a link named twice or not
    /// at all, a link with two parents, a mimic, floating or planar joint on the path, limits
    /// the description refuses, or a `tip_link` that does not descend from `base_link`.
    ///
    /// ```
    /// let e = cc_robot::urdf::UrdfChain::parse("<robot name='r'><link name='a'/></robot>", "x.urdf", None, "b");
    /// assert_eq!(e.unwrap_err().to_string(), "x.urdf:1: no link `b` (tip_link); the links are `a`");
    /// ```
    pub fn parse(text: &str, file: &str, base_link: Option<&str>, tip_link: &str) -> Result<Self, RobotError> {
        let doc = Document::parse(text).map_err(|e| RobotError::Urdf {
            file: file.to_owned(),
            line: e.pos().row as usize,
            message: format!("not valid XML: {e}"),
        })?;
        let robot = doc.root_element();
        if !robot.has_tag_name("robot") {
            return Err(at(
                &doc,
                robot,
                file,
                format!("the root element is <{}>, not <robot>", robot.tag_name().name()),
            ));
        }
        let name = robot.attribute("name").unwrap_or("urdf robot").to_owned();
        let mut links: HashMap<&str, Node<'_, '_>> = HashMap::new();
        for l in robot.children().filter(|c| c.has_tag_name("link")) {
            let n = l.attribute("name").ok_or_else(|| at(&doc, l, file, "<link> needs a `name`"))?;
            if links.insert(n, l).is_some() {
                return Err(at(&doc, l, file, format!("link `{n}` is declared twice")));
            }
        }
        // each child link's joint to its parent
        let mut up: HashMap<&str, Parsed<'_, '_>> = HashMap::new();
        for j in robot.children().filter(|c| c.has_tag_name("joint")) {
            let jname = j.attribute("name").ok_or_else(|| at(&doc, j, file, "<joint> needs a `name`"))?;
            let end = |tag: &str| -> Result<&str, RobotError> {
                let node = child(&doc, j, tag, file)?
                    .ok_or_else(|| at(&doc, j, file, format!("joint `{jname}` needs <{tag} link=\"..\">")))?;
                let l =
                    node.attribute("link").ok_or_else(|| at(&doc, node, file, format!("<{tag}> needs a `link`")))?;
                if !links.contains_key(l) {
                    return Err(at(&doc, node, file, format!("joint `{jname}`: no link `{l}` is declared")));
                }
                Ok(l)
            };
            let (parent, child_link) = (end("parent")?, end("child")?);
            if let Some(other) = up.get(child_link) {
                return Err(at(
                    &doc,
                    j,
                    file,
                    format!(
                        "link `{child_link}` has two parent joints, `{}` and `{jname}`: a URDF is a tree",
                        other.name
                    ),
                ));
            }
            up.insert(child_link, Parsed { node: j, name: jname, parent });
        }
        let names = || listing(links.keys().copied().collect());
        if !links.contains_key(tip_link) {
            return Err(at(&doc, robot, file, format!("no link `{tip_link}` (tip_link); the links are {}", names())));
        }
        if let Some(b) = base_link.filter(|b| !links.contains_key(b)) {
            return Err(at(&doc, robot, file, format!("no link `{b}` (base_link); the links are {}", names())));
        }
        // walk from the tip to the base (or the root)
        let mut path = Vec::new();
        let mut here = tip_link;
        while Some(here) != base_link {
            let Some(joint) = up.get(here) else { break };
            if path.len() > up.len() {
                return Err(at(&doc, joint.node, file, format!("the joints above link `{tip_link}` form a loop")));
            }
            path.push(joint);
            here = joint.parent;
        }
        if let Some(b) = base_link.filter(|b| *b != here) {
            return Err(at(
                &doc,
                robot,
                file,
                format!("link `{tip_link}` does not descend from base_link `{b}`: its root is `{here}`"),
            ));
        }
        let links = path.iter().rev().map(|j| link(&doc, j.node, j.name, file)).collect::<Result<_, _>>()?;
        Ok(Self { name, links })
    }
}

impl UrdfChain {
    /// The chain of these joints alone (identity base and tool).
    fn into_chain(self) -> Result<Chain, RobotError> {
        Chain::from_spec(RobotSpec {
            name: self.name,
            base: PoseSpec::IDENTITY,
            links: self.links,
            tool: PoseSpec::IDENTITY,
        })
    }
}

impl Chain {
    /// A chain of the joints of URDF text from `base_link` (the root when `None`) to
    /// `tip_link` (see [`urdf`](crate::urdf)); errors name `<text>` and the line.
    ///
    /// ```
    /// let e = cc_robot::Chain::from_urdf_str("<robot name='r'>", None, "tip").unwrap_err();
    /// assert!(e.to_string().starts_with("<text>:1: not valid XML"));
    /// ```
    pub fn from_urdf_str(text: &str, base_link: Option<&str>, tip_link: &str) -> Result<Self, RobotError> {
        UrdfChain::parse(text, "<text>", base_link, tip_link)?.into_chain()
    }

    /// A chain of the joints of the URDF file at `path` from `base_link` (the root when
    /// `None`) to `tip_link`, the file read as robot files are (at most 1 MiB).
    ///
    /// ```
    /// let panda = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/urdf/panda.urdf");
    /// let arm = cc_robot::Chain::from_urdf(panda, None, "panda_link8").unwrap();
    /// assert_eq!(cc_robot::Kinematics::dof(&arm), 7);
    /// ```
    pub fn from_urdf(path: impl AsRef<Path>, base_link: Option<&str>, tip_link: &str) -> Result<Self, RobotError> {
        let path = path.as_ref();
        let text = super::limited_read::read_limited(path)?;
        UrdfChain::parse(&text, &path.display().to_string(), base_link, tip_link)?.into_chain()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn metres_become_the_decimal_in_mm() {
        assert_eq!(decimal("0.3", 3), Some(300.0));
        assert_eq!(decimal("2.7518e-02", 3), Some(27.518));
        assert_eq!(decimal("-0.0825", 3), Some(-82.5));
        assert_eq!(decimal("1E2", 3), Some(1e5));
        for bad in ["", "e3", "1e", "x", "1.2.3", "1e99999999999"] {
            assert_eq!(decimal(bad, 3), None, "{bad}");
        }
        assert_eq!(decimal("nan", 0), None);
    }

    #[test]
    fn rpy_is_yaw_after_pitch_after_roll() {
        use dq_core::Quaternion;
        let q = |a: [f64; 4]| Quaternion::new(a[0], a[1], a[2], a[3]);
        let (r, p, y) = (0.3, -0.7, 1.9);
        let axis = |i: usize, t: f64| {
            let mut v = [(t / 2.0).cos(), 0.0, 0.0, 0.0];
            v[i + 1] = (t / 2.0).sin();
            q(v)
        };
        let expected = axis(2, y) * axis(1, p) * axis(0, r);
        let got = q(rpy_quaternion([r, p, y]));
        for (a, b) in [(got.w, expected.w), (got.x, expected.x), (got.y, expected.y), (got.z, expected.z)] {
            assert!((a - b).abs() < 1e-15, "{got:?} {expected:?}");
        }
    }
}
