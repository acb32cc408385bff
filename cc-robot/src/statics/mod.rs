//! Statics: the shape of a robot under its tendons (tensions or displacements), gravity,
//! distributed loads and point wrenches anywhere on the backbone.
//!
//! Units: lengths mm, forces N, moments N mm, gravity m/s^2, densities kg/m^3, tendon
//! compliance 1/N (strain per newton).
//!
//! Two models, on the robot's own description (each section's [`Mechanics`]):
//!
//! - [`StaticsModel::ConstantCurvature`] (`cc`): each section an arc whose curvature is its
//!   bending moment over `E I`; the moment of the tendons crossing the section plus that of
//!   the tip load and of every point wrench beyond it about the section's midpoint, solved
//!   for all sections jointly by Newton (exact Jacobian by forward AD, dense solve by faer).
//!   The sections are inextensible. It carries tendon tensions and point wrenches; gravity,
//!   distributed loads and displacement-driven tendons are refused
//!   ([`StaticsError::NotInModel`]): they bend a section unevenly.
//! - [`StaticsModel::Cosserat`] (`cosserat`): the backbone as a Cosserat rod with shear,
//!   extension and continuously routed tendons (Rucker and Webster 2011), integrated by
//!   fixed-step RK4 and solved by shooting: Newton on the six unknown base strains (and the
//!   tension of every displacement-driven tendon), with the *exact* shooting Jacobian from
//!   integrations on 6-tangent duals, a backtracking line search, and load continuation
//!   where plain Newton does not converge. Gravity and distributed loads enter the rod's
//!   equations; point wrenches are exact jumps of the internal wrench; a displacement-driven
//!   tendon's path length plus its stretch matches its commanded length, or it goes slack.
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
pub(crate) mod drive;
mod error;
pub(crate) mod linalg;
mod load;
pub(crate) mod rod;
mod schedule;
mod sensitivity;
pub(crate) mod shooting;
mod station;

use cc_description::{LinkSpec, Mechanics, PoseSpec};
use dq_core::{DualQuaternion, Quaternion};

