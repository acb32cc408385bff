//! Robot files: a TOML description of any chain (serde), and its validation.
//!
//! ```toml
//! name = "three sections"
//! coordinates = "uv"                 # default for every section: "phi-delta" or "uv"
//!
//! [base]                             # optional; also [tool]
//! translation = [0.0, 0.0, 100.0]    # mm
//! axis = [0.0, 0.0, 1.0]             # rotation as axis + angle (rad) ...
//! angle = 0.0                        # ... or rotation = [w, x, y, z]
//!
//! [[links]]
//! kind = "section"
//! name = "proximal"
//! length = 200.0                     # rest arc length, mm
//! max_bending = 1.5707963267948966   # rad (default pi/2)
//! delta_range = [-3.141592653589793, 3.141592653589793]  # rad (default)
//! extension = [180.0, 220.0]         # optional: the arc length becomes a coordinate
//! twist = [-0.5, 0.5]                # optional: twist about the backbone, rad
//! tendons = { count = 3, radius = 8.0, routing = "through", max_travel = 20.0 }
//!
//! [[links]]
//! kind = "offset"                    # a rigid spacer
//! translation = [0.0, 0.0, 15.0]
//! ```

use std::f64::consts::{FRAC_PI_2, PI};

use dq_core::{DualQuaternion, Quaternion};
use serde::{Deserialize, Serialize};

use crate::{Chain, Coordinates, Link, RobotError, Routing, Section, TendonLayout};

/// A pose in a robot file.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PoseSpec {
    /// Translation (mm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub translation: Option<[f64; 3]>,
    /// Rotation as a unit quaternion `[w, x, y, z]`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotation: Option<[f64; 4]>,
    /// Rotation axis (normalised on load), with `angle`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub axis: Option<[f64; 3]>,
    /// Rotation angle (rad), with `axis`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub angle: Option<f64>,
}

/// Tendons in a robot file: `count` (even spacing) or explicit `angles`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TendonSpec {
    /// Number of evenly spaced tendons, the first on the x axis.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub count: Option<usize>,
    /// Explicit tendon angles (rad).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub angles: Option<Vec<f64>>,
    /// Radius (mm).
    pub radius: f64,
    /// `per-section` (default) or `through`.
    #[serde(default)]
    pub routing: Routing,
    /// Travel limit of every tendon (mm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_travel: Option<f64>,
}

/// A section in a robot file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionSpec {
    /// Name (unique).
    pub name: String,
    /// Rest arc length (mm).
    pub length: f64,
    /// Coordinates of this section (default: the file's `coordinates`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coordinates: Option<Coordinates>,
    /// Largest bending angle (rad), default pi/2.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_bending: Option<f64>,
    /// Bending-plane range (rad), default [-pi, pi].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub delta_range: Option<[f64; 2]>,
    /// Arc-length range (mm) of an extensible section.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub extension: Option<[f64; 2]>,
    /// Twist range (rad) of a twisting section.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub twist: Option<[f64; 2]>,
    /// The tendons.
    pub tendons: TendonSpec,
}

/// One link in a robot file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum LinkSpec {
    /// A bending section.
    Section(SectionSpec),
    /// A rigid offset.
    Offset(PoseSpec),
}

/// A whole robot file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotFile {
    /// The robot's name.
    pub name: String,
    /// Default coordinates of the sections (default `phi-delta`).
    #[serde(default)]
    pub coordinates: Coordinates,
    /// Base pose.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub base: Option<PoseSpec>,
    /// Tool pose.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tool: Option<PoseSpec>,
    /// Sections and offsets, base first.
    pub links: Vec<LinkSpec>,
}

impl PoseSpec {
    fn to_pose(&self, field: &str) -> Result<DualQuaternion<f64>, RobotError> {
        let t = self.translation.unwrap_or([0.0; 3]);
        if t.iter().any(|v| !v.is_finite()) {
            return Err(RobotError::invalid(format!("{field}.translation"), "must be finite (mm)"));
        }
        let r = match (self.rotation, self.axis, self.angle) {
            (Some(_), Some(_), _) | (Some(_), _, Some(_)) => {
                return Err(RobotError::invalid(field, "give either `rotation` or `axis` + `angle`, not both"));
            }
            (Some(q), None, None) => {
                let q = Quaternion::from_array(q);
                if (q.norm() - 1.0).abs() > 1e-6 {
                    return Err(RobotError::invalid(
                        format!("{field}.rotation"),
                        format!("must be a unit quaternion [w, x, y, z] (norm 1 to 1e-6), norm is {}", q.norm()),
                    ));
                }
                q.try_normalize().map_err(|e| RobotError::invalid(format!("{field}.rotation"), e.to_string()))?
            }
            (None, Some(axis), Some(angle)) => {
                let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
                if !(n > 0.0 && n.is_finite() && angle.is_finite()) {
                    return Err(RobotError::invalid(
                        format!("{field}.axis"),
                        "needs a non-zero finite axis and a finite angle",
                    ));
                }
                Quaternion::from_axis_angle(axis.map(|a| a / n), angle)
            }
            (None, Some(_), None) => {
                return Err(RobotError::invalid(format!("{field}.angle"), "`axis` needs `angle` (rad)"));
            }
            (None, None, Some(_)) => return Err(RobotError::invalid(format!("{field}.axis"), "`angle` needs `axis`")),
            (None, None, None) => Quaternion::identity(),
        };
        Ok(DualQuaternion::from_rotation_translation(r, t))
    }

    fn from_pose(x: &DualQuaternion<f64>) -> Option<Self> {
        if *x == DualQuaternion::identity() {
            return None;
        }
        let t = x.translation();
        let r = x.real;
        Some(Self {
            translation: (t != [0.0; 3]).then_some(t),
            rotation: (r != Quaternion::identity()).then_some(r.to_array()),
            axis: None,
            angle: None,
        })
    }
}

