//! The clearance of a configuration: every sample point's signed distance to every obstacle,
//! generic over the scalar, and the distance Jacobians of the pairs near an obstacle.

use dq_core::{DualQuaternion, Scalar, gradient};

use super::{Obstacle, Scene};
use crate::chain::Chain;
use crate::error::RobotError;
use crate::kinematics::Kinematics;

/// Where on the robot a distance is measured.
///
/// ```
/// use cc_robot::SamplePoint;
/// assert_eq!(SamplePoint::Backbone { section: 1, s: 0.5 }.section_and_s(), (1, 0.5));
/// assert_eq!(SamplePoint::Backbone { section: 1, s: 0.5 }.name(), "backbone");
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SamplePoint {
    /// A sample point of section `section` (0-based) at arc fraction `s`.
    Backbone {
        /// The section (0-based, among sections).
        section: usize,
        /// The arc fraction in `[0, 1]`.
        s: f64,
    },
    /// The tool tip, where the tool is not the last section's tip.
    Tool {
        /// The last section (the tool is fixed to its tip).
        section: usize,
    },
    /// Where the chord from a sample point to the next crosses a port's wall (`s`
    /// interpolated along the chord; the distance is the hole's radius minus the crossing's
    /// distance from its centre).
    Crossing {
        /// The section of the chord's first point.
        section: usize,
        /// The arc fraction of the crossing.
        s: f64,
    },
}

impl SamplePoint {
    /// The section and arc fraction (1 for the tool).
    ///
    /// ```
    /// assert_eq!(cc_robot::SamplePoint::Tool { section: 1 }.section_and_s(), (1, 1.0));
    /// ```
    #[must_use]
    pub fn section_and_s(&self) -> (usize, f64) {
        match *self {
            Self::Backbone { section, s } | Self::Crossing { section, s } => (section, s),
            Self::Tool { section } => (section, 1.0),
        }
    }

    /// `backbone`, `tool` or `crossing`.
    ///
    /// ```
    /// assert_eq!(cc_robot::SamplePoint::Crossing { section: 0, s: 0.2 }.name(), "crossing");
    /// ```
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Self::Backbone { .. } => "backbone",
            Self::Tool { .. } => "tool",
            Self::Crossing { .. } => "crossing",
        }
    }
}

/// One signed distance (mm): of `point` to obstacle `obstacle` (its index in the scene).
///
/// ```
/// use cc_robot::{Obstacle, Scene, presets};
/// let scene = Scene::new(vec![Obstacle::sphere([0.0, 0.0, 1000.0], 10.0).unwrap()], 1.0).unwrap();
/// let c = scene.clearance(&presets::paper_robot(), &[0.0; 4]).unwrap();
/// assert_eq!(c.nearest.obstacle, 0);
/// assert_eq!(c.nearest.point.section_and_s(), (1, 1.0)); // the tip, 30 mm from the surface
/// assert!((c.nearest.distance - 30.0).abs() < 1e-9);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairDistance<S> {
    /// The obstacle's index in the scene.
    pub obstacle: usize,
    /// The point measured.
    pub point: SamplePoint,
    /// The signed distance (mm): negative inside the obstacle.
    pub distance: S,
}

/// The clearance of one configuration: every pair's distance and the smallest.
///
/// ```
/// use cc_robot::{Obstacle, Scene, presets};
/// let scene = Scene::new(vec![Obstacle::half_space([0.0, 0.0, 900.0], [0.0, 0.0, -1.0]).unwrap()], 1.0).unwrap();
/// let c = scene.clearance(&presets::paper_robot(), &[0.0; 4]).unwrap();
/// assert!(c.nearest.distance < 0.0 && !c.keeps_margin(&scene)); // the straight tip is past the wall
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Clearance {
    /// Every pair, obstacle by obstacle, each obstacle's points from the base.
    pub pairs: Vec<PairDistance<f64>>,
    /// The pair of the smallest distance (the first, among equals).
    pub nearest: PairDistance<f64>,
}

