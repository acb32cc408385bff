//! `continuum_dq.Obstacle`, `Scene` and `Nearest`: obstacles built in Python or read from a
//! scene file, and the pair of a configuration nearest to them.

use std::path::PathBuf;

use cc_robot::{Obstacle, PairDistance, Scene};
use pyo3::prelude::*;

use crate::arrays::{finite, fixed};
use crate::errors::{Failure, Outcome};

/// An obstacle: a sphere, a half-space, a capsule or a port (a wall with a round hole the
/// backbone must pass through). Lengths in mm.
#[pyclass(frozen, module = "continuum_dq", name = "Obstacle")]
#[derive(Debug, Clone, Copy)]
pub struct PyObstacle(pub Obstacle);

#[pymethods]
impl PyObstacle {
    /// A ball: every point within ``radius`` of ``center``.
    #[staticmethod]
    fn sphere(center: &Bound<'_, PyAny>, radius: f64) -> Outcome<Self> {
        Ok(Self(Obstacle::sphere(fixed::<3>(center, "center")?, radius)?))
    }

    /// Everything behind the plane through ``point``: the free side is where the unit
    /// ``normal`` points.
    #[staticmethod]
    fn half_space(point: &Bound<'_, PyAny>, normal: &Bound<'_, PyAny>) -> Outcome<Self> {
        Ok(Self(Obstacle::half_space(fixed::<3>(point, "point")?, fixed::<3>(normal, "normal")?)?))
    }

    /// Every point within ``radius`` of the segment from ``start`` to ``end``.
    #[staticmethod]
    fn capsule(start: &Bound<'_, PyAny>, end: &Bound<'_, PyAny>, radius: f64) -> Outcome<Self> {
        Ok(Self(Obstacle::capsule(fixed::<3>(start, "start")?, fixed::<3>(end, "end")?, radius)?))
    }

    /// A wall through ``center`` across the unit ``normal`` with a round hole of ``radius``.
    #[staticmethod]
    fn port(center: &Bound<'_, PyAny>, normal: &Bound<'_, PyAny>, radius: f64) -> Outcome<Self> {
        Ok(Self(Obstacle::port(fixed::<3>(center, "center")?, fixed::<3>(normal, "normal")?, radius)?))
    }

    /// ``"sphere"``, ``"half_space"``, ``"capsule"`` or ``"port"``.
    #[getter]
    fn kind(&self) -> &'static str {
        self.0.kind()
    }

    /// The signed distance (mm) of ``point`` to the obstacle: negative inside.
    fn signed_distance(&self, point: &Bound<'_, PyAny>) -> Outcome<f64> {
        Ok(self.0.signed_distance(fixed::<3>(point, "point")?))
    }

    fn __repr__(&self) -> String {
        format!("Obstacle.{:?}", self.0)
    }

    fn __eq__(&self, other: &Self) -> bool {
        self.0 == other.0
    }

    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
        let class = py.get_type::<Self>();
        let v = |a: [f64; 3]| a.to_vec();
        Ok(match self.0 {
            Obstacle::Sphere { center, radius } => {
                (class.getattr("sphere")?, (v(center), radius).into_pyobject(py)?.into_any())
            }
            Obstacle::HalfSpace { point, normal } => {
                (class.getattr("half_space")?, (v(point), v(normal)).into_pyobject(py)?.into_any())
            }
            Obstacle::Capsule { from, to, radius } => {
                (class.getattr("capsule")?, (v(from), v(to), radius).into_pyobject(py)?.into_any())
            }
            Obstacle::Port { center, normal, radius } => {
                (class.getattr("port")?, (v(center), v(normal), radius).into_pyobject(py)?.into_any())
            }
        })
    }
}

/// Obstacles and the margin (mm) every backbone point keeps from them, built from
/// ``Obstacle``s or read from a scene file (``cc-robot/scenes/*.toml``).
#[pyclass(frozen, module = "continuum_dq", name = "Scene")]
#[derive(Debug, Clone)]
pub struct PyScene(pub Scene);

