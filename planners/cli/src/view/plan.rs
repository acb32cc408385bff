//! The plan a page plays back: the JSON of `ccrobot plan --json`, read and checked.

use cc_robot::{Chain, Kinematics};
use serde_json::{Value, json};

/// A trajectory to play back: times (s), configurations and tendon shortenings (mm) at
/// each, with the labels of both, as `ccrobot plan --json` prints them.
///
/// ```
/// let text = r#"{"labels": ["a"], "tendon_labels": ["l1.1"], "t": [0.0, 0.5], "q": [[0.0], [1.0]], "tendons": [[0.0], [2.0]]}"#;
/// let plan = ccrobot::view::PlanData::from_json(text).unwrap();
/// assert_eq!(plan.t, [0.0, 0.5]);
/// assert!(ccrobot::view::PlanData::from_json(r#"{"t": [0.0]}"#).unwrap_err().contains("labels"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PlanData {
    /// The coordinates' labels.
    pub labels: Vec<String>,
    /// The tendons' labels.
    pub tendon_labels: Vec<String>,
    /// The times (s), increasing.
    pub t: Vec<f64>,
    /// The configuration at each time.
    pub q: Vec<Vec<f64>>,
    /// The tendon shortenings (mm) at each time.
    pub tendons: Vec<Vec<f64>>,
}

fn strings(v: &Value, key: &str) -> Result<Vec<String>, String> {
    v.get(key)
        .and_then(Value::as_array)
        .and_then(|a| a.iter().map(|x| x.as_str().map(str::to_owned)).collect::<Option<Vec<_>>>())
        .ok_or_else(|| format!("the plan has no list of strings `{key}` (write it with `ccrobot plan --json`)"))
}

fn numbers(v: &Value, what: &str) -> Result<Vec<f64>, String> {
    v.as_array()
        .and_then(|a| a.iter().map(Value::as_f64).collect::<Option<Vec<_>>>())
        .filter(|x| x.iter().all(|x| x.is_finite()))
        .ok_or_else(|| format!("the plan's `{what}` must be a list of finite numbers"))
}

fn rows(v: &Value, key: &str, width: usize, count: usize) -> Result<Vec<Vec<f64>>, String> {
    let list = v.get(key).and_then(Value::as_array).ok_or_else(|| format!("the plan has no list `{key}`"))?;
    if list.len() != count {
        return Err(format!("the plan's `{key}` has {} rows for {count} times", list.len()));
    }
    list.iter()
        .enumerate()
        .map(|(i, row)| {
            let r = numbers(row, &format!("{key}[{i}]"))?;
            if r.len() == width {
                Ok(r)
            } else {
                Err(format!("the plan's `{key}[{i}]` has {} numbers, expected {width}", r.len()))
            }
        })
        .collect()
}

impl PlanData {
    /// Reads the JSON of `ccrobot plan --json`: `labels`, `tendon_labels`, `t` (at least one
    /// time, non-decreasing), and a row of `q` and of `tendons` per time. The error says
    /// what is missing or wrong.
    ///
    /// ```
    /// let e = ccrobot::view::PlanData::from_json("[1, 2]").unwrap_err();
    /// assert!(e.contains("labels"));
    /// assert!(ccrobot::view::PlanData::from_json("not json").unwrap_err().contains("not JSON"));
    /// ```
    pub fn from_json(text: &str) -> Result<Self, String> {
        let v: Value = serde_json::from_str(text).map_err(|e| format!("the plan is not JSON: {e}"))?;
        let labels = strings(&v, "labels")?;
        let tendon_labels = strings(&v, "tendon_labels")?;
        let t = numbers(v.get("t").unwrap_or(&Value::Null), "t")?;
        if t.is_empty() {
            return Err("the plan has no points (`t` is empty)".into());
        }
        if t.windows(2).any(|w| w[1] < w[0]) {
            return Err("the plan's times `t` must not decrease".into());
        }
        let q = rows(&v, "q", labels.len(), t.len())?;
        let tendons = rows(&v, "tendons", tendon_labels.len(), t.len())?;
        Ok(Self { labels, tendon_labels, t, q, tendons })
    }

    /// Checks that the plan is for `chain`: the same coordinates and tendons, by label.
    ///
    /// ```
    /// let text = r#"{"labels": ["a"], "tendon_labels": [], "t": [0.0], "q": [[0.0]], "tendons": [[]]}"#;
    /// let plan = ccrobot::view::PlanData::from_json(text).unwrap();
    /// assert!(plan.check(&cc_robot::presets::paper_robot()).unwrap_err().contains("phi1"));
    /// ```
    pub fn check(&self, chain: &Chain) -> Result<(), String> {
        let space = chain.space();
        if self.labels != space.labels() {
            return Err(format!(
                "the plan's coordinates ({}) are not the robot's ({}): view it with the --robot and --coords it was planned with",
                self.labels.join(", "),
                space.labels().join(", ")
            ));
        }
        let tendons: Vec<String> = space.tendon_rows().iter().map(cc_robot::TendonRow::label).collect();
        if self.tendon_labels != tendons {
            return Err(format!(
                "the plan's tendons ({}) are not the robot's ({})",
                self.tendon_labels.join(", "),
                tendons.join(", ")
            ));
        }
        Ok(())
    }

    /// The plan as the page reads it.
    ///
    /// ```
    /// let text = r#"{"labels": [], "tendon_labels": [], "t": [0.0], "q": [[]], "tendons": [[]]}"#;
    /// let plan = ccrobot::view::PlanData::from_json(text).unwrap();
    /// assert_eq!(plan.to_json()["t"][0], 0.0);
    /// ```
    #[must_use]
    pub fn to_json(&self) -> Value {
        json!({"t": self.t, "q": self.q, "tendons": self.tendons})
    }
}
