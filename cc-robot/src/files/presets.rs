//! Built-in robots.

use std::f64::consts::{FRAC_PI_2, PI};

use cc_description::{DhRow, JointMotion, JointPlacement, JointSpec, LinkSpec, PoseSpec, RobotSpec, SectionSpec};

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
            density: None,
            tendon_compliance: 0.0,
            pretension: 0.0,
            motor_distance: 0.0,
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

/// A revolute joint named `name` with the DH row `(d, a, alpha)` (theta offset 0) in the
/// standard or modified convention, within `limits` (rad).
fn dh_joint(name: &str, modified: bool, [d, a, alpha]: [f64; 3], limits: [f64; 2]) -> LinkSpec {
    let row = DhRow { theta: 0.0, d, a, alpha };
    let placement = if modified { JointPlacement::ModifiedDh(row) } else { JointPlacement::Dh(row) };
    LinkSpec::Joint(JointSpec::new(name, JointMotion::Revolute, limits).with_placement(placement))
}

/// The KUKA LWR4's joints: DQ Robotics' standard DH table (`d = [310, 0, 400, 0, 390, 0, 0]`
/// mm, `a = 0`, `alpha = [pi/2, -pi/2, -pi/2, pi/2, pi/2, -pi/2, 0]`, theta offsets 0) and
/// the manufacturer's limits (170 and 120 degrees, alternating).
fn lwr4_joints() -> Vec<LinkSpec> {
    const D: [f64; 7] = [310.0, 0.0, 400.0, 0.0, 390.0, 0.0, 0.0];
    const ALPHA: [f64; 7] = [FRAC_PI_2, -FRAC_PI_2, -FRAC_PI_2, FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, 0.0];
    (0..7)
        .map(|i| {
            let max = if i % 2 == 0 { 170.0_f64 } else { 120.0 }.to_radians();
            dh_joint(&format!("a{}", i + 1), false, [D[i], 0.0, ALPHA[i]], [-max, max])
        })
        .collect()
}

/// The KUKA LWR4 (7 revolute joints, standard DH), as DQ Robotics' `KukaLw4Robot`.
/// Coordinates `a1 ... a7` (rad).
///
/// ```
/// use cc_robot::{Kinematics, presets};
/// let arm = presets::kuka_lwr4();
/// assert_eq!(arm.dof(), 7);
/// assert!((arm.position(&[0.0; 7]).unwrap()[2] - 1100.0).abs() < 1e-9); // 310 + 400 + 390 mm
/// ```
#[must_use]
pub fn kuka_lwr4() -> Chain {
    Chain::from_valid_spec(RobotSpec {
        name: "kuka lwr4".to_owned(),
        base: PoseSpec::IDENTITY,
        links: lwr4_joints(),
        tool: PoseSpec::IDENTITY,
    })
}

/// The Franka Emika Panda (7 revolute joints, modified DH), as DQ Robotics'
/// `FrankaEmikaPandaRobot`: `d = [333, 0, 316, 0, 384, 0, 0]` mm, `a = [0, 0, 0, 82.5,
/// -82.5, 0, 88]` mm, `alpha = [0, -pi/2, pi/2, pi/2, -pi/2, pi/2, pi/2]`, the base 41.3 mm
/// along x, the flange 107 mm along z. Coordinates `a1 ... a7` (rad).
///
/// The joint limits are the manufacturer's (Franka's datasheet, and the `<limit>`s of the
/// Panda's URDF in `cc-robot/robots/urdf/panda.urdf`), not DQ Robotics' narrower values
/// (`[-2.3093, 2.3093]`, ...) that this preset had until the URDF import checked them. The
/// flange is the URDF's `panda_link8`, the base 41.3 mm along x from its `panda_link0`: this
/// preset's pose is `Tx(41.3) x` the URDF chain's, to 1e-9 mm (tested at 100 configurations).
///
/// ```
/// use cc_robot::{Kinematics, presets};
/// let arm = presets::franka_panda();
/// assert_eq!(arm.space().limits()[3], [-3.0718, -0.0698]);
/// ```
#[must_use]
pub fn franka_panda() -> Chain {
    const D: [f64; 7] = [333.0, 0.0, 316.0, 0.0, 384.0, 0.0, 0.0];
    const A: [f64; 7] = [0.0, 0.0, 0.0, 82.5, -82.5, 0.0, 88.0];
    const ALPHA: [f64; 7] = [0.0, -FRAC_PI_2, FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, FRAC_PI_2, FRAC_PI_2];
    const MIN: [f64; 7] = [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973];
    const MAX: [f64; 7] = [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973];
    let links =
        (0..7).map(|i| dh_joint(&format!("a{}", i + 1), true, [D[i], A[i], ALPHA[i]], [MIN[i], MAX[i]])).collect();
    Chain::from_valid_spec(RobotSpec {
        name: "franka panda".to_owned(),
        base: PoseSpec::translation([41.3, 0.0, 0.0]),
        links,
        tool: PoseSpec::translation([0.0, 0.0, 107.0]),
    })
}

