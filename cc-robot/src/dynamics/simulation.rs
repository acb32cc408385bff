//! The simulation: a robot and a scenario prepared once, then stepped in time. Each step is
//! the boundary-value problem of the rod at the new time (BDF-alpha in time, RK4 or Euler
//! over the grid), solved by Newton on the base strains and the driven tendons' tensions
//! with the exact Jacobian from one pass on duals, warm-started from the previous step.

use dq_core::{DualQuaternion, DualVec, Quaternion};

use super::bdf::BdfAlpha;
use super::energy::energy;
use super::grid::Grid;
use super::model::{Inputs, MAX_TENDONS, MAX_UNKNOWNS, Model};
use super::pde::{Material, Rates, State};
use super::{Drive, DynamicsError, Energy, Scenario};
use crate::chain::Chain;
use crate::statics::{Load, LoadFrame, Statics, StaticsOptions, Station};

/// The robot at one instant.
///
/// ```
/// let s = cc_robot::dynamics::Snapshot::default();
/// assert_eq!(s.t, 0.0);
/// assert!(s.stations.is_empty());
/// ```
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Snapshot {
    /// Time (s).
    pub t: f64,
    /// The scenario's stations, in its order (poses in the base frame, mm).
    pub stations: Vec<Station>,
    /// The tip pose (the end of the backbone followed by the tool).
    pub tip: DualQuaternion<f64>,
    /// Every tendon's tension (N), in label order: commanded, or solved where driven by
    /// displacement.
    pub tensions: Vec<f64>,
    /// The displacement-driven tendons that are slack now, by index.
    pub slack: Vec<usize>,
    /// Newton iterations of the step (0 for the initial equilibrium's own solve count).
    pub iterations: usize,
    /// The rod's mechanical energy (kinetic, strain, gravitational; N mm).
    pub energy: Energy,
}

impl Snapshot {
    /// The tip position (mm).
    ///
    /// ```
    /// assert_eq!(cc_robot::dynamics::Snapshot::default().tip_position(), [0.0; 3]);
    /// ```
    #[must_use]
    pub fn tip_position(&self) -> [f64; 3] {
        self.tip.translation()
    }
}

/// Per tendon: how it is driven.
#[derive(Debug, Clone, PartialEq)]
enum TendonDrive {
    /// Not named: no tension.
    Idle,
    Given(Drive),
}

/// A robot in time under a [`Scenario`].
///
/// ```
/// use cc_robot::dynamics::{Scenario, Simulation};
/// let rod = cc_robot::Chain::from_toml(include_str!("../../robots/sorosim_steel.toml")).unwrap();
/// // the steel rod clamped horizontally (gravity across it) and let go from straight
/// let scenario = Scenario { duration: 0.02, dt: 0.01, nodes: 21, gravity: [-9.81, 0.0, 0.0], ..Default::default() };
/// let mut sim = Simulation::new(&rod, &scenario).unwrap();
/// // the initial state is the equilibrium under gravity: it sags, and stays there
/// let start = sim.snapshot().tip_position();
/// assert!(start[0] < -30.0);
/// let end = sim.run().unwrap().last().unwrap().tip_position();
/// assert!((end[0] - start[0]).abs() < 1e-6);
/// ```
#[derive(Debug, Clone)]
pub struct Simulation {
    model: Model,
    scenario: Scenario,
    bdf: BdfAlpha,
    drives: Vec<TendonDrive>,
    /// Per column: the rates of the present step and of the one before, and the history.
    rates: Vec<[f64; 18]>,
    previous: Vec<[f64; 18]>,
    history: Vec<[f64; 18]>,
    /// Per column: the state of the present step.
    states: Vec<State<f64>>,
    /// Scratch of the Newton trials.
    trial_states: Vec<State<f64>>,
    trial_rates: Vec<[f64; 18]>,
    /// Each driven tendon's gap (mm) at the last f64 pass.
    trial_gaps: [f64; MAX_TENDONS],
    /// The unknowns of the present step, and of the one before (for the first guess).
    x: [f64; MAX_UNKNOWNS],
    x_before: [f64; MAX_UNKNOWNS],
    /// The shooting Jacobian of the last converged step.
    jacobian_cache: Option<[[f64; MAX_UNKNOWNS]; MAX_UNKNOWNS]>,
    unknowns: usize,
    /// Per tendon, this step's inputs.
    tensions: Vec<f64>,
    displacements: Vec<Option<f64>>,
    /// Per inner point load: its wrench now.
    points: Vec<([f64; 3], [f64; 3])>,
    /// The scenario's loads: inner ones by index into `points`, or at the tip.
    load_places: Vec<LoadPlace>,
    step: usize,
    snapshot: Snapshot,
}

