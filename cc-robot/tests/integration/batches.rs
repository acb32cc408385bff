//! Batches and SIMD lanes: the same generic kinematics on four configurations at once equals
//! the one-by-one results, on every model; batches on one core and on every core agree.

use crate::common;

use cc_robot::examples::{Gripper, Snake};
use cc_robot::prelude::*;
use cc_robot::{Parallelism, jacobians_batch, poses_batch, positions_batch};
use common::Rng;
use dq_core::simd::F64x4;

fn configurations<K: Kinematics>(model: &K, rng: &mut Rng, n: usize) -> Vec<f64> {
    let limits = model.space().limits().to_vec();
    let mut qs = Vec::with_capacity(n * limits.len());
    for k in 0..n {
        for [lo, hi] in &limits {
            // the straight configuration too (a series branch in every special function)
            qs.push(if k % 5 == 0 && *lo <= 0.0 { 0.0 } else { rng.uniform(lo.max(-3.0), hi.min(3.0)) });
        }
    }
    qs
}

/// Equal to rounding, NaN where the model itself gives NaN (the DH models at some bends).
fn close(a: &DualQuaternion<f64>, b: &DualQuaternion<f64>) -> bool {
    a.to_array()
        .iter()
        .zip(b.to_array())
        .all(|(x, y)| (x.is_nan() && y.is_nan()) || (x - y).abs() <= 1e-12 * (1.0 + y.abs()))
}

/// `lanes`: the model's pose runs on SIMD lanes (chains and declared robots; the DH models
/// branch on values and are batched one configuration at a time).
fn check_lanes<K: Kinematics + Sync>(model: &K, lanes: bool) {
    let mut rng = Rng(17);
    let dof = model.dof();
    let qs = configurations(model, &mut rng, 4);
    assert_eq!(model.as_chain().is_some(), lanes);
    if lanes {
        let lanes: Vec<F64x4> = (0..dof).map(|j| F64x4::new(std::array::from_fn(|l| qs[l * dof + j]))).collect();
        let x = model.pose(&lanes).unwrap();
        for l in 0..4 {
            let one = model.pose(&qs[l * dof..(l + 1) * dof]).unwrap();
            let lane = DualQuaternion::from_array(x.to_array().map(|c| c.to_array()[l]));
            assert!(close(&lane, &one), "{} lane {l}: {lane:?} vs {one:?}", model.model_name());
        }
    }
    // batches of a size that is not a multiple of four, on one core and on all
    let n = 1031;
    let qs = configurations(model, &mut rng, n);
    let (mut a, mut b) = (vec![DualQuaternion::identity(); n], vec![DualQuaternion::identity(); n]);
    poses_batch(model, &qs, &mut a, Parallelism::OneCore).unwrap();
    poses_batch(model, &qs, &mut b, Parallelism::AllCores).unwrap();
    assert!(a.iter().zip(&b).all(|(x, y)| close(x, y)), "{}: one core and all cores differ", model.model_name());
    let mut p = vec![[0.0; 3]; n];
    positions_batch(model, &qs, &mut p, Parallelism::AllCores).unwrap();
    for (k, q) in qs.chunks_exact(dof).enumerate() {
        let one = model.pose(q).unwrap();
        assert!(close(&a[k], &one), "{} configuration {k}", model.model_name());
        let (pk, ak) = (p[k], a[k].translation());
        assert!(pk.iter().zip(ak).all(|(x, y)| (x.is_nan() && y.is_nan()) || x == &y));
    }
}

#[test]
fn lanes_and_batches_equal_one_configuration_at_a_time() {
    check_lanes(&presets::paper_robot(), true);
    check_lanes(&presets::paper_robot().with_coordinates(Coordinates::BendingVector), true);
    check_lanes(&presets::paper_robot_through_routing(), true);
    check_lanes(&Snake, true);
    check_lanes(&Gripper, true);
    check_lanes(&Snake.to_chain(), true);
    check_lanes(&presets::catheter(), true);
    check_lanes(&presets::lwr4_tdcr(), true);
    check_lanes(&presets::franka_panda(), true);
    check_lanes(&DhModel::taylor(&presets::paper_robot(), 6).unwrap(), false);
}