impl Clearance {
    /// `true` when every pair keeps the scene's margin (`distance >= margin`).
    ///
    /// ```
    /// use cc_robot::{Obstacle, Scene, presets};
    /// let scene = Scene::new(vec![Obstacle::sphere([0.0, 0.0, 1000.0], 10.0).unwrap()], 30.5).unwrap();
    /// assert!(!scene.clearance(&presets::paper_robot(), &[0.0; 4]).unwrap().keeps_margin(&scene));
    /// ```
    #[must_use]
    pub fn keeps_margin(&self, scene: &Scene) -> bool {
        self.nearest.distance >= scene.margin()
    }

    /// The smallest distance of each obstacle's pairs, in the scene's order.
    ///
    /// ```
    /// use cc_robot::{Obstacle, Scene, presets};
    /// let near = Obstacle::sphere([0.0, 0.0, 1000.0], 10.0).unwrap();
    /// let far = Obstacle::sphere([0.0, 0.0, 2000.0], 10.0).unwrap();
    /// let c = Scene::new(vec![near, far], 1.0).unwrap().clearance(&presets::paper_robot(), &[0.0; 4]).unwrap();
    /// let per = c.per_obstacle(2);
    /// assert!((per[0] - 30.0).abs() < 1e-9 && (per[1] - 1030.0).abs() < 1e-9);
    /// ```
    #[must_use]
    pub fn per_obstacle(&self, obstacles: usize) -> Vec<f64> {
        let mut out = vec![f64::INFINITY; obstacles];
        for p in &self.pairs {
            if let Some(o) = out.get_mut(p.obstacle) {
                *o = o.min(p.distance);
            }
        }
        out
    }
}

/// One pair's distance and its gradient `d distance / d q` (1 x n, in the chain's
/// coordinates): DQ Robotics' distance Jacobian of a point to an obstacle.
///
/// ```
/// use cc_robot::{Obstacle, Scene, presets};
/// let scene = Scene::new(vec![Obstacle::half_space([0.0, 0.0, 1000.0], [0.0, 0.0, -1.0]).unwrap()], 1.0).unwrap();
/// let rows = scene.distance_jacobians(&presets::paper_robot(), &[0.0; 4], 45.0).unwrap();
/// assert_eq!(rows.len(), 1); // only the tip is within 45 mm of the wall
/// assert_eq!(rows[0].gradient.len(), 4);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct DistanceRow {
    /// The pair and its distance.
    pub pair: PairDistance<f64>,
    /// `d distance / d q` (mm per unit of each coordinate).
    pub gradient: Vec<f64>,
}

/// A sample point: its index along the backbone (the tool last), where it is, its position.
type Sample<S> = (usize, SamplePoint, [S; 3]);

/// The sample points of a chain and where each is.
fn sample_frames<S: Scalar>(scene: &Scene, chain: &Chain, q: &[S]) -> Result<Vec<Sample<S>>, RobotError> {
    let at = chain.backbone_points(scene.sample_count(chain), None)?;
    let positions = chain.points_at(q, &at)?;
    let mut points: Vec<Sample<S>> = at
        .iter()
        .zip(positions)
        .enumerate()
        .map(|(i, (&(section, s), p))| (i, SamplePoint::Backbone { section, s }, p))
        .collect();
    push_tool(chain, q, at.len(), &mut points)?;
    Ok(points)
}

fn push_tool<S: Scalar>(chain: &Chain, q: &[S], index: usize, points: &mut Vec<Sample<S>>) -> Result<(), RobotError> {
    if !chain.tool_is_identity() {
        let tip: DualQuaternion<S> = chain.pose(q)?;
        points.push((index, SamplePoint::Tool { section: chain.section_count().saturating_sub(1) }, tip.translation()));
    }
    Ok(())
}

/// Every [`STRIDE`]-th sample point of a section (and its last) is placed first; the points
/// between two of them are placed only where a pair could be closer than the threshold.
const STRIDE: usize = 8;

