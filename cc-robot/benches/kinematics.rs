//! Forward kinematics and Jacobians on the paper's two-section robot, under the names of
//! `ccrobot bench` (the references `fk/closed-form`, `jacobian/num-dual` and the batches are
//! in `planners/cli/benches/reference.rs`).

use std::hint::black_box;

use cc_robot::prelude::*;
use cc_robot::{DEFAULT_TAYLOR_ORDER, presets};
use criterion::{Criterion, criterion_group, criterion_main};

/// The paper's worked configuration (reaches P2).
const Q: [f64; 4] = [0.50077283, 0.84570048, 1.037373, 0.63563323];

/// Central-difference position Jacobian (3 x 4), the baseline for `jacobian/ad`.
fn fd_position_jacobian(robot: &Chain, q: &[f64; 4]) -> [[f64; 3]; 4] {
    let h = 1e-6;
    let mut cols = [[0.0; 3]; 4];
    for (j, col) in cols.iter_mut().enumerate() {
        let (mut qp, mut qm) = (*q, *q);
        qp[j] += h;
        qm[j] -= h;
        let (a, b) = (robot.position(&qp).unwrap_or_default(), robot.position(&qm).unwrap_or_default());
        *col = [(a[0] - b[0]) / (2.0 * h), (a[1] - b[1]) / (2.0 * h), (a[2] - b[2]) / (2.0 * h)];
    }
    cols
}

/// A configuration of the KUKA LWR4 (the same as `ccrobot bench`'s).
const Q7: [f64; 7] = [0.3, -0.7, 1.1, -1.9, 0.4, 2.2, -0.5];

fn benches(c: &mut Criterion) {
    let robot = presets::paper_robot();
    let dh = DhModel::exact(&robot);
    let taylor = DhModel::taylor(&robot, DEFAULT_TAYLOR_ORDER).unwrap();
    let mut g = c.benchmark_group("fk");
    g.bench_function("dq", |b| b.iter(|| black_box(robot.pose(black_box(&Q)).unwrap())));
    g.bench_function("macro", |b| b.iter(|| black_box(cc_robot::examples::PaperRobot.pose(black_box(&Q)).unwrap())));
    g.bench_function("dq-position", |b| b.iter(|| black_box(robot.position(black_box(&Q)).unwrap())));
    g.bench_function("dh", |b| b.iter(|| black_box(dh.tip_matrix(black_box(&Q)).unwrap())));
    g.bench_function("dh-taylor", |b| b.iter(|| black_box(taylor.tip_matrix(black_box(&Q)).unwrap())));
    let lwr4 = presets::kuka_lwr4();
    g.bench_function("lwr4", |b| b.iter(|| black_box(lwr4.pose(black_box(&Q7)).unwrap())));
    g.finish();
    let mut g = c.benchmark_group("jacobian");
    g.bench_function("geometric-ad", |b| b.iter(|| black_box(robot.geometric_jacobian_fixed(black_box(&Q)).unwrap())));
    let mut cols = [[0.0; 3]; 4];
    g.bench_function("ad", |b| b.iter(|| black_box(robot.position_jacobian_into(black_box(&Q), &mut cols).unwrap())));
    g.bench_function("fd", |b| b.iter(|| black_box(fd_position_jacobian(&robot, black_box(&Q)))));
    let mut lwr4_columns = [[0.0; 8]; 7];
    g.bench_function("lwr4", |b| {
        b.iter(|| black_box(lwr4.dual_quaternion_jacobian_into(black_box(&Q7), &mut lwr4_columns).unwrap()))
    });
    g.finish();
}

criterion_group!(kinematics, benches);
criterion_main!(kinematics);
