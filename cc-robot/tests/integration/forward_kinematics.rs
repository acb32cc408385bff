//! Forward kinematics against the independent homogeneous-matrix model.

use crate::common;

use cc_robot::prelude::*;
use cc_robot::{DEFAULT_TAYLOR_ORDER, presets};
use common::*;
use std::f64::consts::PI;

#[test]
fn worked_value_single_section() {
    let s = presets::paper_robot().sections().next().unwrap().clone();
    let p = s.pose(&[0.7, 0.4]).unwrap().translation();
    let expected = [148.52207227, 62.79412499, 441.74927125];
    for i in 0..3 {
        assert!((p[i] - expected[i]).abs() < 1e-8, "{p:?}");
    }
}

#[test]
fn worked_value_two_sections_reach_p2() {
    let robot = presets::paper_robot();
    let p = robot.position(&[0.50077283, 0.84570048, 1.037373, 0.63563323]).unwrap();
    let d: f64 = (0..3).map(|i| (p[i] - presets::PAPER_P2[i]).powi(2)).sum::<f64>().sqrt();
    assert!(d < 2e-6, "distance {d}");
}

#[test]
fn random_configurations_match_matrices_in_both_coordinate_systems() {
    let robot = presets::paper_robot();
    let uv_robot = robot.with_coordinates(Coordinates::BendingVector);
    let mut rng = Rng(7);
    for _ in 0..500 {
        let q = [rng.uniform(0.0, PI), rng.uniform(-PI, PI), rng.uniform(0.0, PI), rng.uniform(-PI, PI)];
        let reference = chain_matrix(&[(q[0], q[1], 480.0), (q[2], q[3], 480.0)]);
        let uv = robot.convert_configuration(&q, Coordinates::BendingVector).unwrap();
        for m in [robot.pose(&q).unwrap().to_matrix4(), uv_robot.pose(&uv).unwrap().to_matrix4()] {
            let (pos, rot) = max_abs_diff(&m, &reference);
            assert!(pos < 1e-9 && rot < 1e-12, "q = {q:?}: pos {pos:e}, rot {rot:e}");
        }
    }
}

#[test]
fn special_configurations_match_matrices() {
    let robot = presets::paper_robot();
    let uv_robot = robot.with_coordinates(Coordinates::BendingVector);
    for phi in [0.0, 1e-9, 1e-6, 0.5, 1.0, PI - 1e-6] {
        for delta in [0.0, 0.3, -2.0] {
            let q = [phi, delta, phi, -delta];
            let reference = chain_matrix(&[(phi, delta, 480.0), (phi, -delta, 480.0)]);
            let uv = robot.convert_configuration(&q, Coordinates::BendingVector).unwrap();
            for m in [robot.pose(&q).unwrap().to_matrix4(), uv_robot.pose(&uv).unwrap().to_matrix4()] {
                let (pos, rot) = max_abs_diff(&m, &reference);
                assert!(pos < 1e-9 && rot < 1e-12, "phi {phi}, delta {delta}: pos {pos:e}, rot {rot:e}");
            }
        }
    }
}

#[test]
fn extension_and_twist_match_matrices() {
    let tendons = TendonLayout::evenly_spaced(3, 8.0).unwrap();
    let s =
        Section::new("s", 200.0, tendons).unwrap().with_extension(150.0, 250.0).unwrap().with_twist(-1.0, 1.0).unwrap();
    let robot = Chain::builder("ext")
        .section(s.clone())
        .section(s.with_coordinates(Coordinates::BendingVector).clone_named("t"))
        .build()
        .unwrap();
    let mut rng = Rng(3);
    for _ in 0..100 {
        let (phi, delta, l, tau) =
            (rng.uniform(0.0, 1.5), rng.uniform(-PI, PI), rng.uniform(150.0, 250.0), rng.uniform(-1.0, 1.0));
        let (phi2, delta2, l2, tau2) =
            (rng.uniform(0.0, 1.5), rng.uniform(-PI, PI), rng.uniform(150.0, 250.0), rng.uniform(-1.0, 1.0));
        let (u2, v2) = cc_robot::phi_delta_to_uv(phi2, delta2);
        let q = [phi, delta, l, tau, u2, v2, l2, tau2];
        let reference = section_matrix(phi, delta, l, tau) * section_matrix(phi2, delta2, l2, tau2);
        let (pos, rot) = max_abs_diff(&robot.pose(&q).unwrap().to_matrix4(), &reference);
        assert!(pos < 1e-9 && rot < 1e-12, "pos {pos:e}, rot {rot:e}");
    }
}

trait CloneNamed {
    fn clone_named(self, name: &str) -> Self;
}
impl CloneNamed for Section {
    fn clone_named(self, name: &str) -> Self {
        let mut spec = self.spec().clone();
        spec.name = name.into();
        Section::from_spec(spec).unwrap()
    }
}