/// Where a scenario load acts in the rod's terms.
#[derive(Debug, Clone, Copy, PartialEq)]
enum LoadPlace {
    /// At the clamp: nothing moves.
    Base,
    /// An inner point load: its index.
    Inner(usize),
    /// At the tip (fixed in the base frame, or following the body).
    Tip { body: bool },
}

/// `a x = b` for the `n` x `n` leading block, by Gaussian elimination with partial
/// pivoting; `None` for a singular matrix.
fn solve_dense(
    mut a: [[f64; MAX_UNKNOWNS]; MAX_UNKNOWNS],
    mut b: [f64; MAX_UNKNOWNS],
    n: usize,
) -> Option<[f64; MAX_UNKNOWNS]> {
    for k in 0..n {
        let p = (k..n).max_by(|&i, &j| a[i][k].abs().total_cmp(&a[j][k].abs()))?;
        if a[p][k] == 0.0 || !a[p][k].is_finite() {
            return None;
        }
        a.swap(k, p);
        b.swap(k, p);
        for i in k + 1..n {
            let f = a[i][k] / a[k][k];
            for j in k..n {
                a[i][j] -= f * a[k][j];
            }
            b[i] -= f * b[k];
        }
    }
    for k in (0..n).rev() {
        let s: f64 = (k + 1..n).map(|j| a[k][j] * b[j]).sum();
        b[k] = (b[k] - s) / a[k][k];
    }
    Some(b)
}

impl Simulation {
    /// Prepares `chain` for `scenario` and solves the initial equilibrium (the loads held at
    /// `t = 0`, the commands' values at `t = 0`) in the simulation's own discretisation.
    ///
    /// Errors: [`DynamicsError::Scenario`] for a setting out of range (each names its field);
    /// [`DynamicsError::Statics`] for a robot statics cannot model, an unknown or repeated
    /// tendon label, a load or station off the backbone, gravity without a density;
    /// [`DynamicsError::Unsupported`] for a section without a density (the rod's mass) or
    /// more than ten tendons; [`DynamicsError::StepNotConverged`] if the initial equilibrium
    /// is not found.
    ///
    /// ```
    /// use cc_robot::dynamics::{DynamicsError, Scenario, Simulation};
    /// let peer = cc_robot::presets::peer_robot(); // no density: no mass
    /// let e = Simulation::new(&peer, &Scenario::default()).unwrap_err();
    /// assert!(matches!(e, DynamicsError::Unsupported { .. }));
    /// ```
    pub fn new(chain: &Chain, scenario: &Scenario) -> Result<Self, DynamicsError> {
        scenario.check()?;
        let statics = Statics::new(chain)?;
        let length = statics.length();
        let count = statics.tendons();
        let mut problems = Vec::new();
        if count > MAX_TENDONS {
            problems.push(format!("the robot has {count} tendons: the dynamics takes at most {MAX_TENDONS}"));
        }
        for (s, (_, m)) in chain.sections().zip(&statics.sections) {
            if m.density.is_none() {
                problems
                    .push(format!("section `{}` has no `density` (kg/m^3): the dynamics needs the rod's mass", s.name));
            }
        }
        if !problems.is_empty() {
            return Err(DynamicsError::Unsupported { problems });
        }
        // every load and station checked against the backbone (the statics' rules)
        let mut all = Load::tensions(vec![0.0; count]).with_gravity(scenario.gravity);
        for held in &scenario.loads {
            all = all.with_point_load(held.load);
        }
        all.check(count, length)?;
        if let Some((i, &s)) =
            scenario.stations.iter().enumerate().find(|(_, s)| !(s.is_finite() && (0.0..=length).contains(*s)))
        {
            return Err(crate::statics::StaticsError::StationPosition { index: i + 1, s, length }.into());
        }
        let drives = Self::drives(&statics, scenario)?;
        let driven: Vec<bool> =
            drives.iter().map(|d| matches!(d, TendonDrive::Given(Drive::Displacement(_)))).collect();
        let driven_tendons: Vec<usize> = (0..count).filter(|&i| driven[i]).collect();
        let slack_scales = driven_tendons.iter().map(|&i| statics.slack_scale(i)).collect();
        let bdf = BdfAlpha::new(scenario.dt, scenario.alpha);
        let materials = Self::materials(&statics, scenario);
        let (mut inner, mut point_body, mut load_places) = (Vec::new(), Vec::new(), Vec::new());
        for held in &scenario.loads {
            let p = held.load;
            let body = p.frame == LoadFrame::Body;
            load_places.push(if p.s <= 0.0 {
                LoadPlace::Base
            } else if p.s >= length {
                LoadPlace::Tip { body }
            } else {
                inner.push(p.s);
                point_body.push(body);
                LoadPlace::Inner(inner.len() - 1)
            });
        }
        let grid = Grid::new(&statics.rod.segments, scenario.nodes, &inner, &scenario.stations, scenario.space);
        let columns = grid.columns;
        let unknowns = 6 + driven_tendons.len();
        let model = Model { statics, materials, grid, point_body, driven_tendons, slack_scales };
        let mut sim = Self {
            model,
            scenario: scenario.clone(),
            bdf,
            drives,
            rates: vec![[0.0; 18]; columns],
            previous: vec![[0.0; 18]; columns],
            history: vec![[0.0; 18]; columns],
            states: vec![[0.0; 19]; columns],
            trial_states: vec![[0.0; 19]; columns],
            trial_rates: vec![[0.0; 18]; columns],
            trial_gaps: [0.0; MAX_TENDONS],
            x: [0.0; MAX_UNKNOWNS],
            x_before: [0.0; MAX_UNKNOWNS],
            jacobian_cache: None,
            unknowns,
            tensions: vec![0.0; count],
            displacements: vec![None; count],
            points: vec![([0.0; 3], [0.0; 3]); inner.len()],
            load_places,
            step: 0,
            snapshot: Snapshot::default(),
        };
        sim.initial_equilibrium()?;
        Ok(sim)
    }

