//! What users solve for: IK, plans and generated code, with their results as
//! Python objects of numpy arrays.

use cc_robot::{DEFAULT_TAYLOR_ORDER, Kinematics, Scene, codegen};
use dq_core::symbolic::Language;
use numpy::{PyArray1, PyArray2};
use planners::trajectory::{PlanOptions, Trajectory, plan_task_space};
use planners::{AnyModel, IkOptions, IkResult, IkTarget, ModelKind, Solver, solve};
use pyo3::prelude::*;

use crate::arrays::{array1, fixed};
use crate::dq::Dq;
use crate::errors::{Failure, Outcome};
use crate::robot::Robot;
use crate::scene::{Nearest, scene_argument};

/// The target of `ik` and `plan` from their keyword arguments.
pub(crate) struct Goal<'a, 'py> {
    pub target: Option<&'a Bound<'py, PyAny>>,
    pub orientation: Option<&'a Bound<'py, PyAny>>,
    pub direction: Option<&'a Bound<'py, PyAny>>,
    pub pose: Option<&'a Dq>,
    pub orientation_weight: f64,
}

impl Goal<'_, '_> {
    pub(crate) fn target(&self) -> Outcome<IkTarget> {
        let mut t = match (self.target, self.pose) {
            (Some(_), Some(_)) => {
                return Err(Failure::input("target", "give a position target or a pose, not both"));
            }
            (None, Some(pose)) => IkTarget::pose(&pose.0),
            (Some(p), None) => IkTarget::position(fixed::<3>(p, "target")?),
            (None, None) => return Err(Failure::input("target", "needed: a position (x, y, z) in mm, or pose=DQ")),
        };
        if let Some(o) = self.orientation {
            t.orientation = Some(crate::dq::unit_quaternion(o, "orientation")?);
        }
        if let Some(d) = self.direction {
            if t.orientation.is_some() {
                return Err(Failure::input("direction", "a pointing target has no orientation: give one or the other"));
            }
            t = IkTarget::pointing(t.position, fixed::<3>(d, "direction")?)?;
        }
        t.orientation_weight = self.orientation_weight;
        t.validate()?;
        Ok(t)
    }
}

fn model(chain: &cc_robot::Chain, name: &str) -> Outcome<AnyModel> {
    let kind =
        ModelKind::parse(name).ok_or_else(|| Failure::unknown("model", name, "\"dq\", \"dh\" or \"dh-taylor\""))?;
    Ok(AnyModel::new(chain, kind, DEFAULT_TAYLOR_ORDER)?)
}

/// The outcome of an IK solve (``Robot.ik``).
#[pyclass(frozen, module = "continuum_dq", name = "IkResult")]
#[derive(Debug, Clone)]
pub struct IkOutcome {
    result: IkResult,
    /// The scene's margin (mm; 0 without a scene), for `nearest`.
    margin: f64,
}

#[pymethods]
impl IkOutcome {
    /// The configuration, shape (n,).
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, &self.result.q)
    }

    /// With a scene: the backbone point nearest to an obstacle at ``q`` (``None`` without).
    #[getter]
    fn nearest(&self) -> Option<Nearest> {
        self.result.nearest.map(|n| Nearest::new(n, self.margin))
    }
    /// Whether every tolerance is met and ``q`` is inside every limit.
    #[getter]
    fn converged(&self) -> bool {
        self.result.converged
    }
    /// Why the solve stopped: ``converged``, ``stalled``, ``max_iterations``,
    /// ``limits_active`` or ``obstructed``.
    #[getter]
    fn stop(&self) -> &'static str {
        self.result.stop.name()
    }
    /// Iterations (generations for GA, steps for SA).
    #[getter]
    fn iterations(&self) -> usize {
        self.result.iterations
    }
    /// The tip position reached (mm), shape (3,).
    #[getter]
    fn position<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, &self.result.position)
    }
    /// The tip pose reached.
    #[getter]
    fn pose(&self) -> Dq {
        Dq(self.result.pose)
    }
    /// Distance from the target position (mm).
    #[getter]
    fn position_error(&self) -> f64 {
        self.result.position_error
    }
    /// Angle from the target orientation or direction (rad; 0 for position targets).
    #[getter]
    fn orientation_error(&self) -> f64 {
        self.result.orientation_error
    }
    /// Whether ``q`` is inside every limit.
    #[getter]
    fn within_limits(&self) -> bool {
        self.result.within_limits()
    }
    /// The first limit ``q`` breaks, as a sentence, or ``None``.
    #[getter]
    fn violation(&self) -> Option<String> {
        self.result.violation.as_ref().map(ToString::to_string)
    }
    /// The solver: ``pinv``, ``dls``, ``qp``, ``ga``, ``sa`` or ``pso``.
    #[getter]
    fn solver(&self) -> &'static str {
        self.result.solver.name()
    }
    /// Wall time of the solve (s).
    #[getter]
    fn time_s(&self) -> f64 {
        self.result.time.as_secs_f64()
    }
    fn __repr__(&self) -> String {
        let r = &self.result;
        format!(
            "IkResult(converged={}, stop={:?}, iterations={}, position_error={:e})",
            if r.converged { "True" } else { "False" },
            r.stop.name(),
            r.iterations,
            r.position_error
        )
    }
}

