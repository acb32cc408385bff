//! The robot among obstacles: the four scenarios of the clearance-constrained IK, planner and
//! controller. In each, the run without the scene is shown to collide and the run with it to
//! keep the margin everywhere (plans checked again here at ten times the sample density).

use cc_robot::{Chain, DhModel, Kinematics, Obstacle, Scene, presets};
use planners::trajectory::{PlanOptions, Trajectory, plan_task_space};
use planners::{ControlOptions, Controller, IkOptions, IkTarget, PlanError, Solver, StopReason, solve};

/// The midpoint of the straight tip path from P1 to P2.
const MID: [f64; 3] = [184.9073, 172.91575, 831.45085];

fn min_clearance(scene: &Scene, robot: &Chain, qs: &[&[f64]]) -> f64 {
    qs.iter().map(|q| scene.clearance(robot, q).unwrap().nearest.distance).fold(f64::INFINITY, f64::min)
}

/// The plan's smallest clearance, at ten times the scene's sample density.
fn plan_clearance(scene: &Scene, robot: &Chain, plan: &Trajectory) -> f64 {
    let fine = scene.clone().with_points_per_section((10 * scene.sample_count(robot)).min(1000)).unwrap();
    let qs: Vec<&[f64]> = plan.points.iter().map(|p| p.q.as_slice()).collect();
    min_clearance(&fine, robot, &qs)
}

fn ik(scene: Option<&Scene>) -> IkOptions {
    IkOptions { scene: scene.cloned(), ..IkOptions::default() }
}

/// Scenario (a): P2 behind a ball on the straight tip path; (b): past two balls, through
/// the gap between them.
#[test]
fn plans_to_p2_go_around_a_ball_and_through_a_gap() {
    let robot = presets::paper_robot();
    let target = IkTarget::position(presets::PAPER_P2);
    let side = [0.683, -0.730, 0.0];
    let at = |k: f64| -> [f64; 3] { std::array::from_fn(|i| MID[i] + k * side[i]) };
    // 10 mm off the path's line: a ball dead on it is a saddle the controller cannot leave
    let ball = Scene::new(vec![Obstacle::sphere(at(10.0), 60.0).unwrap()], 2.0).unwrap();
    let gap =
        Scene::new(vec![Obstacle::sphere(at(115.0), 60.0).unwrap(), Obstacle::sphere(at(-35.0), 60.0).unwrap()], 2.0)
            .unwrap();
    let free = plan_task_space(&robot, None, &target, &PlanOptions::default()).unwrap();
    for (name, scene) in [("ball", &ball), ("gap", &gap)] {
        let collides = plan_clearance(scene, &robot, &free);
        assert!(collides < 0.0, "{name}: the plan without the scene goes through an obstacle ({collides} mm)");
        let options = PlanOptions { scene: Some(scene.clone()), ..PlanOptions::default() };
        let plan = plan_task_space(&robot, None, &target, &options).unwrap();
        assert!(plan.converged, "{name}: {:?}", plan.failure);
        let kept = plan_clearance(scene, &robot, &plan);
        assert!(kept >= scene.margin(), "{name}: {kept} mm");
        let end = plan.points.last().unwrap();
        assert!(dq_core::vec3::distance(end.reached, presets::PAPER_P2) < 1e-5, "{name}: ends at {:?}", end.reached);
        assert_eq!((plan.points[0].q[0], plan.points[0].q[2]), (0.0, 0.0), "starts straight");
        println!("{name}: without the scene {collides:.2} mm, with it {kept:.3} mm (margin {})", scene.margin());
        // the IK and the controller keep it too
        let r = solve(&robot, &target, None, Solver::Qp, &ik(Some(scene))).unwrap();
        assert!(r.converged && r.nearest.unwrap().distance >= scene.margin(), "{name}: {r:?}");
        let control = ControlOptions { scene: Some(scene.clone()), ..ControlOptions::default() };
        let run = Controller::new(&robot, target.clone(), &control).unwrap().run(&[0.0; 4], 1000).unwrap();
        assert_eq!(run.stop, StopReason::Converged, "{name}");
        assert!(run.states.iter().all(|s| s.min_clearance.unwrap() >= scene.margin()));
    }
}

