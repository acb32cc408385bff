//! AD Jacobians against central differences; rank at the straight configuration.

use crate::common;

use cc_robot::prelude::*;
use cc_robot::{InBendingVector, presets};
use common::Rng;
use nalgebra::{DMatrix, Matrix6xX};
use std::f64::consts::PI;

/// Central-difference geometric Jacobian: linear velocity from the position, angular
/// velocity from `2 rdot r*`.
fn fd_jacobian<K: Kinematics>(model: &K, q: &[f64], h: f64) -> Matrix6xX<f64> {
    let x0 = model.pose(q).unwrap();
    Matrix6xX::from_fn(q.len(), |row, col| {
        let (mut qp, mut qm) = (q.to_vec(), q.to_vec());
        qp[col] += h;
        qm[col] -= h;
        let (xp, xm) = (model.pose(&qp).unwrap(), model.pose(&qm).unwrap());
        if row < 3 {
            (xp.translation()[row] - xm.translation()[row]) / (2.0 * h)
        } else {
            let dr = (xp.real - xm.real).scale(1.0 / (2.0 * h));
            let w = dr * x0.real.conj();
            2.0 * w.vector()[row - 3]
        }
    })
}

fn rank(m: &Matrix6xX<f64>) -> usize {
    let d = DMatrix::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)]);
    d.svd(false, false).singular_values.iter().filter(|s| **s > 1e-8).count()
}

#[test]
fn ad_matches_central_differences_for_every_model() {
    let robot = presets::paper_robot();
    let uv = robot.with_coordinates(Coordinates::BendingVector);
    let dh = DhModel::exact(&robot);
    let taylor = DhModel::taylor(&robot, 6).unwrap();
    let mut rng = Rng(5);
    for _ in 0..50 {
        let q = [rng.uniform(0.05, 1.5), rng.uniform(-PI, PI), rng.uniform(0.05, 1.5), rng.uniform(-PI, PI)];
        let check = |name: &str, ad: Matrix6xX<f64>, fd: Matrix6xX<f64>| {
            let scale = 1.0 + fd.abs().max();
            assert!((ad - &fd).abs().max() < 1e-6 * scale, "{name} at {q:?}");
        };
        check("dq", robot.geometric_jacobian(&q).unwrap(), fd_jacobian(&robot, &q, 1e-6));
        check("dh", dh.geometric_jacobian(&q).unwrap(), fd_jacobian(&dh, &q, 1e-6));
        check("dh-taylor", taylor.geometric_jacobian(&q).unwrap(), fd_jacobian(&taylor, &q, 1e-6));
        let quv = robot.convert_configuration(&q, Coordinates::BendingVector).unwrap();
        check("uv", uv.geometric_jacobian(&quv).unwrap(), fd_jacobian(&uv, &quv, 1e-6));
    }
}

#[test]
fn fixed_chunked_and_position_jacobians_agree() {
    let robot = presets::paper_robot();
    let q = [0.3, 1.0, 0.8, -2.0];
    let (pose, fixed) = robot.geometric_jacobian_fixed(&q).unwrap();
    let dynamic = robot.geometric_jacobian(&q).unwrap();
    // the same derivative, by AD through the chain (fixed) and arc by arc with the product
    // rule (dynamic, a plain chain): equal to rounding, relative to the largest entry
    let scale = fixed.abs().max();
    let gap = (fixed - &dynamic).abs().max();
    assert!(gap < 1e-14 * scale, "{gap} of {scale}");
    assert_eq!(pose.to_array(), robot.pose(&q).unwrap().to_array());
    let mut cols = [[0.0; 3]; 4];
    robot.position_jacobian_into(&q, &mut cols).unwrap();
    for (j, c) in cols.iter().enumerate() {
        for i in 0..3 {
            assert!((c[i] - fixed[(i, j)]).abs() < 1e-14 * scale);
        }
    }
}

#[test]
fn dual_quaternion_jacobian_matches_central_differences() {
    let robot = presets::paper_robot();
    let q = [0.6, -0.4, 0.2, 2.5];
    let mut cols = [[0.0; 8]; 4];
    robot.dual_quaternion_jacobian_into(&q, &mut cols).unwrap();
    for (j, col) in cols.iter().enumerate() {
        let (mut qp, mut qm) = (q, q);
        qp[j] += 1e-6;
        qm[j] -= 1e-6;
        let (a, b) = (robot.pose(&qp).unwrap().to_array(), robot.pose(&qm).unwrap().to_array());
        for i in 0..8 {
            let fd = (a[i] - b[i]) / 2e-6;
            assert!((col[i] - fd).abs() < 1e-6 * (1.0 + fd.abs()), "row {i} col {j}");
        }
    }
}

