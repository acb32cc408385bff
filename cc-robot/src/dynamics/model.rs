//! A robot prepared for dynamics: its rod from the statics, each segment's material, the
//! grid, and the integration of one time step's shooting problem from the base to the tip.

use dq_core::{Quaternion, Scalar, Vec3, vec3};

use super::grid::{Grid, Mark, SpaceIntegrator};
use super::pde::{Material, Rates, State, Tendons, evaluate, pulls, rod_wrench, strains_for};
use crate::statics::Statics;
use crate::statics::rod::settle_strains;
use crate::statics::shooting::complementarity;

/// Most tendons the dynamics takes: the shooting's unknowns (six base strains and a tension
/// per displacement-driven tendon) fit on stack duals.
pub(crate) const MAX_TENDONS: usize = 10;
/// Most unknowns of a step's shooting.
pub(crate) const MAX_UNKNOWNS: usize = 6 + MAX_TENDONS;

/// What one step's integration needs besides the unknowns.
pub(crate) struct Inputs<'a> {
    /// BDF-alpha's `c0` (1/s); 0 for the statics.
    pub c0: f64,
    /// Per column.
    pub history: &'a [[f64; 18]],
    /// Per tendon: its tension if given (N); ignored where driven.
    pub tensions: &'a [f64],
    /// Per tendon: its displacement (mm) where driven by one.
    pub displacements: &'a [Option<f64>],
    /// Per inner point load: its wrench now (zero once released), rod frame or body.
    pub points: &'a [([f64; 3], [f64; 3])],
    /// The tip wrench fixed in the base frame (rod's local frame), and following the tip.
    pub tip_fixed: ([f64; 3], [f64; 3]),
    pub tip_body: ([f64; 3], [f64; 3]),
}

/// The residual of one integration (the tip balance, then each driven tendon's
/// complementarity) and each driven tendon's gap (mm).
pub(crate) struct Outcome<S> {
    pub residual: [S; MAX_UNKNOWNS],
    pub gaps: [S; MAX_TENDONS],
}

/// The prepared robot.
#[derive(Debug, Clone)]
pub(crate) struct Model {
    pub statics: Statics,
    pub materials: Vec<Material>,
    pub grid: Grid,
    /// Per inner point load: arc length and whether it follows the body.
    pub point_body: Vec<bool>,
    /// The driven tendons in order: unknowns `6..`.
    pub driven_tendons: Vec<usize>,
    /// Per driven tendon (in order): the tension's scale in its complementarity (mm/N).
    pub slack_scales: Vec<f64>,
}

fn c<S: Scalar>(x: f64) -> S {
    S::from_f64(x)
}

impl Model {
    /// Every tendon's tension for unknowns `x`, and which contribute.
    fn tensions<S: Scalar>(&self, x: &[S], inputs: &Inputs<'_>) -> ([S; MAX_TENDONS], [bool; MAX_TENDONS]) {
        let mut tensions = [S::zero(); MAX_TENDONS];
        let mut active = [false; MAX_TENDONS];
        for (i, &t) in inputs.tensions.iter().enumerate() {
            tensions[i] = c(t);
            active[i] = t != 0.0;
        }
        for (k, &i) in self.driven_tendons.iter().enumerate() {
            tensions[i] = x[6 + k];
            active[i] = true;
        }
        (tensions, active)
    }

