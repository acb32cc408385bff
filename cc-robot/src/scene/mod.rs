//! Obstacles around the robot and the backbone's clearance to them.
//!
//! A [`Scene`] is a list of [`Obstacle`]s (spheres, half-spaces, capsules, ports) in mm in
//! the robot's base frame, a safety margin and the number of sample points per section. Its
//! [`clearance`](Scene::clearance) is the signed distance of every sample point (and the tool
//! tip) to every obstacle, generic over the scalar so that forward AD through the chain gives
//! the exact distance Jacobian of each pair; [`distance_jacobians`](Scene::distance_jacobians)
//! computes the same rows from the point Jacobians of the backbone, in one walk.
//!
//! Owns the obstacles and their distances (`obstacle`), the scene and its sampling (this
//! file), scene files (`file`), clearances and their Jacobians (`clearance`) and its errors
//! (`error`). May use: `chain`, `kinematics` and `error`; the solvers that keep the margin
//! live in `planners`.

mod clearance;
mod error;
mod file;
mod obstacle;

pub use clearance::{Clearance, DistanceRow, PairDistance, SamplePoint};
pub use error::SceneError;
pub use obstacle::Obstacle;

use crate::chain::Chain;

/// How far (mm) the sampled clearance may be above the true clearance of the continuous
/// backbone, for the default number of sample points ([`Scene::sample_count`]).
pub const SAMPLING_TOLERANCE: f64 = 0.1;

/// The most sample points per section a scene may ask for (or the default may choose).
pub const MAX_POINTS_PER_SECTION: usize = 1000;

/// Obstacles, a margin every backbone point keeps, and the sampling of the backbone.
///
/// ```
/// use cc_robot::{Obstacle, Scene, presets};
/// let scene = Scene::new(vec![Obstacle::sphere([300.0, 0.0, 480.0], 50.0).unwrap()], 2.0).unwrap();
/// let robot = presets::paper_robot();
/// let c = scene.clearance(&robot, &[0.0; 4]).unwrap();
/// assert!((c.nearest.distance - 250.0).abs() < 1e-9); // the straight backbone at x = 0
/// assert!(c.keeps_margin(&scene));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    margin: f64,
    points_per_section: Option<usize>,
    obstacles: Vec<Obstacle>,
}

impl Scene {
    /// A scene of `obstacles` (each checked again and its normal made unit) with a safety
    /// `margin` (mm, at least 0), sampled by default ([`sample_count`](Self::sample_count)).
    ///
    /// Errors: no obstacle, a negative or non-finite margin, an invalid obstacle.
    ///
    /// ```
    /// use cc_robot::{Obstacle, Scene};
    /// assert!(Scene::new(vec![], 1.0).is_err());
    /// assert!(Scene::new(vec![Obstacle::sphere([0.0; 3], 1.0).unwrap()], -1.0).is_err());
    /// ```
    pub fn new(obstacles: Vec<Obstacle>, margin: f64) -> Result<Self, SceneError> {
        if !(margin.is_finite() && margin >= 0.0) {
            return Err(SceneError::invalid("margin", format!("must be a non-negative number of mm, got {margin}")));
        }
        if obstacles.is_empty() {
            return Err(SceneError::invalid("obstacles", "a scene needs at least one obstacle"));
        }
        let obstacles = obstacles.into_iter().map(Obstacle::validated).collect::<Result<_, _>>()?;
        Ok(Self { margin, points_per_section: None, obstacles })
    }

    /// The same scene sampled at `points` points per section (both ends included).
    ///
    /// Errors: fewer than 2 or more than [`MAX_POINTS_PER_SECTION`].
    ///
    /// ```
    /// use cc_robot::{Obstacle, Scene};
    /// let scene = Scene::new(vec![Obstacle::sphere([0.0; 3], 1.0).unwrap()], 1.0).unwrap();
    /// assert_eq!(scene.clone().with_points_per_section(20).unwrap().points_per_section(), Some(20));
    /// assert!(scene.with_points_per_section(1).is_err());
    /// ```
    pub fn with_points_per_section(self, points: usize) -> Result<Self, SceneError> {
        if !(2..=MAX_POINTS_PER_SECTION).contains(&points) {
            return Err(SceneError::invalid(
                "points_per_section",
                format!("must be 2 to {MAX_POINTS_PER_SECTION} points (both ends of a section), got {points}"),
            ));
        }
        Ok(Self { points_per_section: Some(points), ..self })
    }

    /// The safety margin (mm).
    ///
    /// ```
    /// # use cc_robot::{Obstacle, Scene};
    /// let scene = Scene::new(vec![Obstacle::sphere([0.0; 3], 1.0).unwrap()], 2.5).unwrap();
    /// assert_eq!(scene.margin(), 2.5);
    /// ```
    #[must_use]
    pub fn margin(&self) -> f64 {
        self.margin
    }

