//! The shooting problem of the Cosserat rod for one load: its unknowns (the six base
//! strains, then the tension of each displacement-driven tendon), its residual (the tip's
//! force and moment balance, then each driven tendon's complementarity condition),
//! generic over the scalar, and its exact Jacobian by forward AD in passes of six tangents.

use dq_core::{DualVec, Quaternion, Scalar, vec3};
use nalgebra::DMatrix;

use super::rod::{Distributed, Event, Piece, RodPoint, State, Tensions};
use super::schedule::{Mark, schedule};
use super::{Load, LoadFrame, Statics};

/// `min(a, b)`: zero exactly when `a >= 0`, `b >= 0` and `a b = 0`. Newton on it is
/// semismooth Newton on the complementarity: each step solves the taut (`b = 0`) or the slack
/// (`a = 0`) equation of every tendon, whichever is active at the iterate, so once the set
/// of slack tendons is right it converges as fast as with given tensions.
pub(crate) fn complementarity<S: Scalar>(a: S, b: S) -> S {
    if a.re() <= b.re() { a } else { b }
}

/// What one integration gives.
pub(crate) struct Integrated<S> {
    /// The residual: the tip's balance, then each driven tendon's complementarity.
    pub residual: Vec<S>,
    /// Each driven tendon's gap: its stretched rest length less its displacement less its
    /// path (mm), positive where the tendon is longer than its path.
    pub gaps: Vec<S>,
    /// The state at the end of the backbone.
    pub tip: State<S>,
}

/// One load's shooting problem, with everything the integration needs laid out once.
pub(crate) struct Shooting<'a> {
    pub statics: &'a Statics,
    pub load: &'a Load,
    /// Per segment, local frame.
    distributed: Vec<Distributed>,
    points: Vec<RodPoint>,
    pub schedule: Vec<Piece>,
    /// The tip wrench fixed in the base frame (the tip load and base-frame point loads at
    /// the tip), local frame.
    tip_fixed: ([f64; 3], [f64; 3]),
    /// Body-frame point loads at the tip, in the rod's body frame.
    tip_body: ([f64; 3], [f64; 3]),
    /// Per tendon: driven by displacement.
    driven: Vec<bool>,
    /// The driven tendons, in order: the unknowns `6..`.
    pub driven_tendons: Vec<usize>,
}

impl<'a> Shooting<'a> {
    /// The problem of `load` (checked) with `stations` (checked arc lengths) on `statics`.
    pub(crate) fn new(statics: &'a Statics, load: &'a Load, stations: &[f64], steps_per_disk: usize) -> Self {
        let local = |v: [f64; 3]| statics.to_local(v);
        let length = statics.length();
        let distributed = statics
            .weights
            .iter()
            .map(|w| {
                let g = local(load.gravity).map(|g| g * w.unwrap_or(0.0));
                let f = local(load.distributed_force);
                Distributed { force: vec3::add(g, f), moment: local(load.distributed_moment) }
            })
            .collect();
        let (mut tip_fixed, mut tip_body) = ((local(load.tip_force), local(load.tip_moment)), ([0.0; 3], [0.0; 3]));
        let mut points = Vec::new();
        let mut marks: Vec<Mark> =
            stations.iter().enumerate().map(|(i, &s)| Mark { s, event: Event::Station(i) }).collect();
        for p in &load.point_loads {
            let (force, moment, body) = match p.frame {
                LoadFrame::Base => (local(p.force), local(p.moment), false),
                LoadFrame::Body => (statics.section_to_rod(p.s, p.force), statics.section_to_rod(p.s, p.moment), true),
            };
            if p.s >= length {
                let at = if body { &mut tip_body } else { &mut tip_fixed };
                *at = (vec3::add(at.0, force), vec3::add(at.1, moment));
            } else if p.s > 0.0 {
                marks.push(Mark { s: p.s, event: Event::Point(points.len()) });
                points.push(RodPoint { force, moment, body });
            }
            // at s = 0 the clamp carries the load: the shape does not change
        }
        let schedule = schedule(&statics.rod.segments, &marks, steps_per_disk);
        let driven: Vec<bool> =
            (0..statics.tendons()).map(|i| matches!(load.displacements.get(i), Some(Some(_)))).collect();
        let driven_tendons = (0..driven.len()).filter(|&i| driven[i]).collect();
        Self { statics, load, distributed, points, schedule, tip_fixed, tip_body, driven, driven_tendons }
    }

