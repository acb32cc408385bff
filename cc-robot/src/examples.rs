//! Robots declared with [`continuum_robot!`](crate::continuum_robot), ready to use.
//!
//! ```
//! use cc_robot::Kinematics;
//! use cc_robot::examples::{PaperRobot, PaperRobotConfiguration};
//! let q = PaperRobotConfiguration { proximal_phi: 0.7, proximal_delta: 0.4, ..Default::default() };
//! let tip = PaperRobot.tip(&q);
//! assert_eq!(PaperRobot::DOF, 4);
//! assert!((tip.translation()[2] - 808.873521).abs() < 1e-6);
//! ```

crate::continuum_robot! {
    /// The robot of Li, Wang & Liu (2023): two sections of 480 mm, 4 tendons at 10 mm,
    /// `phi in [0, pi/2]`, `delta in [-pi, pi]`: the same robot as
    /// [`presets::paper_robot`](crate::presets::paper_robot).
    #[derive(Debug, Clone, Copy, Default)]
    pub struct PaperRobot {
        section proximal { length: 480.0, tendons: 4, radius: 10.0, max_bending: pi / 2, delta: [-pi, pi] }
        section distal { length: 480.0, tendons: 4, radius: 10.0, max_bending: pi / 2, delta: [-pi, pi] }
    }
}
