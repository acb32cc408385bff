//! `continuum_dq.Controller` and `ControlRun`: the closed-loop QP controller (one clarabel QP
//! per period, the limits and a scene's margin kept), stepped or run from Python.

use cc_robot::Kinematics;
use numpy::{PyArray1, PyArray2};
use planners::{ControlOptions, ControlRun as Run, Controller as RustController, IkTarget};
use pyo3::prelude::*;

use crate::arrays::{array1, array2};
use crate::dq::Dq;
use crate::errors::{Failure, Outcome};
use crate::robot::Robot;
use crate::scene::{Nearest, scene_argument};
use crate::solve::Goal;

type Vector<'py> = Bound<'py, PyArray1<f64>>;

/// A resolved-rate controller of a robot towards a target: each period of ``dt`` s one QP
/// asks for ``min(1, gain dt)`` of the task error, inside every limit and, with a scene,
/// outside the margin.
#[pyclass(frozen, module = "continuum_dq", name = "Controller")]
#[derive(Debug, Clone)]
pub struct Controller {
    robot: Robot,
    target: IkTarget,
    options: ControlOptions,
}

#[pymethods]
impl Controller {
    /// A controller of ``robot`` towards ``target`` (the arguments of ``Robot.ik``: a position
    /// in mm, with an ``orientation`` or a ``direction``, or a ``pose``), with the feedback
    /// ``gain`` (1/s), the period ``dt`` (s), the ``tolerance`` (mm) at which the target counts
    /// as reached, and a ``scene`` (a ``Scene`` or a scene file's path).
    #[new]
    #[pyo3(signature = (robot, target = None, *, orientation = None, direction = None, pose = None, gain = 20.0,
        dt = 0.01, tolerance = 1e-3, orientation_weight = 100.0, scene = None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        robot: PyRef<'_, Robot>,
        target: Option<&Bound<'_, PyAny>>,
        orientation: Option<&Bound<'_, PyAny>>,
        direction: Option<&Bound<'_, PyAny>>,
        pose: Option<PyRef<'_, Dq>>,
        gain: f64,
        dt: f64,
        tolerance: f64,
        orientation_weight: f64,
        scene: Option<&Bound<'_, PyAny>>,
    ) -> Outcome<Self> {
        let goal = Goal { target, orientation, direction, pose: pose.as_deref(), orientation_weight };
        let target = goal.target()?;
        let options =
            ControlOptions { gain, dt, tolerance, scene: scene_argument(scene)?, ..ControlOptions::default() };
        // the options' and the scene's checks, once, here
        RustController::new(&robot.chain, target.clone(), &options)?;
        Ok(Self { robot: robot.clone(), target, options })
    }

    /// One period from ``q``: the next configuration and the rate that takes ``q`` there in
    /// ``dt`` (both shape (n,)).
    fn step<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> Outcome<(Vector<'py>, Vector<'py>)> {
        let q = self.robot.configuration(q)?;
        let mut controller = RustController::new(&self.robot.chain, self.target.clone(), &self.options)?;
        let (next, rate) = py.detach(|| controller.step(&q))?;
        Ok((array1(py, &next), array1(py, &rate)))
    }

    /// At most ``steps`` periods from ``q0`` (default: straight), stopping when the target is
    /// reached or no period makes progress.
    #[pyo3(signature = (q0 = None, steps = 500))]
    fn run(&self, py: Python<'_>, q0: Option<&Bound<'_, PyAny>>, steps: i64) -> Outcome<ControlRun> {
        let steps = usize::try_from(steps)
            .map_err(|_| Failure::input("steps", format!("must be a count of periods, got {steps}")))?;
        let q0 = match q0 {
            Some(q) => self.robot.configuration(q)?,
            None => self.robot.chain.straight_configuration(),
        };
        let mut controller = RustController::new(&self.robot.chain, self.target.clone(), &self.options)?;
        let run = py.detach(|| controller.run(&q0, steps))?;
        let margin = self.options.scene.as_ref().map_or(0.0, cc_robot::Scene::margin);
        Ok(ControlRun { run, dt: self.options.dt, margin })
    }
}

/// A closed-loop run: every state from the start, and why it stopped.
#[pyclass(frozen, module = "continuum_dq", name = "ControlRun")]
#[derive(Debug, Clone)]
pub struct ControlRun {
    run: Run,
    dt: f64,
    margin: f64,
}

#[pymethods]
impl ControlRun {
    /// Every configuration, the start first, shape (N, n).
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let n = self.run.states.first().map_or(0, |s| s.q.len());
        let flat: Vec<f64> = self.run.states.iter().flat_map(|s| s.q.iter().copied()).collect();
        numpy::ndarray::Array2::from_shape_vec((self.run.states.len(), n), flat)
            .map(|a| PyArray2::from_owned_array(py, a))
            .unwrap_or_else(|_| PyArray2::zeros(py, [0, n], false))
    }

    /// Every tip position (mm), shape (N, 3).
    #[getter]
    fn positions<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let rows: Vec<[f64; 3]> = self.run.states.iter().map(|s| s.position).collect();
        array2(py, &rows)
    }

    /// The time of every state (s), shape (N,).
    #[getter]
    fn t<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        #[allow(clippy::cast_precision_loss)] // far fewer states than 2^53
        let t: Vec<f64> = (0..self.run.states.len()).map(|k| k as f64 * self.dt).collect();
        array1(py, &t)
    }

    /// With a scene: every state's smallest distance (mm) to an obstacle, shape (N,).
    #[getter]
    fn min_clearance<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        let values: Option<Vec<f64>> = self.run.states.iter().map(|s| s.min_clearance).collect();
        values.map(|v| array1(py, &v))
    }

    /// ``converged``, ``stalled``, ``limits_active``, ``obstructed`` or ``max_iterations``.
    #[getter]
    fn stop(&self) -> &'static str {
        self.run.stop.name()
    }

    /// Whether the target was reached, inside every limit and the margin.
    #[getter]
    fn converged(&self) -> bool {
        self.run.stop == planners::StopReason::Converged
    }

    /// With a scene: the pair nearest to an obstacle at the last state.
    #[getter]
    fn nearest(&self) -> Option<Nearest> {
        self.run.nearest.map(|n| Nearest::new(n, self.margin))
    }

    fn __len__(&self) -> usize {
        self.run.states.len()
    }

    fn __repr__(&self) -> String {
        format!("ControlRun({} states, stop={:?})", self.run.states.len(), self.run.stop.name())
    }
}
