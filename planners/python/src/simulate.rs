//! ``Robot.simulate``: the robot in time under a scenario (Cosserat-rod dynamics), and its
//! result class.

use std::time::Instant;

use cc_robot::dynamics::{ScenarioFile, Simulation, Snapshot};
use numpy::{PyArray1, PyArray2, PyArray3, PyArrayMethods};
use pyo3::prelude::*;

use crate::arrays::{array1, array2};
use crate::errors::{Failure, Kind, Outcome};
use crate::robot::Robot;

/// The states of a simulation (``Robot.simulate``), the initial equilibrium first.
#[pyclass(frozen, module = "continuum_dq", name = "SimulationResult")]
#[derive(Debug, Clone)]
pub struct SimulationResult {
    states: Vec<Snapshot>,
    labels: Vec<String>,
    stations: Vec<f64>,
    wall_time_s: f64,
}

#[pymethods]
impl SimulationResult {
    /// The time of each state (s), shape (n,).
    #[getter]
    fn t<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let t: Vec<f64> = self.states.iter().map(|s| s.t).collect();
        array1(py, &t)
    }
    /// The tip's position at each state (mm, base frame), shape (n, 3).
    #[getter]
    fn tip_positions<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let rows: Vec<[f64; 3]> = self.states.iter().map(Snapshot::tip_position).collect();
        array2(py, &rows)
    }
    /// The scenario's stations (mm from the base), shape (k,).
    #[getter]
    fn station_arcs<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        array1(py, &self.stations)
    }
    /// Each station's position at each state (mm), shape (n, k, 3).
    #[getter]
    fn station_positions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let (n, k) = (self.states.len(), self.stations.len());
        let flat: Vec<f64> = self.states.iter().flat_map(|s| s.stations.iter().flat_map(|st| st.position())).collect();
        PyArray1::from_vec(py, flat).reshape([n, k, 3])
    }
    /// Each tendon's tension at each state (N, in the order of ``tendon_labels``), shape (n, m).
    #[getter]
    fn tensions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let (n, m) = (self.states.len(), self.labels.len());
        let flat: Vec<f64> = self.states.iter().flat_map(|s| s.tensions.iter().copied()).collect();
        PyArray1::from_vec(py, flat).reshape([n, m])
    }
    /// The rod's kinetic, strain and gravitational energy at each state (N mm), shape (n, 3).
    #[getter]
    fn energy<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let rows: Vec<[f64; 3]> =
            self.states.iter().map(|s| [s.energy.kinetic, s.energy.strain, s.energy.gravity]).collect();
        array2(py, &rows)
    }
    /// The tendons' labels.
    #[getter]
    fn tendon_labels(&self) -> Vec<String> {
        self.labels.clone()
    }
    /// Simulated time over wall time.
    #[getter]
    fn real_time_factor(&self) -> f64 {
        let simulated = self.states.last().map_or(0.0, |s| s.t);
        simulated / self.wall_time_s.max(f64::MIN_POSITIVE)
    }
    /// Wall time of the simulation (s).
    #[getter]
    fn wall_time_s(&self) -> f64 {
        self.wall_time_s
    }
    fn __len__(&self) -> usize {
        self.states.len()
    }
    fn __repr__(&self) -> String {
        let end = self.states.last().map_or(0.0, |s| s.t);
        format!("SimulationResult(states={}, t_end={end})", self.states.len())
    }
}

#[pymethods]
impl Robot {
    /// The robot in time under ``scenario``, the text of a scenario file (TOML: ``duration``
    /// s, ``dt`` s, ``nodes``, ``space`` ``"rk4"`` or ``"euler"``, ``alpha``, ``gravity``
    /// m/s^2, ``damping`` SI, ``stations`` mm, ``[[loads]]``, ``[[tendons]]``; see the book's
    /// dynamics chapter). A ``robot`` key in it is not used: the robot is this one, which
    /// needs mechanics and a ``density`` on every section. Raises ``InputError`` for a bad
    /// scenario and ``ConvergenceError`` when a step does not converge.
    fn simulate(&self, py: Python<'_>, scenario: &str) -> Outcome<SimulationResult> {
        let file = ScenarioFile::from_toml(scenario).map_err(|e| Failure::new(Kind::Input, e.to_string()))?;
        let started = Instant::now();
        let chain = self.chain.clone();
        let run = py.detach(move || {
            Simulation::new(&chain, &file.scenario).and_then(|mut s| {
                let labels = s.tendon_labels();
                s.run().map(|states| (states, labels, file.scenario.stations.clone()))
            })
        });
        let (states, labels, stations) = run?;
        Ok(SimulationResult { states, labels, stations, wall_time_s: started.elapsed().as_secs_f64() })
    }
}