impl RobotFile {
    /// Parses and validates a robot file; errors name the offending key (with its line for
    /// syntax and unknown keys).
    ///
    /// ```
    /// let e = cc_robot::RobotFile::parse("name = 'x'\nlinks = []\nbogus = 1").unwrap_err();
    /// assert!(e.to_string().contains("bogus"));
    /// ```
    pub fn parse(text: &str) -> Result<Self, RobotError> {
        toml::from_str(text).map_err(|e| RobotError::File(e.to_string().trim_end().replace('\n', " ")))
    }

    /// Builds the chain, validating every value.
    ///
    /// ```
    /// let f = cc_robot::RobotFile::parse(r#"
    /// name = "one"
    /// [[links]]
    /// kind = "section"
    /// name = "s"
    /// length = -5.0
    /// tendons = { count = 4, radius = 10.0 }
    /// "#).unwrap();
    /// assert!(f.to_chain().unwrap_err().to_string().contains("links[0].length"));
    /// ```
    pub fn to_chain(&self) -> Result<Chain, RobotError> {
        let mut b = Chain::builder(self.name.clone());
        if let Some(p) = &self.base {
            b = b.base(p.to_pose("base")?);
        }
        if let Some(p) = &self.tool {
            b = b.tool(p.to_pose("tool")?);
        }
        for (i, link) in self.links.iter().enumerate() {
            let field = format!("links[{i}]");
            b = b.link(match link {
                LinkSpec::Offset(p) => Link::Offset(p.to_pose(&field)?),
                LinkSpec::Section(s) => Link::Section(s.to_section(&field, self.coordinates)?),
            });
        }
        b.build()
    }

    /// The file describing `chain`.
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// let file = cc_robot::RobotFile::from_chain(&robot);
    /// assert_eq!(file.to_chain().unwrap(), robot);
    /// ```
    #[must_use]
    pub fn from_chain(chain: &Chain) -> Self {
        let links = chain
            .links()
            .iter()
            .map(|l| match l {
                Link::Offset(x) => LinkSpec::Offset(PoseSpec::from_pose(x).unwrap_or_default()),
                Link::Section(s) => LinkSpec::Section(SectionSpec {
                    name: s.name.clone(),
                    length: s.length,
                    coordinates: Some(s.coordinates),
                    max_bending: Some(s.max_bending),
                    delta_range: Some(s.delta_range),
                    extension: s.extension,
                    twist: s.twist,
                    tendons: TendonSpec {
                        count: None,
                        angles: Some(s.tendons.angles.clone()),
                        radius: s.tendons.radius,
                        routing: s.tendons.routing,
                        max_travel: s.tendons.max_travel,
                    },
                }),
            })
            .collect();
        Self {
            name: chain.name().to_owned(),
            coordinates: Coordinates::PhiDelta,
            base: PoseSpec::from_pose(chain.base()),
            tool: PoseSpec::from_pose(chain.tool()),
            links,
        }
    }

    /// As TOML text.
    ///
    /// ```
    /// let text = cc_robot::RobotFile::from_chain(&cc_robot::presets::paper_robot()).to_toml().unwrap();
    /// assert!(text.contains("length = 480.0"));
    /// ```
    pub fn to_toml(&self) -> Result<String, RobotError> {
        toml::to_string(self).map_err(|e| RobotError::File(e.to_string()))
    }
}

impl SectionSpec {
    fn to_section(&self, field: &str, default: Coordinates) -> Result<Section, RobotError> {
        let t = &self.tendons;
        let angles = match (t.count, &t.angles) {
            (Some(_), Some(_)) => {
                return Err(RobotError::invalid(
                    format!("{field}.tendons"),
                    "give either `count` or `angles`, not both",
                ));
            }
            (Some(n), None) => (0..n).map(|j| j as f64 * std::f64::consts::TAU / n as f64).collect(),
            (None, Some(a)) => a.clone(),
            (None, None) => {
                return Err(RobotError::invalid(
                    format!("{field}.tendons"),
                    "needs `count` (even spacing) or `angles` (rad)",
                ));
            }
        };
        let section = Section {
            name: self.name.clone(),
            length: self.length,
            coordinates: self.coordinates.unwrap_or(default),
            max_bending: self.max_bending.unwrap_or(FRAC_PI_2),
            delta_range: self.delta_range.unwrap_or([-PI, PI]),
            extension: self.extension,
            twist: self.twist,
            tendons: TendonLayout { angles, radius: t.radius, routing: t.routing, max_travel: t.max_travel },
        };
        section.validate(field)?;
        Ok(section)
    }
}

impl Chain {
    /// Loads a chain from robot-file text (see [`RobotFile`]).
    ///
    /// ```
    /// let text = cc_robot::RobotFile::from_chain(&cc_robot::presets::paper_robot()).to_toml().unwrap();
    /// assert_eq!(cc_robot::Chain::from_toml(&text).unwrap().dof(), 4);
    /// # use cc_robot::Kinematics;
    /// ```
    pub fn from_toml(text: &str) -> Result<Self, RobotError> {
        RobotFile::parse(text)?.to_chain()
    }

    /// Loads a chain from a robot file on disk.
    ///
    /// ```
    /// assert!(cc_robot::Chain::from_file("/no/such/file.toml").is_err());
    /// ```
    pub fn from_file(path: impl AsRef<std::path::Path>) -> Result<Self, RobotError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path)
            .map_err(|e| RobotError::File(format!("cannot read {}: {e}", path.display())))?;
        Self::from_toml(&text)
    }
}
