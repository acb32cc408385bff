//! The Cosserat rod with tendons, semi-discretised in time (Till, Aloi and Rucker, IJRR
//! 2019): at a node, given the state and the BDF-alpha history of its time-differentiated
//! variables, the derivative of the state along the arc. Generic over [`Scalar`], so that
//! one pass on duals carries the exact shooting Jacobian.
//!
//! Units: mm, N, s; masses in tonnes (t = N s^2/mm, so that `N = t mm/s^2`): `rho A` in t/mm,
//! `rho J` in t mm.
//!
//! The state is `p`, the orientation `h` (unit quaternion, `R` its rotation), the strains
//! `v`, `u`, and the cross-section's velocity `q` and angular velocity `w` (body frame).
//! With `x_t = c0 x + x_h` for each of `v, u, q, w, v_s, u_s`:
//!
//! ```text
//! n = K_se (v - e3) + B_se v_t,   m = K_bt u + B_bt u_t
//! [K_se + c0 B_se + sum A_i        G            ] [v_s]   [ rho A (w x q + q_t) + C q|q| - R^T f - u x n - B_se v_sh - a ]
//! [        G^T          K_bt + c0 B_bt + H      ] [u_s] = [ w x rho J w + rho J w_t - R^T l - v x n - u x m - B_bt u_sh - b ]
//! p_s = R v,   h_s = h (0, u) / 2,   q_s = v_t - u x q + w x v,   w_s = u_t - u x w
//! ```
//!
//! (`A_i, G, H, a, b` are the tendon terms of the statics, [`crate::statics`]; `f`, `l` the
//! distributed force and moment per length, gravity `f = rho A g`). With `c0 = 0`, a zero
//! history and `q = w = 0` this is the statics.

use dq_core::{Quaternion, Scalar, Vec3, vec3};

use crate::statics::linalg::solve_spd;
use crate::statics::rod::{diag, position, tendon_tangent, tendon_terms};

/// The state at a node: `p` (0..3), `h` (3..7, `[w, x, y, z]`), `v` (7..10), `u` (10..13),
/// `q` (13..16), `w` (16..19).
pub(crate) type State<S> = [S; 19];
/// The time-differentiated variables at a node: `v, u, q, w, v_s, u_s`.
pub(crate) type Rates<S> = [S; 18];

/// A segment's constants in the units of this module.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Material {
    /// `diag(G A, G A, E A)` (N).
    pub kse: [f64; 3],
    /// `diag(E I, E I, G J)` (N mm^2).
    pub kbt: [f64; 3],
    /// `B_se` (N s).
    pub bse: [f64; 3],
    /// `B_bt` (N mm^2 s).
    pub bbt: [f64; 3],
    /// Air drag `C` (t/mm^2: force per length N/mm over (mm/s)^2).
    pub drag: [f64; 3],
    /// Mass per length `rho A` (t/mm).
    pub rho_a: f64,
    /// `rho J = rho diag(I, I, 2 I)` (t mm).
    pub rho_j: [f64; 3],
    /// Distributed force per length in the rod's local frame (N/mm): gravity.
    pub force: [f64; 3],
}

/// The tendons during one integration: body positions, tensions, and which contribute
/// (`false`: a given tension of exactly 0, which changes nothing).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Tendons<'a, S> {
    pub positions: &'a [[f64; 2]],
    pub tensions: &'a [S],
    pub active: &'a [bool],
}

fn c<S: Scalar>(x: f64) -> S {
    S::from_f64(x)
}

fn vec<S: Scalar>(x: &[S], at: usize) -> Vec3<S> {
    [x[at], x[at + 1], x[at + 2]]
}

fn hist(h: &[f64; 18], at: usize) -> [f64; 3] {
    [h[at], h[at + 1], h[at + 2]]
}

/// `c0 x + x_h`, the time derivative.
fn rate<S: Scalar>(c0: f64, x: Vec3<S>, xh: [f64; 3]) -> Vec3<S> {
    std::array::from_fn(|i| x[i] * c0 + xh[i])
}

/// The rod's internal force `K_se (v - e3) + B_se v_t` and moment `K_bt u + B_bt u_t`
/// (body frame) at a node of history `h`.
pub(crate) fn rod_wrench<S: Scalar>(m: &Material, c0: f64, y: &State<S>, h: &[f64; 18]) -> (Vec3<S>, Vec3<S>) {
    let (v, u) = (vec(y, 7), vec(y, 10));
    let e3 = [S::zero(), S::zero(), S::one()];
    let n = vec3::add(diag(m.kse, vec3::sub(v, e3)), diag(m.bse, rate(c0, v, hist(h, 0))));
    let mo = vec3::add(diag(m.kbt, u), diag(m.bbt, rate(c0, u, hist(h, 3))));
    (n, mo)
}

