//! Robots declared with [`continuum_robot!`](crate::continuum_robot), ready to use: the
//! paper's robot, a gripper with an offset and an extensible section, the Snake, the peer
//! benchmark robot with its mechanics (for statics), and two robots with joints: a catheter
//! on its insertion stage and the paper's robot on a 7-axis arm.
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

crate::continuum_robot! {
    /// Two sections with a 20 mm spacer turned by 30 degrees, an extensible distal section
    /// with through-routed tendons, and a tool offset (the code-generation example).
    #[derive(Debug, Clone, Copy, Default)]
    pub struct Gripper {
        section shoulder { length: 300.0, tendons: 4, radius: 9.0, max_bending: pi / 2 }
        offset { translation: [0.0, 0.0, 20.0], axis: [0.0, 0.0, 1.0], angle: 30 deg }
        section wrist { length: 120.0, tendons: 3, radius: 6.0, extension: [100.0, 140.0], routing: through }
        tool { translation: [0.0, 0.0, 10.0] }
    }
}

crate::continuum_robot! {
    /// The robot of `cc-robot/robots/snake.toml`, declared with the macro: the same
    /// description key for key (the tests check that the two are one robot).
    #[derive(Debug, Clone, Copy, Default)]
    pub struct Snake {
        base { translation: [0.0, 0.0, 10.0] }
        section proximal { length: 300.0, tendons: 4, radius: 9.0, max_bending: pi / 2, delta: [-pi, pi] }
        offset { translation: [0.0, 0.0, 20.0], axis: [0.0, 0.0, 1.0], angle: 30 deg }
        section distal { length: 120.0, tendons: [0.0, 2 * pi / 3, 4 * pi / 3], radius: 6.0,
                         routing: through, coordinates: uv, extension: [100.0, 140.0], max_travel: 15.0 }
        tool { translation: [0.0, 0.0, 15.0], axis: [1.0, 0.0, 0.0], angle: pi / 2 }
    }
}

crate::continuum_robot! {
    /// The statics benchmark robot of Rao et al. (2021), with its mechanics: the same robot
    /// as [`presets::peer_robot`](crate::presets::peer_robot) and `cc-robot/robots/peer.toml`.
    #[derive(Debug, Clone, Copy, Default)]
    pub struct PeerRobot {
        section proximal { length: 200.0, tendons: [90 deg, -30 deg, 210 deg], radius: 10.0,
                           youngs_modulus: 54000.0, poisson: 0.3, backbone_radius: 0.7, disks: 10 }
        section distal { length: 200.0, tendons: [90 deg, -30 deg, 210 deg], radius: 10.0, routing: through,
                         youngs_modulus: 54000.0, poisson: 0.3, backbone_radius: 0.7, disks: 10 }
    }
}

crate::continuum_robot! {
    /// A catheter on its actuation unit: an insertion stage (`insertion`, mm), a roll joint
    /// (`roll`, rad), then the paper's two sections: the same robot as
    /// [`presets::catheter`](crate::presets::catheter) and `cc-robot/robots/catheter.toml`.
    #[derive(Debug, Clone, Copy, Default)]
    pub struct Catheter {
        joint insertion { motion: prismatic, limits: [0.0, 250.0] }
        joint roll { motion: revolute, limits: [-180 deg, 180 deg] }
        section proximal { length: 480.0, tendons: 4, radius: 10.0 }
        section distal { length: 480.0, tendons: 4, radius: 10.0 }
    }
}

crate::continuum_robot! {
    /// The paper's robot as the tool of a KUKA LWR4 (DQ Robotics' standard DH table): the
    /// same robot as [`presets::lwr4_tdcr`](crate::presets::lwr4_tdcr) and
    /// `cc-robot/robots/lwr4_tdcr.toml`.
    #[derive(Debug, Clone, Copy, Default)]
    pub struct Lwr4Tdcr {
        joint a1 { motion: revolute, limits: [-170 deg, 170 deg], convention: dh, d: 310.0, alpha: 90 deg }
        joint a2 { motion: revolute, limits: [-120 deg, 120 deg], convention: dh, alpha: -90 deg }
        joint a3 { motion: revolute, limits: [-170 deg, 170 deg], convention: dh, d: 400.0, alpha: -90 deg }
        joint a4 { motion: revolute, limits: [-120 deg, 120 deg], convention: dh, alpha: 90 deg }
        joint a5 { motion: revolute, limits: [-170 deg, 170 deg], convention: dh, d: 390.0, alpha: 90 deg }
        joint a6 { motion: revolute, limits: [-120 deg, 120 deg], convention: dh, alpha: -90 deg }
        joint a7 { motion: revolute, limits: [-170 deg, 170 deg], convention: dh }
        section proximal { length: 480.0, tendons: 4, radius: 10.0 }
        section distal { length: 480.0, tendons: 4, radius: 10.0 }
    }
}
