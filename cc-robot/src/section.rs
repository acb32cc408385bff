//! One constant-curvature section: its geometry, coordinates, limits and tendons.

use std::f64::consts::{FRAC_PI_2, PI};

use dq_core::{DualQuaternion, Scalar};

use crate::arc::{Arc, twist_pose};
use crate::{CoordinateKind, Coordinates, RobotError, TendonLayout};

/// A constant-curvature section: an arc of rest length `length` (mm) bent by its tendons.
///
/// Its coordinates, in order: the bending pair (`phi, delta` or `u, v`), then the arc length
/// `L` (mm) if it is extensible, then the twist `tau` (rad) if it twists.
///
/// ```
/// use cc_robot::{Section, TendonLayout};
/// let s = Section::new("proximal", 480.0, TendonLayout::evenly_spaced(4, 10.0).unwrap()).unwrap()
///     .with_extension(400.0, 500.0).unwrap();
/// assert_eq!(s.dof(), 3);
/// let tip = s.pose(&[0.0_f64, 0.0, 450.0]).translation();
/// assert_eq!(tip, [0.0, 0.0, 450.0]);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    /// A name for messages and files.
    pub name: String,
    /// Rest arc length (mm).
    pub length: f64,
    /// How the bending is parametrised.
    pub coordinates: Coordinates,
    /// Largest bending angle `phi_max` (rad); `phi` is in `[0, phi_max]`.
    pub max_bending: f64,
    /// Allowed bending-plane angles `[min, max]` (rad), for `phi-delta` coordinates.
    pub delta_range: [f64; 2],
    /// Allowed arc lengths `[min, max]` (mm) when the section is extensible.
    pub extension: Option<[f64; 2]>,
    /// Allowed twist `[min, max]` (rad) when the section twists.
    pub twist: Option<[f64; 2]>,
    /// The tendons.
    pub tendons: TendonLayout,
}

impl Section {
    /// A section with the paper's limits (`phi in [0, pi/2]`, `delta in [-pi, pi]`), in
    /// `phi-delta` coordinates, neither extensible nor twisting.
    ///
    /// ```
    /// use cc_robot::{Section, TendonLayout};
    /// assert!(Section::new("s", 0.0, TendonLayout::evenly_spaced(4, 1.0).unwrap()).is_err());
    /// ```
    pub fn new(name: impl Into<String>, length: f64, tendons: TendonLayout) -> Result<Self, RobotError> {
        let s = Self {
            name: name.into(),
            length,
            coordinates: Coordinates::PhiDelta,
            max_bending: FRAC_PI_2,
            delta_range: [-PI, PI],
            extension: None,
            twist: None,
            tendons,
        };
        s.validate("section")?;
        Ok(s)
    }

    /// The same section in other coordinates.
    ///
    /// ```
    /// use cc_robot::{Coordinates, presets};
    /// let s = presets::paper_robot().sections().next().unwrap().clone();
    /// assert_eq!(s.with_coordinates(Coordinates::BendingVector).coordinates, Coordinates::BendingVector);
    /// ```
    #[must_use]
    pub fn with_coordinates(mut self, coordinates: Coordinates) -> Self {
        self.coordinates = coordinates;
        self
    }

    /// Makes the arc length a coordinate in `[min, max]` mm (which must contain the rest length).
    ///
    /// ```
    /// use cc_robot::{Section, TendonLayout};
    /// let s = Section::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap()).unwrap();
    /// assert!(s.clone().with_extension(110.0, 120.0).is_err());
    /// ```
    pub fn with_extension(mut self, min: f64, max: f64) -> Result<Self, RobotError> {
        self.extension = Some([min, max]);
        self.validate("section")?;
        Ok(self)
    }

    /// Adds a twist coordinate about the backbone in `[min, max]` rad.
    ///
    /// ```
    /// use cc_robot::{Section, TendonLayout};
    /// let s = Section::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap()).unwrap()
    ///     .with_twist(-0.5, 0.5).unwrap();
    /// assert_eq!(s.dof(), 3);
    /// ```
    pub fn with_twist(mut self, min: f64, max: f64) -> Result<Self, RobotError> {
        self.twist = Some([min, max]);
        self.validate("section")?;
        Ok(self)
    }

    /// Sets the largest bending angle (rad), in `(0, pi]`.
    ///
    /// ```
    /// use cc_robot::{Section, TendonLayout};
    /// let s = Section::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap()).unwrap();
    /// assert!(s.with_max_bending(4.0).is_err());
    /// ```
    pub fn with_max_bending(mut self, phi_max: f64) -> Result<Self, RobotError> {
        self.max_bending = phi_max;
        self.validate("section")?;
        Ok(self)
    }

