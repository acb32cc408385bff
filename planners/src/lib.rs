//! # planners
//!
//! What users do with a continuum-robot model: inverse kinematics ([`solve`]), the paper's
//! metaheuristic baselines, and quintic trajectory planning ([`trajectory`]). Every solver
//! works on any [`cc_robot::Kinematics`] model: the dual-quaternion chain, macro-declared
//! robots, and the DH and DH-Taylor baselines. The `ccrobot` command-line program is its own
//! package (`planners/cli`), so this library stays lean.
//!
//! ```
//! use cc_robot::presets;
//! use planners::{IkOptions, IkTarget, Solver, solve};
//! let robot = presets::paper_robot();
//! let r = solve(&robot, &IkTarget::position(presets::PAPER_P2), None, Solver::Qp, &IkOptions::default()).unwrap();
//! assert!(r.converged);
//! cc_robot::Kinematics::check_limits(&robot, &r.q).unwrap();
//! ```

// Lowest first: `error` and `rng` are leaves, `model` wraps the robot models, `ik` solves,
// `trajectory` plans with it (ARCHITECTURE.md; a test keeps imports pointing down).
pub mod calibration;
pub mod control;
mod error;
pub mod ik;
mod model;
mod rng;
pub mod trajectory;

pub use control::{ControlOptions, ControlRun, ControlState, Controller};
pub use error::PlanError;
pub use ik::{
    CLEARANCE_BUFFER, DEFAULT_CLEARANCE_GAIN, DEFAULT_INFLUENCE, IkOptions, IkResult, IkTarget, IkWorkspace, Solver,
    StopReason, solve,
};
pub use model::{AnyModel, ModelKind};
pub use rng::Rng;
