//! The parameters a calibration fits: named, bounded, with units, and where each lives in the
//! measurement model.

use super::CalibrationError;

/// A group of parameters, by the word `--fit` uses.
///
/// ```
/// use planners::calibration::Group;
/// assert_eq!(Group::parse_list("angles,base").unwrap(), [Group::Angles, Group::Base]);
/// assert!(Group::parse_list("angles,colour").unwrap_err().to_string().contains("colour"));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Group {
    /// Each section's length (mm).
    Lengths,
    /// One turn of every tendon of a section about the backbone (rad), per section (the
    /// first section's is the gauge of the base's turn about z and stays fixed).
    Angles,
    /// Each tendon's angle (rad), as an offset from its section's.
    TendonAngles,
    /// Each section's effective tendon radius (mm): the pull per bending, which also takes
    /// up the tendons' stretch and the backbone's compression.
    Radius,
    /// Each tendon's zero (mm): the pull at which it becomes taut (`cc-slack`) or the
    /// pull added to its command (`cc`).
    Offsets,
    /// The measurement frame: its tilt (rad, about x and y; and about z when `angles` is not
    /// fitted) and translation (mm) from the robot's base.
    Base,
    /// The marker's offset from the tip (mm, tip frame).
    Marker,
    /// Each section's tendon compliance (mm of stretch per N of tension; `cc-slack` only).
    Compliance,
}

impl Group {
    /// Every group and its word.
    pub const ALL: [(Self, &'static str); 8] = [
        (Self::Lengths, "lengths"),
        (Self::Angles, "angles"),
        (Self::TendonAngles, "tendon_angles"),
        (Self::Radius, "radius"),
        (Self::Offsets, "offsets"),
        (Self::Base, "base"),
        (Self::Marker, "marker"),
        (Self::Compliance, "compliance"),
    ];

    /// The groups fitted when none are named: angles, radius, offsets, base and marker, and
    /// for `cc-slack` the tendons' compliance.
    ///
    /// ```
    /// use planners::calibration::{Group, MeasurementModel};
    /// assert!(Group::defaults(MeasurementModel::CcSlack).contains(&Group::Compliance));
    /// assert!(!Group::defaults(MeasurementModel::Cc).contains(&Group::Compliance));
    /// ```
    #[must_use]
    pub fn defaults(model: super::MeasurementModel) -> Vec<Self> {
        let mut groups = vec![Self::Angles, Self::Radius, Self::Offsets, Self::Base, Self::Marker];
        if model == super::MeasurementModel::CcSlack {
            groups.push(Self::Compliance);
        }
        groups
    }

    /// Parses a comma-separated list of group words.
    pub fn parse_list(text: &str) -> Result<Vec<Self>, CalibrationError> {
        text.split(',')
            .map(|w| {
                let w = w.trim();
                Self::ALL.iter().find(|(_, name)| *name == w).map(|(g, _)| *g).ok_or_else(|| {
                    CalibrationError::Input(format!(
                        "--fit: unknown parameter group `{w}`; the groups are {}",
                        Self::ALL.map(|(_, n)| n).join(", ")
                    ))
                })
            })
            .collect()
    }
}

/// Where a parameter acts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    /// Section `k`'s length.
    Length(usize),
    /// Section `k`'s turn of its tendons.
    AngleOffset(usize),
    /// Tendon `i`'s own angle offset.
    TendonAngle(usize),
    /// Section `k`'s tendon radius.
    Radius(usize),
    /// Tendon `i`'s zero.
    Offset(usize),
    /// The measurement frame's rotation vector, component `a`.
    BaseRotation(usize),
    /// The measurement frame's translation, component `a`.
    BaseTranslation(usize),
    /// The marker's offset, component `a`.
    Marker(usize),
    /// Section `k`'s tendon compliance.
    Compliance(usize),
}

/// One fitted parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// Its name (`length.seg1`, `radius.seg2`, `offset.l1.1`, `base.rx`, `marker.z` ...).
    pub name: String,
    /// Its unit.
    pub unit: &'static str,
    /// Where it acts.
    pub slot: Slot,
    /// Its value before the fit.
    pub initial: f64,
    /// Its bounds.
    pub bounds: [f64; 2],
}
