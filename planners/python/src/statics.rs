//! ``Robot.statics``: the shape of a robot under tendon tensions or displacements, gravity,
//! and point wrenches, and its result class.

use std::time::Instant;

use cc_robot::statics::{Load, LoadFrame, PointLoad, Shape, Statics, StaticsModel, StaticsOptions, Station};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::{array1, array2, fixed, vector};
use crate::dq::Dq;
use crate::errors::{Failure, Outcome};
use crate::robot::Robot;

/// The shape of a robot under a load (``Robot.statics``).
#[pyclass(frozen, module = "continuum_dq", name = "StaticsResult")]
#[derive(Debug, Clone)]
pub struct StaticsResult {
    shape: Shape,
    labels: Vec<String>,
    time_s: f64,
}

#[pymethods]
impl StaticsResult {
    /// ``cc`` (constant curvature) or ``cosserat``.
    #[getter]
    fn model(&self) -> &'static str {
        self.shape.model.name()
    }
    /// Every disk's frame (base to tip) as ``vec8`` rows, shape (k, 8).
    #[getter]
    fn disks<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let rows: Vec<[f64; 8]> = self.shape.disks.iter().map(|d| d.to_array()).collect();
        array2(py, &rows)
    }
    /// Every disk's position (mm), shape (k, 3).
    #[getter]
    fn disk_positions<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        array2(py, &self.shape.disk_positions())
    }
    /// The tip pose.
    #[getter]
    fn tip(&self) -> Dq {
        Dq(self.shape.tip)
    }
    /// The tip position (mm), shape (3,).
    #[getter]
    fn tip_position<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, &self.shape.tip_position())
    }
    /// The constant-curvature configuration (the ``cc`` model), or ``None``.
    #[getter]
    fn configuration<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.shape.configuration.as_ref().map(|q| array1(py, q))
    }
    /// The force on the base (N), or ``None`` (the ``cc`` model).
    #[getter]
    fn base_force<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.shape.base_force.map(|f| array1(py, &f))
    }
    /// The moment on the base (N mm), or ``None`` (the ``cc`` model).
    #[getter]
    fn base_moment<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.shape.base_moment.map(|m| array1(py, &m))
    }
    /// Newton iterations, over every load step.
    #[getter]
    fn iterations(&self) -> usize {
        self.shape.iterations
    }
    /// The scaled residual of the solution.
    #[getter]
    fn residual(&self) -> f64 {
        self.shape.residual
    }
    /// Every tendon's tension (N) in the order of ``tendon_labels``: given, or solved for a
    /// tendon driven by displacement, shape (n,).
    #[getter]
    fn tensions<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, &self.shape.tensions)
    }
    /// The labels of the displacement-driven tendons that went slack (tension 0).
    #[getter]
    fn slack(&self) -> Vec<String> {
        self.shape.slack.iter().map(|(i, _)| self.labels[*i].clone()).collect()
    }
    /// The arc lengths of the stations asked for (mm), shape (k,).
    #[getter]
    fn station_arcs<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let arcs: Vec<f64> = self.shape.stations.iter().map(|s| s.s).collect();
        array1(py, &arcs)
    }
    /// The backbone's position (mm, base frame) at each station, shape (k, 3).
    #[getter]
    fn station_positions<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let rows: Vec<[f64; 3]> = self.shape.stations.iter().map(Station::position).collect();
        array2(py, &rows)
    }
    /// The backbone's rotation (unit quaternion ``w, x, y, z``) at each station, shape (k, 4).
    #[getter]
    fn station_rotations<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let rows: Vec<[f64; 4]> = self.shape.stations.iter().map(Station::rotation).collect();
        array2(py, &rows)
    }
    /// Wall time of the solve (s).
    #[getter]
    fn time_s(&self) -> f64 {
        self.time_s
    }
    fn __repr__(&self) -> String {
        let p = self.shape.tip_position();
        format!("StaticsResult(model={:?}, tip_position=[{}, {}, {}])", self.shape.model.name(), p[0], p[1], p[2])
    }
}

/// `{label: value}` pairs of a dict argument.
fn labelled(dict: &Bound<'_, PyDict>, what: &str) -> Outcome<Vec<(String, f64)>> {
    dict.iter()
        .map(|(k, v)| Ok((k.extract::<String>()?, v.extract::<f64>()?)))
        .collect::<PyResult<_>>()
        .map_err(|_| Failure::shape(what, "a dict needs str labels and float values"))
}