#[test]
fn uv_jacobian_keeps_full_rank_at_straight_while_phi_delta_loses_it() {
    let robot = presets::paper_robot();
    let uv = robot.with_coordinates(Coordinates::BendingVector);
    let j_uv = uv.geometric_jacobian(&[0.0; 4]).unwrap();
    assert!(j_uv.iter().all(|v| v.is_finite()));
    assert_eq!(rank(&j_uv), 4);
    let j_pd = robot.geometric_jacobian(&[0.0; 4]).unwrap();
    assert_eq!(rank(&j_pd), 2);
    for col in [1, 3] {
        assert!(j_pd.column(col).iter().all(|v| *v == 0.0), "delta column {col} vanishes at straight");
    }
    // the straight uv Jacobian is exact: d p / d u1 = (L1/2 + L2) x, d w / d u1 = y
    assert!((j_uv[(0, 0)] - 720.0).abs() < 1e-12 && (j_uv[(4, 0)] - 1.0).abs() < 1e-15);
    assert!((j_uv[(0, 2)] - 240.0).abs() < 1e-12);
}

#[test]
fn jacobian_near_straight_is_continuous_in_uv() {
    let uv = presets::paper_robot().with_coordinates(Coordinates::BendingVector);
    let j0 = uv.geometric_jacobian(&[0.0; 4]).unwrap();
    for eps in [1e-12, 1e-9, 1e-6] {
        let j = uv.geometric_jacobian(&[eps, -eps, eps, eps]).unwrap();
        assert!((j - &j0).abs().max() < 1e3 * eps.max(1e-12), "eps {eps}");
    }
}

#[test]
fn jacobian_output_size_is_checked() {
    let robot = presets::paper_robot();
    let mut cols = [[0.0; 6]; 3];
    assert!(robot.geometric_jacobian_into(&[0.0; 4], &mut cols).is_err());
}

#[test]
fn long_chains_are_differentiated_section_by_section_exactly() {
    // 40 sections (80 coordinates): beyond 32 the Jacobian is composed per section, O(n)
    let tendons = cc_robot::TendonLayout::evenly_spaced(3, 5.0).unwrap();
    let mut b = Chain::builder("long");
    for k in 0..40 {
        b = b.section(cc_robot::Section::new(format!("s{k}"), 20.0, tendons.clone()).unwrap());
    }
    let chain = b.build().unwrap();
    let q: Vec<f64> = (0..80).map(|i| 0.02 + 0.03 * ((i * 5 % 9) as f64)).collect();
    let j = chain.geometric_jacobian(&q).unwrap();
    let mut p = vec![[0.0; 3]; 80];
    chain.position_jacobian_into(&q, &mut p).unwrap();
    let h = 1e-6;
    for c in 0..80 {
        let (mut a, mut m) = (q.clone(), q.clone());
        a[c] += h;
        m[c] -= h;
        let (pa, pm) = (chain.position(&a).unwrap(), chain.position(&m).unwrap());
        for r in 0..3 {
            let fd = (pa[r] - pm[r]) / (2.0 * h);
            assert!((j[(r, c)] - fd).abs() < 1e-5 * (1.0 + fd.abs()), "({r}, {c}): {} vs {fd}", j[(r, c)]);
            assert_eq!(p[c][r], j[(r, c)]);
        }
    }
}