    /// Each tendon's drive from the scenario's commands by label.
    fn drives(statics: &Statics, scenario: &Scenario) -> Result<Vec<TendonDrive>, DynamicsError> {
        let named: Vec<(&str, f64)> = scenario.tendons.iter().map(|t| (t.label.as_str(), 0.0)).collect();
        // unknown or repeated labels are refused here, naming the robot's labels
        statics.tensions_by_label(&named)?;
        let labels = statics.tendon_labels();
        Ok(labels
            .iter()
            .map(|l| match scenario.tendons.iter().find(|t| &t.label == l) {
                Some(t) => TendonDrive::Given(t.drive.clone()),
                None => TendonDrive::Idle,
            })
            .collect())
    }

    /// Each segment's material in the units of the rod's equations: damping from SI
    /// (`B_bt` N m^2 s to N mm^2 s, `C` kg/m^2 to t/mm^2) plus the stiffness-proportional
    /// part (`d K`, already N s and N mm^2 s), masses in tonnes, gravity in the rod's local
    /// frame.
    fn materials(statics: &Statics, scenario: &Scenario) -> Vec<Material> {
        let gravity = statics.to_local(scenario.gravity);
        let d = &scenario.damping;
        statics
            .rod
            .segments
            .iter()
            .zip(&statics.sections)
            .zip(&statics.weights)
            .map(|((seg, (_, m)), w)| {
                let rho = m.density.unwrap_or(0.0) * 1e-12; // kg/m^3 to t/mm^3
                let i = m.second_moment();
                Material {
                    kse: seg.kse,
                    kbt: seg.kbt,
                    bse: std::array::from_fn(|i| d.shear[i] + d.ratio * seg.kse[i]),
                    bbt: std::array::from_fn(|i| d.bending[i] * 1e6 + d.ratio * seg.kbt[i]),
                    drag: d.air.map(|c| c * 1e-9),
                    rho_a: rho * m.area(),
                    rho_j: [rho * i, rho * i, 2.0 * rho * i],
                    force: gravity.map(|g| g * w.unwrap_or(0.0)),
                }
            })
            .collect()
    }

