//! Shared strategies and helpers for the dq-core tests.
#![allow(dead_code)]

use dq_core::{DualQuaternion, Quaternion};
use proptest::prelude::*;

pub fn unit_quaternion() -> impl Strategy<Value = Quaternion<f64>> {
    prop::array::uniform4(-1.0..1.0_f64)
        .prop_filter("non-degenerate", |a| a.iter().map(|x| x * x).sum::<f64>() > 1e-3)
        .prop_map(|a| Quaternion::from_array(a).try_normalize().unwrap())
}

pub fn translation() -> impl Strategy<Value = [f64; 3]> {
    prop::array::uniform3(-500.0..500.0_f64)
}

pub fn rigid_motion() -> impl Strategy<Value = DualQuaternion<f64>> {
    (unit_quaternion(), translation()).prop_map(|(r, t)| DualQuaternion::from_rotation_translation(r, t))
}

pub fn quaternion() -> impl Strategy<Value = Quaternion<f64>> {
    prop::array::uniform4(-3.0..3.0_f64).prop_map(Quaternion::from_array)
}

pub fn dual_quaternion() -> impl Strategy<Value = DualQuaternion<f64>> {
    prop::array::uniform8(-3.0..3.0_f64).prop_map(DualQuaternion::from_array)
}

/// Slices equal to `tol`, relative to their size (for plain arrays; quaternion types use `approx`).
pub fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol * (1.0 + x.abs().max(y.abs())))
}

/// Same rigid motion (x or -x).
pub fn same_motion(a: &DualQuaternion<f64>, b: &DualQuaternion<f64>, tol: f64) -> bool {
    let (a8, b8) = (a.to_array(), b.to_array());
    let neg: Vec<f64> = b8.iter().map(|x| -x).collect();
    close(&a8, &b8, tol) || close(&a8, &neg, tol)
}
