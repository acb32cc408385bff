//! The loads a real robot feels, against Till's solver and the laws of statics: gravity,
//! point wrenches anywhere, tendons driven by displacement (stretch and slack), plain rods.

use cc_robot::Chain;
use cc_robot::statics::{Load, LoadFrame, PointLoad, Statics, StaticsError, StaticsModel, StaticsOptions};
use dq_core::vec3;

const TILL_TOML: &str = include_str!("../../robots/till_tendon.toml");
const ROD_TOML: &str = include_str!("../../robots/sorosim_steel.toml");

fn statics(toml: &str) -> Statics {
    Statics::new(&Chain::from_toml(toml).unwrap()).unwrap()
}

/// Till's displacement-control example: (5, 0, -5, 0) mm under gravity along +x.
fn till_load() -> Load {
    Load::tensions(vec![0.0; 4])
        .with_gravity([9.81, 0.0, 0.0])
        .with_displacement(0, 5.0)
        .with_displacement(1, 0.0)
        .with_displacement(2, -5.0)
        .with_displacement(3, 0.0)
}

#[test]
fn displacement_control_matches_tills_solver() {
    // his C++ (ContinuumRobotExamples 01_Statics/06_Tendon_Robot_Variants/Cpp_3, built
    // here with g++ -O2): tip (81.4278875536, 0, 491.3030452275) mm, tension 5.843467938 N,
    // slack 4.64458e-3, 0.30147126, 4.64458e-3 mm; 99 RK4 steps as his (9 disks x 11)
    let options = StaticsOptions { steps_per_disk: 11, ..StaticsOptions::default() };
    let shape = statics(TILL_TOML).solve(&till_load(), StaticsModel::Cosserat, &options).unwrap();
    let tip = shape.tip_position();
    assert!(vec3::distance(tip, [81.4278875536, 0.0, 491.3030452275]) < 1e-3, "{tip:?}");
    assert!((shape.tensions[0] - 5.843467938).abs() < 1e-4, "{:?}", shape.tensions);
    assert_eq!(&shape.tensions[1..], [0.0; 3]);
    let slack: Vec<usize> = shape.slack.iter().map(|(i, _)| *i).collect();
    assert_eq!(slack, [1, 2, 3]);
    for ((_, gap), his) in shape.slack.iter().zip([4.644583e-3, 0.3014712569, 4.644583e-3]) {
        assert!((gap - his).abs() < 1e-4, "{gap} vs {his}");
    }
    // the default grid (9 disks x 2 steps) gives the same tip to 1e-5 mm
    let coarse = statics(TILL_TOML).solve(&till_load(), StaticsModel::Cosserat, &StaticsOptions::default()).unwrap();
    assert!(vec3::distance(coarse.tip_position(), tip) < 1e-5);
}

#[test]
fn a_taut_tendon_has_its_commanded_length_and_the_tension_it_would_need_is_what_tension_control_gives() {
    let s = statics(TILL_TOML);
    let by_displacement = s.solve(&till_load(), StaticsModel::Cosserat, &StaticsOptions::default()).unwrap();
    // the same robot driven by the tensions the displacements gave: the same shape
    let by_tension = s
        .solve(
            &Load::tensions(by_displacement.tensions.clone()).with_gravity([9.81, 0.0, 0.0]),
            StaticsModel::Cosserat,
            &StaticsOptions::default(),
        )
        .unwrap();
    assert!(vec3::distance(by_displacement.tip_position(), by_tension.tip_position()) < 1e-7);
    // and at zero displacement with no load nothing pulls: the rod stays straight
    let rest = Load::tensions(vec![0.0; 4]).with_displacement(0, 0.0).with_displacement(2, 0.0);
    let shape = s.solve(&rest, StaticsModel::Cosserat, &StaticsOptions::default()).unwrap();
    assert!(vec3::distance(shape.tip_position(), [0.0, 0.0, 500.0]) < 1e-9);
}