    /// Sets this step's inputs (tensions, displacements, point loads) for time `t`, and
    /// returns the tip wrenches (fixed, body) in the rod's terms.
    #[allow(clippy::type_complexity)]
    fn set_inputs(&mut self, t: f64) -> (([f64; 3], [f64; 3]), ([f64; 3], [f64; 3])) {
        for (i, d) in self.drives.iter().enumerate() {
            (self.tensions[i], self.displacements[i]) = match d {
                TendonDrive::Idle => (0.0, None),
                TendonDrive::Given(Drive::Tension(c)) => (c.at(t), None),
                TendonDrive::Given(Drive::Displacement(c)) => (0.0, Some(c.at(t))),
            };
        }
        let statics = &self.model.statics;
        let (mut fixed, mut body) = (([0.0; 3], [0.0; 3]), ([0.0; 3], [0.0; 3]));
        let add = |a: &mut ([f64; 3], [f64; 3]), f: [f64; 3], m: [f64; 3]| {
            *a = (dq_core::vec3::add(a.0, f), dq_core::vec3::add(a.1, m));
        };
        for (held, place) in self.scenario.loads.iter().zip(&self.load_places) {
            let p = held.load;
            let on = held.is_held(t);
            let (f, m) = if on { (p.force, p.moment) } else { ([0.0; 3], [0.0; 3]) };
            let (f, m) = match p.frame {
                LoadFrame::Base => (statics.to_local(f), statics.to_local(m)),
                LoadFrame::Body => (statics.section_to_rod(p.s, f), statics.section_to_rod(p.s, m)),
            };
            match *place {
                LoadPlace::Base => {}
                LoadPlace::Inner(i) => self.points[i] = (f, m),
                LoadPlace::Tip { body: false } => add(&mut fixed, f, m),
                LoadPlace::Tip { body: true } => add(&mut body, f, m),
            }
        }
        (fixed, body)
    }

    /// The force scale (N) of this step's residual: the tensions, the driven tendons'
    /// present tensions and pretensions, the rod's weight, the loads, and a millionth of the
    /// stiffest `E A`.
    fn force_scale(&self) -> f64 {
        let norm = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        let statics = &self.model.statics;
        let floor = statics.rod.segments.iter().map(|s| s.kse[2]).fold(0.0, f64::max) * 1e-6;
        let weight: f64 = statics.sections.iter().zip(&self.model.materials).map(|((l, _), m)| l * norm(m.force)).sum();
        let driven: f64 = self
            .model
            .driven_tendons
            .iter()
            .enumerate()
            .map(|(k, &i)| self.x[6 + k].abs().max(statics.tendon(i).pretension))
            .sum();
        let loads: f64 =
            self.scenario.loads.iter().map(|l| norm(l.load.force) + norm(l.load.moment) / statics.length()).sum();
        self.tensions.iter().sum::<f64>() + driven + weight + loads + floor
    }

    /// The scaled size of a residual.
    fn size(&self, r: &[f64], force_scale: f64) -> f64 {
        let length = self.model.statics.length();
        let f = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt() / force_scale;
        let m = (r[3] * r[3] + r[4] * r[4] + r[5] * r[5]).sqrt() / (force_scale * length);
        let l2: f64 = r[6..self.unknowns].iter().map(|e| (e / length).powi(2)).sum();
        let size = (f * f + m * m + l2).sqrt();
        if size.is_nan() { f64::INFINITY } else { size }
    }

    /// The residual at `x` in f64, the columns recorded into the trial buffers.
    fn residual(&mut self, x: &[f64], inputs: &Inputs<'_>) -> [f64; MAX_UNKNOWNS] {
        let (states, rates) = (&mut self.trial_states, &mut self.trial_rates);
        let out = self.model.integrate(x, inputs, |col, y: &State<f64>, z: &Rates<f64>| {
            states[col] = *y;
            rates[col] = *z;
        });
        self.trial_gaps = out.gaps;
        out.residual
    }

    /// The residual and its Jacobian at `x`: one pass on duals of `N` tangents.
    fn pass<const N: usize>(
        model: &Model,
        x: &[f64],
        inputs: &Inputs<'_>,
    ) -> ([f64; MAX_UNKNOWNS], [[f64; MAX_UNKNOWNS]; MAX_UNKNOWNS]) {
        let mut seeded = [DualVec::<f64, N>::constant(0.0); MAX_UNKNOWNS];
        for i in 0..N {
            seeded[i] = DualVec::seeded(x[i], i);
        }
        let out = model.integrate(&seeded[..N], inputs, |_, _, _| {});
        let mut r = [0.0; MAX_UNKNOWNS];
        let mut j = [[0.0; MAX_UNKNOWNS]; MAX_UNKNOWNS];
        for row in 0..N {
            r[row] = out.residual[row].re;
            j[row][..N].copy_from_slice(&out.residual[row].eps);
        }
        (r, j)
    }

