//! The backbone at an arc length: its position and orientation.

use dq_core::DualQuaternion;

/// The backbone's frame at arc length `s` (mm from the start of the first section), in the
/// base frame: the rod's cross-section (z along the backbone), turned like the section
/// that holds it (as its disks are).
///
/// ```
/// use cc_robot::statics::{Load, Statics, StaticsModel, StaticsOptions};
/// let statics = Statics::new(&cc_robot::presets::peer_robot()).unwrap();
/// let shape = statics.solve_with_stations(&Load::tensions(vec![0.0; 6]), StaticsModel::ConstantCurvature, &StaticsOptions::default(), &[300.0]).unwrap();
/// let station = &shape.stations[0];
/// assert_eq!(station.s, 300.0);
/// assert_eq!(station.position(), [0.0, 0.0, 300.0]);
/// assert_eq!(station.rotation(), [1.0, 0.0, 0.0, 0.0]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Station {
    /// Arc length (mm).
    pub s: f64,
    /// The frame (base frame).
    pub pose: DualQuaternion<f64>,
}

impl Station {
    /// The position (mm).
    ///
    /// ```
    /// let s = cc_robot::statics::Station { s: 0.0, pose: dq_core::DualQuaternion::identity() };
    /// assert_eq!(s.position(), [0.0; 3]);
    /// ```
    #[must_use]
    pub fn position(&self) -> [f64; 3] {
        self.pose.translation()
    }

    /// The orientation as a unit quaternion `[w, x, y, z]`.
    ///
    /// ```
    /// let s = cc_robot::statics::Station { s: 0.0, pose: dq_core::DualQuaternion::identity() };
    /// assert_eq!(s.rotation(), [1.0, 0.0, 0.0, 0.0]);
    /// ```
    #[must_use]
    pub fn rotation(&self) -> [f64; 4] {
        let r = self.pose.rotation();
        [r.w, r.x, r.y, r.z]
    }
}
