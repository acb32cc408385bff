//! How the tip of a displacement-driven Cosserat rod moves with each tendon's displacement
//! and compliance: exact derivatives by implicit differentiation of the shooting,
//! `dx/dp = -(dR/dx)^-1 dR/dp` (the Jacobian `dR/dx` by forward AD, as Newton uses it), then
//! the tip's state differentiated in the unknowns by one more dual integration.

use dq_core::{DualQuaternion, DualVec, Quaternion};
use nalgebra::DMatrix;

use super::shooting::Shooting;
use super::{Load, Shape, Statics, StaticsError, StaticsOptions};

/// The tip's pose and its derivatives (base frame, before the tool).
///
/// Each derivative is `[dx, dy, dz, dw, dqx, dqy, dqz]`: of the position (mm) and of the
/// rotation quaternion `[w, x, y, z]`.
#[derive(Debug, Clone, PartialEq)]
pub struct TipSensitivity {
    /// The shape.
    pub shape: Shape,
    /// The solved unknowns (the base strains, then the driven tendons' tensions): a warm
    /// start for a neighbouring load.
    pub unknowns: Vec<f64>,
    /// The backbone's end (base frame, without the tool).
    pub end: DualQuaternion<f64>,
    /// Per tendon: the derivative by its displacement (per mm; zero for tension-driven ones).
    pub by_displacement: Vec<[f64; 7]>,
    /// Per tendon: the derivative by its compliance (per unit of `1/N`; zero for
    /// tension-driven ones).
    pub by_compliance: Vec<[f64; 7]>,
}

