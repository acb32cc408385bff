//! Statics against the peer implementation's numbers and the models' own laws: equilibrium,
//! symmetry, the small-load limit, exact shooting Jacobians, convergence.

use cc_robot::examples::PeerRobot;
use cc_robot::prelude::*;
use cc_robot::presets;
use cc_robot::statics::{Load, Shape, Statics, StaticsError, StaticsModel, StaticsOptions};
use dq_core::{Quaternion, vec3};

use crate::common;

const PEER_TOML: &str = include_str!("../../robots/peer.toml");

fn peer() -> Statics {
    Statics::new(&presets::peer_robot()).unwrap()
}

fn solve(load: &Load, model: StaticsModel) -> Shape {
    peer().solve(load, model, &StaticsOptions::default()).unwrap()
}

fn tensions(t: [f64; 6]) -> Load {
    Load::tensions(t.to_vec())
}

fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    vec3::distance(a, b)
}

#[test]
fn the_cosserat_rod_matches_the_peer_implementation_to_0_05_mm() {
    // Rao et al. (2021), Cosserat-rod model of their benchmark robot
    for (t, tip) in [
        ([2.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.000, 115.335, 379.659]),
        ([0.0, 0.0, 0.0, 1.0, 1.0, 0.0], [67.165, 38.778, 389.783]),
        ([0.0; 6], [0.0, 0.0, 400.0]),
    ] {
        let shape = solve(&tensions(t), StaticsModel::Cosserat);
        let d = distance(shape.tip_position(), tip);
        assert!(d < 0.05, "{t:?}: {:?} is {d} mm from {tip:?}", shape.tip_position());
        assert!(shape.residual <= StaticsOptions::default().tolerance);
        assert_eq!(shape.disks.len(), 21);
    }
    // no tension: exactly straight
    assert_eq!(solve(&tensions([0.0; 6]), StaticsModel::Cosserat).tip_position(), [0.0, 0.0, 400.0]);
}

#[test]
fn constant_curvature_comes_within_0_06_mm_of_the_cosserat_rod_under_pure_tendon_loads() {
    for t in [
        [2.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0, 1.0, 0.0],
        [4.0, 0.0, 0.0, 0.0, 2.0, 0.0],
        [2.0, 0.0, 0.0, 0.0, 1.0, 0.0],
        [0.0, 3.0, 0.0, 0.0, 0.0, 2.5],
    ] {
        let (cc, rod) =
            (solve(&tensions(t), StaticsModel::ConstantCurvature), solve(&tensions(t), StaticsModel::Cosserat));
        for (a, b) in cc.disk_positions().iter().zip(rod.disk_positions()) {
            assert!(distance(*a, b) < 0.06, "{t:?}: disk {a:?} vs {b:?}");
        }
    }
}

#[test]
fn the_cc_shape_is_the_kinematics_of_its_configuration() {
    let robot = presets::peer_robot();
    let load = tensions([1.5, 0.0, 0.5, 0.0, 2.0, 0.0]).with_tip_force([0.02, -0.01, 0.0]);
    let shape = solve(&load, StaticsModel::ConstantCurvature);
    let q = shape.configuration.clone().unwrap();
    let p = robot.position(&q).unwrap();
    assert!(distance(p, shape.tip_position()) < 1e-9, "{p:?} vs {:?}", shape.tip_position());
}

/// The rod with its tendons is in equilibrium as a whole: at the base, the rod's internal
/// force plus every tendon's pull equals the tip force, and the moments about the base agree
/// (an integral law the shooting never imposes directly).
#[test]
fn the_cosserat_rod_is_in_equilibrium_as_a_whole() {
    let statics = peer();
    let robot = presets::peer_robot();
    let m = robot.sections().next().unwrap().mechanics.unwrap();
    let (kse, kbt) = m.stiffness();
    let layout: Vec<[f64; 3]> =
        robot.sections().flat_map(|s| s.tendons.coefficients().map(|(x, y)| [x, y, 0.0]).collect::<Vec<_>>()).collect();
    for load in [
        tensions([2.0, 0.0, 0.0, 0.0, 1.0, 0.0]),
        tensions([0.5, 1.0, 0.0, 0.0, 0.3, 2.0]).with_tip_force([0.05, -0.02, -0.1]).with_tip_moment([1.0, 0.0, 2.0]),
        Load::tensions(vec![0.0; 6]).with_tip_force([0.1, 0.0, 0.0]),
    ] {
        let shape = statics.solve(&load, StaticsModel::Cosserat, &StaticsOptions::default()).unwrap();
        let (n0, m0) = (shape.base_force.unwrap(), shape.base_moment.unwrap());
        // base strains (the base frame is the identity), and each tendon's tangent there
        let v0 = [n0[0] / kse[0], n0[1] / kse[1], 1.0 + n0[2] / kse[2]];
        let u0 = [m0[0] / kbt[0], m0[1] / kbt[1], m0[2] / kbt[2]];
        let (mut force, mut moment) = (n0, m0);
        for (r, tau) in layout.iter().zip(&load.tensions) {
            let pb = vec3::add(vec3::cross(u0, *r), v0);
            let pull = vec3::scale(tau / vec3::norm(pb), pb);
            force = vec3::add(force, pull);
            moment = vec3::add(moment, vec3::cross(*r, pull));
        }
        let tip = shape.disks.last().unwrap().translation();
        let expected_moment = vec3::add(load.tip_moment, vec3::cross(tip, load.tip_force));
        let scale = 1.0 + load.tensions.iter().sum::<f64>();
        assert!(distance(force, load.tip_force) < 1e-9 * scale, "{force:?} vs {:?}", load.tip_force);
        assert!(distance(moment, expected_moment) < 1e-7 * scale * 400.0, "{moment:?} vs {expected_moment:?}");
    }
}