    /// The obstacles, in the order given (their indices name them in reports).
    ///
    /// ```
    /// # use cc_robot::{Obstacle, Scene};
    /// let scene = Scene::new(vec![Obstacle::sphere([0.0; 3], 1.0).unwrap()], 2.5).unwrap();
    /// assert_eq!(scene.obstacles()[0].kind(), "sphere");
    /// ```
    #[must_use]
    pub fn obstacles(&self) -> &[Obstacle] {
        &self.obstacles
    }

    /// The sample points per section asked for, `None` for the default.
    ///
    /// ```
    /// # use cc_robot::{Obstacle, Scene};
    /// let scene = Scene::new(vec![Obstacle::sphere([0.0; 3], 1.0).unwrap()], 2.5).unwrap();
    /// assert_eq!(scene.points_per_section(), None);
    /// ```
    #[must_use]
    pub fn points_per_section(&self) -> Option<usize> {
        self.points_per_section
    }

    /// The smallest radius of curvature (mm) of the distance to an obstacle near where a
    /// backbone keeps the margin: a ball's or capsule's radius plus the margin, the margin for
    /// a port (the distance to its rim, a circle), infinite for a half-space.
    fn tightest_radius(&self) -> f64 {
        let m = self.margin;
        self.obstacles
            .iter()
            .map(|o| match o {
                Obstacle::Sphere { radius, .. } | Obstacle::Capsule { radius, .. } => radius + m,
                Obstacle::Port { .. } => m,
                Obstacle::HalfSpace { .. } => f64::INFINITY,
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// A bound (mm) on how far the clearance sampled at `points` points per section can be
    /// above the true clearance of the continuous backbone, for every configuration the
    /// limits allow whose true clearance keeps the margin: between two samples `l` apart the distance along the arc can dip below
    /// the nearer sample by at most `l^2 / 8 * max |d''|`, and `|d''| <= kappa + 1 / rho`
    /// (`kappa` the section's largest curvature, `max_bending / shortest length`; `rho` the
    /// tightest radius of an obstacle's distance: a ball's or capsule's radius plus the
    /// margin; the margin for a port's rim). A port's crossing of a chord is off the arc's by
    /// at most the chord's sagitta, `kappa l^2 / 8`, within the same bound. Infinite when
    /// `rho` is 0 (a point obstacle, or a port, with no margin).
    ///
    /// ```
    /// use cc_robot::{Obstacle, Scene, presets};
    /// let wall = Scene::new(vec![Obstacle::half_space([0.0, 0.0, 2000.0], [0.0, 0.0, -1.0]).unwrap()], 1.0).unwrap();
    /// let robot = presets::paper_robot(); // 480 mm, bends up to pi/2: kappa = 3.27e-3 / mm
    /// let e = wall.sampling_error(&robot, 2);
    /// assert!((e - 480.0_f64.powi(2) / 8.0 * std::f64::consts::FRAC_PI_2 / 480.0).abs() < 1e-9);
    /// ```
    #[must_use]
    pub fn sampling_error(&self, chain: &Chain, points: usize) -> f64 {
        let rho = self.tightest_radius();
        chain
            .sections()
            .map(|s| {
                let [shortest, longest] = s.extension.unwrap_or([s.length, s.length]);
                let spacing = longest / (points.max(2) - 1) as f64;
                spacing * spacing / 8.0 * (s.max_bending / shortest + 1.0 / rho)
            })
            .fold(0.0, f64::max)
    }

    /// The sample points per section used on `chain`: the number asked for, or else the
    /// fewest whose [`sampling_error`](Self::sampling_error) is within
    /// [`SAMPLING_TOLERANCE`] (0.1 mm), at most [`MAX_POINTS_PER_SECTION`].
    ///
    /// ```
    /// use cc_robot::{Obstacle, Scene, presets};
    /// let robot = presets::paper_robot();
    /// let scene = Scene::new(vec![Obstacle::sphere([300.0, 0.0, 700.0], 50.0).unwrap()], 2.0).unwrap();
    /// let n = scene.sample_count(&robot);
    /// assert!(scene.sampling_error(&robot, n) <= 0.1 && scene.sampling_error(&robot, n - 1) > 0.1);
    /// ```
    #[must_use]
    pub fn sample_count(&self, chain: &Chain) -> usize {
        if let Some(n) = self.points_per_section {
            return n;
        }
        // the error falls like 1 / (n - 1)^2: solve for n, then step to the exact fewest
        let worst = self.sampling_error(chain, 2);
        if !worst.is_finite() {
            return MAX_POINTS_PER_SECTION;
        }
        let mut n =
            (1.0 + (worst / SAMPLING_TOLERANCE).sqrt()).ceil().clamp(2.0, MAX_POINTS_PER_SECTION as f64) as usize;
        while n > 2 && self.sampling_error(chain, n - 1) <= SAMPLING_TOLERANCE {
            n -= 1;
        }
        while n < MAX_POINTS_PER_SECTION && self.sampling_error(chain, n) > SAMPLING_TOLERANCE {
            n += 1;
        }
        n
    }
}
