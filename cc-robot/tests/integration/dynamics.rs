//! Dynamics: Till's tendon robot against his C++ (his output, run here, in
//! `planners/cli/data/till-dynamics/`), free oscillations that do not gain energy, and bad
//! scenarios as typed errors.

use cc_robot::Chain;
use cc_robot::dynamics::{
    Command, Damping, Drive, DynamicsError, HeldLoad, Scenario, ScenarioFile, Simulation, SpaceIntegrator,
    TendonCommand,
};
use cc_robot::statics::PointLoad;

fn till_robot() -> Chain {
    Chain::from_toml(include_str!("../../robots/till_dynamics.toml")).unwrap()
}

/// His tip (mm) at every step, at his settings.
fn till_tips() -> Vec<[f64; 3]> {
    include_str!("../../../planners/cli/data/till-dynamics/tip_n200.csv")
        .lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|c| c.parse().unwrap()).collect();
            [v[1], v[2], v[3]]
        })
        .collect()
}

#[test]
fn tills_tendon_robot_follows_his_solver_through_the_pull_the_swing_and_the_release() {
    let file = ScenarioFile::from_toml(include_str!("../../scenarios/till_tendon.toml")).unwrap();
    // all 25 s: at rest, the pull (3.652 to 3.967 s), the swings, the release
    let mut sim = Simulation::new(&till_robot(), &file.scenario).unwrap();
    let ours = sim.run().unwrap();
    let his = till_tips();
    assert_eq!((ours.len(), his.len()), (501, 500));
    let mut worst: f64 = 0.0;
    for (o, h) in ours.iter().zip(&his) {
        worst = worst.max(dq_core::vec3::distance(o.tip_position(), *h));
    }
    // the goal: within 2 mm at every step at his settings (`ccrobot reproduce`
    // also compares both at 800 nodes and 12.5 ms, where they come closer)
    assert!(worst < 2.0, "largest tip distance {worst} mm");
    // the swing is there: the tip goes from -149 mm to beyond +300 mm
    let peak = ours.iter().map(|s| s.tip_position()[0]).fold(f64::MIN, f64::max);
    assert!(peak > 300.0, "{peak}");
    assert!(ours.iter().all(|s| s.slack.is_empty() && s.tensions[0] > 0.0));
}

/// The steel rod of SoRoSim, under gravity across it, held bent by a tip force that is let
/// go at t = 0, without damping.
fn released(alpha: f64) -> Vec<f64> {
    let rod = Chain::from_toml(include_str!("../../robots/sorosim_steel.toml")).unwrap();
    let scenario = Scenario {
        duration: 1.5,
        dt: 0.01,
        nodes: 31,
        alpha,
        gravity: [-9.81, 0.0, 0.0],
        loads: vec![HeldLoad { load: PointLoad::new(600.0, [0.02, 0.0, 0.0], [0.0; 3]), until: Some(0.0) }],
        ..Default::default()
    };
    let mut sim = Simulation::new(&rod, &scenario).unwrap();
    sim.run().unwrap().iter().map(|s| s.tip_position()[0]).collect()
}

#[test]
fn a_released_rod_without_damping_swings_and_never_gains_energy() {
    for alpha in [0.0, -0.3] {
        let x = released(alpha);
        // the equilibrium under gravity alone, about which it swings
        let mean = x.iter().sum::<f64>() / x.len() as f64;
        let amplitude = |part: &[f64]| part.iter().map(|v| (v - mean).abs()).fold(0.0, f64::max);
        let (first, last) = (amplitude(&x[1..50]), amplitude(&x[100..]));
        assert!(first > 10.0, "it swings: {first} mm");
        // BDF-alpha dissipates a little (BDF2 at alpha = 0 most), never adds energy
        assert!(last <= first * 1.001, "alpha {alpha}: amplitude {first} then {last} mm");
    }
}

#[test]
fn damping_makes_the_swing_decay() {
    let rod = Chain::from_toml(include_str!("../../robots/sorosim_steel.toml")).unwrap();
    let scenario = Scenario {
        duration: 1.5,
        dt: 0.01,
        nodes: 31,
        gravity: [-9.81, 0.0, 0.0],
        damping: Damping { bending: [2e-3; 3], ..Default::default() },
        loads: vec![HeldLoad { load: PointLoad::new(600.0, [0.02, 0.0, 0.0], [0.0; 3]), until: Some(0.0) }],
        ..Default::default()
    };
    let damped: Vec<f64> =
        Simulation::new(&rod, &scenario).unwrap().run().unwrap().iter().map(|s| s.tip_position()[0]).collect();
    let free = released(0.0);
    let late = |x: &[f64]| {
        let end = x[x.len() - 1];
        x[100..].iter().map(|v| (v - end).abs()).fold(0.0, f64::max)
    };
    assert!(late(&damped) < 0.5 * late(&free), "{} vs {}", late(&damped), late(&free));
}