    /// Checks every parameter; `field` names the section in errors.
    ///
    /// ```
    /// use cc_robot::{Section, TendonLayout};
    /// let mut s = Section::new("s", 100.0, TendonLayout::evenly_spaced(3, 5.0).unwrap()).unwrap();
    /// s.delta_range = [1.0, -1.0];
    /// assert!(s.validate("links[0]").unwrap_err().to_string().contains("delta_range"));
    /// ```
    pub fn validate(&self, field: &str) -> Result<(), RobotError> {
        if !(self.length.is_finite() && self.length > 0.0) {
            return Err(RobotError::invalid(
                format!("{field}.length"),
                format!("must be a positive number of mm, got {}", self.length),
            ));
        }
        if !(self.max_bending.is_finite() && self.max_bending > 0.0 && self.max_bending <= PI) {
            return Err(RobotError::invalid(
                format!("{field}.max_bending"),
                format!("must be in (0, pi] rad, got {}", self.max_bending),
            ));
        }
        check_range(self.delta_range, &format!("{field}.delta_range"), "rad")?;
        if let Some(r) = self.extension {
            check_range(r, &format!("{field}.extension"), "mm")?;
            if r[0] <= 0.0 || !(r[0] <= self.length && self.length <= r[1]) {
                return Err(RobotError::invalid(
                    format!("{field}.extension"),
                    format!(
                        "the range [{}, {}] mm must be positive and contain the rest length {} mm",
                        r[0], r[1], self.length
                    ),
                ));
            }
        }
        if let Some(r) = self.twist {
            check_range(r, &format!("{field}.twist"), "rad")?;
        }
        self.tendons.validate(&format!("{field}.tendons"))
    }

    /// Number of coordinates: 2, plus 1 if extensible, plus 1 if twisting.
    ///
    /// ```
    /// assert_eq!(cc_robot::presets::paper_robot().sections().next().unwrap().dof(), 2);
    /// ```
    #[must_use]
    pub fn dof(&self) -> usize {
        2 + usize::from(self.extension.is_some()) + usize::from(self.twist.is_some())
    }

    /// The tip frame in the base frame of the section for its coordinates `q` (of length
    /// [`dof`](Self::dof); extra entries are ignored, missing ones read as zero).
    ///
    /// ```
    /// use cc_robot::presets;
    /// let s = presets::paper_robot().sections().next().unwrap().clone();
    /// let p = s.pose(&[0.7_f64, 0.4]).translation();
    /// assert!((p[2] - 441.74927125).abs() < 1e-7);
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn pose<S: Scalar>(&self, q: &[S]) -> DualQuaternion<S> {
        let (arc, twist) = self.arc(q);
        match twist {
            Some(tau) => arc.pose() * twist_pose(tau),
            None => arc.pose(),
        }
    }

    /// `x * self.pose(q)`, exploiting the zeros of the arc's dual quaternion.
    ///
    /// ```
    /// use cc_robot::presets;
    /// let s = presets::paper_robot().sections().next().unwrap().clone();
    /// let x = s.pose(&[0.3_f64, 1.0]);
    /// let (a, b) = (s.pose_after(&x, &[0.5, -2.0]), x * s.pose(&[0.5, -2.0]));
    /// assert!(a.to_array().iter().zip(b.to_array()).all(|(p, q)| (p - q).abs() < 1e-12));
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn pose_after<S: Scalar>(&self, x: &DualQuaternion<S>, q: &[S]) -> DualQuaternion<S> {
        let (arc, twist) = self.arc(q);
        let y = arc.after(x);
        match twist {
            Some(tau) => y * twist_pose(tau),
            None => y,
        }
    }

    /// The arc of configuration `q` and the twist angle, if the section twists.
    #[inline(always)]
    fn arc<S: Scalar>(&self, q: &[S]) -> (Arc<S>, Option<S>) {
        let at = |i: usize| q.get(i).copied().unwrap_or(S::zero());
        let mut next = 2;
        let length = match self.extension {
            Some(_) => {
                next += 1;
                at(2)
            }
            None => S::from_f64(self.length),
        };
        let arc = match self.coordinates {
            Coordinates::PhiDelta => Arc::phi_delta(at(0), at(1), length),
            Coordinates::BendingVector => Arc::uv(at(0), at(1), length),
        };
        (arc, self.twist.map(|_| at(next)))
    }

