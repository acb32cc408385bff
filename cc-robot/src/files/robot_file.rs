//! TOML robot files: the `continuum_robot!` body in TOML, the same keys, words and values.
//!
//! ```toml
//! name = "Snake"
//! [base]                             # optional, also [tool]
//! translation = [0.0, 0.0, 10.0]     # mm
//!
//! [[links]]
//! kind = "section"
//! name = "proximal"
//! length = 300.0                     # rest arc length, mm
//! tendons = 4                        # a count (evenly spaced) or a list of angles
//! radius = 9.0                       # mm
//! max_bending = "pi / 2"             # rad; numbers may be arithmetic of pi, or "30 deg"
//! delta = ["-pi", "pi"]              # rad (the default)
//!
//! [[links]]
//! kind = "offset"                    # a rigid spacer
//! translation = [0.0, 0.0, 20.0]
//! axis = [0.0, 0.0, 1.0]             # rotation as axis + angle, or rotation = [w, x, y, z]
//! angle = "30 deg"
//!
//! [[links]]
//! kind = "section"
//! name = "distal"
//! length = 120.0
//! tendons = [0.0, "2 * pi / 3", "4 * pi / 3"]
//! radius = 6.0
//! routing = "through"                # or "per_section" (the default)
//! coordinates = "uv"                 # or "phi_delta" (the default)
//! extension = [100.0, 140.0]         # the arc length becomes a coordinate, mm
//! max_travel = 15.0                  # mm, for constrained IK
//! ```
//!
//! A link `kind = "urdf"` (keys `file`, relative to the robot file's folder, or to the
//! working directory for text; `base_link`, optional; `tip_link`) stands for the joints of a
//! URDF file on the path between the two links (see [`urdf`](crate::urdf)); sections may
//! follow. A joint may carry an `origin = { translation = [...], rotation = [...] }` (or
//! `axis` + `angle`), the fixed pose before its motion, as the expanded URDF joints do.
//!
//! Every rule is the description's ([`cc_description`]); an error names the field and the
//! line of the offending value.

use std::fmt::Write as _;
use std::ops::Range;
use std::path::Path;

use cc_description::{LinkSpec, PoseSpec, RawEntry, RawItem, RawRobot, RawValue, RobotSpec, interpret};
use toml::de::{DeTable, DeValue};

use crate::chain::Chain;
use crate::error::RobotError;

type Loc = Range<usize>;

fn raw_value(v: &DeValue<'_>, at: Loc) -> RawValue<Loc> {
    match v {
        DeValue::String(s) => RawValue::Text(s.to_string(), at),
        DeValue::Integer(i) => {
            let digits: String = i.as_str().chars().filter(|c| *c != '_').collect();
            let digits = digits.trim_start_matches("0x").trim_start_matches("0o").trim_start_matches("0b");
            match i64::from_str_radix(digits, i.radix()) {
                #[allow(clippy::cast_precision_loss)] // exact: at most 2^53
                Ok(n) if n.unsigned_abs() <= 1 << 53 => RawValue::Number(n as f64, at),
                // beyond 2^53 a float would round it: the digits, so that messages quote it
                Ok(n) => RawValue::Text(n.to_string(), at),
                Err(_) => RawValue::Other("an integer too large for a number of mm or rad", at),
            }
        }
        DeValue::Float(f) => {
            let text: String = f.as_str().chars().filter(|c| *c != '_').collect();
            match text.parse::<f64>() {
                Ok(x) => RawValue::Number(x, at),
                Err(_) => RawValue::Other("a float it cannot read", at),
            }
        }
        DeValue::Boolean(_) => RawValue::Other("a boolean", at),
        DeValue::Datetime(_) => RawValue::Other("a date", at),
        DeValue::Array(a) => RawValue::List(a.iter().map(|x| raw_value(x.get_ref(), x.span())).collect(), at),
        DeValue::Table(t) => RawValue::Table(entries(t), at),
    }
}

fn entries(t: &DeTable<'_>) -> Vec<RawEntry<Loc>> {
    t.iter().map(|(k, v)| RawEntry::new(k.get_ref().to_string(), raw_value(v.get_ref(), v.span()))).collect()
}

fn item(kind: &str, v: &DeValue<'_>, at: Loc) -> RawItem<Loc> {
    match v.as_table() {
        Some(t) => RawItem::new(kind, at, entries(t)),
        None => RawItem::new(kind, at.clone(), vec![RawEntry::new("(a table)", RawValue::Other("not a table", at))]),
    }
}