/// The sample points (in order, with their indices) of every pair that may be closer than
/// `threshold` mm (`None`: than the nearest coarse point's distance, so that the nearest
/// pair is among them), and the points next to them: every pair closer than the threshold
/// that the full sampling has is among their pairs, with the same distance. Between two
/// coarse points `m` samples apart (arc length `m l` at most), a point lies within `m l / 2`
/// of one of them and every distance is 1-Lipschitz, so a stretch whose coarse points are
/// farther than `threshold + (m / 2 + 1) l` from every obstacle (the `+ l` covers a port's
/// crossing of a chord) is skipped.
fn candidates(scene: &Scene, chain: &Chain, q: &[f64], threshold: Option<f64>) -> Result<Vec<Sample<f64>>, RobotError> {
    let n = scene.sample_count(chain);
    let sections = chain.section_count();
    let place = |i: usize| (i / n, if n == 1 { 1.0 } else { (i % n) as f64 / (n - 1) as f64 });
    let total = sections * n;
    let mut coarse = Vec::with_capacity(total / STRIDE + 2 * sections);
    for section in 0..sections {
        coarse.extend((0..n - 1).step_by(STRIDE).map(|k| section * n + k));
        coarse.push(section * n + n - 1);
    }
    coarse.dedup();
    let coarse_at: Vec<(usize, f64)> = coarse.iter().map(|&i| place(i)).collect();
    let coarse_points = chain.points_at(q, &coarse_at)?;
    let lengths: Vec<f64> = chain.sections().map(|s| s.extension.map_or(s.length, |[_, hi]| hi)).collect();
    let nearest = |p: [f64; 3]| scene.obstacles().iter().map(|o| o.signed_distance(p)).fold(f64::INFINITY, f64::min);
    let coarse_nearest: Vec<f64> = coarse_points.iter().map(|p| nearest(*p)).collect();
    // (at least 0: a chord that crosses a port's wall outside the hole has a negative
    // clearance below coarse points no closer than 0 to the wall, minus the slack)
    let threshold = threshold.unwrap_or_else(|| coarse_nearest.iter().copied().fold(f64::INFINITY, f64::min)).max(0.0);
    let mut fine = Vec::new();
    for (k, w) in coarse.windows(2).enumerate() {
        let (a, b) = (w[0], w[1]);
        if b - a < 2 || a / n != b / n {
            continue; // neighbours, or the last point of one section and the first of the next
        }
        let spacing = lengths.get(a / n).copied().unwrap_or(0.0) / (n - 1) as f64;
        let slack = ((b - a) as f64 / 2.0 + 1.0) * spacing;
        if coarse_nearest[k].min(coarse_nearest[k + 1]) - slack < threshold {
            fine.extend(a + 1..b);
        }
    }
    let fine_at: Vec<(usize, f64)> = fine.iter().map(|&i| place(i)).collect();
    let fine_points = chain.points_at(q, &fine_at)?;
    let mut points: Vec<Sample<f64>> = coarse
        .iter()
        .zip(&coarse_points)
        .chain(fine.iter().zip(&fine_points))
        .map(|(&i, p)| {
            let (section, s) = place(i);
            (i, SamplePoint::Backbone { section, s }, *p)
        })
        .collect();
    points.sort_by_key(|p| p.0);
    push_tool(chain, q, total, &mut points)?;
    Ok(points)
}

/// Where on a chord from `a` to `b` at fraction `t` lies (its section and `s`).
fn crossing_point(a: SamplePoint, b: SamplePoint, t: f64) -> SamplePoint {
    let ((sa, fa), (sb, fb)) = (a.section_and_s(), b.section_and_s());
    let s = if sa == sb { fa + t * (fb - fa) } else { fa };
    SamplePoint::Crossing { section: sa, s }
}

