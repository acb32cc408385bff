//! What can be wrong with a scene.

use thiserror::Error;

/// A scene that cannot be used: a number out of range, a zero normal, an unknown kind, a
/// file that cannot be read (with its `file:line`).
///
/// ```
/// let e = cc_robot::Scene::from_toml("margin = -1\n[[obstacles]]\nkind = 'sphere'\ncenter = [0, 0, 0]\nradius = 1").unwrap_err();
/// assert_eq!(e.to_string(), "scene:1: margin: must be a non-negative number of mm, got -1");
/// ```
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum SceneError {
    /// A value built from Rust that is not allowed.
    #[error("{what}: {message}")]
    Invalid {
        /// The field.
        what: String,
        /// What is wrong and what is allowed.
        message: String,
    },
    /// A value of a scene file that is not allowed, at its line.
    #[error("{file}:{line}: {what}: {message}")]
    File {
        /// The file (or `scene` for text).
        file: String,
        /// 1-based line of the offending value.
        line: usize,
        /// The field (`obstacles[2].radius`).
        what: String,
        /// What is wrong and what is allowed.
        message: String,
    },
    /// Text that is not TOML.
    #[error("{file}: {source}")]
    Toml {
        /// The file (or `scene` for text).
        file: String,
        /// The parser's error.
        source: toml::de::Error,
    },
    /// A file that cannot be read.
    #[error("{path}: {source}")]
    Io {
        /// The path as given.
        path: String,
        /// The system's error.
        source: std::io::Error,
    },
}

impl SceneError {
    pub(crate) fn invalid(what: impl Into<String>, message: impl Into<String>) -> Self {
        Self::Invalid { what: what.into(), message: message.into() }
    }
}
