//! Identity, tiny angles, half turns and zero quaternions.

use std::f64::consts::PI;

use dq_core::{DqError, DualQuaternion, Quaternion};

fn rot(axis: [f64; 3], angle: f64) -> Quaternion<f64> {
    Quaternion::from_axis_angle(axis, angle)
}

#[test]
fn identity_log_angle_and_pow_are_exact() {
    let x = DualQuaternion::<f64>::identity();
    let l = x.ln().unwrap();
    assert_eq!(l.to_array(), [0.0; 8]);
    assert_eq!(x.real.rotation_angle(), 0.0);
    assert_eq!(x.powf(0.3).unwrap(), x);
    assert_eq!(x.sclerp(&x, 0.5).unwrap(), x);
}

#[test]
fn tiny_angles_keep_full_relative_accuracy() {
    for angle in [1e-12, 1e-9, 1e-6] {
        let x = DualQuaternion::from_rotation_translation(rot([0.0, 0.0, 1.0], angle), [1.0, 0.0, 0.0]);
        assert!((x.real.rotation_angle() - angle).abs() <= 1e-15 * angle);
        let l = x.ln().unwrap();
        assert!((l.real.z - angle / 2.0).abs() <= 1e-15 * angle);
        let back = l.exp();
        assert!((back.translation()[0] - 1.0).abs() < 1e-15);
        let half = x.powf(0.5).unwrap();
        assert!((half.real.rotation_angle() - angle / 2.0).abs() <= 1e-15 * angle);
    }
}

#[test]
fn half_turns_are_finite() {
    for angle in [PI, PI - 1e-9, PI + 1e-9] {
        let x = DualQuaternion::from_rotation_translation(rot([0.0, 1.0, 0.0], angle), [0.0, 0.0, 3.0]);
        let l = x.ln().unwrap();
        assert!(l.is_finite(), "log at {angle}");
        let back = l.exp();
        let t = back.translation();
        assert!((t[2] - 3.0).abs() < 1e-12, "translation back at {angle}: {t:?}");
        let m = DualQuaternion::identity().sclerp(&x, 0.5).unwrap();
        assert!(m.is_finite());
        assert!((m.real.rotation_angle() - angle.min(2.0 * PI - angle) / 2.0).abs() < 1e-9);
        assert!(x.real.rotation_vector().iter().all(|c| c.is_finite()));
    }
}

#[test]
fn zero_quaternions_are_errors_not_nan() {
    let z = Quaternion::<f64>::zero();
    assert_eq!(z.try_normalize(), Err(DqError::ZeroNorm));
    assert_eq!(z.try_inverse(), Err(DqError::ZeroNorm));
    assert_eq!(z.ln(), Err(DqError::ZeroNorm));
    let zd = DualQuaternion::<f64>::default();
    assert_eq!(zd.try_normalize(), Err(DqError::ZeroNorm));
    assert_eq!(zd.try_inverse(), Err(DqError::ZeroNorm));
    assert!(matches!(zd.ln(), Err(DqError::NotUnit { .. })));
    let nan = Quaternion::new(f64::NAN, 0.0, 0.0, 0.0);
    assert!(nan.try_normalize().is_err());
}

#[test]
fn negative_real_quaternion_log_is_an_error() {
    assert_eq!(Quaternion::new(-2.0, 0.0, 0.0, 0.0).ln(), Err(DqError::LogOfNegativeReal));
    // but as a rigid motion -1 is the identity, whose log is 0
    let minus_one = DualQuaternion::<f64>::identity().scale(-1.0);
    assert_eq!(minus_one.ln().unwrap().to_array(), [-0.0; 8].map(|v: f64| v.abs()));
}

#[test]
fn non_unit_input_to_log_is_rejected() {
    let x = DualQuaternion::<f64>::identity().scale(2.0);
    assert!(matches!(x.ln(), Err(DqError::NotUnit { .. })));
}

#[test]
fn non_rigid_matrices_are_rejected() {
    let mut m = nalgebra::Matrix4::<f64>::identity();
    m[(0, 0)] = -1.0;
    assert!(matches!(DualQuaternion::from_matrix4(&m), Err(DqError::NotRigid { .. })));
    let mut shear = nalgebra::Matrix4::<f64>::identity();
    shear[(0, 1)] = 0.5;
    assert!(DualQuaternion::from_matrix4(&shear).is_err());
}

#[test]
fn grassmann_product_matches_the_paper_formula() {
    // (r1, v1)(r2, v2) = (r1 r2 - v1.v2, r1 v2 + r2 v1 + v1 x v2), Eq. 2
    let (a, b) = (Quaternion::new(0.5_f64, 1.0, -2.0, 0.3), Quaternion::new(-1.5_f64, 0.2, 0.7, 2.0));
    let (v1, v2) = (a.vector(), b.vector());
    let dot = v1[0] * v2[0] + v1[1] * v2[1] + v1[2] * v2[2];
    let cross = [v1[1] * v2[2] - v1[2] * v2[1], v1[2] * v2[0] - v1[0] * v2[2], v1[0] * v2[1] - v1[1] * v2[0]];
    let p = a * b;
    assert!((p.w - (a.w * b.w - dot)).abs() < 1e-15);
    for i in 0..3 {
        assert!((p.vector()[i] - (a.w * v2[i] + b.w * v1[i] + cross[i])).abs() < 1e-15);
    }
}

#[test]
fn translation_is_recovered() {
    let x = DualQuaternion::from_rotation_translation(rot([1.0, 1.0, 0.0], 0.0), [4.0, 5.0, 6.0]);
    assert_eq!(x.translation(), [4.0, 5.0, 6.0]);
    let n = x.norm();
    assert_eq!((n.re, n.eps[0]), (1.0, 0.0));
}
