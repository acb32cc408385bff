//! Backbone frames against homogeneous matrices; every Jacobian of `Jacobians` and the
//! generic tendon map against central differences, on runtime chains and macro robots, both
//! routings, at random configurations and at the straight one.

use crate::common;

use cc_robot::examples::{Gripper, Snake};
use cc_robot::prelude::*;
use cc_robot::reference::section_matrix;
use common::Rng;
use dq_core::Dual;
use nalgebra::{DMatrix, Matrix4};

/// A configuration inside the box limits (the straight one when `straight`).
fn sample<K: Kinematics>(model: &K, rng: &mut Rng, straight: bool) -> Vec<f64> {
    if straight {
        return model.straight_configuration();
    }
    model.space().limits().iter().map(|[lo, hi]| rng.uniform(lo.max(-3.0), hi.min(3.0))).collect()
}

/// Central differences of any vector function of `q`: one column per coordinate.
fn central(q: &[f64], h: f64, f: impl Fn(&[f64]) -> Vec<f64>) -> DMatrix<f64> {
    let rows = f(q).len();
    let mut m = DMatrix::zeros(rows, q.len());
    for j in 0..q.len() {
        let (mut a, mut b) = (q.to_vec(), q.to_vec());
        a[j] += h;
        b[j] -= h;
        let (fa, fb) = (f(&a), f(&b));
        for i in 0..rows {
            m[(i, j)] = (fa[i] - fb[i]) / (2.0 * h);
        }
    }
    m
}

fn assert_close(what: &str, ad: &DMatrix<f64>, fd: &DMatrix<f64>, tol: f64) {
    assert_eq!(ad.shape(), fd.shape(), "{what}");
    assert!(ad.iter().all(|v| v.is_finite()), "{what}: not finite: {ad}");
    let err = (ad - fd).abs().max();
    let scale = 1.0 + fd.abs().max();
    assert!(err <= tol * scale, "{what}: AD vs central differences differ by {err}\nAD {ad}\nFD {fd}");
}

fn dyn_of<R: nalgebra::Dim, C: nalgebra::Dim, S: nalgebra::RawStorage<f64, R, C>>(
    m: &nalgebra::Matrix<f64, R, C, S>,
) -> DMatrix<f64> {
    DMatrix::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)])
}

/// The frame at `s` of section `section` from homogeneous matrices: base, the full
/// sections and offsets before it, and the section with bend, length and twist scaled by s.
fn reference_frame(chain: &Chain, q: &[f64], section: usize, s: f64) -> Matrix4<f64> {
    let mut m = chain.base().to_matrix4();
    let (mut at, mut k) = (0, 0);
    for link in chain.links() {
        match link {
            Link::Section(sec) => {
                let qs = &q[at..at + sec.dof()];
                let (u, v, length) = sec.bending_vector(qs).unwrap();
                let (phi, delta) = (u.hypot(v), v.atan2(u));
                let twist = sec.layout().twist_index().map_or(0.0, |i| qs[i]);
                if k == section {
                    return m * section_matrix(phi * s, delta, length * s, twist * s);
                }
                m *= section_matrix(phi, delta, length, twist);
                at += sec.dof();
                k += 1;
            }
            Link::Offset(o) => m *= o.to_matrix4(),
            Link::Joint(j) => {
                m *= cc_robot::reference::joint_matrix(j.spec(), q[at]);
                at += 1;
            }
        }
    }
    unreachable!("section {section} out of range")
}

fn robots() -> Vec<Chain> {
    vec![
        presets::paper_robot(),
        presets::paper_robot_through_routing(),
        presets::paper_robot().with_coordinates(Coordinates::BendingVector),
        Snake.to_chain(),
        Gripper.to_chain(),
        presets::peer_robot(),
        twisting(),
        Chain::from_toml(include_str!("../../robots/catheter.toml")).unwrap(),
        Chain::from_toml(include_str!("../../robots/lwr4_tdcr.toml")).unwrap(),
    ]
}

