//! The mechanics of a section's backbone, for statics: material, cross-section and disks.

use crate::DescriptionError;

/// Most spacer disks a section may have (a larger count is refused before anything is
/// allocated).
pub const MAX_DISKS: usize = 10_000;

/// A section's backbone as an elastic rod (units: mm, N, MPa = N/mm^2), and its spacer disks.
///
/// The backbone is a solid rod (`backbone_inner_radius = 0`) or a tube. The `disks` are evenly
/// spaced along the section, the last at its end, where the section's tendons terminate.
///
/// ```
/// use cc_description::Mechanics;
/// // the peer benchmark's NiTi rod: 1.4 mm diameter, E = 54 GPa, Poisson 0.3, 10 disks
/// let m = Mechanics::from_poisson(54_000.0, 0.3, 0.7, 10).unwrap();
/// assert!((m.shear_modulus - 54_000.0 / 2.6).abs() < 1e-9);
/// assert!((m.second_moment() - std::f64::consts::PI * 0.7_f64.powi(4) / 4.0).abs() < 1e-15);
/// assert_eq!(m.disk_fractions().last(), Some(1.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mechanics {
    /// Young's modulus `E` of the backbone (MPa = N/mm^2).
    pub youngs_modulus: f64,
    /// Shear modulus `G` of the backbone (MPa); from a Poisson ratio `nu`, `G = E / (2 (1 + nu))`.
    pub shear_modulus: f64,
    /// Outer radius of the backbone (mm).
    pub backbone_radius: f64,
    /// Inner radius (mm): 0 for a solid rod, else a tube.
    pub backbone_inner_radius: f64,
    /// Spacer disks of the section, evenly spaced, the last at its end (for a plain rod,
    /// the frames a shape reports and the integration grid).
    pub disks: usize,
    /// Density of the backbone (kg/m^3, as datasheets give it), for its weight under
    /// gravity; `None`: the section is weightless and gravity cannot act on it.
    pub density: Option<f64>,
    /// Compliance of each of the section's tendons (strain per newton, 1/N, as Till writes
    /// it): a tendon of rest length `l*` carrying tension `t` is `l* (1 + C t)` long. 0: the
    /// tendons do not stretch.
    pub tendon_compliance: f64,
    /// Tension (N) of each of the section's tendons at zero displacement, for
    /// displacement-driven statics.
    pub pretension: f64,
    /// Length (mm) of each of the section's tendons between its motor and the base of the
    /// robot, straight and stretching like the rest (Till's `base_to_motor`); 0 by default.
    /// It adds to the tendon's rest length, not to its path along the backbone.
    pub motor_distance: f64,
}

impl Mechanics {
    /// A solid rod of Young's modulus `E` (MPa) and Poisson ratio `nu`, validated.
    ///
    /// ```
    /// assert!(cc_description::Mechanics::from_poisson(54_000.0, 0.6, 0.7, 10).is_err());
    /// ```
    pub fn from_poisson(
        youngs_modulus: f64,
        poisson: f64,
        radius: f64,
        disks: usize,
    ) -> Result<Self, DescriptionError> {
        let m = Self {
            youngs_modulus,
            shear_modulus: shear_from_poisson(youngs_modulus, poisson, "poisson")?,
            backbone_radius: radius,
            backbone_inner_radius: 0.0,
            disks,
            density: None,
            tendon_compliance: 0.0,
            pretension: 0.0,
            motor_distance: 0.0,
        };
        m.validate("mechanics")?;
        Ok(m)
    }

    /// Cross-section area `A` (mm^2).
    ///
    /// ```
    /// let m = cc_description::Mechanics::from_poisson(1.0, 0.0, 1.0, 1).unwrap();
    /// assert_eq!(m.area(), std::f64::consts::PI);
    /// ```
    #[must_use]
    pub fn area(&self) -> f64 {
        std::f64::consts::PI * (self.backbone_radius.powi(2) - self.backbone_inner_radius.powi(2))
    }

    /// Second moment of area `I` about a diameter (mm^4).
    ///
    /// ```
    /// let m = cc_description::Mechanics::from_poisson(1.0, 0.0, 1.0, 1).unwrap();
    /// assert_eq!(m.second_moment(), std::f64::consts::FRAC_PI_4);
    /// ```
    #[must_use]
    pub fn second_moment(&self) -> f64 {
        std::f64::consts::FRAC_PI_4 * (self.backbone_radius.powi(4) - self.backbone_inner_radius.powi(4))
    }

