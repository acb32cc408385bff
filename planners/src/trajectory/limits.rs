//! The rate law near limits: a limit that the rate would push across becomes an equation of
//! the rate, so the motion slides along it (instead of a step that jumps back inside).
//!
//! Each limit is a scalar `c(q) <= 0` with its gradient in the scaled coordinates: a box bound
//! of an arc length or a twist, the upper bound of a bend `phi`, a bending disc
//! `|(u, v)| <= phi_max`, the half-planes of a bending-plane wedge, and a tendon's travel
//! `|l| <= max` (affine in the bending vector and the arc lengths). A limit within reach
//! whose rate is positive is held by `grad c . qd = -K c`: it lands on the limit and stays.

use cc_robot::{ConfigurationSpace, CoordinateRole, Coordinates};
use nalgebra::{DMatrix, DVector};

/// One limit at a configuration: `value = c(q)` (<= 0 inside) and its gradient with respect
/// to the scaled coordinates, as (index, coefficient) pairs.
pub(super) struct Limit {
    value: f64,
    gradient: Vec<(usize, f64)>,
    which: Which,
}

/// Which limit (described only for messages: the rate law runs without formatting).
#[derive(Clone, Copy)]
enum Which {
    Upper(usize),
    Lower(usize),
    Bend(usize),
    Plane(usize),
    Travel(usize),
}

impl Limit {
    /// The limit in words (`space` is the space it was found in).
    pub(super) fn describe(&self, space: &ConfigurationSpace) -> String {
        match self.which {
            Which::Upper(j) => format!("the upper limit {} of {}", space.limits()[j][1], space.labels()[j]),
            Which::Lower(j) => format!("the lower limit {} of {}", space.limits()[j][0], space.labels()[j]),
            Which::Bend(k) => {
                format!("the largest bend {} rad of section {}", space.sections()[k].1.max_bending, k + 1)
            }
            Which::Plane(k) => {
                let [lo, hi] = space.sections()[k].1.delta;
                format!("the bending-plane range [{lo}, {hi}] rad of section {}", k + 1)
            }
            Which::Travel(r) => {
                let row = &space.tendon_rows()[r];
                let max = row.max_travel.unwrap_or(f64::INFINITY);
                format!("the travel {max} mm of tendon {} of section {}", row.tendon + 1, row.section + 1)
            }
        }
    }
}

impl Limit {
    fn rate(&self, qd_scaled: &[f64]) -> f64 {
        self.gradient.iter().map(|&(j, g)| g * qd_scaled[j]).sum()
    }
}

