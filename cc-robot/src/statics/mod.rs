//! Statics: the shape of a robot under tendon tensions and a tip load.
//!
//! Two models, on the robot's own description (each section's [`Mechanics`]):
//!
//! - [`StaticsModel::ConstantCurvature`] (`cc`): each section an arc whose curvature is its
//!   bending moment over `E I`; the moment of the tendons crossing the section plus that of
//!   the tip load about the section's midpoint, solved for all sections jointly by Newton
//!   (exact Jacobian by forward AD, dense solve by faer). The sections are inextensible.
//! - [`StaticsModel::Cosserat`] (`cosserat`): the backbone as a Cosserat rod with shear,
//!   extension and continuously routed tendons (Rucker and Webster 2011), integrated by
//!   fixed-step RK4 and solved by shooting: Newton on the six unknown base strains, with the
//!   *exact* shooting Jacobian from one integration on 6-tangent duals, a backtracking line
//!   search, and load continuation where plain Newton does not converge.
//!
//! A solve that does not meet its tolerance returns [`StaticsError::NotConverged`], never a
//! shape.
//!
//! ```
//! use cc_robot::statics::{Load, Statics, StaticsModel, StaticsOptions};
//! let robot = cc_robot::presets::peer_robot();
//! let statics = Statics::new(&robot).unwrap();
//! let load = Load::tensions(vec![2.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
//! let shape = statics.solve(&load, StaticsModel::Cosserat, &StaticsOptions::default()).unwrap();
//! let p = shape.tip_position();
//! // the peer implementation's Cosserat rod: (0.000, 115.335, 379.659) mm
//! assert!((p[1] - 115.335).abs() < 0.05 && (p[2] - 379.659).abs() < 0.05);
//! ```

mod cc;
mod continuation;
mod cosserat;
mod error;
mod linalg;
mod load;
mod rod;

use cc_description::{LinkSpec, Mechanics};
use dq_core::{DualQuaternion, Quaternion};

pub use error::StaticsError;
pub use load::Load;

use crate::chain::Chain;
use cc_description::Routing;
use rod::{Rod, Segment};

/// Which statics model.
///
/// ```
/// use cc_robot::statics::StaticsModel;
/// assert_eq!(StaticsModel::parse("cosserat"), Some(StaticsModel::Cosserat));
/// assert_eq!(StaticsModel::ConstantCurvature.name(), "cc");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum StaticsModel {
    /// Constant curvature per section from the moment balance.
    ConstantCurvature,
    /// The Cosserat rod, by shooting.
    Cosserat,
}

impl StaticsModel {
    /// `cc` or `cosserat`.
    ///
    /// ```
    /// assert_eq!(cc_robot::statics::StaticsModel::Cosserat.name(), "cosserat");
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::ConstantCurvature => "cc",
            Self::Cosserat => "cosserat",
        }
    }

    /// Parses `cc` or `cosserat`.
    ///
    /// ```
    /// assert_eq!(cc_robot::statics::StaticsModel::parse("rod"), None);
    /// ```
    #[must_use]
    pub fn parse(word: &str) -> Option<Self> {
        match word {
            "cc" => Some(Self::ConstantCurvature),
            "cosserat" => Some(Self::Cosserat),
            _ => None,
        }
    }
}

/// Tolerances and budgets of the solvers.
///
/// ```
/// let o = cc_robot::statics::StaticsOptions::default();
/// assert_eq!(o.steps_per_disk, 2);
/// assert!(o.tolerance <= 1e-9);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticsOptions {
    /// Newton iterations per load step.
    pub max_iterations: usize,
    /// Largest scaled residual accepted: force residual over the load's force scale, moment
    /// residual over force scale times the backbone length.
    pub tolerance: f64,
    /// RK4 steps between consecutive disks (Cosserat).
    pub steps_per_disk: usize,
    /// Most load steps of the continuation (Cosserat), when Newton on the whole load fails.
    pub max_load_steps: usize,
}

impl Default for StaticsOptions {
    fn default() -> Self {
        Self { max_iterations: 30, tolerance: 1e-10, steps_per_disk: 2, max_load_steps: 64 }
    }
}