impl Statics {
    /// Solves the Cosserat model for `load` (from `start`, a neighbouring solution's
    /// unknowns, where given) and differentiates the backbone's end by every driven tendon's
    /// displacement and compliance. A slack tendon's derivatives are zero (its length does
    /// not act); at a tendon just taut, the derivative is the taut side's.
    ///
    /// ```
    /// use cc_robot::statics::{Load, Statics, StaticsOptions};
    /// let robot = cc_robot::Chain::from_toml(include_str!("../../robots/till_tendon.toml")).unwrap();
    /// let statics = Statics::new(&robot).unwrap();
    /// let load = Load::tensions(vec![0.0; 4]).with_displacements(vec![Some(5.0), Some(0.0), Some(-5.0), Some(0.0)]);
    /// let s = statics.tip_sensitivity(&load, &StaticsOptions::default(), None).unwrap();
    /// // pulling the first tendon more bends the tip further towards +x
    /// assert!(s.by_displacement[0][0] > 0.0);
    /// // the slack ones do nothing
    /// assert_eq!(s.by_displacement[2], [0.0; 7]);
    /// ```
    pub fn tip_sensitivity(
        &self,
        load: &Load,
        options: &StaticsOptions,
        start: Option<&[f64]>,
    ) -> Result<TipSensitivity, StaticsError> {
        self.check(load, &[])?;
        let (shape, x) = self.cosserat_from(load, options, &[], start)?;
        let shooting = Shooting::new(self, load, &[], options.steps_per_disk);
        let n = x.len();
        let (_, jacobian) = shooting.jacobian(&x);
        let gaps = shooting.integrate(&x, |_, _| {}).gaps;
        let tendons = self.tendons();
        // dR/dp for p = each driven tendon's displacement, then its compliance
        let driven = &shooting.driven_tendons;
        let mut rp = DMatrix::<f64>::zeros(n, 2 * driven.len());
        for (k, &i) in driven.iter().enumerate() {
            let tau = x[6 + k];
            let taut = tau * self.slack_scale(i) > gaps[k];
            if taut {
                rp[(6 + k, k)] = -1.0;
                rp[(6 + k, driven.len() + k)] = self.tendon(i).rest * tau;
            }
        }
        let lu = jacobian.lu();
        let dx = lu.solve(&(-rp)).ok_or(StaticsError::NotConverged {
            model: "cosserat",
            iterations: shape.iterations,
            residual: shape.residual,
            reached: 1.0,
            tolerance: options.tolerance,
        })?;
        // d(end state)/dx, eight unknowns a pass
        let mut tip_by_x = DMatrix::<f64>::zeros(7, n);
        for first in (0..n).step_by(8) {
            let seeded: Vec<DualVec<f64, 8>> = dq_core::variables_from(&x, first);
            let tip = shooting.integrate(&seeded, |_, _| {}).tip;
            for (row, v) in tip[..7].iter().enumerate() {
                for c in 0..8.min(n - first) {
                    tip_by_x[(row, first + c)] = v.eps[c];
                }
            }
        }
        let local = tip_by_x * dx; // 7 x 2k: the local end's derivatives
        // to the base frame: p = base(p_local), q = base_rot * q_local * turn
        let turn = Quaternion::from_axis_angle([0.0, 0.0, 1.0], self.end_turn);
        let base_rotation = self.base.rotation();
        let place = |column: usize| -> [f64; 7] {
            let dp = base_rotation.rotate([local[(0, column)], local[(1, column)], local[(2, column)]]);
            let dq = base_rotation
                * Quaternion::new(local[(3, column)], local[(4, column)], local[(5, column)], local[(6, column)])
                * turn;
            [dp[0], dp[1], dp[2], dq.w, dq.x, dq.y, dq.z]
        };
        let (mut by_displacement, mut by_compliance) = (vec![[0.0; 7]; tendons], vec![[0.0; 7]; tendons]);
        for (k, &i) in driven.iter().enumerate() {
            by_displacement[i] = place(k);
            by_compliance[i] = place(driven.len() + k);
        }
        let end = shape.tip * self.tool.conj();
        Ok(TipSensitivity { shape, unknowns: x, end, by_displacement, by_compliance })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sensitivities_are_the_finite_difference_ones() {
        let text = include_str!("../../robots/till_tendon.toml");
        let chain = crate::Chain::from_toml(text).unwrap();
        let statics = Statics::new(&chain).unwrap();
        // the first tendon pulled hard, the third released: it goes slack; the others taut
        let d = [4.0, 1.0, -6.0, 0.5];
        let load_at = |d: [f64; 4]| {
            Load::tensions(vec![0.0; 4]).with_gravity([9.81, 0.0, 0.0]).with_displacements(d.map(Some).to_vec())
        };
        let options = StaticsOptions::default();
        let s = statics.tip_sensitivity(&load_at(d), &options, None).unwrap();
        let pose = |shape: &Shape| {
            let e = shape.tip;
            let (p, q) = (e.translation(), e.rotation());
            [p[0], p[1], p[2], q.w, q.x, q.y, q.z]
        };
        for i in 0..4 {
            let h = 1e-4;
            let (mut dp, mut dm) = (d, d);
            dp[i] += h;
            dm[i] -= h;
            let (a, b) = (
                statics.solve(&load_at(dp), crate::statics::StaticsModel::Cosserat, &options).unwrap(),
                statics.solve(&load_at(dm), crate::statics::StaticsModel::Cosserat, &options).unwrap(),
            );
            let (pa, pb) = (pose(&a), pose(&b));
            for c in 0..7 {
                let fd = (pa[c] - pb[c]) / (2.0 * h);
                assert!(
                    (fd - s.by_displacement[i][c]).abs() < 1e-5 * (1.0 + fd.abs()),
                    "tendon {i} component {c}: {} vs {fd}",
                    s.by_displacement[i][c]
                );
            }
        }
        // a slack tendon does nothing
        let slack: Vec<usize> = s.shape.slack.iter().map(|(i, _)| *i).collect();
        assert_eq!(slack, [2]);
        for i in slack {
            assert_eq!(s.by_displacement[i], [0.0; 7]);
        }
        // compliance: a tendon of the robot made softer, by finite differences of the file
        let soft = |c: f64| {
            let text = text.replace("tendon_compliance = 1e-4", &format!("tendon_compliance = {c:e}"));
            Statics::new(&crate::Chain::from_toml(&text).unwrap()).unwrap()
        };
        let h = 1e-7;
        let (a, b) = (
            soft(1e-4 + h).solve(&load_at(d), crate::statics::StaticsModel::Cosserat, &options).unwrap(),
            soft(1e-4 - h).solve(&load_at(d), crate::statics::StaticsModel::Cosserat, &options).unwrap(),
        );
        let (pa, pb) = (pose(&a), pose(&b));
        for c in 0..7 {
            // every tendon's compliance moved at once: the sum of the columns
            let ad: f64 = s.by_compliance.iter().map(|v| v[c]).sum();
            let fd = (pa[c] - pb[c]) / (2.0 * h);
            assert!((fd - ad).abs() < 1e-4 * (1.0 + fd.abs()), "component {c}: {ad} vs {fd}");
        }
    }
}
