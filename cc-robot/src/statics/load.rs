//! The load on a robot: tendon tensions or displacements, gravity, distributed loads, and
//! point wrenches anywhere on the backbone.

use super::StaticsError;

/// The frame a point wrench is fixed in.
///
/// ```
/// use cc_robot::statics::LoadFrame;
/// assert_eq!(LoadFrame::parse("body"), Some(LoadFrame::Body));
/// assert_eq!(LoadFrame::Base.name(), "base");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum LoadFrame {
    /// Fixed in the robot's base frame (a weight, a spring to the world).
    #[default]
    Base,
    /// Following the backbone: in the frame of the backbone at the load's arc length (a
    /// tool's thrust, a follower load). At a section's disks this is the disk's frame.
    Body,
}

impl LoadFrame {
    /// `base` or `body`.
    ///
    /// ```
    /// assert_eq!(cc_robot::statics::LoadFrame::Body.name(), "body");
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Base => "base",
            Self::Body => "body",
        }
    }

    /// Parses `base` or `body`.
    ///
    /// ```
    /// assert_eq!(cc_robot::statics::LoadFrame::parse("world"), None);
    /// ```
    #[must_use]
    pub fn parse(word: &str) -> Option<Self> {
        match word {
            "base" => Some(Self::Base),
            "body" => Some(Self::Body),
            _ => None,
        }
    }
}

/// A wrench at one point of the backbone: force (N) and moment (N mm) at arc length `s`
/// (mm from the start of the first section), fixed in the base frame or following the
/// backbone.
///
/// ```
/// use cc_robot::statics::{LoadFrame, PointLoad};
/// let p = PointLoad::new(200.0, [0.0, 0.1, 0.0], [0.0; 3]).in_frame(LoadFrame::Body);
/// assert_eq!((p.s, p.frame), (200.0, LoadFrame::Body));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointLoad {
    /// Arc length of the point (mm from the start of the first section), in `[0, L]`.
    pub s: f64,
    /// Force (N).
    pub force: [f64; 3],
    /// Moment (N mm).
    pub moment: [f64; 3],
    /// The frame of `force` and `moment`.
    pub frame: LoadFrame,
}

impl PointLoad {
    /// A wrench at `s` mm fixed in the base frame.
    ///
    /// ```
    /// let p = cc_robot::statics::PointLoad::new(10.0, [1.0, 0.0, 0.0], [0.0; 3]);
    /// assert_eq!(p.frame, cc_robot::statics::LoadFrame::Base);
    /// ```
    #[must_use]
    pub fn new(s: f64, force: [f64; 3], moment: [f64; 3]) -> Self {
        Self { s, force, moment, frame: LoadFrame::Base }
    }

    /// The same wrench in `frame`.
    ///
    /// ```
    /// use cc_robot::statics::{LoadFrame, PointLoad};
    /// assert_eq!(PointLoad::new(1.0, [0.0; 3], [0.0; 3]).in_frame(LoadFrame::Body).frame, LoadFrame::Body);
    /// ```
    #[must_use]
    pub fn in_frame(mut self, frame: LoadFrame) -> Self {
        self.frame = frame;
        self
    }
}