/// Every pair's distance, obstacle by obstacle, in one function of the points: `visit(k, i,
/// j, obstacle, pair)` sees the pair's points (their places in `points`) `i`, and `j` for a
/// crossing of the chord between two neighbouring sample points.
fn for_each_pair<S: Scalar>(
    scene: &Scene,
    points: &[Sample<S>],
    mut visit: impl FnMut(usize, usize, Option<usize>, &Obstacle, PairDistance<S>),
) {
    for (k, o) in scene.obstacles().iter().enumerate() {
        for (i, (_, point, p)) in points.iter().enumerate() {
            visit(k, i, None, o, PairDistance { obstacle: k, point: *point, distance: o.signed_distance(*p) });
        }
        if matches!(o, Obstacle::Port { .. }) {
            for (i, w) in points.windows(2).enumerate() {
                if w[1].0 != w[0].0 + 1 {
                    continue;
                }
                if let Some((distance, t)) = o.crossing(w[0].2, w[1].2) {
                    let point = crossing_point(w[0].1, w[1].1, t);
                    visit(k, i, Some(i + 1), o, PairDistance { obstacle: k, point, distance });
                }
            }
        }
    }
}

impl Scene {
    /// The signed distance of every sample point ([`sample_count`](Self::sample_count) per
    /// section, both ends included), of the tool tip (where the tool is not the identity) and
    /// of every chord crossing a port's wall, to every obstacle; generic over the scalar, so
    /// forward AD through it is the exact distance Jacobian of each pair.
    ///
    /// Errors: the configuration's (its length, non-finite values).
    ///
    /// ```
    /// use cc_robot::{Obstacle, Scene, presets};
    /// use dq_core::{Dual, Scalar};
    /// let scene = Scene::new(vec![Obstacle::sphere([100.0, 0.0, 960.0], 10.0).unwrap()], 1.0).unwrap();
    /// let robot = presets::paper_robot();
    /// // d(distance of the tip) / d(phi2) at straight, by AD: the tip moves along +x
    /// let q = [Dual::constant(0.0), Dual::constant(0.0), Dual::variable(0.0), Dual::constant(0.0)];
    /// let pairs = scene.distances(&robot, &q).unwrap();
    /// let tip = pairs.iter().find(|p| p.point.section_and_s() == (1, 1.0)).unwrap();
    /// assert!((tip.distance.re() - 90.0).abs() < 1e-9 && (tip.distance.tangent() + 240.0).abs() < 1e-9);
    /// ```
    pub fn distances<S: Scalar>(&self, chain: &Chain, q: &[S]) -> Result<Vec<PairDistance<S>>, RobotError> {
        let points = sample_frames(self, chain, q)?;
        let mut pairs = Vec::with_capacity(points.len() * self.obstacles().len());
        for_each_pair(self, &points, |_, _, _, _, pair| pairs.push(pair));
        Ok(pairs)
    }

    /// The clearance of `q`: every pair of [`distances`](Self::distances) and the nearest.
    ///
    /// Errors: the configuration's.
    ///
    /// ```
    /// use cc_robot::{Obstacle, Scene, presets};
    /// let scene = Scene::new(vec![Obstacle::sphere([0.0, 0.0, 1000.0], 10.0).unwrap()], 1.0).unwrap();
    /// assert!(scene.clearance(&presets::paper_robot(), &[0.0; 3]).is_err());
    /// ```
    pub fn clearance(&self, chain: &Chain, q: &[f64]) -> Result<Clearance, RobotError> {
        let pairs = self.distances(chain, q)?;
        let nearest = pairs
            .iter()
            .copied()
            .reduce(|a, b| if b.distance < a.distance { b } else { a })
            .ok_or_else(|| self.nothing_to_check())?;
        Ok(Clearance { pairs, nearest })
    }

