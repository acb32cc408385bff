//! Scene files: TOML with a margin, an optional sampling and `[[obstacles]]` tables; every
//! error names the line of the offending value.
//!
//! ```toml
//! margin = 2.0                 # mm, kept by every backbone point
//! points_per_section = 20      # optional
//! [[obstacles]]
//! kind = "sphere"              # center = [x, y, z], radius = r
//! center = [300, 0, 700]
//! radius = 50
//! ```

use std::ops::Range;
use std::path::Path;

use toml::de::{DeTable, DeValue};

use super::{Obstacle, Scene, SceneError};

/// The keys of each kind, in the order of [`Obstacle::KINDS`].
const KEYS: [&[&str]; 4] =
    [&["center", "radius"], &["point", "normal"], &["from", "to", "radius"], &["center", "normal", "radius"]];

/// One file's text, to turn byte offsets into lines.
struct Source<'a> {
    text: &'a str,
    file: &'a str,
}

impl Source<'_> {
    fn error(&self, at: &Range<usize>, what: impl Into<String>, message: impl Into<String>) -> SceneError {
        let line = self.text.as_bytes()[..at.start.min(self.text.len())].iter().filter(|b| **b == b'\n').count() + 1;
        SceneError::File { file: self.file.to_owned(), line, what: what.into(), message: message.into() }
    }

    fn number(&self, v: &DeValue<'_>, at: &Range<usize>, what: &str) -> Result<f64, SceneError> {
        let parsed = match v {
            DeValue::Integer(i) => i.as_str().replace('_', "").parse::<f64>().ok(),
            DeValue::Float(f) => f.as_str().replace('_', "").parse::<f64>().ok(),
            _ => None,
        };
        parsed.ok_or_else(|| self.error(at, what, "must be a number (mm)"))
    }

    fn point(&self, v: &DeValue<'_>, at: &Range<usize>, what: &str) -> Result<[f64; 3], SceneError> {
        let items =
            v.as_array().filter(|a| a.len() == 3).ok_or_else(|| self.error(at, what, "must be [x, y, z] in mm"))?;
        let mut p = [0.0; 3];
        for (slot, item) in p.iter_mut().zip(items.iter()) {
            *slot = self.number(item.get_ref(), &item.span(), what)?;
        }
        Ok(p)
    }

    fn obstacle(&self, index: usize, v: &DeValue<'_>, at: &Range<usize>) -> Result<Obstacle, SceneError> {
        let name = format!("obstacles[{index}]");
        let table = v.as_table().ok_or_else(|| self.error(at, &name, "must be an [[obstacles]] table"))?;
        let kind = table.get("kind").ok_or_else(|| {
            self.error(at, format!("{name}.kind"), format!("missing: one of {}", Obstacle::KINDS.join(", ")))
        })?;
        let kind_at = kind.span();
        let which =
            kind.get_ref().as_str().and_then(|k| Obstacle::KINDS.iter().position(|x| *x == k)).ok_or_else(|| {
                self.error(
                    &kind_at,
                    format!("{name}.kind"),
                    format!("unknown kind; one of {}", Obstacle::KINDS.join(", ")),
                )
            })?;
        let keys = KEYS[which];
        for (key, value) in table {
            if key.get_ref() != "kind" && !keys.contains(&key.get_ref().as_ref()) {
                return Err(self.error(
                    &value.span(),
                    format!("{name}.{}", key.get_ref()),
                    format!("is not a key of a {}; its keys are {}", Obstacle::KINDS[which], keys.join(", ")),
                ));
            }
        }
        let field = |key: &str| {
            table.get(key).ok_or_else(|| {
                self.error(
                    at,
                    format!("{name}.{key}"),
                    format!("missing (a {} needs {})", Obstacle::KINDS[which], keys.join(", ")),
                )
            })
        };
        let point = |key: &str| field(key).and_then(|v| self.point(v.get_ref(), &v.span(), &format!("{name}.{key}")));
        let number = |key: &str| field(key).and_then(|v| self.number(v.get_ref(), &v.span(), &format!("{name}.{key}")));
        let built = match which {
            0 => Obstacle::sphere(point("center")?, number("radius")?),
            1 => Obstacle::half_space(point("point")?, point("normal")?),
            2 => Obstacle::capsule(point("from")?, point("to")?, number("radius")?),
            _ => Obstacle::port(point("center")?, point("normal")?, number("radius")?),
        };
        // a value the constructor refused: its line
        built.map_err(|e| match e {
            SceneError::Invalid { what, message } => {
                let at = table.get(what.as_str()).map_or(at.clone(), |v| v.span());
                self.error(&at, format!("{name}.{what}"), message)
            }
            other => other,
        })
    }

    fn scene(&self) -> Result<Scene, SceneError> {
        let top = DeTable::parse(self.text).map_err(|e| SceneError::Toml { file: self.file.to_owned(), source: e })?;
        let top = top.get_ref();
        let whole = 0..0;
        let (mut margin, mut points, mut obstacles) = (None, None, Vec::new());
        for (key, value) in top {
            let (v, at) = (value.get_ref(), value.span());
            match key.get_ref().as_ref() {
                "margin" => margin = Some((self.number(v, &at, "margin")?, at)),
                "points_per_section" => {
                    let n = match v {
                        DeValue::Integer(i) => i.as_str().replace('_', "").parse::<usize>().ok(),
                        _ => None,
                    };
                    points = Some((
                        n.ok_or_else(|| self.error(&at, "points_per_section", "must be a whole number of points"))?,
                        at,
                    ));
                }
                "obstacles" => {
                    let list =
                        v.as_array().ok_or_else(|| self.error(&at, "obstacles", "must be [[obstacles]] tables"))?;
                    for (i, item) in list.iter().enumerate() {
                        obstacles.push(self.obstacle(i, item.get_ref(), &item.span())?);
                    }
                }
                other => {
                    return Err(self.error(
                        &at,
                        other,
                        "is not a key of a scene; its keys are margin, points_per_section, obstacles",
                    ));
                }
            }
        }
        let (margin, margin_at) = margin.ok_or_else(|| {
            self.error(&whole, "margin", "missing: the mm every backbone point keeps from the obstacles")
        })?;
        if obstacles.is_empty() {
            return Err(self.error(&whole, "obstacles", "a scene needs at least one [[obstacles]] table"));
        }
        let scene = Scene::new(obstacles, margin).map_err(|e| self.relocate(e, &margin_at))?;
        match points {
            Some((n, at)) => scene.with_points_per_section(n).map_err(|e| self.relocate(e, &at)),
            None => Ok(scene),
        }
    }

    fn relocate(&self, e: SceneError, at: &Range<usize>) -> SceneError {
        match e {
            SceneError::Invalid { what, message } => self.error(at, what, message),
            other => other,
        }
    }
}

