//! A closed-loop kinematic controller in the spirit of DQ Robotics' `DQ_ClassicQPController`:
//! each step is one clarabel QP
//!
//! ```text
//! minimise   1/2 |J dq - k e|^2 + 1/2 mu d |dq|^2,   k = min(1, gain dt)
//! subject to the coordinates' limits, the bending discs and wedges, the tendon travel,
//!            J_d dq >= -eta (d - margin) for every pair within the influence distance
//! ```
//!
//! and the rate is `dq / dt` (where the unconstrained minimiser already satisfies every
//! constraint, it is the QP's solution and clarabel is not called). A loop of steps drives
//! the tip to the target (position, pose or pointing) from any start within the limits that
//! keeps the scene's margin, or stops where an obstacle holds it and says so. The QP and its inequality rows are the IK's (`ik`).
//!
//! Owns [`ControlOptions`], [`Controller`] and its runs. May use: `ik`, `error` and the
//! models of `cc-robot`; the planner's detour around obstacles uses it.

use cc_robot::{InBendingVector, Kinematics, Scene, wrap_angle};

use crate::error::PlanError;
use crate::ik::{IkTarget, Problem, SceneConstraint, StepSolver, StopReason, chain_of, check_start, check_start_clear};

/// Settings of a [`Controller`].
///
/// ```
/// let o = planners::ControlOptions::default();
/// assert_eq!((o.gain, o.dt, o.tolerance), (20.0, 0.01, 1e-3));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ControlOptions {
    /// The feedback gain (1/s): each step asks for `min(1, gain dt)` of the task error.
    pub gain: f64,
    /// The control period (s).
    pub dt: f64,
    /// The damping of the step, relative to the mean of `diag(J^T J)`.
    pub damping: f64,
    /// The position error (mm) at which the target counts as reached.
    pub tolerance: f64,
    /// The orientation error (rad) at which a pose or pointing target counts as reached.
    pub orientation_tolerance: f64,
    /// Obstacles the backbone keeps clear of by the scene's margin.
    pub scene: Option<Scene>,
    /// The gain `eta` in `(0, 1]` of the clearance inequality.
    pub clearance_gain: f64,
    /// Pairs within this distance (mm) of the margin add an inequality.
    pub influence: f64,
}

impl Default for ControlOptions {
    fn default() -> Self {
        Self {
            gain: 20.0,
            dt: 0.01,
            damping: 1e-3,
            tolerance: 1e-3,
            orientation_tolerance: 1e-4,
            scene: None,
            clearance_gain: crate::ik::DEFAULT_CLEARANCE_GAIN,
            influence: crate::ik::DEFAULT_INFLUENCE,
        }
    }
}

impl ControlOptions {
    fn validate(&self) -> Result<(), PlanError> {
        let bad = |name, message: String| Err(PlanError::InvalidOption { name, message });
        for (name, v, unit) in [
            ("gain", self.gain, "1/s"),
            ("dt", self.dt, "s"),
            ("damping", self.damping, "(relative)"),
            ("tolerance", self.tolerance, "mm"),
            ("orientation tolerance", self.orientation_tolerance, "rad"),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return bad(name, format!("must be a positive number {unit}, got {v}"));
            }
        }
        Ok(())
    }
}

/// One state of a closed-loop run.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlState {
    /// The configuration (model coordinates).
    pub q: Vec<f64>,
    /// The tip position (mm).
    pub position: [f64; 3],
    /// The smallest distance (mm) of a sample point to an obstacle (with a scene).
    pub min_clearance: Option<f64>,
}

/// A closed-loop run: the states from the start, and why it stopped.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlRun {
    /// Every state, the start first.
    pub states: Vec<ControlState>,
    /// `Converged` (the target reached, every limit and the margin kept), `Obstructed` (an
    /// obstacle holds the tip: no more progress with a sample point on the margin),
    /// `LimitsActive` or `Stalled` (no more progress), `MaxIterations` (the steps ran out).
    pub stop: StopReason,
    /// With a scene: the pair nearest to an obstacle at the last state.
    pub nearest: Option<cc_robot::PairDistance<f64>>,
}

/// The resolved-rate controller of one model and target.
///
/// ```
/// use cc_robot::presets;
/// use planners::{ControlOptions, Controller, IkTarget, StopReason};
/// let robot = presets::paper_robot();
/// let options = ControlOptions::default();
/// let mut c = Controller::new(&robot, IkTarget::position(presets::PAPER_P2), &options).unwrap();
/// let run = c.run(&[0.0; 4], 400).unwrap();
/// assert_eq!(run.stop, StopReason::Converged);
/// ```
pub struct Controller<'a, K> {
    model: &'a K,
    uv: Option<InBendingVector<'a, K>>,
    target: IkTarget,
    options: &'a ControlOptions,
    scene: Option<SceneConstraint<'a>>,
    qp: StepSolver,
}