#[test]
fn tendon_pulls_are_symmetric_under_the_layout_rotation() {
    // the tendons sit at 90, -30 and 210 degrees: pulling the next one turns the shape by -120 degrees
    let turn = dq_core::Quaternion::from_axis_angle([0.0, 0.0, 1.0], -120_f64.to_radians());
    for model in [StaticsModel::ConstantCurvature, StaticsModel::Cosserat] {
        let a = solve(&tensions([1.5, 0.0, 0.0, 0.4, 0.0, 0.0]), model);
        let b = solve(&tensions([0.0, 1.5, 0.0, 0.0, 0.4, 0.0]), model);
        for (pa, pb) in a.disk_positions().iter().zip(b.disk_positions()) {
            assert!(distance(turn.rotate(*pa), pb) < 1e-9, "{model:?}: {pa:?} {pb:?}");
        }
    }
    // equal pulls on one section's tendons only compress it: straight, shorter by 3 tau L / (E A)
    let m = presets::peer_robot().sections().next().unwrap().mechanics.unwrap();
    let tip = solve(&tensions([1.0, 1.0, 1.0, 0.0, 0.0, 0.0]), StaticsModel::Cosserat).tip_position();
    let shortening = 3.0 * 200.0 / (m.youngs_modulus * m.area());
    assert!(tip[0].abs() < 1e-12 && tip[1].abs() < 1e-12, "{tip:?}");
    assert!((tip[2] - (400.0 - shortening)).abs() < 1e-9, "{tip:?}");
}

#[test]
fn small_loads_give_the_constant_curvature_shape() {
    // as tensions vanish, the difference of the models vanishes faster than the deflection
    let mut previous = f64::INFINITY;
    for tau in [0.1, 0.01, 0.001] {
        let load = tensions([tau, 0.0, 0.0, 0.0, 0.5 * tau, 0.0]);
        let (cc, rod) = (solve(&load, StaticsModel::ConstantCurvature), solve(&load, StaticsModel::Cosserat));
        let deflection = distance(cc.tip_position(), [0.0, 0.0, 400.0]);
        let ratio = distance(cc.tip_position(), rod.tip_position()) / deflection;
        assert!(ratio < 1e-3 && ratio <= previous * 1.01, "tau {tau}: ratio {ratio}");
        previous = ratio;
    }
}

#[test]
fn the_shooting_jacobian_is_exact() {
    // AD against central differences: the difference shrinks like h^2 (no AD error floor)
    let statics = peer();
    let load = tensions([1.0, 0.0, 0.0, 0.0, 0.5, 0.0]).with_tip_force([0.01, 0.0, 0.0]);
    let x = [0.001, -0.002, 0.999, 1e-4, 3e-4, 1e-5];
    let dual: [dq_core::DualVec<f64, 6>; 6] = dq_core::variables(x);
    let r = statics.cosserat_residual(&load, dual, 2);
    for j in 0..6 {
        let magnitude = r.iter().map(|ri| ri.eps[j].abs()).fold(0.0, f64::max);
        let error = |h: f64| {
            let (mut xp, mut xm) = (x, x);
            xp[j] += h;
            xm[j] -= h;
            let (rp, rm) = (statics.cosserat_residual(&load, xp, 2), statics.cosserat_residual(&load, xm, 2));
            (0..6).map(|i| ((rp[i] - rm[i]) / (2.0 * h) - r[i].eps[j]).abs()).fold(0.0, f64::max) / magnitude
        };
        let h = if j < 3 { 1e-5 } else { 1e-4 };
        let (coarse, fine, finest) = (error(h), error(h / 10.0), error(h / 100.0));
        assert!(fine < coarse / 30.0, "column {j}: {coarse} -> {fine} is not second order");
        assert!(finest < 1e-6, "column {j}: {finest}");
    }
}