/// Where a robot file's text came from: its name in errors, and the folder its URDF links'
/// paths are relative to.
struct Source<'a> {
    text: &'a str,
    file: &'a str,
    dir: &'a Path,
}

impl Source<'_> {
    fn error(&self, at: &Loc, path: String, message: String) -> RobotError {
        let error = cc_description::DescriptionError::new(path, message);
        RobotError::RobotFile { file: self.file.to_owned(), line: line_of(self.text, at.start), error }
    }
}

/// The raw items of a description link (a URDF joint), located at the `urdf` link.
fn raw_link(link: &LinkSpec, at: &Loc) -> RawItem<Loc> {
    let n = |x: f64| RawValue::Number(x, at.clone());
    let list = |xs: &[f64]| RawValue::List(xs.iter().map(|x| n(*x)).collect(), at.clone());
    let pose = |p: &PoseSpec| {
        vec![RawEntry::new("translation", list(&p.translation)), RawEntry::new("rotation", list(&p.rotation))]
    };
    match link {
        LinkSpec::Joint(j) => {
            let mut entries = vec![
                RawEntry::new("name", RawValue::Text(j.name.clone(), at.clone())),
                RawEntry::new("motion", RawValue::Text(j.motion.word().to_owned(), at.clone())),
                RawEntry::new("limits", list(&j.limits)),
            ];
            if let cc_description::JointPlacement::Origin { origin, axis } = &j.placement {
                entries.push(RawEntry::new("axis", list(axis)));
                entries.push(RawEntry::new("origin", RawValue::Table(pose(origin), at.clone())));
            }
            RawItem::new("joint", at.clone(), entries)
        }
        LinkSpec::Offset(p) => RawItem::new("offset", at.clone(), pose(p)),
        // the URDF reader makes joints and offsets only
        LinkSpec::Section(_) => RawItem::new("offset", at.clone(), Vec::new()),
    }
}

/// A `kind = "urdf"` link: the joints of `file` (relative to the robot file's folder) from
/// `base_link` (its root when not given) to `tip_link`.
fn urdf_items(t: &DeTable<'_>, at: &Loc, index: usize, src: &Source<'_>) -> Result<Vec<RawItem<Loc>>, RobotError> {
    let path = format!("links[{index}]");
    let (mut file, mut base, mut tip) = (None, None, None);
    for (key, value) in t {
        let (v, span) = (value.get_ref(), value.span());
        let slot = match key.get_ref().as_ref() {
            "kind" => continue,
            "file" => &mut file,
            "base_link" => &mut base,
            "tip_link" => &mut tip,
            other => {
                return Err(src.error(
                    &key.span(),
                    format!("{path}.{other}"),
                    format!("unknown key `{other}` in `urdf`; allowed: file, base_link, tip_link"),
                ));
            }
        };
        match v.as_str() {
            Some(text) => *slot = Some(text.to_owned()),
            None => {
                return Err(src.error(&span, format!("{path}.{}", key.get_ref()), "must be text".to_owned()));
            }
        }
    }
    let need = |v: Option<String>, key: &str, what: &str| {
        v.ok_or_else(|| src.error(at, format!("{path}.{key}"), format!("a `urdf` link needs `{key}` ({what})")))
    };
    let file = need(file, "file", "the URDF file's path, relative to this robot file")?;
    let tip = need(tip, "tip_link", "the URDF link where the chain ends")?;
    let urdf = src.dir.join(&file);
    let text = read_limited(&urdf)?;
    let chain = super::urdf::UrdfChain::parse(&text, &urdf.display().to_string(), base.as_deref(), &tip)?;
    Ok(chain.links.iter().map(|l| raw_link(l, at)).collect())
}

