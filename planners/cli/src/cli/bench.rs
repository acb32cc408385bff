//! `ccrobot bench`: in-process medians of the core operations on the paper's robot, of the
//! KUKA LWR4's kinematics (against a hand-written loop of DH matrices), and of statics on
//! the peer benchmark robot (tensions (2, 0, 0, 0, 1, 0) N).

/// Till's tendon robot, for the displacement-control case.
const TILL_TOML: &str = include_str!("../../../../cc-robot/robots/till_tendon.toml");

use std::hint::black_box;
use std::time::Instant;

use cc_robot::statics::{Load, Statics, StaticsModel, StaticsOptions};
use cc_robot::{DEFAULT_TAYLOR_ORDER, DhModel, Kinematics, Parallelism, poses_batch, presets};
use clap::Args;
use serde_json::json;

use super::CliError;
use planners::trajectory::{PlanOptions, plan_task_space};
use planners::{IkOptions, IkTarget, IkWorkspace, Solver, solve};

/// `bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Print one JSON object.
    #[arg(long)]
    json: bool,
    /// Samples per operation (the median is reported).
    #[arg(long, default_value_t = 31)]
    samples: usize,
}

/// The configuration that reaches P2 (paper-notes).
const Q: [f64; 4] = [0.50077283, 0.84570048, 1.037373, 0.63563323];

