//! Dynamics: Till's tendon robot (ContinuumRobotExamples `02_Dynamics/03_Tendon_Robot`) for
//! 25 s at his settings (Euler, 200 nodes, 50 ms: 500 steps, the initial equilibrium
//! included), and one time step of it during the swing. His C++ (g++ -O2) takes about 3.2 s
//! for the 25 s on one core of this machine; `ccrobot bench` prints the same case as
//! `dynamics/till-25s` and the ratio to real time. And SoRoSim's steel rod (run 1 of its
//! tip releases) let go: 10 s at 1 ms, 21 nodes (`dynamics/sorosim-10s`).

use std::hint::black_box;

use cc_robot::Chain;
use cc_robot::dynamics::{ScenarioFile, Simulation};
use criterion::{Criterion, criterion_group, criterion_main};

fn benches(c: &mut Criterion) {
    let robot = Chain::from_toml(include_str!("../robots/till_dynamics.toml")).unwrap();
    let scenario = ScenarioFile::from_toml(include_str!("../scenarios/till_tendon.toml")).unwrap().scenario;
    let mut g = c.benchmark_group("dynamics");
    g.sample_size(10);
    g.bench_function("till-25s", |b| {
        b.iter(|| black_box(Simulation::new(&robot, &scenario).unwrap().run().unwrap().len()))
    });
    // one step in the swing: 4 s in (just after the pull), each iteration from a clone
    let mut swinging = Simulation::new(&robot, &scenario).unwrap();
    for _ in 0..80 {
        swinging.step().unwrap();
    }
    g.bench_function("till-step", |b| {
        b.iter_batched(|| swinging.clone(), |mut s| black_box(s.step().unwrap().t), criterion::BatchSize::SmallInput)
    });
    let rod = Chain::from_toml(include_str!("../robots/sorosim_steel.toml")).unwrap();
    let release = ScenarioFile::from_toml(include_str!("../scenarios/sorosim_release_1.toml")).unwrap().scenario;
    g.bench_function("sorosim-10s", |b| {
        b.iter(|| black_box(Simulation::new(&rod, &release).unwrap().run().unwrap().len()))
    });
    g.finish();
}

criterion_group!(group, benches);
criterion_main!(group);
