//! Constant curvature from the moment balance: each section an arc whose bending vector is
//! `L / (E I)` times its bending moment, taken at the section's midpoint; the tendons
//! crossing a section contribute `tau (e3 x r)` each, the tip load its moment about the
//! midpoint, every point wrench beyond the midpoint its moment about it. With forces the
//! moments depend on the shape, so the sections are solved jointly by Newton (exact Jacobian
//! by forward AD, dense LU by faer). Gravity, distributed loads and displacement-driven
//! tendons are not carried: they bend a section unevenly, which one arc cannot describe.

/// A point load on a `cc` shape: its arc length, where it acts, its force and moment (local
/// frame).
type PointInShape<S> = (f64, [S; 3], [S; 3], [S; 3]);

/// `Ok` when the `cc` model carries every part of `load`, else which part it does not.
pub(super) fn check_carried(load: &Load) -> Result<(), StaticsError> {
    let what = if load.gravity != [0.0; 3] {
        "gravity"
    } else if load.distributed_force != [0.0; 3] || load.distributed_moment != [0.0; 3] {
        "distributed loads"
    } else if load.has_displacements() {
        "displacement-driven tendons"
    } else {
        return Ok(());
    };
    Err(StaticsError::NotInModel { what })
}

use dq_core::{Dual, DualQuaternion, Scalar, vec3};
use faer::Mat;
use faer::linalg::solvers::Solve as _;

use super::continuation::{Solve, backtrack, solve_with_continuation};
use super::{Load, LoadFrame, Shape, Statics, StaticsError, StaticsModel, StaticsOptions, Station};
use crate::model::arc::arc_pose_uv;

impl Statics {
    /// The bending vectors `(u_j, v_j)` (rad, all sections in order) that the moments of
    /// `load` give when the robot has the shape of bending vectors `x`, generic over the
    /// scalar. The `cc` shape is its fixed point.
    ///
    /// ```
    /// use cc_robot::statics::{Load, Statics};
    /// let statics = Statics::new(&cc_robot::presets::peer_robot()).unwrap();
    /// let b = statics.cc_bending(&Load::tensions(vec![2.0, 0.0, 0.0, 0.0, 0.0, 0.0]), &[0.0_f64; 4]);
    /// // 2 N on the tendon at +y, 10 mm out: phi = L tau r / (E I) towards +y
    /// let ei = 54_000.0 * std::f64::consts::PI * 0.7_f64.powi(4) / 4.0;
    /// assert!(b[0].abs() < 1e-15 && (b[1] - 200.0 * 2.0 * 10.0 / ei).abs() < 1e-12);
    /// assert_eq!(&b[2..], [0.0, 0.0]);
    /// ```
    #[must_use]
    pub fn cc_bending<S: Scalar>(&self, load: &Load, x: &[S]) -> Vec<S> {
        let (force, moment) = self.local_load(load);
        let lift = |v: [f64; 3]| v.map(S::from_f64);
        let (force, moment) = (lift(force), lift(moment));
        // frames of the midpoints, then the tip
        let mut at = DualQuaternion::<S>::identity();
        let mut mids = Vec::with_capacity(self.sections.len());
        for (j, (length, _)) in self.sections.iter().enumerate() {
            let (u, v) = (x[2 * j], x[2 * j + 1]);
            let half = S::from_f64(0.5);
            mids.push(at * arc_pose_uv(u * half, v * half, S::from_f64(length / 2.0)));
            at = at * arc_pose_uv(u, v, S::from_f64(*length));
        }
        let tip = at.translation();
        // the point loads: where each acts (local frame) and its force and moment there
        let points: Vec<PointInShape<S>> = load
            .point_loads
            .iter()
            .map(|p| {
                let frame = self.cc_frame_at(x, p.s);
                let (f, m) = match p.frame {
                    LoadFrame::Base => (lift(self.to_local(p.force)), lift(self.to_local(p.moment))),
                    LoadFrame::Body => {
                        let r = frame.rotation();
                        (
                            r.rotate(lift(self.section_to_rod(p.s, p.force))),
                            r.rotate(lift(self.section_to_rod(p.s, p.moment))),
                        )
                    }
                };
                (p.s, frame.translation(), f, m)
            })
            .collect();
        let mut out = Vec::with_capacity(x.len());
        let mut start = 0.0;
        for (j, ((length, mechanics), mid)) in self.sections.iter().zip(&mids).enumerate() {
            let arm = vec3::sub(tip, mid.translation());
            let mut world = vec3::add(moment, vec3::cross(arm, force));
            let s_mid = start + length / 2.0;
            start += length;
            for (s, at_point, f, m) in &points {
                if *s >= s_mid {
                    let arm = vec3::sub(*at_point, mid.translation());
                    world = vec3::add(world, vec3::add(*m, vec3::cross(arm, *f)));
                }
            }
            let mut m = mid.rotation().conj().rotate(world);
            let seg = &self.rod.segments[j];
            for (r, &tau) in self.rod.tendons[seg.first_tendon..].iter().zip(&load.tensions[seg.first_tendon..]) {
                m[0] -= S::from_f64(tau * r[1]);
                m[1] += S::from_f64(tau * r[0]);
            }
            let k = S::from_f64(length / mechanics.bending_stiffness());
            out.extend([k * m[1], -(k * m[0])]);
        }
        out
    }