/// Median time per call (ns) of `f`, over `samples` batches sized to take about 2 ms each.
fn median_ns(samples: usize, mut f: impl FnMut()) -> f64 {
    let start = Instant::now();
    let mut calls = 0u64;
    while start.elapsed().as_secs_f64() < 2e-3 || calls < 1 {
        f();
        calls += 1;
    }
    let batch = calls.max(1);
    let mut times: Vec<f64> = (0..samples.max(1))
        .map(|_| {
            let t = Instant::now();
            for _ in 0..batch {
                f();
            }
            t.elapsed().as_secs_f64() * 1e9 / batch as f64
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[times.len() / 2]
}

/// `f(q)` as a call of its own, as the closed form's (`#[inline(never)]`) is.
#[inline(never)]
fn called<T>(f: impl Fn(&[f64; 4]) -> T, q: &[f64; 4]) -> T {
    f(q)
}

/// A configuration of the 7-axis arms.
const Q7: [f64; 7] = [0.3, -0.7, 1.1, -1.9, 0.4, 2.2, -0.5];

/// Configurations per batch of `fk/batch` and `fk/batch-parallel`.
const BATCH: usize = 65_536;

/// Configurations of `fk/positions-batch-1e6` (random in the box limits, on every core).
const MILLION: usize = 1_000_000;

/// Central-difference 3 x 4 position Jacobian (the `jacobian/fd` baseline).
fn fd_jacobian<K: Kinematics>(m: &K, q: &[f64; 4]) -> [[f64; 3]; 4] {
    let mut cols = [[0.0; 3]; 4];
    for (j, c) in cols.iter_mut().enumerate() {
        let (mut a, mut b) = (*q, *q);
        a[j] += 1e-6;
        b[j] -= 1e-6;
        let (pa, pb) = (m.position(&a).unwrap_or_default(), m.position(&b).unwrap_or_default());
        *c = std::array::from_fn(|i| (pa[i] - pb[i]) / 2e-6);
    }
    cols
}

/// `ccrobot bench`.
pub fn bench(a: &BenchArgs) -> Result<i32, CliError> {
    let robot = presets::paper_robot();
    let dh = DhModel::exact(&robot);
    let taylor = DhModel::taylor(&robot, DEFAULT_TAYLOR_ORDER)?;
    let macro_robot = cc_robot::examples::PaperRobot;
    let target = IkTarget::position(presets::PAPER_P2);
    let ik = IkOptions::default();
    let n = a.samples;
    let mut cols = [[0.0; 3]; 4];
    let mut results: Vec<(&str, f64)> = vec![
        (
            "fk/dq",
            median_ns(n, || {
                let _ = black_box(called(|q| robot.pose(q), black_box(&Q)));
            }),
        ),
        (
            "fk/closed-form",
            median_ns(n, || {
                let _ = black_box(crate::reference_fk::paper_tip_dual_quaternion(black_box(&Q)));
            }),
        ),
        (
            "fk/dh",
            median_ns(n, || {
                let _ = black_box(dh.tip_matrix(black_box(&Q)));
            }),
        ),
        (
            "fk/dh-taylor",
            median_ns(n, || {
                let _ = black_box(taylor.tip_matrix(black_box(&Q)));
            }),
        ),
        (
            "fk/macro",
            median_ns(n, || {
                let _ = black_box(called(|q| macro_robot.pose(q), black_box(&Q)));
            }),
        ),
        (
            "jacobian/ad",
            median_ns(n, || {
                let _ = black_box(robot.position_jacobian_into(black_box(&Q), &mut cols));
            }),
        ),
        (
            "jacobian/geometric-ad",
            median_ns(n, || {
                let _ = black_box(robot.geometric_jacobian_fixed(black_box(&Q)));
            }),
        ),
        (
            "fk/generated",
            median_ns(n, || {
                let _ = black_box(crate::generated::paper_fk(black_box(&Q)));
            }),
        ),
        (
            "jacobian/generated",
            median_ns(n, || {
                let _ = black_box(crate::generated::paper_jacobian(black_box(&Q)));
            }),
        ),
        (
            "jacobian/num-dual",
            median_ns(n, || {
                let _ = black_box(crate::reference_fk::num_dual_position_jacobian(black_box(&Q)));
            }),
        ),
        (
            "jacobian/fd",
            median_ns(n, || {
                let _ = black_box(fd_jacobian(&robot, black_box(&Q)));
            }),
        ),
    ];
    // the paper's robot's kinematics on a 7-axis arm: the KUKA LWR4 alone
    let lwr4 = presets::kuka_lwr4();
    let mut lwr4_columns = [[0.0; 8]; 7];
    results.extend([
        (
            "fk/lwr4",
            median_ns(n, || {
                let _ = black_box(lwr4.pose(black_box(&Q7)));
            }),
        ),
        (
            "fk/lwr4-matrices",
            median_ns(n, || {
                let _ = black_box(crate::reference_fk::lwr4_matrices(black_box(&Q7)));
            }),
        ),
        (
            "jacobian/lwr4",
            median_ns(n, || {
                let _ = black_box(lwr4.dual_quaternion_jacobian_into(black_box(&Q7), &mut lwr4_columns));
            }),
        ),
    ]);
    // batches: ns per configuration over BATCH configurations around Q
    let qs: Vec<f64> = (0..BATCH).flat_map(|k| Q.map(|v| v + 1e-4 * k as f64)).collect();
    let mut poses = vec![dq_core::DualQuaternion::identity(); BATCH];
    for (name, p) in [("fk/batch", Parallelism::OneCore), ("fk/batch-parallel", Parallelism::AllCores)] {
        let per_batch = median_ns(n, || drop(black_box(poses_batch(&robot, black_box(&qs), &mut poses, p))));
        results.push((name, per_batch / BATCH as f64));
    }
    // the Python package's `positions_batch` of 10^6 configurations, the same call from Rust
    let mut rng = planners::Rng::new(1);
    let limits = robot.space().limits().to_vec();
    let million: Vec<f64> =
        (0..MILLION).flat_map(|_| limits.iter().map(|&[lo, hi]| rng.range(lo, hi)).collect::<Vec<_>>()).collect();
    let mut points = vec![[0.0; 3]; MILLION];
    let per_million = median_ns(n.min(9), || {
        drop(black_box(cc_robot::positions_batch(&robot, black_box(&million), &mut points, Parallelism::AllCores)))
    });
    results.push(("fk/positions-batch-1e6", per_million / MILLION as f64));
    for (name, s) in [("ik/pinv", Solver::Pinv), ("ik/dls", Solver::Dls), ("ik/qp", Solver::Qp)] {
        results.push((name, median_ns(n, || drop(black_box(solve(&robot, &target, None, s, &ik))))));
    }
    // the same QP solve with clarabel's setup kept from the previous one
    let mut workspace = IkWorkspace::new();
    results.push((
        "ik/qp-workspace",
        median_ns(n, || drop(black_box(workspace.solve(&robot, &target, None, Solver::Qp, &ik)))),
    ));
    // scenario (a): P2 behind a ball on the straight path, with a wall and a rod out of reach
    let scene = cc_robot::Scene::new(
        vec![
            cc_robot::Obstacle::sphere([191.7373, 165.6157, 831.4509], 60.0)?,
            cc_robot::Obstacle::half_space([0.0, 0.0, -50.0], [0.0, 0.0, 1.0])?,
            cc_robot::Obstacle::capsule([-600.0, -600.0, 0.0], [-600.0, 600.0, 0.0], 20.0)?,
        ],
        2.0,
    )?;
    let among = IkOptions { scene: Some(scene.clone()), ..ik.clone() };
    results.push(("ik/qp-scene", median_ns(n, || drop(black_box(solve(&robot, &target, None, Solver::Qp, &among))))));
    let control = planners::ControlOptions { scene: Some(scene), ..planners::ControlOptions::default() };
    let mut controller = planners::Controller::new(&robot, target.clone(), &control)?;
    results.push(("control/step", median_ns(n, || drop(black_box(controller.step(black_box(&Q)))))));
    let statics = Statics::new(&presets::peer_robot())?;
    let load = Load::tensions(vec![2.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
    let options = StaticsOptions::default();
    for (name, model) in [("statics/cc", StaticsModel::ConstantCurvature), ("statics/cosserat", StaticsModel::Cosserat)]
    {
        results.push((name, median_ns(n, || drop(black_box(statics.solve(black_box(&load), model, &options))))));
    }
    // SoRoSim's steel rod, its first equilibrium (gravity and two wrenches), and Till's
    // displacement control (four tendons, three of them slack, under gravity)
    let rod = Statics::new(&cc_robot::Chain::from_toml(crate::sorosim::ROD_TOML)?)?;
    let first = crate::sorosim::read(crate::sorosim::STATICS_CSV)?;
    let steel = crate::sorosim::load(&first[0]);
    results.push((
        "statics/sorosim-steel",
        median_ns(n, || drop(black_box(rod.solve(black_box(&steel), StaticsModel::Cosserat, &options)))),
    ));
    let till = Statics::new(&cc_robot::Chain::from_toml(TILL_TOML)?)?;
    let displaced = Load::tensions(vec![0.0; 4])
        .with_gravity([9.81, 0.0, 0.0])
        .with_displacement(0, 5.0)
        .with_displacement(1, 0.0)
        .with_displacement(2, -5.0)
        .with_displacement(3, 0.0);
    results.push((
        "statics/till-displacement",
        median_ns(n, || drop(black_box(till.solve(black_box(&displaced), StaticsModel::Cosserat, &options)))),
    ));
    // Till's 25 s tendon-robot dynamics at his settings (200 nodes, 50 ms: 500 steps),
    // the initial equilibrium included; his C++ takes about 3.6 s for it on one idle core
    // (g++ -O2, ContinuumRobotExamples 02_Dynamics/03_Tendon_Robot, measured side by side)
    let (chain, scenario) = crate::till::scenario(None)?;
    results.push((
        "dynamics/till-25s",
        median_ns(n.min(5), || {
            let run = cc_robot::dynamics::Simulation::new(&chain, &scenario).and_then(|mut s| s.run());
            drop(black_box(run));
        }),
    ));
    // SoRoSim's tip release 1 (the steel rod let go), 10 s at 1 ms and 21 nodes: 10 000 steps
    let release = crate::sorosim_release::read(crate::sorosim_release::RUNS[0])?;
    let release = crate::sorosim_release::scenario(&release, &crate::sorosim_release::Settings::default());
    let rod = crate::sorosim_release::rod()?;
    results.push((
        "dynamics/sorosim-10s",
        median_ns(n.min(3), || {
            let run = cc_robot::dynamics::Simulation::new(&rod, &release).and_then(|mut s| s.run());
            drop(black_box(run));
        }),
    ));
    results.push((
        "plan/50",
        median_ns(n.min(11), || drop(black_box(plan_task_space(&robot, None, &target, &PlanOptions::default())))),
    ));
    let get = |name: &str| results.iter().find(|(k, _)| *k == name).map_or(f64::NAN, |(_, v)| *v);
    // Till's C++ solver takes about 80 ms for the same case on this machine (measured once,
    // g++ -O2, his ContinuumRobotExamples 01_Statics/06_Tendon_Robot_Variants/Cpp_3)
    let ratios: Vec<(&str, f64)> = vec![
        ("fk/dq / fk/closed-form", get("fk/dq") / get("fk/closed-form")),
        ("fk/macro / fk/closed-form", get("fk/macro") / get("fk/closed-form")),
        ("jacobian/ad / jacobian/num-dual", get("jacobian/ad") / get("jacobian/num-dual")),
        ("jacobian/ad / fk/dq", get("jacobian/ad") / get("fk/dq")),
        ("jacobian/geometric-ad / fk/dq", get("jacobian/geometric-ad") / get("fk/dq")),
        ("fk/lwr4 / fk/lwr4-matrices", get("fk/lwr4") / get("fk/lwr4-matrices")),
        ("jacobian/lwr4 / fk/lwr4", get("jacobian/lwr4") / get("fk/lwr4")),
        ("fk/batch / fk/dq", get("fk/batch") / get("fk/dq")),
        ("fk/batch / fk/batch-parallel", get("fk/batch") / get("fk/batch-parallel")),
        ("real time / dynamics/till-25s", 25e9 / get("dynamics/till-25s")),
        ("real time / dynamics/sorosim-10s", 10e9 / get("dynamics/sorosim-10s")),
    ];
    if a.json {
        let list: Vec<_> = results.iter().map(|(k, v)| json!({"name": k, "median_ns": v})).collect();
        let ratio_list: Vec<_> = ratios.iter().map(|(k, v)| json!({"name": k, "ratio": v})).collect();
        println!("{}", json!({"results": list, "ratios": ratio_list}));
    } else {
        println!("{:24} {:>14}", "operation", "median");
        for (k, v) in &results {
            let shown = if *v > 1e6 {
                format!("{:.3} ms", v / 1e6)
            } else if *v > 1e3 {
                format!("{:.3} us", v / 1e3)
            } else {
                format!("{v:.1} ns")
            };
            println!("{k:24} {shown:>14}");
        }
        println!();
        for (k, v) in &ratios {
            println!("{k:34} {v:>6.2}x");
        }
    }
    Ok(0)
}