/// Scenario (c): from an S-shaped start whose bend bulges 3 mm short of a wall, the tip
/// approaches the wall to 1 mm; without the scene the bulge crosses it.
#[test]
fn the_tip_approaches_a_wall_to_one_millimetre_with_no_point_across() {
    let robot = presets::paper_robot();
    let start = [0.8, 0.0, 1.5, std::f64::consts::PI];
    let bulge = robot.backbone(&start, 200).unwrap().iter().map(|p| p[0]).fold(f64::MIN, f64::max);
    let tip = robot.position(&start).unwrap();
    let x = bulge + 3.0;
    let target = IkTarget::position([x - 1.0, 0.0, tip[2]]);
    let wall = Scene::new(vec![Obstacle::half_space([x, 0.0, 0.0], [-1.0, 0.0, 0.0]).unwrap()], 0.5).unwrap();
    let free = solve(&robot, &target, Some(&start), Solver::Qp, &ik(None)).unwrap();
    assert!(free.converged);
    let crossed = min_clearance(&wall, &robot, &[&free.q]);
    assert!(crossed < 0.0, "without the scene the backbone crosses the wall ({crossed} mm)");
    let r = solve(&robot, &target, Some(&start), Solver::Qp, &ik(Some(&wall))).unwrap();
    assert!(r.converged, "{r:?}");
    let dense = wall.clone().with_points_per_section(1000).unwrap();
    assert!(min_clearance(&dense, &robot, &[&r.q]) >= wall.margin() - 0.1); // the sampling bound
    assert!(r.nearest.unwrap().distance >= wall.margin());
    let free_run =
        Controller::new(&robot, target.clone(), &ControlOptions::default()).unwrap().run(&start, 1000).unwrap();
    let qs: Vec<&[f64]> = free_run.states.iter().map(|s| s.q.as_slice()).collect();
    assert!(min_clearance(&wall, &robot, &qs) < 0.0);
    let control = ControlOptions { scene: Some(wall.clone()), ..ControlOptions::default() };
    // the resolved-rate law stops where the bulge meets the wall (a local minimum of the law,
    // which the IK's larger steps leave) and says so
    let run = Controller::new(&robot, target.clone(), &control).unwrap().run(&start, 1000).unwrap();
    assert!(run.states.iter().all(|s| s.min_clearance.unwrap() >= wall.margin()));
    let end = run.states.last().unwrap().position;
    match run.stop {
        StopReason::Converged => assert!((x - end[0] - 1.0).abs() < 1e-3, "the tip ends 1 mm from the wall: {end:?}"),
        StopReason::Obstructed => assert!(run.nearest.unwrap().distance < wall.margin() + 0.05),
        other => panic!("{other:?}"),
    }
    println!("wall: the controller stops {} at x = {:.2} mm (target {:.2})", run.stop.name(), end[0], x - 1.0);
}

/// A port 15 mm wide at z = 300 mm across the catheter's straight path, margin 2 mm,
/// sampled at 120 points per section.
fn catheter_port() -> Scene {
    Scene::new(vec![Obstacle::port([0.0, 0.0, 300.0], [0.0, 0.0, 1.0], 15.0).unwrap()], 2.0)
        .unwrap()
        .with_points_per_section(120)
        .unwrap()
}

/// The catheter planned through the port from its insertion's lower limit (0 mm) and from
/// 10 mm: the detour's spline keeps the insertion inside its limits between the waypoints
/// (a natural spline rang to -2.2e-9 mm from 0 mm, and the plan failed on it).
#[test]
fn a_plan_that_starts_on_a_limit_keeps_it() {
    let robot = presets::catheter();
    let port = catheter_port();
    let target = IkTarget::position([250.0, 100.0, 900.0]);
    let options = PlanOptions { scene: Some(port), ..PlanOptions::default() };
    for insertion in [0.0, 10.0] {
        let mut start = robot.space().straight();
        start[0] = insertion;
        let plan = plan_task_space(&robot, Some(&start), &target, &options).unwrap();
        assert!(plan.converged, "from insertion {insertion} mm: {:?}", plan.failure);
        let [lo, hi] = robot.space().limits()[0];
        assert!(plan.points.iter().all(|p| (lo..=hi).contains(&p.q[0])), "from {insertion} mm");
        assert!(plan.points.iter().all(|p| robot.space().violation(&p.q).is_none()));
    }
}