    /// The distance and its gradient `d distance / d q` of every pair closer than `within`
    /// mm (an influence distance), in one walk along the chain: the obstacle's distance
    /// gradient at the point (forward AD through [`Obstacle::signed_distance`]) times the
    /// point's Jacobian ([`Chain::point_jacobians`]). Equal to forward AD through
    /// [`distances`](Self::distances) (a test checks it to 1e-9). Stretches of the backbone
    /// farther than `within` from every obstacle are skipped after a coarse look.
    ///
    /// Errors: the configuration's, and a `within` that is NaN.
    ///
    /// ```
    /// use cc_robot::{Obstacle, Scene, presets};
    /// let scene = Scene::new(vec![Obstacle::sphere([100.0, 0.0, 960.0], 10.0).unwrap()], 1.0).unwrap();
    /// let rows = scene.distance_jacobians(&presets::paper_robot(), &[0.0; 4], 95.0).unwrap();
    /// let tip = rows.iter().find(|r| r.pair.point.section_and_s() == (1, 1.0)).unwrap();
    /// assert!((tip.gradient[2] + 240.0).abs() < 1e-9); // d / d phi2, as AD gives it above
    /// ```
    pub fn distance_jacobians(&self, chain: &Chain, q: &[f64], within: f64) -> Result<Vec<DistanceRow>, RobotError> {
        self.rows(chain, q, within, false)
    }

    /// [`distance_jacobians`](Self::distance_jacobians) of the pairs where each obstacle's
    /// distance is smallest along the backbone (no neighbouring sample point is closer), and
    /// of every crossing of a port's wall: the points a step pushes towards an obstacle
    /// first, one or a few rows per obstacle instead of one per point.
    ///
    /// Errors: those of `distance_jacobians`.
    ///
    /// ```
    /// use cc_robot::{Obstacle, Scene, presets};
    /// let scene = Scene::new(vec![Obstacle::sphere([100.0, 0.0, 960.0], 10.0).unwrap()], 1.0).unwrap();
    /// let rows = scene.distance_jacobians_at_minima(&presets::paper_robot(), &[0.0; 4], 95.0).unwrap();
    /// assert_eq!(rows.len(), 1);
    /// assert_eq!(rows[0].pair.point.section_and_s(), (1, 1.0)); // only the tip
    /// ```
    pub fn distance_jacobians_at_minima(
        &self,
        chain: &Chain,
        q: &[f64],
        within: f64,
    ) -> Result<Vec<DistanceRow>, RobotError> {
        self.rows(chain, q, within, true)
    }

    /// `true` when every pair keeps the margin at `q`: the same answer as
    /// [`clearance`](Self::clearance)'s [`Clearance::keeps_margin`], with the backbone's
    /// stretches far from every obstacle skipped after a coarse look (a test checks both
    /// agree).
    ///
    /// Errors: the configuration's.
    ///
    /// ```
    /// use cc_robot::{Obstacle, Scene, presets};
    /// let scene = Scene::new(vec![Obstacle::sphere([0.0, 0.0, 1000.0], 10.0).unwrap()], 30.5).unwrap();
    /// assert!(!scene.keeps_margin(&presets::paper_robot(), &[0.0; 4]).unwrap()); // the tip is 30 mm away
    /// ```
    pub fn keeps_margin(&self, chain: &Chain, q: &[f64]) -> Result<bool, RobotError> {
        let points = candidates(self, chain, q, Some(self.margin))?;
        let mut keeps = true;
        for_each_pair(self, &points, |_, _, _, _, pair| keeps &= pair.distance >= self.margin);
        Ok(keeps)
    }

    /// The pair nearest to an obstacle at `q`: [`clearance`](Self::clearance)'s `nearest`,
    /// with the backbone's stretches that cannot hold it skipped after a coarse look (a test
    /// checks both agree).
    ///
    /// Errors: the configuration's.
    ///
    /// ```
    /// use cc_robot::{Obstacle, Scene, presets};
    /// let scene = Scene::new(vec![Obstacle::sphere([0.0, 0.0, 1000.0], 10.0).unwrap()], 1.0).unwrap();
    /// let robot = presets::paper_robot();
    /// assert_eq!(scene.nearest(&robot, &[0.2; 4]).unwrap(), scene.clearance(&robot, &[0.2; 4]).unwrap().nearest);
    /// ```
    pub fn nearest(&self, chain: &Chain, q: &[f64]) -> Result<PairDistance<f64>, RobotError> {
        let points = candidates(self, chain, q, None)?;
        let mut best: Option<PairDistance<f64>> = None;
        for_each_pair(self, &points, |_, _, _, _, pair| {
            if best.is_none_or(|b| pair.distance < b.distance) {
                best = Some(pair);
            }
        });
        best.ok_or_else(|| self.nothing_to_check())
    }

