//! What can go wrong in statics: a robot the models cannot describe, a bad load, or a solve
//! that did not converge.

use thiserror::Error;

/// An error of the statics models.
///
/// ```
/// let e = cc_robot::statics::StaticsError::TensionCount { expected: 6, got: 2 };
/// assert_eq!(e.to_string(), "the robot has 6 tendons, got 2 tensions");
/// ```
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum StaticsError {
    /// A robot the statics models do not describe: every unmet condition of
    /// [`Statics::new`](super::Statics::new), each naming its link or section.
    #[error("statics cannot model this robot: {}", problems.join("; "))]
    Unsupported {
        /// One sentence per unmet condition.
        problems: Vec<String>,
    },
    /// Tensions for the wrong number of tendons.
    #[error("the robot has {expected} tendons, got {got} tensions")]
    TensionCount {
        /// Tendons of the robot (in the order of `ccrobot tendons`).
        expected: usize,
        /// Tensions given.
        got: usize,
    },
    /// A tension given by a label the robot does not have, or given twice.
    #[error("{problem} tendon label `{label}`: the robot's tendons are {}", if known.is_empty() { "none".to_owned() } else { known.join(", ") })]
    TendonLabel {
        /// `unknown` or `repeated`.
        problem: &'static str,
        /// The label given.
        label: String,
        /// The robot's labels, in order.
        known: Vec<String>,
    },
    /// A negative or non-finite tension.
    #[error("tension {index} = {value} N: tensions must be finite and at least 0 N (a tendon cannot push)")]
    Tension {
        /// The tendon (from 1).
        index: usize,
        /// The value given.
        value: f64,
    },
    /// Displacements for the wrong number of tendons.
    #[error("the robot has {expected} tendons, got {got} displacements")]
    DisplacementCount {
        /// Tendons of the robot.
        expected: usize,
        /// Displacements given (one per tendon, `None` where the tension is given).
        got: usize,
    },
    /// A non-finite displacement.
    #[error("displacement of tendon {index} = {value} mm: displacements must be finite (mm, pull positive)")]
    Displacement {
        /// The tendon (from 1).
        index: usize,
        /// The value given.
        value: f64,
    },
    /// A tendon given both a tension and a displacement.
    #[error("tendon {index} is given both a tension and a displacement: drive each tendon by one of them")]
    DrivenTwice {
        /// The tendon (from 1).
        index: usize,
    },
    /// A point load outside the backbone.
    #[error("point load {index} at s = {s} mm is beyond the backbone: s must be in [0, {length}] mm")]
    LoadPosition {
        /// The load (from 1).
        index: usize,
        /// The arc length given (mm).
        s: f64,
        /// The backbone's length (mm).
        length: f64,
    },
    /// A station outside the backbone.
    #[error("station {index} at s = {s} mm is beyond the backbone: s must be in [0, {length}] mm")]
    StationPosition {
        /// The station (from 1).
        index: usize,
        /// The arc length given (mm).
        s: f64,
        /// The backbone's length (mm).
        length: f64,
    },
    /// Gravity on a section without a density.
    #[error("gravity needs the weight of every section, but section `{section}` has no `density` (kg/m^3)")]
    NoDensity {
        /// The section's name.
        section: String,
    },
    /// A load the constant-curvature model does not carry.
    #[error("the cc model carries tendon tensions and point wrenches, not {what}: use the cosserat model")]
    NotInModel {
        /// What the load has (`gravity`, `distributed loads`, `displacement-driven tendons`).
        what: &'static str,
    },
    /// A non-finite force, moment or gravity.
    #[error("the {what} must be finite, got {value:?}")]
    Load {
        /// What it is, with its unit (`tip force (N)`, `gravity (m/s^2)`, ...).
        what: &'static str,
        /// The value given.
        value: [f64; 3],
    },
    /// The equations were not solved to the tolerance: no shape is returned.
    #[error(
        "the {model} model did not converge after {iterations} Newton iterations: {}",
        shortfall(*residual, *reached, *tolerance)
    )]
    NotConverged {
        /// `cc` or `cosserat`.
        model: &'static str,
        /// Newton iterations spent, over all load steps.
        iterations: usize,
        /// The smallest scaled residual at the full load (infinite: no finite state).
        residual: f64,
        /// The largest fraction of the load that was solved (by continuation), in `[0, 1)`.
        reached: f64,
        /// The tolerance asked for.
        tolerance: f64,
    },
}

/// What a failed solve reached, for its message.
fn shortfall(residual: f64, reached: f64, tolerance: f64) -> String {
    let at_full = if residual.is_finite() {
        format!("the best scaled residual at the full load was {residual:.1e} (tolerance {tolerance:.0e})")
    } else {
        "the rod equations gave no finite state at the full load".to_owned()
    };
    format!("{at_full}; continuation solved {:.0}% of the load", 100.0 * reached)
}