impl<'a, K: Kinematics> Controller<'a, K> {
    /// A controller of `model` towards `target`.
    ///
    /// Errors: an invalid target or options; a scene on a model without a backbone.
    ///
    /// ```
    /// use planners::{ControlOptions, Controller, IkTarget};
    /// let bad = ControlOptions { dt: 0.0, ..ControlOptions::default() };
    /// assert!(Controller::new(&cc_robot::presets::paper_robot(), IkTarget::position([0.0; 3]), &bad).is_err());
    /// ```
    pub fn new(model: &'a K, target: IkTarget, options: &'a ControlOptions) -> Result<Self, PlanError> {
        target.validate()?;
        options.validate()?;
        let uv = if model.space().has_phi_delta() { InBendingVector::new(model) } else { None };
        let scene = match &options.scene {
            Some(scene) => Some(SceneConstraint::new(
                scene,
                chain_of(model)?,
                uv.is_some(),
                options.clearance_gain,
                options.influence,
            )?),
            None => None,
        };
        Ok(Self { model, uv, target, options, scene, qp: StepSolver::precise() })
    }

    /// The next configuration after one period from `q` (model coordinates), and the rate
    /// that takes `q` there in `dt` (a wrapped change for a `delta`).
    ///
    /// Errors: `q` of the wrong length, not finite, outside the limits or inside the margin.
    ///
    /// ```
    /// use cc_robot::presets;
    /// use planners::{ControlOptions, Controller, IkTarget};
    /// let robot = presets::paper_robot();
    /// let options = ControlOptions::default();
    /// let mut c = Controller::new(&robot, IkTarget::position(presets::PAPER_P2), &options).unwrap();
    /// let (next, rate) = c.step(&[0.0; 4]).unwrap();
    /// assert!(next[0] > 0.0 && rate[0] > 0.0);
    /// ```
    pub fn step(&mut self, q: &[f64]) -> Result<(Vec<f64>, Vec<f64>), PlanError> {
        check_start(self.model.space(), q)?;
        if let Some(scene) = &self.options.scene {
            check_start_clear(self.model, scene, q)?;
        }
        let next = match &self.uv {
            Some(uv) => {
                let inner = uv.from_model(q)?;
                let next = step_in(uv, &self.target, self.options, self.scene.as_ref(), &mut self.qp, &inner)?;
                uv.to_model(&next)?
            }
            None => step_in(self.model, &self.target, self.options, self.scene.as_ref(), &mut self.qp, q)?,
        };
        let deltas: Vec<bool> =
            self.model.space().kinds().iter().map(|k| k.role == cc_robot::CoordinateRole::Delta).collect();
        let rate = next
            .iter()
            .zip(q)
            .zip(deltas)
            .map(|((n, a), wraps)| if wraps { wrap_angle(n - a) } else { n - a } / self.options.dt)
            .collect();
        Ok((next, rate))
    }