#[test]
fn every_tension_set_converges_from_the_straight_start() {
    // the peer's C++ needs a manual continuation for (4, 0, 0, 0, 2, 0) N
    let statics = peer();
    let options = StaticsOptions::default();
    let mut rng = common::Rng(15);
    let mut loads = vec![tensions([4.0, 0.0, 0.0, 0.0, 2.0, 0.0]), tensions([10.0, 0.0, 0.0, 0.0, 0.0, 5.0])];
    for _ in 0..12 {
        let t: Vec<f64> = (0..6).map(|_| rng.uniform(0.0, 5.0)).collect();
        let f = [rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2)];
        loads.push(Load::tensions(t).with_tip_force(f));
    }
    for load in &loads {
        for model in [StaticsModel::ConstantCurvature, StaticsModel::Cosserat] {
            let shape = statics.solve(load, model, &options).unwrap_or_else(|e| panic!("{load:?}: {e}"));
            assert!(shape.residual <= options.tolerance);
            assert!(shape.disks.iter().all(|d| d.is_finite()));
        }
    }
}

#[test]
fn a_solve_that_does_not_converge_returns_no_shape() {
    let statics = peer();
    let load = tensions([2.0, 0.0, 0.0, 0.0, 1.0, 0.0]).with_tip_force([0.5, 0.0, 0.0]);
    let options = StaticsOptions { max_iterations: 1, max_load_steps: 0, ..StaticsOptions::default() };
    for model in [StaticsModel::ConstantCurvature, StaticsModel::Cosserat] {
        match statics.solve(&load, model, &options) {
            Err(StaticsError::NotConverged { residual, reached, .. }) => {
                assert!(residual > options.tolerance && reached == 0.0);
            }
            other => panic!("{model:?}: {other:?}"),
        }
    }
}

#[test]
fn bad_loads_and_robots_are_typed_errors() {
    let statics = peer();
    let options = StaticsOptions::default();
    let run = |load: Load| statics.solve(&load, StaticsModel::Cosserat, &options).unwrap_err();
    assert_eq!(run(Load::tensions(vec![1.0; 5])), StaticsError::TensionCount { expected: 6, got: 5 });
    assert!(matches!(run(tensions([0.0, -1.0, 0.0, 0.0, 0.0, 0.0])), StaticsError::Tension { index: 2, .. }));
    assert!(matches!(run(tensions([f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0])), StaticsError::Tension { index: 1, .. }));
    assert!(matches!(run(tensions([0.0; 6]).with_tip_force([f64::INFINITY, 0.0, 0.0])), StaticsError::Load { .. }));
    assert!(matches!(Statics::new(&presets::paper_robot()), Err(StaticsError::Unsupported { .. })));
    let per_section = PEER_TOML.replace("routing = \"through\"\n", "");
    let e = Statics::new(&Chain::from_toml(&per_section).unwrap()).unwrap_err();
    assert!(e.to_string().contains("per_section"), "{e}");
}

#[test]
fn the_peer_robot_is_one_robot_in_the_preset_the_file_and_the_macro() {
    let file = Chain::from_toml(PEER_TOML).unwrap();
    assert_eq!(file.spec(), presets::peer_robot().spec());
    let mut declared = PeerRobot::spec();
    declared.name.clone_from(&file.spec().name);
    assert_eq!(file.spec(), &declared);
    assert_eq!(Chain::from_toml(&file.to_toml()).unwrap(), file);
}

#[test]
fn mechanics_errors_name_the_field() {
    let error = |from: &str, to: &str| Chain::from_toml(&PEER_TOML.replacen(from, to, 1)).unwrap_err().to_string();
    assert!(error("youngs_modulus = 54000\n", "").contains("needs a `youngs_modulus`"));
    assert!(error("poisson = 0.3", "poisson = 0.3\nshear_modulus = 1000").contains("not both"));
    assert!(error("poisson = 0.3", "poisson = 0.7").contains("(-1, 0.5]"));
    assert!(error("disks = 10", "disks = 2.5").contains("whole number"));
    assert!(error("disks = 10", "disks = 0").contains("1 to 10000 disks"));
    assert!(error("backbone_radius = 0.7", "backbone_radius = 0.7\nbackbone_inner_radius = 0.8").contains("less than"));
    assert!(error("youngs_modulus = 54000", "youngs_modulus = \"54 deg\"").contains("is in MPa"));
}

