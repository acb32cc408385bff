//! Targets (position, pose, pointing direction, weights) and stop reasons.

use cc_robot::prelude::*;
use planners::{IkOptions, IkTarget, Rng, Solver, StopReason, solve};

/// Seven coordinates: two extensible sections, the distal one twisting.
fn seven() -> Chain {
    let base = presets::paper_robot().sections().next().unwrap().clone();
    let a = base.with_extension(400.0, 520.0).unwrap();
    let b = base.with_name("b").unwrap().with_extension(400.0, 520.0).unwrap().with_twist(-0.8, 0.8).unwrap();
    Chain::builder("seven").section(a).section(b).build().unwrap()
}

/// Configurations inside the limits (bends up to 1.2 rad).
fn reachable(robot: &Chain, rng: &mut Rng, n: usize) -> Vec<Vec<f64>> {
    (0..n)
        .map(|_| {
            let space = robot.space();
            space
                .limits()
                .iter()
                .zip(space.kinds())
                .map(|([lo, hi], kind)| {
                    let (lo, hi) = match kind.role {
                        CoordinateRole::Phi => (0.0, 1.2),
                        CoordinateRole::Length => (*lo, *hi),
                        _ => (lo.max(-3.0), hi.min(3.0)),
                    };
                    lo + (hi - lo) * rng.uniform()
                })
                .collect()
        })
        .collect()
}

#[test]
fn reachable_full_poses_of_a_seven_coordinate_robot_converge_with_the_defaults() {
    let robot = seven();
    assert_eq!(robot.dof(), 7);
    let mut rng = Rng::new(4);
    let mut most = [0; 3];
    for q in reachable(&robot, &mut rng, 20) {
        let target = IkTarget::pose(&robot.pose(&q).unwrap());
        for (k, solver) in [Solver::Pinv, Solver::Dls, Solver::Qp].into_iter().enumerate() {
            let r = solve(&robot, &target, None, solver, &IkOptions::default()).unwrap();
            most[k] = most[k].max(r.iterations);
            // every solver reaches the pose; the QP (the default) inside the limits
            assert!(r.position_error <= 1e-9 && r.orientation_error <= 1e-9, "{solver:?} to the pose of {q:?}: {r:?}");
            if solver == Solver::Qp {
                assert!(r.converged && r.stop == StopReason::Converged, "{q:?}: {r:?}");
            } else {
                let expected = if r.within_limits() { StopReason::Converged } else { StopReason::LimitsActive };
                assert_eq!(r.stop, expected, "{solver:?} {q:?}: {r:?}");
            }
        }
    }
    println!("most iterations (pinv, dls, qp): {most:?}");
    assert!(most.iter().all(|&m| m < 100), "{most:?}");
}

#[test]
fn pointing_targets_converge_with_the_rotation_about_the_axis_free() {
    let robot = seven();
    let mut rng = Rng::new(8);
    for q in reachable(&robot, &mut rng, 10) {
        let x = robot.pose(&q).unwrap();
        let z = x.real.rotate([0.0, 0.0, 1.0]);
        let target = IkTarget::pointing(x.translation(), z).unwrap();
        for solver in [Solver::Pinv, Solver::Dls, Solver::Qp] {
            let r = solve(&robot, &target, None, solver, &IkOptions::default()).unwrap();
            assert!(r.position_error <= 1e-9 && r.orientation_error <= 1e-9, "{solver:?} {q:?}: {r:?}");
            let reached = r.pose.real.rotate([0.0, 0.0, 1.0]);
            let angle = dq_core::vec3::norm(dq_core::vec3::cross(reached, z)).atan2(dq_core::vec3::dot(reached, z));
            assert!(angle < 1e-8, "{solver:?}: the tool axis is {angle} rad off");
            if solver == Solver::Qp {
                assert_eq!(r.stop, StopReason::Converged);
            }
        }
    }
    // on the paper robot (4 coordinates, 5 rows): a pointing target from a known pose
    let robot = presets::paper_robot();
    let x = robot.pose(&[0.5, 0.3, 0.8, 1.2]).unwrap();
    let target = IkTarget::pointing(x.translation(), x.real.rotate([0.0, 0.0, 1.0])).unwrap();
    let r = solve(&robot, &target, None, Solver::Qp, &IkOptions::default()).unwrap();
    assert!(r.converged, "{r:?}");
}