    /// The weight per length (N/mm) under gravity of `g` m/s^2: `rho A g`, with `rho` in
    /// kg/m^3 and `A` in mm^2 (so `1e-9 rho A g`); `None` without a density.
    ///
    /// ```
    /// let mut m = cc_description::Mechanics::from_poisson(200_000.0, 0.3, 1.0, 1).unwrap();
    /// assert_eq!(m.weight_per_length(9.81), None);
    /// m.density = Some(8000.0);
    /// let w = m.weight_per_length(9.81).unwrap();
    /// assert!((w - 8000.0 * std::f64::consts::PI * 9.81e-9).abs() < 1e-18);
    /// ```
    #[must_use]
    pub fn weight_per_length(&self, g: f64) -> Option<f64> {
        self.density.map(|rho| 1e-9 * rho * self.area() * g)
    }

    /// Bending stiffness `E I` (N mm^2).
    ///
    /// ```
    /// let m = cc_description::Mechanics::from_poisson(2.0, 0.0, 1.0, 1).unwrap();
    /// assert_eq!(m.bending_stiffness(), std::f64::consts::FRAC_PI_2);
    /// ```
    #[must_use]
    pub fn bending_stiffness(&self) -> f64 {
        self.youngs_modulus * self.second_moment()
    }

    /// The rod's stiffness matrices as diagonals: shear and extension `K_se = diag(G A, G A, E A)`
    /// (N) and bending and torsion `K_bt = diag(E I, E I, G J)` with `J = 2 I` (N mm^2).
    ///
    /// ```
    /// let m = cc_description::Mechanics::from_poisson(2.6, 0.3, 1.0, 1).unwrap();
    /// let (se, bt) = m.stiffness();
    /// assert!((se[2] / se[0] - 2.6).abs() < 1e-12); // E / G
    /// assert!((bt[2] / bt[0] - 2.0 / 2.6).abs() < 1e-12); // 2 G / E
    /// ```
    #[must_use]
    pub fn stiffness(&self) -> ([f64; 3], [f64; 3]) {
        let (e, g, a, i) = (self.youngs_modulus, self.shear_modulus, self.area(), self.second_moment());
        ([g * a, g * a, e * a], [e * i, e * i, 2.0 * g * i])
    }

    /// The arc fractions `k / disks` (`k = 1..=disks`) of the section's disks.
    ///
    /// ```
    /// let m = cc_description::Mechanics::from_poisson(1.0, 0.0, 1.0, 4).unwrap();
    /// assert_eq!(m.disk_fractions().collect::<Vec<_>>(), [0.25, 0.5, 0.75, 1.0]);
    /// ```
    pub fn disk_fractions(&self) -> impl Iterator<Item = f64> + '_ {
        let n = self.disks;
        (1..=n).map(move |k| k as f64 / n as f64)
    }

    /// Checks every rule; `path` prefixes the field paths.
    ///
    /// ```
    /// let mut m = cc_description::Mechanics::from_poisson(1.0, 0.0, 1.0, 1).unwrap();
    /// m.backbone_inner_radius = 2.0;
    /// assert_eq!(m.validate("links[0]").unwrap_err().path, "links[0].backbone_inner_radius");
    /// ```
    pub fn validate(&self, path: &str) -> Result<(), DescriptionError> {
        crate::validate::mechanics(self, path).into_iter().next().map_or(Ok(()), Err)
    }
}

/// `G = E / (2 (1 + nu))` for a Poisson ratio in `(-1, 0.5]`; `path` names the field in errors.
///
/// ```
/// assert_eq!(cc_description::shear_from_poisson(2.6, 0.3, "poisson").unwrap(), 1.0);
/// assert!(cc_description::shear_from_poisson(2.6, -1.0, "poisson").is_err());
/// ```
pub fn shear_from_poisson(youngs_modulus: f64, poisson: f64, path: &str) -> Result<f64, DescriptionError> {
    if poisson > -1.0 && poisson <= 0.5 {
        Ok(youngs_modulus / (2.0 * (1.0 + poisson)))
    } else {
        Err(DescriptionError::new(path, format!("a Poisson ratio must be in (-1, 0.5], got {poisson}")))
    }
}
