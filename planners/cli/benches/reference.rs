//! The references of `ccrobot bench`, under its names: the hand-written closed form
//! (`fk/closed-form`), num-dual's Jacobian of it (`jacobian/num-dual`), and batched FK on one
//! core and on every core (`fk/batch`, `fk/batch-parallel`, per batch of 65536).

use std::hint::black_box;

use cc_robot::{Parallelism, poses_batch, presets};
use ccrobot::reference_fk::{num_dual_position_jacobian, paper_tip_dual_quaternion};
use criterion::{Criterion, criterion_group, criterion_main};

const Q: [f64; 4] = [0.50077283, 0.84570048, 1.037373, 0.63563323];
const BATCH: usize = 65_536;

fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("fk");
    g.bench_function("closed-form", |b| b.iter(|| black_box(paper_tip_dual_quaternion(black_box(&Q)))));
    let robot = presets::paper_robot();
    let qs: Vec<f64> = (0..BATCH).flat_map(|k| Q.map(|v| v + 1e-4 * k as f64)).collect();
    let mut poses = vec![dq_core::DualQuaternion::identity(); BATCH];
    for (name, p) in [("batch", Parallelism::OneCore), ("batch-parallel", Parallelism::AllCores)] {
        g.bench_function(name, |b| b.iter(|| black_box(poses_batch(&robot, black_box(&qs), &mut poses, p))));
    }
    g.finish();
    let mut g = c.benchmark_group("jacobian");
    g.bench_function("num-dual", |b| b.iter(|| black_box(num_dual_position_jacobian(black_box(&Q)))));
    g.finish();
}

criterion_group!(reference, benches);
criterion_main!(reference);
