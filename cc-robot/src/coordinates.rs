//! The two coordinate systems of a bending section, and the meaning of each coordinate.

use serde::{Deserialize, Serialize};

/// How a section's bending is parametrised.
///
/// ```
/// use cc_robot::Coordinates;
/// let (u, v) = Coordinates::phi_delta_to_uv(0.5, 0.0);
/// assert_eq!((u, v), (0.5, 0.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Coordinates {
    /// The paper's bending angle `phi >= 0` and bending-plane angle `delta` (from the base x
    /// axis, about z). Singular at `phi = 0`: `delta` does nothing there.
    #[default]
    PhiDelta,
    /// The bending vector `(u, v) = phi (cos delta, sin delta)`: analytic and of full rank
    /// everywhere, straight included.
    #[serde(rename = "uv")]
    BendingVector,
}

impl Coordinates {
    /// `(phi, delta) -> (u, v)`.
    ///
    /// ```
    /// let (u, v) = cc_robot::Coordinates::phi_delta_to_uv(2.0, std::f64::consts::FRAC_PI_2);
    /// assert!(u.abs() < 1e-15 && (v - 2.0).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn phi_delta_to_uv(phi: f64, delta: f64) -> (f64, f64) {
        let (s, c) = delta.sin_cos();
        (phi * c, phi * s)
    }

    /// `(u, v) -> (phi, delta)` with `phi >= 0`, `delta` in `(-pi, pi]` (0 when straight).
    ///
    /// ```
    /// let (phi, delta) = cc_robot::Coordinates::uv_to_phi_delta(0.0, -1.0);
    /// assert_eq!(phi, 1.0);
    /// assert!((delta + std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// ```
    #[must_use]
    pub fn uv_to_phi_delta(u: f64, v: f64) -> (f64, f64) {
        (u.hypot(v), v.atan2(u))
    }

    /// The name used in files and on the command line (`phi-delta`, `uv`).
    ///
    /// ```
    /// assert_eq!(cc_robot::Coordinates::BendingVector.name(), "uv");
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::PhiDelta => "phi-delta",
            Self::BendingVector => "uv",
        }
    }

    /// Parses `phi-delta` or `uv`.
    ///
    /// ```
    /// assert!(cc_robot::Coordinates::parse("uv").is_some());
    /// assert!(cc_robot::Coordinates::parse("xyz").is_none());
    /// ```
    #[must_use]
    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "phi-delta" => Some(Self::PhiDelta),
            "uv" => Some(Self::BendingVector),
            _ => None,
        }
    }
}

/// What one entry of a configuration vector means.
///
/// ```
/// use cc_robot::{CoordinateKind, presets};
/// let kinds = presets::paper_robot().coordinate_kinds();
/// assert_eq!(kinds[0], CoordinateKind::Phi { section: 0 });
/// assert_eq!(kinds[3], CoordinateKind::Delta { section: 1 });
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CoordinateKind {
    /// Bending angle (rad) of a section.
    Phi {
        /// Section index (among sections, base first).
        section: usize,
    },
    /// Bending-plane angle (rad).
    Delta {
        /// Section index.
        section: usize,
    },
    /// First bending-vector component (rad).
    U {
        /// Section index.
        section: usize,
    },
    /// Second bending-vector component (rad).
    V {
        /// Section index.
        section: usize,
    },
    /// Arc length (mm) of an extensible section.
    Length {
        /// Section index.
        section: usize,
    },
    /// Twist about the backbone (rad).
    Twist {
        /// Section index.
        section: usize,
    },
}

impl CoordinateKind {
    /// A short label such as `phi1`, `delta2`, `u1`, `L3`, `tau1` (sections numbered from 1).
    ///
    /// ```
    /// assert_eq!(cc_robot::CoordinateKind::Delta { section: 1 }.label(), "delta2");
    /// ```
    #[must_use]
    pub fn label(self) -> String {
        match self {
            Self::Phi { section } => format!("phi{}", section + 1),
            Self::Delta { section } => format!("delta{}", section + 1),
            Self::U { section } => format!("u{}", section + 1),
            Self::V { section } => format!("v{}", section + 1),
            Self::Length { section } => format!("L{}", section + 1),
            Self::Twist { section } => format!("tau{}", section + 1),
        }
    }
}
