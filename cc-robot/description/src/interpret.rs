//! Interpret: raw items given meaning (known keys, value kinds, each key once, items in
//! order), then validated; every error with its field path.

use crate::expr::evaluate;
use crate::vocabulary::{
    ANGLE_KEYS, ITEMS, JOINT_KEYS, MECHANICS_KEYS, OLD_ROBOT_COORDINATES, OLD_TENDON_TABLE, POSE_KEYS, SECTION_KEYS,
    old_spelling, one_of, unit_of,
};
use crate::{
    Coordinates, DescriptionError, DhRow, JointMotion, JointPlacement, JointSpec, LinkSpec, MAX_TENDONS, Mechanics,
    PoseSpec, RawEntry, RawItem, RawRobot, RawValue, RobotSpec, Routing, SectionSpec, TendonLayout,
    evenly_spaced_angles, shear_from_poisson,
};

/// Where each field of a description was written: field path -> location.
///
/// ```
/// use cc_description::{RawItem, RawRobot, interpret};
/// let raw = RawRobot { name: Some(("r".into(), 0)), items: vec![RawItem::new("offset", 5, vec![])], extra: vec![] };
/// let (_, locations) = interpret(&raw);
/// assert_eq!(locations.locate("links[0].translation"), Some(&5)); // falls back to the item
/// ```
#[derive(Debug, Clone)]
pub struct Locations<L> {
    entries: Vec<(String, L)>,
    explicit: Vec<(DescriptionError, L)>,
}

impl<L> Locations<L> {
    /// The location of an error: where the interpreter saw it (a key given twice points at
    /// its second occurrence), else the location of its path.
    ///
    /// ```
    /// let (e, l) = cc_description::interpret::<u8>(&cc_description::RawRobot { name: None, items: vec![], extra: vec![] });
    /// assert_eq!(l.of_error(&e.unwrap_err()[0]), None);
    /// ```
    #[must_use]
    pub fn of_error(&self, error: &DescriptionError) -> Option<&L> {
        match self.explicit.iter().find(|(e, _)| e == error) {
            Some((_, l)) => Some(l),
            None => self.locate(&error.path),
        }
    }

    /// The location of `path`, or of the nearest enclosing field that has one.
    ///
    /// ```
    /// let (_, l) = cc_description::interpret::<u8>(&cc_description::RawRobot { name: None, items: vec![], extra: vec![] });
    /// assert_eq!(l.locate("name"), None);
    /// ```
    #[must_use]
    pub fn locate(&self, path: &str) -> Option<&L> {
        let mut p = path;
        loop {
            if let Some((_, l)) = self.entries.iter().find(|(q, _)| q == p) {
                return Some(l);
            }
            let cut = p.rfind(['.', '['])?;
            p = &p[..cut];
        }
    }
}

struct Context<L> {
    errors: Vec<DescriptionError>,
    locations: Vec<(String, L)>,
    explicit: Vec<(DescriptionError, L)>,
}

impl<L: Clone> Context<L> {
    fn error(&mut self, path: impl Into<String>, message: impl Into<String>) {
        self.errors.push(DescriptionError::new(path, message));
    }

    fn error_at(&mut self, path: impl Into<String>, message: impl Into<String>, location: &L) {
        let e = DescriptionError::new(path, message);
        self.explicit.push((e.clone(), location.clone()));
        self.errors.push(e);
    }

    fn at(&mut self, path: &str, location: &L) {
        self.locations.push((path.to_owned(), location.clone()));
    }

    fn number(&mut self, value: &RawValue<L>, path: &str, key: &str) -> Option<f64> {
        self.number_in(value, path, key, ANGLE_KEYS.contains(&key))
    }

    /// A number, `deg` allowed if `angle`.
    fn number_in(&mut self, value: &RawValue<L>, path: &str, key: &str, angle: bool) -> Option<f64> {
        self.at(path, value.location());
        match value {
            RawValue::Number(v, _) if v.is_finite() => Some(*v),
            RawValue::Number(v, _) => {
                self.error(path, format!("must be finite, got {v}"));
                None
            }
            RawValue::Text(t, _) => match evaluate(t) {
                Ok(q) if q.degrees && !angle => {
                    let unit = if ANGLE_KEYS.contains(&key) { "mm here" } else { unit_of(key) };
                    self.error(path, format!("`deg` applies only to angles; `{key}` is in {unit}"));
                    None
                }
                Ok(q) => Some(q.value),
                Err(e) => {
                    self.error(path, e);
                    None
                }
            },
            _ => {
                self.error(path, format!("`{key}` takes a number"));
                None
            }
        }
    }

