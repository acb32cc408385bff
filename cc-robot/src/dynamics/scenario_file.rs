//! Scenario files: a [`Scenario`] and the robot it runs, in TOML.
//!
//! ```toml
//! robot = "rod.toml"          # a robot file (relative to the scenario file) or a built-in robot's name
//! duration = 25.0             # s
//! dt = 0.05                   # s
//! nodes = 200                 # spatial nodes over the backbone
//! space = "euler"             # the integration along the arc: "rk4" (default) or "euler"
//! alpha = 0.0                 # BDF-alpha, in [-0.5, 0]
//! gravity = [-9.81, 0, 0]     # m/s^2, base frame
//! damping = { shear = [0, 0, 0], bending = [5e-4, 5e-4, 5e-4], air = [1e-4, 1e-4, 1e-4] }   # SI: N s, N m^2 s, kg/m^2
//! # or, proportional to the stiffness as SoRoSim's reference runs: damping = { ratio = 0.0041 }   # s
//! stations = [357.2, 714.4]   # mm: the poses recorded at every step
//! [[loads]]                   # point wrenches: at (mm), force (N), moment (N mm), frame, until (s)
//! at = 714.4
//! force = [0, 0, 0]
//! moment = [0, 0, 0]
//! frame = "world"             # "world" (or "base") or "body"
//! until = 0.0                 # held until t = 0, then released (omit: held throughout)
//! [[tendons]]                 # by label: displacement (mm) or tension (N), a number or [[t, value], ...]
//! label = "l1.1"
//! displacement = [[0.0, 0.0], [3.652, 0.0], [3.967, 16.19], [17.63, 16.19], [17.94, 0.0]]
//! ```

use toml::{Table, Value};

use super::{Command, Damping, Drive, DynamicsError, HeldLoad, Scenario, TendonCommand};
use crate::statics::{LoadFrame, PointLoad};

/// The keys of a scenario file.
pub const SCENARIO_KEYS: [&str; 13] = [
    "robot",
    "duration",
    "dt",
    "nodes",
    "space",
    "alpha",
    "gravity",
    "damping",
    "stations",
    "loads",
    "tendons",
    "tolerance",
    "max_iterations",
];
const DAMPING_KEYS: [&str; 4] = ["shear", "bending", "air", "ratio"];
const LOAD_KEYS: [&str; 5] = ["at", "force", "moment", "frame", "until"];
const TENDON_KEYS: [&str; 3] = ["label", "displacement", "tension"];

/// A scenario and the robot it names.
///
/// ```
/// use cc_robot::dynamics::ScenarioFile;
/// let f = ScenarioFile::from_toml("robot = \"rod.toml\"\nduration = 2.0\ndt = 0.01\n").unwrap();
/// assert_eq!(f.robot.as_deref(), Some("rod.toml"));
/// assert_eq!(f.scenario.steps(), 200);
/// let e = ScenarioFile::from_toml("dt = -1").unwrap_err();
/// assert_eq!(e.to_string(), "scenario: dt must be a positive time (s), got -1");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioFile {
    /// The `robot` key: a robot file's path or a built-in robot's name.
    pub robot: Option<String>,
    /// Everything else, checked.
    pub scenario: Scenario,
}

fn file(problem: String) -> DynamicsError {
    DynamicsError::File { problem }
}

fn unknown_keys(table: &Table, allowed: &[&str], at: &str) -> Result<(), DynamicsError> {
    match table.keys().find(|k| !allowed.contains(&k.as_str())) {
        Some(k) => Err(file(format!("unknown key `{at}{k}`: the keys are {}", allowed.join(", ")))),
        None => Ok(()),
    }
}

fn number(v: &Value, field: &str) -> Result<f64, DynamicsError> {
    match v {
        Value::Float(x) => Ok(*x),
        Value::Integer(i) => Ok(*i as f64),
        _ => Err(file(format!("`{field}` takes a number, got {}", v.type_str()))),
    }
}

fn vector(v: &Value, field: &str) -> Result<[f64; 3], DynamicsError> {
    match v.as_array() {
        Some(a) if a.len() == 3 => Ok([number(&a[0], field)?, number(&a[1], field)?, number(&a[2], field)?]),
        _ => Err(file(format!("`{field}` takes three numbers [x, y, z]"))),
    }
}

fn list(v: &Value, field: &str) -> Result<Vec<f64>, DynamicsError> {
    let a = v.as_array().ok_or_else(|| file(format!("`{field}` takes a list of numbers")))?;
    a.iter().map(|x| number(x, field)).collect()
}

fn command(v: &Value, field: &str) -> Result<Command, DynamicsError> {
    if let Ok(x) = number(v, field) {
        return Command::new(vec![(0.0, x)]).map_err(|e| file(format!("`{field}`: {e}")));
    }
    let a = v.as_array().ok_or_else(|| file(format!("`{field}` takes a number or a list of [t, value] pairs")))?;
    let points = a
        .iter()
        .map(|p| match p.as_array() {
            Some(pair) if pair.len() == 2 => Ok((number(&pair[0], field)?, number(&pair[1], field)?)),
            _ => Err(file(format!("`{field}` takes a list of [t, value] pairs (s, then mm or N)"))),
        })
        .collect::<Result<Vec<_>, _>>()?;
    Command::new(points).map_err(|e| match e {
        DynamicsError::Command { problem } => file(format!("`{field}`: {problem}")),
        e => e,
    })
}

