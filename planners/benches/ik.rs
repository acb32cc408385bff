//! Inverse kinematics P1 -> P2 on the paper's robot, and the 50-point trajectory.

use std::hint::black_box;

use cc_robot::presets;
use criterion::{Criterion, criterion_group, criterion_main};
use planners::trajectory::{PlanOptions, plan_task_space};
use planners::{IkOptions, IkTarget, IkWorkspace, Solver, solve};

fn benches(c: &mut Criterion) {
    let robot = presets::paper_robot();
    let target = IkTarget::position(presets::PAPER_P2);
    let options = IkOptions::default();
    let mut g = c.benchmark_group("ik");
    for (name, solver) in [("pinv", Solver::Pinv), ("dls", Solver::Dls), ("qp", Solver::Qp)] {
        g.bench_function(name, |b| b.iter(|| black_box(solve(&robot, black_box(&target), None, solver, &options))));
    }
    // the same QP solve with clarabel's setup kept from the previous one
    let mut workspace = IkWorkspace::new();
    g.bench_function("qp-workspace", |b| {
        b.iter(|| black_box(workspace.solve(&robot, black_box(&target), None, Solver::Qp, &options)))
    });
    g.finish();
    let mut g = c.benchmark_group("plan");
    g.sample_size(20);
    g.bench_function("50", |b| {
        b.iter(|| black_box(plan_task_space(&robot, None, black_box(&target), &PlanOptions::default())))
    });
    g.finish();
}

criterion_group!(ik, benches);
criterion_main!(ik);