#[pymethods]
impl PyScene {
    /// A scene of ``obstacles`` with ``margin`` (mm, at least 0) and, optionally, the sample
    /// points per section (the default follows the scene's smallest obstacle).
    #[new]
    #[pyo3(signature = (obstacles, margin = 0.0, points_per_section = None))]
    fn new(obstacles: Vec<PyRef<'_, PyObstacle>>, margin: f64, points_per_section: Option<i64>) -> Outcome<Self> {
        finite(&[margin], "margin")?;
        let scene = Scene::new(obstacles.iter().map(|o| o.0).collect(), margin)?;
        Ok(Self(match points_per_section {
            Some(n) => {
                let n = usize::try_from(n)
                    .map_err(|_| Failure::input("points_per_section", format!("must be a count, got {n}")))?;
                scene.with_points_per_section(n)?
            }
            None => scene,
        }))
    }

    /// A scene from a scene file (errors name the line).
    #[staticmethod]
    fn from_file(path: PathBuf) -> Outcome<Self> {
        Ok(Self(Scene::from_file(path)?))
    }

    /// A scene from the text of a scene file.
    #[staticmethod]
    fn from_toml(text: &str) -> Outcome<Self> {
        Ok(Self(Scene::from_toml(text)?))
    }

    /// The margin (mm).
    #[getter]
    fn margin(&self) -> f64 {
        self.0.margin()
    }

    /// The obstacles, in order (their index is ``Nearest.obstacle``).
    #[getter]
    fn obstacles(&self) -> Vec<PyObstacle> {
        self.0.obstacles().iter().copied().map(PyObstacle).collect()
    }

    /// The sample points per section, if the scene fixes them.
    #[getter]
    fn points_per_section(&self) -> Option<usize> {
        self.0.points_per_section()
    }

    fn __len__(&self) -> usize {
        self.0.obstacles().len()
    }

    fn __repr__(&self) -> String {
        format!("Scene({} obstacles, margin={} mm)", self.0.obstacles().len(), self.0.margin())
    }

    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, SceneArguments)> {
        Ok((py.get_type::<Self>().into_any(), (self.obstacles(), self.0.margin(), self.0.points_per_section())))
    }
}

/// `Scene(obstacles, margin, points_per_section)`'s arguments, for pickling.
type SceneArguments = (Vec<PyObstacle>, f64, Option<usize>);

/// `scene=` of a solve: a ``Scene``, or the path of a scene file.
pub fn scene_argument(value: Option<&Bound<'_, PyAny>>) -> Outcome<Option<Scene>> {
    let Some(value) = value else { return Ok(None) };
    if let Ok(scene) = value.cast::<PyScene>() {
        return Ok(Some(scene.get().0.clone()));
    }
    let path: PathBuf = value
        .extract()
        .map_err(|_| Failure::input("scene", "must be a continuum_dq.Scene or the path of a scene file"))?;
    Ok(Some(Scene::from_file(path)?))
}

/// The backbone point nearest to an obstacle: its signed distance (mm), the obstacle's index,
/// and where the point is.
#[pyclass(frozen, module = "continuum_dq", name = "Nearest")]
#[derive(Debug, Clone, Copy)]
pub struct Nearest {
    pair: PairDistance<f64>,
    margin: f64,
}

impl Nearest {
    /// The nearest pair of a scene with `margin`.
    pub fn new(pair: PairDistance<f64>, margin: f64) -> Self {
        Self { pair, margin }
    }
}

#[pymethods]
impl Nearest {
    /// The signed distance (mm): negative inside the obstacle.
    #[getter]
    fn distance(&self) -> f64 {
        self.pair.distance
    }

    /// The obstacle's index in the scene.
    #[getter]
    fn obstacle(&self) -> usize {
        self.pair.obstacle
    }

    /// ``"backbone"``, ``"tool"`` or ``"crossing"`` (the backbone between two samples).
    #[getter]
    fn point(&self) -> &'static str {
        self.pair.point.name()
    }

    /// The section (from 0) of the point.
    #[getter]
    fn section(&self) -> usize {
        self.pair.point.section_and_s().0
    }

    /// The arc fraction of the point in its section (1 for the tool).
    #[getter]
    fn s(&self) -> f64 {
        self.pair.point.section_and_s().1
    }

    /// Whether the distance keeps the scene's margin.
    #[getter]
    fn keeps_margin(&self) -> bool {
        self.pair.distance >= self.margin
    }

    fn __repr__(&self) -> String {
        format!(
            "Nearest(distance={:.6} mm, obstacle={}, point={:?}, section={}, s={:.4})",
            self.pair.distance,
            self.pair.obstacle,
            self.pair.point.name(),
            self.section(),
            self.s()
        )
    }
}