    /// The number of unknowns.
    pub(crate) fn unknowns(&self) -> usize {
        6 + self.driven_tendons.len()
    }

    /// Every tendon's tension for the unknowns `x`.
    pub(crate) fn tensions<S: Scalar>(&self, x: &[S]) -> Vec<S> {
        let mut tensions: Vec<S> = self.load.tensions.iter().map(|&t| S::from_f64(t)).collect();
        for (k, &i) in self.driven_tendons.iter().enumerate() {
            tensions[i] = x[6 + k];
        }
        tensions
    }

    /// Integrates the rod for unknowns `x`, observing the base, disks and stations.
    pub(crate) fn integrate<S: Scalar>(&self, x: &[S], observe: impl FnMut(Option<Event>, &State<S>)) -> Integrated<S> {
        let tensions = self.tensions(x);
        let run = super::rod::Run {
            tensions: Tensions { values: &tensions, driven: &self.driven },
            distributed: &self.distributed,
            points: &self.points,
            schedule: &self.schedule,
        };
        let mut lengths = if self.driven_tendons.is_empty() { Vec::new() } else { vec![S::zero(); tensions.len()] };
        let (n, m, tip) =
            self.statics.rod.integrate(&run, [x[0], x[1], x[2]], [x[3], x[4], x[5]], &mut lengths, observe);
        let back = Quaternion::new(tip[3], tip[4], tip[5], tip[6]).conj();
        let lift = |v: [f64; 3]| v.map(S::from_f64);
        let force = vec3::add(back.rotate(lift(self.tip_fixed.0)), lift(self.tip_body.0));
        let moment = vec3::add(back.rotate(lift(self.tip_fixed.1)), lift(self.tip_body.1));
        let (rn, rm) = (vec3::sub(n, force), vec3::sub(m, moment));
        let mut r = Vec::with_capacity(self.unknowns());
        r.extend([rn[0], rn[1], rn[2], rm[0], rm[1], rm[2]]);
        let mut gaps = Vec::with_capacity(self.driven_tendons.len());
        for (k, &i) in self.driven_tendons.iter().enumerate() {
            let t = self.statics.tendon(i);
            let tau = x[6 + k];
            let stretched = (tau * t.compliance + 1.0) * t.rest;
            let d = self.load.displacements[i].unwrap_or(0.0);
            let gap = stretched - d - lengths[i] - t.motor_distance;
            r.push(complementarity(tau * self.statics.slack_scale(i), gap));
            gaps.push(gap);
        }
        Integrated { residual: r, gaps, tip }
    }

    /// The residual for unknowns `x`.
    pub(crate) fn residual<S: Scalar>(&self, x: &[S]) -> Vec<S> {
        self.integrate(x, |_, _| {}).residual
    }

    /// The residual's value and its exact Jacobian at `x`: one pass on duals with a tangent
    /// per unknown up to 16 unknowns (six base strains and ten driven tendons), else passes
    /// of six tangents.
    pub(crate) fn jacobian(&self, x: &[f64]) -> (Vec<f64>, DMatrix<f64>) {
        let n = x.len();
        let mut jacobian = DMatrix::zeros(n, n);
        let value = match n {
            6 => self.pass::<6>(x, 0, &mut jacobian),
            7 => self.pass::<7>(x, 0, &mut jacobian),
            8 => self.pass::<8>(x, 0, &mut jacobian),
            9 => self.pass::<9>(x, 0, &mut jacobian),
            10 => self.pass::<10>(x, 0, &mut jacobian),
            11 => self.pass::<11>(x, 0, &mut jacobian),
            12 => self.pass::<12>(x, 0, &mut jacobian),
            13 => self.pass::<13>(x, 0, &mut jacobian),
            14 => self.pass::<14>(x, 0, &mut jacobian),
            15 => self.pass::<15>(x, 0, &mut jacobian),
            16 => self.pass::<16>(x, 0, &mut jacobian),
            _ => {
                let mut value = Vec::new();
                for first in (0..n).step_by(6) {
                    value = self.pass::<6>(x, first, &mut jacobian);
                }
                value
            }
        };
        (value, jacobian)
    }

