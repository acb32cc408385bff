//! The scene as the QP sees it: the vector-field inequalities of the pairs near an
//! obstacle, `J_d dq >= -eta (d - margin)`, written once for the IK, the planner and the
//! controller.

use cc_robot::{Chain, Coordinates, DistanceRow, Kinematics, PairDistance, Scene};

use crate::error::PlanError;

/// The default gain `eta` of the vector-field inequality: each step may close at most half
/// of the gap between a pair's distance and the margin.
pub const DEFAULT_CLEARANCE_GAIN: f64 = 0.5;
/// The default influence distance (mm): pairs farther than this from the margin add no row.
pub const DEFAULT_INFLUENCE: f64 = 50.0;

/// How far (mm) past the margin the inequality aims: the rows are linear in the step and the
/// distance is not, so aiming at the margin itself would leave the exact check of the next
/// iterate (which must keep the margin) to fail by the step's second-order term.
pub const CLEARANCE_BUFFER: f64 = 1e-2;

/// A scene, the chain it is measured on in the solver's coordinates, and the inequality's
/// settings.
pub(crate) struct SceneConstraint<'a> {
    pub scene: &'a Scene,
    chain: std::borrow::Cow<'a, Chain>,
    pub gain: f64,
    pub influence: f64,
}

/// The chain of `model`, or the error that a scene needs one.
pub(crate) fn chain_of<K: Kinematics>(model: &K) -> Result<&Chain, PlanError> {
    model.as_chain().ok_or_else(|| PlanError::InvalidOption {
        name: "scene",
        message: format!(
            "the {} model has no backbone to keep clear (a scene needs a chain of sections: a robot file, preset or declared robot)",
            model.model_name()
        ),
    })
}

/// The clearance inequality's settings: `gain` in `(0, 1]`, a positive `influence` (mm).
pub(crate) fn check_settings(gain: f64, influence: f64) -> Result<(), PlanError> {
    if !(gain.is_finite() && gain > 0.0 && gain <= 1.0) {
        return Err(PlanError::InvalidOption {
            name: "clearance gain",
            message: format!("must be in (0, 1] (the share of the gap to the margin a step may close), got {gain}"),
        });
    }
    if !(influence.is_finite() && influence > 0.0) {
        return Err(PlanError::InvalidOption {
            name: "influence distance",
            message: format!("must be a positive number of mm, got {influence}"),
        });
    }
    Ok(())
}

/// How close (mm) to the scene's margin a sample point counts as on it, for
/// [`StopReason::Obstructed`](super::StopReason::Obstructed): the clearance inequality closes
/// the gap to the margin plus its buffer (0.01 mm) geometrically, by the share `eta` per step.
const OBSTRUCTION_BAND: f64 = 5e-2;

/// `true` when `nearest` (with a scene) lies on the scene's margin, or inside it: an obstacle
/// holds a solve or a run that ended short of its target.
pub(crate) fn on_margin(scene: Option<&Scene>, nearest: Option<&PairDistance<f64>>) -> bool {
    matches!((scene, nearest), (Some(scene), Some(n)) if n.distance <= scene.margin() + OBSTRUCTION_BAND)
}

impl<'a> SceneConstraint<'a> {
    /// The scene on `chain`, in `(u, v)` when `bending_vector` (the gradient solvers iterate
    /// there); checks `gain` in `(0, 1]` and a positive `influence`.
    pub fn new(
        scene: &'a Scene,
        chain: &'a Chain,
        bending_vector: bool,
        gain: f64,
        influence: f64,
    ) -> Result<Self, PlanError> {
        check_settings(gain, influence)?;
        let chain = if bending_vector && chain.space().has_phi_delta() {
            std::borrow::Cow::Owned(chain.with_coordinates(Coordinates::BendingVector))
        } else {
            std::borrow::Cow::Borrowed(chain)
        };
        Ok(Self { scene, chain, gain, influence })
    }

    /// `true` when every pair keeps the margin at `q` (false where it cannot be measured).
    pub fn keeps_margin(&self, q: &[f64]) -> bool {
        self.scene.keeps_margin(&self.chain, q).unwrap_or(false)
    }

    /// The inequality rows at `q`: each pair within the influence distance of the margin
    /// where the obstacle's distance is smallest along the backbone (and every crossing of a
    /// port's wall) gives `(gradient, bound)` with `gradient . dq >= bound = -eta (d - margin - buffer)`
    /// ([`CLEARANCE_BUFFER`]).
    pub fn rows(&self, q: &[f64]) -> Result<Vec<(Vec<f64>, f64)>, PlanError> {
        let margin = self.scene.margin() + CLEARANCE_BUFFER;
        let rows: Vec<DistanceRow> =
            self.scene.distance_jacobians_at_minima(&self.chain, q, margin + self.influence)?;
        Ok(rows.into_iter().map(|r| (r.gradient, -self.gain * (r.pair.distance - margin))).collect())
    }
}

/// The pair nearest to an obstacle at `q` on `model`'s own chain (its coordinates).
pub(crate) fn nearest<K: Kinematics>(model: &K, scene: &Scene, q: &[f64]) -> Result<PairDistance<f64>, PlanError> {
    Ok(scene.nearest(chain_of(model)?, q)?)
}
