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
    /// Which limit, for messages.
    pub what: String,
}

impl Limit {
    fn rate(&self, qd_scaled: &[f64]) -> f64 {
        self.gradient.iter().map(|&(j, g)| g * qd_scaled[j]).sum()
    }
}

/// The limits of `space` at `q` with `c(q) >= -reach` (within reach of binding, or beyond).
pub(super) fn near(space: &ConfigurationSpace, q: &[f64], scales: &[f64], reach: f64) -> Vec<Limit> {
    let mut out = Vec::new();
    let mut push = |value: f64, gradient: Vec<(usize, f64)>, what: &dyn Fn() -> String| {
        if value >= -reach {
            let gradient = gradient.into_iter().map(|(j, g)| (j, g * scales[j])).collect();
            out.push(Limit { value, gradient, what: what() });
        }
    };
    let labels = space.labels();
    for (j, (kind, [lo, hi])) in space.kinds().iter().zip(space.limits()).enumerate() {
        match kind.role {
            CoordinateRole::Length | CoordinateRole::Twist => {
                push(q[j] - hi, vec![(j, 1.0)], &|| format!("the upper limit {hi} of {}", labels[j]));
                push(lo - q[j], vec![(j, -1.0)], &|| format!("the lower limit {lo} of {}", labels[j]));
            }
            CoordinateRole::Phi => {
                push(q[j] - hi, vec![(j, 1.0)], &|| format!("the upper limit {hi} of {}", labels[j]))
            }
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
            push(phi - s.max_bending, vec![(*at, u / phi), (at + 1, v / phi)], &|| {
                format!("the largest bend {} rad of section {}", s.max_bending, k + 1)
            });
        }
        if !s.bends_in_every_plane() && s.delta[1] - s.delta[0] <= std::f64::consts::PI {
            // inside: left of the ray at delta_min and right of the ray at delta_max
            let [lo, hi] = s.delta;
            let (sl, cl) = lo.sin_cos();
            let (sh, ch) = hi.sin_cos();
            let plane = || format!("the bending-plane range [{lo}, {hi}] rad of section {}", k + 1);
            push(-(-sl * u + cl * v), vec![(*at, sl), (at + 1, -cl)], &plane);
            push(-(sh * u - ch * v), vec![(*at, -sh), (at + 1, ch)], &plane);
        }
    }
    if all_uv {
        let mut shortenings = vec![0.0; space.tendon_rows().len()];
        space.for_each_tendon_shortening(q, |i, _, dl| shortenings[i] = dl);
        for (row, dl) in space.tendon_rows().iter().zip(shortenings) {
            let Some(max) = row.max_travel else { continue };
            let sign = dl.signum();
            let gradient = space.tendon_gradient(row).into_iter().map(|(j, g)| (j, sign * g)).collect();
            push(dl.abs() - max, gradient, &|| {
                format!("the travel {max} mm of tendon {} of section {}", row.tendon + 1, row.section + 1)
            });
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
