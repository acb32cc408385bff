//! Plans among obstacles: every point of a plan is checked at ten times the scene's sample
//! density; where the straight task-space path is blocked, the plan follows the closed-loop
//! controller's path around the obstacles instead.
//!
//! The detour: the controller ([`Controller`]) runs from the start to the target with the
//! scene's margin widened by [`DETOUR_SLACK`]; its path, resampled into at most
//! [`DETOUR_WAYPOINTS`] waypoints by length (in the solver's scaled coordinates), is joined by
//! a natural cubic spline in that length, and the spline is time-scaled by the quintic, so
//! `q`, `qd` and `qdd` are exact derivatives of one C2 curve. The spline is then checked like
//! any plan.

use cc_robot::{InBendingVector, Kinematics, Scene};

use super::points::{PlanFailure, TrajectoryPoint, point};
use super::{PlanOptions, quintic};
use crate::control::{ControlOptions, Controller};
use crate::error::PlanError;
use crate::ik::{IkTarget, StopReason, chain_of};

/// The extra margin (mm) of the controller's path, so that the spline through it keeps the
/// scene's own margin.
pub const DETOUR_SLACK: f64 = 1.0;
/// The most waypoints of a detour's spline.
pub const DETOUR_WAYPOINTS: usize = 400;
/// The most controller periods of a detour.
const DETOUR_STEPS: usize = 5000;
/// The controller's gain (1/s) on a detour's path: with its period of 0.01 s each state
/// closes 2% of the remaining error, so neighbouring states lie close together.
const DETOUR_GAIN: f64 = 2.0;

/// The first point of `points` (model coordinates) that leaves the limits or breaks the
/// margin, checked at ten times the scene's sample density (at most 1000 per section).
pub(super) fn check_points<K: Kinematics>(
    model: &K,
    scene: &Scene,
    points: &[TrajectoryPoint],
) -> Result<Option<PlanFailure>, PlanError> {
    let chain = chain_of(model)?;
    let fine = scene
        .clone()
        .with_points_per_section((10 * scene.sample_count(chain)).min(cc_robot::MAX_POINTS_PER_SECTION))
        .map_err(|e| PlanError::InvalidOption { name: "scene", message: e.to_string() })?;
    for (k, p) in points.iter().enumerate() {
        if let Some(v) = model.space().violation(&p.q) {
            return Ok(Some(PlanFailure { point: k, t: p.t, reason: format!("outside the limits: {v}") }));
        }
        let n = fine.nearest(chain, &p.q)?;
        if n.distance < scene.margin() {
            let (section, s) = n.point.section_and_s();
            return Ok(Some(PlanFailure {
                point: k,
                t: p.t,
                reason: format!(
                    "obstacle {} ({}) is {:.3} mm from section {section} at s = {s:.3}, inside the margin of {} mm",
                    n.obstacle,
                    scene.obstacles()[n.obstacle].kind(),
                    n.distance,
                    scene.margin()
                ),
            }));
        }
    }
    Ok(None)
}

/// A cubic spline through `(x_i, y_i)` (x increasing): value, slope and curvature. Natural
/// (C2) by default; monotone (Fritsch-Carlson, C1) for a coordinate that reaches one of its
/// limits, since a monotone cubic never leaves the range of the data on each interval and so
/// never crosses a limit that the waypoints keep.
struct Spline {
    x: Vec<f64>,
    y: Vec<f64>,
    /// Second derivatives at the knots (natural spline).
    m: Vec<f64>,
    /// Slopes at the knots (monotone spline), or `None`.
    slopes: Option<Vec<f64>>,
}