/// The strains whose rod wrench at a node of history `h` is `(n, mo)`: the inverse of
/// [`rod_wrench`], diagonal.
pub(crate) fn strains_for<S: Scalar>(
    m: &Material,
    c0: f64,
    n: Vec3<S>,
    mo: Vec3<S>,
    h: &[f64; 18],
) -> (Vec3<S>, Vec3<S>) {
    let v = std::array::from_fn(|i| {
        let e3 = if i == 2 { m.kse[i] } else { 0.0 };
        (n[i] + (e3 - m.bse[i] * h[i])) / c::<S>(m.kse[i] + c0 * m.bse[i])
    });
    let u = std::array::from_fn(|i| (mo[i] - m.bbt[i] * h[3 + i]) / c::<S>(m.kbt[i] + c0 * m.bbt[i]));
    (v, u)
}

/// The pulls `sum tau t_i` and their moments `sum r_i x tau t_i` (body frame) of the
/// tendons `range` at strains `(v, u)`.
pub(crate) fn pulls<S: Scalar>(
    tendons: &Tendons<'_, S>,
    range: std::ops::Range<usize>,
    v: Vec3<S>,
    u: Vec3<S>,
) -> (Vec3<S>, Vec3<S>) {
    let (mut f, mut t) = ([S::zero(); 3], [S::zero(); 3]);
    for i in range {
        if !tendons.active[i] {
            continue;
        }
        let r = tendons.positions[i];
        let pull = vec3::scale(tendons.tensions[i], tendon_tangent(r, v, u));
        f = vec3::add(f, pull);
        t = vec3::add(t, vec3::cross(position(r), pull));
    }
    (f, t)
}

/// The derivative of the state along the arc at a node of history `h`, and the node's
/// time-differentiated variables; the tendons `first..` cross it.
pub(crate) fn evaluate<S: Scalar>(
    m: &Material,
    c0: f64,
    tendons: &Tendons<'_, S>,
    first: usize,
    y: &State<S>,
    h: &[f64; 18],
) -> (State<S>, Rates<S>) {
    let zero = S::zero();
    let orientation = Quaternion::new(y[3], y[4], y[5], y[6]);
    let (v, u, q, w) = (vec(y, 7), vec(y, 10), vec(y, 13), vec(y, 16));
    let (mut mat, a_sum, b_sum, coupled) =
        tendon_terms(tendons.positions, first, |i| tendons.active[i], tendons.tensions, v, u);
    for i in 0..3 {
        mat[i][i] += c::<S>(m.kse[i] + c0 * m.bse[i]);
        mat[i + 3][i + 3] += c::<S>(m.kbt[i] + c0 * m.bbt[i]);
    }
    let (vt, ut) = (rate(c0, v, hist(h, 0)), rate(c0, u, hist(h, 3)));
    let (qt, wt) = (rate(c0, q, hist(h, 6)), rate(c0, w, hist(h, 9)));
    let (n, mo) = rod_wrench(m, c0, y, h);
    let back = orientation.conj();
    let inertia = vec3::scale(c::<S>(m.rho_a), vec3::add(vec3::cross(w, q), qt));
    let drag: Vec3<S> = std::array::from_fn(|i| q[i] * q[i].abs() * m.drag[i]);
    let weight = back.rotate(m.force.map(c::<S>));
    let vsh = hist(h, 12);
    let d: Vec3<S> = std::array::from_fn(|i| {
        inertia[i] + drag[i] - weight[i] - vec3::cross(u, n)[i] - c::<S>(m.bse[i] * vsh[i]) - a_sum[i]
    });
    let jw = diag(m.rho_j, w);
    let jwt = diag(m.rho_j, wt);
    let ush = hist(h, 15);
    let spin = vec3::cross(w, jw);
    let vxn = vec3::cross(v, n);
    let uxm = vec3::cross(u, mo);
    let e: Vec3<S> = std::array::from_fn(|i| spin[i] + jwt[i] - vxn[i] - uxm[i] - c::<S>(m.bbt[i] * ush[i]) - b_sum[i]);
    let rhs = [d[0], d[1], d[2], e[0], e[1], e[2]];
    let vu = if coupled { solve_spd(mat, rhs) } else { std::array::from_fn(|i| rhs[i] / mat[i][i]) };
    let dp = orientation.rotate(v);
    let half = c::<S>(0.5);
    let dh = orientation * Quaternion::new(zero, u[0] * half, u[1] * half, u[2] * half);
    let dq = vec3::add(vec3::sub(vt, vec3::cross(u, q)), vec3::cross(w, v));
    let dw = vec3::sub(ut, vec3::cross(u, w));
    let dy = [
        dp[0], dp[1], dp[2], dh.w, dh.x, dh.y, dh.z, vu[0], vu[1], vu[2], vu[3], vu[4], vu[5], dq[0], dq[1], dq[2],
        dw[0], dw[1], dw[2],
    ];
    let z = [
        v[0], v[1], v[2], u[0], u[1], u[2], q[0], q[1], q[2], w[0], w[1], w[2], vu[0], vu[1], vu[2], vu[3], vu[4],
        vu[5],
    ];
    (dy, z)
}
