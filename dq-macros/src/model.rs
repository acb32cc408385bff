//! Model: the raw items given meaning: known keys, value kinds, each key once.

use proc_macro2::Span;
use syn::{Error, Ident};

use crate::parse::{Declaration, RawItem, Value};

/// A rigid pose: `translation: [x, y, z]` (mm), `rotation: [w, x, y, z]` or
/// `axis: [x, y, z], angle: a` (rad).
#[derive(Default)]
pub struct Pose {
    pub translation: Option<([f64; 3], Span)>,
    pub rotation: Option<([f64; 4], Span)>,
    pub axis: Option<([f64; 3], Span)>,
    pub angle: Option<(f64, Span)>,
}

/// A section as declared.
pub struct Section {
    pub name: Ident,
    pub length: Option<(f64, Span)>,
    pub tendons: Option<(Vec<f64>, Span)>,
    pub radius: Option<(f64, Span)>,
    pub routing_through: bool,
    pub uv: bool,
    pub max_bending: Option<(f64, Span)>,
    pub delta: Option<([f64; 2], Span)>,
    pub extension: Option<([f64; 2], Span)>,
    pub twist: Option<([f64; 2], Span)>,
    pub max_travel: Option<(f64, Span)>,
}

/// One link.
pub enum Link {
    Section(Section),
    Offset(Pose),
}

/// The robot.
pub struct Robot {
    pub base: Pose,
    pub tool: Pose,
    pub links: Vec<Link>,
}

/// Collects errors so that all of them are reported at once.
#[derive(Default)]
pub struct Errors(Option<Error>);

impl Errors {
    pub fn push(&mut self, span: Span, message: impl std::fmt::Display) {
        let e = Error::new(span, message);
        match &mut self.0 {
            Some(all) => all.combine(e),
            None => self.0 = Some(e),
        }
    }
    pub fn finish(self) -> Result<(), Error> {
        self.0.map_or(Ok(()), Err)
    }
}

const SECTION_KEYS: &str =
    "length, tendons, radius, routing, coordinates, max_bending, delta, extension, twist, max_travel";
const POSE_KEYS: &str = "translation, rotation, axis, angle";

fn number(v: &Value, key: &Ident, errors: &mut Errors) -> Option<(f64, Span)> {
    match v {
        Value::Number(x, s) => Some((*x, *s)),
        _ => {
            errors.push(v.span(), format!("`{key}` takes a number"));
            None
        }
    }
}

fn array<const N: usize>(v: &Value, key: &Ident, errors: &mut Errors) -> Option<([f64; N], Span)> {
    match v {
        Value::List(xs, s) if xs.len() == N => {
            let mut a = [0.0; N];
            for (ai, (x, _)) in a.iter_mut().zip(xs) {
                *ai = *x;
            }
            Some((a, *s))
        }
        _ => {
            errors.push(v.span(), format!("`{key}` takes a list of {N} numbers `[..]`"));
            None
        }
    }
}

fn once<T>(slot: &mut Option<T>, value: Option<T>, key: &Ident, errors: &mut Errors) {
    if slot.is_some() {
        errors.push(key.span(), format!("`{key}` is given twice"));
    } else {
        *slot = value;
    }
}

fn pose(item: &RawItem, errors: &mut Errors) -> Pose {
    let mut p = Pose::default();
    let mut seen: Vec<String> = Vec::new();
    for e in &item.entries {
        let k = e.key.to_string();
        if seen.contains(&k) {
            errors.push(e.key.span(), format!("`{k}` is given twice"));
            continue;
        }
        seen.push(k.clone());
        match k.as_str() {
            "translation" => p.translation = array::<3>(&e.value, &e.key, errors),
            "rotation" => p.rotation = array::<4>(&e.value, &e.key, errors),
            "axis" => p.axis = array::<3>(&e.value, &e.key, errors),
            "angle" => p.angle = number(&e.value, &e.key, errors),
            _ => errors.push(e.key.span(), format!("unknown key `{k}` in `{}`; allowed: {POSE_KEYS}", item.kind)),
        }
    }
    p
}