/// One point load: ``(s, force, moment)`` or ``(s, force, moment, frame)``.
fn point_load(item: &Bound<'_, PyAny>) -> Outcome<PointLoad> {
    let parts: Vec<Bound<'_, PyAny>> = item
        .try_iter()
        .and_then(|it| it.collect::<PyResult<_>>())
        .map_err(|_| Failure::shape("loads", "each load is a tuple (s, force, moment[, frame])"))?;
    if !(3..=4).contains(&parts.len()) {
        return Err(Failure::shape(
            "loads",
            format!("each load is (s, force, moment[, frame]), got {} items", parts.len()),
        ));
    }
    let s = parts[0].extract::<f64>().map_err(|_| Failure::shape("loads", "s (mm) must be a float"))?;
    let force = fixed::<3>(&parts[1], "loads force")?;
    let moment = fixed::<3>(&parts[2], "loads moment")?;
    let frame = match parts.get(3) {
        None => LoadFrame::Base,
        Some(f) => {
            let word =
                f.extract::<String>().map_err(|_| Failure::shape("loads", "frame must be \"base\" or \"body\""))?;
            LoadFrame::parse(&word).ok_or_else(|| Failure::unknown("frame", &word, "\"base\" or \"body\""))?
        }
    };
    Ok(PointLoad::new(s, force, moment).in_frame(frame))
}

#[pymethods]
impl Robot {
    /// The shape under a load, by the ``cosserat`` rod model or the ``cc``
    /// (constant-curvature) one: tendon ``tensions`` (N, at least 0: one per tendon in the
    /// order of ``tendon_labels``, or a dict ``{label: tension}`` with the others 0; none: all
    /// 0), ``displacements`` (a dict ``{label: mm}``, pull positive: those tendons' tensions
    /// are solved for, and a tendon that would have to push goes slack), a tip load
    /// (``tip_force`` in N, ``tip_moment`` in N mm, base frame), ``gravity`` (m/s^2, base
    /// frame; every section needs a ``density``), point ``loads`` as tuples ``(s, force,
    /// moment, frame)`` (s in mm from the base, N, N mm, frame ``"base"`` or ``"body"``,
    /// default base), ``distributed`` (force per length N/mm and moment per length N mm/mm
    /// over the backbone, base frame: six numbers), and ``stations`` (arc lengths in mm where
    /// the result reports the backbone). The robot needs mechanics (Young's modulus, backbone radius, disks). Raises
    /// ``ConvergenceError`` if the solve does not converge.
    #[pyo3(signature = (tensions = None, tip_force = None, tip_moment = None, model = "cosserat", *, gravity = None,
        loads = None, displacements = None, stations = None, distributed = None))]
    #[allow(clippy::too_many_arguments)] // Python keywords, each optional
    fn statics(
        &self,
        py: Python<'_>,
        tensions: Option<&Bound<'_, PyAny>>,
        tip_force: Option<&Bound<'_, PyAny>>,
        tip_moment: Option<&Bound<'_, PyAny>>,
        model: &str,
        gravity: Option<&Bound<'_, PyAny>>,
        loads: Option<&Bound<'_, PyAny>>,
        displacements: Option<&Bound<'_, PyDict>>,
        stations: Option<&Bound<'_, PyAny>>,
        distributed: Option<&Bound<'_, PyAny>>,
    ) -> Outcome<StaticsResult> {
        let kind =
            StaticsModel::parse(model).ok_or_else(|| Failure::unknown("model", model, "\"cc\" or \"cosserat\""))?;
        let statics = Statics::new(&self.chain)?;
        let tensions = match tensions {
            None => vec![0.0; statics.tendons()],
            Some(t) => match t.cast::<PyDict>() {
                Ok(dict) => {
                    let named = labelled(dict, "tensions")?;
                    let named: Vec<(&str, f64)> = named.iter().map(|(k, v)| (k.as_str(), *v)).collect();
                    statics.tensions_by_label(&named)?
                }
                Err(_) => vector(t, "tensions")?,
            },
        };
        let three = |v: Option<&Bound<'_, PyAny>>, what: &str| v.map(|v| fixed::<3>(v, what)).transpose();
        let mut load = Load::tensions(tensions)
            .with_tip_force(three(tip_force, "tip_force")?.unwrap_or_default())
            .with_tip_moment(three(tip_moment, "tip_moment")?.unwrap_or_default())
            .with_gravity(three(gravity, "gravity")?.unwrap_or_default());
        if let Some(d) = distributed {
            let v = fixed::<6>(d, "distributed")?;
            load = load.with_distributed([v[0], v[1], v[2]], [v[3], v[4], v[5]]);
        }
        if let Some(loads) = loads {
            let items: Vec<Bound<'_, PyAny>> = loads
                .try_iter()
                .and_then(|it| it.collect::<PyResult<_>>())
                .map_err(|_| Failure::shape("loads", "a list of tuples (s, force, moment[, frame])"))?;
            for item in &items {
                load = load.with_point_load(point_load(item)?);
            }
        }
        if let Some(dict) = displacements {
            let named = labelled(dict, "displacements")?;
            let named: Vec<(&str, f64)> = named.iter().map(|(k, v)| (k.as_str(), *v)).collect();
            let driven = statics.displacements_by_label(&named)?;
            load = load.try_with_displacements(driven)?;
        }
        load.check(statics.tendons(), statics.length())?;
        let stations = stations.map(|s| vector(s, "stations")).transpose()?.unwrap_or_default();
        let labels = statics.tendon_labels();
        let started = Instant::now();
        let shape = py.detach(|| statics.solve_with_stations(&load, kind, &StaticsOptions::default(), &stations))?;
        Ok(StaticsResult { shape, labels, time_s: started.elapsed().as_secs_f64() })
    }
}
