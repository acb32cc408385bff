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

fn allocations_during(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    f();
    ALLOCATIONS.load(Ordering::SeqCst) - before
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