#[test]
fn a_slack_tendon_is_reported_and_carries_nothing() {
    // pushing the tendon 5 mm: it cannot push, so it goes slack
    let push = Command::new(vec![(0.0, 0.0), (0.1, -5.0)]).unwrap();
    let scenario = Scenario {
        duration: 0.2,
        dt: 0.05,
        nodes: 30,
        tendons: vec![TendonCommand { label: "l1.1".into(), drive: Drive::Displacement(push) }],
        ..Default::default()
    };
    let states = Simulation::new(&till_robot(), &scenario).unwrap().run().unwrap();
    let last = states.last().unwrap();
    assert_eq!(last.slack, [0]);
    assert_eq!(last.tensions[0], 0.0);
    // straight: nothing loads the rod
    assert!(last.tip_position()[0].abs() < 1e-9, "{:?}", last.tip_position());
}

#[test]
fn bad_scenarios_are_errors_that_name_the_field() {
    let robot = till_robot();
    let err = |s: Scenario| Simulation::new(&robot, &s).unwrap_err().to_string();
    assert!(err(Scenario { dt: 0.0, ..Default::default() }).contains("dt must be a positive time"));
    assert!(err(Scenario { duration: -1.0, ..Default::default() }).contains("duration"));
    assert!(err(Scenario { alpha: 0.5, ..Default::default() }).contains("alpha must be in [-0.5, 0]"));
    assert!(err(Scenario { nodes: 2, ..Default::default() }).contains("nodes must be 3 to"));
    assert!(err(Scenario { gravity: [f64::NAN, 0.0, 0.0], ..Default::default() }).contains("gravity"));
    let unknown = TendonCommand { label: "l2.1".into(), drive: Drive::Tension(Command::constant(1.0)) };
    assert!(err(Scenario { tendons: vec![unknown], ..Default::default() }).contains("unknown tendon label `l2.1`"));
    let push = TendonCommand { label: "l1.1".into(), drive: Drive::Tension(Command::constant(-1.0)) };
    assert!(err(Scenario { tendons: vec![push], ..Default::default() }).contains("tendons[1].tension"));
    let beyond = HeldLoad { load: PointLoad::new(800.0, [0.0; 3], [0.0; 3]), until: None };
    assert!(err(Scenario { loads: vec![beyond], ..Default::default() }).contains("beyond the backbone"));
    assert!(err(Scenario { stations: vec![-1.0], ..Default::default() }).contains("station"));
    let negative = Damping { ratio: -1e-3, ..Default::default() };
    assert!(
        err(Scenario { damping: negative, ..Default::default() })
            .contains("damping.ratio must be a time of at least 0 s")
    );
    // a robot without a density has no mass
    let e = Simulation::new(&cc_robot::presets::peer_robot(), &Scenario::default()).unwrap_err();
    assert!(matches!(e, DynamicsError::Unsupported { .. }), "{e}");
    // scenario files: unknown keys and wrong kinds
    for (text, says) in [
        ("duraton = 1", "unknown key `duraton`"),
        ("gravity = [1, 2]", "`gravity` takes three numbers"),
        ("[[tendons]]\nlabel = \"l1.1\"", "one of `displacement` (mm) or `tension` (N)"),
        ("[[tendons]]\nlabel = \"l1.1\"\ntension = [[1, 0], [0, 1]]", "times must increase"),
        ("[[loads]]\nforce = [0, 0, 0]", "`loads[1].at` (mm) is missing"),
        ("[[loads]]\nat = 1\nframe = \"tool\"", "\"world\" (or \"base\") or \"body\""),
        ("nodes = 2.5", "nodes must be a whole number"),
        ("damping = { ratio = \"high\" }", "`damping.ratio` takes a number"),
        ("damping = { ration = 1e-3 }", "unknown key `damping.ration`"),
    ] {
        let e = ScenarioFile::from_toml(text).unwrap_err().to_string();
        assert!(e.contains(says), "{text}: {e}");
    }
}

#[test]
fn a_damping_ratio_in_a_file_is_the_scenarios() {
    let file = ScenarioFile::from_toml("damping = { ratio = 0.0041, bending = [1e-4, 1e-4, 0] }").unwrap();
    assert_eq!(file.scenario.damping, Damping { ratio: 0.0041, bending: [1e-4, 1e-4, 0.0], ..Default::default() });
}

