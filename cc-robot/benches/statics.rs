//! Statics of the peer benchmark robot (Rao et al. 2021): the `cc` and `cosserat` models, with
//! tendon loads only (the `ccrobot bench` case) and with a tip force (Newton at work); and the
//! dense solve of `cc` on a long chain, faer against nalgebra.

use std::hint::black_box;

use cc_robot::presets;
use cc_robot::statics::{Load, Statics, StaticsModel, StaticsOptions};
use criterion::{Criterion, criterion_group, criterion_main};
use faer::linalg::solvers::Solve as _;

fn benches(c: &mut Criterion) {
    let statics = Statics::new(&presets::peer_robot()).unwrap();
    let options = StaticsOptions::default();
    let tendons = Load::tensions(vec![2.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
    let tip = tendons.clone().with_tip_force([0.05, 0.0, -0.02]);
    let mut g = c.benchmark_group("statics");
    for (name, model, load) in [
        ("cc", StaticsModel::ConstantCurvature, &tendons),
        ("cosserat", StaticsModel::Cosserat, &tendons),
        ("cc-tip-force", StaticsModel::ConstantCurvature, &tip),
        ("cosserat-tip-force", StaticsModel::Cosserat, &tip),
    ] {
        g.bench_function(name, |b| b.iter(|| black_box(statics.solve(black_box(load), model, &options).unwrap())));
    }
    // the Newton system of `cc` for 100 sections: 200 x 200, dense
    let n = 200;
    let entry = |i: usize, j: usize| if i == j { 4.0 } else { 1.0 / (1.0 + (i as f64 - j as f64).abs()) };
    let a = faer::Mat::<f64>::from_fn(n, n, entry);
    let b = faer::Mat::<f64>::from_fn(n, 1, |i, _| i as f64);
    let an = nalgebra::DMatrix::<f64>::from_fn(n, n, entry);
    let bn = nalgebra::DVector::<f64>::from_fn(n, |i, _| i as f64);
    g.bench_function("lu-200/faer", |bch| bch.iter(|| black_box(black_box(&a).partial_piv_lu().solve(black_box(&b)))));
    g.bench_function("lu-200/nalgebra", |bch| {
        bch.iter(|| black_box(black_box(&an).clone().lu().solve(black_box(&bn))))
    });
    g.finish();
}

criterion_group!(statics, benches);
criterion_main!(statics);
