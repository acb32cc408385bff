//! What a simulation runs: its time span and step, the spatial nodes, BDF-alpha's `alpha`,
//! gravity, damping, the stations recorded, the point loads held (and when they are let go)
//! and a command per tendon.

use super::{Command, DynamicsError, SpaceIntegrator};
use crate::statics::PointLoad;

/// The rod's damping and air drag, in SI as Till, Aloi and Rucker give them.
///
/// - `shear`: `B_se` (N s), the Kelvin-Voigt damping of shear and extension (x, y, z of
///   the cross-section): the internal force gains `B_se v_t`.
/// - `bending`: `B_bt` (N m^2 s), of bending and torsion: the internal moment gains
///   `B_bt u_t`.
/// - `air`: `C` (kg/m^2, that is N s^2/m^3 per m of rod), the quadratic drag `C q |q|`
///   per length against the cross-section's velocity `q` (body frame).
/// - `ratio`: `d` (s), damping proportional to each section's stiffness, added to the two
///   above: `B_se += d K_se`, `B_bt += d K_bt`. This is the damping of SoRoSim's
///   tip-release reference runs as opencr-mujoco applies them (their files' "damping
///   ratio" times the stiffness); every mode then decays at `d omega^2 / 2` (1/s).
///   SoRoSim's own material damping `eta` (Pa s) is `B_bt = eta diag(3 I, 3 I, J)`,
///   `B_se = eta diag(A, A, 3 A)`: the same in bending and extension for `d = 3 eta / E`.
///
/// ```
/// let d = cc_robot::dynamics::Damping::default();
/// assert_eq!((d.bending, d.ratio), ([0.0; 3], 0.0));
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Damping {
    /// `B_se` (N s).
    pub shear: [f64; 3],
    /// `B_bt` (N m^2 s).
    pub bending: [f64; 3],
    /// `C` (kg/m^2).
    pub air: [f64; 3],
    /// `d` (s): `B += d K` in every section.
    pub ratio: f64,
}

/// How a tendon is driven in time.
///
/// ```
/// use cc_robot::dynamics::{Command, Drive};
/// let pull = Drive::Displacement(Command::new(vec![(0.0, 0.0), (1.0, 5.0)]).unwrap());
/// assert!(matches!(pull, Drive::Displacement(_)));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum Drive {
    /// Displacement (mm, pull positive): the tension is solved for at every step (0 where
    /// the tendon goes slack).
    Displacement(Command),
    /// Tension (N, at least 0).
    Tension(Command),
}

/// A tendon's command, by label (`l1.1`: section 1, tendon 1).
///
/// ```
/// use cc_robot::dynamics::{Command, Drive, TendonCommand};
/// let c = TendonCommand { label: "l1.1".into(), drive: Drive::Tension(Command::constant(2.0)) };
/// assert_eq!(c.label, "l1.1");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct TendonCommand {
    /// The tendon's label.
    pub label: String,
    /// Its command.
    pub drive: Drive,
}

/// A point wrench held until a time, then released (`until: None`: held throughout).
///
/// ```
/// use cc_robot::dynamics::HeldLoad;
/// use cc_robot::statics::PointLoad;
/// let tip = HeldLoad { load: PointLoad::new(600.0, [0.0, 0.1, 0.0], [0.0; 3]), until: Some(0.0) };
/// assert!(tip.is_held(0.0) && !tip.is_held(0.001));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeldLoad {
    /// The wrench (force N, moment N mm) at its arc length, in its frame.
    pub load: PointLoad,
    /// The last time it acts (s).
    pub until: Option<f64>,
}

impl HeldLoad {
    /// Whether the load acts at time `t` (s): up to and including `until`.
    ///
    /// ```
    /// # use cc_robot::dynamics::HeldLoad; use cc_robot::statics::PointLoad;
    /// let held = HeldLoad { load: PointLoad::new(1.0, [0.0; 3], [0.0; 3]), until: None };
    /// assert!(held.is_held(1e9));
    /// ```
    #[must_use]
    pub fn is_held(&self, t: f64) -> bool {
        self.until.is_none_or(|u| t <= u)
    }
}

/// A simulation's settings and inputs. Units: s, mm, N, N mm; gravity m/s^2; damping SI
/// ([`Damping`]).
///
/// The simulation starts at `t = 0` from the static equilibrium under the loads held at
/// `t = 0` and the commands' values at `t = 0`, and takes `duration / dt` steps (rounded).
///
/// ```
/// let s = cc_robot::dynamics::Scenario::default();
/// assert_eq!((s.dt, s.nodes, s.alpha), (0.01, 100, 0.0));
/// assert_eq!(s.steps(), 100);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Simulated time (s).
    pub duration: f64,
    /// Time step (s).
    pub dt: f64,
    /// Spatial nodes over the backbone, base and tip included (at least 3); point loads,
    /// stations and section ends are nodes too.
    pub nodes: usize,
    /// The integration along the arc (RK4 by default; Euler as in Till's examples).
    pub space: SpaceIntegrator,
    /// BDF-alpha's `alpha`, in `[-0.5, 0]`: 0 is BDF2 (damps the highest frequencies),
    /// -0.5 the trapezoidal rule (damps none).
    pub alpha: f64,
    /// Gravity (m/s^2, base frame).
    pub gravity: [f64; 3],
    /// Damping and drag.
    pub damping: Damping,
    /// Arc lengths (mm from the base) whose poses every step records.
    pub stations: Vec<f64>,
    /// Point wrenches held, and released.
    pub loads: Vec<HeldLoad>,
    /// Commands by tendon label; a tendon not named carries no tension.
    pub tendons: Vec<TendonCommand>,
    /// Largest scaled residual of a step's shooting (force over the load's force scale,
    /// moment over force scale times length, tendon length errors over the length).
    pub tolerance: f64,
    /// Newton iterations per step.
    pub max_iterations: usize,
}