#[test]
fn every_solve_says_why_it_stopped() {
    let robot = presets::paper_robot();
    let o = IkOptions::default();
    // out of reach: the damped solvers stall long before the budget
    for solver in [Solver::Dls, Solver::Qp] {
        let r = solve(&robot, &IkTarget::position([0.0, 0.0, 2000.0]), None, solver, &o).unwrap();
        assert_eq!(r.stop, StopReason::Stalled, "{solver:?}: {r:?}");
        assert!(!r.converged && r.iterations < 50, "{solver:?}: {} iterations", r.iterations);
    }
    // a budget of one iteration
    let one = IkOptions { max_iterations: Some(1), ..IkOptions::default() };
    let r = solve(&robot, &IkTarget::position(presets::PAPER_P2), None, Solver::Dls, &one).unwrap();
    assert_eq!(r.stop, StopReason::MaxIterations);
    // limits: phi at most 0.3 rad; P2 needs more
    let section = robot.sections().next().unwrap().with_max_bending(0.3).unwrap();
    let tight =
        Chain::builder("tight").section(section.clone()).section(section.with_name("b").unwrap()).build().unwrap();
    let target = IkTarget::position([100.0, 50.0, 900.0]);
    let qp = solve(&tight, &target, None, Solver::Qp, &o).unwrap();
    assert_eq!(qp.stop, StopReason::LimitsActive, "{qp:?}");
    assert!(qp.within_limits() && !qp.converged);
    let pinv = solve(&tight, &target, None, Solver::Pinv, &o).unwrap();
    assert_eq!(pinv.stop, StopReason::LimitsActive, "reached, but outside: {pinv:?}");
    assert!(pinv.violation.is_some() && pinv.position_error < 1e-9);
    // short of the target and outside the limits, which pinv does not know: it stalled (the
    // snake's pinv drove its extensible section to 0 mm, 347 mm off, and said limits_active)
    let snake = Chain::from_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../cc-robot/robots/snake.toml")).unwrap();
    let far = solve(&snake, &IkTarget::position([400.0, 0.0, 100.0]), None, Solver::Pinv, &o).unwrap();
    assert_eq!(far.stop, StopReason::Stalled, "{far:?}");
    assert!(far.violation.is_some() && far.position_error > 100.0, "{far:?}");
    // converged exactly when the stop says so
    let r = solve(&robot, &IkTarget::position(presets::PAPER_P2), None, Solver::Pinv, &o).unwrap();
    assert!(r.converged && r.stop == StopReason::Converged);
}

#[test]
fn weights_and_targets_are_validated() {
    assert!(IkTarget::pointing([0.0; 3], [0.0, 0.0, f64::NAN]).is_err());
    let mut both = IkTarget::pointing([0.0; 3], [0.0, 0.0, 1.0]).unwrap();
    both.orientation = Some(dq_core::Quaternion::identity());
    assert!(both.validate().unwrap_err().to_string().contains("not both"));
    for (wp, wo) in [(0.0, 1.0), (1.0, -1.0), (f64::NAN, 1.0)] {
        assert!(IkTarget::position([0.0; 3]).with_weights(wp, wo).validate().is_err(), "{wp} {wo}");
    }
    // a heavier position weight trades orientation for position on an unreachable pose
    let robot = presets::paper_robot();
    let far = dq_core::DualQuaternion::from_rotation_translation(
        dq_core::Quaternion::from_axis_angle([1.0, 0.0, 0.0], 2.5),
        [300.0, 0.0, 700.0],
    );
    let light = IkTarget::pose(&far).with_weights(1.0, 1000.0);
    let heavy = IkTarget::pose(&far).with_weights(1000.0, 1.0);
    let o = IkOptions::default();
    let (a, b) =
        (solve(&robot, &light, None, Solver::Dls, &o).unwrap(), solve(&robot, &heavy, None, Solver::Dls, &o).unwrap());
    assert!(b.position_error < a.position_error, "{} vs {}", b.position_error, a.position_error);
    assert!(b.orientation_error > a.orientation_error);
}

/// A target on the backbone's axis has no gradient at the straight start (the tip's motion
/// along the backbone is second order in the bending): the solvers stalled at once there.
#[test]
fn a_target_on_the_axis_converges_from_the_straight_start() {
    let robot = presets::paper_robot();
    for solver in [Solver::Qp, Solver::Dls, Solver::Pinv] {
        let r = solve(&robot, &IkTarget::position([0.0, 0.0, 900.0]), None, solver, &IkOptions::default()).unwrap();
        assert!(r.converged && r.within_limits(), "{solver:?}: {r:?}");
    }
    // out of reach along the axis it still stalls, and says so
    let far = solve(&robot, &IkTarget::position([0.0, 0.0, 961.0]), None, Solver::Qp, &IkOptions::default()).unwrap();
    assert_eq!(far.stop, StopReason::Stalled);
}
