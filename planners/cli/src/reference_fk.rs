//! The hand-written closed form of the paper robot's forward kinematics: the reference of
//! the `fk/closed-form` and `jacobian/num-dual` benches (here and in the criterion benches),
//! not a code path for users. Written over num-dual's `DualNum`, so the same code runs on
//! `f64` and on num-dual's duals.

use num_dual::DualNum;

/// The tip of the paper robot (two 480 mm sections in `(phi, delta)`): rotation `[w, x, y,
/// z]` and position (mm). Per section, with `h = phi / 2`, `k = sin(h) / h`:
/// `r = (cos h, -sin(delta) sin h, cos(delta) sin h, 0)`, `p = L (sin(h) k cos(delta),
/// sin(h) k sin(delta), cos(h) k)`; the tip is `r1 r2` and `p1 + r1 p2 r1*`.
///
/// ```
/// use cc_robot::{Kinematics, presets};
/// let q = [0.50077283, 0.84570048, 1.037373, 0.63563323];
/// let (r, p) = ccrobot::reference_fk::paper_closed_form(&q);
/// let x = presets::paper_robot().pose(&q).unwrap();
/// assert!((p[0] - x.translation()[0]).abs() < 1e-9 && (r[0] - x.real.w).abs() < 1e-12);
/// ```
#[must_use]
pub fn paper_closed_form<T: DualNum<Primitive = f64> + Copy>(q: &[T; 4]) -> ([T; 4], [T; 3]) {
    let length = cc_robot::presets::PAPER_SECTION_LENGTH;
    let section = |phi: T, delta: T| {
        let h = phi * 0.5;
        let (sh, ch) = h.sin_cos();
        let (sd, cd) = delta.sin_cos();
        // sin(h) / h, its series where the quotient loses digits (and at 0)
        let k = if h.re().abs() < 1e-4 { T::one() - h * h * (1.0 / 6.0) } else { sh / h };
        let radial = sh * k * length;
        ([ch, -sd * sh, cd * sh, T::zero()], [radial * cd, radial * sd, ch * k * length])
    };
    let (r1, p1) = section(q[0], q[1]);
    let (r2, p2) = section(q[2], q[3]);
    let r = [
        r1[0] * r2[0] - r1[1] * r2[1] - r1[2] * r2[2] - r1[3] * r2[3],
        r1[0] * r2[1] + r1[1] * r2[0] + r1[2] * r2[3] - r1[3] * r2[2],
        r1[0] * r2[2] - r1[1] * r2[3] + r1[2] * r2[0] + r1[3] * r2[1],
        r1[0] * r2[3] + r1[1] * r2[2] - r1[2] * r2[1] + r1[3] * r2[0],
    ];
    // p2 rotated by r1: v + 2 w (u x v) + 2 u x (u x v)
    let cross =
        |a: [T; 3], b: [T; 3]| [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    let u = [r1[1], r1[2], r1[3]];
    let t = cross(u, p2);
    let tt = cross(u, t);
    let p = std::array::from_fn(|i| p1[i] + p2[i] + (r1[0] * t[i] + tt[i]) * 2.0);
    (r, p)
}

/// num-dual's 3 x 4 position Jacobian of [`paper_closed_form`] (the `jacobian/num-dual`
/// reference), with the position.
///
/// ```
/// let (p, j) = ccrobot::reference_fk::num_dual_position_jacobian(&[0.0; 4]);
/// assert_eq!(p[2], 960.0);
/// assert_eq!(j[(0, 0)], 720.0); // d x / d phi_1 at straight
/// ```
#[must_use]
pub fn num_dual_position_jacobian(q: &[f64; 4]) -> (nalgebra::SVector<f64, 3>, nalgebra::SMatrix<f64, 3, 4>) {
    num_dual::jacobian(
        |x: nalgebra::SVector<num_dual::DualSVec64<4>, 4>| {
            let (_, p) = paper_closed_form(&[x[0], x[1], x[2], x[3]]);
            nalgebra::SVector::from(p)
        },
        &nalgebra::SVector::from(*q),
    )
}

/// The paper robot's tip as its eight dual-quaternion numbers, written out by hand: the
/// tightest closed form (the `fk/closed-form` reference). With `h = phi / 2`, an arc is
/// `(cos h, -sin(delta) sin h, cos(delta) sin h, 0)` plus `eps (0, 0, 0, L sinc(h) / 2)`
/// (its dual part `p r / 2` has only a z component), and the product of two such arcs
/// needs 14 multiplications: 8 for the rotation, 6 for the dual part.
///
/// ```
/// use cc_robot::{Kinematics, presets};
/// let q = [0.50077283, 0.84570048, 1.037373, 0.63563323];
/// let x = ccrobot::reference_fk::paper_tip_dual_quaternion(&q);
/// let expected = presets::paper_robot().pose(&q).unwrap().to_array();
/// assert!(x.iter().zip(expected).all(|(a, b)| (a - b).abs() < 1e-12));
/// assert_eq!(ccrobot::reference_fk::paper_tip_dual_quaternion(&[0.0; 4])[7], 480.0);
/// ```
#[must_use]
#[inline(never)]
pub fn paper_tip_dual_quaternion(q: &[f64; 4]) -> [f64; 8] {
    let half_length = 0.5 * cc_robot::presets::PAPER_SECTION_LENGTH;
    let arc = |phi: f64, delta: f64| {
        let h = 0.5 * phi;
        let (sh, ch) = h.sin_cos();
        let (sd, cd) = delta.sin_cos();
        // sin(h) / h, by its series where the quotient loses digits (and at 0)
        let h2 = h * h;
        let sinc = if h2 < 1e-8 { 1.0 - h2 * (1.0 / 6.0) } else { sh / h };
        [ch, -sd * sh, cd * sh, half_length * sinc]
    };
    let [a0, a1, a2, a7] = arc(q[0], q[1]);
    let [b0, b1, b2, b7] = arc(q[2], q[3]);
    [
        a0 * b0 - a1 * b1 - a2 * b2,
        a0 * b1 + a1 * b0,
        a0 * b2 + a2 * b0,
        a1 * b2 - a2 * b1,
        0.0,
        a2 * b7 - a7 * b2,
        a7 * b1 - a1 * b7,
        a0 * b7 + a7 * b0,
    ]
}

/// The KUKA LWR4's tip as the product of its seven standard DH matrices, each written out
/// (`Rz(q) Tz(d) Tx(0) Rx(alpha)`, `alpha` a quarter turn or 0): the hand-written
/// homogeneous-matrix loop that `fk/lwr4` is compared with.
///
/// ```
/// use cc_robot::{Kinematics, presets};
/// let q = [0.3, -0.7, 1.1, -1.9, 0.4, 2.2, -0.5];
/// let m = ccrobot::reference_fk::lwr4_matrices(&q);
/// let x = presets::kuka_lwr4().pose(&q).unwrap().to_matrix4();
/// assert!((0..4).all(|i| (0..4).all(|j| (m[i][j] - x[(i, j)]).abs() < 1e-9)));
/// ```
#[must_use]
pub fn lwr4_matrices(q: &[f64; 7]) -> [[f64; 4]; 4] {
    const D: [f64; 7] = [310.0, 0.0, 400.0, 0.0, 390.0, 0.0, 0.0];
    // sin(alpha) of each row (cos(alpha) is 0 but for the last row, where it is 1)
    const SA: [f64; 7] = [1.0, -1.0, -1.0, 1.0, 1.0, -1.0, 0.0];
    let mut m = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
    for i in 0..7 {
        let (st, ct) = q[i].sin_cos();
        let (sa, ca) = (SA[i], if i == 6 { 1.0 } else { 0.0 });
        let a = [[ct, -st * ca, st * sa, 0.0], [st, ct * ca, -ct * sa, 0.0], [0.0, sa, ca, D[i]]];
        let mut next = m;
        for (r, row) in next.iter_mut().enumerate().take(3) {
            for (c, value) in row.iter_mut().enumerate() {
                let t = if c == 3 { m[r][3] } else { 0.0 };
                *value = m[r][0] * a[0][c] + m[r][1] * a[1][c] + m[r][2] * a[2][c] + t;
            }
        }
        m = next;
    }
    m
}