/// The peer robot with a turn of `angle` about the backbone between its sections, the distal
/// tendons turned back by it: physically the same robot, the distal frames turned.
fn peer_with_turn(angle_deg: f64, shift: f64) -> String {
    let distal = PEER_TOML.rfind("[[links]]").unwrap();
    let turned = PEER_TOML[distal..].replace(
        "tendons = [\"90 deg\", \"-30 deg\", \"210 deg\"]",
        &format!(
            "tendons = [\"{} deg\", \"{} deg\", \"{} deg\"]",
            90.0 - angle_deg,
            -30.0 - angle_deg,
            210.0 - angle_deg
        ),
    );
    let offset = format!(
        "[[links]]\nkind = \"offset\"\ntranslation = [0.0, 0.0, {shift}]\naxis = [0.0, 0.0, 1.0]\nangle = \"{angle_deg} deg\"\n\n"
    );
    format!("{}{offset}{turned}", &PEER_TOML[..distal])
}

#[test]
fn a_turn_between_sections_turns_the_frames_and_not_the_shape() {
    let plain = peer();
    let chain = Chain::from_toml(&peer_with_turn(40.0, 0.0)).unwrap();
    let turned = Statics::new(&chain).unwrap();
    let load = tensions([1.0, 0.0, 0.5, 0.0, 2.0, 0.3]).with_tip_force([0.02, -0.01, 0.005]);
    let turn = Quaternion::from_axis_angle([0.0, 0.0, 1.0], 40f64.to_radians());
    for model in [StaticsModel::ConstantCurvature, StaticsModel::Cosserat] {
        let (a, b) = (
            plain.solve(&load, model, &StaticsOptions::default()).unwrap(),
            turned.solve(&load, model, &StaticsOptions::default()).unwrap(),
        );
        assert_eq!(a.disks.len(), b.disks.len());
        for (k, (x, y)) in a.disks.iter().zip(&b.disks).enumerate() {
            assert!(distance(x.translation(), y.translation()) < 1e-9, "{model:?} disk {k}");
            // the distal disks (after the base disk and 10 proximal ones) are turned
            let expected = if k > 10 { x.rotation() * turn } else { x.rotation() };
            let r = y.rotation();
            let gap = (0..4).map(|i| (r.to_array()[i] - expected.to_array()[i]).abs()).fold(0.0, f64::max);
            assert!(gap < 1e-9, "{model:?} disk {k}: {r:?} vs {expected:?}");
        }
        assert!(distance(a.tip_position(), b.tip_position()) < 1e-9);
    }
    // the cc configuration, in each section's own frame, is the robot's kinematics of the shape
    let cc = turned.solve(&load, StaticsModel::ConstantCurvature, &StaticsOptions::default()).unwrap();
    let tip = chain.pose(&cc.configuration.clone().unwrap()).unwrap();
    assert!(distance(tip.translation(), cc.tip_position()) < 1e-9);
    assert!((tip.rotation().to_array().iter().zip(cc.tip.rotation().to_array()).all(|(x, y)| (x - y).abs() < 1e-12)));
}

#[test]
fn every_unmet_precondition_of_statics_is_reported_at_once() {
    let shifted = peer_with_turn(40.0, 5.0);
    let distal = shifted.rfind("[[links]]").unwrap();
    let bare: String = shifted[distal..]
        .lines()
        .filter(|l| !["youngs_modulus", "poisson", "backbone_radius", "disks"].iter().any(|k| l.starts_with(k)))
        .map(|l| format!("{l}\n"))
        .collect();
    let shifted = format!("{}{bare}", &shifted[..distal]);
    let e = Statics::new(&Chain::from_toml(&shifted).unwrap()).unwrap_err();
    let StaticsError::Unsupported { problems } = &e else { panic!("{e:?}") };
    assert_eq!(problems.len(), 2, "{problems:?}");
    assert!(problems[0].contains("links[1] is an offset between sections"), "{e}");
    assert!(problems[1].contains("section `distal` has no mechanics"), "{e}");
    // offsets before the first section and after the last one are the base's and the tool's
    let ends = format!(
        "[[links]]\nkind = \"offset\"\ntranslation = [3.0, 0.0, 10.0]\n\n{}\n[[links]]\nkind = \"offset\"\ntranslation = [0.0, 1.0, 5.0]\n",
        PEER_TOML
    );
    let ends = ends.replacen("name = \"peer (Rao et al. 2021)\"\n", "", 1);
    let chain = Chain::from_toml(&format!("name = \"ends\"\n{ends}")).unwrap();
    let shape = Statics::new(&chain)
        .unwrap()
        .solve(&tensions([0.0; 6]), StaticsModel::Cosserat, &StaticsOptions::default())
        .unwrap();
    assert_eq!(shape.tip_position(), [3.0, 1.0, 415.0]);
    assert_eq!(shape.disk_positions()[0], [3.0, 0.0, 10.0]);
}