    /// [`pass`](Self::pass) for this problem's number of unknowns.
    fn jacobian(&self, x: &[f64], inputs: &Inputs<'_>) -> ([f64; MAX_UNKNOWNS], [[f64; MAX_UNKNOWNS]; MAX_UNKNOWNS]) {
        let m = &self.model;
        match self.unknowns {
            6 => Self::pass::<6>(m, x, inputs),
            7 => Self::pass::<7>(m, x, inputs),
            8 => Self::pass::<8>(m, x, inputs),
            9 => Self::pass::<9>(m, x, inputs),
            10 => Self::pass::<10>(m, x, inputs),
            11 => Self::pass::<11>(m, x, inputs),
            12 => Self::pass::<12>(m, x, inputs),
            13 => Self::pass::<13>(m, x, inputs),
            14 => Self::pass::<14>(m, x, inputs),
            15 => Self::pass::<15>(m, x, inputs),
            _ => Self::pass::<16>(m, x, inputs),
        }
    }

    /// Newton with backtracking on this step's shooting from `self.x`; on success the
    /// solution's columns are in the trial buffers and `self.x` is the solution.
    fn newton(&mut self, t: f64, c0: f64) -> Result<usize, DynamicsError> {
        let (tip_fixed, tip_body) = self.set_inputs(t);
        let history = std::mem::take(&mut self.history);
        let tensions = std::mem::take(&mut self.tensions);
        let displacements = std::mem::take(&mut self.displacements);
        let points = std::mem::take(&mut self.points);
        let result = {
            let inputs = Inputs {
                c0,
                history: &history,
                tensions: &tensions,
                displacements: &displacements,
                points: &points,
                tip_fixed,
                tip_body,
            };
            self.newton_with(t, &inputs)
        };
        (self.history, self.tensions, self.displacements, self.points) = (history, tensions, displacements, points);
        result
    }

    /// Newton's method with the Jacobian kept from the previous step (or iterate) while it
    /// still contracts the residual by half per step, refreshed by one dual pass where it
    /// does not, and backtracking on a fresh Jacobian.
    fn newton_with(&mut self, t: f64, inputs: &Inputs<'_>) -> Result<usize, DynamicsError> {
        let n = self.unknowns;
        let tolerance = self.scenario.tolerance;
        let scale = self.force_scale();
        let mut x = self.x;
        let mut r = self.residual(&x[..n], inputs);
        let mut size = self.size(&r, scale);
        let (mut j, mut fresh) = match self.jacobian_cache {
            Some(j) => (j, false),
            None => (self.jacobian(&x[..n], inputs).1, true),
        };
        let mut best = size;
        let mut iterations = 0;
        while size > tolerance && iterations < self.scenario.max_iterations {
            iterations += 1;
            let minus: [f64; MAX_UNKNOWNS] = std::array::from_fn(|i| -r[i]);
            let step = solve_dense(j, minus, n);
            let mut accepted = false;
            if let Some(dx) = step {
                let mut lambda = 1.0;
                for _ in 0..if fresh { 30 } else { 1 } {
                    let trial: [f64; MAX_UNKNOWNS] = std::array::from_fn(|i| x[i] + lambda * dx[i]);
                    let rt = self.residual(&trial[..n], inputs);
                    let st = self.size(&rt, scale);
                    // a kept Jacobian must halve the residual; a fresh one only lower it
                    if st < if fresh { size } else { 0.5 * size } {
                        (x, r, size) = (trial, rt, st);
                        accepted = true;
                        break;
                    }
                    lambda *= 0.5;
                }
            }
            best = best.min(size);
            if !accepted {
                if fresh {
                    break;
                }
                // the kept Jacobian is stale: a fresh one at x (the last f64 pass was a
                // rejected trial, so x's columns are recomputed when it converges)
                (r, j) = self.jacobian(&x[..n], inputs);
                size = self.size(&r, scale);
                fresh = true;
                if size <= tolerance {
                    self.residual(&x[..n], inputs);
                }
                continue;
            }
            fresh = false;
        }
        if size <= tolerance {
            self.x = x;
            self.jacobian_cache = Some(j);
            return Ok(iterations);
        }
        self.jacobian_cache = None;
        Err(DynamicsError::StepNotConverged { t, iterations, residual: best, tolerance, advice: self.advice() })
    }

    /// How much the shooting amplifies a perturbation along the rod at this time step:
    /// `exp(sum over segments of (rho A c0^2 / (E I + c0 B_bt))^(1/4) length)`, the growth
    /// of bending in the semi-discretised rod (with the first step's and the later steps'
    /// larger `c0`).
    fn amplification(&self) -> f64 {
        let c0 = self.bdf.c0.max(self.bdf.first_c0());
        let exponent: f64 = self
            .model
            .materials
            .iter()
            .zip(&self.model.statics.rod.segments)
            .map(|(m, seg)| {
                let stiffness = (m.kbt[0] + c0 * m.bbt[0]).min(m.kbt[1] + c0 * m.bbt[1]);
                (m.rho_a * c0 * c0 / stiffness).powf(0.25) * seg.length
            })
            .sum();
        exponent.exp()
    }

