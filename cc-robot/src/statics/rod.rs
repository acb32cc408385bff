//! The backbone as a Cosserat rod with continuously routed tendons (Rucker and Webster,
//! IEEE T-RO 2011): the right-hand side of the rod's ODE, its integration by fixed-step RK4
//! and the jumps where tendons terminate, all generic over [`Scalar`] so that one pass on
//! duals carries the exact shooting Jacobian.
//!
//! The state is `p` (position), `q` (orientation as a unit quaternion, `R` its rotation), `v`
//! and `u` (shear/extension and curvature/torsion strains, body frame). With `K_se` and
//! `K_bt` the rod's stiffness and, for each tendon `i` crossing the cross-section at body
//! position `r_i` with tension `tau_i`, `pb_i = u x r_i + v`,
//! `A_i = tau_i / |pb_i| (I - t_i t_i^T)` (`t_i = pb_i / |pb_i|`), `a_i = A_i (u x pb_i)`:
//!
//! ```text
//! [ K_se + sum A_i        -sum A_i r_i^       ] [v']   [ -u x K_se (v - e3) - sum a_i                    ]
//! [ sum r_i^ A_i     K_bt - sum r_i^ A_i r_i^ ] [u'] = [ -u x K_bt u - v x K_se (v - e3) - sum r_i x a_i ]
//! p' = R v,   q' = q (0, u) / 2
//! ```
//!
//! The matrix is `K + sum W_i^T A_i W_i` with `W_i = [I, -r_i^]`: symmetric positive definite.
//! Distributed loads `f` (force per length, N/mm) and `l` (moment per length, N mm/mm) in the
//! rod's local frame add `-R^T f` and `-R^T l` to the two right-hand sides (gravity is
//! `f = rho A g`).
//!
//! Tendon tensions are scalars of the solve (displacement-driven tendons' tensions are
//! unknowns), and each tendon's path length `integral |pb_i| ds` is integrated with the same
//! RK4 stages where a solve needs it.

use dq_core::{Quaternion, Scalar, Vec3, vec3};

use super::linalg::solve_spd;

/// One section of the rod: its length, integration steps, stiffness and tendons.
#[derive(Debug, Clone)]
pub(crate) struct Segment {
    /// Arc length (mm).
    pub length: f64,
    /// Spacer disks (the last at the end).
    pub disks: usize,
    /// `diag(G A, G A, E A)` (N).
    pub kse: [f64; 3],
    /// `diag(E I, E I, G J)` (N mm^2).
    pub kbt: [f64; 3],
    /// The tendons crossing this segment: indices `first_tendon..` of the rod's tendons.
    pub first_tendon: usize,
    /// The tendons terminating at its end: `first_tendon..end_tendon`.
    pub end_tendon: usize,
}

/// The rod: its segments from the base and every tendon's body position `(x, y)` (mm).
#[derive(Debug, Clone)]
pub(crate) struct Rod {
    pub segments: Vec<Segment>,
    pub tendons: Vec<[f64; 2]>,
}

/// Most fixed-point iterations of the balance across a disk where tendons terminate.
const MAX_DISK_ITERATIONS: usize = 200;
/// Iterations after the values stopped changing, for the tangents.
const SETTLE_ITERATIONS: usize = 3;

/// Constant loads per length over a segment, in the rod's local frame: force (N/mm) and
/// moment (N mm/mm).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Distributed {
    pub force: [f64; 3],
    pub moment: [f64; 3],
}

impl Distributed {
    fn is_zero(&self) -> bool {
        self.force == [0.0; 3] && self.moment == [0.0; 3]
    }
}

/// The tendons' tensions during one integration: `values` (one per tendon) and which of
/// them are unknowns of the solve (`driven`: never skipped at zero, their tangents matter).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Tensions<'a, S> {
    pub values: &'a [S],
    pub driven: &'a [bool],
}

impl<S: Scalar> Tensions<'_, S> {
    /// `true` where tendon `i` contributes nothing: a given tension of exactly 0.
    fn is_idle(&self, i: usize) -> bool {
        self.values[i] == S::zero() && !self.driven.get(i).copied().unwrap_or(false)
    }
}

