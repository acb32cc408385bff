//! An actuated rigid joint as a dual quaternion: `x(q) = before exp(q s / 2) after`, with `s`
//! the joint's screw (a line through the origin for a revolute joint, a direction for a
//! prismatic one) and the fixed parts of its DH row before and after it.

use cc_description::{JointMotion, JointSpec};
use dq_core::{DualQuaternion, Quaternion, Scalar};

/// A validated joint with its fixed poses, computed once.
///
/// ```
/// use cc_description::{JointMotion, JointSpec};
/// let stage = cc_robot::Joint::new(JointSpec::new("insertion", JointMotion::Prismatic, [0.0, 250.0])).unwrap();
/// assert_eq!(stage.pose(120.0_f64).translation(), [0.0, 0.0, 120.0]);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    spec: JointSpec,
    axis: [f64; 3],
    before: Option<DualQuaternion<f64>>,
    after: Option<DualQuaternion<f64>>,
}

/// The pose of a revolute joint at angle `q` about the unit `axis`: `(cos(q/2), sin(q/2) axis)`.
#[inline(always)]
pub fn revolute<S: Scalar>(axis: [f64; 3], q: S) -> DualQuaternion<S> {
    let (s, c) = (q * S::from_f64(0.5)).sin_cos();
    DualQuaternion::from_rotation(Quaternion::new(
        c,
        s * S::from_f64(axis[0]),
        s * S::from_f64(axis[1]),
        s * S::from_f64(axis[2]),
    ))
}

/// The pose of a prismatic joint at displacement `q` along the unit `axis`.
#[inline(always)]
pub fn prismatic<S: Scalar>(axis: [f64; 3], q: S) -> DualQuaternion<S> {
    DualQuaternion::from_translation(axis.map(|e| q * S::from_f64(e)))
}

impl Joint {
    /// A joint from its description, validated.
    ///
    /// ```
    /// use cc_description::{JointMotion, JointPlacement, JointSpec};
    /// let bad = JointSpec::new("j", JointMotion::Revolute, [1.0, -1.0]);
    /// assert!(cc_robot::Joint::new(bad).is_err());
    /// ```
    pub fn new(spec: JointSpec) -> Result<Self, crate::error::RobotError> {
        spec.validate("joint")?;
        Ok(Self::from_valid(spec))
    }

    /// A joint whose description passed validation.
    pub(crate) fn from_valid(spec: JointSpec) -> Self {
        let pose = |p: cc_description::PoseSpec| DualQuaternion::from_array(p.components());
        let (axis, before, after) = spec.parts();
        Self { axis, before: before.map(pose), after: after.map(pose), spec }
    }

    /// The description.
    ///
    /// ```
    /// use cc_description::{JointMotion, JointSpec};
    /// let j = cc_robot::Joint::new(JointSpec::new("roll", JointMotion::Revolute, [-3.0, 3.0])).unwrap();
    /// assert_eq!(j.spec().name, "roll");
    /// ```
    #[must_use]
    pub fn spec(&self) -> &JointSpec {
        &self.spec
    }

    /// The joint's motion (revolute or prismatic).
    ///
    /// ```
    /// use cc_description::{JointMotion, JointSpec};
    /// let j = cc_robot::Joint::new(JointSpec::new("roll", JointMotion::Revolute, [-3.0, 3.0])).unwrap();
    /// assert_eq!(j.motion(), JointMotion::Revolute);
    /// ```
    #[must_use]
    pub fn motion(&self) -> JointMotion {
        self.spec.motion
    }

    /// The longest distance its link moves a point (mm): the shifts of its fixed parts, plus
    /// the larger limit of a prismatic joint. For a bound on a robot's reach.
    ///
    /// ```
    /// use cc_description::{JointMotion, JointSpec};
    /// let stage = cc_robot::Joint::new(JointSpec::new("insertion", JointMotion::Prismatic, [0.0, 250.0])).unwrap();
    /// assert_eq!(stage.reach(), 250.0);
    /// ```
    #[must_use]
    pub fn reach(&self) -> f64 {
        let shift = |x: &Option<DualQuaternion<f64>>| x.map_or(0.0, |x| dq_core::vec3::norm(x.translation()));
        let [lo, hi] = self.spec.limits;
        let travel = if self.spec.motion == JointMotion::Prismatic { lo.abs().max(hi.abs()) } else { 0.0 };
        shift(&self.before) + shift(&self.after) + travel
    }