    fn list<const N: usize>(&mut self, value: &RawValue<L>, path: &str, key: &str) -> Option<[f64; N]> {
        self.list_in(value, path, key, ANGLE_KEYS.contains(&key))
    }

    /// A list of `N` numbers, `deg` allowed if `angle`.
    fn list_in<const N: usize>(&mut self, value: &RawValue<L>, path: &str, key: &str, angle: bool) -> Option<[f64; N]> {
        self.at(path, value.location());
        match value {
            RawValue::List(items, _) if items.len() == N => {
                let mut out = [0.0; N];
                let mut ok = true;
                for (j, (o, item)) in out.iter_mut().zip(items).enumerate() {
                    match self.number_in(item, &format!("{path}[{j}]"), key, angle) {
                        Some(v) => *o = v,
                        None => ok = false,
                    }
                }
                ok.then_some(out)
            }
            _ => {
                self.error(path, format!("`{key}` takes a list of {N} numbers `[..]`"));
                None
            }
        }
    }

    fn word(&mut self, value: &RawValue<L>, path: &str, key: &str, allowed: &[&str]) -> Option<String> {
        self.at(path, value.location());
        match value {
            RawValue::Text(t, _) if allowed.contains(&t.as_str()) => Some(t.clone()),
            RawValue::Text(t, _) if old_spelling(t).is_some() => {
                self.error(path, old_spelling(t).unwrap_or_default());
                None
            }
            _ => {
                self.error(path, format!("`{key}` must be {}", one_of(allowed)));
                None
            }
        }
    }

    fn tendons(&mut self, value: &RawValue<L>, path: &str) -> Option<Vec<f64>> {
        self.at(path, value.location());
        match value {
            RawValue::Number(..) | RawValue::Text(..) => {
                let n = self.number(value, path, "tendons")?;
                // quote the count as written: a float would round a huge one
                let shown = match value {
                    RawValue::Text(t, _) => t.trim().to_owned(),
                    _ => format!("{n}"),
                };
                if !(n >= 0.0 && n.fract() == 0.0) {
                    self.error(path, format!("a tendon count must be a whole number, got {shown}"));
                    return None;
                }
                #[allow(clippy::cast_precision_loss)] // a small constant
                if n > MAX_TENDONS as f64 {
                    self.error(
                        path,
                        format!("a section needs 3 to {MAX_TENDONS} tendons to bend in any plane, got {shown}"),
                    );
                    return None;
                }
                // the saturating cast keeps absurd counts absurd, and they are refused here
                match evenly_spaced_angles(n as usize) {
                    Ok(a) => Some(a),
                    Err(e) => {
                        self.error(path, e.message);
                        None
                    }
                }
            }
            RawValue::List(items, _) if items.len() > MAX_TENDONS => {
                self.error(path, format!("a section may have at most {MAX_TENDONS} tendons, got {}", items.len()));
                None
            }
            RawValue::List(items, _) => {
                let angles: Vec<Option<f64>> =
                    items.iter().enumerate().map(|(j, v)| self.number(v, &format!("{path}[{j}]"), "tendons")).collect();
                angles.into_iter().collect()
            }
            RawValue::Table(..) => {
                self.error(path, OLD_TENDON_TABLE);
                None
            }
            RawValue::Other(..) => {
                self.error(path, "`tendons` takes a count (evenly spaced) or a list of angles (rad)");
                None
            }
        }
    }

