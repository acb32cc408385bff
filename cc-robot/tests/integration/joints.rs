//! Rigid joints (work in progress): the description's joint items and DH rows, and each
//! joint's dual quaternion against homogeneous DH matrices written out here.

use std::f64::consts::FRAC_PI_2;

use cc_description::{DhRow, JointMotion, JointPlacement, JointSpec};
use cc_robot::Joint;
use cc_robot::prelude::*;
use nalgebra::Matrix4;

/// Standard DH: `Rz(theta) Tz(d) Tx(a) Rx(alpha)`.
fn dh(theta: f64, d: f64, a: f64, alpha: f64) -> Matrix4<f64> {
    let (st, ct) = theta.sin_cos();
    let (sa, ca) = alpha.sin_cos();
    Matrix4::new(ct, -st * ca, st * sa, a * ct, st, ct * ca, -ct * sa, a * st, 0.0, sa, ca, d, 0.0, 0.0, 0.0, 1.0)
}

/// Modified DH (Craig): `Rx(alpha) Tx(a) Rz(theta) Tz(d)`.
fn mdh(theta: f64, d: f64, a: f64, alpha: f64) -> Matrix4<f64> {
    let (st, ct) = theta.sin_cos();
    let (sa, ca) = alpha.sin_cos();
    Matrix4::new(ct, -st, 0.0, a, st * ca, ct * ca, -sa, -d * sa, st * sa, ct * sa, ca, d * ca, 0.0, 0.0, 0.0, 1.0)
}

fn matrix(x: &dq_core::DualQuaternion<f64>) -> Matrix4<f64> {
    x.to_matrix4()
}

/// The KUKA LWR4 table of DQ Robotics (standard DH, mm).
const LWR4_D: [f64; 7] = [310.0, 0.0, 400.0, 0.0, 390.0, 0.0, 0.0];
const LWR4_ALPHA: [f64; 7] = [FRAC_PI_2, -FRAC_PI_2, -FRAC_PI_2, FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, 0.0];
/// The Franka Panda table of DQ Robotics (modified DH, mm).
const PANDA_D: [f64; 7] = [333.0, 0.0, 316.0, 0.0, 384.0, 0.0, 0.0];
const PANDA_A: [f64; 7] = [0.0, 0.0, 0.0, 82.5, -82.5, 0.0, 88.0];
const PANDA_ALPHA: [f64; 7] = [0.0, -FRAC_PI_2, FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, FRAC_PI_2, FRAC_PI_2];

fn arm(modified: bool, motion: JointMotion) -> Vec<(Joint, DhRow)> {
    (0..7)
        .map(|i| {
            let row = if modified {
                DhRow { theta: 0.1 * i as f64, d: PANDA_D[i], a: PANDA_A[i], alpha: PANDA_ALPHA[i] }
            } else {
                DhRow { theta: -0.2 * i as f64, d: LWR4_D[i], a: 10.0 * i as f64, alpha: LWR4_ALPHA[i] }
            };
            let placement = if modified { JointPlacement::ModifiedDh(row) } else { JointPlacement::Dh(row) };
            let spec = JointSpec::new(format!("j{i}"), motion, [-3.0, 3.0]).with_placement(placement);
            (Joint::new(spec).unwrap(), row)
        })
        .collect()
}

#[test]
fn dh_rows_in_both_conventions_match_homogeneous_matrices() {
    let q = [0.3, -0.7, 1.1, -1.9, 0.4, 2.2, -0.5];
    for modified in [false, true] {
        for motion in [JointMotion::Revolute, JointMotion::Prismatic] {
            let joints = arm(modified, motion);
            let (mut x, mut m, mut other) =
                (dq_core::DualQuaternion::identity(), Matrix4::identity(), Matrix4::identity());
            for ((joint, row), &qi) in joints.iter().zip(&q) {
                let value = if motion == JointMotion::Revolute { qi } else { 40.0 * qi };
                let (theta, d) = match motion {
                    JointMotion::Revolute => (row.theta + value, row.d),
                    JointMotion::Prismatic => (row.theta, row.d + value),
                };
                x = x * joint.pose(value);
                type Row = fn(f64, f64, f64, f64) -> Matrix4<f64>;
                let (this, that): (Row, Row) = if modified { (mdh, dh) } else { (dh, mdh) };
                m *= this(theta, d, row.a, row.alpha);
                other *= that(theta, d, row.a, row.alpha);
            }
            let gap = (matrix(&x) - m).abs().max();
            assert!(gap <= 1e-12 * m.abs().max(), "modified {modified}, {motion:?}: {gap}");
            // a row read in the other convention is another arm
            assert!((matrix(&x) - other).abs().max() > 1.0, "modified {modified}, {motion:?}");
        }
    }
}