/// What happens at the end of a piece of the integration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Event {
    /// A spacer disk: its frame is observed.
    Disk,
    /// A station the caller asked for (its index).
    Station(usize),
    /// A point wrench (its index): the internal wrench jumps.
    Point(usize),
    /// The end of a segment that is not the last: its tendons terminate.
    SectionEnd,
}

/// One piece of the integration: `steps` RK4 steps of `h` mm in `segment`, then `event`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Piece {
    pub segment: usize,
    pub steps: usize,
    pub h: f64,
    pub event: Event,
}

/// A point wrench in the rod's terms: force (N) and moment (N mm), in the rod's local frame
/// (`body == false`) or in its body frame at the point (`body == true`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct RodPoint {
    pub force: [f64; 3],
    pub moment: [f64; 3],
    pub body: bool,
}

/// Everything one integration needs besides the base strains.
pub(crate) struct Run<'a, S> {
    pub tensions: Tensions<'a, S>,
    /// Per segment.
    pub distributed: &'a [Distributed],
    pub points: &'a [RodPoint],
    pub schedule: &'a [Piece],
}

/// The rod's state, flat: `p` (0..3), `q` (3..7, `[w, x, y, z]`), `v` (7..10), `u` (10..13).
pub(crate) type State<S> = [S; 13];

fn c<S: Scalar>(x: f64) -> S {
    S::from_f64(x)
}

/// `diag(k) a`.
pub(crate) fn diag<S: Scalar>(k: [f64; 3], a: Vec3<S>) -> Vec3<S> {
    [c::<S>(k[0]) * a[0], c::<S>(k[1]) * a[1], c::<S>(k[2]) * a[2]]
}

/// `r^ m` for `r = (x, y, 0)`: the cross product matrix applied from the left.
fn hat_mul<S: Scalar>(r: Vec3<S>, m: [[S; 3]; 3]) -> [[S; 3]; 3] {
    std::array::from_fn(|i| {
        std::array::from_fn(|j| match i {
            0 => r[1] * m[2][j] - r[2] * m[1][j],
            1 => r[2] * m[0][j] - r[0] * m[2][j],
            _ => r[0] * m[1][j] - r[1] * m[0][j],
        })
    })
}

/// `m r^`.
fn mul_hat<S: Scalar>(m: [[S; 3]; 3], r: Vec3<S>) -> [[S; 3]; 3] {
    // (m r^)_ij = sum_k m_ik r^_kj, with r^ = [[0, -z, y], [z, 0, -x], [-y, x, 0]]
    std::array::from_fn(|i| {
        [m[i][1] * r[2] - m[i][2] * r[1], m[i][2] * r[0] - m[i][0] * r[2], m[i][0] * r[1] - m[i][1] * r[0]]
    })
}

pub(crate) fn position<S: Scalar>(r: [f64; 2]) -> Vec3<S> {
    [c(r[0]), c(r[1]), S::zero()]
}

/// `(v, u)` of a state.
fn strains<S: Scalar>(x: &State<S>) -> (Vec3<S>, Vec3<S>) {
    ([x[7], x[8], x[9]], [x[10], x[11], x[12]])
}

/// The rod's own force `K_se (v - e3)` and moment `K_bt u` (body frame).
fn rod_loads<S: Scalar>(seg: &Segment, v: Vec3<S>, u: Vec3<S>) -> (Vec3<S>, Vec3<S>) {
    (diag(seg.kse, vec3::sub(v, [S::zero(), S::zero(), S::one()])), diag(seg.kbt, u))
}

/// A tendon's unit tangent in the body frame, `pb / |pb|` with `pb = u x r + v`.
pub(crate) fn tendon_tangent<S: Scalar>(r: [f64; 2], v: Vec3<S>, u: Vec3<S>) -> Vec3<S> {
    let pb = vec3::add(vec3::cross(u, position(r)), v);
    vec3::scale(vec3::norm(pb).recip(), pb)
}