    /// Each key once; unknown keys (and old spellings) reported.
    fn entries<'a>(&mut self, item: &'a RawItem<L>, path: &str, allowed: &[&str]) -> Vec<&'a RawEntry<L>> {
        let mut seen: Vec<&'a RawEntry<L>> = Vec::new();
        for e in &item.entries {
            let p = format!("{path}.{}", e.key);
            self.at(&p, e.value.location());
            let key_at = e.key_location.as_ref().unwrap_or(e.value.location());
            if !allowed.contains(&e.key.as_str()) {
                match old_spelling(&e.key) {
                    Some(m) => self.error_at(p, m, key_at),
                    None => self.error_at(
                        p,
                        format!("unknown key `{}` in `{}`; allowed: {}", e.key, item.kind, allowed.join(", ")),
                        key_at,
                    ),
                }
            } else if seen.iter().any(|s| s.key == e.key) {
                self.error_at(p, format!("`{}` is given twice", e.key), key_at);
            } else {
                seen.push(e);
            }
        }
        seen
    }

    fn pose(&mut self, item: &RawItem<L>, path: &str) -> Option<PoseSpec> {
        let (mut translation, mut rotation, mut axis, mut angle) = (Some([0.0; 3]), None, None, None);
        let mut ok = true;
        for e in self.entries(item, path, &POSE_KEYS) {
            let p = format!("{path}.{}", e.key);
            match e.key.as_str() {
                "translation" => translation = self.list::<3>(&e.value, &p, &e.key),
                "rotation" => {
                    rotation = self.list::<4>(&e.value, &p, &e.key);
                    ok &= rotation.is_some();
                }
                "axis" => {
                    axis = self.list::<3>(&e.value, &p, &e.key);
                    ok &= axis.is_some();
                }
                _ => {
                    angle = self.number(&e.value, &p, &e.key);
                    ok &= angle.is_some();
                }
            }
        }
        let translation = translation?;
        if !ok {
            return None;
        }
        let keys = |k: &str| item.entries.iter().any(|e| e.key == k);
        let rotation = match (rotation, keys("axis") || keys("angle")) {
            (Some(_), true) => {
                self.error(format!("{path}.rotation"), "give either `rotation` or `axis` + `angle`, not both");
                return None;
            }
            (Some(r), false) => match PoseSpec::unit_rotation(r) {
                Some((unit, n)) if (n - 1.0).abs() <= 1e-6 => unit,
                found => {
                    let n = found.map_or(0.0, |(_, n)| n);
                    self.error(
                        format!("{path}.rotation"),
                        format!("must be a unit quaternion [w, x, y, z] (norm 1 to 1e-6), got norm {n}"),
                    );
                    return None;
                }
            },
            (None, _) => match (axis, angle) {
                (Some(a), Some(t)) => match PoseSpec::from_axis_angle(translation, a, t) {
                    Ok(p) => p.rotation,
                    Err(m) => {
                        self.error(format!("{path}.axis"), m);
                        return None;
                    }
                },
                (Some(_), None) => {
                    self.error(format!("{path}.axis"), "`axis` needs an `angle` (rad)");
                    return None;
                }
                (None, Some(_)) => {
                    self.error(format!("{path}.angle"), "`angle` needs an `axis`");
                    return None;
                }
                (None, None) => [1.0, 0.0, 0.0, 0.0],
            },
        };
        Some(PoseSpec { translation, rotation })
    }

    fn section(&mut self, item: &RawItem<L>, path: &str) -> Option<SectionSpec> {
        let entries = self.entries(item, path, &SECTION_KEYS);
        let get = |k: &str| entries.iter().find(|e| e.key == k).map(|e| &e.value);
        let name = match get("name") {
            Some(v) => self.word_free(v, &format!("{path}.name")),
            None => {
                self.error(path, "a section needs a `name`");
                None
            }
        };
        let label = name.clone().unwrap_or_default();
        let required = |ctx: &mut Self, key: &str, what: &str| match get(key) {
            Some(v) => ctx.number(v, &format!("{path}.{key}"), key),
            None => {
                ctx.error(path, format!("section `{label}` needs {what}"));
                None
            }
        };
        let length = required(self, "length", "a `length` (mm)");
        let tendons = match get("tendons") {
            Some(v) => self.tendons(v, &format!("{path}.tendons")),
            None => {
                self.error(
                    path,
                    format!(
                        "section `{label}` needs `tendons` (a count >= 3 or a list of angles, or 0 for a plain rod)"
                    ),
                );
                None
            }
        };
        // a plain rod (no tendons) needs no tendon radius
        let radius = match (&tendons, get("radius")) {
            (Some(t), None) if t.is_empty() => Some(0.0),
            _ => required(self, "radius", "a tendon `radius` (mm)"),
        };
        // the optional keys are read even when a required one failed, to report every error
        let mut spec = SectionSpec::new(
            label.clone(),
            1.0,
            TendonLayout { angles: Vec::new(), radius: 1.0, routing: Routing::PerSection, max_travel: None },
        );
        let mut ok = true;
        for e in &entries {
            let p = format!("{path}.{}", e.key);
            let v = &e.value;
            match e.key.as_str() {
                "routing" => {
                    match self.word(v, &p, "routing", &[Routing::PerSection.word(), Routing::Through.word()]) {
                        Some(w) => spec.tendons.routing = Routing::parse(&w).unwrap_or_default(),
                        None => ok = false,
                    }
                }
                "coordinates" => {
                    let words = [Coordinates::PhiDelta.word(), Coordinates::BendingVector.word()];
                    match self.word(v, &p, "coordinates", &words) {
                        Some(w) => spec.coordinates = Coordinates::parse(&w).unwrap_or_default(),
                        None => ok = false,
                    }
                }
                "max_bending" => match self.number(v, &p, "max_bending") {
                    Some(m) => spec.max_bending = m,
                    None => ok = false,
                },
                "max_travel" => match self.number(v, &p, "max_travel") {
                    Some(m) => spec.tendons.max_travel = Some(m),
                    None => ok = false,
                },
                "delta" => match self.list::<2>(v, &p, "delta") {
                    Some(d) => spec.delta = d,
                    None => ok = false,
                },
                "extension" => match self.list::<2>(v, &p, "extension") {
                    Some(r) => spec.extension = Some(r),
                    None => ok = false,
                },
                "twist" => match self.list::<2>(v, &p, "twist") {
                    Some(r) => spec.twist = Some(r),
                    None => ok = false,
                },
                _ => {}
            }
        }
        let mechanics = self.mechanics(&entries, path, &label);
        spec.name = name?;
        spec.mechanics = mechanics?;
        spec.length = length?;
        spec.tendons.angles = tendons?;
        spec.tendons.radius = radius?;
        ok.then_some(spec)
    }

    fn joint(&mut self, item: &RawItem<L>, path: &str) -> Option<JointSpec> {
        let entries = self.entries(item, path, &JOINT_KEYS);
        let get = |k: &str| entries.iter().find(|e| e.key == k).map(|e| &e.value);
        let name = match get("name") {
            Some(v) => self.word_free(v, &format!("{path}.name")),
            None => {
                self.error(path, "a joint needs a `name`");
                None
            }
        };
        let label = name.clone().unwrap_or_default();
        let words = [JointMotion::Revolute.word(), JointMotion::Prismatic.word()];
        let motion = match get("motion") {
            Some(v) => self.word(v, &format!("{path}.motion"), "motion", &words).and_then(|w| JointMotion::parse(&w)),
            None => {
                self.error(path, format!("joint `{label}` needs a `motion` ({})", one_of(&words)));
                None
            }
        };
        let revolute = motion == Some(JointMotion::Revolute);
        let limits = match get("limits") {
            Some(v) => self.list_in::<2>(v, &format!("{path}.limits"), "limits", revolute),
            None => {
                let unit = motion.map_or("rad or mm", JointMotion::unit);
                self.error(path, format!("joint `{label}` needs `limits = [min, max]` ({unit})"));
                None
            }
        };
        let axis = get("axis").map(|v| self.list::<3>(v, &format!("{path}.axis"), "axis"));
        let origin = get("origin").map(|v| self.origin(v, &format!("{path}.origin")));
        let dh_keys = ["theta", "d", "a", "alpha"];
        let given: Vec<&str> = dh_keys.iter().copied().filter(|k| get(k).is_some()).collect();
        let conventions = ["dh", "mdh"];
        let convention =
            get("convention").map(|v| self.word(v, &format!("{path}.convention"), "convention", &conventions));
        if let (Some(_), Some(_)) = (&origin, &convention) {
            self.error(
                format!("{path}.origin"),
                "`origin` belongs to an axis joint: a DH row places its joint with `theta`, `d`, `a`, `alpha`",
            );
            return None;
        }
        let placement = match (axis, convention) {
            (Some(_), Some(_)) => {
                self.error(
                    format!("{path}.axis"),
                    "give either `axis` or a DH row (`convention`, `theta`, `d`, `a`, `alpha`), not both",
                );
                None
            }
            (Some(_), None) if !given.is_empty() => {
                self.error(
                    format!("{path}.{}", given[0]),
                    format!(
                        "`{}` belongs to a DH row: give `convention = \"dh\"` or `\"mdh\"` instead of `axis`",
                        given[0]
                    ),
                );
                None
            }
            (Some(axis), None) => axis.map(JointPlacement::Axis),
            (None, Some(word)) => {
                let mut row = [0.0; 4];
                let mut ok = word.is_some();
                for (value, key) in row.iter_mut().zip(dh_keys) {
                    if let Some(v) = get(key) {
                        match self.number(v, &format!("{path}.{key}"), key) {
                            Some(x) => *value = x,
                            None => ok = false,
                        }
                    }
                }
                let [theta, d, a, alpha] = row;
                let row = DhRow { theta, d, a, alpha };
                match word.as_deref() {
                    Some("dh") if ok => Some(JointPlacement::Dh(row)),
                    Some(_) if ok => Some(JointPlacement::ModifiedDh(row)),
                    _ => None,
                }
            }
            (None, None) if !given.is_empty() => {
                self.error(
                    format!("{path}.{}", given[0]),
                    "a DH row needs its `convention`: `dh` (standard) or `mdh` (modified, Craig)",
                );
                None
            }
            (None, None) => Some(JointPlacement::Axis([0.0, 0.0, 1.0])),
        };
        // an `origin` moves the axis joint's frame first (URDF's joint)
        let placement = match (origin, placement) {
            (None, p) => p,
            (Some(origin), Some(JointPlacement::Axis(axis))) => Some(JointPlacement::Origin { origin: origin?, axis }),
            (Some(_), _) => None,
        };
        Some(JointSpec { name: name?, motion: motion?, placement: placement?, limits: limits? })
    }

    /// A joint's `origin`: a table of the pose keys (`translation`, `rotation` or `axis` +
    /// `angle`).
    fn origin(&mut self, v: &RawValue<L>, path: &str) -> Option<PoseSpec> {
        match v {
            RawValue::Table(entries, at) => {
                let item = RawItem::new("origin", at.clone(), entries.clone());
                self.pose(&item, path)
            }
            _ => {
                self.error(
                    path,
                    "`origin` takes a table of a pose: `{ translation = [x, y, z] }` (mm) with `rotation = [w, x, y, \
                     z]` or `axis` + `angle` (rad)",
                );
                None
            }
        }
    }

    /// A section's mechanics: none of its keys, or a complete set (`Some(None)`: none given).
    fn mechanics(&mut self, entries: &[&RawEntry<L>], path: &str, label: &str) -> Option<Option<Mechanics>> {
        if !entries.iter().any(|e| MECHANICS_KEYS.contains(&e.key.as_str())) {
            return Some(None);
        }
        let mut ok = true;
        let mut read = |ctx: &mut Self, key: &str| -> Option<f64> {
            let e = entries.iter().find(|e| e.key == key)?;
            let v = ctx.number(&e.value, &format!("{path}.{key}"), key);
            ok &= v.is_some();
            v
        };
        let youngs = read(self, "youngs_modulus");
        let poisson = read(self, "poisson");
        let shear = read(self, "shear_modulus");
        let radius = read(self, "backbone_radius");
        let inner = read(self, "backbone_inner_radius");
        let disks = read(self, "disks");
        let density = read(self, "density");
        let compliance = read(self, "tendon_compliance");
        let pretension = read(self, "pretension");
        let motor_distance = read(self, "motor_distance");
        if !ok {
            return None;
        }
        let given = |k: &str| entries.iter().any(|e| e.key == k);
        let missing = |ctx: &mut Self, key: &str, what: &str| {
            if !given(key) {
                ctx.error(path, format!("section `{label}` gives mechanics, so it needs {what}"));
            }
        };
        missing(self, "youngs_modulus", "a `youngs_modulus` (MPa)");
        missing(self, "backbone_radius", "a `backbone_radius` (mm)");
        missing(self, "disks", "a count of `disks`");
        let (youngs, radius, disks) = (youngs?, radius?, disks?);
        let shear = match (poisson, shear) {
            (Some(nu), None) => match shear_from_poisson(youngs, nu, &format!("{path}.poisson")) {
                Ok(g) => g,
                Err(e) => {
                    self.errors.push(e);
                    return None;
                }
            },
            (None, Some(g)) => g,
            (Some(_), Some(_)) => {
                self.error(format!("{path}.shear_modulus"), "give either `poisson` or `shear_modulus`, not both");
                return None;
            }
            (None, None) => {
                self.error(
                    path,
                    format!("section `{label}` gives mechanics, so it needs `poisson` or `shear_modulus` (MPa)"),
                );
                return None;
            }
        };
        if !(disks >= 0.0 && disks.fract() == 0.0) {
            self.error(format!("{path}.disks"), format!("a disk count must be a whole number, got {disks}"));
            return None;
        }
        Some(Some(Mechanics {
            youngs_modulus: youngs,
            shear_modulus: shear,
            backbone_radius: radius,
            backbone_inner_radius: inner.unwrap_or(0.0),
            // the saturating cast keeps absurd counts absurd, and validation refuses them
            disks: disks as usize,
            density,
            tendon_compliance: compliance.unwrap_or(0.0),
            pretension: pretension.unwrap_or(0.0),
            motor_distance: motor_distance.unwrap_or(0.0),
        }))
    }

    /// Free text (a name).
    fn word_free(&mut self, value: &RawValue<L>, path: &str) -> Option<String> {
        self.at(path, value.location());
        match value {
            RawValue::Text(t, _) => Some(t.clone()),
            _ => {
                self.error(path, "`name` takes text");
                None
            }
        }
    }
}