/// A section with extension and twist after an offset, in (u, v).
fn twisting() -> Chain {
    let proximal = presets::paper_robot().sections().next().unwrap().clone();
    let tip = proximal
        .with_name("tip")
        .unwrap()
        .with_extension(400.0, 520.0)
        .unwrap()
        .with_twist(-0.5, 0.5)
        .unwrap()
        .with_coordinates(Coordinates::BendingVector);
    Chain::builder("twisting")
        .section(proximal)
        .offset(DualQuaternion::from_translation([0.0, 5.0, 20.0]))
        .section(tip)
        .build()
        .unwrap()
}

#[test]
fn backbone_frames_match_homogeneous_matrices_at_every_fraction() {
    let mut rng = Rng(7);
    for robot in robots() {
        for trial in 0..6 {
            let q = sample(&robot, &mut rng, trial == 0);
            for frame in robot.backbone_frames(&q, 5).unwrap() {
                let expected = reference_frame(&robot, &q, frame.section, frame.s);
                let got = frame.pose.to_matrix4();
                let err = (got - expected).abs().max();
                assert!(err < 1e-9, "{} section {} s {}: {err}", robot.name(), frame.section, frame.s);
                assert_eq!(frame.pose, robot.frame(&q, frame.section, frame.s).unwrap());
            }
            // s = 1 of every section is its tip frame, and the last one the pose before the tool
            let tips = robot.section_frames(&q).unwrap();
            for (i, tip) in tips.iter().enumerate() {
                let at_one = robot.frame(&q, i, 1.0).unwrap();
                assert!((at_one.to_matrix4() - tip.to_matrix4()).abs().max() < 1e-12);
            }
        }
    }
}

#[test]
fn macro_robots_have_the_frames_of_their_chains() {
    let q = [0.4, -0.3, 0.2, 0.1, 130.0];
    for (section, s) in [(0, 0.25), (1, 0.5), (1, 1.0)] {
        assert_eq!(Snake.frame(&q, section, s).unwrap(), Snake.to_chain().frame(&q, section, s).unwrap());
    }
    let dh = DhModel::exact(&presets::paper_robot());
    assert!(matches!(dh.frame(&[0.0; 4], 0, 0.5), Err(RobotError::NoBackbone { .. })));
}

#[test]
fn bad_frame_requests_are_errors_that_say_what_is_allowed() {
    let robot = presets::paper_robot();
    let e = robot.frame(&[0.0; 4], 2, 0.5).unwrap_err();
    assert_eq!(e.to_string(), "section 2 does not exist: the robot has 2 sections (indices 0 to 1)");
    for s in [-0.1, 1.1, f64::NAN] {
        assert!(robot.frame(&[0.0; 4], 0, s).is_err(), "s = {s}");
    }
    let e = robot.backbone_frames(&[0.0; 4], 0).unwrap_err();
    assert!(e.to_string().contains("points"), "{e}");
    assert!(robot.point_jacobian(&[0.0; 4], 5, 0.5).is_err());
}

#[test]
fn point_jacobians_match_central_differences_on_the_whole_backbone() {
    let mut rng = Rng(11);
    for robot in robots() {
        for trial in 0..4 {
            let q = sample(&robot, &mut rng, trial == 0);
            for section in 0..robot.section_count() {
                for s in [0.0, 0.3, 1.0] {
                    let (p, j) = robot.point_jacobian(&q, section, s).unwrap();
                    assert_eq!(p, robot.frame(&q, section, s).unwrap().translation());
                    let fd = central(&q, 1e-6, |x| robot.frame(x, section, s).unwrap().translation().to_vec());
                    assert_close(&format!("{} point {section} {s}", robot.name()), &dyn_of(&j), &fd, 1e-6);
                }
            }
        }
    }
    // and on a macro robot through its own trait
    let q = [0.4, -0.3, 0.2, 0.1, 130.0];
    let (_, j) = Snake.point_jacobian(&q, 1, 0.5).unwrap();
    let fd = central(&q, 1e-6, |x| Snake.frame(x, 1, 0.5).unwrap().translation().to_vec());
    assert_close("Snake point", &dyn_of(&j), &fd, 1e-6);
}

fn tendons_of<K: Kinematics>(model: &K, q: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; model.space().tendon_rows().len()];
    model.space().tendon_shortenings_into(q, &mut out).unwrap();
    out
}