/// Scenario (d): the catheter on its insertion stage reaches past a port 15 mm wide at
/// z = 300 mm; without the scene its proximal bend crosses the wall outside the hole.
#[test]
fn the_catheter_reaches_through_a_port() {
    let robot = presets::catheter();
    let port = catheter_port();
    let target = IkTarget::position([250.0, 100.0, 900.0]);
    let free = solve(&robot, &target, None, Solver::Qp, &ik(None)).unwrap();
    assert!(free.converged);
    let crossed = port.clearance(&robot, &free.q).unwrap().nearest;
    assert!(crossed.distance < 0.0, "{crossed:?}");
    assert_eq!(crossed.point.name(), "crossing", "the bend passes through the wall between samples");
    let r = solve(&robot, &target, None, Solver::Qp, &ik(Some(&port))).unwrap();
    assert!(r.converged, "{r:?}");
    assert!(r.nearest.unwrap().distance >= port.margin());
    let fine = port.clone().with_points_per_section(1000).unwrap();
    assert!(min_clearance(&fine, &robot, &[&r.q]) >= port.margin() - 0.1);
    println!(
        "port: without the scene {:.2} mm, with it {:.2} mm at insertion {:.1} mm",
        crossed.distance,
        r.nearest.unwrap().distance,
        r.q[0]
    );
}

#[test]
fn a_blocked_target_stops_obstructed_and_names_the_obstacle() {
    let robot = presets::paper_robot();
    let far = Obstacle::sphere([0.0, -500.0, 500.0], 10.0).unwrap();
    let wall = Obstacle::half_space([300.0, 0.0, 0.0], [-1.0, 0.0, 0.0]).unwrap();
    let scene = Scene::new(vec![far, wall], 1.0).unwrap();
    let target = IkTarget::position(presets::PAPER_P2);
    let r = solve(&robot, &target, None, Solver::Qp, &ik(Some(&scene))).unwrap();
    assert_eq!(r.stop, StopReason::Obstructed);
    assert!(!r.converged);
    let n = r.nearest.unwrap();
    assert_eq!(n.obstacle, 1);
    assert!(n.distance >= 1.0 && n.distance < 1.05);
    // a plan that cannot pass fails and names the obstacle
    let plan =
        plan_task_space(&robot, None, &target, &PlanOptions { scene: Some(scene.clone()), ..PlanOptions::default() })
            .unwrap();
    assert!(!plan.converged);
    let failure = plan.failure.unwrap();
    let why = failure.to_string();
    // the straight path's first point past the wall, its time, and why no detour was found
    assert!(failure.point > 0 && failure.t > 0.0, "{why}");
    assert!(why.contains("obstacle 1 (half_space) is"), "{why}");
    assert!(why.contains("obstacle 1 (half_space) blocks the way"), "{why}");
    println!("{why}");
}

#[test]
fn scenes_are_refused_where_they_cannot_be_kept() {
    let robot = presets::paper_robot();
    let target = IkTarget::position(presets::PAPER_P2);
    let scene = Scene::new(vec![Obstacle::sphere([0.0, 0.0, 500.0], 30.0).unwrap()], 1.0).unwrap();
    // the straight start runs through the ball
    let e = solve(&robot, &target, None, Solver::Qp, &ik(Some(&scene))).unwrap_err();
    assert!(matches!(e, PlanError::StartObstructed { obstacle: 0, .. }), "{e}");
    assert!(e.to_string().contains("inside the scene's margin of 1 mm"), "{e}");
    let clear = Scene::new(vec![Obstacle::sphere([300.0, 0.0, 500.0], 30.0).unwrap()], 1.0).unwrap();
    for solver in [Solver::Pinv, Solver::Dls, Solver::Ga] {
        let e = solve(&robot, &target, None, solver, &ik(Some(&clear))).unwrap_err();
        assert!(e.to_string().contains("does not keep clearance"), "{e}");
    }
    let dh = DhModel::exact(&robot);
    let e = solve(&dh, &target, None, Solver::Qp, &ik(Some(&clear))).unwrap_err();
    assert!(e.to_string().contains("has no backbone"), "{e}");
    let bad = IkOptions { clearance_gain: 1.5, ..ik(Some(&clear)) };
    assert!(solve(&robot, &target, None, Solver::Qp, &bad).is_err());
    let _ = robot.dof();
}