    /// The part of the section from its base up to the fraction `s` of its length (for
    /// drawing the backbone): the same arc with the bending and length scaled by `s`.
    ///
    /// ```
    /// use cc_robot::presets;
    /// let sec = presets::paper_robot().sections().next().unwrap().clone();
    /// let half = sec.partial_pose(&[0.0, 0.0], 0.5).translation();
    /// assert_eq!(half, [0.0, 0.0, 240.0]);
    /// ```
    #[must_use]
    pub fn partial_pose(&self, q: &[f64], s: f64) -> DualQuaternion<f64> {
        let mut scaled: Vec<f64> = q.to_vec();
        match self.coordinates {
            Coordinates::PhiDelta => scaled[0] *= s,
            Coordinates::BendingVector => {
                scaled[0] *= s;
                scaled[1] *= s;
            }
        }
        let mut i = 2;
        let mut section = self.clone();
        if self.extension.is_some() {
            scaled[i] *= s;
            i += 1;
        } else {
            section.length *= s;
        }
        if self.twist.is_some() {
            scaled[i] *= s;
        }
        section.pose(&scaled)
    }

    /// The bending vector `(u, v)` and arc length `L` of configuration `q`.
    ///
    /// ```
    /// use cc_robot::presets;
    /// let s = presets::paper_robot().sections().next().unwrap().clone();
    /// let (u, v, l) = s.bending_vector(&[1.0, 0.0]);
    /// assert_eq!((u, v, l), (1.0, 0.0, 480.0));
    /// ```
    #[must_use]
    pub fn bending_vector(&self, q: &[f64]) -> (f64, f64, f64) {
        let (u, v) = match self.coordinates {
            Coordinates::PhiDelta => Coordinates::phi_delta_to_uv(q[0], q[1]),
            Coordinates::BendingVector => (q[0], q[1]),
        };
        let length = if self.extension.is_some() { q[2] } else { self.length };
        (u, v, length)
    }

    /// The section's coordinates from a bending vector, length and twist.
    ///
    /// ```
    /// use cc_robot::presets;
    /// let s = presets::paper_robot().sections().next().unwrap().clone();
    /// assert_eq!(s.from_bending_vector(0.0, 2.0, 480.0, 0.0)[0], 2.0);
    /// ```
    #[must_use]
    pub fn from_bending_vector(&self, u: f64, v: f64, length: f64, twist: f64) -> Vec<f64> {
        let mut q = match self.coordinates {
            Coordinates::PhiDelta => {
                let (phi, delta) = Coordinates::uv_to_phi_delta(u, v);
                vec![phi, delta]
            }
            Coordinates::BendingVector => vec![u, v],
        };
        if self.extension.is_some() {
            q.push(length);
        }
        if self.twist.is_some() {
            q.push(twist);
        }
        q
    }

    /// The twist coordinate of `q` (0 if the section does not twist).
    #[must_use]
    pub(crate) fn twist_of(&self, q: &[f64]) -> f64 {
        if self.twist.is_some() { q[self.dof() - 1] } else { 0.0 }
    }

    /// The meaning of each coordinate, for the section with index `index`.
    ///
    /// ```
    /// use cc_robot::{CoordinateKind, presets};
    /// let s = presets::paper_robot().sections().next().unwrap().clone();
    /// assert_eq!(s.coordinate_kinds(0)[1], CoordinateKind::Delta { section: 0 });
    /// ```
    #[must_use]
    pub fn coordinate_kinds(&self, index: usize) -> Vec<CoordinateKind> {
        let section = index;
        let mut k = match self.coordinates {
            Coordinates::PhiDelta => vec![CoordinateKind::Phi { section }, CoordinateKind::Delta { section }],
            Coordinates::BendingVector => vec![CoordinateKind::U { section }, CoordinateKind::V { section }],
        };
        if self.extension.is_some() {
            k.push(CoordinateKind::Length { section });
        }
        if self.twist.is_some() {
            k.push(CoordinateKind::Twist { section });
        }
        k
    }

    /// Box limits `[min, max]` of each coordinate. In `uv` coordinates the box is
    /// `[-phi_max, phi_max]` per component; the exact limit is the disc `|(u, v)| <= phi_max`.
    ///
    /// ```
    /// use cc_robot::presets;
    /// let s = presets::paper_robot().sections().next().unwrap().clone();
    /// assert_eq!(s.limits()[0], [0.0, std::f64::consts::FRAC_PI_2]);
    /// ```
    #[must_use]
    pub fn limits(&self) -> Vec<[f64; 2]> {
        let m = self.max_bending;
        let mut l = match self.coordinates {
            Coordinates::PhiDelta => vec![[0.0, m], self.delta_range],
            Coordinates::BendingVector => vec![[-m, m], [-m, m]],
        };
        l.extend(self.extension);
        l.extend(self.twist);
        l
    }
}

fn check_range(r: [f64; 2], field: &str, unit: &str) -> Result<(), RobotError> {
    if !(r[0].is_finite() && r[1].is_finite()) || r[0] > r[1] {
        return Err(RobotError::invalid(
            field,
            format!("must be a finite range [min, max] in {unit} with min <= max, got [{}, {}]", r[0], r[1]),
        ));
    }
    Ok(())
}
