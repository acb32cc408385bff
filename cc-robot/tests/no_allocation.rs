//! Forward kinematics and Jacobians of a fixed-size chain do not touch the heap.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use cc_robot::prelude::*;
use cc_robot::presets;

struct Counting;

thread_local! {
    /// Allocations by this thread: the test harness's own threads (reporting another
    /// test's result, say) do not count in a measurement.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() -> usize {
    ALLOCATIONS.try_with(Cell::get).unwrap_or(0)
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations_during(f: impl FnOnce()) -> usize {
    let before = count();
    f();
    count() - before
}

#[test]
fn fk_and_jacobians_do_not_allocate() {
    let robot = presets::paper_robot();
    let dh = DhModel::exact(&robot);
    let q = [0.5, 0.8, 1.0, 0.6];
    let mut cols = [[0.0; 6]; 4];
    let mut pcols = [[0.0; 3]; 4];
    let mut dcols = [[0.0; 8]; 4];
    let n = allocations_during(|| {
        for _ in 0..100 {
            std::hint::black_box(robot.pose(&q).unwrap());
            std::hint::black_box(robot.position(&q).unwrap());
            std::hint::black_box(dh.position(&q).unwrap());
            std::hint::black_box(robot.geometric_jacobian_fixed(&q).unwrap());
            std::hint::black_box(robot.geometric_jacobian_into(&q, &mut cols).unwrap());
            std::hint::black_box(robot.position_jacobian_into(&q, &mut pcols).unwrap());
            std::hint::black_box(robot.dual_quaternion_jacobian_into(&q, &mut dcols).unwrap());
        }
    });
    assert_eq!(n, 0, "heap allocations in the hot path");
    // the counter works: an allocation is seen
    assert!(allocations_during(|| drop(std::hint::black_box(vec![1u8; 8]))) >= 1);
}

#[test]
fn a_dynamics_step_does_not_allocate_after_the_first() {
    use cc_robot::dynamics::{Command, Drive, Scenario, Simulation, TendonCommand};
    let robot = cc_robot::Chain::from_toml(include_str!("../robots/till_dynamics.toml")).unwrap();
    let pull = Command::new(vec![(0.0, 0.0), (1.0, 10.0)]).unwrap();
    let scenario = Scenario {
        duration: 1.0,
        dt: 0.05,
        nodes: 40,
        gravity: [-9.81, 0.0, 0.0],
        stations: vec![300.0, 714.4],
        tendons: vec![TendonCommand { label: "l1.1".into(), drive: Drive::Displacement(pull) }],
        ..Default::default()
    };
    let mut sim = Simulation::new(&robot, &scenario).unwrap();
    sim.step().unwrap();
    let n = allocations_during(|| {
        for _ in 0..10 {
            std::hint::black_box(sim.step().unwrap());
        }
    });
    assert_eq!(n, 0, "heap allocations in a time step");
}