/// A planned trajectory (``Robot.plan``): every point's time, configuration, rates and
/// tendons as arrays, one row per point.
#[pyclass(frozen, module = "continuum_dq", name = "Plan")]
#[derive(Debug, Clone)]
pub struct Plan {
    trajectory: Trajectory,
}

impl Plan {
    fn rows<'py>(
        &self,
        py: Python<'py>,
        f: impl Fn(&planners::trajectory::TrajectoryPoint) -> &[f64],
    ) -> Bound<'py, PyArray2<f64>> {
        let points = &self.trajectory.points;
        let width = points.first().map_or(0, |p| f(p).len());
        PyArray2::from_owned_array(
            py,
            numpy::ndarray::Array2::from_shape_fn((points.len(), width), |(i, j)| f(&points[i])[j]),
        )
    }
}

#[pymethods]
impl Plan {
    /// Times (s), shape (N,).
    #[getter]
    fn t<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let t: Vec<f64> = self.trajectory.points.iter().map(|p| p.t).collect();
        array1(py, &t)
    }
    /// Configurations, shape (N, n).
    #[getter]
    fn q<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.rows(py, |p| &p.q)
    }
    /// Coordinate rates (per s), shape (N, n).
    #[getter]
    fn qd<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.rows(py, |p| &p.qd)
    }
    /// Coordinate accelerations (per s^2), shape (N, n).
    #[getter]
    fn qdd<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.rows(py, |p| &p.qdd)
    }
    /// Tendon shortenings (mm), shape (N, m), columns in the order of ``tendon_labels``.
    #[getter]
    fn tendons<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.rows(py, |p| &p.tendons)
    }
    /// Their rates (mm/s), shape (N, m), exact.
    #[getter]
    fn tendons_d<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.rows(py, |p| &p.tendons_d)
    }
    /// Their accelerations (mm/s^2), shape (N, m), exact.
    #[getter]
    fn tendons_dd<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.rows(py, |p| &p.tendons_dd)
    }
    /// The tip position each configuration reaches (mm), shape (N, 3).
    #[getter]
    fn position<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.rows(py, |p| &p.reached)
    }
    /// The planned tip position (mm), shape (N, 3).
    #[getter]
    fn planned<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.rows(py, |p| &p.planned)
    }
    /// ``|planned - position|`` (mm), shape (N,).
    #[getter]
    fn error<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let e: Vec<f64> = self.trajectory.points.iter().map(|p| p.error).collect();
        array1(py, &e)
    }
    /// Whether every point's IK converged (every point is always within the limits).
    #[getter]
    fn converged(&self) -> bool {
        self.trajectory.converged
    }
    /// Where and why the plan could not follow its path, or ``None``.
    #[getter]
    fn failure(&self) -> Option<String> {
        self.trajectory.failure.as_ref().map(ToString::to_string)
    }
    /// The coordinates' labels.
    #[getter]
    fn labels(&self) -> Vec<String> {
        self.trajectory.labels.clone()
    }
    /// The tendons' labels.
    #[getter]
    fn tendon_labels(&self) -> Vec<String> {
        self.trajectory.tendon_labels.clone()
    }
    /// The largest tracking error (mm).
    #[getter]
    fn max_error(&self) -> f64 {
        self.trajectory.max_error()
    }
    fn __len__(&self) -> usize {
        self.trajectory.points.len()
    }
    fn __repr__(&self) -> String {
        format!(
            "Plan(points={}, converged={}, max_error={:e})",
            self.trajectory.points.len(),
            if self.trajectory.converged { "True" } else { "False" },
            self.trajectory.max_error()
        )
    }
}

