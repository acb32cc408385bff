//! Tendons driven by displacement: each such tendon's tension `tau_i` is an unknown of the
//! shooting, and its gap (its stretched rest length less the commanded displacement less its
//! path along the backbone)
//!
//! ```text
//! gap_i = l*_i (1 + C_i tau_i) - d_i - path_i - m_i
//! ```
//!
//! (`m_i`, the section's `motor_distance`: the straight run from the motor to the base,
//! part of the rest length `l*_i` and stretching with it, not of the path).
//!
//! is complementary to it: `tau_i >= 0`, `gap_i >= 0`, `tau_i gap_i = 0` (taut with no gap,
//! or slack with no tension; a tendon cannot push). The shooting writes this as
//! `min(lambda_i tau_i, gap_i) = 0` (`lambda_i`, mm/N, puts the tension in millimetres):
//! semismooth Newton, which solves each tendon's taut or slack equation, whichever is
//! active at the iterate.
//! The rest length `l*_i` makes the pretension the tension at zero displacement: the tendon's
//! path on the rod under the pretensions alone (no other load), shortened by their stretch.

use super::{Load, Statics, StaticsError, StaticsOptions};

/// One tendon's mechanics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct TendonMechanics {
    /// Strain per newton (1/N).
    pub compliance: f64,
    /// Tension at zero displacement (N).
    pub pretension: f64,
    /// Arc length (mm) of the disk where it terminates.
    pub end: f64,
    /// Rest length `l*` (mm), from the motor: the motor distance included.
    pub rest: f64,
    /// Length (mm) between the motor and the robot's base.
    pub motor_distance: f64,
}

impl Statics {
    /// Sets every tendon's rest length: its end's arc length plus its motor distance
    /// without pretension (the straight, unstrained rod), else its path under the
    /// pretensions alone plus the motor distance, less their stretch (one Cosserat solve).
    pub(super) fn set_rest_lengths(&mut self) -> Result<(), StaticsError> {
        if self.tendon_mechanics.iter().all(|t| t.pretension == 0.0) {
            return Ok(());
        }
        let load = Load::tensions(self.tendon_mechanics.iter().map(|t| t.pretension).collect());
        let paths = self.path_lengths(&load, &StaticsOptions::default())?;
        for (t, path) in self.tendon_mechanics.iter_mut().zip(paths) {
            t.rest = (path + t.motor_distance) / (1.0 + t.compliance * t.pretension);
        }
        Ok(())
    }

    /// The length per tension (mm/N) of tendon `i` alone on the straight rod (its stretch,
    /// the rod's compression and its bending by the tendon's offset): the scale of the
    /// tension in its complementarity condition, and of its first guess.
    pub(crate) fn slack_scale(&self, i: usize) -> f64 {
        let t = &self.tendon_mechanics[i];
        let seg = &self.rod.segments[0];
        let r = self.rod.tendons[i];
        let r2 = r[0] * r[0] + r[1] * r[1];
        t.rest * (t.compliance + 1.0 / seg.kse[2] + r2 / seg.kbt[0])
    }

    /// The first guess of the tension for a displacement `d` (mm): the pretension plus `d`
    /// over [`slack_scale`](Self::slack_scale) (may be negative: the caller clamps it).
    pub(super) fn tension_guess(&self, i: usize, d: f64) -> f64 {
        self.tendon_mechanics[i].pretension + d / self.slack_scale(i)
    }

    /// The tendons' rest lengths `l*` (mm, from the motor: each section's `motor_distance`
    /// included), in the order of [`Load::tensions`].
    ///
    /// ```
    /// let s = cc_robot::statics::Statics::new(&cc_robot::presets::peer_robot()).unwrap();
    /// assert_eq!(s.rest_lengths(), [200.0, 200.0, 200.0, 400.0, 400.0, 400.0]);
    /// ```
    #[must_use]
    pub fn rest_lengths(&self) -> Vec<f64> {
        self.tendon_mechanics.iter().map(|t| t.rest).collect()
    }

    /// The tendon mechanics of tendon `i`.
    pub(crate) fn tendon(&self, i: usize) -> &TendonMechanics {
        &self.tendon_mechanics[i]
    }
}
