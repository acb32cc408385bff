//! Every Rust error as an exception of `continuum_dq.errors` (defined in Python, so that
//! its classes can also derive from `ValueError`, `RuntimeError` or `OSError`).

use cc_robot::statics::StaticsError;
use cc_robot::{LimitViolation, RobotError, SceneError};
use planners::PlanError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The exception class a failure becomes (the names of `continuum_dq/errors.py`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Description,
    Limit,
    Shape,
    Input,
    Convergence,
    File,
}

impl Kind {
    fn class_name(self) -> &'static str {
        match self {
            Self::Description => "DescriptionError",
            Self::Limit => "LimitError",
            Self::Shape => "ShapeError",
            Self::Input => "InputError",
            Self::Convergence => "ConvergenceError",
            Self::File => "FileError",
        }
    }
}

/// The attributes an exception carries beside its message.
#[derive(Debug, Clone)]
enum Details {
    None,
    Place { file: String, line: Option<usize> },
    Limit(LimitViolation),
}

/// A failure on its way to Python: the class, the message and the attributes.
#[derive(Debug, Clone)]
pub struct Failure {
    kind: Kind,
    message: String,
    details: Details,
}

impl Failure {
    /// A failure of `kind` with `message` (what was wrong and what is allowed).
    pub fn new(kind: Kind, message: impl Into<String>) -> Self {
        Self { kind, message: message.into(), details: Details::None }
    }

    /// A wrong shape, length, dtype or layout of `what`.
    pub fn shape(what: &str, message: impl std::fmt::Display) -> Self {
        Self::new(Kind::Shape, format!("{what}: {message}"))
    }

    /// A value of `what` that is not allowed.
    pub fn input(what: &str, message: impl std::fmt::Display) -> Self {
        Self::new(Kind::Input, format!("{what}: {message}"))
    }

    /// An unknown name `got` for `what`, among `allowed`.
    pub fn unknown(what: &str, got: &str, allowed: &str) -> Self {
        Self::new(Kind::Input, format!("{what} must be {allowed}, got {got:?}"))
    }

    fn place(kind: Kind, message: String, file: String, line: Option<usize>) -> Self {
        Self { kind, message, details: Details::Place { file, line } }
    }

    fn limit(message: String, violation: LimitViolation) -> Self {
        Self { kind: Kind::Limit, message, details: Details::Limit(violation) }
    }

    fn into_exception(self, py: Python<'_>) -> PyResult<PyErr> {
        let class = py.import("continuum_dq.errors")?.getattr(self.kind.class_name())?;
        let kwargs = PyDict::new(py);
        match &self.details {
            Details::None => {}
            Details::Place { file, line } => {
                kwargs.set_item("file", file)?;
                kwargs.set_item("line", line)?;
            }
            Details::Limit(v) => {
                kwargs.set_item("quantity", &v.quantity)?;
                kwargs.set_item("value", v.value)?;
                kwargs.set_item("min", v.min)?;
                kwargs.set_item("max", v.max)?;
                kwargs.set_item("unit", v.unit)?;
            }
        }
        Ok(PyErr::from_value(class.call((self.message,), Some(&kwargs))?))
    }
}

impl From<Failure> for PyErr {
    fn from(f: Failure) -> Self {
        Python::attach(|py| f.into_exception(py).unwrap_or_else(|e| e))
    }
}

impl From<RobotError> for Failure {
    fn from(e: RobotError) -> Self {
        let message = e.to_string();
        match e {
            RobotError::WrongDof { .. }
            | RobotError::OutputSize { .. }
            | RobotError::TendonSections { .. }
            | RobotError::TendonCount { .. } => Self::new(Kind::Shape, message),
            RobotError::OutsideLimits(v) => Self::limit(message, v),
            RobotError::RobotFile { file, line, .. } | RobotError::Urdf { file, line, .. } => {
                Self::place(Kind::Description, message, file, Some(line))
            }
            RobotError::Toml { file, .. } => {
                let line = toml_line(&message);
                Self::place(Kind::Description, message, file, line)
            }
            RobotError::Description(_) => Self::new(Kind::Description, message),
            RobotError::Io { path, .. } => Self::place(Kind::File, message, path, None),
            _ => Self::new(Kind::Input, message),
        }
    }
}

impl From<PlanError> for Failure {
    fn from(e: PlanError) -> Self {
        let message = e.to_string();
        match e {
            PlanError::Robot(r) => r.into(),
            PlanError::StartOutsideLimits(v) => Self::limit(message, v),
            PlanError::Qp { .. } => Self::new(Kind::Convergence, message),
            _ => Self::new(Kind::Input, message),
        }
    }
}

impl From<StaticsError> for Failure {
    fn from(e: StaticsError) -> Self {
        let message = e.to_string();
        match e {
            StaticsError::NotConverged { .. } => Self::new(Kind::Convergence, message),
            StaticsError::TensionCount { .. } | StaticsError::DisplacementCount { .. } => {
                Self::new(Kind::Shape, message)
            }
            _ => Self::new(Kind::Input, message),
        }
    }
}

impl From<cc_robot::dynamics::DynamicsError> for Failure {
    fn from(e: cc_robot::dynamics::DynamicsError) -> Self {
        use cc_robot::dynamics::DynamicsError;
        match e {
            DynamicsError::Statics(s) => s.into(),
            DynamicsError::StepNotConverged { .. } => Self::new(Kind::Convergence, e.to_string()),
            other => Self::new(Kind::Input, other.to_string()),
        }
    }
}

impl From<SceneError> for Failure {
    fn from(e: SceneError) -> Self {
        let message = e.to_string();
        match e {
            SceneError::File { file, line, .. } => Self::place(Kind::Description, message, file, Some(line)),
            SceneError::Toml { file, .. } => {
                let line = toml_line(&message);
                Self::place(Kind::Description, message, file, line)
            }
            SceneError::Io { path, .. } => Self::place(Kind::File, message, path, None),
            _ => Self::new(Kind::Input, message),
        }
    }
}

/// The line a TOML parser's message names (`TOML parse error at line 3, column 7`).
fn toml_line(message: &str) -> Option<usize> {
    let (_, rest) = message.split_once("at line ")?;
    rest.split(|c: char| !c.is_ascii_digit()).next()?.parse().ok()
}

/// A result whose error becomes a `continuum_dq` exception.
pub type Outcome<T> = Result<T, Failure>;

impl From<planners::calibration::CalibrationError> for Failure {
    fn from(e: planners::calibration::CalibrationError) -> Self {
        Self::new(Kind::Input, e.to_string())
    }
}