/// The load on a robot.
///
/// - Tendon tensions (N, one per tendon in the order of `ccrobot tendons`: section by
///   section, each section's tendons in order), or for some tendons a commanded
///   displacement (mm, pull positive) whose tension the solver finds (see
///   [`with_displacement`](Self::with_displacement)).
/// - A force (N) and moment (N mm) at the end of the backbone, in the base frame.
/// - Gravity (m/s^2, base frame): the rod's weight `rho A g` per length from each section's
///   `density` (kg/m^3).
/// - Distributed force (N/mm) and moment (N mm/mm) per length, base frame, over the whole
///   backbone.
/// - Any number of [`PointLoad`]s.
///
/// ```
/// use cc_robot::statics::{Load, PointLoad};
/// let load = Load::tensions(vec![2.0, 0.0, 0.0])
///     .with_tip_force([0.0, 0.0, -1.0])
///     .with_gravity([0.0, 0.0, -9.81])
///     .with_point_load(PointLoad::new(100.0, [0.1, 0.0, 0.0], [0.0; 3]));
/// assert_eq!(load.tip_force[2], -1.0);
/// assert_eq!(load.tip_moment, [0.0; 3]);
/// assert_eq!(load.point_loads.len(), 1);
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Load {
    /// Tension of each tendon (N, at least 0); 0 for a displacement-driven tendon.
    pub tensions: Vec<f64>,
    /// Commanded displacement of each tendon (mm, pull positive), `None` where the tension
    /// is given; empty: every tension is given.
    pub displacements: Vec<Option<f64>>,
    /// Force at the end of the backbone (N, base frame).
    pub tip_force: [f64; 3],
    /// Moment at the end of the backbone (N mm, base frame).
    pub tip_moment: [f64; 3],
    /// Gravity (m/s^2, base frame).
    pub gravity: [f64; 3],
    /// Force per length over the backbone (N/mm, base frame).
    pub distributed_force: [f64; 3],
    /// Moment per length over the backbone (N mm/mm, base frame).
    pub distributed_moment: [f64; 3],
    /// Point wrenches.
    pub point_loads: Vec<PointLoad>,
}

impl Load {
    /// Tensions only, no other load.
    ///
    /// ```
    /// assert_eq!(cc_robot::statics::Load::tensions(vec![1.0; 6]).tip_force, [0.0; 3]);
    /// ```
    #[must_use]
    pub fn tensions(tensions: Vec<f64>) -> Self {
        Self { tensions, ..Self::default() }
    }

    /// The same load with a tip force (N, base frame).
    ///
    /// ```
    /// let l = cc_robot::statics::Load::tensions(vec![]).with_tip_force([1.0, 0.0, 0.0]);
    /// assert_eq!(l.tip_force, [1.0, 0.0, 0.0]);
    /// ```
    #[must_use]
    pub fn with_tip_force(mut self, force: [f64; 3]) -> Self {
        self.tip_force = force;
        self
    }

    /// The same load with a tip moment (N mm, base frame).
    ///
    /// ```
    /// let l = cc_robot::statics::Load::tensions(vec![]).with_tip_moment([0.0, 0.0, 5.0]);
    /// assert_eq!(l.tip_moment[2], 5.0);
    /// ```
    #[must_use]
    pub fn with_tip_moment(mut self, moment: [f64; 3]) -> Self {
        self.tip_moment = moment;
        self
    }

    /// The same load under gravity (m/s^2, base frame).
    ///
    /// ```
    /// let l = cc_robot::statics::Load::tensions(vec![]).with_gravity([0.0, 0.0, -9.81]);
    /// assert_eq!(l.gravity[2], -9.81);
    /// ```
    #[must_use]
    pub fn with_gravity(mut self, gravity: [f64; 3]) -> Self {
        self.gravity = gravity;
        self
    }

    /// The same load with a distributed force (N/mm) and moment (N mm/mm) per length, base
    /// frame.
    ///
    /// ```
    /// let l = cc_robot::statics::Load::tensions(vec![]).with_distributed([1e-4, 0.0, 0.0], [0.0; 3]);
    /// assert_eq!(l.distributed_force[0], 1e-4);
    /// ```
    #[must_use]
    pub fn with_distributed(mut self, force: [f64; 3], moment: [f64; 3]) -> Self {
        self.distributed_force = force;
        self.distributed_moment = moment;
        self
    }

    /// The same load with one more point wrench.
    ///
    /// ```
    /// use cc_robot::statics::{Load, PointLoad};
    /// let l = Load::tensions(vec![]).with_point_load(PointLoad::new(5.0, [0.0; 3], [1.0, 0.0, 0.0]));
    /// assert_eq!(l.point_loads[0].moment[0], 1.0);
    /// ```
    #[must_use]
    pub fn with_point_load(mut self, load: PointLoad) -> Self {
        self.point_loads.push(load);
        self
    }

