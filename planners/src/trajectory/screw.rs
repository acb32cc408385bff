//! The ScLERP screw path with exact first and second derivatives.

use dq_core::{Dual, DualQuaternion, DualVec};

use super::rates::{D2, pose_jets};
use crate::error::PlanError;

/// A pose on the path with its first and second derivatives `[p; w]` in the path parameter.
pub(super) type PathJet = (DualQuaternion<f64>, [f64; 6], [f64; 6]);

/// The ScLERP screw path `x(s) = x0 (x0* x1)^s` with exact first and second derivatives in
/// `s` of the position and the angular velocity `[p; w]` (from `x' = x l` and `x'' = x l l`,
/// `l = ln(x0* x1)`).
pub(super) struct ScrewPath {
    x0: DualQuaternion<f64>,
    /// `ln(x0* x1)`, half the screw's twist, computed once.
    log: DualQuaternion<f64>,
}

impl ScrewPath {
    pub(super) fn new(x0: DualQuaternion<f64>, x1: DualQuaternion<f64>) -> Result<Self, PlanError> {
        let log = (x0.conj() * x1).ln()?;
        Ok(Self { x0, log })
    }

    /// `(x(s), [p'; w] per unit s, [p''; w'] per unit s^2)`.
    pub(super) fn at(&self, s: f64) -> PathJet {
        // x(s) = x0 (x0* x1)^s = x0 exp(s l), l = ln(x0* x1) taken once in `new`; exp(s l)
        // commutes with l, so x' = x l and x'' = x l l: exact, three products
        let value = self.x0 * self.log.map(|v| s * v).exp();
        let first = value * self.log;
        let second = first * self.log;
        let (x, xd, xdd) = (value.to_array(), first.to_array(), second.to_array());
        let jet = |i: usize| DualVec::new(Dual::new(x[i], [xd[i]]), [Dual::new(xd[i], [xdd[i]])]);
        let x: DualQuaternion<D2> = DualQuaternion::from_array(std::array::from_fn(jet));
        let (pd, pdd, w, wd) = pose_jets(&x);
        (value, [pd[0], pd[1], pd[2], w[0], w[1], w[2]], [pdd[0], pdd[1], pdd[2], wd[0], wd[1], wd[2]])
    }
}