/// The tendons' part of the rod's `(v', u')` system at strains `(v, u)`, for the tendons
/// `first..` for which `pulls(i)` holds (an exact zero tension contributes exactly nothing):
/// the matrix `sum W_i^T A_i W_i`, the right-hand sides' `sum a_i` and `sum r_i x a_i`, and
/// whether any tendon pulls. The statics and the dynamics add their own stiffness to it.
#[allow(clippy::type_complexity)]
pub(crate) fn tendon_terms<S: Scalar>(
    positions: &[[f64; 2]],
    first: usize,
    pulls: impl Fn(usize) -> bool,
    tensions: &[S],
    v: Vec3<S>,
    u: Vec3<S>,
) -> ([[S; 6]; 6], Vec3<S>, Vec3<S>, bool) {
    let zero = S::zero();
    let mut m = [[zero; 6]; 6];
    let (mut a_sum, mut b_sum) = ([zero; 3], [zero; 3]);
    let mut coupled = false;
    for (i, r) in positions.iter().enumerate().skip(first) {
        if !pulls(i) {
            continue;
        }
        coupled = true;
        let tau = tensions[i];
        let r = position::<S>(*r);
        let pb = vec3::add(vec3::cross(u, r), v);
        let n = vec3::norm(pb);
        let t = vec3::scale(n.recip(), pb);
        let k = tau / n;
        let a: [[S; 3]; 3] =
            std::array::from_fn(|i| std::array::from_fn(|j| k * (if i == j { S::one() } else { zero } - t[i] * t[j])));
        let ai = {
            let w = vec3::cross(u, pb);
            [vec3::dot(a[0], w), vec3::dot(a[1], w), vec3::dot(a[2], w)]
        };
        a_sum = vec3::add(a_sum, ai);
        b_sum = vec3::add(b_sum, vec3::cross(r, ai));
        let g = mul_hat(a, r); // A r^ (G_i = -A r^)
        let b = hat_mul(r, a); // r^ A
        let h = mul_hat(b, r); // r^ A r^ (H_i = -r^ A r^)
        for i in 0..3 {
            for j in 0..3 {
                m[i][j] += a[i][j];
                m[i][j + 3] -= g[i][j];
                m[i + 3][j] += b[i][j];
                m[i + 3][j + 3] -= h[i][j];
            }
        }
    }
    (m, a_sum, b_sum, coupled)
}

/// Iterates `map` on the strains `(v, u)` from `start` until they change by at most 4 ulps
/// (an exact comparison can cycle in the last bit), then [`SETTLE_ITERATIONS`] more so that
/// the tangents of duals (which converge at the same rate, one step behind) settle too; NaN
/// strains where it does not settle in [`MAX_DISK_ITERATIONS`] (a map that does not
/// contract), so that the solve fails. The balance across a disk or a point load, in the
/// statics and in the dynamics.
pub(crate) fn settle_strains<S: Scalar>(
    start: (Vec3<S>, Vec3<S>),
    mut map: impl FnMut(Vec3<S>, Vec3<S>) -> (Vec3<S>, Vec3<S>),
) -> (Vec3<S>, Vec3<S>) {
    let (mut v1, mut u1) = start;
    let mut settled = None;
    for k in 0..MAX_DISK_ITERATIONS {
        let (v2, u2) = map(v1, u1);
        let close = |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * a.abs().max(b.abs());
        let same = (0..3).all(|i| close(v2[i].re(), v1[i].re()) && close(u2[i].re(), u1[i].re()));
        (v1, u1) = (v2, u2);
        match settled {
            None if same => settled = Some(k),
            Some(at) if k >= at + SETTLE_ITERATIONS => return (v1, u1),
            _ => {}
        }
    }
    match settled {
        // settled near the end of the budget: the values are final
        Some(_) => (v1, u1),
        None => {
            let nan = S::from_f64(f64::NAN);
            ([nan; 3], [nan; 3])
        }
    }
}