#[test]
fn tendon_jacobians_match_central_differences_for_both_routings() {
    let mut rng = Rng(5);
    for robot in robots() {
        for trial in 0..5 {
            let q = sample(&robot, &mut rng, trial == 0);
            // the generic map equals the grouped f64 one
            let flat: Vec<f64> = robot.tendon_shortening(&q).unwrap().concat();
            assert_eq!(tendons_of(&robot, &q), flat);
            let j = robot.tendon_jacobian(&q).unwrap();
            // the sparse chain rule equals forward AD through the whole tendon map, column by column
            for c in 0..q.len() {
                let seeded: Vec<Dual<f64>> =
                    q.iter().enumerate().map(|(i, &x)| Dual::new(x, [f64::from(u8::from(i == c))])).collect();
                let mut column = vec![Dual::constant(0.0); j.nrows()];
                robot.space().tendon_shortenings_into(&seeded, &mut column).unwrap();
                for (r, d) in column.iter().enumerate() {
                    assert!((j[(r, c)] - d.eps[0]).abs() <= 1e-13 * (1.0 + d.eps[0].abs()), "{}", robot.name());
                }
            }
            let fd = central(&q, 1e-6, |x| tendons_of(&robot, x));
            assert_close(&format!("{} tendons", robot.name()), &j, &fd, 1e-6);
            let qd: Vec<f64> = q.iter().map(|_| rng.uniform(-1.0, 1.0)).collect();
            let jd = robot.tendon_jacobian_derivative(&q, &qd).unwrap();
            let h = 1e-6;
            let step = |sign: f64| -> Vec<f64> { q.iter().zip(&qd).map(|(a, b)| a + sign * h * b).collect() };
            let fd_jd =
                (robot.tendon_jacobian(&step(1.0)).unwrap() - robot.tendon_jacobian(&step(-1.0)).unwrap()) / (2.0 * h);
            assert_close(&format!("{} tendon J_dot", robot.name()), &jd, &fd_jd, 1e-6);
        }
    }
    // a macro robot's tendon Jacobian is its chain's
    let q = [0.4, -0.3, 0.2, 0.1, 130.0];
    assert_eq!(Snake.tendon_jacobian(&q).unwrap(), Snake.to_chain().tendon_jacobian(&q).unwrap());
}

#[test]
fn tendon_jacobian_at_straight_is_exact() {
    // (phi, delta) at straight: d l / d phi = R cos(delta - sigma), d l / d delta = 0
    let robot = presets::paper_robot();
    let j = robot.tendon_jacobian(&[0.0; 4]).unwrap();
    for (r, row) in robot.space().tendon_rows().iter().enumerate() {
        let sigma = row.angle;
        let col = 2 * row.section;
        assert!((j[(r, col)] - 10.0 * sigma.cos()).abs() < 1e-15);
        assert_eq!(j[(r, col + 1)], 0.0);
    }
}

/// The pose as its 8 components.
fn pose8<K: Kinematics>(m: &K, q: &[f64]) -> Vec<f64> {
    m.pose(q).unwrap().to_array().to_vec()
}