    /// The same load with tendon `index` (from 0, in the order of the tensions) driven by a
    /// displacement of `mm` (pull positive: the tendon's end is drawn `mm` towards its
    /// motor) instead of a tension; its tension is set to 0 here and solved for.
    ///
    /// ```
    /// let l = cc_robot::statics::Load::tensions(vec![1.0, 0.0]).with_displacement(0, 5.0);
    /// assert_eq!(l.displacements, [Some(5.0), None]);
    /// assert_eq!(l.tensions, [0.0, 0.0]);
    /// ```
    #[must_use]
    pub fn with_displacement(mut self, index: usize, mm: f64) -> Self {
        let n = self.tensions.len().max(index + 1);
        self.tensions.resize(n, 0.0);
        self.displacements.resize(n, None);
        self.tensions[index] = 0.0;
        self.displacements[index] = Some(mm);
        self
    }

    /// The same load with the tendons driven as `displacements` says (one per tendon: a
    /// displacement in mm, or `None` for a tension-driven tendon; as
    /// [`Statics::displacements_by_label`](super::Statics::displacements_by_label) gives
    /// them). The tensions of the driven tendons are set to 0 here.
    ///
    /// ```
    /// let l = cc_robot::statics::Load::tensions(vec![1.0, 2.0]).with_displacements(vec![None, Some(3.0)]);
    /// assert_eq!((l.tensions, l.displacements), (vec![1.0, 0.0], vec![None, Some(3.0)]));
    /// ```
    #[must_use]
    pub fn with_displacements(mut self, displacements: Vec<Option<f64>>) -> Self {
        for (k, d) in displacements.iter().enumerate() {
            if d.is_some()
                && let Some(t) = self.tensions.get_mut(k)
            {
                *t = 0.0;
            }
        }
        self.displacements = displacements;
        self
    }

    /// [`with_displacements`](Self::with_displacements) for commands that also name
    /// tensions: a tendon given both a non-zero tension and a displacement is refused
    /// ([`StaticsError::DrivenTwice`]) rather than its tension dropped.
    ///
    /// ```
    /// use cc_robot::statics::{Load, StaticsError};
    /// let both = Load::tensions(vec![1.0, 0.0]).try_with_displacements(vec![Some(2.0), None]);
    /// assert_eq!(both, Err(StaticsError::DrivenTwice { index: 1 }));
    /// let ok = Load::tensions(vec![1.0, 0.0]).try_with_displacements(vec![None, Some(2.0)]).unwrap();
    /// assert_eq!(ok.tensions, [1.0, 0.0]);
    /// ```
    pub fn try_with_displacements(self, displacements: Vec<Option<f64>>) -> Result<Self, StaticsError> {
        match displacements.iter().zip(&self.tensions).position(|(d, t)| d.is_some() && *t != 0.0) {
            Some(i) => Err(StaticsError::DrivenTwice { index: i + 1 }),
            None => Ok(self.with_displacements(displacements)),
        }
    }

    /// `true` when some tendon is driven by a displacement.
    ///
    /// ```
    /// assert!(!cc_robot::statics::Load::tensions(vec![1.0]).has_displacements());
    /// ```
    #[must_use]
    pub fn has_displacements(&self) -> bool {
        self.displacements.iter().any(Option::is_some)
    }

    /// `true` when the load has gravity, distributed loads, point loads or displacements:
    /// anything beyond tensions and a tip wrench.
    ///
    /// ```
    /// assert!(cc_robot::statics::Load::tensions(vec![]).with_gravity([0.0, 0.0, -1.0]).has_more_than_tip_loads());
    /// ```
    #[must_use]
    pub fn has_more_than_tip_loads(&self) -> bool {
        self.gravity != [0.0; 3]
            || self.distributed_force != [0.0; 3]
            || self.distributed_moment != [0.0; 3]
            || !self.point_loads.is_empty()
            || self.has_displacements()
    }