    /// Integrates the rod for unknowns `x` (base strains `v0, u0`, then each driven
    /// tendon's tension) over the grid (RK4 or Euler), handing every column's state and
    /// rates to `record`.
    pub(crate) fn integrate<S: Scalar>(
        &self,
        x: &[S],
        inputs: &Inputs<'_>,
        mut record: impl FnMut(usize, &State<S>, &Rates<S>),
    ) -> Outcome<S> {
        let rod = &self.statics.rod;
        let count = rod.tendons.len();
        let (tensions, active) = self.tensions(x, inputs);
        let tendons = Tendons { positions: &rod.tendons, tensions: &tensions[..count], active: &active[..count] };
        let (zero, one) = (S::zero(), S::one());
        let mut y: State<S> = [zero; 19];
        y[3] = one;
        y[7..13].copy_from_slice(&x[..6]);
        let mut lengths = [zero; MAX_TENDONS];
        let mut col = 0;
        let mut tip = None;
        for piece in &self.grid.pieces {
            let seg = &rod.segments[piece.segment];
            let mat = &self.materials[piece.segment];
            let h = piece.h;
            // each tendon's speed |u x r + v| at a state, for its path length
            let speeds = |y: &State<S>, out: &mut [S; MAX_TENDONS]| {
                let (v, u) = ([y[7], y[8], y[9]], [y[10], y[11], y[12]]);
                for &i in &self.driven_tendons {
                    if i >= seg.first_tendon {
                        out[i] =
                            vec3::norm(vec3::add(vec3::cross(u, crate::statics::rod::position(rod.tendons[i])), v));
                    }
                }
            };
            let mut eval = |y: &State<S>, col: usize| {
                let (dy, z) = evaluate(mat, inputs.c0, &tendons, seg.first_tendon, y, &inputs.history[col]);
                record(col, y, &z);
                dy
            };
            let axpy = |y: &State<S>, k: f64, d: &State<S>| -> State<S> { std::array::from_fn(|i| y[i] + d[i] * k) };
            for _ in 0..piece.steps {
                let mut speed = [zero; MAX_TENDONS];
                let mut next = match self.grid.integrator {
                    SpaceIntegrator::Euler => {
                        let dy = eval(&y, col);
                        speeds(&y, &mut speed);
                        for &i in &self.driven_tendons {
                            lengths[i] += speed[i] * h;
                        }
                        axpy(&y, h, &dy)
                    }
                    SpaceIntegrator::Rk4 => {
                        // each stage a column of its own: its history is its own past
                        let k1 = eval(&y, col);
                        let y2 = axpy(&y, h / 2.0, &k1);
                        let k2 = eval(&y2, col + 1);
                        let y3 = axpy(&y, h / 2.0, &k2);
                        let k3 = eval(&y3, col + 2);
                        let y4 = axpy(&y, h, &k3);
                        let k4 = eval(&y4, col + 3);
                        let mut s2 = [zero; MAX_TENDONS];
                        speeds(&y, &mut speed);
                        for (stage, w) in [(&y2, 2.0), (&y3, 2.0), (&y4, 1.0)] {
                            speeds(stage, &mut s2);
                            for &i in &self.driven_tendons {
                                speed[i] += s2[i] * w;
                            }
                        }
                        for &i in &self.driven_tendons {
                            lengths[i] += speed[i] * (h / 6.0);
                        }
                        std::array::from_fn(|i| y[i] + (k1[i] + (k2[i] + k3[i]) * 2.0 + k4[i]) * (h / 6.0))
                    }
                };
                let norm =
                    (next[3] * next[3] + next[4] * next[4] + next[5] * next[5] + next[6] * next[6]).sqrt().recip();
                for k in 3..7 {
                    next[k] *= norm;
                }
                y = next;
                col += self.grid.integrator.stages();
            }
            if !matches!(piece.mark, Mark::Station(_)) {
                // a column of its own before a jump and at the tip: its rates for the history
                let (_, z) = evaluate(mat, inputs.c0, &tendons, seg.first_tendon, &y, &inputs.history[col]);
                record(col, &y, &z);
            }
            let all = seg.first_tendon..rod.tendons.len();
            match piece.mark {
                Mark::Station(_) => {}
                Mark::Point(i) => {
                    let (mut f, mut m) = (inputs.points[i].0.map(c::<S>), inputs.points[i].1.map(c::<S>));
                    if !self.point_body[i] {
                        let back = Quaternion::new(y[3], y[4], y[5], y[6]).conj();
                        (f, m) = (back.rotate(f), back.rotate(m));
                    }
                    let (n, mo) = self.total_wrench(mat, inputs, &tendons, all, &y, col);
                    self.rebalance(
                        mat,
                        inputs,
                        &tendons,
                        seg.first_tendon,
                        vec3::sub(n, f),
                        vec3::sub(mo, m),
                        &mut y,
                        col + 1,
                    );
                    col += 1;
                }
                Mark::SectionEnd => {
                    let (n, mo) = self.total_wrench(mat, inputs, &tendons, all, &y, col);
                    let next = &rod.segments[piece.segment + 1];
                    let next_mat = &self.materials[piece.segment + 1];
                    self.rebalance(next_mat, inputs, &tendons, next.first_tendon, n, mo, &mut y, col + 1);
                    col += 1;
                }
                Mark::Tip => {
                    // the rod's wrench and the pulls of the tendons ending here
                    let (n, mo) = self.total_wrench(mat, inputs, &tendons, seg.first_tendon..seg.end_tendon, &y, col);
                    tip = Some((n, mo, y));
                }
            }
        }
        let (n, mo, y) = tip.unwrap_or(([zero; 3], [zero; 3], y));
        let back = Quaternion::new(y[3], y[4], y[5], y[6]).conj();
        let lift = |v: [f64; 3]| v.map(c::<S>);
        let force = vec3::add(back.rotate(lift(inputs.tip_fixed.0)), lift(inputs.tip_body.0));
        let moment = vec3::add(back.rotate(lift(inputs.tip_fixed.1)), lift(inputs.tip_body.1));
        let mut residual = [zero; MAX_UNKNOWNS];
        let (rn, rm): (Vec3<S>, Vec3<S>) = (vec3::sub(n, force), vec3::sub(mo, moment));
        residual[..3].copy_from_slice(&rn);
        residual[3..6].copy_from_slice(&rm);
        let mut gaps = [zero; MAX_TENDONS];
        for (k, &i) in self.driven_tendons.iter().enumerate() {
            let t = self.statics.tendon(i);
            let tau = x[6 + k];
            let d = inputs.displacements[i].unwrap_or(0.0);
            let gap = (tau * t.compliance + 1.0) * t.rest - d - lengths[i] - t.motor_distance;
            residual[6 + k] = complementarity(tau * self.slack_scales[k], gap);
            gaps[k] = gap;
        }
        Outcome { residual, gaps }
    }