#[test]
fn a_step_that_cannot_converge_is_an_error_and_the_simulation_stays_put() {
    // one Newton iteration cannot follow a sudden 20 mm pull
    let pull = Command::new(vec![(0.0, 0.0), (0.05, 20.0)]).unwrap();
    let scenario = Scenario {
        duration: 0.1,
        dt: 0.05,
        nodes: 30,
        max_iterations: 1,
        tendons: vec![TendonCommand { label: "l1.1".into(), drive: Drive::Displacement(pull) }],
        ..Default::default()
    };
    let mut sim = Simulation::new(&till_robot(), &scenario).unwrap();
    let before = sim.snapshot().clone();
    let e = sim.step().unwrap_err();
    assert!(matches!(e, DynamicsError::StepNotConverged { .. }), "{e}");
    assert!(e.to_string().contains("t = 0.05 s did not converge"));
    assert_eq!(sim.snapshot(), &before);
}

#[test]
fn rk4_along_the_arc_converges_at_fourth_order_and_euler_at_first() {
    let rod = Chain::from_toml(include_str!("../../robots/sorosim_steel.toml")).unwrap();
    let tip_after = |nodes: usize, space: SpaceIntegrator| {
        let scenario = Scenario {
            duration: 0.2,
            dt: 0.01,
            nodes,
            space,
            gravity: [-9.81, 0.0, 0.0],
            loads: vec![HeldLoad { load: PointLoad::new(600.0, [0.02, 0.0, 0.0], [0.0; 3]), until: Some(0.0) }],
            ..Default::default()
        };
        Simulation::new(&rod, &scenario).unwrap().run().unwrap().last().unwrap().tip_position()[0]
    };
    let reference = tip_after(65, SpaceIntegrator::Rk4);
    let rk4: Vec<f64> = [5, 9, 17].iter().map(|&n| (tip_after(n, SpaceIntegrator::Rk4) - reference).abs()).collect();
    // halving the step divides the error by about 16
    assert!(rk4[1] < rk4[0] / 10.0 && rk4[2] < rk4[1] / 10.0, "{rk4:?}");
    assert!(rk4[1] < 1e-2, "{rk4:?} mm");
    let euler: Vec<f64> = [17, 33].iter().map(|&n| (tip_after(n, SpaceIntegrator::Euler) - reference).abs()).collect();
    // by about 2
    assert!(euler[1] > euler[0] / 3.0 && euler[1] < euler[0] / 1.5, "{euler:?}");
}

/// The steel rod (600 mm, radius 0.8 mm, E 200 GPa, 7870 kg/m^3) as a cantilever without
/// gravity, let go from a small tip force, with damping proportional to the stiffness
/// (`ratio`): its period and decay against Euler-Bernoulli theory, an independent formula
/// (the first mode's `omega = (1.8751 / L)^2 sqrt(E I / rho A)`, which every mode of
/// `B = d K` damps at `d omega^2 / 2`, ratio `zeta = d omega / 2`).
#[test]
fn a_small_swing_has_the_cantilevers_period_and_the_dampings_decay() {
    let rod = Chain::from_toml(include_str!("../../robots/sorosim_steel.toml")).unwrap();
    let d = 0.0027;
    let scenario = Scenario {
        duration: 1.6,
        dt: 0.001,
        nodes: 21,
        damping: Damping { ratio: d, ..Default::default() },
        stations: vec![600.0],
        loads: vec![HeldLoad { load: PointLoad::new(600.0, [0.005, 0.0, 0.0], [0.0; 3]), until: Some(0.0) }],
        ..Default::default()
    };
    let states = Simulation::new(&rod, &scenario).unwrap().run().unwrap();
    let x: Vec<(f64, f64)> = states.iter().map(|s| (s.t, s.tip_position()[0])).collect();
    // theory (SI)
    let (e, rho, r, l): (f64, f64, f64, f64) = (200e9, 7870.0, 0.8e-3, 0.6);
    let omega = (1.875_104_068_7_f64 / l).powi(2) * (e * r * r / (4.0 * rho)).sqrt();
    let zeta = d * omega / 2.0;
    let period = 2.0 * std::f64::consts::PI / (omega * (1.0 - zeta * zeta).sqrt());
    // after 0.3 s (the higher modes, damped at d omega_k^2 / 2 >= 20/s, are gone): the
    // downward zero crossings and the peaks
    let late: Vec<(f64, f64)> = x.iter().copied().filter(|(t, _)| *t > 0.3).collect();
    let crossings: Vec<f64> = late
        .windows(2)
        .filter(|w| w[0].1 > 0.0 && w[1].1 <= 0.0)
        .map(|w| w[0].0 + (w[1].0 - w[0].0) * w[0].1 / (w[0].1 - w[1].1))
        .collect();
    assert!(crossings.len() >= 3, "{crossings:?}");
    let measured = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    // measured 1.3e-4 long at 1 ms (BDF2's phase error, second order: 1e-5 at 0.25 ms)
    assert!((measured / period - 1.0).abs() < 3e-4, "period {measured} s against {period} s");
    let peaks: Vec<f64> = late.windows(3).filter(|w| w[1].1 > w[0].1 && w[1].1 >= w[2].1).map(|w| w[1].1).collect();
    let rate = (peaks[0] / peaks[peaks.len() - 1]).ln() / ((peaks.len() - 1) as f64 * measured);
    // measured 0.5235/s against 0.5236/s
    assert!((rate / (zeta * omega) - 1.0).abs() < 0.005, "decay {rate}/s against {}/s", zeta * omega);
}

