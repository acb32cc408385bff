//! A task-space plan is one motion: its configurations are the integral of the rates it
//! reports, so central differences of `q` and of the tendon shortenings over the reported
//! points match `qd` and `tendons_d`, better as the points get denser; every point is within
//! the limits, and the tip stays on the quintic path.

use cc_robot::prelude::*;
use cc_robot::{examples::Snake, presets};
use planners::IkTarget;
use planners::trajectory::{PlanOptions, Trajectory, plan_joint_space, plan_task_space};

/// A redundant robot of three sections (7 coordinates in `(u, v)`): the middle one
/// extensible, tendons routed through with 40 mm of travel.
fn three_sections() -> Chain {
    let tendons =
        TendonLayout::evenly_spaced(4, 8.0).unwrap().with_routing(Routing::Through).with_max_travel(40.0).unwrap();
    let section = |name: &str, length: f64| {
        Section::new(name, length, tendons.clone()).unwrap().with_coordinates(Coordinates::BendingVector)
    };
    Chain::builder("three")
        .section(section("proximal", 250.0))
        .section(section("middle", 180.0).with_extension(150.0, 220.0).unwrap())
        .section(section("distal", 150.0))
        .build()
        .unwrap()
}

/// The largest mismatch between central differences and the reported rates, of the
/// coordinates and of the tendons, relative to the motion's largest rate of each, over the
/// points after `skip` seconds (the straight start is a singularity of the task).
fn rate_mismatch(t: &Trajectory, skip: f64) -> (f64, f64) {
    let dt = t.points[1].t - t.points[0].t;
    let largest = |f: &dyn Fn(&planners::trajectory::TrajectoryPoint) -> &Vec<f64>| {
        t.points.iter().flat_map(|p| f(p).iter().map(|v| v.abs())).fold(0.0, f64::max)
    };
    let (qd_max, ld_max) = (largest(&|p| &p.qd), largest(&|p| &p.tendons_d));
    let (mut q_worst, mut l_worst) = (0.0_f64, 0.0_f64);
    for k in 1..t.points.len() - 1 {
        let (before, at, after) = (&t.points[k - 1], &t.points[k], &t.points[k + 1]);
        if before.t < skip {
            continue;
        }
        for i in 0..at.q.len() {
            let fd = (after.q[i] - before.q[i]) / (2.0 * dt);
            q_worst = q_worst.max((fd - at.qd[i]).abs() / qd_max);
        }
        for i in 0..at.tendons.len() {
            let fd = (after.tendons[i] - before.tendons[i]) / (2.0 * dt);
            l_worst = l_worst.max((fd - at.tendons_d[i]).abs() / ld_max);
        }
    }
    (q_worst, l_worst)
}

fn check_one_motion<K: Kinematics>(name: &str, model: &K, target: [f64; 3], skip: f64) {
    let mut mismatches = Vec::new();
    for steps in [40, 200] {
        let options = PlanOptions { steps, duration: 2.0, ..PlanOptions::default() };
        let t = plan_task_space(model, None, &IkTarget::position(target), &options).unwrap();
        assert!(t.converged, "{name}: {:?}", t.failure);
        assert_eq!(t.points.len(), steps);
        for p in &t.points {
            model.check_limits(&p.q).unwrap();
        }
        assert!(t.max_error() <= 1e-6, "{name}: tracking error {:e} mm", t.max_error());
        let (q, l) = rate_mismatch(&t, skip);
        eprintln!(
            "{name}, {steps} points: rate mismatch {q:.2e} (q), {l:.2e} (tendons), tracking {:.2e} mm",
            t.max_error()
        );
        assert!(q < 0.01 && l < 0.01, "{name}, {steps} points: rate mismatch {q} (q), {l} (tendons)");
        mismatches.push((q, l));
    }
    assert!(mismatches[1].0 < mismatches[0].0 && mismatches[1].1 < mismatches[0].1, "{name}: {mismatches:?}");
}

#[test]
fn the_paper_robot_moves_as_one_motion() {
    // in (u, v): no chart flip of delta; the straight start is skipped
    let robot = presets::paper_robot().with_coordinates(Coordinates::BendingVector);
    check_one_motion("paper", &robot, presets::PAPER_P2, 0.3);
}

