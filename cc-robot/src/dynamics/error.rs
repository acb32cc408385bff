//! What can go wrong in dynamics: a robot or scenario the simulation cannot take, or a time
//! step whose boundary-value problem did not converge.

use thiserror::Error;

use crate::statics::StaticsError;

/// An error of the dynamics.
///
/// ```
/// let e = cc_robot::dynamics::DynamicsError::Scenario { field: "dt".into(), problem: "must be a positive time (s), got 0".into() };
/// assert_eq!(e.to_string(), "scenario: dt must be a positive time (s), got 0");
/// ```
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum DynamicsError {
    /// A scenario value out of its range, named by its field.
    #[error("scenario: {field} {problem}")]
    Scenario {
        /// The field, as the scenario file spells it (`dt`, `loads[2].at`, ...).
        field: String,
        /// What is wrong and what is allowed.
        problem: String,
    },
    /// A scenario file that is not valid TOML or has a value of the wrong kind.
    #[error("scenario file: {problem}")]
    File {
        /// What is wrong.
        problem: String,
    },
    /// A command that is not a function of time.
    #[error("command: {problem}")]
    Command {
        /// What is wrong.
        problem: String,
    },
    /// A robot the dynamics does not model (each problem named).
    #[error("dynamics cannot model this robot: {}", problems.join("; "))]
    Unsupported {
        /// One sentence per unmet condition.
        problems: Vec<String>,
    },
    /// The robot's statics (its description, a tendon label, the initial equilibrium).
    #[error(transparent)]
    Statics(#[from] StaticsError),
    /// A time step whose shooting did not meet the tolerance: the simulation stops there.
    #[error(
        "the step to t = {t} s did not converge: scaled residual {residual:.3e} after {iterations} Newton iterations (tolerance {tolerance:e}); {advice}"
    )]
    StepNotConverged {
        /// The time of the step (s).
        t: f64,
        /// Newton iterations spent.
        iterations: usize,
        /// The smallest scaled residual reached.
        residual: f64,
        /// The tolerance.
        tolerance: f64,
        /// What may help: where the shooting amplifies rounding a millionfold or more along
        /// the rod (stiff, light rods at small time steps: bending grows like
        /// `exp((rho A c0^2 / (E I + c0 B_bt))^(1/4) s)`), a larger time step or damping;
        /// else a smaller time step or more nodes.
        advice: String,
    },
}