    /// One dual pass seeding unknowns `first..first + N`: their columns of the Jacobian, and
    /// the residual's value.
    fn pass<const N: usize>(&self, x: &[f64], first: usize, jacobian: &mut DMatrix<f64>) -> Vec<f64> {
        let seeded: Vec<DualVec<f64, N>> = dq_core::variables_from(x, first);
        let r = self.residual(&seeded);
        for (row, ri) in r.iter().enumerate() {
            for c in 0..N.min(x.len() - first) {
                jacobian[(row, first + c)] = ri.eps[c];
            }
        }
        r.iter().map(|ri| ri.re).collect()
    }

    /// The scaled size of a residual: the 2-norm of the force over the force scale, the
    /// moment over force scale times length, and each length error over the backbone's
    /// length (a fixed weighting, so that every Newton step is a descent direction of it).
    pub(crate) fn size(&self, r: &[f64], force_scale: f64) -> f64 {
        let length = self.statics.length();
        let f = vec3::norm([r[0], r[1], r[2]]) / force_scale;
        let m = vec3::norm([r[3], r[4], r[5]]) / (force_scale * length);
        let l2: f64 = r[6..].iter().map(|e| (e / length).powi(2)).sum();
        let size = (f * f + m * m + l2).sqrt();
        if size.is_nan() { f64::INFINITY } else { size }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::statics::PointLoad;

    /// Till's tendon robot (one section, four tendons to the tip, compliant), built here.
    fn till() -> Statics {
        let text = include_str!("../../robots/till_tendon.toml");
        Statics::new(&crate::Chain::from_toml(text).unwrap()).unwrap()
    }

    #[test]
    fn the_jacobian_with_driven_tendons_and_point_loads_is_the_finite_difference_one() {
        let statics = till();
        let load = Load::tensions(vec![0.0, 0.5, 0.0, 0.0])
            .with_gravity([9.81, 0.0, 0.0])
            .with_displacement(0, 5.0)
            .with_displacement(2, -5.0)
            .with_displacement(3, 0.0)
            .with_point_load(PointLoad::new(230.0, [0.01, -0.02, 0.0], [0.5, 0.0, 0.1]))
            .with_point_load(PointLoad::new(400.0, [0.0, 0.03, 0.0], [0.0; 3]).in_frame(LoadFrame::Body));
        let shooting = Shooting::new(&statics, &load, &[100.0], 2);
        // near the equilibrium, where the residual is smooth on the scale of the steps
        let solved = statics
            .solve_with_stations(&load, crate::statics::StaticsModel::Cosserat, &Default::default(), &[100.0])
            .unwrap();
        let mut x = solved.base_strains.to_vec();
        x.extend(shooting.driven_tendons.iter().map(|&i| solved.tensions[i] + 0.1));
        let (_, jacobian) = shooting.jacobian(&x);
        // fourth-order central differences (the residual is strongly nonlinear in the base
        // strains: a millionth of axial strain moves the tip's moment by tens of N mm)
        for c in 0..x.len() {
            let h = if c < 6 { 1e-8 } else { 1e-5 };
            let at = |k: f64| {
                let mut y = x.clone();
                y[c] += k * h;
                shooting.residual(&y)
            };
            let (p1, m1, p2, m2) = (at(1.0), at(-1.0), at(2.0), at(-2.0));
            let scale = (0..x.len()).map(|r| jacobian[(r, c)].abs()).fold(0.0, f64::max);
            for r in 0..x.len() {
                let fd = (8.0 * (p1[r] - m1[r]) - (p2[r] - m2[r])) / (12.0 * h);
                let ad = jacobian[(r, c)];
                assert!((fd - ad).abs() <= 1e-5 * scale, "row {r} column {c}: AD {ad} vs FD {fd}");
            }
        }
    }
}