impl Spline {
    fn new(x: Vec<f64>, y: Vec<f64>) -> Self {
        let n = x.len();
        let mut m = vec![0.0; n];
        if n > 2 {
            // the tridiagonal system of the natural spline (Thomas algorithm)
            let (mut c, mut d) = (vec![0.0; n], vec![0.0; n]);
            for i in 1..n - 1 {
                let (h0, h1) = (x[i] - x[i - 1], x[i + 1] - x[i]);
                let a = h0 / 6.0;
                let b = (h0 + h1) / 3.0 - a * c[i - 1];
                c[i] = (h1 / 6.0) / b;
                let rhs = (y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0;
                d[i] = (rhs - a * d[i - 1]) / b;
            }
            for i in (1..n - 1).rev() {
                m[i] = d[i] - c[i] * m[i + 1];
            }
        }
        Self { x, y, m, slopes: None }
    }

    /// The monotone cubic Hermite spline: at each knot the weighted harmonic mean of the
    /// neighbouring secants (Fritsch and Butland), 0 where they differ in sign or one is 0;
    /// at the ends the end secants.
    fn monotone(x: Vec<f64>, y: Vec<f64>) -> Self {
        let n = x.len();
        let secant = |i: usize| (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
        let mut slopes = vec![0.0; n];
        if n >= 2 {
            slopes[0] = secant(0);
            slopes[n - 1] = secant(n - 2);
        }
        for i in 1..n.saturating_sub(1) {
            let (d0, d1) = (secant(i - 1), secant(i));
            let (h0, h1) = (x[i] - x[i - 1], x[i + 1] - x[i]);
            slopes[i] =
                if d0 * d1 > 0.0 { 3.0 * (h0 + h1) / ((2.0 * h1 + h0) / d0 + (h1 + 2.0 * h0) / d1) } else { 0.0 };
        }
        Self { m: vec![0.0; n], x, y, slopes: Some(slopes) }
    }

    fn eval(&self, t: f64) -> (f64, f64, f64) {
        let n = self.x.len();
        let i = self.x.partition_point(|&v| v <= t).clamp(1, n - 1) - 1;
        let h = self.x[i + 1] - self.x[i];
        if let Some(d) = &self.slopes {
            // cubic Hermite on the interval, u in [0, 1]
            let u = (t - self.x[i]) / h;
            let (y0, y1, d0, d1) = (self.y[i], self.y[i + 1], d[i] * h, d[i + 1] * h);
            let (u2, u3) = (u * u, u * u * u);
            let value = (2.0 * u3 - 3.0 * u2 + 1.0) * y0
                + (u3 - 2.0 * u2 + u) * d0
                + (-2.0 * u3 + 3.0 * u2) * y1
                + (u3 - u2) * d1;
            let slope = ((6.0 * u2 - 6.0 * u) * y0
                + (3.0 * u2 - 4.0 * u + 1.0) * d0
                + (-6.0 * u2 + 6.0 * u) * y1
                + (3.0 * u2 - 2.0 * u) * d1)
                / h;
            let curvature =
                ((12.0 * u - 6.0) * y0 + (6.0 * u - 4.0) * d0 + (6.0 - 12.0 * u) * y1 + (6.0 * u - 2.0) * d1) / (h * h);
            return (value, slope, curvature);
        }
        let (a, b) = ((self.x[i + 1] - t) / h, (t - self.x[i]) / h);
        let (m0, m1, y0, y1) = (self.m[i], self.m[i + 1], self.y[i], self.y[i + 1]);
        let value = a * y0 + b * y1 + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
        let slope = (y1 - y0) / h + ((1.0 - 3.0 * a * a) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0;
        let curvature = a * m0 + b * m1;
        (value, slope, curvature)
    }
}

/// The detour of a blocked plan (model coordinates), or where it fails.
pub(super) fn detour<K: Kinematics>(
    model: &K,
    start: &[f64],
    target: &IkTarget,
    options: &PlanOptions,
    scene: &Scene,
) -> Result<Result<Vec<TrajectoryPoint>, PlanFailure>, PlanError> {
    let mut wide = Scene::new(scene.obstacles().to_vec(), scene.margin() + DETOUR_SLACK)
        .map_err(|e| PlanError::InvalidOption { name: "scene", message: e.to_string() })?;
    if let Some(n) = scene.points_per_section() {
        wide = wide
            .with_points_per_section(n)
            .map_err(|e| PlanError::InvalidOption { name: "scene", message: e.to_string() })?;
    }
    // the start keeps the margin; the controller's path keeps the wider one where it can
    let control = ControlOptions {
        scene: Some(if crate::ik::nearest(model, &wide, start)?.distance >= wide.margin() {
            wide
        } else {
            scene.clone()
        }),
        tolerance: options.tolerance.max(1e-9),
        // small periods: the spline joins neighbouring states, which must lie close together
        gain: DETOUR_GAIN,
        ..ControlOptions::default()
    };
    let run = Controller::new(model, target.clone(), &control)?.run(start, DETOUR_STEPS)?;
    if run.stop != StopReason::Converged {
        let last = run.states.last().map_or([0.0; 3], |s| s.position);
        let gap = dq_core::vec3::distance(last, target.position);
        let why = match run.nearest {
            Some(n) if run.stop == StopReason::Obstructed => format!(
                "obstacle {} ({}) blocks the way: the controller stopped {gap:.3} mm from the target with section {} at s = {:.3} on the margin",
                n.obstacle,
                scene.obstacles()[n.obstacle].kind(),
                n.point.section_and_s().0,
                n.point.section_and_s().1
            ),
            _ => format!(
                "no way around the obstacles: the controller stopped {gap:.3} mm from the target ({})",
                run.stop.name()
            ),
        };
        // (the caller names the straight path's first blocked point and its time)
        return Ok(Err(PlanFailure { point: 0, t: 0.0, reason: why }));
    }
    let uv = if model.space().has_phi_delta() { InBendingVector::new(model) } else { None };
    let path: Vec<Vec<f64>> = match &uv {
        Some(uv) => run.states.iter().map(|s| uv.from_model(&s.q)).collect::<Result<_, _>>()?,
        None => run.states.iter().map(|s| s.q.clone()).collect(),
    };
    let space = match &uv {
        Some(uv) => uv.space(),
        None => model.space(),
    };
    let points = spline_points(space, &path, options, |q| model_position(model, uv.as_ref(), q))?;
    let mut converted = Vec::with_capacity(points.len());
    for p in points {
        converted.push(match &uv {
            Some(uv) => super::rates::to_model_coordinates(uv, p)?,
            None => p,
        });
    }
    Ok(Ok(converted))
}

fn model_position<K: Kinematics>(
    model: &K,
    uv: Option<&InBendingVector<'_, K>>,
    q: &[f64],
) -> Result<[f64; 3], PlanError> {
    Ok(match uv {
        Some(uv) => uv.position(q)?,
        None => model.position(q)?,
    })
}

/// The points of the spline through `path` (in `space`'s coordinates), time-scaled by the
/// quintic over `options.duration`.
fn spline_points(
    space: &cc_robot::ConfigurationSpace,
    path: &[Vec<f64>],
    options: &PlanOptions,
    position: impl Fn(&[f64]) -> Result<[f64; 3], PlanError>,
) -> Result<Vec<TrajectoryPoint>, PlanError> {
    let n = space.dof();
    // length along the path in scaled coordinates
    let mut length = vec![0.0; path.len()];
    for k in 1..path.len() {
        let step: f64 = (0..n).map(|j| ((path[k][j] - path[k - 1][j]) / space.scale(j)).powi(2)).sum::<f64>().sqrt();
        length[k] = length[k - 1] + step;
    }
    let total = length.last().copied().unwrap_or(0.0).max(f64::MIN_POSITIVE);
    // waypoints evenly by length, both ends kept
    let count = DETOUR_WAYPOINTS.min(path.len()).max(2);
    let mut picks: Vec<usize> = (0..count)
        .map(|w| {
            let goal = total * w as f64 / (count - 1) as f64;
            length.partition_point(|&l| l < goal).min(path.len() - 1)
        })
        .collect();
    picks.dedup();
    if picks.len() < 2 {
        picks = vec![0, path.len() - 1];
    }
    let x: Vec<f64> = picks.iter().map(|&i| length[i] / total).collect();
    // a coordinate whose waypoints reach one of its limits is interpolated monotonically, so
    // that it stays inside between them (a natural spline rings past the limit)
    let splines: Vec<Spline> = (0..n)
        .map(|j| {
            let y: Vec<f64> = picks.iter().map(|&i| path[i][j]).collect();
            let [lo, hi] = space.limits()[j];
            let reach = 1e-9 * (hi - lo).abs().max(1.0);
            let on_limit = y.iter().any(|&v| v <= lo + reach || v >= hi - reach);
            if on_limit { Spline::monotone(x.clone(), y) } else { Spline::new(x.clone(), y) }
        })
        .collect();
    let t_total = options.duration;
    let mut points = Vec::with_capacity(options.steps);
    for k in 0..options.steps {
        let tau = k as f64 / (options.steps - 1) as f64;
        let (s, sd, sdd) = quintic(tau);
        let (sd, sdd) = (sd / t_total, sdd / (t_total * t_total));
        let mut q = vec![0.0; n];
        let mut qd = vec![0.0; n];
        let mut qdd = vec![0.0; n];
        for (j, sp) in splines.iter().enumerate() {
            let (v, d1, d2) = sp.eval(s);
            q[j] = v;
            qd[j] = d1 * sd;
            qdd[j] = d2 * sd * sd + d1 * sdd;
        }
        if k + 1 == options.steps {
            q.clone_from(&path[path.len() - 1]);
        }
        let reached = position(&q)?;
        points.push(point(space, tau * t_total, (q, qd, qdd), reached, reached)?);
    }
    Ok(points)
}