impl Rod {
    /// The derivative of the state along the arc in segment `seg`.
    pub(crate) fn derivative<S: Scalar>(
        &self,
        seg: &Segment,
        tensions: Tensions<'_, S>,
        load: &Distributed,
        x: &State<S>,
    ) -> State<S> {
        let q = Quaternion::new(x[3], x[4], x[5], x[6]);
        let v = [x[7], x[8], x[9]];
        let u = [x[10], x[11], x[12]];
        let zero = S::zero();
        let (mut m, a_sum, b_sum, coupled) =
            tendon_terms(&self.tendons, seg.first_tendon, |i| !tensions.is_idle(i), tensions.values, v, u);
        for i in 0..3 {
            m[i][i] += c::<S>(seg.kse[i]);
            m[i + 3][i + 3] += c::<S>(seg.kbt[i]);
        }
        let e3 = [zero, zero, S::one()];
        let nb = diag(seg.kse, vec3::sub(v, e3));
        let mb = diag(seg.kbt, u);
        let mut d = vec3::sub(vec3::scale(-S::one(), vec3::cross(u, nb)), a_sum);
        let mut cc = vec3::sub(vec3::sub(vec3::scale(-S::one(), vec3::cross(u, mb)), vec3::cross(v, nb)), b_sum);
        if !load.is_zero() {
            let back = q.conj();
            d = vec3::sub(d, back.rotate(load.force.map(c::<S>)));
            cc = vec3::sub(cc, back.rotate(load.moment.map(c::<S>)));
        }
        let rhs = [d[0], d[1], d[2], cc[0], cc[1], cc[2]];
        let dvu = if coupled {
            solve_spd(m, rhs)
        } else {
            // no tendon pulls: the matrix is diag(K_se, K_bt)
            std::array::from_fn(|i| rhs[i] / m[i][i])
        };
        let dp = q.rotate(v);
        let half = c::<S>(0.5);
        let dq = q * Quaternion::new(zero, u[0] * half, u[1] * half, u[2] * half);
        [dp[0], dp[1], dp[2], dq.w, dq.x, dq.y, dq.z, dvu[0], dvu[1], dvu[2], dvu[3], dvu[4], dvu[5]]
    }

    /// One RK4 step of length `h`, the quaternion renormalised. Where `lengths` is not
    /// empty, each crossing tendon's path length `integral |pb_i| ds` is advanced by the same
    /// stages (RK4 of the state with the lengths appended).
    fn step<S: Scalar>(
        &self,
        seg: &Segment,
        run: &Run<'_, S>,
        load: &Distributed,
        x: &State<S>,
        h: f64,
        lengths: &mut [S],
    ) -> State<S> {
        let axpy =
            |x: &State<S>, k: f64, d: &State<S>| -> State<S> { std::array::from_fn(|i| x[i] + c::<S>(k) * d[i]) };
        let k1 = self.derivative(seg, run.tensions, load, x);
        let x2 = axpy(x, h / 2.0, &k1);
        let k2 = self.derivative(seg, run.tensions, load, &x2);
        let x3 = axpy(x, h / 2.0, &k2);
        let k3 = self.derivative(seg, run.tensions, load, &x3);
        let x4 = axpy(x, h, &k3);
        let k4 = self.derivative(seg, run.tensions, load, &x4);
        if !lengths.is_empty() {
            let speed = |r: [f64; 2], y: &State<S>| {
                let (v, u) = strains(y);
                vec3::norm(vec3::add(vec3::cross(u, position(r)), v))
            };
            for (i, r) in self.tendons.iter().enumerate().skip(seg.first_tendon) {
                let g = speed(*r, x) + c::<S>(2.0) * (speed(*r, &x2) + speed(*r, &x3)) + speed(*r, &x4);
                lengths[i] += c::<S>(h / 6.0) * g;
            }
        }
        let mut y: State<S> =
            std::array::from_fn(|i| x[i] + c::<S>(h / 6.0) * (k1[i] + c::<S>(2.0) * (k2[i] + k3[i]) + k4[i]));
        let n = (y[3] * y[3] + y[4] * y[4] + y[5] * y[5] + y[6] * y[6]).sqrt().recip();
        for q in &mut y[3..7] {
            *q *= n;
        }
        y
    }

    /// The body-frame rod force `K_se (v - e3)` and moment `K_bt u` at the tip, after the
    /// last tendons terminate (each pulls its disk back along its tangent).
    pub(crate) fn at_tip<S: Scalar>(&self, seg: &Segment, tensions: &[S], x: &State<S>) -> (Vec3<S>, Vec3<S>) {
        let (v, u) = strains(x);
        let (n, m) = rod_loads(seg, v, u);
        let (f, t) = self.pulls(seg.first_tendon..seg.end_tendon, tensions, v, u);
        (vec3::add(n, f), vec3::add(m, t))
    }

