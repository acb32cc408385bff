//! Every solver on the paper's problem, on every model; limits; bad input.

use cc_robot::prelude::*;
use cc_robot::{DEFAULT_TAYLOR_ORDER, presets};
use planners::{IkOptions, IkTarget, PlanError, Solver, solve};

fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>().sqrt()
}

#[test]
fn gradient_solvers_reach_p2_from_straight_on_dq_and_dh_taylor() {
    let robot = presets::paper_robot();
    let taylor = DhModel::taylor(&robot, DEFAULT_TAYLOR_ORDER).unwrap();
    let target = IkTarget::position(presets::PAPER_P2);
    for solver in [Solver::Pinv, Solver::Dls, Solver::Qp] {
        let r = solve(&robot, &target, None, solver, &IkOptions::default()).unwrap();
        assert!(r.converged && r.position_error < 1e-9, "dq {solver:?}: {r:?}");
        assert!(distance(robot.position(&r.q).unwrap(), presets::PAPER_P2) < 1e-9);
        robot.check_limits(&r.q).unwrap();
        let t = solve(&taylor, &target, None, solver, &IkOptions::default()).unwrap();
        assert!(t.converged && t.position_error < 1e-9, "dh-taylor {solver:?}: {t:?}");
        assert!(distance(taylor.position(&t.q).unwrap(), presets::PAPER_P2) < 1e-9);
    }
}

#[test]
fn the_literal_dh_model_needs_a_bent_start() {
    let robot = presets::paper_robot();
    let dh = DhModel::exact(&robot);
    let target = IkTarget::position(presets::PAPER_P2);
    let bent = [1e-3, 0.0, 1e-3, 0.0];
    for solver in [Solver::Pinv, Solver::Dls, Solver::Qp] {
        let r = solve(&dh, &target, Some(&bent), solver, &IkOptions::default()).unwrap();
        assert!(r.converged, "dh {solver:?}: {r:?}");
    }
}

#[test]
fn metaheuristics_reach_p2_within_a_hundredth_of_a_millimetre() {
    let robot = presets::paper_robot();
    let target = IkTarget::position(presets::PAPER_P2);
    for solver in [Solver::Ga, Solver::Sa, Solver::Pso] {
        let r = solve(&robot, &target, None, solver, &IkOptions::default()).unwrap();
        assert!(r.converged && r.position_error <= 1e-2, "{solver:?}: {r:?}");
        robot.check_limits(&r.q).unwrap();
        let again = solve(&robot, &target, None, solver, &IkOptions::default()).unwrap();
        assert_eq!(r.q, again.q, "{solver:?} is deterministic for a fixed seed");
    }
}

#[test]
fn random_reachable_targets_are_reached() {
    let robot = presets::paper_robot();
    let mut rng = planners::Rng::new(17);
    for _ in 0..30 {
        let q = [rng.range(0.0, 1.5), rng.range(-3.1, 3.1), rng.range(0.0, 1.5), rng.range(-3.1, 3.1)];
        let target = IkTarget::position(robot.position(&q).unwrap());
        for solver in [Solver::Dls, Solver::Qp] {
            let r = solve(&robot, &target, None, solver, &IkOptions::default()).unwrap();
            assert!(r.converged, "{solver:?} from straight to {:?}: {r:?}", target.position);
            robot.check_limits(&r.q).unwrap();
        }
    }
}

#[test]
fn full_pose_targets_are_reached() {
    let robot = presets::paper_robot();
    let q = [0.4, 0.3, 0.9, -1.0];
    let target = IkTarget::pose(&robot.pose(&q).unwrap());
    for solver in [Solver::Pinv, Solver::Dls, Solver::Qp] {
        let r = solve(&robot, &target, None, solver, &IkOptions::default()).unwrap();
        assert!(r.converged && r.orientation_error < 1e-9 && r.position_error < 1e-9, "{solver:?}: {r:?}");
    }
}

/// The paper's robot with bending limited to 0.6 rad per section and the distal tendons'
/// travel to 5 mm (P2 needs about 1.04 rad in section 2).
fn tight_paper_robot() -> Chain {
    let paper = presets::paper_robot();
    Chain::builder("tight")
        .section(paper.sections().next().unwrap().clone().with_max_bending(0.6).unwrap())
        .section(paper.sections().nth(1).unwrap().with_max_bending(0.6).unwrap().with_max_travel(5.0).unwrap())
        .build()
        .unwrap()
}

