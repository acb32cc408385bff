//! A trajectory and its points, with the tendons' motion at each.

use dq_core::vec3;

use crate::error::PlanError;

/// One point of a trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct TrajectoryPoint {
    /// Time (s).
    pub t: f64,
    /// Coordinates.
    pub q: Vec<f64>,
    /// Coordinate velocities (per s).
    pub qd: Vec<f64>,
    /// Coordinate accelerations (per s^2).
    pub qdd: Vec<f64>,
    /// The planned tip position (mm).
    pub planned: [f64; 3],
    /// The tip position the configuration reaches (mm).
    pub reached: [f64; 3],
    /// `|planned - reached|` (mm).
    pub error: f64,
    /// Tendon shortenings (mm), in the order of `ccrobot tendons` (section by section).
    pub tendons: Vec<f64>,
    /// Their rates (mm/s), `J_l qd`, exact.
    pub tendons_d: Vec<f64>,
    /// Their accelerations (mm/s^2), `J_l qdd + J_l_dot qd`, exact.
    pub tendons_dd: Vec<f64>,
}

/// A planned trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// Coordinate labels (`phi1, delta1, ...`).
    pub labels: Vec<String>,
    /// The unit of each coordinate: `rad`, or `mm` for arc lengths and prismatic joints.
    pub units: Vec<&'static str>,
    /// Tendon labels (`l1.1, l1.2, ...`: section.tendon, from 1), the order of the points'
    /// tendon values.
    pub tendon_labels: Vec<String>,
    /// The points, in time order.
    pub points: Vec<TrajectoryPoint>,
    /// Whether every IK solve converged (within the limits: every point always is).
    pub converged: bool,
    /// The first point whose IK did not converge, and why.
    pub failure: Option<PlanFailure>,
}

/// Where and why a task-space plan could not follow its path.
///
/// ```
/// let f = planners::trajectory::PlanFailure { point: 7, t: 0.14, reason: "the closest configuration within the limits is 1.2 mm away".into() };
/// assert_eq!(f.to_string(), "point 7 (t = 0.14 s): the closest configuration within the limits is 1.2 mm away");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PlanFailure {
    /// The point's index (0 is the start).
    pub point: usize,
    /// Its time (s).
    pub t: f64,
    /// What the IK found there.
    pub reason: String,
}

impl std::fmt::Display for PlanFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "point {} (t = {} s): {}", self.point, self.t, self.reason)
    }
}

impl Trajectory {
    /// The largest tracking error (mm).
    ///
    /// ```
    /// use cc_robot::presets;
    /// use planners::trajectory::{PlanOptions, plan_task_space};
    /// let robot = presets::paper_robot();
    /// let t = plan_task_space(&robot, None, &planners::IkTarget::position(presets::PAPER_P2), &PlanOptions::default()).unwrap();
    /// assert!(t.max_error() < 1e-6);
    /// ```
    #[must_use]
    pub fn max_error(&self) -> f64 {
        self.points.iter().map(|p| p.error).fold(0.0, f64::max)
    }

    /// CSV text with a header: `step,t`, the coordinates by label (`phi1,delta1,...`), their
    /// rates (`phi1_d,...`) and accelerations (`phi1_dd,...`), the planned and reached
    /// positions, `error_mm`, and every tendon's shortening, rate and acceleration
    /// (`l1.1,...`, `l1.1_d,...`, `l1.1_dd,...`: section.tendon).
    ///
    /// ```
    /// use cc_robot::presets;
    /// use planners::trajectory::{PlanOptions, plan_task_space};
    /// let t = plan_task_space(&presets::paper_robot(), None, &planners::IkTarget::position(presets::PAPER_P2), &PlanOptions::default()).unwrap();
    /// let csv = t.to_csv();
    /// assert!(csv.starts_with("step,t,phi1,delta1,phi2,delta2,phi1_d"));
    /// assert!(csv.lines().next().unwrap().ends_with("l2.4_dd"));
    /// assert_eq!(csv.lines().count(), 51);
    /// ```
    #[must_use]
    pub fn to_csv(&self) -> String {
        let mut header = vec!["step".to_owned(), "t".to_owned()];
        for suffix in ["", "_d", "_dd"] {
            header.extend(self.labels.iter().map(|l| format!("{l}{suffix}")));
        }
        header.extend(["planned_x", "planned_y", "planned_z", "x", "y", "z", "error_mm"].map(String::from));
        for suffix in ["", "_d", "_dd"] {
            header.extend(self.tendon_labels.iter().map(|l| format!("{l}{suffix}")));
        }
        let mut out = header.join(",");
        out.push('\n');
        for (k, p) in self.points.iter().enumerate() {
            let mut row = vec![k.to_string(), format!("{}", p.t)];
            row.extend(p.q.iter().chain(&p.qd).chain(&p.qdd).map(|v| format!("{v}")));
            row.extend(p.planned.iter().chain(&p.reached).map(|v| format!("{v}")));
            row.push(format!("{:e}", p.error));
            row.extend(p.tendons.iter().chain(&p.tendons_d).chain(&p.tendons_dd).map(|v| format!("{v}")));
            out.push_str(&row.join(","));
            out.push('\n');
        }
        out
    }
}

/// The tendon labels `l<section>.<tendon>` (from 1), in the order of the tendon rows.
pub(super) fn tendon_labels(space: &cc_robot::ConfigurationSpace) -> Vec<String> {
    space.tendon_rows().iter().map(cc_robot::TendonRow::label).collect()
}

/// A point with its tendon shortenings, rates and accelerations from `q`, `qd`, `qdd`
/// (`space` is the space of those coordinates); `error` is `|planned - reached|`.
pub(super) fn point(
    space: &cc_robot::ConfigurationSpace,
    t: f64,
    (q, qd, qdd): (Vec<f64>, Vec<f64>, Vec<f64>),
    planned: [f64; 3],
    reached: [f64; 3],
) -> Result<TrajectoryPoint, PlanError> {
    let m = space.tendon_motion(&q, &qd, &qdd)?;
    Ok(TrajectoryPoint {
        t,
        q,
        qd,
        qdd,
        planned,
        reached,
        error: vec3::distance(planned, reached),
        tendons: m.shortening,
        tendons_d: m.rate,
        tendons_dd: m.acceleration,
    })
}