/// `a` and `b` give the same position, geometric and dual-quaternion Jacobians at `q` (to
/// rounding), and `a`'s dual-quaternion Jacobian returns its pose.
fn assert_same_jacobians<A: Kinematics, B: Kinematics>(a: &A, b: &B, q: &[f64], what: &str) {
    let n = q.len();
    let (ga, gb) = (a.geometric_jacobian(q).unwrap(), b.geometric_jacobian(q).unwrap());
    let scale = 1.0 + gb.abs().max();
    assert!((&ga - &gb).abs().max() < 1e-12 * scale, "geometric, {what}, {q:?}\n{ga}\n{gb}");
    let (mut pa, mut pb) = (vec![[0.0; 3]; n], vec![[0.0; 3]; n]);
    let xa = a.position_jacobian_into(q, &mut pa).unwrap();
    let xb = b.position_jacobian_into(q, &mut pb).unwrap();
    assert!(xa.iter().zip(&xb).all(|(u, v)| (u - v).abs() < 1e-12 * scale));
    for (ca, cb) in pa.iter().zip(&pb) {
        assert!(ca.iter().zip(cb).all(|(u, v)| (u - v).abs() < 1e-12 * scale), "position, {what}, {q:?}");
    }
    let (mut da, mut db) = (vec![[0.0; 8]; n], vec![[0.0; 8]; n]);
    let ya = a.dual_quaternion_jacobian_into(q, &mut da).unwrap();
    let yb = b.dual_quaternion_jacobian_into(q, &mut db).unwrap();
    assert_eq!(ya, a.pose(q).unwrap(), "the returned pose is the pose, {what}");
    assert!(ya.to_array().iter().zip(yb.to_array()).all(|(u, v)| (u - v).abs() < 1e-12 * scale));
    for (ca, cb) in da.iter().zip(&db) {
        assert!(ca.iter().zip(cb).all(|(u, v)| (u - v).abs() < 1e-12 * scale), "dq, {what}, {q:?}");
    }
}

/// Plain chains (sections of two coordinates, no offsets) are differentiated arc by arc
/// (twists, or the product rule); with identity offsets between the sections the same
/// robot takes forward AD through the whole chain. Both give the same Jacobians: position,
/// geometric (dynamic and, for two sections, fixed-size) and dual-quaternion, with and
/// without a base and a tool, for one to four sections in both coordinate systems, at
/// random and straight configurations; and so do both seen in bending-vector coordinates
/// (`InBendingVector`, as the IK solvers see them).
#[test]
fn plain_chains_give_the_jacobians_of_ad_through_the_chain() {
    use cc_robot::{Chain, Coordinates, Section, TendonLayout};
    let base = DualQuaternion::from_rotation_translation(
        Quaternion::from_axis_angle([0.0, 1.0, 0.0], 0.7),
        [10.0, -20.0, 30.0],
    );
    let tool =
        DualQuaternion::from_rotation_translation(Quaternion::from_axis_angle([0.0, 0.0, 1.0], 0.4), [0.0, 5.0, 12.0]);
    let layout = TendonLayout::evenly_spaced(3, 8.0).unwrap();
    let build = |n: usize, offsets: bool, framed: bool| {
        let mut b = Chain::builder("check");
        if framed {
            b = b.base(base).tool(tool);
        }
        for k in 0..n {
            if offsets && k > 0 {
                b = b.offset(DualQuaternion::identity());
            }
            let mut s = Section::new(format!("s{k}"), 200.0 + 50.0 * k as f64, layout.clone()).unwrap();
            if k % 2 == 1 {
                s = s.with_coordinates(Coordinates::BendingVector);
            }
            b = b.section(s);
        }
        b.build().unwrap()
    };
    let mut rng = Rng(11);
    for n in 1..=4 {
        for framed in [false, true] {
            let (plain, general) = (build(n, false, framed), build(n, true, framed));
            let mut configurations = vec![vec![0.0; 2 * n]];
            for _ in 0..20 {
                configurations.push((0..2 * n).map(|_| rng.uniform(-1.4, 1.4)).collect());
            }
            let (plain_uv, general_uv) =
                (InBendingVector::new(&plain).unwrap(), InBendingVector::new(&general).unwrap());
            for q in &configurations {
                assert_same_jacobians(&plain, &general, q, &format!("{n} sections"));
                if n == 2 {
                    let q4 = [q[0], q[1], q[2], q[3]];
                    let (fa, fb) =
                        (plain.geometric_jacobian_fixed(&q4).unwrap(), general.geometric_jacobian_fixed(&q4).unwrap());
                    assert_eq!(fa.0, plain.pose(q).unwrap(), "the fixed-size Jacobian's pose is the pose");
                    let scale = 1.0 + fb.1.abs().max();
                    assert!((fa.1 - fb.1).abs().max() < 1e-12 * scale, "fixed size, {q:?}");
                }
                assert_same_jacobians(&plain_uv, &general_uv, q, &format!("{n} sections in (u, v)"));
            }
            // wrong sizes are errors, as on the general path
            assert!(plain.position_jacobian_into(&vec![0.0; 2 * n], &mut vec![[0.0; 3]; 2 * n + 1]).is_err());
            assert!(plain.geometric_jacobian(&vec![f64::NAN; 2 * n]).is_err());
        }
    }
}
