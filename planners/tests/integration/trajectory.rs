//! The quintic task-space trajectory of the paper's Fig. 6.

use cc_robot::prelude::*;
use cc_robot::presets;
use planners::IkTarget;
use planners::trajectory::{PlanOptions, plan_joint_space, plan_task_space, quintic};

#[test]
fn quintic_has_zero_rate_at_both_ends_and_matches_finite_differences() {
    assert_eq!(quintic(0.0), (0.0, 0.0, 0.0));
    assert_eq!(quintic(1.0), (1.0, 0.0, 0.0));
    for k in 1..20 {
        let t = k as f64 / 20.0;
        let h = 1e-6;
        let (s, sd, sdd) = quintic(t);
        let (sp, sdp, _) = quintic(t + h);
        let (sm, sdm, _) = quintic(t - h);
        assert!((sd - (sp - sm) / (2.0 * h)).abs() < 1e-7);
        assert!((sdd - (sdp - sdm) / (2.0 * h)).abs() < 1e-6);
        assert!((0.0..=1.0).contains(&s));
    }
}

#[test]
fn task_space_plan_from_p1_to_p2() {
    let robot = presets::paper_robot();
    let t = plan_task_space(&robot, None, &IkTarget::position(presets::PAPER_P2), &PlanOptions::default()).unwrap();
    assert_eq!(t.points.len(), 50);
    assert!(t.converged);
    assert!(t.max_error() < 1e-6, "tracking error {}", t.max_error());
    let (first, last) = (&t.points[0], &t.points[49]);
    assert_eq!(first.reached, presets::PAPER_P1);
    for i in 0..3 {
        assert!((last.reached[i] - presets::PAPER_P2[i]).abs() < 1e-6);
    }
    // at rest at both ends (at the end only the feedback on a sub-micrometre error moves)
    assert!(first.qd.iter().chain(&first.qdd).all(|v| v.abs() < 1e-12), "{first:?}");
    assert!(last.qd.iter().chain(&last.qdd).all(|v| v.abs() < 1e-5), "{last:?}");
    // the planned path is the straight line P1 -> P2
    for p in &t.points {
        let s = (p.planned[2] - 960.0) / (presets::PAPER_P2[2] - 960.0);
        assert!((p.planned[0] - s * presets::PAPER_P2[0]).abs() < 1e-9);
    }
    // the exact rates agree with central differences of the IK path, away from the kink of
    // (phi, delta) where section 1 passes through straight (phi1 -> 0, delta1 flips by pi)
    assert_rates_match_differences(&t, |p| p.q[0] > 0.05 && p.q[2] > 0.05);
    // in (u, v) the same path is smooth everywhere
    let uv = robot.with_coordinates(Coordinates::BendingVector);
    let t_uv = plan_task_space(&uv, None, &IkTarget::position(presets::PAPER_P2), &PlanOptions::default()).unwrap();
    assert!(t_uv.max_error() < 1e-6);
    assert_rates_match_differences(&t_uv, |_| true);
}

fn assert_rates_match_differences(
    t: &planners::trajectory::Trajectory,
    usable: impl Fn(&planners::trajectory::TrajectoryPoint) -> bool,
) {
    let dt = t.points[1].t - t.points[0].t;
    let mut checked = 0;
    for k in 2..t.points.len() - 2 {
        if !(usable(&t.points[k - 1]) && usable(&t.points[k]) && usable(&t.points[k + 1])) {
            continue;
        }
        for i in 0..t.labels.len() {
            let fd = (t.points[k + 1].q[i] - t.points[k - 1].q[i]) / (2.0 * dt);
            let fdd = (t.points[k + 1].q[i] - 2.0 * t.points[k].q[i] + t.points[k - 1].q[i]) / (dt * dt);
            let (qd, qdd) = (t.points[k].qd[i], t.points[k].qdd[i]);
            assert!((qd - fd).abs() < 2e-2 * (1.0 + qd.abs()), "step {k} {}: {qd} vs {fd}", t.labels[i]);
            assert!((qdd - fdd).abs() < 5e-2 * (1.0 + qdd.abs()), "step {k} {}: {qdd} vs {fdd}", t.labels[i]);
            checked += 1;
        }
    }
    assert!(checked > 100, "only {checked} rates checked");
}

