//! Robots declared with `continuum_robot!` against the runtime chain and robot files: one
//! description, two front ends, the same robot.

use std::cell::Cell;

use cc_robot::examples::{PaperRobot, PaperRobotConfiguration, Snake, SnakeConfiguration};
use cc_robot::prelude::*;
use cc_robot::presets;

/// The robot file that describes `Snake`.
const SNAKE_TOML: &str = include_str!("../../../cc-robot/robots/snake.toml");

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
    assert_eq!(PaperRobot.to_chain(), preset.with_name_of(&PaperRobot));
    assert_eq!(PaperRobot::COORDINATES, ["proximal_phi", "proximal_delta", "distal_phi", "distal_delta"]);
    assert_eq!(PaperRobot::LIMITS[0], [0.0, std::f64::consts::FRAC_PI_2]);
    let typed = PaperRobotConfiguration::from_array([0.1, 0.2, 0.3, 0.4]);
    assert_eq!(typed.distal_phi, 0.3);
    assert_eq!(PaperRobot.tip(&typed).to_array(), preset.pose(&typed.to_array()).unwrap().to_array());
}

/// The preset under the macro robot's name (the only field in which they differ).
trait WithNameOf {
    fn with_name_of(&self, k: &impl Kinematics) -> Chain;
}
impl WithNameOf for Chain {
    fn with_name_of(&self, k: &impl Kinematics) -> Chain {
        let mut spec = self.spec().clone();
        spec.name = k.model_name().to_owned();
        Chain::from_spec(spec).unwrap()
    }
}

#[test]
fn the_snake_file_and_the_snake_macro_are_one_robot() {
    let file = Chain::from_toml(SNAKE_TOML).unwrap();
    // the same description, field for field (numbers evaluated the same way)
    assert_eq!(file.spec(), &Snake::spec());
    assert_eq!(file.space(), Snake.space());
    assert_eq!(Snake::DOF, 5);
    assert_eq!(Snake::COORDINATES, ["proximal_phi", "proximal_delta", "distal_u", "distal_v", "distal_length"]);
    let mut rng = planners::Rng::new(8);
    for _ in 0..100 {
        let q = [
            rng.range(0.0, 1.5),
            rng.range(-3.0, 3.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(100.0, 140.0),
        ];
        let (a, b) = (Snake.pose(&q).unwrap(), file.pose(&q).unwrap());
        assert!(rel_close(&a.to_array(), &b.to_array(), 1e-15), "{q:?}");
        let (ja, jb) = (Snake.geometric_jacobian(&q).unwrap(), file.geometric_jacobian(&q).unwrap());
        assert!(rel_close(ja.as_slice(), jb.as_slice(), 1e-14));
        assert_eq!(Snake.tendon_shortening(&q).unwrap(), file.tendon_shortening(&q).unwrap());
    }
    // the through-routed distal tendons feel the proximal bend, turned by the 30 deg offset
    let dl = file.tendon_shortening(&[0.5, 0.0, 0.0, 0.0, 120.0]).unwrap();
    let turned = 6.0 * 0.5 * (std::f64::consts::PI / 6.0).cos();
    assert!((dl[1][0] - turned).abs() < 1e-12, "{dl:?}");
}

#[test]
fn the_default_configuration_is_straight_at_rest_lengths() {
    let q = SnakeConfiguration::default();
    assert_eq!(q, SnakeConfiguration::straight());
    assert_eq!(q.distal_length, 120.0);
    assert_eq!(q.to_array().to_vec(), Snake.straight_configuration());
}

/// A model that counts how often the solvers evaluate it: it delegates to the macro robot.
struct Counted<'a> {
    robot: &'a Snake,
    poses: Cell<usize>,
    bending_vector_poses: Cell<usize>,
}

impl Kinematics for Counted<'_> {
    fn model_name(&self) -> &str {
        "counted"
    }
    fn space(&self) -> &ConfigurationSpace {
        self.robot.space()
    }
    fn pose<S: Scalar>(&self, q: &[S]) -> Result<DualQuaternion<S>, RobotError> {
        self.poses.set(self.poses.get() + 1);
        self.robot.pose(q)
    }
    fn has_bending_vector_form(&self) -> bool {
        true
    }
    fn pose_bending_vector<S: Scalar>(&self, q: &[S]) -> Result<DualQuaternion<S>, RobotError> {
        self.bending_vector_poses.set(self.bending_vector_poses.get() + 1);
        self.robot.pose_bending_vector(q)
    }
}

#[test]
fn solvers_and_plans_evaluate_the_generated_code() {
    let target_q = [0.4, 0.3, 0.2, -0.1, 125.0];
    let target = planners::IkTarget::position(Snake.position(&target_q).unwrap());
    for solver in [planners::Solver::Pinv, planners::Solver::Dls, planners::Solver::Qp] {
        let counted = Counted { robot: &Snake, poses: Cell::new(0), bending_vector_poses: Cell::new(0) };
        let r = planners::solve(&counted, &target, None, solver, &Default::default()).unwrap();
        // (the plain pseudo-inverse has no step control for this redundant robot; issue 11)
        assert!(r.converged || solver == planners::Solver::Pinv, "{solver:?}: {r:?}");
        // iterated in (u, v) on the macro's generated `fixed_pose_bending_vector`
        assert!(counted.bending_vector_poses.get() > 0, "{solver:?}");
        assert!(counted.poses.get() > 0, "{solver:?}: the result is checked on the model's own pose");
    }
    let counted = Counted { robot: &Snake, poses: Cell::new(0), bending_vector_poses: Cell::new(0) };
    let plan = planners::trajectory::plan_task_space(&counted, None, &target, &Default::default()).unwrap();
    assert!(plan.converged);
    assert!(counted.bending_vector_poses.get() > 0 && counted.poses.get() > 0);
    assert!(PaperRobot.pose(&[0.0; 3]).is_err());
}
