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

use cc_description::{LinkSpec, Mechanics, PoseSpec};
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
/// assert!(matches!(Statics::new(&cc_robot::presets::paper_robot()), Err(StaticsError::Unsupported { .. })));
/// ```
#[derive(Debug, Clone)]
pub struct Statics {
    rod: Rod,
    /// Per section: rest length, `E I`, mechanics.
    sections: Vec<(f64, Mechanics)>,
    /// Per section: the turn about the backbone (rad) of the offsets between the first
    /// section and it; the rod's frame is continuous, each section's own frame turned by this.
    turns: Vec<f64>,
    /// The turn of the offsets between the first section and the end of the last one.
    end_turn: f64,
    chain: Chain,
    /// The robot's base followed by the offsets before the first section.
    base: DualQuaternion<f64>,
    /// The offsets after the last section followed by the robot's tool.
    tool: DualQuaternion<f64>,
}

/// The turn of `offset` about the backbone if it is one, with no shift (1e-9 mm).
fn pure_turn(offset: &PoseSpec) -> Option<f64> {
    offset.turn_about_backbone().filter(|_| offset.translation[2].abs() <= 1e-9)
}

impl Statics {
    /// Prepares `chain`. Statics models sections joined end to end, so:
    ///
    /// - every section needs [`Mechanics`];
    /// - offsets between sections must be turns about the backbone (z) with no shift, which
    ///   the tendons follow (offsets before the first section move the base, offsets after
    ///   the last one belong to the tool: any pose);
    /// - the tendons of every section after the first are routed `through` the proximal
    ///   sections (a `per_section` tendon's path through them is not described).
    ///
    /// Every unmet condition is reported at once, in [`StaticsError::Unsupported`]. The shape
    /// does not depend on the kinematic coordinates; `cc` reports its configuration with
    /// extensible sections at their rest length and no twist.
    ///
    /// ```
    /// use cc_robot::statics::{Statics, StaticsError};
    /// let s = Statics::new(&cc_robot::presets::peer_robot()).unwrap();
    /// assert_eq!(s.length(), 400.0);
    /// let e = Statics::new(&cc_robot::presets::paper_robot()).unwrap_err();
    /// assert!(matches!(&e, StaticsError::Unsupported { problems } if problems.len() == 3)); // 2 mechanics, 1 routing
    /// ```
    pub fn new(chain: &Chain) -> Result<Self, StaticsError> {
        let spec = chain.spec();
        let is_section = |l: &LinkSpec| matches!(l, LinkSpec::Section(_));
        let first = spec.links.iter().position(is_section).unwrap_or(0);
        let last = spec.links.iter().rposition(is_section).unwrap_or(0);
        let pose = |p: &PoseSpec| DualQuaternion::from_array(p.components());
        let (mut base, mut tool) = (*chain.base(), *chain.tool());
        let (mut segments, mut tendons, mut sections, mut turns) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let mut problems = Vec::new();
        let mut turn = 0.0;
        for (k, link) in spec.links.iter().enumerate() {
            let s = match link {
                LinkSpec::Offset(p) if k < first => {
                    base = base * pose(p);
                    continue;
                }
                LinkSpec::Offset(p) if k > last => {
                    tool = pose(p) * tool;
                    continue;
                }
                LinkSpec::Offset(p) => {
                    match pure_turn(p) {
                        Some(t) => turn += t,
                        None => problems.push(format!(
                            "links[{k}] is an offset between sections that is not a turn about the backbone (z) with no shift: statics models sections joined end to end"
                        )),
                    }
                    continue;
                }
                LinkSpec::Joint(j) => {
                    problems.push(format!("links[{k}] is the joint `{}`: statics models sections only", j.name));
                    continue;
                }
                LinkSpec::Section(s) => s,
            };
            if k > first && s.tendons.routing == Routing::PerSection {
                problems.push(format!(
                    "section `{}` routes its tendons per_section: statics models the tendons of every section after the first routed through the proximal sections (routing = \"through\")",
                    s.name
                ));
            }
            let Some(m) = s.mechanics else {
                problems.push(format!(
                    "section `{}` has no mechanics: statics needs `youngs_modulus`, `poisson` or `shear_modulus`, `backbone_radius` and `disks` on every section",
                    s.name
                ));
                continue;
            };
            let first_tendon = tendons.len();
            let (sin, cos) = f64::sin_cos(turn);
            tendons.extend(s.tendons.coefficients().map(|(x, y)| [cos * x - sin * y, sin * x + cos * y]));
            let (kse, kbt) = m.stiffness();
            segments.push(Segment {
                length: s.length,
                disks: m.disks,
                kse,
                kbt,
                first_tendon,
                end_tendon: tendons.len(),
            });
            sections.push((s.length, m));
            turns.push(turn);
        }
        if !problems.is_empty() {
            return Err(StaticsError::Unsupported { problems });
        }
        Ok(Self { rod: Rod { segments, tendons }, sections, turns, end_turn: turn, chain: chain.clone(), base, tool })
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

    /// The tendons' labels `l<section>.<tendon>` (from 1), in the order of
    /// [`Load::tensions`].
    ///
    /// ```
    /// let s = cc_robot::statics::Statics::new(&cc_robot::presets::peer_robot()).unwrap();
    /// assert_eq!(s.tendon_labels()[3], "l2.1");
    /// ```
    #[must_use]
    pub fn tendon_labels(&self) -> Vec<String> {
        crate::kinematics::Kinematics::space(&self.chain)
            .tendon_rows()
            .iter()
            .map(crate::space::TendonRow::label)
            .collect()
    }

    /// The tension vector (in the order of [`Load::tensions`]) with `named` tensions by
    /// tendon label and 0 N for the tendons not named.
    ///
    /// Errors: [`StaticsError::TendonLabel`] for a label the robot does not have or one given
    /// twice (the values themselves are checked by [`Load::check`]).
    ///
    /// ```
    /// use cc_robot::statics::{Statics, StaticsError};
    /// let s = Statics::new(&cc_robot::presets::peer_robot()).unwrap();
    /// assert_eq!(s.tensions_by_label(&[("l1.1", 2.0), ("l2.2", 1.0)]).unwrap(), [2.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
    /// let e = s.tensions_by_label(&[("l3.1", 1.0)]).unwrap_err();
    /// assert!(e.to_string().starts_with("unknown tendon label `l3.1`"));
    /// ```
    pub fn tensions_by_label(&self, named: &[(&str, f64)]) -> Result<Vec<f64>, StaticsError> {
        let known = self.tendon_labels();
        let mut tensions = vec![0.0; known.len()];
        let mut given = vec![false; known.len()];
        for &(label, value) in named {
            let problem =
                |problem| StaticsError::TendonLabel { problem, label: label.to_owned(), known: known.clone() };
            let i = known.iter().position(|k| k == label).ok_or_else(|| problem("unknown"))?;
            if std::mem::replace(&mut given[i], true) {
                return Err(problem("repeated"));
            }
            tensions[i] = value;
        }
        Ok(tensions)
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

    /// The rod's frames at the base disk and at every disk after it, and its end, placed in
    /// the base frame: each disk in its section's own frame (the rod's frame turned by the
    /// section's turn), then the tool.
    fn place(
        &self,
        rod_frames: Vec<DualQuaternion<f64>>,
        end: DualQuaternion<f64>,
    ) -> (Vec<DualQuaternion<f64>>, DualQuaternion<f64>) {
        let turn = |angle: f64| DualQuaternion::from_rotation(Quaternion::from_axis_angle([0.0, 0.0, 1.0], angle));
        let owner = std::iter::once(0)
            .chain(self.sections.iter().enumerate().flat_map(|(j, (_, m))| std::iter::repeat_n(j, m.disks)));
        let disks = rod_frames.into_iter().zip(owner).map(|(x, j)| self.base * x * turn(self.turns[j])).collect();
        (disks, self.base * end * turn(self.end_turn) * self.tool)
    }
}