    /// The strains just after the end of `seg`, where its tendons terminate, in `next`: the
    /// total wrench through the cross-section (rod plus every crossing tendon's pull) is
    /// continuous, less the terminating tendons' pulls.
    pub(crate) fn across_section_end<S: Scalar>(
        &self,
        seg: &Segment,
        next: &Segment,
        tensions: &[S],
        x: &mut State<S>,
    ) {
        let (n, m) = self.total_wrench(seg, tensions, x);
        self.rebalance(next, tensions, n, m, x);
    }

    /// The total body-frame wrench through the cross-section at state `x` in `seg`: the
    /// rod's force and moment plus the pulls of every tendon crossing it.
    fn total_wrench<S: Scalar>(&self, seg: &Segment, tensions: &[S], x: &State<S>) -> (Vec3<S>, Vec3<S>) {
        let (v, u) = strains(x);
        let (n, m) = rod_loads(seg, v, u);
        let (f, t) = self.pulls(seg.first_tendon..self.tendons.len(), tensions, v, u);
        (vec3::add(n, f), vec3::add(m, t))
    }

    /// The strains just after a point wrench `(force, moment)` (body frame) in `seg`: the
    /// total wrench through the cross-section drops by the load.
    pub(crate) fn across_point_load<S: Scalar>(
        &self,
        seg: &Segment,
        tensions: &[S],
        force: Vec3<S>,
        moment: Vec3<S>,
        x: &mut State<S>,
    ) {
        let (n, m) = self.total_wrench(seg, tensions, x);
        self.rebalance(seg, tensions, vec3::sub(n, force), vec3::sub(m, moment), x);
    }

    /// The strains in `next` whose rod force and moment plus the pulls of the tendons
    /// crossing `next` make the body-frame totals `(total_n, total_m)`. The tangents of the
    /// tendons depend on the new strains, so the balance is solved by fixed-point iteration.
    /// The map contracts by about `sum tau (1 / (G A) + r^2 / (G J))` (0.08 for the peer robot
    /// at 6 N): iterated until the values change by at most 4 ulps, then [`SETTLE_ITERATIONS`] more so
    /// that the tangents (which converge at the same rate, one step behind) settle too. A map
    /// that does not contract (tensions far beyond any real backbone) gives NaN strains, so
    /// the solve fails.
    fn rebalance<S: Scalar>(
        &self,
        next: &Segment,
        tensions: &[S],
        total_n: Vec3<S>,
        total_m: Vec3<S>,
        x: &mut State<S>,
    ) {
        let continuing = next.first_tendon..self.tendons.len();
        let (v1, u1) = settle_strains(strains(x), |v1, u1| {
            let (f1, t1) = self.pulls(continuing.clone(), tensions, v1, u1);
            let (n1, m1) = (vec3::sub(total_n, f1), vec3::sub(total_m, t1));
            let mut v2: Vec3<S> = std::array::from_fn(|i| n1[i] / c::<S>(next.kse[i]));
            v2[2] += S::one();
            let u2: Vec3<S> = std::array::from_fn(|i| m1[i] / c::<S>(next.kbt[i]));
            (v2, u2)
        });
        x[7..10].copy_from_slice(&v1);
        x[10..13].copy_from_slice(&u1);
    }

    /// The pulls `sum tau t_i` and their moments `sum r_i x tau t_i` (body frame) of the
    /// tendons `range`.
    fn pulls<S: Scalar>(
        &self,
        range: std::ops::Range<usize>,
        tensions: &[S],
        v: Vec3<S>,
        u: Vec3<S>,
    ) -> (Vec3<S>, Vec3<S>) {
        let (mut f, mut t) = ([S::zero(); 3], [S::zero(); 3]);
        for (r, &tau) in self.tendons[range.clone()].iter().zip(&tensions[range]) {
            let pull = vec3::scale(tau, tendon_tangent(*r, v, u));
            f = vec3::add(f, pull);
            t = vec3::add(t, vec3::cross(position(*r), pull));
        }
        (f, t)
    }

