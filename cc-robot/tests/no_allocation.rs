//! Forward kinematics and Jacobians of a fixed-size chain do not touch the heap.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use cc_robot::prelude::*;
use cc_robot::presets;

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

/// The counter is global: the tests of this file take turns, each holding this for its
/// whole run (another test's setup would count in its measurement).
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn turn() -> std::sync::MutexGuard<'static, ()> {
    ONE_AT_A_TIME.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

fn allocations_during(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    f();
    ALLOCATIONS.load(Ordering::SeqCst) - before
}

#[test]
fn fk_and_jacobians_do_not_allocate() {
    let _turn = turn();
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
    let _turn = turn();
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