#[test]
fn base_offsets_and_tool_are_applied_in_order() {
    let s = presets::paper_robot().sections().next().unwrap().clone();
    let base =
        DualQuaternion::from_rotation_translation(Quaternion::from_axis_angle([1.0, 0.0, 0.0], 0.3), [10.0, 0.0, 0.0]);
    let spacer = DualQuaternion::from_translation([0.0, 0.0, 20.0]);
    let tool =
        DualQuaternion::from_rotation_translation(Quaternion::from_axis_angle([0.0, 0.0, 1.0], 1.0), [0.0, 0.0, 5.0]);
    let robot = Chain::builder("r")
        .base(base)
        .section(s.clone())
        .offset(spacer)
        .section(s.clone_named("b"))
        .tool(tool)
        .build()
        .unwrap();
    let q = [0.4, 0.1, 0.9, -1.2];
    let expected = base.to_matrix4()
        * section_matrix(0.4, 0.1, 480.0, 0.0)
        * spacer.to_matrix4()
        * section_matrix(0.9, -1.2, 480.0, 0.0)
        * tool.to_matrix4();
    let (pos, rot) = max_abs_diff(&robot.pose(&q).unwrap().to_matrix4(), &expected);
    assert!(pos < 1e-9 && rot < 1e-12);
}

#[test]
fn dh_matches_away_from_zero_and_fails_at_zero() {
    let robot = presets::paper_robot();
    let dh = DhModel::exact(&robot);
    let mut rng = Rng(11);
    for _ in 0..200 {
        let q = [rng.uniform(0.01, 1.5), rng.uniform(-PI, PI), rng.uniform(0.01, 1.5), rng.uniform(-PI, PI)];
        let (a, b) = (dh.pose(&q).unwrap(), robot.pose(&q).unwrap());
        let (pos, rot) = max_abs_diff(&a.to_matrix4(), &b.to_matrix4());
        assert!(pos < 1e-9 && rot < 1e-12, "pos {pos:e} rot {rot:e}");
    }
    let straight = dh.position(&[0.0_f64; 4]).unwrap();
    assert!(straight.iter().any(|v| v.is_nan()), "the literal DH model is 0/0 at phi = 0: {straight:?}");
}

#[test]
fn dh_taylor_error_grows_with_bending_and_shrinks_with_order() {
    let robot = presets::paper_robot();
    let err = |order: u32, phi: f64| {
        let t = DhModel::taylor(&robot, order).unwrap();
        let q = [phi, 0.3, phi, 0.3];
        let (a, b) = (t.position(&q).unwrap(), robot.position(&q).unwrap());
        (0..3).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>().sqrt()
    };
    assert_eq!(err(DEFAULT_TAYLOR_ORDER, 0.0), 0.0);
    assert!(err(4, 0.2) < err(4, 0.8) && err(4, 0.8) < err(4, 1.5));
    assert!(err(8, 1.5) < err(4, 1.5) && err(4, 1.5) < err(2, 1.5));
    assert!(err(4, 1.5) > 1e-3, "truncation at order 4 shows at phi = 1.5: {}", err(4, 1.5));
}

#[test]
fn wrong_length_and_nan_are_errors() {
    let robot = presets::paper_robot();
    assert!(matches!(robot.pose(&[0.0_f64; 3]), Err(RobotError::WrongDof { expected: 4, got: 3 })));
    assert!(matches!(robot.pose(&[f64::NAN, 0.0, 0.0, 0.0]), Err(RobotError::NonFinite { .. })));
    assert!(DhModel::exact(&robot).pose(&[0.0_f64; 5]).is_err());
}

#[test]
fn frames_backbone_and_lines_are_consistent() {
    let robot = presets::paper_robot();
    let q = [0.7, 0.4, 1.1, -0.5];
    let tip = robot.pose(&q).unwrap();
    let frames = robot.section_frames(&q).unwrap();
    assert_eq!(frames.len(), 2);
    assert_eq!(frames[1].to_array(), tip.to_array());
    let pts = robot.backbone(&q, 10).unwrap();
    assert_eq!(pts.len(), 21);
    let t = tip.translation();
    assert!((0..3).all(|i| (pts[20][i] - t[i]).abs() < 1e-9));
    let f0 = frames[0].translation();
    assert!((0..3).all(|i| (pts[10][i] - f0[i]).abs() < 1e-9));
    // consecutive backbone points are equally spaced along an arc (chord length constant)
    let chord = |a: [f64; 3], b: [f64; 3]| (0..3).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>().sqrt();
    assert!((chord(pts[0], pts[1]) - chord(pts[4], pts[5])).abs() < 1e-9);
    // the z and y lines of the tip frame pass through the tip (their moments vanish there)
    let (z, y) = robot.tip_lines(&q).unwrap();
    for line in [z, y] {
        let m_at_tip = [
            line.moment[0] - (t[1] * line.direction[2] - t[2] * line.direction[1]),
            line.moment[1] - (t[2] * line.direction[0] - t[0] * line.direction[2]),
            line.moment[2] - (t[0] * line.direction[1] - t[1] * line.direction[0]),
        ];
        assert!(m_at_tip.iter().all(|m| m.abs() < 1e-9));
    }
    let dot: f64 = (0..3).map(|i| z.direction[i] * y.direction[i]).sum();
    assert!(dot.abs() < 1e-15);
}