/// A catheter on its actuation unit: a prismatic insertion stage along z (`[0, 250]` mm), a
/// roll joint (`[-pi, pi]`), then the paper's two sections. The same robot as
/// `cc-robot/robots/catheter.toml`. Coordinates `insertion, roll, phi1, delta1, phi2,
/// delta2`.
///
/// ```
/// use cc_robot::{Kinematics, presets};
/// let catheter = presets::catheter();
/// assert_eq!(catheter.position(&[100.0, 0.0, 0.0, 0.0, 0.0, 0.0]).unwrap(), [0.0, 0.0, 1060.0]);
/// ```
#[must_use]
pub fn catheter() -> Chain {
    let mut links = vec![
        LinkSpec::Joint(JointSpec::new("insertion", JointMotion::Prismatic, [0.0, 250.0])),
        LinkSpec::Joint(JointSpec::new("roll", JointMotion::Revolute, [-PI, PI])),
    ];
    links.extend(paper_robot().spec().links.iter().cloned());
    Chain::from_valid_spec(RobotSpec {
        name: "catheter".to_owned(),
        base: PoseSpec::IDENTITY,
        links,
        tool: PoseSpec::IDENTITY,
    })
}

/// The paper's robot as the tool of the KUKA LWR4 ([`kuka_lwr4`]'s joints, then the two
/// sections): 11 coordinates `a1 ... a7, phi1, delta1, phi2, delta2`. The same robot as
/// `cc-robot/robots/lwr4_tdcr.toml`.
///
/// ```
/// use cc_robot::{Kinematics, presets};
/// assert_eq!(presets::lwr4_tdcr().dof(), 11);
/// ```
#[must_use]
pub fn lwr4_tdcr() -> Chain {
    let mut links = lwr4_joints();
    links.extend(paper_robot().spec().links.iter().cloned());
    Chain::from_valid_spec(RobotSpec {
        name: "lwr4 + tdcr".to_owned(),
        base: PoseSpec::IDENTITY,
        links,
        tool: PoseSpec::IDENTITY,
    })
}

/// The names of the built-in robots, as `ccrobot --robot NAME` takes them.
pub const NAMES: [&str; 7] = ["paper", "paper_through", "peer", "lwr4", "panda", "catheter", "lwr4_tdcr"];

/// A built-in robot by name (see [`NAMES`]).
///
/// ```
/// use cc_robot::{Kinematics, presets};
/// assert_eq!(presets::by_name("panda").unwrap().dof(), 7);
/// assert!(presets::by_name("ur5").is_none());
/// ```
#[must_use]
pub fn by_name(name: &str) -> Option<Chain> {
    Some(match name {
        "paper" => paper_robot(),
        "paper_through" => paper_robot_through_routing(),
        "peer" => peer_robot(),
        "lwr4" => kuka_lwr4(),
        "panda" => franka_panda(),
        "catheter" => catheter(),
        "lwr4_tdcr" => lwr4_tdcr(),
        _ => return None,
    })
}