    /// The advice of a step that did not converge.
    fn advice(&self) -> String {
        let amplification = self.amplification();
        if amplification >= 1e6 {
            format!(
                "at this dt the shooting amplifies rounding about {amplification:.0e}-fold along the rod (a stiff, light rod at a small time step): a larger dt or damping lowers it"
            )
        } else {
            "a smaller dt or more nodes may help".to_owned()
        }
    }

    /// The initial equilibrium: the statics' Cosserat solve for the start, refined in the
    /// simulation's discretisation with `c0 = 0` and no history; the history of a first
    /// implicit Euler step from rest.
    fn initial_equilibrium(&mut self) -> Result<(), DynamicsError> {
        self.set_inputs(0.0);
        let mut load = Load::tensions(self.tensions.clone()).with_gravity(self.scenario.gravity);
        load = load.try_with_displacements(self.displacements.clone())?;
        for held in self.scenario.loads.iter().filter(|l| l.is_held(0.0)) {
            load = load.with_point_load(held.load);
        }
        let (_, start) = self.model.statics.cosserat_from(&load, &StaticsOptions::default(), &[], None)?;
        self.x[..start.len()].copy_from_slice(&start);
        let iterations = self.newton(0.0, 0.0)?;
        self.accept(0.0, iterations);
        for col in 0..self.rates.len() {
            self.previous[col] = self.rates[col];
            for k in 0..18 {
                self.history[col][k] = self.bdf.first_history(self.rates[col][k]);
            }
        }
        Ok(())
    }

    /// Takes the trial buffers as the present step's solution and fills the snapshot.
    fn accept(&mut self, t: f64, iterations: usize) {
        std::mem::swap(&mut self.states, &mut self.trial_states);
        std::mem::swap(&mut self.rates, &mut self.trial_rates);
        let statics = &self.model.statics;
        let frame = |y: &State<f64>| {
            DualQuaternion::from_rotation_translation(Quaternion::new(y[3], y[4], y[5], y[6]), [y[0], y[1], y[2]])
        };
        let snap = &mut self.snapshot;
        snap.t = t;
        snap.iterations = iterations;
        snap.stations.clear();
        for (&s, &col) in self.scenario.stations.iter().zip(&self.model.grid.station_columns) {
            snap.stations.push(Station { s, pose: statics.place_at(s, frame(&self.states[col])) });
        }
        snap.energy = energy(&self.model.grid, &self.model.materials, &self.states);
        let tip = self.states[self.states.len() - 1];
        let turn = DualQuaternion::from_rotation(Quaternion::from_axis_angle([0.0, 0.0, 1.0], statics.end_turn));
        snap.tip = statics.base * frame(&tip) * turn * statics.tool;
        snap.tensions.clear();
        snap.tensions.extend_from_slice(&self.tensions);
        snap.slack.clear();
        for (k, &i) in self.model.driven_tendons.iter().enumerate() {
            // slack where the complementarity's tension branch is the active one: the
            // tendon is longer than its path, its tension 0 to the solver's tolerance
            let tau = self.x[6 + k];
            let slack = tau * self.model.slack_scales[k] <= self.trial_gaps[k];
            snap.tensions[i] = if slack { 0.0 } else { tau };
            if slack {
                snap.slack.push(i);
            }
        }
    }

