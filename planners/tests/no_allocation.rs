//! IK iterations do not allocate: a solve stopped after one iteration allocates exactly as
//! much as one run to convergence (the workspace is allocated once per solve).

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use cc_robot::prelude::*;
use planners::{IkOptions, IkTarget, Solver, solve};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations(
    robot: &Chain,
    target: &IkTarget,
    q0: &[f64],
    solver: Solver,
    max_iterations: Option<usize>,
) -> (usize, usize) {
    let options = IkOptions { max_iterations, ..IkOptions::default() };
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    let r = solve(robot, target, Some(q0), solver, &options).unwrap();
    (ALLOCATIONS.load(Ordering::SeqCst) - before, r.iterations)
}

#[test]
fn iterations_do_not_allocate() {
    let robot = presets::paper_robot();
    let q0 = [0.5, 0.8, 1.0, 0.6];
    // a nearby target: the QP's unconstrained steps stay within the limits (no clarabel call)
    let target = IkTarget::position(robot.position(&[0.55, 0.75, 1.05, 0.65]).unwrap());
    for solver in [Solver::Pinv, Solver::Dls, Solver::Qp] {
        let (one, one_iterations) = allocations(&robot, &target, &q0, solver, Some(1));
        let (all, iterations) = allocations(&robot, &target, &q0, solver, None);
        assert_eq!(one_iterations, 1);
        assert!(iterations > 2, "{solver:?} converged in {iterations}");
        assert_eq!(one, all, "{solver:?}: {one} allocations for 1 iteration, {all} for {iterations}");
    }
}
