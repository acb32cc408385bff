//! The Cosserat rod solved by shooting: the base strains `(v0, u0)` that make the tip's
//! force and moment balance, by Newton with the exact Jacobian of one dual integration, a
//! backtracking line search, and load continuation where Newton on the whole load fails.

use dq_core::{DualQuaternion, DualVec, Quaternion, Scalar, Vec3, vec3};
use nalgebra::{Matrix6, Vector6};

use super::continuation::{Solve, backtrack, solve_with_continuation};
use super::rod::State;
use super::{Load, Shape, Statics, StaticsError, StaticsModel, StaticsOptions};

impl Statics {
    /// The shooting residual for base strains `unknowns = (v0, u0)`, generic over the scalar:
    /// the rod's body-frame force (N) and moment (N mm) at the tip, after the last tendons
    /// terminate, minus the tip load. It is zero at the solution; on duals seeded with the
    /// unknowns it carries the exact shooting Jacobian.
    ///
    /// ```
    /// use cc_robot::statics::{Load, Statics};
    /// let statics = Statics::new(&cc_robot::presets::peer_robot()).unwrap();
    /// // no load: the straight, unstrained rod balances exactly
    /// let r = statics.cosserat_residual(&Load::tensions(vec![0.0; 6]), [0.0, 0.0, 1.0, 0.0, 0.0, 0.0], 2);
    /// assert_eq!(r, [0.0; 6]);
    /// ```
    #[must_use]
    pub fn cosserat_residual<S: Scalar>(&self, load: &Load, unknowns: [S; 6], steps_per_disk: usize) -> [S; 6] {
        let [a, b, c, d, e, f] = unknowns;
        let (n, m, x) = self.rod.integrate(&load.tensions, steps_per_disk.max(1), [a, b, c], [d, e, f], |_| {});
        let (force, moment) = self.local_load(load);
        let q = Quaternion::new(x[3], x[4], x[5], x[6]).conj();
        let lift = |v: [f64; 3]| v.map(S::from_f64);
        let (fb, mb) = (q.rotate(lift(force)), q.rotate(lift(moment)));
        let (rn, rm) = (vec3::sub(n, fb), vec3::sub(m, mb));
        [rn[0], rn[1], rn[2], rm[0], rm[1], rm[2]]
    }

    /// The Cosserat rod's shape for `load` (checked by [`solve`](Self::solve)). The start is
    /// the base strain of the `cc` shape where that model converges, else of the straight rod.
    pub(super) fn cosserat(&self, load: &Load, options: &StaticsOptions) -> Result<Shape, StaticsError> {
        let start = match self.constant_curvature(load, options) {
            Ok(cc) => self.base_strain_guess(load, cc.tip_position()),
            Err(_) => self.base_strain_guess(load, self.straight_tip()),
        };
        let rest = self.base_strain_guess(&load.scaled(0.0), self.straight_tip());
        let newton = |l: &Load, x: Vec<f64>, budget: usize| self.newton(l, x, budget, options);
        let (x, iterations, residual) = solve_with_continuation(load, options, start.to_vec(), rest.to_vec(), newton)
            .map_err(|(iterations, residual, reached)| StaticsError::NotConverged {
            model: "cosserat",
            iterations,
            residual,
            reached,
            tolerance: options.tolerance,
        })?;
        let mut local = Vec::new();
        let (_, _, tip) = self.rod.integrate(
            &load.tensions,
            options.steps_per_disk.max(1),
            [x[0], x[1], x[2]],
            [x[3], x[4], x[5]],
            |s: &State<f64>| local.push(frame(s)),
        );
        let (disks, tip) = self.place(local, frame(&tip));
        let r = self.base.rotation();
        let (kse, kbt) = (self.rod.segments[0].kse, self.rod.segments[0].kbt);
        let n0 = [kse[0] * x[0], kse[1] * x[1], kse[2] * (x[2] - 1.0)];
        let m0 = [kbt[0] * x[3], kbt[1] * x[4], kbt[2] * x[5]];
        Ok(Shape {
            model: StaticsModel::Cosserat,
            disks,
            tip,
            configuration: None,
            base_force: Some(r.rotate(n0)),
            base_moment: Some(r.rotate(m0)),
            iterations,
            residual,
        })
    }