pub use error::StaticsError;
pub use load::{Load, LoadFrame, PointLoad};
pub use sensitivity::TipSensitivity;
pub use station::Station;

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
    /// Every tendon's tension (N), in the order of [`Load::tensions`]: given, or solved for
    /// a displacement-driven tendon.
    pub tensions: Vec<f64>,
    /// The displacement-driven tendons that went slack (tension 0: their command would need
    /// them to push), by index, with how much longer than its path each is (mm).
    pub slack: Vec<(usize, f64)>,
    /// The backbone at the arc lengths asked for, in their order.
    pub stations: Vec<Station>,
    /// `cc`: the bending vectors in the rod's frame, section by section.
    cc_bending: Option<Vec<f64>>,
    /// `cosserat`: the base strains `(v0, u0)` in the rod's frame.
    pub(crate) base_strains: [f64; 6],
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
    pub(crate) rod: Rod,
    /// Per section: rest length, `E I`, mechanics.
    pub(crate) sections: Vec<(f64, Mechanics)>,
    /// Per section: the turn about the backbone (rad) of the offsets between the first
    /// section and it; the rod's frame is continuous, each section's own frame turned by this.
    pub(crate) turns: Vec<f64>,
    /// The turn of the offsets between the first section and the end of the last one.
    pub(crate) end_turn: f64,
    chain: Chain,
    /// The robot's base followed by the offsets before the first section.
    pub(crate) base: DualQuaternion<f64>,
    /// The offsets after the last section followed by the robot's tool.
    pub(crate) tool: DualQuaternion<f64>,
    /// Per section: the weight per length per m/s^2 of gravity (N/mm / (m/s^2)), if it has a
    /// density.
    pub(crate) weights: Vec<Option<f64>>,
    /// Per tendon: compliance (1/N), pretension (N), and the arc length (mm) where it ends.
    pub(crate) tendon_mechanics: Vec<drive::TendonMechanics>,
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
        let (mut weights, mut tendon_mechanics) = (Vec::new(), Vec::new());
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
            if k > first && s.tendons.routing == Routing::PerSection && !s.tendons.angles.is_empty() {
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
            let end = sections.iter().map(|(l, _): &(f64, Mechanics)| l).sum::<f64>() + s.length;
            for _ in &s.tendons.angles {
                tendon_mechanics.push(drive::TendonMechanics {
                    compliance: m.tendon_compliance,
                    pretension: m.pretension,
                    end,
                    rest: end + m.motor_distance,
                    motor_distance: m.motor_distance,
                });
            }
            weights.push(m.weight_per_length(1.0));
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
        if !spec.links.iter().any(is_section) {
            problems.push("the robot has no section: statics models a backbone".to_owned());
        }
        if !problems.is_empty() {
            return Err(StaticsError::Unsupported { problems });
        }
        let mut statics = Self {
            rod: Rod { segments, tendons },
            sections,
            turns,
            end_turn: turn,
            chain: chain.clone(),
            base,
            tool,
            weights,
            tendon_mechanics,
        };
        statics.set_rest_lengths()?;
        Ok(statics)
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
        let mut tensions = vec![0.0; self.tendons()];
        for (i, value) in self.indices_by_label(named)? {
            tensions[i] = value;
        }
        Ok(tensions)
    }

    /// The displacement vector (in the order of [`Load::tensions`], for
    /// [`Load::displacements`]) with `named` displacements (mm, pull positive) by tendon
    /// label and `None` (tension-driven) for the tendons not named.
    ///
    /// Errors: [`StaticsError::TendonLabel`] for a label the robot does not have or one given
    /// twice.
    ///
    /// ```
    /// let s = cc_robot::statics::Statics::new(&cc_robot::presets::peer_robot()).unwrap();
    /// let d = s.displacements_by_label(&[("l2.1", -2.0)]).unwrap();
    /// assert_eq!(d, [None, None, None, Some(-2.0), None, None]);
    /// assert!(s.displacements_by_label(&[("l1.1", 1.0), ("l1.1", 2.0)]).is_err());
    /// ```
    pub fn displacements_by_label(&self, named: &[(&str, f64)]) -> Result<Vec<Option<f64>>, StaticsError> {
        let mut displacements = vec![None; self.tendons()];
        for (i, value) in self.indices_by_label(named)? {
            displacements[i] = Some(value);
        }
        Ok(displacements)
    }

    /// Each named value with its tendon's index; every label known and given once.
    fn indices_by_label(&self, named: &[(&str, f64)]) -> Result<Vec<(usize, f64)>, StaticsError> {
        let known = self.tendon_labels();
        let mut given = vec![false; known.len()];
        let mut out = Vec::with_capacity(named.len());
        for &(label, value) in named {
            let problem =
                |problem| StaticsError::TendonLabel { problem, label: label.to_owned(), known: known.clone() };
            let i = known.iter().position(|k| k == label).ok_or_else(|| problem("unknown"))?;
            if std::mem::replace(&mut given[i], true) {
                return Err(problem("repeated"));
            }
            out.push((i, value));
        }
        Ok(out)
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
        self.solve_with_stations(load, model, options, &[])
    }

    /// Solves `model` for `load` and reports the backbone at the arc lengths `stations` (mm
    /// from the start of the first section, each in `[0, L]`, any order) in
    /// [`Shape::stations`]. Stations are stops of the integration, so asking for them may
    /// move the Cosserat shape by the integrator's error (below 1e-9 mm for the presets).
    ///
    /// ```
    /// use cc_robot::statics::{Load, Statics, StaticsModel, StaticsOptions};
    /// let statics = Statics::new(&cc_robot::presets::peer_robot()).unwrap();
    /// let shape = statics.solve_with_stations(&Load::tensions(vec![0.0; 6]), StaticsModel::Cosserat, &StaticsOptions::default(), &[150.0, 0.0]).unwrap();
    /// assert_eq!(shape.stations[0].position(), [0.0, 0.0, 150.0]);
    /// assert_eq!(shape.stations[1].s, 0.0);
    /// assert!(statics.solve_with_stations(&Load::tensions(vec![0.0; 6]), StaticsModel::Cosserat, &StaticsOptions::default(), &[401.0]).is_err());
    /// ```
    pub fn solve_with_stations(
        &self,
        load: &Load,
        model: StaticsModel,
        options: &StaticsOptions,
        stations: &[f64],
    ) -> Result<Shape, StaticsError> {
        self.check(load, stations)?;
        match model {
            StaticsModel::ConstantCurvature => {
                cc::check_carried(load)?;
                let mut shape = self.constant_curvature(load, options)?;
                shape.stations = self.cc_stations(&shape, stations);
                Ok(shape)
            }
            StaticsModel::Cosserat => self.cosserat(load, options, stations),
        }
    }

    /// Checks `load` and `stations` against this robot: the load's own rules
    /// ([`Load::check`]), stations on the backbone, a density wherever gravity acts.
    fn check(&self, load: &Load, stations: &[f64]) -> Result<(), StaticsError> {
        let length = self.length();
        load.check(self.tendons(), length)?;
        if let Some((i, &s)) =
            stations.iter().enumerate().find(|(_, s)| !(s.is_finite() && (0.0..=length).contains(*s)))
        {
            return Err(StaticsError::StationPosition { index: i + 1, s, length });
        }
        if load.gravity != [0.0; 3]
            && let Some(j) = self.weights.iter().position(Option::is_none)
        {
            let section = self.chain.sections().nth(j).map(|s| s.name.clone()).unwrap_or_default();
            return Err(StaticsError::NoDensity { section });
        }
        Ok(())
    }

    /// The load's force scale (N), to which residuals are relative: tensions, tip force and
    /// tip moment over the length, plus a millionth of the stiffest axial stiffness `E A` (the
    /// rod's force is `E A` times a strain, so rounding alone leaves about `1e-16 E A`).
    fn force_scale(&self, load: &Load) -> f64 {
        let norm = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        let floor = self.rod.segments.iter().map(|s| s.kse[2]).fold(0.0, f64::max) * 1e-6;
        let length = self.length();
        let weight: f64 = self.sections.iter().zip(&self.weights).map(|((l, _), w)| l * w.unwrap_or(0.0)).sum::<f64>()
            * norm(load.gravity);
        let distributed = length * (norm(load.distributed_force) + norm(load.distributed_moment) / length);
        let points: f64 = load.point_loads.iter().map(|p| norm(p.force) + norm(p.moment) / length).sum();
        let pretensions: f64 = load
            .displacements
            .iter()
            .zip(&self.tendon_mechanics)
            .filter(|(d, _)| d.is_some())
            .map(|(_, t)| t.pretension)
            .sum();
        load.tensions.iter().sum::<f64>()
            + norm(load.tip_force)
            + norm(load.tip_moment) / length
            + weight
            + distributed
            + points
            + pretensions
            + floor
    }

    /// A base-frame vector in the frame of the first section's base (`base^-1`), the rod's
    /// local frame.
    pub(crate) fn to_local(&self, v: [f64; 3]) -> [f64; 3] {
        self.base.rotation().conj().rotate(v)
    }

    /// The tip load in the rod's local frame.
    fn local_load(&self, load: &Load) -> ([f64; 3], [f64; 3]) {
        (self.to_local(load.tip_force), self.to_local(load.tip_moment))
    }

    /// A vector given in the frame of the section that holds arc length `s` in the rod's
    /// body frame there (turned by the section's turn).
    pub(crate) fn section_to_rod(&self, s: f64, v: [f64; 3]) -> [f64; 3] {
        Quaternion::from_axis_angle([0.0, 0.0, 1.0], self.turn_at(s)).rotate(v)
    }

    /// The turn (rad) of the section that holds arc length `s` (an inner section's end
    /// belongs to that section).
    fn turn_at(&self, s: f64) -> f64 {
        let mut end = 0.0;
        for ((length, _), turn) in self.sections.iter().zip(&self.turns) {
            end += length;
            if s <= end {
                return *turn;
            }
        }
        self.end_turn
    }

    /// A rod frame at arc length `s` placed in the base frame, turned like its section.
    pub(crate) fn place_at(&self, s: f64, rod_frame: DualQuaternion<f64>) -> DualQuaternion<f64> {
        let turn = DualQuaternion::from_rotation(Quaternion::from_axis_angle([0.0, 0.0, 1.0], self.turn_at(s)));
        self.base * rod_frame * turn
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