#[test]
fn presets_are_valid() {
    for robot in [presets::paper_robot(), presets::paper_robot_through_routing()] {
        let rebuilt = Chain::builder(robot.name()).section(robot.sections().next().unwrap().clone());
        assert!(rebuilt.build().is_ok());
        for (i, s) in robot.sections().enumerate() {
            s.validate(&format!("section {i}")).unwrap();
        }
    }
}

#[test]
fn huge_finite_bends_give_finite_poses_and_jacobians() {
    // (u, v) beyond 1.3e154 overflows u^2: the pose must still be the arc of that bend
    let uv = presets::paper_robot().with_coordinates(Coordinates::BendingVector);
    let pd = presets::paper_robot();
    for (u, v) in [(1e155, 0.0), (3e200, -4e200), (1e308, 1e308), (-1.7e308, 0.0)] {
        let phi = f64::hypot(u, v);
        let delta = f64::atan2(v, u);
        let a = uv.pose(&[u, v, 0.3, 0.0]).unwrap();
        let b = pd.pose(&[phi, delta, 0.3, 0.0]).unwrap();
        assert!(a.is_finite(), "{u} {v}");
        let (pa, pb) = (a.translation(), b.translation());
        assert!((0..3).all(|i| (pa[i] - pb[i]).abs() < 1e-6 * (1.0 + pb[i].abs())), "{pa:?} {pb:?}");
        let j = uv.geometric_jacobian(&[u, v, 0.3, 0.0]).unwrap();
        assert!(j.iter().all(|x| x.is_finite()), "{u} {v}: {j}");
    }
    let j = pd.geometric_jacobian(&[1e308, 0.5, 0.2, 0.0]).unwrap();
    assert!(j.iter().all(|x| x.is_finite()), "{j}");
}

#[test]
fn overflowing_outputs_and_tiny_tendon_radii_are_errors() {
    let robot = presets::paper_robot();
    let e = robot.tendon_shortening(&[1e308, 0.0, 0.0, 0.0]).unwrap_err();
    assert!(matches!(e, RobotError::Overflow { .. }), "{e}");
    assert!(TendonLayout::evenly_spaced(4, 1e-300).is_err());
    assert!(TendonLayout::evenly_spaced(4, cc_robot::description::MIN_TENDON_RADIUS).is_ok());
}

#[test]
fn kept_bending_vector_spaces_equal_freshly_built_ones() {
    use cc_robot::{Coordinates, examples::PaperRobot};
    let fresh = |space: &cc_robot::ConfigurationSpace| space.in_coordinates(Coordinates::BendingVector);
    let chain = presets::paper_robot();
    assert_eq!(*chain.bending_vector_space(), fresh(chain.space()));
    assert_eq!(*PaperRobot.bending_vector_space(), fresh(PaperRobot.space()));
    let dh = cc_robot::DhModel::exact(&chain);
    assert_eq!(*dh.bending_vector_space(), fresh(dh.space()));
    assert_eq!(chain.bending_vector_space().labels(), ["u1", "v1", "u2", "v2"]);
}

/// Plain chains (sections of two coordinates only) compose their arcs directly; with an
/// identity offset between sections the same chain takes the general path over its links.
#[test]
fn plain_chains_agree_with_the_general_fold_over_links() {
    use cc_robot::{Chain, Coordinates};
    let paper = presets::paper_robot();
    let mut sections: Vec<_> = paper.sections().cloned().collect();
    let layout = cc_robot::TendonLayout::evenly_spaced(3, 8.0).unwrap();
    sections.push(cc_robot::Section::new("third", 300.0, layout).unwrap());
    let base =
        DualQuaternion::from_rotation_translation(Quaternion::from_axis_angle([0.0, 1.0, 0.0], 0.3), [1.0, 2.0, 3.0]);
    let tool = DualQuaternion::from_translation([0.0, 5.0, 10.0]);
    let build = |offset: bool, uv: bool, framed: bool| {
        let mut b = Chain::builder("check");
        if framed {
            b = b.base(base).tool(tool);
        }
        for (k, s) in sections.iter().enumerate() {
            if offset && k > 0 {
                b = b.offset(DualQuaternion::identity());
            }
            b = b.section(if uv && k == 1 { s.with_coordinates(Coordinates::BendingVector) } else { s.clone() });
        }
        b.build().unwrap()
    };
    let mut rng = Rng(7);
    for (uv, framed) in [(false, false), (true, false), (false, true), (true, true)] {
        let (plain, general) = (build(false, uv, framed), build(true, uv, framed));
        for _ in 0..50 {
            let q: Vec<f64> = (0..6).map(|_| rng.uniform(-1.5, 1.5)).collect();
            let (a, b) = (plain.pose(&q).unwrap().to_array(), general.pose(&q).unwrap().to_array());
            assert!(a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-12), "{a:?} vs {b:?}");
        }
        if !framed {
            assert_eq!(plain.pose(&[0.0; 6]).unwrap().translation(), [0.0, 0.0, 1260.0]);
        }
    }
}