    /// Advances one time step and returns the new snapshot. After the first step it
    /// allocates nothing on the heap (the buffers are the simulation's own).
    ///
    /// Errors: [`DynamicsError::StepNotConverged`]; the simulation stays at the last
    /// converged step.
    ///
    /// ```
    /// use cc_robot::dynamics::{Scenario, Simulation};
    /// let rod = cc_robot::Chain::from_toml(include_str!("../../robots/sorosim_steel.toml")).unwrap();
    /// let mut sim = Simulation::new(&rod, &Scenario { nodes: 11, ..Default::default() }).unwrap();
    /// assert_eq!(sim.step().unwrap().t, 0.01);
    /// ```
    pub fn step(&mut self) -> Result<&Snapshot, DynamicsError> {
        let t = (self.step + 1) as f64 * self.scenario.dt;
        // the first guess extrapolates the last two steps linearly
        let now = self.x;
        if self.step > 0 {
            for i in 0..self.unknowns {
                self.x[i] = 2.0 * now[i] - self.x_before[i];
            }
        }
        // the first step is implicit Euler (see `bdf`): a load let go at t = 0 accelerates
        // the rod at once, which BDF-alpha's start at rest would lag by O(dt)
        let c0 = if self.step == 0 { self.bdf.first_c0() } else { self.bdf.c0 };
        let iterations = match self.newton(t, c0) {
            Ok(k) => k,
            Err(e) => {
                self.x = now;
                return Err(e);
            }
        };
        self.x_before = now;
        let first = self.step == 0;
        self.step += 1;
        self.accept(t, iterations);
        for col in 0..self.rates.len() {
            for k in 0..18 {
                let (now, before, h) = (self.rates[col][k], self.previous[col][k], self.history[col][k]);
                self.history[col][k] =
                    if first { self.bdf.after_first(now, before) } else { self.bdf.advance(now, before, h) };
            }
            self.previous[col] = self.rates[col];
        }
        Ok(&self.snapshot)
    }

    /// The present snapshot (after [`new`](Self::new): the initial equilibrium).
    ///
    /// ```
    /// # use cc_robot::dynamics::{Scenario, Simulation};
    /// # let rod = cc_robot::Chain::from_toml(include_str!("../../robots/sorosim_steel.toml")).unwrap();
    /// let sim = Simulation::new(&rod, &Scenario { nodes: 11, ..Default::default() }).unwrap();
    /// assert_eq!(sim.snapshot().tip_position(), [0.0, 0.0, 600.0]); // no gravity: straight
    /// ```
    #[must_use]
    pub fn snapshot(&self) -> &Snapshot {
        &self.snapshot
    }

    /// Whether every step of the scenario has been taken.
    ///
    /// ```
    /// # use cc_robot::dynamics::{Scenario, Simulation};
    /// # let rod = cc_robot::Chain::from_toml(include_str!("../../robots/sorosim_steel.toml")).unwrap();
    /// let sim = Simulation::new(&rod, &Scenario { duration: 0.0, nodes: 11, ..Default::default() }).unwrap();
    /// assert!(sim.is_done());
    /// ```
    #[must_use]
    pub fn is_done(&self) -> bool {
        self.step >= self.scenario.steps()
    }

    /// Runs the remaining steps and returns every snapshot, the present one first.
    ///
    /// Errors: the first step that does not converge.
    ///
    /// ```
    /// # use cc_robot::dynamics::{Scenario, Simulation};
    /// # let rod = cc_robot::Chain::from_toml(include_str!("../../robots/sorosim_steel.toml")).unwrap();
    /// let mut sim = Simulation::new(&rod, &Scenario { duration: 0.05, nodes: 11, ..Default::default() }).unwrap();
    /// assert_eq!(sim.run().unwrap().len(), 6);
    /// ```
    pub fn run(&mut self) -> Result<Vec<Snapshot>, DynamicsError> {
        self.run_with(|_| {})
    }

    /// [`run`](Self::run), calling `progress` after every step (for a progress bar).
    ///
    /// ```
    /// # use cc_robot::dynamics::{Scenario, Simulation};
    /// # let rod = cc_robot::Chain::from_toml(include_str!("../../robots/sorosim_steel.toml")).unwrap();
    /// let mut sim = Simulation::new(&rod, &Scenario { duration: 0.03, nodes: 11, ..Default::default() }).unwrap();
    /// let mut seen = 0;
    /// sim.run_with(|_| seen += 1).unwrap();
    /// assert_eq!(seen, 3);
    /// ```
    pub fn run_with(&mut self, mut progress: impl FnMut(&Snapshot)) -> Result<Vec<Snapshot>, DynamicsError> {
        let mut out = Vec::with_capacity(self.scenario.steps() - self.step.min(self.scenario.steps()) + 1);
        out.push(self.snapshot.clone());
        while !self.is_done() {
            let s = self.step()?;
            progress(s);
            out.push(s.clone());
        }
        Ok(out)
    }

