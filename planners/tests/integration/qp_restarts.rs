//! The QP on robots whose bending planes are limited: a solve that stops at a feasible local
//! minimum on a range's edge is restarted from the other edge and from straight, so that
//! reachable targets are reached; and the gradient solvers keep arc lengths positive.

use cc_robot::prelude::*;
use cc_robot::presets;
use planners::{IkOptions, IkTarget, Rng, Solver, solve};

fn limited(delta: [f64; 2]) -> Chain {
    let section = presets::paper_robot().sections().next().unwrap().with_delta(delta[0], delta[1]).unwrap();
    Chain::builder("limited").section(section.clone()).section(section.with_name("distal").unwrap()).build().unwrap()
}

/// How many of `n` random reachable targets (tips of random configurations within the
/// limits) the QP reaches from straight.
fn reached(robot: &Chain, n: usize, seed: u64) -> usize {
    let mut rng = Rng::new(seed);
    let space = robot.space();
    let mut count = 0;
    for _ in 0..n {
        let q: Vec<f64> = space.limits().iter().map(|[lo, hi]| rng.range(*lo, *hi)).collect();
        assert!(space.within_limits(&q));
        let target = IkTarget::position(robot.position(&q).unwrap());
        let r = solve(robot, &target, None, Solver::Qp, &IkOptions::default()).unwrap();
        robot.check_limits(&r.q).unwrap();
        count += usize::from(r.converged);
    }
    count
}

#[test]
fn the_qp_reaches_reachable_targets_of_robots_with_a_bending_plane_range() {
    for delta in [[0.2, 1.2], [-2.5, 2.0]] {
        let robot = limited(delta);
        let n = reached(&robot, 200, 7);
        eprintln!("delta in {delta:?}: {n} of 200 random reachable targets reached");
        assert!(n >= 190, "delta in {delta:?}: only {n} of 200 reached");
    }
}

#[test]
fn pinv_and_dls_keep_arc_lengths_positive() {
    // an extensible section asked for a target below its base: the minimum-norm steps
    // would shorten it through zero
    let section = presets::paper_robot().sections().next().unwrap().with_extension(100.0, 600.0).unwrap();
    let robot = Chain::builder("telescope").section(section).build().unwrap();
    for target in [[0.0, 0.0, -500.0], [0.0, 0.0, 5.0], [50.0, 0.0, -100.0]] {
        for solver in [Solver::Pinv, Solver::Dls] {
            let r = solve(&robot, &IkTarget::position(target), None, solver, &IkOptions::default()).unwrap();
            assert!(r.q[2] > 0.0, "{solver:?} to {target:?}: arc length {}", r.q[2]);
            assert!(!r.converged, "{target:?} is out of reach");
        }
    }
}
