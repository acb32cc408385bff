//! The one error of a description: which field, and what is wrong with it.

use thiserror::Error;

/// A field of a robot description that is wrong, and why.
///
/// `path` names the field the way both front ends spell it: `links[1].radius`,
/// `links[0].tendons[2]`, `base.axis`, `name`. `message` says what was wrong and what is
/// allowed.
///
/// ```
/// let e = cc_description::DescriptionError::new("links[0].length", "must be positive (mm), got -1");
/// assert_eq!(e.to_string(), "links[0].length: must be positive (mm), got -1");
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("{path}: {message}")]
pub struct DescriptionError {
    /// The field, as a path.
    pub path: String,
    /// What was wrong and what is allowed.
    pub message: String,
}

impl DescriptionError {
    /// A new error.
    ///
    /// ```
    /// let e = cc_description::DescriptionError::new("name", "must not be empty");
    /// assert_eq!(e.path, "name");
    /// ```
    #[must_use]
    pub fn new(path: impl Into<String>, message: impl Into<String>) -> Self {
        Self { path: path.into(), message: message.into() }
    }

    /// The message as a sentence that names the field's key where the message does not
    /// (for front ends that point at the field instead of printing its path).
    ///
    /// ```
    /// let e = cc_description::DescriptionError::new("links[0].radius", "must be positive (mm), got 0");
    /// assert_eq!(e.sentence(), "`radius` must be positive (mm), got 0");
    /// let e = cc_description::DescriptionError::new("links[0].tendons[1]", "must be a finite angle (rad)");
    /// assert_eq!(e.sentence(), "`tendons` must be a finite angle (rad)");
    /// ```
    #[must_use]
    pub fn sentence(&self) -> String {
        if self.message.starts_with("must") {
            let key = self.path.rsplit('.').next().unwrap_or(&self.path);
            let key = key.split('[').next().unwrap_or(key);
            format!("`{key}` {}", self.message)
        } else {
            self.message.clone()
        }
    }
}
