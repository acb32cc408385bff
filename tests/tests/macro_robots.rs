//! Robots declared with `continuum_robot!` against the runtime chain and robot files.

use cc_robot::examples::{PaperRobot, PaperRobotConfiguration};
use cc_robot::prelude::*;
use cc_robot::{continuum_robot, presets};

continuum_robot! {
    /// Three sections with a rigid spacer, an extensible distal section, 3 tendons each.
    pub struct ThreeSections {
        base { translation: [0.0, 0.0, 50.0] }
        section proximal { length: 200.0, tendons: 3, radius: 8.0, routing: through, max_travel: 20.0 }
        offset { translation: [0.0, 0.0, 15.0], axis: [0.0, 0.0, 1.0], angle: pi / 6 }
        section middle { length: 150.0, tendons: [0.0, 2.0943951023931953, 4.1887902047863905], radius: 7.0, coordinates: uv, max_bending: 1.2 }
        section distal { length: 100.0, tendons: 3, radius: 6.0, extension: [80.0, 120.0], twist: [-0.5, 0.5] }
        tool { translation: [0.0, 0.0, 5.0] }
    }
}

const THREE_SECTIONS_TOML: &str = r#"
name = "ThreeSections"
[base]
translation = [0.0, 0.0, 50.0]
[[links]]
kind = "section"
name = "proximal"
length = 200.0
tendons = { count = 3, radius = 8.0, routing = "through", max_travel = 20.0 }
[[links]]
kind = "offset"
translation = [0.0, 0.0, 15.0]
axis = [0.0, 0.0, 1.0]
angle = 0.5235987755982988
[[links]]
kind = "section"
name = "middle"
length = 150.0
coordinates = "uv"
max_bending = 1.2
tendons = { angles = [0.0, 2.0943951023931953, 4.1887902047863905], radius = 7.0 }
[[links]]
kind = "section"
name = "distal"
length = 100.0
extension = [80.0, 120.0]
twist = [-0.5, 0.5]
tendons = { count = 3, radius = 6.0 }
[tool]
translation = [0.0, 0.0, 5.0]
"#;

fn rel_close(a: &[f64], b: &[f64], tol: f64) -> bool {
    let scale = a.iter().chain(b).fold(1.0_f64, |m, v| m.max(v.abs()));
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol * scale)
}

#[test]
fn the_macro_paper_robot_equals_the_preset() {
    let preset = presets::paper_robot();
    let mut rng = planners::Rng::new(3);
    for _ in 0..200 {
        let q = [rng.range(0.0, 1.5), rng.range(-3.0, 3.0), rng.range(0.0, 1.5), rng.range(-3.0, 3.0)];
        let (a, b) = (PaperRobot.pose(&q).unwrap(), preset.pose(&q).unwrap());
        assert!(rel_close(&a.to_array(), &b.to_array(), 1e-15), "{q:?}");
        let (ja, jb) = (PaperRobot.geometric_jacobian(&q).unwrap(), preset.geometric_jacobian(&q).unwrap());
        assert!(rel_close(ja.as_slice(), jb.as_slice(), 1e-15));
    }
    assert_eq!(PaperRobot.to_chain().sections().count(), 2);
    assert_eq!(PaperRobot::COORDINATES, ["proximal_phi", "proximal_delta", "distal_phi", "distal_delta"]);
    assert_eq!(PaperRobot::LIMITS[0], [0.0, std::f64::consts::FRAC_PI_2]);
    let typed = PaperRobotConfiguration::from_array([0.1, 0.2, 0.3, 0.4]);
    assert_eq!(typed.distal_phi, 0.3);
    assert_eq!(PaperRobot.tip(&typed).to_array(), preset.pose(&typed.to_array()).unwrap().to_array());
}

#[test]
fn a_three_section_macro_robot_equals_its_robot_file() {
    let file = Chain::from_toml(THREE_SECTIONS_TOML).unwrap();
    assert_eq!(ThreeSections::DOF, 8);
    assert_eq!(file.dof(), 8);
    let mut rng = planners::Rng::new(8);
    for _ in 0..100 {
        let q = [
            rng.range(0.0, 1.5),
            rng.range(-3.0, 3.0),
            rng.range(-0.8, 0.8),
            rng.range(-0.8, 0.8),
            rng.range(0.0, 1.5),
            rng.range(-3.0, 3.0),
            rng.range(80.0, 120.0),
            rng.range(-0.5, 0.5),
        ];
        let (a, b) = (ThreeSections.pose(&q).unwrap(), file.pose(&q).unwrap());
        assert!(rel_close(&a.to_array(), &b.to_array(), 1e-14), "{q:?}");
        let (ja, jb) = (ThreeSections.geometric_jacobian(&q).unwrap(), file.geometric_jacobian(&q).unwrap());
        assert!(rel_close(ja.as_slice(), jb.as_slice(), 1e-13));
        // the macro's description is the same robot
        assert_eq!(ThreeSections.to_chain().tendon_shortening(&q).unwrap(), file.tendon_shortening(&q).unwrap());
    }
    assert_eq!(ThreeSections.to_chain().limits(), file.limits());
    assert_eq!(ThreeSectionsConfiguration::straight().distal_length, 100.0);
}

#[test]
fn solvers_take_macro_robots() {
    let r = planners::solve(
        &PaperRobot,
        &planners::IkTarget::position(presets::PAPER_P2),
        None,
        planners::Solver::Qp,
        &Default::default(),
    )
    .unwrap();
    assert!(r.converged && r.position_error < 1e-9);
    assert!(PaperRobot.pose(&[0.0; 3]).is_err());
}
