//! Tendon layouts, routings and the maps between tendon shortening and configuration.
//!
//! A tendon at angle `sigma` (from the section's x axis) and radius `R` shortens by
//! `dl = R phi cos(delta - sigma) = R (u cos sigma + v sin sigma)` when its section bends
//! (the paper's A9 with the corrected inverse, paper-notes "Tendons"), and by `L0 - L` when an
//! extensible section shortens. The map is linear in `(u, v, L)`: its inverse is a linear
//! least-squares problem (solved with faer), exact for consistent input and with a residual
//! for inconsistent input.
//!
//! Limitation: a section's twist is not reflected in its tendon lengths (a twisted tendon
//! becomes a helix, whose extra length is of second order in the twist); the tendon maps
//! read and return zero twist.

use serde::{Deserialize, Serialize};

use crate::RobotError;

/// How a section's tendons run.
///
/// ```
/// assert_eq!(cc_robot::Routing::default(), cc_robot::Routing::PerSection);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Routing {
    /// The paper's model: a section's tendons change length only with that section.
    #[default]
    PerSection,
    /// As in real robots: the tendons run through every proximal section, so their
    /// shortening sums over all sections they pass (at the same angle and radius).
    Through,
}

/// The tendons of one section: their angles around the backbone, radius and routing.
///
/// ```
/// use cc_robot::TendonLayout;
/// let t = TendonLayout::evenly_spaced(4, 10.0).unwrap();
/// assert_eq!(t.angles.len(), 4);
/// assert!((t.angles[1] - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct TendonLayout {
    /// Angle of each tendon (rad), measured about z from the section's x axis.
    pub angles: Vec<f64>,
    /// Distance of the tendons from the backbone (mm).
    pub radius: f64,
    /// Per-section or through all proximal sections.
    pub routing: Routing,
    /// Largest allowed shortening or lengthening of any tendon (mm), for constrained IK.
    pub max_travel: Option<f64>,
}

impl TendonLayout {
    /// `count` tendons at even spacing, the first on the x axis (the paper: 4 at 90 degrees).
    /// Errors for fewer than 3 tendons or a radius that is not positive and finite.
    ///
    /// ```
    /// assert!(cc_robot::TendonLayout::evenly_spaced(2, 10.0).is_err());
    /// ```
    pub fn evenly_spaced(count: usize, radius: f64) -> Result<Self, RobotError> {
        let step = std::f64::consts::TAU / count.max(1) as f64;
        Self::new((0..count).map(|j| j as f64 * step).collect(), radius)
    }

    /// Tendons at the given angles (rad); validated like [`evenly_spaced`](Self::evenly_spaced),
    /// and the angles must not all lie on one line (the bending would be unobservable).
    ///
    /// ```
    /// use cc_robot::TendonLayout;
    /// assert!(TendonLayout::new(vec![0.0, 2.0, 4.0], 5.0).is_ok());
    /// assert!(TendonLayout::new(vec![0.0, std::f64::consts::PI, 0.0], 5.0).is_err());
    /// ```
    pub fn new(angles: Vec<f64>, radius: f64) -> Result<Self, RobotError> {
        let layout = Self { angles, radius, routing: Routing::PerSection, max_travel: None };
        layout.validate("tendons")?;
        Ok(layout)
    }

    /// The same layout with another routing.
    ///
    /// ```
    /// use cc_robot::{Routing, TendonLayout};
    /// let t = TendonLayout::evenly_spaced(3, 8.0).unwrap().with_routing(Routing::Through);
    /// assert_eq!(t.routing, Routing::Through);
    /// ```
    #[must_use]
    pub fn with_routing(mut self, routing: Routing) -> Self {
        self.routing = routing;
        self
    }

    /// The same layout with a travel limit (mm) on every tendon.
    ///
    /// ```
    /// let t = cc_robot::TendonLayout::evenly_spaced(4, 10.0).unwrap().with_max_travel(15.0);
    /// assert_eq!(t.max_travel, Some(15.0));
    /// ```
    #[must_use]
    pub fn with_max_travel(mut self, max_travel: f64) -> Self {
        self.max_travel = Some(max_travel);
        self
    }

    /// Checks the layout; `field` names it in the error.
    ///
    /// ```
    /// let mut t = cc_robot::TendonLayout::evenly_spaced(4, 10.0).unwrap();
    /// t.radius = -1.0;
    /// assert!(t.validate("links[0].tendons").unwrap_err().to_string().contains("radius"));
    /// ```
    pub fn validate(&self, field: &str) -> Result<(), RobotError> {
        if self.angles.len() < 3 {
            return Err(RobotError::invalid(
                format!("{field}.count"),
                format!("a section needs at least 3 tendons to bend in any plane, got {}", self.angles.len()),
            ));
        }
        if !(self.radius.is_finite() && self.radius > 0.0) {
            return Err(RobotError::invalid(
                format!("{field}.radius"),
                format!("must be a positive number of mm, got {}", self.radius),
            ));
        }
        if let Some(i) = self.angles.iter().position(|a| !a.is_finite()) {
            return Err(RobotError::invalid(format!("{field}.angles[{i}]"), "must be finite"));
        }
        if let Some(m) = self.max_travel
            && !(m.is_finite() && m > 0.0)
        {
            return Err(RobotError::invalid(
                format!("{field}.max_travel"),
                format!("must be a positive number of mm, got {m}"),
            ));
        }
        // [cos, sin] columns must have rank 2: det of the 2x2 normal matrix.
        let (mut cc, mut ss, mut cs) = (0.0, 0.0, 0.0);
        for a in &self.angles {
            let (s, c) = a.sin_cos();
            cc += c * c;
            ss += s * s;
            cs += c * s;
        }
        if cc * ss - cs * cs < 1e-6 * (cc + ss).powi(2) {
            return Err(RobotError::invalid(
                format!("{field}.angles"),
                "the tendons all lie on one line through the backbone: bending across it is not actuated",
            ));
        }
        Ok(())
    }

    /// The shortening of each tendon (mm) for a bending vector `(u, v)` and arc-length change
    /// `rest_length - length` (positive = the tendon got shorter).
    ///
    /// ```
    /// let t = cc_robot::TendonLayout::evenly_spaced(4, 10.0).unwrap();
    /// let dl = t.shortening(0.5, 0.0, 0.0);
    /// assert!((dl[0] - 5.0).abs() < 1e-12 && (dl[2] + 5.0).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn shortening(&self, u: f64, v: f64, compression: f64) -> Vec<f64> {
        self.coefficients().map(|(a, b)| compression + a * u + b * v).collect()
    }

    /// `(R cos sigma_j, R sin sigma_j)`: the shortening per unit of `u` and of `v`.
    ///
    /// ```
    /// let t = cc_robot::TendonLayout::evenly_spaced(4, 2.0).unwrap();
    /// let c: Vec<_> = t.coefficients().collect();
    /// assert_eq!(c[0], (2.0, 0.0));
    /// ```
    pub fn coefficients(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.angles.iter().map(|a| {
            let (s, c) = a.sin_cos();
            (self.radius * c, self.radius * s)
        })
    }
}
