//! The load on a robot: tendon tensions and a tip force and moment.

use super::StaticsError;

/// Tendon tensions (N, one per tendon in the order of `ccrobot tendons`: section by section,
/// each section's tendons in order) and a force (N) and moment (N mm) at the end of the
/// backbone, in the base frame (the frame of the tip pose).
///
/// ```
/// use cc_robot::statics::Load;
/// let load = Load::tensions(vec![2.0, 0.0, 0.0]).with_tip_force([0.0, 0.0, -1.0]);
/// assert_eq!(load.tip_force[2], -1.0);
/// assert_eq!(load.tip_moment, [0.0; 3]);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Load {
    /// Tension of each tendon (N, at least 0).
    pub tensions: Vec<f64>,
    /// Force at the end of the backbone (N, base frame).
    pub tip_force: [f64; 3],
    /// Moment at the end of the backbone (N mm, base frame).
    pub tip_moment: [f64; 3],
}

impl Load {
    /// Tensions only, no tip load.
    ///
    /// ```
    /// assert_eq!(cc_robot::statics::Load::tensions(vec![1.0; 6]).tip_force, [0.0; 3]);
    /// ```
    #[must_use]
    pub fn tensions(tensions: Vec<f64>) -> Self {
        Self { tensions, tip_force: [0.0; 3], tip_moment: [0.0; 3] }
    }

    /// The same load with a tip force (N, base frame).
    ///
    /// ```
    /// let l = cc_robot::statics::Load::tensions(vec![]).with_tip_force([1.0, 0.0, 0.0]);
    /// assert_eq!(l.tip_force, [1.0, 0.0, 0.0]);
    /// ```
    #[must_use]
    pub fn with_tip_force(mut self, force: [f64; 3]) -> Self {
        self.tip_force = force;
        self
    }

    /// The same load with a tip moment (N mm, base frame).
    ///
    /// ```
    /// let l = cc_robot::statics::Load::tensions(vec![]).with_tip_moment([0.0, 0.0, 5.0]);
    /// assert_eq!(l.tip_moment[2], 5.0);
    /// ```
    #[must_use]
    pub fn with_tip_moment(mut self, moment: [f64; 3]) -> Self {
        self.tip_moment = moment;
        self
    }

    /// The load scaled by `k` (every tension, force and moment): the continuation path.
    ///
    /// ```
    /// let l = cc_robot::statics::Load::tensions(vec![2.0]).scaled(0.5);
    /// assert_eq!(l.tensions, [1.0]);
    /// ```
    #[must_use]
    pub fn scaled(&self, k: f64) -> Self {
        Self {
            tensions: self.tensions.iter().map(|t| t * k).collect(),
            tip_force: self.tip_force.map(|f| f * k),
            tip_moment: self.tip_moment.map(|m| m * k),
        }
    }

    /// Checks the load against a robot with `tendons` tendons.
    ///
    /// ```
    /// use cc_robot::statics::{Load, StaticsError};
    /// assert!(Load::tensions(vec![1.0, -1.0]).check(2).is_err());
    /// assert_eq!(Load::tensions(vec![1.0]).check(2), Err(StaticsError::TensionCount { expected: 2, got: 1 }));
    /// ```
    pub fn check(&self, tendons: usize) -> Result<(), StaticsError> {
        if self.tensions.len() != tendons {
            return Err(StaticsError::TensionCount { expected: tendons, got: self.tensions.len() });
        }
        if let Some((i, &t)) = self.tensions.iter().enumerate().find(|(_, t)| !(t.is_finite() && **t >= 0.0)) {
            return Err(StaticsError::Tension { index: i + 1, value: t });
        }
        for (what, value) in [("tip force (N)", self.tip_force), ("tip moment (N mm)", self.tip_moment)] {
            if value.iter().any(|v| !v.is_finite()) {
                return Err(StaticsError::Load { what, value });
            }
        }
        Ok(())
    }
}