#[test]
fn the_rod_carries_its_weight_and_every_point_load_in_equilibrium() {
    // the base's reaction balances the weight and the wrenches exactly, whatever the shape
    let s = statics(ROD_TOML);
    let g = [3.0, -8.0, -4.0];
    let loads = [
        PointLoad::new(150.0, [0.02, 0.01, -0.03], [4.0, 0.0, -2.0]),
        PointLoad::new(300.0, [-0.05, 0.0, 0.02], [0.0, 5.0, 0.0]),
        PointLoad::new(450.0, [0.0, 0.04, 0.0], [1.0, 1.0, 1.0]).in_frame(LoadFrame::Body),
    ];
    let mut load = Load::tensions(vec![]).with_gravity(g).with_tip_force([0.01, 0.0, 0.02]);
    for p in loads {
        load = load.with_point_load(p);
    }
    let stations: Vec<f64> = (0..=600).map(f64::from).collect();
    let shape = s.solve_with_stations(&load, StaticsModel::Cosserat, &StaticsOptions::default(), &stations).unwrap();
    let weight_per_mm = 1e-9 * 7870.0 * std::f64::consts::PI * 0.64;
    // body-frame loads in the base frame at their stations
    let world = |p: &PointLoad| match p.frame {
        LoadFrame::Base => (p.force, p.moment),
        LoadFrame::Body => {
            let r = shape.stations[p.s as usize].pose.rotation();
            (r.rotate(p.force), r.rotate(p.moment))
        }
    };
    let mut force = load.tip_force;
    let mut moment = vec3::cross(shape.tip_position(), load.tip_force);
    for p in &load.point_loads {
        let (f, m) = world(p);
        force = vec3::add(force, f);
        moment = vec3::add(moment, vec3::add(m, vec3::cross(shape.stations[p.s as usize].position(), f)));
    }
    // the weight by the trapezoid rule over 1 mm stations (its error is far below 1e-6)
    for pair in shape.stations.windows(2) {
        let f = g.map(|gi| gi * weight_per_mm);
        let mid = vec3::scale(0.5, vec3::add(pair[0].position(), pair[1].position()));
        force = vec3::add(force, f);
        moment = vec3::add(moment, vec3::cross(mid, f));
    }
    let (base_force, base_moment) = (shape.base_force.unwrap(), shape.base_moment.unwrap());
    assert!(vec3::distance(base_force, force) < 1e-6, "{base_force:?} vs {force:?}");
    assert!(vec3::distance(base_moment, moment) < 1e-3, "{base_moment:?} vs {moment:?}");
}

#[test]
fn a_point_load_at_the_tip_is_the_tip_load_and_a_body_load_follows_the_backbone() {
    let s = statics(ROD_TOML);
    let o = StaticsOptions::default();
    let tip = s.solve(&Load::tensions(vec![]).with_tip_force([0.05, 0.0, 0.0]), StaticsModel::Cosserat, &o).unwrap();
    let point = s
        .solve(
            &Load::tensions(vec![]).with_point_load(PointLoad::new(600.0, [0.05, 0.0, 0.0], [0.0; 3])),
            StaticsModel::Cosserat,
            &o,
        )
        .unwrap();
    assert!(vec3::distance(tip.tip_position(), point.tip_position()) < 1e-9);
    // a follower force along the backbone's own axis at the tip compresses it straight
    let follower = Load::tensions(vec![])
        .with_point_load(PointLoad::new(600.0, [0.0, 0.0, -1.0], [0.0; 3]).in_frame(LoadFrame::Body));
    let shape = s.solve(&follower, StaticsModel::Cosserat, &o).unwrap();
    let ea = 200_000.0 * std::f64::consts::PI * 0.64;
    assert!((shape.tip_position()[2] - 600.0 * (1.0 - 1.0 / ea)).abs() < 1e-9);
}