fn raw_robot(top: &DeTable<'_>, src: &Source<'_>) -> Result<RawRobot<Loc>, RobotError> {
    let mut raw = RawRobot { name: None, items: Vec::new(), extra: Vec::new() };
    let (mut base, mut links, mut tool) = (None, Vec::new(), None);
    for (key, value) in top {
        let (v, at) = (value.get_ref(), value.span());
        match key.get_ref().as_ref() {
            "name" => match v.as_str() {
                Some(n) => raw.name = Some((n.to_owned(), at)),
                None => raw.extra.push(RawEntry::new("name (must be text)", raw_value(v, at))),
            },
            "base" => base = Some(item("base", v, at)),
            "tool" => tool = Some(item("tool", v, at)),
            "links" => match v.as_array() {
                Some(a) => {
                    for l in a.iter() {
                        let kind_value = l.get_ref().get("kind");
                        let kind = kind_value.and_then(|k| k.get_ref().as_str()).unwrap_or("(no `kind`)");
                        if let (Some(t), Some(k)) = (l.get_ref().as_table(), kind_value.filter(|_| kind == "urdf")) {
                            links.extend(urdf_items(t, &k.span(), links.len(), src)?);
                            continue;
                        }
                        let mut it = item(kind, l.get_ref(), kind_value.map_or(l.span(), |k| k.span()));
                        it.entries.retain(|e| e.key != "kind");
                        links.push(it);
                    }
                }
                None => raw.extra.push(RawEntry::new("links (must be [[links]] tables)", raw_value(v, at))),
            },
            other => raw.extra.push(RawEntry::new(other, raw_value(v, at))),
        }
    }
    raw.items.extend(base);
    raw.items.extend(links);
    raw.items.extend(tool);
    Ok(raw)
}

fn line_of(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())].iter().filter(|b| **b == b'\n').count() + 1
}

/// Reads robot-file text; `file` names it in errors, `dir` is the folder of its URDF paths.
fn load(text: &str, file: &str, dir: &Path) -> Result<Chain, RobotError> {
    let table = DeTable::parse(text).map_err(|e| RobotError::Toml { file: file.to_owned(), source: e })?;
    let raw = raw_robot(table.get_ref(), &Source { text, file, dir })?;
    let (spec, locations) = interpret(&raw);
    match spec {
        Ok(spec) => Ok(Chain::from_valid_spec(spec)),
        Err(errors) => {
            let error = errors.into_iter().next().unwrap_or_else(|| {
                cc_description::DescriptionError::new("robot file", "is not a valid robot description")
            });
            let line = locations.of_error(&error).map_or(1, |at| line_of(text, at.start));
            Err(RobotError::RobotFile { file: file.to_owned(), line, error })
        }
    }
}

fn number(x: f64) -> String {
    format!("{x:?}")
}

fn numbers(xs: &[f64]) -> String {
    format!("[{}]", xs.iter().map(|x| number(*x)).collect::<Vec<_>>().join(", "))
}

fn text(s: &str) -> String {
    toml::Value::String(s.to_owned()).to_string()
}

fn pose_lines(out: &mut String, p: &PoseSpec) {
    if p.translation != [0.0; 3] {
        let _ = writeln!(out, "translation = {}", numbers(&p.translation));
    }
    if p.rotation != [1.0, 0.0, 0.0, 0.0] {
        let _ = writeln!(out, "rotation = {}", numbers(&p.rotation));
    }
}

