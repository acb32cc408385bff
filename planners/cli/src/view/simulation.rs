//! The simulation a page plays back: the `"playback"` part of `ccrobot simulate --json`
//! (times and the backbone at each), read and checked.

use serde_json::{Value, json};

/// At most this many frames go into `ccrobot simulate --json`'s playback (every k-th step,
/// the last one always).
pub const MAX_FRAMES: usize = 1000;
/// At most this many backbone points per frame (every k-th node, the tip always).
pub const MAX_POINTS: usize = 61;

/// A simulation to play back: the times (s) and the backbone (mm, base frame, base to tip)
/// at each.
///
/// ```
/// let text = r#"{"playback": {"t": [0.0, 0.1], "backbone": [[[0, 0, 0], [0, 0, 10]], [[0, 0, 0], [1, 0, 10]]]}}"#;
/// let sim = ccrobot::view::SimulationData::from_json(text).unwrap();
/// assert_eq!(sim.t, [0.0, 0.1]);
/// assert_eq!(sim.backbone[1][1], [1.0, 0.0, 10.0]);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationData {
    /// The times (s), not decreasing.
    pub t: Vec<f64>,
    /// The backbone at each time: points (mm), base to tip.
    pub backbone: Vec<Vec<[f64; 3]>>,
}

/// Every `k`-th of `n` indices, the last one always, at most `most` of them.
///
/// ```
/// assert_eq!(ccrobot::view::thinned(5, 3), [0, 2, 4]);
/// assert_eq!(ccrobot::view::thinned(4, 10), [0, 1, 2, 3]);
/// assert_eq!(ccrobot::view::thinned(7, 3), [0, 3, 6]);
/// ```
#[must_use]
pub fn thinned(n: usize, most: usize) -> Vec<usize> {
    if n == 0 {
        return Vec::new();
    }
    let every = (n - 1).div_ceil(most.max(2) - 1).max(1);
    let mut picked: Vec<usize> = (0..n).step_by(every).collect();
    if picked.last() != Some(&(n - 1)) {
        picked.push(n - 1);
    }
    picked
}

fn point(v: &Value) -> Option<[f64; 3]> {
    let a = v.as_array()?;
    match a.as_slice() {
        [x, y, z] => {
            let p = [x.as_f64()?, y.as_f64()?, z.as_f64()?];
            p.iter().all(|c| c.is_finite()).then_some(p)
        }
        _ => None,
    }
}

impl SimulationData {
    /// Reads the JSON of `ccrobot simulate --json`: its `playback` object with `t` (at least
    /// one time, not decreasing) and a `backbone` of at least two points per time. The error
    /// says what is missing or wrong.
    ///
    /// ```
    /// use ccrobot::view::SimulationData;
    /// assert!(SimulationData::from_json("{}").unwrap_err().contains("ccrobot simulate --json"));
    /// let short = r#"{"playback": {"t": [0.0], "backbone": [[[0, 0, 0]]]}}"#;
    /// assert!(SimulationData::from_json(short).unwrap_err().contains("at least two points"));
    /// ```
    pub fn from_json(text: &str) -> Result<Self, String> {
        let v: Value = serde_json::from_str(text).map_err(|e| format!("the simulation is not JSON: {e}"))?;
        let playback =
            v.get("playback").ok_or("the simulation has no `playback` (write it with `ccrobot simulate --json`)")?;
        let t: Vec<f64> = playback
            .get("t")
            .and_then(Value::as_array)
            .and_then(|a| a.iter().map(Value::as_f64).collect::<Option<Vec<_>>>())
            .filter(|t| !t.is_empty() && t.iter().all(|x| x.is_finite()))
            .ok_or("the simulation's `playback.t` must be a list of at least one finite time (s)")?;
        if t.windows(2).any(|w| w[1] < w[0]) {
            return Err("the simulation's times `playback.t` must not decrease".into());
        }
        let frames = playback
            .get("backbone")
            .and_then(Value::as_array)
            .ok_or("the simulation has no list `playback.backbone`")?;
        if frames.len() != t.len() {
            return Err(format!(
                "the simulation's `playback.backbone` has {} frames for {} times",
                frames.len(),
                t.len()
            ));
        }
        let backbone = frames
            .iter()
            .enumerate()
            .map(|(i, f)| {
                let points = f.as_array().and_then(|a| a.iter().map(point).collect::<Option<Vec<_>>>());
                match points {
                    Some(p) if p.len() >= 2 => Ok(p),
                    Some(_) => Err(format!("the simulation's `playback.backbone[{i}]` needs at least two points")),
                    None => Err(format!(
                        "the simulation's `playback.backbone[{i}]` must be a list of [x, y, z] (finite mm)"
                    )),
                }
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self { t, backbone })
    }

    /// The simulation as the page reads it (with each frame's tip).
    ///
    /// ```
    /// let text = r#"{"playback": {"t": [0.0], "backbone": [[[0, 0, 0], [0, 0, 10]]]}}"#;
    /// let sim = ccrobot::view::SimulationData::from_json(text).unwrap();
    /// assert_eq!(sim.to_json()["tip"][0][2], 10.0);
    /// ```
    #[must_use]
    pub fn to_json(&self) -> Value {
        let tip: Vec<[f64; 3]> = self.backbone.iter().filter_map(|f| f.last().copied()).collect();
        json!({"t": self.t, "backbone": self.backbone, "tip": tip})
    }
}
