//! Dynamics: tendon robots as Cosserat rods in time (Till, Aloi and Rucker, "Real-time
//! dynamics of soft and continuum robots based on Cosserat rod models", IJRR 2019).
//!
//! Units: mm, N, N mm, s; gravity m/s^2, densities kg/m^3; damping in SI as Till gives it
//! ([`Damping`]).
//!
//! The rod's equations ([`crate::statics`]' constitutive law, tendons and loads) gain the
//! cross-section's velocity `q` and angular velocity `w`, its mass per length `rho A` and
//! rotational inertia `rho J` from the section's density, Kelvin-Voigt damping `B_se`,
//! `B_bt` and air drag `C`. Time is discretised implicitly by BDF-alpha (`alpha` in
//! `[-0.5, 0]`, second order; 0 is BDF2, -0.5 the trapezoidal rule): each time derivative is `c0 x + x_h` with a history `x_h` of
//! earlier steps, so every step is a boundary-value problem in space, integrated from the
//! clamped base (`q = w = 0`) to the tip over the grid's nodes, by the classical RK4
//! ([`SpaceIntegrator::Rk4`], the default: every stage a column with its own time history;
//! fourth order in space, tested) or by explicit Euler ([`SpaceIntegrator::Euler`], first
//! order, as in Till's examples), and solved by shooting: Newton on the six base
//! strains and the tension of every displacement-driven tendon, with the exact Jacobian
//! from one pass on duals, warm-started from the previous step. Point loads are exact jumps
//! of the internal wrench; a displacement-driven tendon is taut or slack by the statics'
//! complementarity. The simulation starts from the static equilibrium in its own
//! discretisation, at rest; its first step is implicit Euler (a load let go at `t = 0`
//! accelerates the rod at once, which BDF-alpha's start at rest would lag by `O(dt)`).
//! Every snapshot carries the rod's mechanical [`Energy`].
//!
//! ```
//! use cc_robot::dynamics::{Command, Drive, Scenario, Simulation, TendonCommand};
//! let robot = cc_robot::Chain::from_toml(include_str!("../../robots/till_dynamics.toml")).unwrap();
//! let pull = Command::new(vec![(0.0, 0.0), (0.1, 5.0)]).unwrap();
//! let scenario = Scenario {
//!     duration: 0.2,
//!     dt: 0.05,
//!     nodes: 50,
//!     gravity: [-9.81, 0.0, 0.0],
//!     tendons: vec![TendonCommand { label: "l1.1".into(), drive: Drive::Displacement(pull) }],
//!     ..Default::default()
//! };
//! let mut sim = Simulation::new(&robot, &scenario).unwrap();
//! let states = sim.run().unwrap();
//! assert_eq!(states.len(), 5);
//! assert!(states[4].tensions[0] > states[0].tensions[0]); // pulled harder
//! ```

mod bdf;
mod command;
mod energy;
mod error;
mod grid;
mod model;
mod pde;
mod scenario;
mod scenario_file;
mod simulation;

pub use command::Command;
pub use energy::Energy;
pub use error::DynamicsError;
pub use grid::SpaceIntegrator;
pub use scenario::{Damping, Drive, HeldLoad, MAX_NODES, MAX_STEPS, Scenario, TendonCommand};
pub use scenario_file::{SCENARIO_KEYS, ScenarioFile};
pub use simulation::{Simulation, Snapshot};
