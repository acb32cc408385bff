//! Errors of the robot models.

use cc_description::DescriptionError;
use dq_core::DqError;
use thiserror::Error;

/// A value outside its limits: which quantity, its value and the allowed range.
///
/// ```
/// let v = cc_robot::LimitViolation { quantity: "phi1".into(), value: 2.0, min: 0.0, max: 1.5, unit: "rad" };
/// assert_eq!(v.to_string(), "phi1 = 2 rad is outside its limits [0, 1.5] rad");
/// ```
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{quantity} = {value} {unit} is outside its limits [{min}, {max}] {unit}")]
pub struct LimitViolation {
    /// The coordinate label (`phi1`, `L2`), `bending of section 1`, or `tendon 3 of section 2`.
    pub quantity: String,
    /// Its value.
    pub value: f64,
    /// The smallest allowed value.
    pub min: f64,
    /// The largest allowed value.
    pub max: f64,
    /// `rad` or `mm`.
    pub unit: &'static str,
}

/// What can be wrong with a robot description or with the input to a model.
///
/// ```
/// use cc_robot::{Kinematics, RobotError, presets};
/// let robot = presets::paper_robot();
/// let err = robot.position(&[0.1, 0.2]).unwrap_err();
/// assert!(matches!(err, RobotError::WrongDof { expected: 4, got: 2 }));
/// assert!(err.to_string().contains("4 coordinates"));
/// ```
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum RobotError {
    /// A configuration vector of the wrong length.
    #[error("expected {expected} coordinates, got {got}")]
    WrongDof {
        /// The number of coordinates the model or section has.
        expected: usize,
        /// The number given.
        got: usize,
    },
    /// An output buffer of the wrong size (columns of a Jacobian).
    #[error("the output needs {expected} columns, got {got}")]
    OutputSize {
        /// The size needed.
        expected: usize,
        /// The size given.
        got: usize,
    },
    /// A NaN or infinite input (or a non-finite derivative part of an AD input).
    #[error("{what} must be finite")]
    NonFinite {
        /// Which input, with its value where it has one (`q[2] = NaN`).
        what: String,
    },
    /// A description that breaks a rule (from the builders; files and the macro report
    /// the same errors with a line or a span).
    #[error(transparent)]
    Description(#[from] DescriptionError),
    /// A configuration outside the limits.
    #[error("{0}")]
    OutsideLimits(LimitViolation),
    /// Tendon shortenings for the wrong number of sections.
    #[error("expected tendon shortenings for {expected} sections, got {got}")]
    TendonSections {
        /// The robot's sections.
        expected: usize,
        /// The number given.
        got: usize,
    },
    /// The wrong number of tendon values for a section.
    #[error("section {section} has {expected} tendons, got {got} values")]
    TendonCount {
        /// The section (from 1).
        section: usize,
        /// Its number of tendons.
        expected: usize,
        /// The number given.
        got: usize,
    },
    /// A result too large to represent: its true value is finite but beyond `f64`.
    #[error("{quantity} is too large to represent (it overflows f64)")]
    Overflow {
        /// What overflowed (`the shortening of tendon 1 of section 2`).
        quantity: String,
    },
    /// A shortening that would leave a tendon with no length.
    #[error(
        "tendon {tendon} of section {section} is shortened by {} mm, but its rest length is {} mm: its length must stay positive",
        short_number(*shortening), short_number(*rest_length)
    )]
    TendonTooShort {
        /// The section (from 1).
        section: usize,
        /// The tendon (from 1).
        tendon: usize,
        /// The shortening asked for (mm).
        shortening: f64,
        /// The tendon's rest length (mm).
        rest_length: f64,
    },
    /// A robot file that breaks a rule of the description, at a line.
    #[error("{file}:{line}: {error}")]
    RobotFile {
        /// The file (or `<text>` for a string).
        file: String,
        /// The line (from 1) of the offending value.
        line: usize,
        /// The rule that was broken.
        #[source]
        error: DescriptionError,
    },
    /// A URDF file that cannot be imported, at a line.
    #[error("{file}:{line}: {message}")]
    Urdf {
        /// The file (or `<text>` for a string).
        file: String,
        /// The line (from 1) of the offending element.
        line: usize,
        /// What is wrong, and what is allowed.
        message: String,
    },
    /// A robot file that is not valid TOML.
    #[error("{file}: {source}")]
    Toml {
        /// The file (or `<text>`).
        file: String,
        /// The parser's error (with its line).
        #[source]
        source: toml::de::Error,
    },
    /// A robot file that cannot be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The path.
        path: String,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// An error of the algebra (a pose that is not a rigid motion, a zero quaternion).
    #[error(transparent)]
    Algebra(#[from] DqError),
    /// Code generation traced a model whose code branches on the value of a coordinate.
    #[error(transparent)]
    Symbolic(#[from] dq_core::symbolic::SymbolicError),
    /// A section index beyond the robot's sections.
    #[error("section {index} does not exist: {}", section_range(*sections))]
    SectionIndex {
        /// The index given (0-based).
        index: usize,
        /// The robot's number of sections.
        sections: usize,
    },
    /// An argument outside its allowed range (`points`: at least 1).
    #[error("{name}: {message}")]
    InvalidArgument {
        /// The argument.
        name: &'static str,
        /// What was wrong and what is allowed.
        message: String,
    },
    /// The model is not a chain of sections (the DH baselines), so it has no frames along
    /// the backbone.
    #[error("the {model} model has no frames along the backbone (it is not a chain of sections)")]
    NoBackbone {
        /// The model's name.
        model: String,
    },
    /// The model has no bending-vector form (the DH baselines exist only in `(phi, delta)`).
    #[error("the {model} model has no bending-vector (u, v) form")]
    NoBendingVectorForm {
        /// The model's name.
        model: String,
    },
}

/// Checks that every value is finite; `what` names the vector (`q`, `shortening of section 1`).
pub(crate) fn check_finite(q: &[f64], what: &str) -> Result<(), RobotError> {
    match q.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(RobotError::NonFinite { what: format!("{what}[{i}] = {}", q[i]) }),
        None => Ok(()),
    }
}