/// The energy at rest under a little gravity against the cantilever's strain energy under a
/// uniform load, `w^2 L^5 / (40 E I)`, and Clapeyron's theorem (strain energy half the
/// load's work), both of linear elasticity, independent of the rod code.
#[test]
fn the_sagging_rods_energy_is_the_cantilevers() {
    let rod = Chain::from_toml(include_str!("../../robots/sorosim_steel.toml")).unwrap();
    let scenario = Scenario { duration: 0.0, nodes: 81, gravity: [-0.05, 0.0, 0.0], ..Default::default() };
    let e = Simulation::new(&rod, &scenario).unwrap().snapshot().energy;
    let (area, inertia) = (std::f64::consts::PI * 0.64, std::f64::consts::PI * 0.8_f64.powi(4) / 4.0);
    let w = 7870e-12 * area * 0.05e3; // N/mm: t/mm^3 mm^2 mm/s^2
    let expected = w * w * 600.0_f64.powi(5) / (40.0 * 200e3 * inertia);
    assert!((e.strain / expected - 1.0).abs() < 1e-3, "{} against {expected} N mm", e.strain);
    assert!((e.strain / (-0.5 * e.gravity) - 1.0).abs() < 1e-3, "{e:?}");
    assert_eq!(e.kinetic, 0.0);
}

/// Let go without damping, the rod's energy never grows (BDF-alpha dissipates a little,
/// BDF2 most); with damping it falls fast.
#[test]
fn a_released_rods_energy_never_grows() {
    let rod = Chain::from_toml(include_str!("../../robots/sorosim_steel.toml")).unwrap();
    let mut lost = Vec::new();
    for (alpha, ratio) in [(0.0, 0.0), (-0.3, 0.0), (0.0, 0.003)] {
        let scenario = Scenario {
            duration: 0.6,
            dt: 0.002,
            nodes: 41,
            alpha,
            gravity: [-9.81, 0.0, 0.0],
            damping: Damping { ratio, ..Default::default() },
            loads: vec![HeldLoad { load: PointLoad::new(600.0, [0.02, 0.0, 0.0], [0.0; 3]), until: Some(0.0) }],
            ..Default::default()
        };
        let states = Simulation::new(&rod, &scenario).unwrap().run().unwrap();
        // from the first step on (the held state's energy leaves out the load's potential)
        let totals: Vec<f64> = states[1..].iter().map(|s| s.energy.total()).collect();
        let (first, last) = (totals[0], totals[totals.len() - 1]);
        let swing = states.iter().map(|s| s.energy.kinetic).fold(0.0, f64::max);
        assert!(swing > 0.1, "it swings: {swing} N mm");
        // the trapezoidal rule's error in the energy itself lets it wobble: the largest rise
        // above the first value was 7e-3, 7e-4 and 0 of it at 21, 41 and 81 nodes (alpha
        // -0.3), so it is the measure's error, not energy made
        let above = totals.iter().map(|t| (t - first) / first.abs()).fold(f64::MIN, f64::max);
        assert!(above < 1e-3, "alpha {alpha}, d {ratio}: {above}");
        assert!(last < first, "alpha {alpha}, d {ratio}: {first} then {last} N mm");
        lost.push(first - last);
    }
    // BDF2 dissipates more than alpha = -0.3; damping d = 3 ms far more than either
    assert!(lost[0] > lost[1] && lost[2] > 10.0 * lost[0], "{lost:?}");
}