#[test]
fn a_redundant_three_section_robot_moves_as_one_motion() {
    let robot = three_sections();
    let target = robot.position(&[0.3, -0.2, 0.4, 0.3, 200.0, -0.5, 0.6]).unwrap();
    check_one_motion("three sections", &robot, target, 0.3);
}

#[test]
fn the_snake_moves_as_one_motion() {
    // the Snake's proximal section is in (phi, delta): it leaves straight at the start
    // (skipped) and does not pass through it again
    let target = Snake.position(&[0.5, 0.3, 0.2, -0.1, 130.0]).unwrap();
    check_one_motion("snake", &Snake, target, 0.3);
}

#[test]
fn a_tendon_limit_that_engages_mid_motion_is_followed_within_the_limits() {
    // on the way to this target the distal tendons reach their 15 mm travel: the rate law
    // holds them there (a velocity damper) and the plan goes on along the limit
    let target = Snake.position(&[0.6, 0.4, 0.3, -0.2, 125.0]).unwrap();
    for steps in [40, 200] {
        let options = PlanOptions { steps, duration: 2.0, ..PlanOptions::default() };
        let t = plan_task_space(&Snake, None, &IkTarget::position(target), &options).unwrap();
        assert!(t.converged, "{:?}", t.failure);
        assert!(t.max_error() <= 1e-6, "tracking error {:e} mm", t.max_error());
        let travel = t.points.iter().flat_map(|p| p.tendons.iter().map(|l| l.abs())).fold(0.0, f64::max);
        assert!(travel <= 15.0 + 1e-9 && travel > 14.9, "largest tendon travel {travel} mm");
        for p in &t.points {
            Snake.check_limits(&p.q).unwrap();
        }
        // where the limit engages the rates turn within about one point interval, so the
        // central differences there disagree more than elsewhere (reported, not bounded)
        let (q, l) = rate_mismatch(&t, 0.3);
        eprintln!(
            "snake onto its tendon limit, {steps} points: rate mismatch {q:.2e} (q), {l:.2e} (tendons), tracking {:.2e} mm",
            t.max_error()
        );
    }
}

#[test]
fn a_plan_that_a_limit_stops_names_the_point_and_never_jumps() {
    // the paper robot limited to 0.5 rad per section cannot reach P2: the plan stops
    let limited = |name: &str| {
        presets::paper_robot().sections().next().unwrap().with_name(name).unwrap().with_max_bending(0.5).unwrap()
    };
    let robot = Chain::builder("stiff").section(limited("a")).section(limited("b")).build().unwrap();
    let t = plan_task_space(&robot, None, &IkTarget::position(presets::PAPER_P2), &PlanOptions::default()).unwrap();
    let failure = t.failure.as_ref().expect("the limit stops the plan");
    assert!(!t.converged);
    assert_eq!(t.points.len(), failure.point, "the points stop before the failing one");
    assert!(failure.reason.contains("a limit holds it"), "{failure}");
    for p in &t.points {
        robot.check_limits(&p.q).unwrap();
    }
    // no jump: consecutive points are close
    let step = t.points.windows(2).map(|w| w.iter().map(|p| p.q.clone()).collect::<Vec<_>>());
    for w in step {
        let d = w[0].iter().zip(&w[1]).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(d < 0.2, "a jump of {d} rad between points");
    }
}

#[test]
fn joint_space_plans_are_one_motion_and_refuse_targets_outside_the_limits() {
    let robot = presets::paper_robot_through_routing();
    let q1 = [0.5, 0.8, 1.0, 0.6];
    let options = PlanOptions { steps: 40, ..PlanOptions::default() };
    let t = plan_joint_space(&robot, &[0.2, 0.0, 0.1, 0.0], &q1, &options).unwrap();
    let (q, l) = rate_mismatch(&t, 0.0);
    assert!(q < 0.01 && l < 0.01, "{q} {l}");
    let err = plan_joint_space(&robot, &[0.0; 4], &[2.0, 0.0, 0.0, 0.0], &options).unwrap_err();
    assert!(err.to_string().contains("phi1"), "{err}");
}