#[test]
fn qp_stays_inside_tighter_limits() {
    // bending limited to 0.6 rad per section: P2 needs ~1.04 rad in section 2
    let robot = tight_paper_robot();
    let r = solve(&robot, &IkTarget::position(presets::PAPER_P2), None, Solver::Qp, &IkOptions::default()).unwrap();
    assert!(!r.converged);
    robot.check_limits(&r.q).unwrap();
    let dl = robot.tendon_shortening(&r.q).unwrap();
    assert!(dl[1].iter().all(|d| d.abs() <= 5.0 + 1e-9), "{dl:?}");
    // it is the best the limits allow: on the boundary of the bending cone of section 1
    assert!(r.q[0] > 0.6 - 1e-6, "{r:?}");
    // the unconstrained solvers leave the limits (that is what the QP is for)
    let free = solve(&robot, &IkTarget::position(presets::PAPER_P2), None, Solver::Dls, &IkOptions::default()).unwrap();
    assert!(robot.check_limits(&free.q).is_err());
}

#[test]
fn unreachable_targets_return_the_closest_configuration() {
    let robot = presets::paper_robot();
    let far = IkTarget::position([0.0, 0.0, 1500.0]);
    for solver in [Solver::Pinv, Solver::Dls, Solver::Qp] {
        let r = solve(&robot, &far, None, solver, &IkOptions::default()).unwrap();
        assert!(!r.converged);
        assert!((r.position_error - 540.0).abs() < 1e-6, "{solver:?}: {}", r.position_error);
    }
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let robot = presets::paper_robot();
    let ok = IkTarget::position(presets::PAPER_P2);
    let nan = IkTarget::position([f64::NAN, 0.0, 0.0]);
    let inf = IkTarget::position([f64::INFINITY, 0.0, 0.0]);
    for t in [nan, inf] {
        assert!(matches!(
            solve(&robot, &t, None, Solver::Qp, &IkOptions::default()),
            Err(PlanError::InvalidTarget { .. })
        ));
    }
    let outside = [2.0, 0.0, 0.0, 0.0];
    assert!(matches!(
        solve(&robot, &ok, Some(&outside), Solver::Dls, &IkOptions::default()),
        Err(PlanError::StartOutsideLimits(_))
    ));
    assert!(solve(&robot, &ok, Some(&[0.0, 0.0]), Solver::Dls, &IkOptions::default()).is_err());
    let bad = IkOptions { tolerance: Some(0.0), ..Default::default() };
    assert!(matches!(solve(&robot, &ok, None, Solver::Dls, &bad), Err(PlanError::InvalidOption { .. })));
}

#[test]
fn a_solution_outside_the_limits_is_not_converged() {
    // pinv and dls ignore limits; reaching the target outside them is flagged, not converged
    let section = presets::paper_robot().sections().next().unwrap().with_max_bending(0.3).unwrap();
    let robot = cc_robot::Chain::builder("tight")
        .section(section.clone())
        .section(section.with_name("b").unwrap())
        .build()
        .unwrap();
    let target = IkTarget::position([100.0, 50.0, 900.0]);
    for solver in [Solver::Pinv, Solver::Dls] {
        let r = solve(&robot, &target, None, solver, &IkOptions::default()).unwrap();
        assert!(r.position_error < 1e-6, "{solver:?} reaches the target");
        let v = r.violation.clone().expect("a limit is broken");
        assert!(v.quantity.contains("phi") || v.quantity.contains("bending"), "{v}");
        assert!(!r.converged && !r.within_limits());
    }
    // the QP holds the limits and says it cannot reach the target
    let r = solve(&robot, &target, None, Solver::Qp, &IkOptions::default()).unwrap();
    assert!(r.within_limits() && !r.converged);
}

#[test]
fn bending_plane_limits_hold_from_the_straight_start() {
    // ranges of width <= pi, wider than pi (split at the bisector), and excluding 0
    for delta in [[0.2, 1.2], [2.0, 4.0], [-2.5, 2.0], [1.0, 1.5]] {
        let section = presets::paper_robot().sections().next().unwrap().with_delta(delta[0], delta[1]).unwrap();
        let robot = cc_robot::Chain::builder("planes")
            .section(section.clone())
            .section(section.with_name("b").unwrap())
            .build()
            .unwrap();
        // the straight start has no bending plane: it is inside every range
        assert!(robot.check_limits(&[0.0; 4]).is_ok());
        let straight = solve(&robot, &IkTarget::position([0.0, 0.0, 960.0]), None, Solver::Qp, &IkOptions::default());
        assert!(straight.unwrap().converged);
        let mut rng = planners::Rng::new(11);
        let (mut reached, mut iterations) = (0, Vec::new());
        let total = 40;
        for _ in 0..total {
            let q = [
                rng.range(0.1, 1.4),
                rng.range(delta[0], delta[1]),
                rng.range(0.1, 1.4),
                rng.range(delta[0], delta[1]),
            ];
            let target = IkTarget::position(robot.position(&q).unwrap());
            let r = solve(&robot, &target, None, Solver::Qp, &IkOptions::default()).unwrap();
            assert!(r.within_limits(), "{delta:?} {q:?}: {:?}", r.violation);
            for k in [1, 3] {
                assert!(r.q[k - 1] < 1e-12 || r.q[k] >= delta[0] - 1e-9 && r.q[k] <= delta[1] + 1e-9, "{:?}", r.q);
            }
            if r.converged {
                reached += 1;
                iterations.push(r.iterations);
            }
        }
        iterations.sort_unstable();
        eprintln!("delta {delta:?}: {reached}/{total} reached, iterations {iterations:?}");
        assert!(reached >= total * 9 / 10, "{delta:?}: only {reached} of {total} in-limit targets reached");
    }
}

