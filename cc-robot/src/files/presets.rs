//! Built-in robots.

use cc_description::{LinkSpec, PoseSpec, RobotSpec, SectionSpec};

use crate::chain::Chain;
use cc_description::{Routing, TendonLayout};

/// Backbone length of each section of the paper's robot (mm).
pub const PAPER_SECTION_LENGTH: f64 = 480.0;
/// Tendon radius of the paper's robot (mm). The paper gives none; 10 mm is our choice, and it
/// only matters for tendon maps and tendon limits, not for the kinematics.
pub const PAPER_TENDON_RADIUS: f64 = 10.0;
/// The paper's IK target P2 (mm).
pub const PAPER_P2: [f64; 3] = [369.8146, 345.8315, 702.9017];
/// The straight tip position P1 of the paper's robot (mm).
pub const PAPER_P1: [f64; 3] = [0.0, 0.0, 960.0];

/// The paper's robot: two sections of 480 mm, 4 tendons each at 90 degrees and radius 10 mm,
/// routed per section (as the paper models them), limits `phi in [0, pi/2]`,
/// `delta in [-pi, pi]`, coordinates `(phi1, delta1, phi2, delta2)`.
///
/// ```
/// use cc_robot::{Kinematics, presets};
/// let robot = presets::paper_robot();
/// assert_eq!(robot.position(&[0.0; 4]).unwrap(), presets::PAPER_P1);
/// ```
#[must_use]
pub fn paper_robot() -> Chain {
    paper_robot_with(Routing::PerSection, "paper")
}

/// The paper's robot with its distal tendons running through the proximal section, as in a
/// physical robot.
///
/// ```
/// let robot = cc_robot::presets::paper_robot_through_routing();
/// let dl = cc_robot::Kinematics::space(&robot).tendon_shortening(&[0.5, 0.0, 0.0, 0.0]).unwrap();
/// assert!((dl[1][0] - 5.0).abs() < 1e-12); // the distal tendon feels the proximal bend
/// ```
#[must_use]
pub fn paper_robot_through_routing() -> Chain {
    paper_robot_with(Routing::Through, "paper (through routing)")
}

fn paper_robot_with(routing: Routing, name: &str) -> Chain {
    let section = |name: &str| {
        let mut s = SectionSpec::new(
            name,
            PAPER_SECTION_LENGTH,
            TendonLayout {
                angles: (0..4).map(|j| f64::from(j) * std::f64::consts::FRAC_PI_2).collect(),
                radius: PAPER_TENDON_RADIUS,
                routing,
                max_travel: None,
            },
        );
        s.tendons.routing = routing;
        LinkSpec::Section(s)
    };
    // Valid constants (checked by the test `presets_are_valid`): no fallible build needed.
    Chain::from_valid_spec(RobotSpec {
        name: name.to_owned(),
        base: PoseSpec::IDENTITY,
        links: vec![section("proximal"), section("distal")],
        tool: PoseSpec::IDENTITY,
    })
}

/// Young's modulus of the peer benchmark's NiTi backbone (MPa).
pub const PEER_YOUNGS_MODULUS: f64 = 54_000.0;

/// The benchmark robot of Rao, Peyron, Lilge and Burgner-Kahrs, "How to model tendon-driven
/// continuum robots and benchmark modelling performance" (Front. Robot. AI 2021): two
/// sections of 200 mm with 10 disks each, three tendons per section at 90, -30 and 210
/// degrees on a 10 mm radius, the distal ones routed through the proximal section; a solid
/// NiTi backbone of 1.4 mm diameter, `E = 54 GPa`, Poisson ratio 0.3. Coordinates
/// `(phi1, delta1, phi2, delta2)`. The same robot as `cc-robot/robots/peer.toml`.
///
/// ```
/// use cc_robot::presets;
/// let robot = presets::peer_robot();
/// let m = robot.sections().next().unwrap().mechanics.unwrap();
/// assert_eq!((m.disks, m.backbone_radius), (10, 0.7));
/// assert_eq!(cc_robot::Kinematics::position(&robot, &[0.0; 4]).unwrap(), [0.0, 0.0, 400.0]);
/// ```
#[must_use]
pub fn peer_robot() -> Chain {
    let section = |name: &str, routing: Routing| {
        let angles = [90.0_f64, -30.0, 210.0].map(f64::to_radians).to_vec();
        let mut s = SectionSpec::new(name, 200.0, TendonLayout { angles, radius: 10.0, routing, max_travel: None });
        s.mechanics = Some(cc_description::Mechanics {
            youngs_modulus: PEER_YOUNGS_MODULUS,
            shear_modulus: PEER_YOUNGS_MODULUS / (2.0 * (1.0 + 0.3)), // Poisson 0.3
            backbone_radius: 0.7,
            backbone_inner_radius: 0.0,
            disks: 10,
        });
        LinkSpec::Section(s)
    };
    Chain::from_valid_spec(RobotSpec {
        name: "peer (Rao et al. 2021)".to_owned(),
        base: PoseSpec::IDENTITY,
        links: vec![section("proximal", Routing::PerSection), section("distal", Routing::Through)],
        tool: PoseSpec::IDENTITY,
    })
}