#[test]
fn dq_robotics_jacobians_match_central_differences() {
    let mut rng = Rng(3);
    let gripper = Gripper;
    for robot in robots() {
        for trial in 0..4 {
            let q = sample(&robot, &mut rng, trial == 0);
            let name = robot.name().to_owned();
            let (x, jx) = robot.pose_jacobian(&q).unwrap();
            assert_eq!(x, robot.pose(&q).unwrap());
            assert_close(&format!("{name} pose"), &dyn_of(&jx), &central(&q, 1e-6, |y| pose8(&robot, y)), 1e-6);
            let jr = robot.rotation_jacobian(&q).unwrap();
            assert_eq!(dyn_of(&jr), dyn_of(&jx.fixed_rows::<4>(0)));
            let jt = robot.translation_jacobian(&q).unwrap();
            let t = |y: &[f64]| {
                let p = robot.position(y).unwrap();
                vec![0.0, p[0], p[1], p[2]]
            };
            assert_close(&format!("{name} translation"), &dyn_of(&jt), &central(&q, 1e-6, t), 1e-6);
            let axis = [0.3, -0.2, 0.9];
            let (line, jl) = robot.line_jacobian(&q, axis).unwrap();
            let l = |y: &[f64]| {
                let n = dq_core::vec3::norm(axis);
                let line = Line { direction: axis.map(|c| c / n), moment: [0.0; 3] }.transform(&robot.pose(y).unwrap());
                line.to_dual_quaternion().to_array().to_vec()
            };
            assert_eq!(line.to_dual_quaternion().to_array().to_vec(), l(&q));
            assert_close(&format!("{name} line"), &dyn_of(&jl), &central(&q, 1e-6, l), 1e-6);
            let point = [50.0, -20.0, 700.0];
            let (d2, jd) = robot.distance_jacobian(&q, point).unwrap();
            let d = |y: &[f64]| {
                let p = robot.position(y).unwrap();
                vec![(0..3).map(|i| (p[i] - point[i]).powi(2)).sum::<f64>()]
            };
            assert!((d2 - d(&q)[0]).abs() < 1e-9 * (1.0 + d2));
            assert_close(&format!("{name} distance"), &dyn_of(&jd), &central(&q, 1e-5, d), 1e-6);
            let qd: Vec<f64> = q.iter().map(|_| rng.uniform(-1.0, 1.0)).collect();
            let jdot = robot.pose_jacobian_derivative(&q, &qd).unwrap();
            let h = 1e-6;
            let step = |sign: f64| -> Vec<f64> { q.iter().zip(&qd).map(|(a, b)| a + sign * h * b).collect() };
            let fd = (dyn_of(&robot.pose_jacobian(&step(1.0)).unwrap().1)
                - dyn_of(&robot.pose_jacobian(&step(-1.0)).unwrap().1))
                / (2.0 * h);
            assert_close(&format!("{name} J_dot"), &dyn_of(&jdot), &fd, 1e-6);
        }
    }
    // the trait works on macro robots directly
    let q = [0.2, 0.1, -0.3, 0.4, 110.0];
    assert_eq!(gripper.pose_jacobian(&q).unwrap().1, gripper.to_chain().pose_jacobian(&q).unwrap().1);
    assert!(robots()[0].line_jacobian(&[0.0; 4], [0.0; 3]).is_err());
    assert!(robots()[0].pose_jacobian_derivative(&[0.0; 4], &[f64::NAN; 4]).is_err());
}

#[test]
fn tendon_motion_is_the_chain_rule_exactly() {
    let mut rng = Rng(9);
    for robot in robots() {
        let q = sample(&robot, &mut rng, false);
        let qd: Vec<f64> = q.iter().map(|_| rng.uniform(-1.0, 1.0)).collect();
        let qdd: Vec<f64> = q.iter().map(|_| rng.uniform(-1.0, 1.0)).collect();
        let m = robot.space().tendon_motion(&q, &qd, &qdd).unwrap();
        let j = robot.tendon_jacobian(&q).unwrap();
        let jd = robot.tendon_jacobian_derivative(&q, &qd).unwrap();
        let (qd_v, qdd_v) = (nalgebra::DVector::from_row_slice(&qd), nalgebra::DVector::from_row_slice(&qdd));
        let rate = &j * &qd_v;
        let acc = &j * &qdd_v + &jd * &qd_v;
        assert_eq!(m.shortening, tendons_of(&robot, &q));
        for i in 0..m.rate.len() {
            assert!((m.rate[i] - rate[i]).abs() < 1e-9, "{}", robot.name());
            assert!((m.acceleration[i] - acc[i]).abs() < 1e-9, "{}", robot.name());
        }
        // and against a second difference in time along q(t) = q + qd t + qdd t^2 / 2
        let h = 1e-4;
        let at = |t: f64| -> Vec<f64> { (0..q.len()).map(|i| q[i] + qd[i] * t + qdd[i] * t * t / 2.0).collect() };
        let (a, b, c) = (tendons_of(&robot, &at(-h)), tendons_of(&robot, &at(0.0)), tendons_of(&robot, &at(h)));
        for i in 0..b.len() {
            let fd = (a[i] - 2.0 * b[i] + c[i]) / (h * h);
            assert!(
                (m.acceleration[i] - fd).abs() < 1e-3 * (1.0 + fd.abs()),
                "{} {i}: {} vs {fd}",
                robot.name(),
                m.acceleration[i]
            );
        }
    }
    assert!(presets::paper_robot().space().tendon_motion(&[0.0; 4], &[0.0; 3], &[0.0; 4]).is_err());
}