/// The shape a load gives: frames at every disk, the tip pose, and what the solver did.
///
/// ```
/// use cc_robot::statics::{Load, Statics, StaticsModel, StaticsOptions};
/// let statics = Statics::new(&cc_robot::presets::peer_robot()).unwrap();
/// let shape = statics.solve(&Load::tensions(vec![0.0; 6]), StaticsModel::ConstantCurvature, &StaticsOptions::default()).unwrap();
/// assert_eq!(shape.tip_position(), [0.0, 0.0, 400.0]);
/// assert_eq!(shape.disks.len(), 21); // the base disk and 10 per section
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Shape {
    /// The model that gave it.
    pub model: StaticsModel,
    /// The frame of the base disk, then of each section's disks in order (base frame).
    pub disks: Vec<DualQuaternion<f64>>,
    /// The tip pose (the end of the backbone followed by the tool).
    pub tip: DualQuaternion<f64>,
    /// `cc`: the configuration in the robot's coordinates (its kinematics gives this shape).
    pub configuration: Option<Vec<f64>>,
    /// `cosserat`: the rod's internal force at the base (N, base frame).
    pub base_force: Option<[f64; 3]>,
    /// `cosserat`: the rod's internal moment at the base (N mm, base frame).
    pub base_moment: Option<[f64; 3]>,
    /// Newton iterations, over all load steps.
    pub iterations: usize,
    /// The final scaled residual (at most the tolerance).
    pub residual: f64,
}

impl Shape {
    /// The tip position (mm).
    ///
    /// ```
    /// # use cc_robot::statics::*;
    /// # let statics = Statics::new(&cc_robot::presets::peer_robot()).unwrap();
    /// # let shape = statics.solve(&Load::tensions(vec![0.0; 6]), StaticsModel::Cosserat, &StaticsOptions::default()).unwrap();
    /// assert_eq!(shape.tip_position(), [0.0, 0.0, 400.0]);
    /// ```
    #[must_use]
    pub fn tip_position(&self) -> [f64; 3] {
        self.tip.translation()
    }

    /// The disk positions (mm), base disk first.
    ///
    /// ```
    /// # use cc_robot::statics::*;
    /// # let statics = Statics::new(&cc_robot::presets::peer_robot()).unwrap();
    /// # let shape = statics.solve(&Load::tensions(vec![0.0; 6]), StaticsModel::Cosserat, &StaticsOptions::default()).unwrap();
    /// assert_eq!(shape.disk_positions()[1], [0.0, 0.0, 20.0]);
    /// ```
    #[must_use]
    pub fn disk_positions(&self) -> Vec<[f64; 3]> {
        self.disks.iter().map(|d| d.translation()).collect()
    }
}

/// A robot prepared for statics: its rod (sections, stiffness, tendons) checked once.
///
/// ```
/// use cc_robot::statics::{Statics, StaticsError};
/// assert_eq!(Statics::new(&cc_robot::presets::peer_robot()).unwrap().tendons(), 6);
/// // the paper's robot describes kinematics only
/// assert!(matches!(Statics::new(&cc_robot::presets::paper_robot()), Err(StaticsError::NoMechanics { .. })));
/// ```
#[derive(Debug, Clone)]
pub struct Statics {
    rod: Rod,
    /// Per section: rest length, `E I`, mechanics.
    sections: Vec<(f64, Mechanics)>,
    chain: Chain,
    base: DualQuaternion<f64>,
    tool: DualQuaternion<f64>,
}