/// Random in-limit configurations of `robot` and the QP from straight to their tips:
/// iteration counts of the converged solves, and the failures' iteration counts.
fn qp_from_straight(robot: &cc_robot::Chain, samples: usize) -> (Vec<usize>, Vec<usize>) {
    let space = robot.space();
    let mut rng = planners::Rng::new(5);
    let (mut converged, mut failed) = (Vec::new(), Vec::new());
    for _ in 0..samples {
        let q: Vec<f64> = loop {
            let q: Vec<f64> = space.limits().iter().map(|[lo, hi]| rng.range(*lo, *hi)).collect();
            if space.within_limits(&q) {
                break q;
            }
        };
        let target = IkTarget::position(robot.position(&q).unwrap());
        let r = solve(robot, &target, None, Solver::Qp, &IkOptions::default()).unwrap();
        assert!(r.within_limits());
        if r.converged { converged.push(r.iterations) } else { failed.push(r.iterations) }
    }
    converged.sort_unstable();
    (converged, failed)
}

#[test]
fn the_qp_converges_in_few_iterations_with_active_limits() {
    let base = presets::paper_robot().sections().next().unwrap().clone();
    let through = {
        let mut t = base.tendons.clone();
        t.routing = cc_robot::Routing::Through;
        cc_robot::Section::new("b", 480.0, t).unwrap().with_max_travel(8.0).unwrap()
    };
    let robots = [
        ("extension", base.with_name("b").unwrap().with_extension(400.0, 500.0).unwrap(), base.clone()),
        ("tendon travel, through", through, base.with_max_travel(8.0).unwrap()),
        ("twist", base.with_name("b").unwrap().with_twist(-0.3, 0.3).unwrap(), base.with_twist(-0.3, 0.3).unwrap()),
    ];
    for (name, distal, proximal) in robots {
        let robot = cc_robot::Chain::builder(name).section(proximal).section(distal).build().unwrap();
        let (converged, failed) = qp_from_straight(&robot, 200);
        let at = |p: f64| converged[((converged.len() - 1) as f64 * p) as usize];
        eprintln!(
            "{name}: {} of 200 converged, iterations median {} p90 {} max {}; failed after {failed:?}",
            converged.len(),
            at(0.5),
            at(0.9),
            at(1.0)
        );
        assert!(converged.len() >= 196, "{name}: {} of 200", converged.len());
        assert!(at(1.0) <= 20, "{name}: {converged:?}");
        // a local minimum on an active limit is detected, not iterated to the budget
        assert!(failed.iter().all(|&i| i < 30), "{name}: {failed:?}");
    }
}

/// One workspace kept across QP solves (clarabel set up once, then updated in place) gives
/// exactly the results of fresh solves, on targets with and without active limits, and on
/// a second robot in between (a different QP pattern: the solver is rebuilt).
#[test]
fn a_reused_workspace_gives_the_results_of_fresh_solves() {
    let paper = presets::paper_robot();
    let tight = tight_paper_robot();
    let mut rng = planners::Rng::new(17);
    let mut ws = planners::IkWorkspace::new();
    let options = IkOptions::default();
    for round in 0..12 {
        let robot = if round % 4 == 2 { &tight } else { &paper };
        let q: Vec<f64> = robot.space().limits().iter().map(|[lo, hi]| rng.range(*lo, *hi)).collect();
        let reach = if round % 2 == 0 { presets::PAPER_P2 } else { paper.position(&q).unwrap() };
        let target = IkTarget::position(reach);
        let reused = ws.solve(robot, &target, None, Solver::Qp, &options).unwrap();
        let fresh = solve(robot, &target, None, Solver::Qp, &options).unwrap();
        assert_eq!(reused.q, fresh.q, "round {round}");
        assert_eq!((reused.iterations, reused.stop, reused.converged), (fresh.iterations, fresh.stop, fresh.converged));
    }
    // set up at most once per stretch of one robot's solves (the tight robot's QP has
    // tendon rows: another pattern), whatever the number of steps that needed a QP
    assert!((2..=7).contains(&ws.qp_setups()), "{ws:?}");
}