impl Default for Scenario {
    fn default() -> Self {
        Self {
            duration: 1.0,
            dt: 0.01,
            nodes: 100,
            space: SpaceIntegrator::Rk4,
            alpha: 0.0,
            gravity: [0.0; 3],
            damping: Damping::default(),
            stations: Vec::new(),
            loads: Vec::new(),
            tendons: Vec::new(),
            // the shooting of a stiff rod at small time steps amplifies rounding along the
            // arc (bending grows like exp((rho A c0^2 / E I)^(1/4) s): e^16 for SoRoSim's
            // steel rod at 1 ms), which leaves the tip's residual near 1e-8 of the force
            // scale; 1e-7 stays above it (5e-8 N for that rod, against Till's 1e-6)
            tolerance: 1e-7,
            max_iterations: 30,
        }
    }
}

/// Most spatial nodes (a larger count is refused before anything is allocated).
pub const MAX_NODES: usize = 100_000;
/// Most time steps of one scenario.
pub const MAX_STEPS: usize = 10_000_000;

impl Scenario {
    /// The number of time steps: `duration / dt`, rounded.
    ///
    /// ```
    /// let s = cc_robot::dynamics::Scenario { duration: 25.0, dt: 0.05, ..Default::default() };
    /// assert_eq!(s.steps(), 500);
    /// ```
    #[must_use]
    pub fn steps(&self) -> usize {
        let n = (self.duration / self.dt).round();
        if n.is_finite() && n >= 0.0 { n as usize } else { 0 }
    }

    /// Checks the settings that do not depend on the robot, each error naming its field.
    pub(crate) fn check(&self) -> Result<(), DynamicsError> {
        let bad = |field: &str, problem: String| Err(DynamicsError::Scenario { field: field.to_owned(), problem });
        if !(self.duration.is_finite() && self.duration >= 0.0) {
            return bad("duration", format!("must be a time of at least 0 s, got {}", self.duration));
        }
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return bad("dt", format!("must be a positive time (s), got {}", self.dt));
        }
        if self.steps() > MAX_STEPS {
            return bad("dt", format!("gives {} steps over {} s: at most {MAX_STEPS}", self.steps(), self.duration));
        }
        if !(3..=MAX_NODES).contains(&self.nodes) {
            return bad("nodes", format!("must be 3 to {MAX_NODES} spatial nodes, got {}", self.nodes));
        }
        if !(-0.5..=0.0).contains(&self.alpha) {
            return bad("alpha", format!("must be in [-0.5, 0] (BDF-alpha), got {}", self.alpha));
        }
        if self.gravity.iter().any(|g| !g.is_finite()) {
            return bad("gravity", format!("must be finite (m/s^2), got {:?}", self.gravity));
        }
        let d = &self.damping;
        for (name, v) in [("damping.shear", d.shear), ("damping.bending", d.bending), ("damping.air", d.air)] {
            if v.iter().any(|x| !(x.is_finite() && *x >= 0.0)) {
                return bad(name, format!("must be finite and at least 0, got {v:?}"));
            }
        }
        if !(d.ratio.is_finite() && d.ratio >= 0.0) {
            return bad("damping.ratio", format!("must be a time of at least 0 s, got {}", d.ratio));
        }
        if !(self.tolerance.is_finite() && self.tolerance > 0.0) {
            return bad("tolerance", format!("must be positive, got {}", self.tolerance));
        }
        if self.max_iterations == 0 {
            return bad("max_iterations", "must be at least 1".to_owned());
        }
        for (i, l) in self.loads.iter().enumerate() {
            if let Some(u) = l.until
                && !u.is_finite()
            {
                return bad(&format!("loads[{}].until", i + 1), format!("must be a finite time (s), got {u}"));
            }
        }
        for (i, t) in self.tendons.iter().enumerate() {
            if let Drive::Tension(c) = &t.drive
                && let Some((at, v)) = c.points().iter().find(|(_, v)| *v < 0.0)
            {
                return bad(
                    &format!("tendons[{}].tension", i + 1),
                    format!("is {v} N at t = {at} s: a tendon cannot push (tensions at least 0 N)"),
                );
            }
        }
        Ok(())
    }
}