    /// Integrates from the base state `(v0, u0)` (at `p = 0`, `q = 1`) along `run.schedule`,
    /// calling `observe` at the base (with `None`) and after every disk or station piece
    /// (with its event), and returns the body-frame rod force and moment at the tip after the
    /// last tendons terminate, and the tip state. Tendon path lengths are accumulated into
    /// `lengths` unless it is empty.
    pub(crate) fn integrate<S: Scalar>(
        &self,
        run: &Run<'_, S>,
        v0: Vec3<S>,
        u0: Vec3<S>,
        lengths: &mut [S],
        mut observe: impl FnMut(Option<Event>, &State<S>),
    ) -> (Vec3<S>, Vec3<S>, State<S>) {
        let (zero, one) = (S::zero(), S::one());
        let mut x: State<S> = [zero, zero, zero, one, zero, zero, zero, v0[0], v0[1], v0[2], u0[0], u0[1], u0[2]];
        observe(None, &x);
        for piece in run.schedule {
            let seg = &self.segments[piece.segment];
            let load = &run.distributed[piece.segment];
            for _ in 0..piece.steps {
                x = self.step(seg, run, load, &x, piece.h, lengths);
            }
            match piece.event {
                Event::Disk | Event::Station(_) => observe(Some(piece.event), &x),
                Event::SectionEnd => {
                    let next = &self.segments[piece.segment + 1];
                    self.across_section_end(seg, next, run.tensions.values, &mut x);
                }
                Event::Point(i) => {
                    let p = &run.points[i];
                    let (mut f, mut m) = (p.force.map(c::<S>), p.moment.map(c::<S>));
                    if !p.body {
                        let back = Quaternion::new(x[3], x[4], x[5], x[6]).conj();
                        (f, m) = (back.rotate(f), back.rotate(m));
                    }
                    self.across_point_load(seg, run.tensions.values, f, m, &mut x);
                }
            }
        }
        let last = self.segments.len() - 1;
        let (n, m) = self.at_tip(&self.segments[last], run.tensions.values, &x);
        (n, m, x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `R (K_se (v - e3) + sum tau t)`: the rod's force plus the tendons' pulls, global frame.
    fn total_force(rod: &Rod, seg: &Segment, tensions: &[f64], x: &State<f64>) -> Vec3<f64> {
        let v = [x[7], x[8], x[9]];
        let u = [x[10], x[11], x[12]];
        let mut n = diag(seg.kse, vec3::sub(v, [0.0, 0.0, 1.0]));
        for (r, &tau) in rod.tendons[seg.first_tendon..].iter().zip(&tensions[seg.first_tendon..]) {
            n = vec3::add(n, vec3::scale(tau, tendon_tangent(*r, v, u)));
        }
        Quaternion::new(x[3], x[4], x[5], x[6]).rotate(n)
    }

    #[test]
    fn the_ode_conserves_the_total_force_with_torsion_and_shear() {
        let seg = Segment {
            length: 200.0,
            disks: 10,
            kse: [3e4, 3e4, 8e4],
            kbt: [1e4, 1e4, 8e3],
            first_tendon: 0,
            end_tendon: 3,
        };
        let rod = Rod { segments: vec![seg.clone()], tendons: vec![[0.0, 10.0], [8.66, -5.0], [-8.66, -5.0]] };
        let tensions = [0.5, 1.0, 0.2];
        let x0: State<f64> = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1e-4, -2e-4, 0.9999, 1e-3, -5e-4, 2e-4];
        let before = total_force(&rod, &seg, &tensions, &x0);
        let mut x = x0;
        let run = Run {
            tensions: Tensions { values: &tensions, driven: &[] },
            distributed: &[Distributed::default()],
            points: &[],
            schedule: &[],
        };
        for _ in 0..400 {
            x = rod.step(&seg, &run, &Distributed::default(), &x, 0.5, &mut []);
        }
        let after = total_force(&rod, &seg, &tensions, &x);
        assert!(vec3::distance(before, after) < 1e-9, "{before:?} -> {after:?}");
    }
}