#[pymethods]
impl Robot {
    /// Inverse kinematics to a position ``target`` (x, y, z in mm), optionally with an
    /// ``orientation`` (unit quaternion w, x, y, z, scalar first, or a scipy ``Rotation``) or a
    /// pointing ``direction`` of the tool's z axis, or to a ``pose`` (a unit ``DQ``).
    ///
    /// - ``solver``: ``qp`` (limits and a scene kept; default), ``pinv``, ``dls`` (neither
    ///   knows the limits), ``ga``, ``sa``, ``pso`` (seeded by ``seed``);
    /// - ``model``: ``dq`` (exact everywhere), ``dh``, ``dh-taylor`` (the paper's baselines);
    /// - ``q0``: the start (default: straight); ``tolerance`` (mm) and ``max_iterations``
    ///   override the solver's defaults; ``orientation_weight`` (mm per rad) prices the
    ///   orientation error against the position's;
    /// - ``scene``: a ``Scene`` or a scene file's path, whose margin the ``qp`` solver keeps
    ///   (``IkResult.nearest`` then names the nearest obstacle).
    ///
    /// A target that is not reached is a result with ``converged`` false and the reason in
    /// ``stop``, not an exception.
    #[pyo3(signature = (target = None, *, orientation = None, direction = None, pose = None, solver = "qp",
        model = "dq", q0 = None, tolerance = None, max_iterations = None, seed = 1, orientation_weight = 100.0,
        scene = None))]
    #[allow(clippy::too_many_arguments)]
    fn ik(
        &self,
        py: Python<'_>,
        target: Option<&Bound<'_, PyAny>>,
        orientation: Option<&Bound<'_, PyAny>>,
        direction: Option<&Bound<'_, PyAny>>,
        pose: Option<PyRef<'_, Dq>>,
        solver: &str,
        model: &str,
        q0: Option<&Bound<'_, PyAny>>,
        tolerance: Option<f64>,
        max_iterations: Option<usize>,
        seed: u64,
        orientation_weight: f64,
        scene: Option<&Bound<'_, PyAny>>,
    ) -> Outcome<IkOutcome> {
        let goal = Goal { target, orientation, direction, pose: pose.as_deref(), orientation_weight };
        let t = goal.target()?;
        let s =
            Solver::parse(solver).ok_or_else(|| Failure::unknown("solver", solver, "pinv, dls, qp, ga, sa or pso"))?;
        let m = self::model(&self.chain, model)?;
        let q0 = q0.map(|q| self.sized(q, "q0")).transpose()?;
        let scene = scene_argument(scene)?;
        let margin = scene.as_ref().map_or(0.0, Scene::margin);
        let options = IkOptions { tolerance, max_iterations, seed, scene, ..IkOptions::default() };
        let result = py.detach(|| solve(&m, &t, q0.as_deref(), s, &options))?;
        Ok(IkOutcome { result, margin })
    }

    /// A quintic trajectory of ``steps`` points over ``duration`` s from ``q0`` (default:
    /// straight) to a target (the arguments of ``ik``), the tip on the straight line (or
    /// screw) between them to ``tolerance`` mm; with a ``scene`` (a ``Scene`` or a path) a
    /// blocked line is replaced by a detour that keeps the margin. In (phi, delta)
    /// coordinates a section passing through straight has delta jump by pi (the motion is
    /// smooth in (u, v)); from the straight start the rates grow like t^(1/2).
    #[pyo3(signature = (target = None, *, orientation = None, direction = None, pose = None, q0 = None,
        steps = 50, duration = 1.0, tolerance = 1e-6, model = "dq", orientation_weight = 100.0, scene = None))]
    #[allow(clippy::too_many_arguments)]
    fn plan(
        &self,
        py: Python<'_>,
        target: Option<&Bound<'_, PyAny>>,
        orientation: Option<&Bound<'_, PyAny>>,
        direction: Option<&Bound<'_, PyAny>>,
        pose: Option<PyRef<'_, Dq>>,
        q0: Option<&Bound<'_, PyAny>>,
        steps: usize,
        duration: f64,
        tolerance: f64,
        model: &str,
        orientation_weight: f64,
        scene: Option<&Bound<'_, PyAny>>,
    ) -> Outcome<Plan> {
        let goal = Goal { target, orientation, direction, pose: pose.as_deref(), orientation_weight };
        let t = goal.target()?;
        let m = self::model(&self.chain, model)?;
        let q0 = q0.map(|q| self.sized(q, "q0")).transpose()?;
        let options =
            PlanOptions { steps, duration, tolerance, scene: scene_argument(scene)?, ..PlanOptions::default() };
        let trajectory = py.detach(|| plan_task_space(&m, q0.as_deref(), &t, &options))?;
        Ok(Plan { trajectory })
    }

    /// The tip pose (``what="fk"``), the geometric Jacobian (``"jacobian"``) or both
    /// (``"all"``) as straight-line source code in ``lang`` (``rust``, ``c``, ``js`` or ``latex``):
    /// what ``ccrobot codegen`` prints; functions ``NAME_fk``, ``NAME_jacobian``.
    #[pyo3(signature = (lang, what = "all", name = None))]
    fn codegen(&self, lang: &str, what: &str, name: Option<&str>) -> Outcome<String> {
        let language = Language::parse(lang)
            .ok_or_else(|| Failure::unknown("lang", lang, "\"rust\", \"c\", \"js\" or \"latex\""))?;
        let generated = codegen::Generated::parse(what)
            .ok_or_else(|| Failure::unknown("what", what, "\"fk\", \"jacobian\" or \"all\""))?;
        let prefix = codegen::identifier(name.unwrap_or(self.chain.name()));
        let header = format!(
            "generated by continuum_dq (Robot.codegen({lang:?}, {what:?})) from the robot {:?} ({} coordinates: {})",
            self.chain.name(),
            self.chain.dof(),
            self.chain.space().labels().join(", ")
        );
        Ok(codegen::source(&self.chain, &prefix, language, generated, &header)?)
    }
}