    /// The load scaled by `k` (every tension, displacement, force, moment and gravity): the
    /// continuation path.
    ///
    /// ```
    /// let l = cc_robot::statics::Load::tensions(vec![2.0]).with_gravity([0.0, 0.0, -10.0]).scaled(0.5);
    /// assert_eq!((l.tensions[0], l.gravity[2]), (1.0, -5.0));
    /// ```
    #[must_use]
    pub fn scaled(&self, k: f64) -> Self {
        let times = |v: [f64; 3]| v.map(|x| x * k);
        Self {
            tensions: self.tensions.iter().map(|t| t * k).collect(),
            displacements: self.displacements.iter().map(|d| d.map(|d| d * k)).collect(),
            tip_force: times(self.tip_force),
            tip_moment: times(self.tip_moment),
            gravity: times(self.gravity),
            distributed_force: times(self.distributed_force),
            distributed_moment: times(self.distributed_moment),
            point_loads: self
                .point_loads
                .iter()
                .map(|p| PointLoad { force: times(p.force), moment: times(p.moment), ..*p })
                .collect(),
        }
    }

    /// Checks the load against a robot with `tendons` tendons and a backbone of `length`
    /// mm: counts, signs, finiteness and arc lengths.
    ///
    /// ```
    /// use cc_robot::statics::{Load, PointLoad, StaticsError};
    /// assert!(Load::tensions(vec![1.0, -1.0]).check(2, 100.0).is_err());
    /// assert_eq!(Load::tensions(vec![1.0]).check(2, 100.0), Err(StaticsError::TensionCount { expected: 2, got: 1 }));
    /// let beyond = Load::tensions(vec![]).with_point_load(PointLoad::new(101.0, [1.0, 0.0, 0.0], [0.0; 3]));
    /// assert!(beyond.check(0, 100.0).unwrap_err().to_string().contains("beyond the backbone"));
    /// ```
    pub fn check(&self, tendons: usize, length: f64) -> Result<(), StaticsError> {
        if self.tensions.len() != tendons {
            return Err(StaticsError::TensionCount { expected: tendons, got: self.tensions.len() });
        }
        if let Some((i, &t)) = self.tensions.iter().enumerate().find(|(_, t)| !(t.is_finite() && **t >= 0.0)) {
            return Err(StaticsError::Tension { index: i + 1, value: t });
        }
        if !self.displacements.is_empty() && self.displacements.len() != tendons {
            return Err(StaticsError::DisplacementCount { expected: tendons, got: self.displacements.len() });
        }
        for (i, d) in self.displacements.iter().enumerate() {
            match d {
                Some(d) if !d.is_finite() => return Err(StaticsError::Displacement { index: i + 1, value: *d }),
                Some(_) if self.tensions[i] != 0.0 => return Err(StaticsError::DrivenTwice { index: i + 1 }),
                _ => {}
            }
        }
        let vectors = [
            ("tip force (N)", self.tip_force),
            ("tip moment (N mm)", self.tip_moment),
            ("gravity (m/s^2)", self.gravity),
            ("distributed force (N/mm)", self.distributed_force),
            ("distributed moment (N mm/mm)", self.distributed_moment),
        ];
        for (what, value) in vectors {
            if value.iter().any(|v| !v.is_finite()) {
                return Err(StaticsError::Load { what, value });
            }
        }
        for (i, p) in self.point_loads.iter().enumerate() {
            if !(p.s.is_finite() && (0.0..=length).contains(&p.s)) {
                return Err(StaticsError::LoadPosition { index: i + 1, s: p.s, length });
            }
            for (what, value) in [("point force (N)", p.force), ("point moment (N mm)", p.moment)] {
                if value.iter().any(|v| !v.is_finite()) {
                    return Err(StaticsError::Load { what, value });
                }
            }
        }
        Ok(())
    }
}
