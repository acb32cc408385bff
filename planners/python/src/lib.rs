//! `continuum_dq._native`: the Python extension module of continuum-dq (pyo3 and numpy),
//! built by maturin. It is thin: every computation is the Rust library's, the same exact
//! models and the same errors (as the exceptions of `continuum_dq.errors`). The Python
//! package `continuum_dq` (`python/continuum_dq`) re-exports it, adds the presets and ships
//! the type stubs.
//!
//! - `dq`: the `DQ` class; `robot`: `Robot`, its description, coordinates and limits;
//! - `kinematics`: pose, Jacobians, frames, tendons; `batch`: many configurations at once;
//! - `solve`: IK, plans, statics and generated code, and their result classes;
//!   `simulate`: dynamics in time; `control`: the closed-loop controller;
//! - `scene`: obstacles, scenes and the nearest pair;
//! - `arrays`: numpy in and out, checked; `errors`: Rust errors as Python exceptions.

mod arrays;
mod batch;
mod calibrate;
mod control;
mod dq;
mod errors;
mod kinematics;
mod robot;
mod scene;
mod simulate;
mod solve;
mod statics;

use pyo3::prelude::*;

/// The native part of continuum_dq (import ``continuum_dq`` instead).
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<dq::Dq>()?;
    m.add_class::<robot::Robot>()?;
    m.add_class::<scene::PyObstacle>()?;
    m.add_class::<scene::PyScene>()?;
    m.add_class::<scene::Nearest>()?;
    m.add_class::<solve::IkOutcome>()?;
    m.add_class::<control::Controller>()?;
    m.add_class::<control::ControlRun>()?;
    m.add_class::<solve::Plan>()?;
    m.add_class::<statics::StaticsResult>()?;
    m.add_class::<simulate::SimulationResult>()?;
    m.add_class::<calibrate::CalibrationReport>()?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