impl Statics {
    /// Prepares `chain`: every section needs [`Mechanics`]; the sections must be joined end
    /// to end (no offsets), and the tendons of every section after the first routed
    /// `through` the proximal sections (a `per_section` tendon's path through them is not
    /// described). The shape does not depend on the kinematic coordinates; `cc` reports its
    /// configuration with extensible sections at their rest length and no twist.
    ///
    /// ```
    /// let s = cc_robot::statics::Statics::new(&cc_robot::presets::peer_robot()).unwrap();
    /// assert_eq!(s.length(), 400.0);
    /// ```
    pub fn new(chain: &Chain) -> Result<Self, StaticsError> {
        let spec = chain.spec();
        let mut segments = Vec::new();
        let mut tendons = Vec::new();
        let mut sections = Vec::new();
        for (k, link) in spec.links.iter().enumerate() {
            let s = match link {
                LinkSpec::Section(s) => s,
                LinkSpec::Offset(_) => {
                    return Err(StaticsError::Unsupported(format!(
                        "statics needs the sections joined end to end, and links[{k}] is an offset"
                    )));
                }
            };
            let m = s.mechanics.ok_or_else(|| StaticsError::NoMechanics { section: s.name.clone() })?;
            if !segments.is_empty() && s.tendons.routing == Routing::PerSection {
                return Err(StaticsError::Unsupported(format!(
                    "statics models tendons routed through the proximal sections, and section `{}` routes its tendons per_section",
                    s.name
                )));
            }
            let first = tendons.len();
            tendons.extend(s.tendons.coefficients().map(|(x, y)| [x, y]));
            let (kse, kbt) = m.stiffness();
            segments.push(Segment {
                length: s.length,
                disks: m.disks,
                kse,
                kbt,
                first_tendon: first,
                end_tendon: tendons.len(),
            });
            sections.push((s.length, m));
        }
        Ok(Self {
            rod: Rod { segments, tendons },
            sections,
            chain: chain.clone(),
            base: *chain.base(),
            tool: *chain.tool(),
        })
    }

    /// The number of tendons (the length of [`Load::tensions`]).
    ///
    /// ```
    /// assert_eq!(cc_robot::statics::Statics::new(&cc_robot::presets::peer_robot()).unwrap().tendons(), 6);
    /// ```
    #[must_use]
    pub fn tendons(&self) -> usize {
        self.rod.tendons.len()
    }

    /// The rest length of the backbone (mm).
    ///
    /// ```
    /// assert_eq!(cc_robot::statics::Statics::new(&cc_robot::presets::peer_robot()).unwrap().length(), 400.0);
    /// ```
    #[must_use]
    pub fn length(&self) -> f64 {
        self.sections.iter().map(|(l, _)| l).sum()
    }

    /// Solves `model` for `load`.
    ///
    /// ```
    /// use cc_robot::statics::{Load, Statics, StaticsModel, StaticsOptions};
    /// let statics = Statics::new(&cc_robot::presets::peer_robot()).unwrap();
    /// let shape = statics.solve(&Load::tensions(vec![0.0, 0.0, 0.0, 1.0, 1.0, 0.0]), StaticsModel::ConstantCurvature, &StaticsOptions::default()).unwrap();
    /// let p = shape.tip_position(); // the peer's Cosserat rod: (67.165, 38.778, 389.783) mm
    /// assert!((p[0] - 67.165).abs() < 0.1 && (p[1] - 38.778).abs() < 0.1 && (p[2] - 389.783).abs() < 0.1);
    /// assert!(statics.solve(&Load::tensions(vec![1.0]), StaticsModel::Cosserat, &StaticsOptions::default()).is_err());
    /// ```
    pub fn solve(&self, load: &Load, model: StaticsModel, options: &StaticsOptions) -> Result<Shape, StaticsError> {
        load.check(self.tendons())?;
        match model {
            StaticsModel::ConstantCurvature => self.constant_curvature(load, options),
            StaticsModel::Cosserat => self.cosserat(load, options),
        }
    }

    /// The load's force scale (N), to which residuals are relative: tensions, tip force and
    /// tip moment over the length, plus a millionth of the stiffest axial stiffness `E A` (the
    /// rod's force is `E A` times a strain, so rounding alone leaves about `1e-16 E A`).
    fn force_scale(&self, load: &Load) -> f64 {
        let norm = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        let floor = self.rod.segments.iter().map(|s| s.kse[2]).fold(0.0, f64::max) * 1e-6;
        load.tensions.iter().sum::<f64>() + norm(load.tip_force) + norm(load.tip_moment) / self.length() + floor
    }

    /// The tip load in the frame of the first section's base (`base^-1`).
    fn local_load(&self, load: &Load) -> ([f64; 3], [f64; 3]) {
        let r: Quaternion<f64> = self.base.rotation().conj();
        (r.rotate(load.tip_force), r.rotate(load.tip_moment))
    }

    /// Base, local frames, tool: the frames in the base frame and the tip pose.
    fn place(
        &self,
        local: Vec<DualQuaternion<f64>>,
        end: DualQuaternion<f64>,
    ) -> (Vec<DualQuaternion<f64>>, DualQuaternion<f64>) {
        let disks = local.into_iter().map(|x| self.base * x).collect();
        (disks, self.base * end * self.tool)
    }
}