    /// Why a clearance has no pair: no obstacle, or a robot without a backbone to sample.
    fn nothing_to_check(&self) -> RobotError {
        let message = if self.obstacles().is_empty() {
            "has no obstacle".into()
        } else {
            "the robot has no section: a scene is checked against the backbone's sample points, and the rigid \
             links of joints are not checked against obstacles"
                .into()
        };
        RobotError::InvalidArgument { name: "scene", message }
    }

    fn rows(&self, chain: &Chain, q: &[f64], within: f64, minima: bool) -> Result<Vec<DistanceRow>, RobotError> {
        if within.is_nan() {
            return Err(RobotError::InvalidArgument {
                name: "within",
                message: "must be a number of mm, got NaN".into(),
            });
        }
        let points = candidates(self, chain, q, Some(within))?;
        // the pairs that count, and the points whose Jacobians they need
        let mut near = Vec::new();
        let mut needed = vec![false; points.len()];
        for_each_pair(self, &points, |_, i, j, o, pair| {
            if pair.distance >= within {
                return;
            }
            if minima && j.is_none() {
                // a neighbour (the next sample point, present or skipped as farther) is closer
                let d = |m: usize| o.signed_distance(points[m].2);
                let before = i.checked_sub(1).filter(|&m| points[m].0 + 1 == points[i].0).map(d);
                let after = Some(i + 1).filter(|&m| m < points.len() && points[m].0 == points[i].0 + 1).map(d);
                if before.is_some_and(|b| b < pair.distance) || after.is_some_and(|a| a < pair.distance) {
                    return;
                }
            }
            needed[i] = true;
            if let Some(j) = j {
                needed[j] = true;
            }
            near.push((i, j, *o, pair));
        });
        let n = q.len();
        let mut jacobians: Vec<Option<Vec<[f64; 3]>>> = vec![None; points.len()];
        let backbone: Vec<usize> =
            (0..points.len()).filter(|&i| needed[i] && matches!(points[i].1, SamplePoint::Backbone { .. })).collect();
        let at: Vec<(usize, f64)> = backbone.iter().map(|&i| points[i].1.section_and_s()).collect();
        for (&i, (_, j)) in backbone.iter().zip(chain.point_jacobians(q, &at)?) {
            jacobians[i] = Some((0..n).map(|c| [j[(0, c)], j[(1, c)], j[(2, c)]]).collect());
        }
        for i in (0..points.len()).filter(|&i| needed[i] && matches!(points[i].1, SamplePoint::Tool { .. })) {
            let mut cols = vec![[0.0; 3]; n];
            chain.position_jacobian_into(q, &mut cols)?;
            jacobians[i] = Some(cols);
        }
        let column = |i: usize| jacobians[i].as_deref().unwrap_or(&[]);
        Ok(near
            .into_iter()
            .map(|(i, j, o, pair)| {
                let mut row = vec![0.0; n];
                let mut add = |g: [f64; 3], cols: &[[f64; 3]]| {
                    for (r, c) in row.iter_mut().zip(cols) {
                        *r += g[0] * c[0] + g[1] * c[1] + g[2] * c[2];
                    }
                };
                match j {
                    None => add(gradient(|p| o.signed_distance(p), points[i].2).1, column(i)),
                    Some(j) => {
                        let (a, b) = (points[i].2, points[j].2);
                        let x = [a[0], a[1], a[2], b[0], b[1], b[2]];
                        let (_, g) = gradient(
                            |v| o.crossing([v[0], v[1], v[2]], [v[3], v[4], v[5]]).map_or(v[0] * 0.0, |c| c.0),
                            x,
                        );
                        add([g[0], g[1], g[2]], column(i));
                        add([g[3], g[4], g[5]], column(j));
                    }
                }
                DistanceRow { pair, gradient: row }
            })
            .collect())
    }
}
