//! Commands in time: a value (a tendon's displacement in mm or tension in N) piecewise
//! linear between given `(t, value)` points, held constant before the first and after the
//! last.

use super::DynamicsError;

/// A piecewise-linear command: `(t, value)` points with increasing times (s), held
/// constant before the first point and after the last.
///
/// ```
/// use cc_robot::dynamics::Command;
/// let ramp = Command::new(vec![(1.0, 0.0), (2.0, 10.0)]).unwrap();
/// assert_eq!(ramp.at(0.0), 0.0);
/// assert_eq!(ramp.at(1.5), 5.0);
/// assert_eq!(ramp.at(9.0), 10.0);
/// assert!(Command::new(vec![(1.0, 0.0), (1.0, 2.0)]).is_err()); // times must increase
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Command {
    points: Vec<(f64, f64)>,
}

impl Command {
    /// A command through `points` (at least one; finite; times strictly increasing).
    ///
    /// Errors: [`DynamicsError::Command`] saying which point is wrong.
    ///
    /// ```
    /// assert!(cc_robot::dynamics::Command::new(vec![]).is_err());
    /// ```
    pub fn new(points: Vec<(f64, f64)>) -> Result<Self, DynamicsError> {
        let bad = |problem: String| Err(DynamicsError::Command { problem });
        if points.is_empty() {
            return bad("a command needs at least one (t, value) point".to_owned());
        }
        for (i, &(t, v)) in points.iter().enumerate() {
            if !(t.is_finite() && v.is_finite()) {
                return bad(format!("point {} is ({t}, {v}): times and values must be finite", i + 1));
            }
            if i > 0 && t <= points[i - 1].0 {
                return bad(format!(
                    "point {} is at t = {t} s, not after point {} at {} s: times must increase",
                    i + 1,
                    i,
                    points[i - 1].0
                ));
            }
        }
        Ok(Self { points })
    }

    /// A value held at all times.
    ///
    /// ```
    /// assert_eq!(cc_robot::dynamics::Command::constant(2.5).at(100.0), 2.5);
    /// ```
    #[must_use]
    pub fn constant(value: f64) -> Self {
        Self { points: vec![(0.0, value)] }
    }

    /// The value at time `t` (s).
    ///
    /// ```
    /// let c = cc_robot::dynamics::Command::new(vec![(0.0, 1.0), (1.0, 3.0), (2.0, 3.0)]).unwrap();
    /// assert_eq!(c.at(0.25), 1.5);
    /// ```
    #[must_use]
    pub fn at(&self, t: f64) -> f64 {
        let (first, last) = (self.points[0], self.points[self.points.len() - 1]);
        if t <= first.0 {
            return first.1;
        }
        if t >= last.0 {
            return last.1;
        }
        let k = self.points.partition_point(|p| p.0 <= t);
        let ((t0, v0), (t1, v1)) = (self.points[k - 1], self.points[k]);
        v0 + (v1 - v0) * (t - t0) / (t1 - t0)
    }

    /// The points.
    ///
    /// ```
    /// assert_eq!(cc_robot::dynamics::Command::constant(1.0).points(), [(0.0, 1.0)]);
    /// ```
    #[must_use]
    pub fn points(&self) -> &[(f64, f64)] {
        &self.points
    }
}
