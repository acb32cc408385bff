//! The IK problem as the solvers see it: residual, Jacobian, cost, limits.

use cc_robot::{ConfigurationSpace, CoordinateKind, Kinematics, RobotError, Section};

use super::IkTarget;
use super::clearance::SceneConstraint;

/// The tool's x and y axes (of rotation `r`) in the base frame: a basis across its z axis.
fn across(r: &dq_core::Quaternion<f64>) -> [[f64; 3]; 2] {
    [r.rotate([1.0, 0.0, 0.0]), r.rotate([0.0, 1.0, 0.0])]
}

/// A model, its configuration space and a target.
pub(crate) struct Problem<'a, K> {
    pub model: &'a K,
    pub target: &'a IkTarget,
    pub tolerance: f64,
    pub orientation_tolerance: f64,
    space: &'a ConfigurationSpace,
    /// The obstacles every iterate keeps clear of, if any.
    pub scene: Option<&'a SceneConstraint<'a>>,
}

impl<'a, K: Kinematics> Problem<'a, K> {
    pub fn new(model: &'a K, target: &'a IkTarget, tolerance: f64, orientation_tolerance: f64) -> Self {
        Self { model, target, tolerance, orientation_tolerance, space: model.space(), scene: None }
    }

    /// The same problem, keeping clear of `scene`'s obstacles.
    pub fn with_scene(self, scene: Option<&'a SceneConstraint<'a>>) -> Self {
        Self { scene, ..self }
    }

    /// Rows of the task: 3 (position), 5 (position and a pointing direction: the two
    /// components of the pointing error across the tool axis) or 6 (pose).
    pub fn rows(&self) -> usize {
        match (self.target.orientation, self.target.direction) {
            (Some(_), _) => 6,
            (None, Some(_)) => 5,
            (None, None) => 3,
        }
    }

    pub fn kinds(&self) -> &[CoordinateKind] {
        self.space.kinds()
    }

    pub fn limits(&self) -> &[[f64; 2]] {
        self.space.limits()
    }

    pub fn sections(&self) -> &[(usize, Section)] {
        self.space.sections()
    }

    /// The task error (only the first `rows()` used): `wp (p* - p)`, then `wo rotvec(r* r^-1)`
    /// (pose), or `wo (x . w, y . w)` with `w` the pointing error's rotation vector and `x`,
    /// `y` the tool's axes across its z axis (direction).
    pub fn residual(&self, q: &[f64]) -> Result<[f64; 6], RobotError> {
        let mut e = [0.0; 6];
        let t = self.target;
        let p = match (t.orientation, t.direction) {
            (None, None) => self.model.position(q)?,
            (Some(r), _) => {
                let x = self.model.pose(q)?;
                let w = (r * x.real.conj()).rotation_vector();
                for i in 0..3 {
                    e[i + 3] = t.orientation_weight * w[i];
                }
                x.translation()
            }
            (None, Some(d)) => {
                let x = self.model.pose(q)?;
                let w = super::pointing_error(&x.real, d);
                let [bx, by] = across(&x.real);
                e[3] = t.orientation_weight * dq_core::vec3::dot(bx, w);
                e[4] = t.orientation_weight * dq_core::vec3::dot(by, w);
                x.translation()
            }
        };
        for i in 0..3 {
            e[i] = t.position_weight * (t.position[i] - p[i]);
        }
        Ok(e)
    }

    /// The norm of the error, `+inf` where the model is undefined (NaN).
    pub fn cost(&self, q: &[f64]) -> f64 {
        self.residual_and_cost(q).1
    }

    /// The residual (when the model is defined at `q`) and its norm (`+inf` where not).
    pub fn residual_and_cost(&self, q: &[f64]) -> (Option<[f64; 6]>, f64) {
        match self.residual(q) {
            Ok(e) => {
                let c = e.iter().map(|v| v * v).sum::<f64>().sqrt();
                if c.is_nan() { (None, f64::INFINITY) } else { (Some(e), c) }
            }
            Err(_) => (None, f64::INFINITY),
        }
    }

    /// `true` when the position and orientation errors are within their tolerances
    /// (compared squared: an overflowing square is infinite, so never within).
    pub fn converged(&self, e: &[f64; 6]) -> bool {
        let squared = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>();
        let (tp, to) =
            (self.tolerance * self.target.position_weight, self.orientation_tolerance * self.target.orientation_weight);
        squared(&e[..3]) <= tp * tp && squared(&e[3..]) <= to * to
    }

    /// The scale of coordinate `j` in the solvers' steps
    /// ([`ConfigurationSpace::scale`](cc_robot::ConfigurationSpace::scale)).
    pub fn scale(&self, j: usize) -> f64 {
        self.space().scale(j)
    }