#[test]
fn an_axis_joint_turns_or_slides_along_its_unit_axis() {
    let h = 0.5_f64.sqrt();
    let spec =
        JointSpec::new("roll", JointMotion::Revolute, [-3.0, 3.0]).with_placement(JointPlacement::Axis([h, h, 0.0]));
    let roll = Joint::new(spec).unwrap();
    let r = roll.pose(0.8_f64).rotation().to_array();
    let (s, c) = 0.4_f64.sin_cos();
    assert!((r[0] - c).abs() < 1e-15 && (r[1] - s * h).abs() < 1e-15 && (r[2] - s * h).abs() < 1e-15 && r[3] == 0.0);
    let stage = Joint::new(JointSpec::new("insertion", JointMotion::Prismatic, [0.0, 250.0])).unwrap();
    assert_eq!(stage.pose(120.0_f64).translation(), [0.0, 0.0, 120.0]);
    // exact derivative at zero by forward AD: d/dq of a revolute pose is half the axis
    let d = roll.pose(dq_core::Dual::variable(0.0));
    assert_eq!(d.real.to_array().map(|c| c.eps[0]), [0.0, 0.5 * h, 0.5 * h, 0.0]);
}

const CATHETER: &str = include_str!("../../robots/catheter.toml");
const LWR4_TDCR: &str = include_str!("../../robots/lwr4_tdcr.toml");

fn file_error(text: &str) -> String {
    Chain::from_toml(text).unwrap_err().to_string()
}

#[test]
fn joint_items_are_validated_with_their_line() {
    let bad = |from: &str, to: &str| file_error(&CATHETER.replacen(from, to, 1));
    assert!(bad("limits = [0, 250]", "limits = [\"0 deg\", 250]").contains("`deg` applies only to angles"));
    assert!(bad("limits = [0, 250]", "limits = [250, 0]").contains("min <= max"));
    assert!(bad("limits = [0, 250]", "limits = [0, 1e9]").contains("within +-100000 mm"));
    assert!(bad("motion = \"prismatic\"", "motion = \"rotary\"").contains("`revolute` or `prismatic`"));
    assert!(bad("motion = \"prismatic\"\n", "").contains("needs a `motion`"));
    assert!(bad("limits = [0, 250]", "limits = [0, 250]\naxis = [1, 1, 0]").contains("unit vector"));
    assert!(bad("limits = [0, 250]", "limits = [0, 250]\ntheta = 1").contains("needs its `convention`"));
    assert!(bad("limits = [0, 250]", "limits = [0, 250]\naxis = [1, 0, 0]\nconvention = \"dh\"").contains("not both"));
    assert!(bad("name = \"roll\"", "name = \"insertion\"").contains("used twice"));
    assert!(bad("\"180 deg\"]", "\"2000 deg\"]").contains("four turns"));
    let e = bad("limits = [0, 250]", "limits = [250, 0]");
    assert!(e.starts_with("<text>:"), "{e}");
    // a through-routed tendon cannot cross a joint
    let through = CATHETER.replacen("name = \"distal\"", "name = \"distal\"\nrouting = \"through\"", 1).replacen(
        "[[links]]\nkind = \"section\"\nname = \"distal\"",
        "[[links]]\nkind = \"joint\"\nname = \"wrist\"\nmotion = \"revolute\"\nlimits = [-1, 1]\n\n[[links]]\nkind = \"section\"\nname = \"distal\"",
        1,
    );
    assert!(file_error(&through).contains("would cross the joint links[3]"), "{}", file_error(&through));
}

#[test]
fn hybrid_chains_match_the_product_of_homogeneous_matrices_and_read_back_exactly() {
    let mut rng = 0.37_f64;
    let mut next = || {
        rng = (rng * 9301.0 + 0.49297).fract();
        rng
    };
    for text in [CATHETER, LWR4_TDCR] {
        let chain = Chain::from_toml(text).unwrap();
        assert_eq!(Chain::from_toml(&chain.to_toml()).unwrap(), chain);
        for _ in 0..20 {
            let q: Vec<f64> = chain
                .space()
                .limits()
                .iter()
                .map(|[lo, hi]| lo.max(-2.0) + next() * (hi.min(2.0) - lo.max(-2.0)))
                .collect();
            let m = cc_robot::reference::tip_matrix(&chain, &q).unwrap();
            let x = chain.pose(&q).unwrap().to_matrix4();
            let gap = (x - m).abs().max();
            assert!(gap <= 1e-12 * m.abs().max(), "{}: {gap}", chain.name());
        }
    }
    let catheter = Chain::from_toml(CATHETER).unwrap();
    assert_eq!(catheter.space().labels(), ["insertion", "roll", "phi1", "delta1", "phi2", "delta2"]);
    assert_eq!(catheter.position(&[100.0, 0.3, 0.0, 0.0, 0.0, 0.0]).unwrap(), [0.0, 0.0, 1060.0]);
    assert_eq!(catheter.space().straight(), vec![0.0; 6]);
    assert!(catheter.space().check(&[-1.0, 0.0, 0.0, 0.0, 0.0, 0.0]).unwrap_err().to_string().contains("insertion"));
    // an arm alone has frames at its tool, and no sections to ask about
    let arm = cc_robot::presets::kuka_lwr4();
    let e = arm.frame(&[0.0; 7], 0, 1.0).unwrap_err().to_string();
    assert_eq!(e, "section 0 does not exist: the robot has no sections (only joints)");
    assert!(arm.backbone_frames(&[0.0; 7], 2).unwrap().is_empty() && arm.space().tendon_rows().is_empty());
    let lwr4 = Chain::from_toml(LWR4_TDCR).unwrap();
    assert_eq!(lwr4.dof(), 11);
    // straight up: 310 + 400 + 390 mm of arm, then 960 mm of sections
    assert!((lwr4.position(&[0.0; 11]).unwrap()[2] - 2060.0).abs() < 1e-9);
}