#[test]
fn pose_plans_follow_the_screw_path() {
    // six coordinates: the intermediate poses of the screw path are reachable
    let paper = presets::paper_robot();
    let section = paper.sections().next().unwrap().clone();
    let third = section.with_name("third").unwrap();
    let second = section.with_name("second").unwrap();
    let robot = Chain::builder("three").section(section).section(second).section(third).build().unwrap();
    // (from a bent start: at straight the Jacobian has rank 4, no z translation or twist)
    let start = [0.3, 0.2, 0.4, 1.5, 0.3, -0.5];
    let goal = robot.pose(&[0.4, 0.3, 0.5, 1.0, 0.3, 0.0]).unwrap();
    let t =
        plan_task_space(&robot, Some(&start), &IkTarget::pose(&goal), &PlanOptions { steps: 20, ..Default::default() })
            .unwrap();
    assert!(t.converged && t.max_error() < 1e-6, "converged {} error {}", t.converged, t.max_error());
    assert!(t.points.iter().all(|p| p.qd.iter().all(|v| v.is_finite())));
    let q = &t.points[19].q;
    let reached = robot.pose(q).unwrap();
    assert!((reached.real.dot(goal.real).abs() - 1.0).abs() < 1e-12);
}

#[test]
fn joint_space_plan_is_analytic() {
    let robot = presets::paper_robot();
    let q1 = [0.5, 0.8, 1.0, 0.6];
    let t = plan_joint_space(&robot, &[0.0; 4], &q1, &PlanOptions::default()).unwrap();
    assert_eq!(t.points[49].q, q1.to_vec());
    assert!(t.points[0].qd.iter().all(|v| *v == 0.0));
}

#[test]
fn bad_plans_are_errors() {
    let robot = presets::paper_robot();
    let target = IkTarget::position(presets::PAPER_P2);
    assert!(plan_task_space(&robot, None, &target, &PlanOptions { steps: 1, ..Default::default() }).is_err());
    assert!(plan_task_space(&robot, None, &target, &PlanOptions { duration: 0.0, ..Default::default() }).is_err());
    assert!(plan_task_space(&robot, None, &IkTarget::position([f64::NAN; 3]), &PlanOptions::default()).is_err());
    assert!(plan_task_space(&robot, Some(&[3.0, 0.0, 0.0, 0.0]), &target, &PlanOptions::default()).is_err());
}

#[test]
fn accelerations_are_the_time_derivative_of_the_rates_on_a_redundant_robot() {
    // four coordinates, a three-row position task: qdd must include the derivative of J+
    // (its null-space part), which the formula J+ (xdd - Jd qd) alone misses by 1-13 %
    let robot = presets::paper_robot().with_coordinates(Coordinates::BendingVector);
    let start = [0.4, -0.3, 0.6, 0.5];
    let target = IkTarget::position([250.0, 150.0, 820.0]);
    let options = PlanOptions { steps: 2001, ..PlanOptions::default() };
    let t = plan_task_space(&robot, Some(&start), &target, &options).unwrap();
    assert!(t.converged && t.max_error() < 1e-6);
    let dt = t.points[1].t - t.points[0].t;
    let mut worst = 0.0_f64;
    for k in (50..1950).step_by(25) {
        let (before, at, after) = (&t.points[k - 1], &t.points[k], &t.points[k + 1]);
        for i in 0..4 {
            let fd = (after.qd[i] - before.qd[i]) / (2.0 * dt);
            worst = worst.max((at.qdd[i] - fd).abs() / (1.0 + fd.abs()));
        }
    }
    eprintln!("worst relative difference {worst:e}");
    assert!(worst < 1e-4, "qdd differs from d/dt qd by {worst} (relative)");
}

#[test]
fn plans_near_the_bending_limit_stay_within_the_limits_and_say_where_they_fail() {
    // targets of configurations near phi_max: the straight-line path from P1 may leave the
    // workspace; the plan never errs on its own intermediate points, every point lies within
    // the limits, and a failure names its point
    let robot = presets::paper_robot();
    for q in [[1.5, 0.3, 1.5, -0.4], [1.55, 2.0, 1.2, 0.4], [1.5705, 0.3, 1.5705, -2.9], [1.2, -1.0, 1.56, 1.0]] {
        let target = IkTarget::position(robot.position(&q).unwrap());
        let t = plan_task_space(&robot, None, &target, &PlanOptions::default()).unwrap();
        for p in &t.points {
            robot.check_limits(&p.q).unwrap();
        }
        match &t.failure {
            None => assert!(t.converged && t.max_error() < 1e-6),
            Some(f) => {
                // the points stop before the one the motion cannot reach, and say why
                assert!(!t.converged && f.point > 0 && f.point == t.points.len(), "{f}");
                assert!(f.to_string().starts_with(&format!("point {}", f.point)), "{f}");
                assert!(f.reason.contains("off the path"), "{f}");
            }
        }
    }
}

