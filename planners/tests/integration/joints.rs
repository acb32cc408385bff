//! IK and plans of robots with rigid joints: a catheter on its insertion stage, the paper's
//! robot on a 7-axis arm, and an arm alone.

use cc_robot::prelude::*;
use cc_robot::presets;
use dq_core::vec3::distance;
use planners::trajectory::{PlanOptions, plan_joint_space, plan_task_space};
use planners::{IkOptions, IkTarget, Solver, solve};

#[test]
fn the_catheter_reaches_beyond_its_sections_with_the_insertion_in_its_limits() {
    let catheter = presets::catheter();
    // above z = 960 mm, the sections' own reach: only insertion gets there
    for target in [[100.0, 50.0, 1100.0], [-200.0, 120.0, 1050.0], [30.0, -40.0, 1180.0]] {
        for solver in [Solver::Qp, Solver::Dls] {
            let r = solve(&catheter, &IkTarget::position(target), None, solver, &IkOptions::default()).unwrap();
            assert!(r.converged && r.position_error < 1e-6, "{solver:?} {target:?}: {r:?}");
            assert!(distance(catheter.position(&r.q).unwrap(), target) < 1e-6);
            catheter.check_limits(&r.q).unwrap();
            assert!(r.q[0] > 0.0 && r.q[0] <= 250.0, "insertion {}", r.q[0]);
        }
    }
    // beyond the stage's 250 mm: the QP stops at the limit and says it did not converge
    let far =
        solve(&catheter, &IkTarget::position([0.0, 0.0, 1300.0]), None, Solver::Qp, &IkOptions::default()).unwrap();
    assert!(!far.converged);
    catheter.check_limits(&far.q).unwrap();
    assert!((far.q[0] - 250.0).abs() < 1e-6, "{far:?}");
}

#[test]
fn the_qp_keeps_an_arms_joint_limits() {
    // the Panda's fourth joint must stay in [-3.0718, -0.0698]: straight up is outside it
    let panda = presets::franka_panda();
    let start = panda.straight_configuration();
    panda.check_limits(&start).unwrap();
    let target = panda.position(&[0.3, 0.2, -0.1, -1.5, 0.2, 1.7, 0.4]).unwrap();
    let r = solve(&panda, &IkTarget::position(target), None, Solver::Qp, &IkOptions::default()).unwrap();
    assert!(r.converged, "{r:?}");
    panda.check_limits(&r.q).unwrap();
    let up = solve(&panda, &IkTarget::position([0.0, 0.0, 1300.0]), None, Solver::Qp, &IkOptions::default()).unwrap();
    panda.check_limits(&up.q).unwrap();
}

#[test]
fn plans_of_hybrid_robots_stay_within_every_limit() {
    let robot = presets::lwr4_tdcr();
    let q1: Vec<f64> = (0..11).map(|i| 0.05 * (i as f64 + 1.0)).collect();
    let target = robot.position(&q1).unwrap();
    let options = PlanOptions { steps: 40, ..PlanOptions::default() };
    let t = plan_task_space(&robot, None, &IkTarget::position(target), &options).unwrap();
    assert!(t.converged, "{:?}", t.failure);
    assert!(t.max_error() <= 1e-6);
    for p in &t.points {
        robot.check_limits(&p.q).unwrap();
    }
    let catheter = presets::catheter();
    let j =
        plan_joint_space(&catheter, &catheter.straight_configuration(), &[120.0, 1.0, 0.4, 0.2, 0.3, -0.5], &options)
            .unwrap();
    for p in &j.points {
        catheter.check_limits(&p.q).unwrap();
    }
    // a joint-space target outside a joint's limits is refused, naming the joint
    let e =
        plan_joint_space(&catheter, &catheter.straight_configuration(), &[300.0, 0.0, 0.0, 0.0, 0.0, 0.0], &options)
            .unwrap_err();
    assert!(e.to_string().contains("insertion"), "{e}");
}