#[test]
fn batch_errors_name_the_configuration_that_is_wrong() {
    let robot = presets::paper_robot();
    let mut qs = vec![0.1; 4 * 9];
    qs[4 * 6 + 2] = f64::NAN;
    let mut out = vec![DualQuaternion::identity(); 9];
    let e = poses_batch(&robot, &qs, &mut out, Parallelism::AllCores).unwrap_err();
    assert!(e.to_string().contains("q[2]"), "{e}");
    assert!(poses_batch(&robot, &qs[..7], &mut out, Parallelism::OneCore).is_err(), "not a multiple of the DOF");
    assert!(poses_batch(&robot, &qs[..8], &mut out, Parallelism::OneCore).is_err(), "output of the wrong size");
    let mut cols = vec![[0.0; 6]; 4 * 9];
    qs[4 * 6 + 2] = 0.1;
    jacobians_batch(&robot, &qs, &mut cols, Parallelism::AllCores).unwrap();
    let mut one = vec![[0.0; 6]; 4];
    robot.geometric_jacobian_into(&qs[..4], &mut one).unwrap();
    assert_eq!(&cols[..4], &one[..]);
}

#[test]
fn lanes_follow_every_lanes_own_branch_of_the_special_functions() {
    use dq_core::Scalar;
    let x = F64x4::new([0.0, 1e-3, 0.4, 2.5]);
    let (s, c) = x.sin_cos();
    for (i, v) in x.to_array().into_iter().enumerate() {
        assert!((x.sinc_given_sin(s).to_array()[i] - v.sinc()).abs() < 1e-15);
        assert!((x.cos_sqrt().to_array()[i] - v.cos_sqrt()).abs() < 1e-15);
        assert!((s.to_array()[i] - v.sin()).abs() < 1e-15 && (c.to_array()[i] - v.cos()).abs() < 1e-15);
        let (a, b) = F64x4::cos_sinc_norm(x, x * 2.0);
        let (ea, eb) = f64::cos_sinc_norm(v, 2.0 * v);
        assert!((a.to_array()[i] - ea).abs() < 1e-15 && (b.to_array()[i] - eb).abs() < 1e-15);
    }
    assert_eq!(x.sinc().to_array()[0], 1.0);
    assert_eq!((2.0 * x - 1.0).to_array(), [-1.0, -0.998, -0.19999999999999996, 4.0]);
}

#[test]
fn pose_and_tendon_jacobian_batches_are_the_single_calls() {
    use cc_robot::{Jacobians, Parallelism, pose_jacobians_batch, tendon_jacobians_batch};
    for robot in [cc_robot::presets::paper_robot(), cc_robot::presets::catheter()] {
        let n = robot.dof();
        let qs: Vec<f64> = (0..5 * n).map(|i| 0.3 * ((i as f64) * 0.71).sin()).map(|v| v.abs()).collect();
        let m = robot.space().tendon_rows().len();
        let (mut poses, mut tendons) = (vec![[0.0; 8]; 5 * n], vec![0.0; 5 * m * n]);
        pose_jacobians_batch(&robot, &qs, &mut poses, Parallelism::AllCores).unwrap();
        tendon_jacobians_batch(&robot, &qs, &mut tendons, Parallelism::OneCore).unwrap();
        for (k, q) in qs.chunks(n).enumerate() {
            let (_, pj) = robot.pose_jacobian(q).unwrap();
            let tj = robot.tendon_jacobian(q).unwrap();
            for c in 0..n {
                assert!((0..8).all(|r| poses[k * n + c][r] == pj[(r, c)]));
                assert!((0..m).all(|r| tendons[k * m * n + r * n + c] == tj[(r, c)]));
            }
        }
        assert!(pose_jacobians_batch(&robot, &qs, &mut poses[..n + 1], Parallelism::OneCore).is_err());
    }
}