    /// The tip of the straight rod, in the local frame.
    fn straight_tip(&self) -> [f64; 3] {
        [0.0, 0.0, self.length()]
    }

    /// The base strains of a rod whose tip is at `tip` (local frame): the tip load and every
    /// tendon's pull along the backbone, balanced at the base. Exact for no tip load.
    fn base_strain_guess(&self, load: &Load, tip: [f64; 3]) -> [f64; 6] {
        let (force, moment) = self.local_load(load);
        let seg = &self.rod.segments[0];
        let mut n = force;
        let mut m = vec3::add(moment, vec3::cross(tip, force));
        for (r, &tau) in self.rod.tendons.iter().zip(&load.tensions) {
            n[2] -= tau;
            // the tendon's pull tau e3 at r acts on the rod as the moment -(r x tau e3)
            m = vec3::add(m, [-tau * r[1], tau * r[0], 0.0]);
        }
        [
            n[0] / seg.kse[0],
            n[1] / seg.kse[1],
            1.0 + n[2] / seg.kse[2],
            m[0] / seg.kbt[0],
            m[1] / seg.kbt[1],
            m[2] / seg.kbt[2],
        ]
    }

    /// The scaled size of a residual: the 2-norm of the force over the force scale and the
    /// moment over force scale times length (a fixed weighting, so that every Newton step
    /// is a descent direction of it).
    fn scaled(&self, r: &[f64; 6], force_scale: f64) -> f64 {
        let f = vec3::norm([r[0], r[1], r[2]]) / force_scale;
        let m = vec3::norm([r[3], r[4], r[5]]) / (force_scale * self.length());
        let size = f.hypot(m);
        if size.is_nan() { f64::INFINITY } else { size }
    }

    /// Damped Newton from `x` with at most `budget` iterations.
    fn newton(&self, load: &Load, x: Vec<f64>, budget: usize, options: &StaticsOptions) -> Solve {
        let steps = options.steps_per_disk.max(1);
        let scale = self.force_scale(load);
        let mut x: [f64; 6] = std::array::from_fn(|i| x.get(i).copied().unwrap_or(0.0));
        let mut best = f64::INFINITY;
        for iteration in 0..=budget {
            let seeded: [DualVec<f64, 6>; 6] = dq_core::variables(x);
            let r = self.cosserat_residual(load, seeded, steps);
            let value = r.map(|ri| ri.re);
            let size = self.scaled(&value, scale);
            best = best.min(size);
            if size <= options.tolerance {
                return Ok((x.to_vec(), iteration, size));
            }
            if iteration == budget || !size.is_finite() {
                return Err((iteration, best));
            }
            let jacobian = Matrix6::from_fn(|i, j| r[i].eps[j]);
            let Some(dx) = jacobian.lu().solve(&-Vector6::from(value)) else {
                return Err((iteration, best));
            };
            let six = |v: &[f64]| -> [f64; 6] { std::array::from_fn(|i| v[i]) };
            let size_at = |trial: &[f64]| self.scaled(&self.cosserat_residual(load, six(trial), steps), scale);
            match backtrack(&x, dx.as_slice(), size, size_at) {
                Some(trial) => x = six(&trial),
                None => return Err((iteration + 1, best)),
            }
        }
        Err((budget, best))
    }
}

/// The pose of a rod state.
fn frame(s: &State<f64>) -> DualQuaternion<f64> {
    let p: Vec3<f64> = [s[0], s[1], s[2]];
    DualQuaternion::from_rotation_translation(Quaternion::new(s[3], s[4], s[5], s[6]), p)
}