    /// A step in the scaled coordinates `x` back to `q` (in place).
    pub fn unscale(&self, dx: &mut [f64]) {
        for (j, d) in dx.iter_mut().enumerate() {
            *d *= self.scale(j);
        }
    }

    /// The task Jacobian (orientation rows weighted) with respect to the scaled coordinates
    /// `x = q / scale` (see [`scale`](Self::scale)), columns into `cols`.
    pub fn jacobian(&self, q: &[f64], cols: &mut [[f64; 6]], scratch: &mut [[f64; 3]]) -> Result<(), RobotError> {
        let (wp, wo) = (self.target.position_weight, self.target.orientation_weight);
        match (self.target.orientation, self.target.direction) {
            (None, None) => {
                self.model.position_jacobian_into(q, scratch)?;
                for (c, s) in cols.iter_mut().zip(scratch.iter()) {
                    *c = [s[0], s[1], s[2], 0.0, 0.0, 0.0];
                }
            }
            (Some(_), _) => {
                self.model.geometric_jacobian_into(q, cols)?;
                for c in cols.iter_mut() {
                    for v in &mut c[3..] {
                        *v *= wo;
                    }
                }
            }
            (None, Some(_)) => {
                // the pointing error's rate is the angular velocity across the tool axis
                let x = self.model.geometric_jacobian_into(q, cols)?;
                let [bx, by] = across(&x.real);
                for c in cols.iter_mut() {
                    let w = [c[3], c[4], c[5]];
                    c[3] = wo * dq_core::vec3::dot(bx, w);
                    c[4] = wo * dq_core::vec3::dot(by, w);
                    c[5] = 0.0;
                }
            }
        }
        if wp != 1.0 {
            for c in cols.iter_mut() {
                for v in &mut c[..3] {
                    *v *= wp;
                }
            }
        }
        for (j, c) in cols.iter_mut().enumerate() {
            let s = self.scale(j);
            if s != 1.0 {
                for v in c.iter_mut() {
                    *v *= s;
                }
            }
        }
        Ok(())
    }

    /// Clamps `q` into the box limits, and the bending discs and bending-plane wedges of `uv`
    /// sections.
    pub fn project(&self, q: &mut [f64]) {
        for (v, [lo, hi]) in q.iter_mut().zip(self.limits()) {
            *v = v.clamp(*lo, *hi);
        }
        for (at, s) in self.sections() {
            let at = *at;
            if s.coordinates == cc_robot::Coordinates::BendingVector {
                let phi = q[at].hypot(q[at + 1]);
                if phi > s.max_bending {
                    let k = s.max_bending / phi;
                    q[at] *= k;
                    q[at + 1] *= k;
                }
                if s.plane_excess(q[at], q[at + 1]) > 0.0 {
                    // onto the nearer ray of the wedge (its length shrinks: stays in the disc)
                    let (u, v) = (q[at], q[at + 1]);
                    let onto = |angle: f64| {
                        let (sn, cs) = angle.sin_cos();
                        let along = (u * cs + v * sn).max(0.0);
                        (along * cs, along * sn)
                    };
                    let (a, b) = (onto(s.delta[0]), onto(s.delta[1]));
                    let gap = |p: (f64, f64)| (p.0 - u).hypot(p.1 - v);
                    (q[at], q[at + 1]) = if gap(a) <= gap(b) { a } else { b };
                }
            }
        }
    }

    /// How far the tendons exceed their travel limits (mm, 0 when within). No allocation.
    pub fn tendon_violation(&self, q: &[f64]) -> f64 {
        let mut excess = 0.0;
        self.space.for_each_tendon_shortening(q, |_, row, dl| {
            if let Some(m) = row.max_travel {
                excess += (dl.abs() - m).max(0.0);
            }
        });
        excess
    }

    /// `true` when every arc length of `q` is positive: a configuration a section can
    /// take. The gradient solvers keep every iterate there (a step that leaves it is
    /// shortened or damped), whether or not they enforce the limits.
    pub fn lengths_positive(&self, q: &[f64]) -> bool {
        self.kinds().iter().zip(q).all(|(k, v)| k.role != cc_robot::CoordinateRole::Length || *v > 0.0)
    }

    /// The configuration space.
    pub fn space(&self) -> &ConfigurationSpace {
        self.space
    }

    /// `true` when `q` satisfies every limit of [`ConfigurationSpace::check`] (boxes,
    /// bending discs, tendon travel, to 1e-12), the tendons' total excess is within that
    /// tolerance too, and (with a scene) every sample point keeps the margin. No allocation
    /// without a scene: it runs in every iteration of the QP solver.
    pub fn feasible(&self, q: &[f64]) -> bool {
        self.space.within_limits(q)
            && self.tendon_violation(q) <= cc_robot::LIMIT_TOLERANCE
            && self.scene.is_none_or(|s| s.keeps_margin(q))
    }
}