fn word(v: &Value, key: &Ident, allowed: &[&str], errors: &mut Errors) -> Option<String> {
    match v {
        Value::Word(w) if allowed.iter().any(|a| w == a) => Some(w.to_string()),
        _ => {
            errors.push(v.span(), format!("`{key}` must be one of: {}", allowed.join(", ")));
            None
        }
    }
}

fn section(name: &Ident, item: &RawItem, errors: &mut Errors) -> Section {
    let mut s = Section {
        name: name.clone(),
        length: None,
        tendons: None,
        radius: None,
        routing_through: false,
        uv: false,
        max_bending: None,
        delta: None,
        extension: None,
        twist: None,
        max_travel: None,
    };
    let (mut routing, mut coordinates): (Option<String>, Option<String>) = (None, None);
    for e in &item.entries {
        let key = &e.key;
        match key.to_string().as_str() {
            "length" => once(&mut s.length, number(&e.value, key, errors), key, errors),
            "radius" => once(&mut s.radius, number(&e.value, key, errors), key, errors),
            "max_bending" => once(&mut s.max_bending, number(&e.value, key, errors), key, errors),
            "max_travel" => once(&mut s.max_travel, number(&e.value, key, errors), key, errors),
            "delta" => once(&mut s.delta, array::<2>(&e.value, key, errors), key, errors),
            "extension" => once(&mut s.extension, array::<2>(&e.value, key, errors), key, errors),
            "twist" => once(&mut s.twist, array::<2>(&e.value, key, errors), key, errors),
            "routing" => once(&mut routing, word(&e.value, key, &["per_section", "through"], errors), key, errors),
            "coordinates" => once(&mut coordinates, word(&e.value, key, &["phi_delta", "uv"], errors), key, errors),
            "tendons" => {
                let t = match &e.value {
                    Value::Number(n, sp) if *n >= 0.0 && n.fract() == 0.0 => {
                        let count = *n as usize;
                        Some((
                            (0..count).map(|j| j as f64 * std::f64::consts::TAU / count.max(1) as f64).collect(),
                            *sp,
                        ))
                    }
                    Value::List(xs, sp) => Some((xs.iter().map(|x| x.0).collect(), *sp)),
                    v => {
                        errors.push(v.span(), "`tendons` takes a count (evenly spaced) or a list of angles in rad");
                        None
                    }
                };
                once(&mut s.tendons, t, key, errors);
            }
            other => {
                errors.push(key.span(), format!("unknown key `{other}` in section `{name}`; allowed: {SECTION_KEYS}"))
            }
        }
    }
    s.routing_through = routing.as_deref() == Some("through");
    s.uv = coordinates.as_deref() == Some("uv");
    s
}

/// Builds the model, collecting every error.
pub fn model(d: &Declaration) -> Result<Robot, Error> {
    let mut errors = Errors::default();
    let mut robot = Robot { base: Pose::default(), tool: Pose::default(), links: Vec::new() };
    let (mut base_seen, mut tool_seen) = (false, false);
    for item in &d.items {
        match item.kind.to_string().as_str() {
            "section" => {
                if let Some(name) = &item.name {
                    robot.links.push(Link::Section(section(name, item, &mut errors)));
                }
            }
            "offset" => robot.links.push(Link::Offset(pose(item, &mut errors))),
            "base" | "tool" => {
                let is_base = item.kind == "base";
                let seen = if is_base { &mut base_seen } else { &mut tool_seen };
                if *seen {
                    errors.push(item.kind.span(), format!("`{}` is given twice", item.kind));
                }
                *seen = true;
                let p = pose(item, &mut errors);
                if is_base { robot.base = p } else { robot.tool = p }
            }
            other => errors.push(
                item.kind.span(),
                format!(
                    "unknown item `{other}`; allowed: section NAME {{..}}, offset {{..}}, base {{..}}, tool {{..}}"
                ),
            ),
        }
    }
    errors.finish().map(|()| robot)
}