/// A number for a message: plain when moderate, in exponent form when huge or tiny.
fn short_number(x: f64) -> String {
    if x != 0.0 && !(1e-4..1e9).contains(&x.abs()) { format!("{x:e}") } else { format!("{x}") }
}

/// Checks the length and finiteness of a configuration (value and derivative parts): two
/// tests inlined into every forward kinematics call, the error built out of line.
#[inline(always)]
pub(crate) fn check_configuration<S: dq_core::Scalar>(q: &[S], dof: usize) -> Result<(), RobotError> {
    if q.len() == dof && S::all_finite(q) { Ok(()) } else { Err(configuration_error(q, dof)) }
}

/// The error of a configuration that [`check_configuration`] rejects.
#[cold]
#[inline(never)]
pub(crate) fn configuration_error<S: dq_core::Scalar>(q: &[S], dof: usize) -> RobotError {
    if q.len() != dof {
        return RobotError::WrongDof { expected: dof, got: q.len() };
    }
    match q.iter().position(|v| !v.is_finite()) {
        Some(i) if q[i].re().is_finite() => RobotError::NonFinite { what: format!("the derivative part of q[{i}]") },
        Some(i) => RobotError::NonFinite { what: format!("q[{i}] = {}", q[i].re()) },
        None => RobotError::NonFinite { what: "a value of q".into() },
    }
}

/// The sections a robot has, for [`RobotError::SectionIndex`].
fn section_range(sections: usize) -> String {
    match sections {
        0 => "the robot has no sections (only joints)".to_owned(),
        n => format!("the robot has {n} sections (indices 0 to {})", n - 1),
    }
}