    /// Runs at most `steps` periods from `q0` and stops when the target is reached or no step
    /// makes progress.
    ///
    /// Errors: those of [`step`](Self::step) for the start.
    ///
    /// ```
    /// use cc_robot::{Obstacle, Scene, presets};
    /// use planners::{ControlOptions, Controller, IkTarget, StopReason};
    /// let robot = presets::paper_robot();
    /// // a wall at x = 300 mm keeps the tip from P2 (x = 369.8 mm)
    /// let wall = Obstacle::half_space([300.0, 0.0, 0.0], [-1.0, 0.0, 0.0]).unwrap();
    /// let options = ControlOptions { scene: Some(Scene::new(vec![wall], 0.0).unwrap()), ..ControlOptions::default() };
    /// let mut c = Controller::new(&robot, IkTarget::position(presets::PAPER_P2), &options).unwrap();
    /// let run = c.run(&[0.0; 4], 400).unwrap();
    /// assert_eq!(run.stop, StopReason::Obstructed);
    /// assert!(run.states.iter().all(|s| s.min_clearance.unwrap() >= 0.0));
    /// ```
    pub fn run(&mut self, q0: &[f64], steps: usize) -> Result<ControlRun, PlanError> {
        let mut q = q0.to_vec();
        let mut states = vec![self.state(&q)?];
        let mut error = self.errors(&q)?;
        let mut idle = 0;
        let mut stop = StopReason::MaxIterations;
        for _ in 0..steps {
            if error.0 <= self.options.tolerance && error.1 <= self.options.orientation_tolerance {
                stop = StopReason::Converged;
                break;
            }
            let (next, _) = self.step(&q)?;
            let after = self.errors(&next)?;
            let moved = next.iter().zip(&q).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            q = next;
            states.push(self.state(&q)?);
            // no progress: the error stopped falling (by a millionth per step)
            idle = if error.0 + error.1 - (after.0 + after.1) <= 1e-6 * (error.0 + error.1) || moved < 1e-12 {
                idle + 1
            } else {
                0
            };
            error = after;
            if idle >= 5 {
                stop = StopReason::Stalled;
                break;
            }
        }
        if stop != StopReason::Converged
            && error.0 <= self.options.tolerance
            && error.1 <= self.options.orientation_tolerance
        {
            stop = StopReason::Converged;
        }
        let nearest = match &self.options.scene {
            Some(scene) => Some(crate::ik::nearest(self.model, scene, &q)?),
            None => None,
        };
        if stop != StopReason::Converged {
            if crate::ik::on_margin(self.options.scene.as_ref(), nearest.as_ref()) {
                stop = StopReason::Obstructed;
            } else if stop == StopReason::Stalled && self.model.space().on_limit(&q, crate::ik::ACTIVE_MARGIN) {
                stop = StopReason::LimitsActive;
            }
        }
        Ok(ControlRun { states, stop, nearest })
    }

    fn errors(&self, q: &[f64]) -> Result<(f64, f64), PlanError> {
        Ok(self.target.errors(&self.model.pose(q)?))
    }

    fn state(&self, q: &[f64]) -> Result<ControlState, PlanError> {
        let min_clearance = match &self.options.scene {
            Some(scene) => Some(crate::ik::nearest(self.model, scene, q)?.distance),
            None => None,
        };
        Ok(ControlState { q: q.to_vec(), position: self.model.position(q)?, min_clearance })
    }
}

/// One step in the solver's coordinates (`model` is the model itself or its `(u, v)` form).
fn step_in<M: Kinematics>(
    model: &M,
    target: &IkTarget,
    o: &ControlOptions,
    scene: Option<&SceneConstraint<'_>>,
    qp: &mut StepSolver,
    q: &[f64],
) -> Result<Vec<f64>, PlanError> {
    let p = Problem::new(model, target, o.tolerance, o.orientation_tolerance).with_scene(scene);
    let k = (o.gain * o.dt).min(1.0);
    let e = p.residual(q)?.map(|v| v * k);
    let dq = crate::ik::constrained_step(&p, q, &e, o.damping, qp, true)?;
    Ok(q.iter().zip(&dq).map(|(a, d)| a + d).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use cc_robot::{Obstacle, presets};

    /// Where the unconstrained minimiser satisfies every constraint, it is the QP's solution.
    #[test]
    fn the_shortcut_is_the_qps_solution_where_it_is_taken() {
        let robot = presets::paper_robot();
        let uv = InBendingVector::new(&robot).unwrap();
        let scene = Scene::new(vec![Obstacle::sphere([191.7373, 165.6157, 831.4509], 60.0).unwrap()], 2.0).unwrap();
        let chain = chain_of(&robot).unwrap();
        let constraint = SceneConstraint::new(&scene, chain, true, 0.5, 50.0).unwrap();
        let target = IkTarget::position(cc_robot::presets::PAPER_P2);
        let p = Problem::new(&uv, &target, 1e-6, 1e-6).with_scene(Some(&constraint));
        let mut compared = 0;
        for q in [[0.3, 0.2, 0.4, 0.1], [0.1, -0.2, 0.6, 0.5], [0.4, 0.4, 0.5, 0.5], [0.05, 0.0, 0.1, 0.02]] {
            let e = p.residual(&q).unwrap().map(|v| v * 0.2);
            let (mut a, mut b) = (StepSolver::precise(), StepSolver::precise());
            let fast = crate::ik::constrained_step(&p, &q, &e, 1e-3, &mut a, true).unwrap();
            let full = crate::ik::constrained_step(&p, &q, &e, 1e-3, &mut b, false).unwrap();
            if a.setups() == 0 {
                compared += 1; // the shortcut was taken
                let size = full.iter().map(|v| v.abs()).fold(0.0, f64::max);
                for (x, y) in fast.iter().zip(&full) {
                    assert!((x - y).abs() <= 1e-6 * size, "{fast:?} vs {full:?}");
                }
            }
        }
        assert!(compared >= 2, "the shortcut was taken {compared} times");
    }
}