impl Scene {
    /// Reads a scene from TOML text (errors say `scene:LINE`).
    ///
    /// Errors: text that is not TOML, a missing margin, no obstacle, an unknown kind or key,
    /// a value out of range ([`SceneError::File`] with its line).
    ///
    /// ```
    /// let text = "margin = 2.0\n[[obstacles]]\nkind = 'sphere'\ncenter = [300, 0, 700]\nradius = 50";
    /// let scene = cc_robot::Scene::from_toml(text).unwrap();
    /// assert_eq!((scene.margin(), scene.obstacles().len()), (2.0, 1));
    /// let e = cc_robot::Scene::from_toml("margin = 1\n[[obstacles]]\nkind = 'cube'").unwrap_err();
    /// assert_eq!(e.to_string(), "scene:3: obstacles[0].kind: unknown kind; one of sphere, half_space, capsule, port");
    /// ```
    pub fn from_toml(text: &str) -> Result<Self, SceneError> {
        Source { text, file: "scene" }.scene()
    }

    /// Reads a scene file (errors say `FILE:LINE`).
    ///
    /// Errors: those of [`from_toml`](Self::from_toml), and a file that cannot be read.
    ///
    /// ```
    /// assert!(cc_robot::Scene::from_file("/no/such/scene.toml").is_err());
    /// ```
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, SceneError> {
        let path = path.as_ref();
        let shown = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| SceneError::Io { path: shown.clone(), source })?;
        Source { text: &text, file: &shown }.scene()
    }
}