#[test]
fn the_presets_are_the_files_and_the_published_tables() {
    assert_eq!(cc_robot::presets::catheter(), Chain::from_toml(CATHETER).unwrap());
    assert_eq!(cc_robot::presets::lwr4_tdcr(), Chain::from_toml(LWR4_TDCR).unwrap());
    let q = [0.3, -0.7, 1.1, -1.9, 0.4, 2.2, -0.5];
    // the LWR4: a product of standard DH matrices
    let mut m = Matrix4::identity();
    for i in 0..7 {
        m *= dh(q[i], LWR4_D[i], 0.0, LWR4_ALPHA[i]);
    }
    let x = cc_robot::presets::kuka_lwr4().pose(&q).unwrap().to_matrix4();
    assert!((x - m).abs().max() <= 1e-12 * m.abs().max());
    // the Panda: base, a product of modified DH matrices, flange
    let mut m = Matrix4::new_translation(&nalgebra::Vector3::new(41.3, 0.0, 0.0));
    for i in 0..7 {
        m *= mdh(q[i], PANDA_D[i], PANDA_A[i], PANDA_ALPHA[i]);
    }
    m *= Matrix4::new_translation(&nalgebra::Vector3::new(0.0, 0.0, 107.0));
    let x = cc_robot::presets::franka_panda().pose(&q).unwrap().to_matrix4();
    assert!((x - m).abs().max() <= 1e-12 * m.abs().max());
}

#[test]
fn generated_expressions_of_hybrid_robots_equal_the_generic_path() {
    for robot in [cc_robot::presets::catheter(), cc_robot::presets::lwr4_tdcr()] {
        let fk = cc_robot::codegen::fk_function(&robot, "fk").unwrap();
        let jacobian = cc_robot::codegen::jacobian_function(&robot, "jacobian").unwrap();
        let n = robot.dof();
        for k in 0..20 {
            let q: Vec<f64> =
                (0..n).map(|i| if k == 0 { 0.0 } else { 0.1 + 0.05 * ((i * 7 + k * 3) % 11) as f64 }).collect();
            let x = robot.pose(&q).unwrap().to_array();
            for (e, v) in fk.outputs.iter().zip(x) {
                assert!((e.evaluate(&q) - v).abs() <= 1e-12 * (1.0 + v.abs()), "{}", robot.name());
            }
            let j = robot.geometric_jacobian(&q).unwrap();
            for (i, e) in jacobian.outputs.iter().enumerate() {
                let v = j[(i / n, i % n)];
                assert!((e.evaluate(&q) - v).abs() <= 1e-12 * (1.0 + v.abs()), "{} J[{i}]", robot.name());
            }
        }
    }
}

#[test]
fn the_macro_robots_with_joints_are_the_presets_and_their_fields_are_the_joints() {
    use cc_robot::examples::{Catheter, CatheterConfiguration, Lwr4Tdcr};
    let same = |declared: cc_description::RobotSpec, preset: Chain| {
        let mut declared = declared;
        declared.name.clone_from(&preset.spec().name);
        assert_eq!(&declared, preset.spec());
    };
    same(Catheter::spec(), cc_robot::presets::catheter());
    same(Lwr4Tdcr::spec(), cc_robot::presets::lwr4_tdcr());
    // and `==` says so (the robots' names, a label, differ in case)
    assert_eq!(Catheter.to_chain(), cc_robot::presets::catheter());
    assert_eq!(Lwr4Tdcr.to_chain(), cc_robot::presets::lwr4_tdcr());
    assert_eq!(
        Catheter::COORDINATES,
        ["insertion", "roll", "proximal_phi", "proximal_delta", "distal_phi", "distal_delta"]
    );
    let q = CatheterConfiguration { insertion: 100.0, roll: 0.4, proximal_phi: 0.3, ..Default::default() };
    let chain = cc_robot::presets::catheter();
    let (a, b) = (Catheter.tip(&q), chain.pose(&q.to_array()).unwrap());
    assert!(a.to_array().iter().zip(b.to_array()).all(|(x, y)| (x - y).abs() < 1e-12));
    let q: Vec<f64> = (0..11).map(|i| 0.1 * i as f64 - 0.4).collect();
    let (a, b) = (Lwr4Tdcr.pose(&q).unwrap(), cc_robot::presets::lwr4_tdcr().pose(&q).unwrap());
    assert!(a.to_array().iter().zip(b.to_array()).all(|(x, y)| (x - y).abs() < 1e-9));
}