#[test]
fn every_point_carries_the_tendons_motion_exactly() {
    let robot = presets::paper_robot_through_routing();
    let target = planners::IkTarget::position(presets::PAPER_P2);
    let t = plan_task_space(&robot, None, &target, &PlanOptions::default()).unwrap();
    assert_eq!(t.tendon_labels.len(), 8);
    for p in t.points.iter().skip(1) {
        // (computed in (u, v) while planning) equal the model's own tendon motion
        let m = robot.space().tendon_motion(&p.q, &p.qd, &p.qdd).unwrap();
        let close =
            |a: &[f64], b: &[f64], tol: f64| a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol * (1.0 + y.abs()));
        assert!(close(&p.tendons, &m.shortening, 1e-9), "{:?} vs {:?}", p.tendons, m.shortening);
        assert!(close(&p.tendons_d, &m.rate, 1e-7), "t = {}: {:?} vs {:?}", p.t, p.tendons_d, m.rate);
        assert!(close(&p.tendons_dd, &m.acceleration, 1e-6), "t = {}: {:?} vs {:?}", p.t, p.tendons_dd, m.acceleration);
    }
    // the rates integrate to the shortenings: trapezoid rule between points
    for w in t.points.windows(2) {
        let dt = w[1].t - w[0].t;
        for i in 0..8 {
            let predicted = w[0].tendons[i] + 0.5 * dt * (w[0].tendons_d[i] + w[1].tendons_d[i]);
            assert!((predicted - w[1].tendons[i]).abs() < 0.05, "tendon {i} at t = {}", w[1].t);
        }
    }
}

#[test]
fn joint_space_plans_take_the_short_way_round_for_delta() {
    let robot = presets::paper_robot();
    let t = plan_joint_space(&robot, &[0.5, 3.0, 0.2, 0.0], &[0.5, -3.0, 0.2, 0.0], &PlanOptions::default()).unwrap();
    let total = 2.0 * std::f64::consts::PI - 6.0;
    let mid = &t.points[t.points.len() / 2];
    assert!(mid.qd[1] > 0.0, "turning up through pi");
    let travelled: f64 = t.points.windows(2).map(|w| cc_robot::wrap_angle(w[1].q[1] - w[0].q[1])).sum();
    assert!((travelled - total).abs() < 1e-12, "{travelled}");
    assert!(t.points.iter().all(|p| p.q[1] > -std::f64::consts::PI && p.q[1] <= std::f64::consts::PI));
    assert_eq!(t.points.last().unwrap().q[1], -3.0);
    assert_eq!(t.points[0].q[1], 3.0);
    // the tip moves continuously: no jump where delta wraps
    let max_step = t.points.windows(2).map(|w| dq_core::vec3::distance(w[0].reached, w[1].reached)).fold(0.0, f64::max);
    assert!(max_step < 5.0, "{max_step} mm");
    // a section whose delta range is narrower moves inside its range
    let narrow = robot.sections().next().unwrap().with_delta(-3.1, 3.1).unwrap();
    let chain =
        Chain::builder("narrow").section(narrow.clone()).section(narrow.with_name("b").unwrap()).build().unwrap();
    let t = plan_joint_space(&chain, &[0.5, 3.0, 0.2, 0.0], &[0.5, -3.0, 0.2, 0.0], &PlanOptions::default()).unwrap();
    assert!(t.points.iter().all(|p| chain.space().within_limits(&p.q)));
}

#[test]
fn a_pointing_target_is_planned_along_the_shortest_turn_of_the_tool_axis() {
    // a pose path needs six coordinates at least: two extensible sections, one twisting
    let base = presets::paper_robot().sections().next().unwrap().clone();
    let a = base.with_extension(400.0, 520.0).unwrap();
    let b = base.with_name("b").unwrap().with_extension(400.0, 520.0).unwrap().with_twist(-0.8, 0.8).unwrap();
    let robot = Chain::builder("seven").section(a).section(b).build().unwrap();
    let x = robot.pose(&[0.5, 0.3, 470.0, 0.8, 1.2, 500.0, 0.1]).unwrap();
    let axis = x.real.rotate([0.0, 0.0, 1.0]);
    let target = planners::IkTarget::pointing(x.translation(), axis).unwrap();
    let t = plan_task_space(&robot, None, &target, &PlanOptions::default()).unwrap();
    assert!(t.converged, "{:?}", t.failure);
    let last = t.points.last().unwrap();
    let z = robot.pose(&last.q).unwrap().real.rotate([0.0, 0.0, 1.0]);
    assert!(dq_core::vec3::distance(z, axis) < 1e-8);
    assert!(last.error < 1e-6);
}