    /// The wrench at column `col` of `mat`: the rod's plus the pulls of the tendons `range`
    /// (those crossing the cross-section, or those ending at the tip).
    fn total_wrench<S: Scalar>(
        &self,
        mat: &Material,
        inputs: &Inputs<'_>,
        tendons: &Tendons<'_, S>,
        range: std::ops::Range<usize>,
        y: &State<S>,
        col: usize,
    ) -> (Vec3<S>, Vec3<S>) {
        let (n, m) = rod_wrench(mat, inputs.c0, y, &inputs.history[col]);
        let (f, t) = pulls(tendons, range, [y[7], y[8], y[9]], [y[10], y[11], y[12]]);
        (vec3::add(n, f), vec3::add(m, t))
    }

    /// The strains at column `col` (of `mat`, crossed by the tendons `first..`) whose rod
    /// wrench plus tendon pulls make the totals `(total_n, total_m)`: by fixed-point
    /// iteration where tendons cross (their tangents depend on the strains), at once
    /// otherwise. A map that does not contract gives NaN strains, so the step fails.
    #[allow(clippy::too_many_arguments)]
    fn rebalance<S: Scalar>(
        &self,
        mat: &Material,
        inputs: &Inputs<'_>,
        tendons: &Tendons<'_, S>,
        first: usize,
        total_n: Vec3<S>,
        total_m: Vec3<S>,
        y: &mut State<S>,
        col: usize,
    ) {
        let h = &inputs.history[col];
        let crossing = (first..tendons.positions.len()).any(|i| tendons.active[i]);
        let (v1, u1) = if crossing {
            settle_strains(([y[7], y[8], y[9]], [y[10], y[11], y[12]]), |v1, u1| {
                let (f, t) = pulls(tendons, first..tendons.positions.len(), v1, u1);
                strains_for(mat, inputs.c0, vec3::sub(total_n, f), vec3::sub(total_m, t), h)
            })
        } else {
            strains_for(mat, inputs.c0, total_n, total_m, h)
        };
        y[7..10].copy_from_slice(&v1);
        y[10..13].copy_from_slice(&u1);
    }
}