/// The robot file of a description (numbers written so that they read back exactly).
fn write(spec: &RobotSpec) -> String {
    let mut out = format!("name = {}\n", text(&spec.name));
    for (header, p) in [("base", &spec.base), ("tool", &spec.tool)] {
        if !p.is_identity() {
            let _ = writeln!(out, "\n[{header}]");
            pose_lines(&mut out, p);
        }
    }
    for link in &spec.links {
        out.push_str("\n[[links]]\n");
        match link {
            LinkSpec::Offset(p) => {
                out.push_str("kind = \"offset\"\n");
                pose_lines(&mut out, p);
            }
            LinkSpec::Joint(j) => {
                let _ = writeln!(out, "kind = \"joint\"\nname = {}\nmotion = \"{}\"", text(&j.name), j.motion.word());
                let _ = writeln!(out, "limits = {}", numbers(&j.limits));
                match &j.placement {
                    cc_description::JointPlacement::Axis(a) => {
                        let _ = writeln!(out, "axis = {}", numbers(a));
                    }
                    cc_description::JointPlacement::Origin { origin, axis } => {
                        let _ = writeln!(out, "axis = {}", numbers(axis));
                        let _ = writeln!(
                            out,
                            "origin = {{ translation = {}, rotation = {} }}",
                            numbers(&origin.translation),
                            numbers(&origin.rotation)
                        );
                    }
                    cc_description::JointPlacement::Dh(row) | cc_description::JointPlacement::ModifiedDh(row) => {
                        let convention = j.placement.convention().unwrap_or("dh");
                        let _ = writeln!(out, "convention = \"{convention}\"");
                        for (key, v) in [("theta", row.theta), ("d", row.d), ("a", row.a), ("alpha", row.alpha)] {
                            let _ = writeln!(out, "{key} = {}", number(v));
                        }
                    }
                }
            }
            LinkSpec::Section(s) => {
                let _ = writeln!(out, "kind = \"section\"\nname = {}\nlength = {}", text(&s.name), number(s.length));
                let _ =
                    writeln!(out, "tendons = {}\nradius = {}", numbers(&s.tendons.angles), number(s.tendons.radius));
                let _ = writeln!(
                    out,
                    "routing = \"{}\"\ncoordinates = \"{}\"",
                    s.tendons.routing.word(),
                    s.coordinates.word()
                );
                let _ = writeln!(out, "max_bending = {}\ndelta = {}", number(s.max_bending), numbers(&s.delta));
                if let Some(r) = s.extension {
                    let _ = writeln!(out, "extension = {}", numbers(&r));
                }
                if let Some(r) = s.twist {
                    let _ = writeln!(out, "twist = {}", numbers(&r));
                }
                if let Some(m) = s.tendons.max_travel {
                    let _ = writeln!(out, "max_travel = {}", number(m));
                }
                if let Some(m) = &s.mechanics {
                    let _ = writeln!(
                        out,
                        "youngs_modulus = {}\nshear_modulus = {}\nbackbone_radius = {}",
                        number(m.youngs_modulus),
                        number(m.shear_modulus),
                        number(m.backbone_radius)
                    );
                    if m.backbone_inner_radius > 0.0 {
                        let _ = writeln!(out, "backbone_inner_radius = {}", number(m.backbone_inner_radius));
                    }
                    let _ = writeln!(out, "disks = {}", m.disks);
                    if let Some(rho) = m.density {
                        let _ = writeln!(out, "density = {}", number(rho));
                    }
                    if m.tendon_compliance != 0.0 {
                        let _ = writeln!(out, "tendon_compliance = {}", number(m.tendon_compliance));
                    }
                    if m.pretension != 0.0 {
                        let _ = writeln!(out, "pretension = {}", number(m.pretension));
                    }
                    if m.motor_distance != 0.0 {
                        let _ = writeln!(out, "motor_distance = {}", number(m.motor_distance));
                    }
                }
            }
        }
    }
    out
}

pub use super::limited_read::MAX_FILE_BYTES;
use super::limited_read::read_limited;

impl Chain {
    /// Loads a chain from robot-file text (see [`robot_file`](crate::robot_file)).
    ///
    /// ```
    /// let e = cc_robot::Chain::from_toml("name = 'x'\n[[links]]\nkind = 'section'\nname = 's'\nlength = -5.0\ntendons = 4\nradius = 10.0").unwrap_err();
    /// assert_eq!(e.to_string(), "<text>:5: links[0].length: must be a positive number of mm, got -5");
    /// ```
    pub fn from_toml(text: &str) -> Result<Self, RobotError> {
        load(text, "<text>", Path::new("."))
    }

    /// Loads a chain from a robot file on disk, of at most [`MAX_FILE_BYTES`] (a larger
    /// file, or an endless one such as `/dev/zero`, is refused after reading that much).
    ///
    /// ```
    /// let e = cc_robot::Chain::from_file("/no/such/file.toml").unwrap_err();
    /// assert!(std::error::Error::source(&e).is_some()); // the io error
    /// # #[cfg(unix)]
    /// assert!(cc_robot::Chain::from_file("/dev/zero").unwrap_err().to_string().contains("larger than"));
    /// ```
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, RobotError> {
        let path = path.as_ref();
        let text = read_limited(path)?;
        load(&text, &path.display().to_string(), path.parent().unwrap_or(Path::new(".")))
    }

    /// The robot file of this chain; [`from_toml`](Self::from_toml) reads it back exactly.
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// let text = robot.to_toml();
    /// assert!(text.contains("length = 480.0"));
    /// assert_eq!(cc_robot::Chain::from_toml(&text).unwrap(), robot);
    /// ```
    #[must_use]
    pub fn to_toml(&self) -> String {
        write(self.spec())
    }
}
