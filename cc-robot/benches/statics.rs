//! Statics of the peer benchmark robot (Rao et al. 2021): the `cc` and `cosserat` models, with
//! tendon loads only (the `ccrobot bench` case) and with a tip force (Newton at work); the
//! loads of a real robot (SoRoSim's steel rod, Till's displacement control); and the dense
//! solve of `cc` on a long chain, faer against nalgebra.

use std::hint::black_box;

use cc_robot::presets;
use cc_robot::statics::{Load, PointLoad, Statics, StaticsModel, StaticsOptions};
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
    // the loads of a real robot: SoRoSim's steel rod (gravity, a wrench at the middle and at
    // the tip: its first reference equilibrium) and Till's displacement control (four
    // tendons, three of them slack, under gravity; his C++ takes about 80 ms here)
    let rod = Statics::new(&cc_robot::Chain::from_toml(include_str!("../robots/sorosim_steel.toml")).unwrap()).unwrap();
    let steel = Load::tensions(vec![])
        .with_gravity([-6.145, -4.9017, -5.8693])
        .with_point_load(PointLoad::new(300.0, [0.0297, 0.1883, -0.0606], [0.0724, 0.032, 0.0117].map(|m| m * 1e3)))
        .with_point_load(PointLoad::new(600.0, [0.0763, 0.0618, -0.1742], [0.018, -0.0518, -0.0582].map(|m| m * 1e3)));
    g.bench_function("sorosim-steel", |b| {
        b.iter(|| black_box(rod.solve(black_box(&steel), StaticsModel::Cosserat, &options).unwrap()))
    });
    let till = Statics::new(&cc_robot::Chain::from_toml(include_str!("../robots/till_tendon.toml")).unwrap()).unwrap();
    let displaced = Load::tensions(vec![0.0; 4]).with_gravity([9.81, 0.0, 0.0]).with_displacements(vec![
        Some(5.0),
        Some(0.0),
        Some(-5.0),
        Some(0.0),
    ]);
    g.bench_function("till-displacement", |b| {
        b.iter(|| black_box(till.solve(black_box(&displaced), StaticsModel::Cosserat, &options).unwrap()))
    });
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