impl ScenarioFile {
    /// Parses and checks a scenario file's text.
    ///
    /// Errors: [`DynamicsError::File`] for TOML that does not parse, an unknown key (the
    /// allowed keys listed) or a value of the wrong kind; [`DynamicsError::Scenario`] for a
    /// value out of range, naming its field.
    ///
    /// ```
    /// use cc_robot::dynamics::ScenarioFile;
    /// let e = ScenarioFile::from_toml("steps = 3").unwrap_err();
    /// assert!(e.to_string().starts_with("scenario file: unknown key `steps`"));
    /// ```
    pub fn from_toml(text: &str) -> Result<Self, DynamicsError> {
        let table: Table = text.parse().map_err(|e: toml::de::Error| file(e.message().to_owned()))?;
        unknown_keys(&table, &SCENARIO_KEYS, "")?;
        let mut s = Scenario::default();
        let robot = match table.get("robot") {
            Some(Value::String(r)) => Some(r.clone()),
            Some(v) => {
                return Err(file(format!("`robot` takes text (a file or a built-in robot), got {}", v.type_str())));
            }
            None => None,
        };
        let get = |k: &str| table.get(k);
        if let Some(v) = get("duration") {
            s.duration = number(v, "duration")?;
        }
        if let Some(v) = get("dt") {
            s.dt = number(v, "dt")?;
        }
        if let Some(v) = get("nodes") {
            s.nodes = match v {
                Value::Integer(n) if *n >= 0 => usize::try_from(*n).unwrap_or(usize::MAX),
                _ => {
                    return Err(DynamicsError::Scenario {
                        field: "nodes".into(),
                        problem: format!("must be a whole number of nodes, got {v}"),
                    });
                }
            };
        }
        if let Some(v) = get("space") {
            s.space = v
                .as_str()
                .and_then(super::SpaceIntegrator::parse)
                .ok_or_else(|| file("`space` takes \"rk4\" or \"euler\" (the integration along the arc)".to_owned()))?;
        }
        if let Some(v) = get("alpha") {
            s.alpha = number(v, "alpha")?;
        }
        if let Some(v) = get("gravity") {
            s.gravity = vector(v, "gravity")?;
        }
        if let Some(v) = get("tolerance") {
            s.tolerance = number(v, "tolerance")?;
        }
        if let Some(v) = get("max_iterations") {
            s.max_iterations = match v {
                Value::Integer(n) if *n >= 0 => usize::try_from(*n).unwrap_or(usize::MAX),
                _ => return Err(file(format!("`max_iterations` takes a whole number, got {v}"))),
            };
        }
        if let Some(v) = get("damping") {
            let d = v
                .as_table()
                .ok_or_else(|| file("`damping` takes a table { shear, bending, air, ratio }".to_owned()))?;
            unknown_keys(d, &DAMPING_KEYS, "damping.")?;
            let part = |k: &str| d.get(k).map(|v| vector(v, &format!("damping.{k}"))).transpose();
            s.damping = Damping {
                shear: part("shear")?.unwrap_or([0.0; 3]),
                bending: part("bending")?.unwrap_or([0.0; 3]),
                air: part("air")?.unwrap_or([0.0; 3]),
                ratio: d.get("ratio").map(|v| number(v, "damping.ratio")).transpose()?.unwrap_or(0.0),
            };
        }
        if let Some(v) = get("stations") {
            s.stations = list(v, "stations")?;
        }
        if let Some(v) = get("loads") {
            let loads = v.as_array().ok_or_else(|| file("`loads` takes a list of [[loads]] tables".to_owned()))?;
            for (i, l) in loads.iter().enumerate() {
                let at = format!("loads[{}].", i + 1);
                let l = l.as_table().ok_or_else(|| file(format!("`loads[{}]` takes a table", i + 1)))?;
                unknown_keys(l, &LOAD_KEYS, &at)?;
                let s_at = l.get("at").ok_or_else(|| file(format!("`{at}at` (mm) is missing")))?;
                let zero = Value::Array(vec![Value::Integer(0); 3]);
                let force = vector(l.get("force").unwrap_or(&zero), &format!("{at}force"))?;
                let moment = vector(l.get("moment").unwrap_or(&zero), &format!("{at}moment"))?;
                let frame = match l.get("frame").map(|f| f.as_str()) {
                    None | Some(Some("world" | "base")) => LoadFrame::Base,
                    Some(Some("body")) => LoadFrame::Body,
                    Some(_) => return Err(file(format!("`{at}frame` takes \"world\" (or \"base\") or \"body\""))),
                };
                let until = l.get("until").map(|u| number(u, &format!("{at}until"))).transpose()?;
                let load = PointLoad::new(number(s_at, &format!("{at}at"))?, force, moment).in_frame(frame);
                s.loads.push(HeldLoad { load, until });
            }
        }
        if let Some(v) = get("tendons") {
            let tendons =
                v.as_array().ok_or_else(|| file("`tendons` takes a list of [[tendons]] tables".to_owned()))?;
            for (i, t) in tendons.iter().enumerate() {
                let at = format!("tendons[{}].", i + 1);
                let t = t.as_table().ok_or_else(|| file(format!("`tendons[{}]` takes a table", i + 1)))?;
                unknown_keys(t, &TENDON_KEYS, &at)?;
                let label = match t.get("label") {
                    Some(Value::String(l)) => l.clone(),
                    _ => return Err(file(format!("`{at}label` (text, such as \"l1.1\") is missing"))),
                };
                let drive = match (t.get("displacement"), t.get("tension")) {
                    (Some(d), None) => Drive::Displacement(command(d, &format!("{at}displacement"))?),
                    (None, Some(f)) => Drive::Tension(command(f, &format!("{at}tension"))?),
                    _ => return Err(file(format!("`{at}` takes one of `displacement` (mm) or `tension` (N)"))),
                };
                s.tendons.push(TendonCommand { label, drive });
            }
        }
        s.check()?;
        Ok(Self { robot, scenario: s })
    }
}