    /// The frame (local) at arc length `s` of the `cc` shape of bending vectors `x`.
    fn cc_frame_at<S: Scalar>(&self, x: &[S], s: f64) -> DualQuaternion<S> {
        let mut at = DualQuaternion::<S>::identity();
        let mut start = 0.0;
        for (j, (length, _)) in self.sections.iter().enumerate() {
            let (u, v) = (x[2 * j], x[2 * j + 1]);
            if s <= start + length || j + 1 == self.sections.len() {
                let f = ((s - start) / length).clamp(0.0, 1.0);
                return at * arc_pose_uv(u * S::from_f64(f), v * S::from_f64(f), S::from_f64(length * f));
            }
            at = at * arc_pose_uv(u, v, S::from_f64(*length));
            start += length;
        }
        at
    }

    /// The stations of a `cc` shape at arc lengths `arcs`.
    pub(super) fn cc_stations(&self, shape: &Shape, arcs: &[f64]) -> Vec<Station> {
        let Some(x) = &shape.cc_bending else {
            return Vec::new();
        };
        arcs.iter().map(|&s| Station { s, pose: self.place_at(s, self.cc_frame_at(x, s)) }).collect()
    }

    /// The `cc` shape for `load` (checked by [`solve`](Self::solve)).
    pub(super) fn constant_curvature(&self, load: &Load, options: &StaticsOptions) -> Result<Shape, StaticsError> {
        let n = 2 * self.sections.len();
        let start = self.cc_bending(load, &vec![0.0; n]);
        let newton = |l: &Load, x: Vec<f64>, budget: usize| self.cc_newton(l, x, budget, options.tolerance);
        let (x, iterations, residual) = solve_with_continuation(load, options, start, vec![0.0; n], newton).map_err(
            |(iterations, residual, reached)| StaticsError::NotConverged {
                model: "cc",
                iterations,
                residual,
                reached,
                tolerance: options.tolerance,
            },
        )?;
        Ok(self.cc_shape(load, &x, iterations, residual))
    }

    /// The scaled residual of bending vectors `x`: `x - g(x)` as bending moments (`E I / L`
    /// times the bending), over the force scale times the length, in the 2-norm (a fixed
    /// weighting, so that every Newton step is a descent direction of it).
    fn cc_residual(&self, load: &Load, x: &[f64], scale: f64) -> f64 {
        let g = self.cc_bending(load, x);
        let total = self
            .sections
            .iter()
            .enumerate()
            .map(|(j, (l, m))| {
                let k = m.bending_stiffness() / l;
                k * k * ((x[2 * j] - g[2 * j]).powi(2) + (x[2 * j + 1] - g[2 * j + 1]).powi(2))
            })
            .sum::<f64>();
        let s = total.sqrt() / (scale * self.length());
        if s.is_nan() { f64::INFINITY } else { s }
    }

    /// Damped Newton on `x - g(x) = 0` from `x`, at most `budget` iterations.
    fn cc_newton(&self, load: &Load, mut x: Vec<f64>, budget: usize, tolerance: f64) -> Solve {
        let n = x.len();
        let scale = self.force_scale(load);
        let mut best = f64::INFINITY;
        for iteration in 0..=budget {
            let current = self.cc_residual(load, &x, scale);
            best = best.min(current);
            if current <= tolerance {
                return Ok((x, iteration, current));
            }
            if iteration == budget || !current.is_finite() {
                return Err((iteration, best));
            }
            // J = I - dg/dx, column by column on one-tangent duals
            let mut jacobian = Mat::<f64>::identity(n, n);
            let g = self.cc_bending(load, &x);
            for c in 0..n {
                let seeded: Vec<Dual<f64>> =
                    x.iter().enumerate().map(|(i, &xi)| Dual::new(xi, [if i == c { 1.0 } else { 0.0 }])).collect();
                for (r, gi) in self.cc_bending(load, &seeded).iter().enumerate() {
                    jacobian[(r, c)] -= gi.eps[0];
                }
            }
            let rhs = Mat::<f64>::from_fn(n, 1, |i, _| g[i] - x[i]);
            let solved = jacobian.partial_piv_lu().solve(&rhs);
            let dx: Vec<f64> = (0..n).map(|i| solved[(i, 0)]).collect();
            match backtrack(&x, &dx, current, |trial| self.cc_residual(load, trial, scale)) {
                Some((trial, _)) => x = trial,
                None => return Err((iteration + 1, best)),
            }
        }
        Err((budget, best))
    }

    /// Frames, tip and configuration of the bending vectors `x`.
    fn cc_shape(&self, load: &Load, x: &[f64], iterations: usize, residual: f64) -> Shape {
        let mut local = vec![DualQuaternion::identity()];
        let mut at = DualQuaternion::identity();
        let mut configuration = Vec::with_capacity(crate::kinematics::Kinematics::dof(&self.chain));
        for (j, ((length, mechanics), section)) in self.sections.iter().zip(self.chain.sections()).enumerate() {
            let (u, v) = (x[2 * j], x[2 * j + 1]);
            for f in mechanics.disk_fractions() {
                local.push(at * arc_pose_uv(u * f, v * f, length * f));
            }
            at = at * arc_pose_uv(u, v, *length);
            // the bending vector in the section's own frame, turned back from the rod's
            let (sin, cos) = self.turns[j].sin_cos();
            section.push_from_bending_vector(cos * u + sin * v, cos * v - sin * u, *length, 0.0, &mut configuration);
        }
        let (disks, tip) = self.place(local, at);
        Shape {
            model: StaticsModel::ConstantCurvature,
            disks,
            tip,
            configuration: Some(configuration),
            base_force: None,
            base_moment: None,
            iterations,
            residual,
            tensions: load.tensions.clone(),
            slack: Vec::new(),
            stations: Vec::new(),
            cc_bending: Some(x.to_vec()),
            base_strains: [0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        }
    }
}