/// The limits of `space` at `q` that the scaled rate `x` could push faster than `gain`
/// times their distance (`|grad c| |x| >= -gain c`): the only ones that can bind. No
/// allocation when none can (the usual case away from limits).
pub(super) fn near(space: &ConfigurationSpace, q: &[f64], scales: &[f64], x: &[f64], gain: f64) -> Vec<Limit> {
    let speed = x.iter().map(|v| v * v).sum::<f64>().sqrt();
    let mut out = Vec::new();
    let mut push = |value: f64, gradient: &[(usize, f64)], which: Which| {
        let size = gradient.iter().map(|&(j, g)| (g * scales[j]).powi(2)).sum::<f64>().sqrt();
        if size * speed >= -gain * value {
            let gradient = gradient.iter().map(|&(j, g)| (j, g * scales[j])).collect();
            out.push(Limit { value, gradient, which });
        }
    };
    for (j, (kind, [lo, hi])) in space.kinds().iter().zip(space.limits()).enumerate() {
        match kind.role {
            CoordinateRole::Length | CoordinateRole::Twist | CoordinateRole::Angle | CoordinateRole::Displacement => {
                push(q[j] - hi, &[(j, 1.0)], Which::Upper(j));
                push(lo - q[j], &[(j, -1.0)], Which::Lower(j));
            }
            CoordinateRole::Phi => push(q[j] - hi, &[(j, 1.0)], Which::Upper(j)),
            _ => {}
        }
    }
    let all_uv = space.sections().iter().all(|(_, s)| s.coordinates == Coordinates::BendingVector);
    for (k, (at, s)) in space.sections().iter().enumerate() {
        if s.coordinates != Coordinates::BendingVector {
            continue;
        }
        let (u, v) = (q[*at], q[at + 1]);
        let phi = u.hypot(v);
        if phi > 0.0 {
            push(phi - s.max_bending, &[(*at, u / phi), (at + 1, v / phi)], Which::Bend(k));
        }
        if !s.bends_in_every_plane() && s.delta[1] - s.delta[0] <= std::f64::consts::PI {
            // inside: left of the ray at delta_min and right of the ray at delta_max
            let [lo, hi] = s.delta;
            let (sl, cl) = lo.sin_cos();
            let (sh, ch) = hi.sin_cos();
            push(-(-sl * u + cl * v), &[(*at, sl), (at + 1, -cl)], Which::Plane(k));
            push(-(sh * u - ch * v), &[(*at, -sh), (at + 1, ch)], Which::Plane(k));
        }
    }
    if all_uv && space.tendon_rows().iter().any(|r| r.max_travel.is_some()) {
        let mut shortenings = vec![0.0; space.tendon_rows().len()];
        space.for_each_tendon_shortening(q, |i, _, dl| shortenings[i] = dl);
        for (r, (row, dl)) in space.tendon_rows().iter().zip(shortenings).enumerate() {
            let Some(max) = row.max_travel else { continue };
            let sign = dl.signum();
            let gradient: Vec<(usize, f64)> =
                space.tendon_gradient(row).into_iter().map(|(j, g)| (j, sign * g)).collect();
            push(dl.abs() - max, &gradient, Which::Travel(r));
        }
    }
    out
}

/// The scaled rate that keeps every limit of `limits` that the rate would push faster than
/// `grad c . x <= -gain c` (a velocity damper: a limit at distance `d` is approached at
/// most at `gain d`, so it is reached smoothly and never crossed), held as an equation, and
/// meets `J x = v` (the first `rows` of `cols`) in what those equations leave free, by
/// minimum norm; the binding limits are added one pass at a time. Returns `None` when no
/// limit binds (the unconstrained rate stands); else the rate and the binding limits'
/// indices.
pub(super) fn constrained_rate(
    rows: usize,
    cols: &[[f64; 6]],
    v: &[f64; 6],
    limits: &[Limit],
    gain: f64,
    unconstrained: &[f64],
) -> Option<(Vec<f64>, Vec<usize>)> {
    let n = cols.len();
    let mut active: Vec<usize> = Vec::new();
    let mut x = unconstrained.to_vec();
    for _ in 0..=limits.len() {
        let binding: Vec<usize> = (0..limits.len())
            .filter(|i| !active.contains(i))
            .filter(|&i| limits[i].rate(&x) > -gain * limits[i].value + 1e-12 * (1.0 + limits[i].value.abs()))
            .collect();
        if binding.is_empty() {
            break;
        }
        active.extend(binding);
        // the binding limits first (hard), the task in what they leave free:
        // x = G+ h + N (J N)+ (v - J G+ h), N = I - G+ G
        let k = active.len();
        let mut g = DMatrix::<f64>::zeros(k, n);
        let mut h = DVector::<f64>::zeros(k);
        for (r, &i) in active.iter().enumerate() {
            for &(j, c) in &limits[i].gradient {
                g[(r, j)] += c;
            }
            h[r] = -gain * limits[i].value;
        }
        let mut jm = DMatrix::<f64>::zeros(rows, n);
        for (j, c) in cols.iter().enumerate() {
            for i in 0..rows {
                jm[(i, j)] = c[i];
            }
        }
        let vv = DVector::<f64>::from_column_slice(&v[..rows]);
        let gp = g.clone().pseudo_inverse(1e-12).ok()?;
        let x0 = &gp * &h;
        let null = DMatrix::<f64>::identity(n, n) - &gp * &g;
        let jn = &jm * &null;
        let jnp = jn.pseudo_inverse(1e-12).ok()?;
        let solution = &x0 + &null * (jnp * (vv - &jm * &x0));
        x = solution.iter().copied().collect();
    }
    (!active.is_empty()).then_some((x, active))
}
