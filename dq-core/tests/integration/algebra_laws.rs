//! Property tests of the quaternion and dual-quaternion algebra.

use crate::common;

use approx::relative_eq;
use common::*;
use dq_core::{DualQuaternion, Line, Quaternion};
use nalgebra::{Matrix4, Vector4};
use proptest::prelude::*;

proptest! {
    #[test]
    fn quaternion_product_is_associative(a in quaternion(), b in quaternion(), c in quaternion()) {
        prop_assert!(relative_eq!(((a * b) * c), (a * (b * c)), epsilon = 1e-12, max_relative = 1e-12));
    }

    #[test]
    fn dual_quaternion_product_is_associative(a in dual_quaternion(), b in dual_quaternion(), c in dual_quaternion()) {
        prop_assert!(relative_eq!(((a * b) * c), (a * (b * c)), epsilon = 1e-12, max_relative = 1e-12));
    }

    #[test]
    fn conjugate_of_product_reverses(a in dual_quaternion(), b in dual_quaternion()) {
        prop_assert!(relative_eq!((a * b).conj(), (b.conj() * a.conj()), epsilon = 1e-12, max_relative = 1e-12));
        prop_assert!(relative_eq!((a * b).real.conj(), (b.real.conj() * a.real.conj()), epsilon = 1e-12, max_relative = 1e-12));
    }

    #[test]
    fn unit_norm_is_preserved_by_products(a in rigid_motion(), b in rigid_motion()) {
        prop_assert!((a * b).unit_deviation() < 1e-9);
    }

    #[test]
    fn quaternion_norm_is_multiplicative(a in quaternion(), b in quaternion()) {
        let lhs = (a * b).norm();
        prop_assert!((lhs - a.norm() * b.norm()).abs() < 1e-12 * (1.0 + lhs));
    }

    #[test]
    fn inverse_gives_identity(a in dual_quaternion()) {
        prop_assume!(a.real.norm() > 0.1);
        let e = a * a.try_inverse().unwrap();
        prop_assert!(relative_eq!(e, DualQuaternion::identity(), epsilon = 1e-10, max_relative = 1e-10));
    }

    #[test]
    fn normalize_gives_unit_and_same_motion(a in rigid_motion(), k in 0.1..10.0_f64) {
        let n = a.scale(k).try_normalize().unwrap();
        prop_assert!(n.is_unit(1e-12));
        prop_assert!(same_motion(&n, &a, 1e-12));
    }

    #[test]
    fn exp_of_log_is_identity_map(x in rigid_motion()) {
        let back = x.ln().unwrap().exp();
        prop_assert!(same_motion(&back, &x, 1e-10), "{x:?} -> {back:?}");
    }

    #[test]
    fn quaternion_exp_of_log(q in quaternion()) {
        prop_assume!(q.norm() > 0.1);
        let back = q.ln().unwrap().exp();
        prop_assert!(relative_eq!(back, q, epsilon = 1e-12, max_relative = 1e-12));
    }

    #[test]
    fn sclerp_hits_its_endpoints(a in rigid_motion(), b in rigid_motion()) {
        prop_assert!(same_motion(&a.sclerp(&b, 0.0).unwrap(), &a, 1e-12));
        prop_assert!(same_motion(&a.sclerp(&b, 1.0).unwrap(), &b, 1e-9));
    }

    #[test]
    fn sclerp_has_constant_screw_speed(a in rigid_motion(), b in rigid_motion(), t in 0.0..0.8_f64) {
        // the increment over equal steps in t is the same motion everywhere on the path
        let h = 0.2;
        let step = |s: f64| {
            let (p, q) = (a.sclerp(&b, s).unwrap(), a.sclerp(&b, s + h).unwrap());
            p.conj() * q
        };
        prop_assert!(same_motion(&step(0.0), &step(t), 1e-9));
    }

    #[test]
    fn points_agree_with_homogeneous_matrices(x in rigid_motion(), p in translation()) {
        let m: Matrix4<f64> = x.to_matrix4();
        let h = m * Vector4::new(p[0], p[1], p[2], 1.0);
        let a = x.transform_point(p);
        let b = x.transform_point_algebraic(p);
        prop_assert!(close(&a, &[h.x, h.y, h.z], 1e-12));
        prop_assert!(close(&b, &[h.x, h.y, h.z], 1e-12));
    }

    #[test]
    fn lines_agree_with_homogeneous_matrices(x in rigid_motion(), p in translation(), d in translation()) {
        prop_assume!(d.iter().map(|v| v * v).sum::<f64>() > 1.0);
        let line = Line::through(p, d).unwrap();
        let m = x.to_matrix4();
        let p2 = m * Vector4::new(p[0], p[1], p[2], 1.0);
        let d2 = m * Vector4::new(d[0], d[1], d[2], 0.0);
        let expected = Line::through([p2.x, p2.y, p2.z], [d2.x, d2.y, d2.z]).unwrap();
        for moved in [line.transform(&x), line.transform_algebraic(&x)] {
            prop_assert!(close(&moved.direction, &expected.direction, 1e-12));
            prop_assert!(close(&moved.moment, &expected.moment, 1e-9));
        }
        // the paper's q* A q is the inverse motion
        let back = Line::from_dual_quaternion(x.sandwich_conj_first(expected.to_dual_quaternion()));
        prop_assert!(close(&back.moment, &line.moment, 1e-9));
    }

    #[test]
    fn products_agree_with_matrix_products(a in rigid_motion(), b in rigid_motion()) {
        let lhs = (a * b).to_matrix4();
        let rhs = a.to_matrix4() * b.to_matrix4();
        prop_assert!((lhs - rhs).abs().max() < 1e-9);
    }

    #[test]
    fn hamilton_matrices_represent_products(a in dual_quaternion(), b in dual_quaternion()) {
        let ab = (a * b).to_vector8();
        prop_assert!((a.left_matrix() * b.to_vector8() - ab).abs().max() < 1e-12);
        prop_assert!((b.right_matrix() * a.to_vector8() - ab).abs().max() < 1e-12);
    }

    #[test]
    fn nalgebra_round_trips(x in rigid_motion()) {
        let back = DualQuaternion::from_nalgebra(&x.to_nalgebra());
        prop_assert!(same_motion(&back, &x, 1e-12));
        let iso = DualQuaternion::from_isometry(&x.to_isometry());
        prop_assert!(same_motion(&iso, &x, 1e-12));
        let m = DualQuaternion::from_matrix4(&x.to_matrix4()).unwrap();
        prop_assert!(same_motion(&m, &x, 1e-9));
    }

    #[test]
    fn nalgebra_products_agree(a in rigid_motion(), b in rigid_motion()) {
        let ours = DualQuaternion::from_nalgebra(&(a.to_nalgebra() * b.to_nalgebra()));
        prop_assert!(same_motion(&ours, &(a * b), 1e-10));
    }

    #[test]
    fn rotation_vector_round_trips(r in unit_quaternion()) {
        let back = Quaternion::from_rotation_vector(r.rotation_vector());
        let same = relative_eq!(back, r, epsilon = 1e-12, max_relative = 1e-12) || relative_eq!((-back), r, epsilon = 1e-12, max_relative = 1e-12);
        prop_assert!(same);
    }
}