    /// The pose of the joint's link at coordinate `q` (rad or mm), generic over the scalar:
    /// `before exp(q s / 2) after`. Exact for every `q`: a rotation `(cos(q/2), sin(q/2) e)` or
    /// a translation `q e`.
    ///
    /// ```
    /// use cc_description::{DhRow, JointMotion, JointPlacement, JointSpec};
    /// let row = DhRow { theta: 0.0, d: 310.0, a: 0.0, alpha: std::f64::consts::FRAC_PI_2 };
    /// let j = cc_robot::Joint::new(JointSpec::new("a1", JointMotion::Revolute, [-3.0, 3.0]).with_placement(JointPlacement::Dh(row))).unwrap();
    /// assert_eq!(j.pose(0.0_f64).translation(), [0.0, 0.0, 310.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn pose<S: Scalar>(&self, q: S) -> DualQuaternion<S> {
        self.then(DualQuaternion::identity(), q)
    }

    /// `x` followed by the joint's link at `q`: `x before exp(q s / 2) after`. A motion about
    /// or along z (every DH row's) is applied to `x` directly: 16 or 8 multiplications where a
    /// general product takes 48. The chain's fold calls this.
    ///
    /// ```
    /// use cc_description::{JointMotion, JointSpec};
    /// let roll = cc_robot::Joint::new(JointSpec::new("roll", JointMotion::Revolute, [-3.0, 3.0])).unwrap();
    /// let x = dq_core::DualQuaternion::from_translation([1.0, 2.0, 3.0]);
    /// assert_eq!(roll.then(x, 0.4_f64), x * roll.pose(0.4_f64));
    /// ```
    #[inline]
    #[must_use]
    pub fn then<S: Scalar>(&self, x: DualQuaternion<S>, q: S) -> DualQuaternion<S> {
        let x = match &self.before {
            Some(b) => x * b.map(S::from_f64),
            None => x,
        };
        let moved = match (self.spec.motion, self.axis == Z) {
            (JointMotion::Revolute, true) => {
                let (s, c) = (q * S::from_f64(0.5)).sin_cos();
                DualQuaternion::new(turned_about_z(x.real, c, s), turned_about_z(x.dual, c, s))
            }
            (JointMotion::Prismatic, true) => {
                // x (1 + eps q k / 2) = (r, d + (q / 2) r k)
                let (r, h) = (x.real, q * S::from_f64(0.5));
                let rk = Quaternion::new(-r.z, r.y, -r.x, r.w);
                DualQuaternion::new(
                    r,
                    Quaternion::new(x.dual.w + h * rk.w, x.dual.x + h * rk.x, x.dual.y + h * rk.y, x.dual.z + h * rk.z),
                )
            }
            (JointMotion::Revolute, false) => x * revolute(self.axis, q),
            (JointMotion::Prismatic, false) => x * prismatic(self.axis, q),
        };
        match &self.after {
            Some(a) => moved * a.map(S::from_f64),
            None => moved,
        }
    }
}

impl Joint {
    /// The joint's effect per unit of its coordinate, from `frame` (the frame before the
    /// link, in the base frame): `[v, w]`, the velocity of the point `end` (base frame) and
    /// the angular velocity. Revolute: `w` the axis in the base frame, `v = w x (end - p)`
    /// with `p` on the axis; prismatic: `v` the axis, `w = 0`. Exact, with no AD: the
    /// columns of the chain's Jacobian walks.
    ///
    /// ```
    /// use cc_description::{JointMotion, JointSpec};
    /// let roll = cc_robot::Joint::new(JointSpec::new("roll", JointMotion::Revolute, [-3.0, 3.0])).unwrap();
    /// let c = roll.velocity_column(&dq_core::DualQuaternion::identity(), [1.0, 0.0, 0.0]);
    /// assert_eq!(c, [0.0, 1.0, 0.0, 0.0, 0.0, 1.0]); // about z, the point at x moves along y
    /// ```
    #[must_use]
    pub fn velocity_column(&self, frame: &DualQuaternion<f64>, end: [f64; 3]) -> [f64; 6] {
        let at = match &self.before {
            Some(b) => *frame * *b,
            None => *frame,
        };
        let e = at.real.rotate(self.axis);
        match self.spec.motion {
            JointMotion::Revolute => {
                let v = dq_core::vec3::cross(e, dq_core::vec3::sub(end, at.translation()));
                [v[0], v[1], v[2], e[0], e[1], e[2]]
            }
            JointMotion::Prismatic => [e[0], e[1], e[2], 0.0, 0.0, 0.0],
        }
    }
}

/// `q (c + s k)`: `q` turned on the right about z by the angle whose half has cosine `c` and
/// sine `s`.
#[inline(always)]
fn turned_about_z<S: Scalar>(q: Quaternion<S>, c: S, s: S) -> Quaternion<S> {
    Quaternion::new(q.w * c - q.z * s, q.x * c + q.y * s, q.y * c - q.x * s, q.z * c + q.w * s)
}

const Z: [f64; 3] = [0.0, 0.0, 1.0];