/// Interprets and validates a raw robot: the description, or every error with its path;
/// and where each field was written.
///
/// ```
/// use cc_description::{RawEntry, RawItem, RawRobot, RawValue, interpret};
/// let raw = RawRobot {
///     name: Some(("r".into(), 0)),
///     items: vec![RawItem::new("section", 1, vec![
///         RawEntry::new("name", RawValue::Text("s".into(), 2)),
///         RawEntry::new("length", RawValue::Number(-3.0, 3)),
///         RawEntry::new("tendons", RawValue::Number(4.0, 4)),
///         RawEntry::new("radius", RawValue::Number(5.0, 5)),
///         RawEntry::new("delta_range", RawValue::Number(5.0, 6)),
///     ])],
///     extra: vec![],
/// };
/// let (spec, at) = interpret(&raw);
/// let errors = spec.unwrap_err();
/// assert!(errors[0].message.contains("is now `delta`"));
/// assert_eq!(at.locate(&errors[0].path), Some(&6));
/// ```
pub fn interpret<L: Clone>(raw: &RawRobot<L>) -> (Result<RobotSpec, Vec<DescriptionError>>, Locations<L>) {
    let mut cx = Context { errors: Vec::new(), locations: Vec::new(), explicit: Vec::new() };
    let name = match &raw.name {
        Some((n, l)) => {
            cx.at("name", l);
            n.clone()
        }
        None => {
            cx.error("name", "a robot needs a `name`");
            String::new()
        }
    };
    for e in &raw.extra {
        cx.at(&e.key, e.value.location());
        if e.key == "coordinates" {
            cx.error(&e.key, OLD_ROBOT_COORDINATES);
        } else {
            cx.error(&e.key, format!("unknown key `{}`; allowed: name, base, tool, links", e.key));
        }
    }
    let (mut base, mut tool) = (None, None);
    let mut links = Vec::new();
    let mut complete = true;
    for item in &raw.items {
        let index = links.len();
        match item.kind.as_str() {
            "base" => {
                if base.is_some() {
                    // at the second `base` (the first keeps the path's location)
                    cx.error_at("base", "`base` is given twice", &item.location);
                    continue;
                }
                cx.at("base", &item.location);
                if !links.is_empty() || tool.is_some() {
                    cx.error("base", "`base` must come first, before every section, joint and offset");
                }
                base = Some(cx.pose(item, "base"));
            }
            "tool" => {
                if tool.is_some() {
                    cx.error_at("tool", "`tool` is given twice", &item.location);
                    continue;
                }
                cx.at("tool", &item.location);
                tool = Some(cx.pose(item, "tool"));
            }
            "section" | "offset" | "joint" => {
                let path = format!("links[{index}]");
                cx.at(&path, &item.location);
                if tool.is_some() {
                    cx.error(&path, format!("`{}` comes after `tool`: `tool` must come last", item.kind));
                }
                let link = match item.kind.as_str() {
                    "section" => cx.section(item, &path).map(LinkSpec::Section),
                    "joint" => cx.joint(item, &path).map(LinkSpec::Joint),
                    _ => cx.pose(item, &path).map(LinkSpec::Offset),
                };
                match link {
                    Some(l) => links.push(l),
                    None => {
                        complete = false;
                        // keep the indices of later links right
                        links.push(LinkSpec::Offset(PoseSpec::IDENTITY));
                    }
                }
            }
            other => {
                let path = format!("links[{index}]");
                cx.at(&path, &item.location);
                cx.error(&path, format!("unknown item `{other}`; allowed: {}", one_of(&ITEMS)));
                complete = false;
                links.push(LinkSpec::Offset(PoseSpec::IDENTITY));
            }
        }
    }
    let pose = |p: Option<Option<PoseSpec>>, complete: &mut bool| match p {
        Some(Some(p)) => p,
        Some(None) => {
            *complete = false;
            PoseSpec::IDENTITY
        }
        None => PoseSpec::IDENTITY,
    };
    let base = pose(base, &mut complete);
    let tool = pose(tool, &mut complete);
    let locations = Locations { entries: cx.locations, explicit: cx.explicit };
    if !cx.errors.is_empty() || !complete {
        if cx.errors.is_empty() {
            cx.errors.push(DescriptionError::new("links", "the description is incomplete"));
        }
        return (Err(cx.errors), locations);
    }
    let spec = RobotSpec { name, base, links, tool };
    let errors = spec.validate();
    (if errors.is_empty() { Ok(spec) } else { Err(errors) }, locations)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(s: &str) -> RawValue<()> {
        RawValue::Text(s.to_owned(), ())
    }

    fn section(extra: Vec<RawEntry<()>>) -> RawItem<()> {
        let mut e = vec![
            RawEntry::new("name", text("s")),
            RawEntry::new("length", text("100")),
            RawEntry::new("tendons", text("4")),
            RawEntry::new("radius", text("5")),
        ];
        e.extend(extra);
        RawItem::new("section", (), e)
    }

    fn robot(items: Vec<RawItem<()>>) -> Result<RobotSpec, Vec<DescriptionError>> {
        interpret(&RawRobot { name: Some(("r".into(), ())), items, extra: vec![] }).0
    }

    fn message(items: Vec<RawItem<()>>) -> String {
        robot(items).unwrap_err().iter().map(ToString::to_string).collect::<Vec<_>>().join("; ")
    }

    #[test]
    fn a_repeated_base_or_tool_is_located_at_the_second_one() {
        for kind in ["base", "tool"] {
            let items = |k: &str| {
                let second = RawItem::new(k, 2u8, vec![]);
                let first = RawItem::new(k, 1u8, vec![]);
                let mut s = RawItem::new("section", 0u8, vec![]);
                for (key, v) in [("name", "s"), ("length", "100"), ("tendons", "4"), ("radius", "5")] {
                    s.entries.push(RawEntry::new(key, RawValue::Text(v.to_owned(), 0u8)));
                }
                if k == "base" { vec![first, second, s] } else { vec![s, first, second] }
            };
            let (spec, locations) =
                interpret(&RawRobot { name: Some(("r".into(), 0u8)), items: items(kind), extra: vec![] });
            let errors = spec.unwrap_err();
            let twice = errors.iter().find(|e| e.message.contains("given twice")).unwrap();
            assert_eq!(locations.of_error(twice), Some(&2), "{kind}: {errors:?}");
        }
    }

    #[test]
    fn a_huge_tendon_count_is_quoted_as_written() {
        let entries = [("name", "s"), ("length", "100"), ("tendons", "9223372036854775807"), ("radius", "5")];
        let item = RawItem::new("section", (), entries.iter().map(|(k, v)| RawEntry::new(*k, text(v))).collect());
        let m = message(vec![item]);
        assert!(m.contains("got 9223372036854775807"), "{m}");
    }

    #[test]
    fn values_and_units() {
        let s = robot(vec![section(vec![
            RawEntry::new("max_bending", text("60deg")),
            RawEntry::new("delta", RawValue::List(vec![text("-pi"), text("pi / 2")], ())),
            RawEntry::new("tendons", RawValue::List(vec![text("0"), text("2 * pi / 3"), text("4 * pi / 3")], ())),
        ])]);
        // tendons given twice: the second is reported
        assert!(s.unwrap_err()[0].message.contains("given twice"));
        let spec = robot(vec![section(vec![
            RawEntry::new("max_bending", text("60deg")),
            RawEntry::new("routing", text("through")),
            RawEntry::new("coordinates", text("uv")),
        ])])
        .unwrap();
        let s = spec.sections().next().unwrap();
        assert!((s.max_bending - std::f64::consts::FRAC_PI_3).abs() < 1e-15);
        assert_eq!(s.tendons.routing, Routing::Through);
        assert_eq!(s.coordinates, Coordinates::BendingVector);
    }

    #[test]
    fn old_spellings_name_the_new_word() {
        assert!(message(vec![section(vec![RawEntry::new("routing", text("per-section"))])]).contains("per_section"));
        assert!(message(vec![section(vec![RawEntry::new("coordinates", text("phi-delta"))])]).contains("phi_delta"));
        let table = RawValue::Table(vec![], ());
        let mut s = section(vec![]);
        s.entries[2] = RawEntry::new("tendons", table);
        assert!(message(vec![s]).contains("is now flat"));
        let r = interpret(&RawRobot {
            name: Some(("r".into(), ())),
            items: vec![section(vec![])],
            extra: vec![RawEntry::new("coordinates", text("uv"))],
        });
        assert!(r.0.unwrap_err()[0].message.contains("each section"));
    }

    #[test]
    fn order_and_kinds() {
        let base = RawItem::new("base", (), vec![]);
        let tool = RawItem::new("tool", (), vec![]);
        assert!(message(vec![section(vec![]), base.clone()]).contains("must come first"));
        assert!(message(vec![tool.clone(), section(vec![])]).contains("must come last"));
        assert!(message(vec![section(vec![]), RawItem::new("slider", (), vec![])]).contains("unknown item `slider`"));
        assert!(robot(vec![base, section(vec![]), tool]).is_ok());
        assert!(message(vec![section(vec![RawEntry::new("length2", text("1"))])]).contains("unknown key `length2`"));
        assert!(message(vec![section(vec![RawEntry::new("max_travel", text("5 deg"))])]).contains("only to angles"));
    }

    #[test]
    fn poses() {
        let offset = |entries| RawItem::new("offset", (), entries);
        let list = |v: &[&str]| RawValue::List(v.iter().map(|s| text(s)).collect(), ());
        assert!(
            message(vec![section(vec![]), offset(vec![RawEntry::new("axis", list(&["1", "0", "0"]))])])
                .contains("needs an `angle`")
        );
        assert!(
            robot(vec![
                section(vec![]),
                offset(vec![RawEntry::new("axis", list(&["1e200", "0", "0"])), RawEntry::new("angle", text("1"))])
            ])
            .is_ok()
        );
        assert!(
            message(vec![
                section(vec![]),
                offset(vec![RawEntry::new("axis", list(&["0", "0", "0"])), RawEntry::new("angle", text("1"))])
            ])
            .contains("non-zero")
        );
        assert!(
            message(vec![section(vec![]), offset(vec![RawEntry::new("rotation", list(&["2", "0", "0", "0"]))])])
                .contains("unit quaternion")
        );
        assert!(
            message(vec![section(vec![]), offset(vec![RawEntry::new("translation", list(&["1e400", "0", "0"]))])])
                .contains("too large")
        );
    }
}