#[test]
fn loads_the_models_cannot_take_are_clear_errors() {
    let s = statics(ROD_TOML);
    let o = StaticsOptions::default();
    let gravity = Load::tensions(vec![]).with_gravity([0.0, 0.0, -9.81]);
    let e = s.solve(&gravity, StaticsModel::ConstantCurvature, &o).unwrap_err();
    assert_eq!(e, StaticsError::NotInModel { what: "gravity" });
    let beyond = Load::tensions(vec![]).with_point_load(PointLoad::new(-1.0, [1.0, 0.0, 0.0], [0.0; 3]));
    assert!(matches!(s.solve(&beyond, StaticsModel::Cosserat, &o), Err(StaticsError::LoadPosition { .. })));
    let peer = Statics::new(&cc_robot::presets::peer_robot()).unwrap();
    let e = peer.solve(&Load::tensions(vec![0.0; 6]).with_gravity([0.0, 0.0, -9.81]), StaticsModel::Cosserat, &o);
    assert!(e.unwrap_err().to_string().contains("has no `density`"));
    let twice = Load::tensions(vec![1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let twice = Load { displacements: vec![Some(1.0), None, None, None, None, None], ..twice };
    assert_eq!(peer.solve(&twice, StaticsModel::Cosserat, &o), Err(StaticsError::DrivenTwice { index: 1 }));
    let nan = Load::tensions(vec![0.0; 6]).with_displacement(3, f64::NAN);
    assert!(matches!(peer.solve(&nan, StaticsModel::Cosserat, &o), Err(StaticsError::Displacement { index: 4, .. })));
    assert!(matches!(
        peer.solve_with_stations(&Load::tensions(vec![0.0; 6]), StaticsModel::Cosserat, &o, &[f64::NAN]),
        Err(StaticsError::StationPosition { .. })
    ));
}

#[test]
fn cc_carries_point_loads_and_moves_as_the_cosserat_rod_does() {
    // a lateral point load at the middle of the peer robot: what it adds to the tip's
    // displacement in cc is within 15% of what it adds to the Cosserat rod's (11.7 against
    // 13.1 mm when this was written: the load's moment falls linearly along the first
    // section, which cc takes at its midpoint and one arc cannot follow)
    let peer = Statics::new(&cc_robot::presets::peer_robot()).unwrap();
    let tensions = Load::tensions(vec![1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let pushed = tensions.clone().with_point_load(PointLoad::new(200.0, [0.02, 0.0, 0.0], [0.0; 3]));
    let o = StaticsOptions::default();
    let moved = |model| {
        let before = peer.solve(&tensions, model, &o).unwrap().tip_position();
        let after = peer.solve(&pushed, model, &o).unwrap().tip_position();
        vec3::sub(after, before)
    };
    let (cc, rod) = (moved(StaticsModel::ConstantCurvature), moved(StaticsModel::Cosserat));
    assert!(vec3::norm(rod) > 1.0, "{rod:?}");
    assert!(vec3::distance(cc, rod) < 0.15 * vec3::norm(rod), "cc {cc:?} vs cosserat {rod:?}");
}

#[test]
fn a_plain_rod_has_kinematics_and_no_tendon_map() {
    use cc_robot::Kinematics;
    let rod = Chain::from_toml(ROD_TOML).unwrap();
    // its kinematics is the arcs' (no tendons needed)
    assert_eq!(rod.position(&[0.0; 4]).unwrap(), [0.0, 0.0, 600.0]);
    assert!(rod.space().tendon_rows().is_empty());
    // the inverse tendon map says why it cannot answer, instead of a straight rod
    let e = rod.space().configuration_from_tendons(&[vec![], vec![]]).unwrap_err();
    assert!(e.to_string().contains("no tendons"), "{e}");
    // a plain rod round-trips through its file
    assert_eq!(Chain::from_toml(&rod.to_toml()).unwrap().spec(), rod.spec());
}