    /// The scenario.
    ///
    /// ```
    /// # use cc_robot::dynamics::{Scenario, Simulation};
    /// # let rod = cc_robot::Chain::from_toml(include_str!("../../robots/sorosim_steel.toml")).unwrap();
    /// let sim = Simulation::new(&rod, &Scenario { nodes: 11, ..Default::default() }).unwrap();
    /// assert_eq!(sim.scenario().nodes, 11);
    /// ```
    #[must_use]
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The backbone now: every node's position (mm, base frame), base to tip (for figures;
    /// it allocates).
    ///
    /// ```
    /// # use cc_robot::dynamics::{Scenario, Simulation};
    /// # let rod = cc_robot::Chain::from_toml(include_str!("../../robots/sorosim_steel.toml")).unwrap();
    /// let sim = Simulation::new(&rod, &Scenario { nodes: 11, ..Default::default() }).unwrap();
    /// let backbone = sim.backbone();
    /// assert_eq!(backbone.len(), 12); // 11 nodes and one more after the section end
    /// assert_eq!(backbone[11], [0.0, 0.0, 600.0]);
    /// ```
    #[must_use]
    pub fn backbone(&self) -> Vec<[f64; 3]> {
        let base = &self.model.statics.base;
        self.model
            .grid
            .node_columns
            .iter()
            .map(|&c| base.transform_point([self.states[c][0], self.states[c][1], self.states[c][2]]))
            .collect()
    }

    /// The tendons' labels, in the order of [`Snapshot::tensions`].
    ///
    /// ```
    /// # use cc_robot::dynamics::{Scenario, Simulation};
    /// # let rod = cc_robot::Chain::from_toml(include_str!("../../robots/sorosim_steel.toml")).unwrap();
    /// let sim = Simulation::new(&rod, &Scenario { nodes: 11, ..Default::default() }).unwrap();
    /// assert!(sim.tendon_labels().is_empty());
    /// ```
    #[must_use]
    pub fn tendon_labels(&self) -> Vec<String> {
        self.model.statics.tendon_labels()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::{Command, HeldLoad, TendonCommand};
    use crate::statics::PointLoad;

    #[test]
    fn the_step_jacobian_is_the_finite_difference_one() {
        let robot = Chain::from_toml(include_str!("../../robots/till_dynamics.toml")).unwrap();
        let pull = Command::new(vec![(0.0, 0.0), (0.2, 8.0)]).unwrap();
        let scenario = Scenario {
            duration: 1.0,
            dt: 0.05,
            nodes: 30,
            gravity: [-9.81, 0.0, 2.0],
            damping: crate::dynamics::Damping { shear: [1e-3; 3], bending: [5e-4; 3], air: [1e-4; 3], ratio: 1e-4 },
            loads: vec![
                HeldLoad { load: PointLoad::new(300.0, [0.01, 0.02, 0.0], [0.5, 0.0, 0.0]), until: None },
                HeldLoad {
                    load: PointLoad::new(714.4, [0.0, 0.01, 0.0], [0.0; 3]).in_frame(LoadFrame::Body),
                    until: None,
                },
            ],
            tendons: vec![
                TendonCommand { label: "l1.1".into(), drive: Drive::Displacement(pull) },
                TendonCommand { label: "l1.2".into(), drive: Drive::Tension(Command::constant(0.5)) },
            ],
            ..Default::default()
        };
        let mut sim = Simulation::new(&robot, &scenario).unwrap();
        for _ in 0..4 {
            sim.step().unwrap();
        }
        // the problem of the next step, moving: the history is not at rest
        let t = 5.0 * scenario.dt;
        let (tip_fixed, tip_body) = sim.set_inputs(t);
        let inputs = Inputs {
            c0: sim.bdf.c0,
            history: &sim.history,
            tensions: &sim.tensions,
            displacements: &sim.displacements,
            points: &sim.points,
            tip_fixed,
            tip_body,
        };
        let n = sim.unknowns;
        assert_eq!(n, 7);
        let x: Vec<f64> = sim.x[..n].to_vec();
        let (r0, j) = sim.jacobian(&x, &inputs);
        let f = |y: &[f64]| sim.model.integrate(y, &inputs, |_, _, _| {}).residual;
        assert_eq!(f(&x)[..n], r0[..n]);
        for c in 0..n {
            let h = if c < 6 { 1e-7 } else { 1e-5 };
            let at = |k: f64| {
                let mut y = x.clone();
                y[c] += k * h;
                f(&y)
            };
            let (p1, m1, p2, m2) = (at(1.0), at(-1.0), at(2.0), at(-2.0));
            let scale = (0..n).map(|r| j[r][c].abs()).fold(0.0, f64::max);
            for r in 0..n {
                let fd = (8.0 * (p1[r] - m1[r]) - (p2[r] - m2[r])) / (12.0 * h);
                assert!((fd - j[r][c]).abs() <= 1e-5 * scale, "row {r} column {c}: AD {} vs FD {fd}", j[r][c]);
            }
        }
    }
}
