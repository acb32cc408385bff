//! The four kinds of obstacle and their signed distances, generic over the scalar.

use dq_core::{Scalar, vec3};

use super::error::SceneError;

/// One obstacle, in mm in the robot's base frame. Build them with the constructors
/// ([`Obstacle::sphere`] ...), which check the numbers and make normals unit.
///
/// ```
/// use cc_robot::Obstacle;
/// let ball = Obstacle::sphere([0.0, 0.0, 100.0], 20.0).unwrap();
/// assert_eq!(ball.signed_distance([0.0, 0.0, 150.0_f64]), 30.0);
/// assert_eq!(ball.kind(), "sphere");
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Obstacle {
    /// A ball: every point within `radius` of `center`.
    Sphere {
        /// Centre (mm).
        center: [f64; 3],
        /// Radius (mm, at least 0).
        radius: f64,
    },
    /// Everything behind a plane: the free side is where `normal` points.
    HalfSpace {
        /// A point on the plane (mm).
        point: [f64; 3],
        /// The unit normal, towards free space.
        normal: [f64; 3],
    },
    /// Every point within `radius` of the segment `from`-`to`: a cylinder with round ends.
    Capsule {
        /// One end of the axis (mm).
        from: [f64; 3],
        /// The other end (mm).
        to: [f64; 3],
        /// Radius (mm, at least 0).
        radius: f64,
    },
    /// A wall through `center` across the unit `normal`, with a round hole of `radius`: the
    /// backbone must pass through the hole. The wall has no inside, so its distance is never
    /// negative; a backbone that crosses the wall's plane outside the hole between two sample
    /// points is caught by the crossing check of [`Scene::clearance`](super::Scene::clearance).
    Port {
        /// The centre of the hole (mm).
        center: [f64; 3],
        /// The unit normal of the wall (either side).
        normal: [f64; 3],
        /// The radius of the hole (mm, positive).
        radius: f64,
    },
}

/// `|v|` as `sqrt(v . v)`: a third of the cost of two `hypot`s, and exact enough for
/// lengths in mm (the square overflows only beyond 1e154 mm). Its derivative is undefined
/// at `v = 0`, a ball's centre or a capsule's axis, deep inside the obstacle, where no
/// configuration that keeps a margin ever is; a port's distances use `vec3::norm`, whose
/// rule gives 0 there (a straight backbone runs along the hole's axis).
fn length<S: Scalar>(v: [S; 3]) -> S {
    vec3::dot(v, v).sqrt()
}

fn check_point(what: &str, p: [f64; 3]) -> Result<(), SceneError> {
    if p.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(SceneError::invalid(what, format!("must be three finite numbers of mm, got {p:?}")))
    }
}

fn check_radius(r: f64, positive: bool) -> Result<(), SceneError> {
    let ok = r.is_finite() && if positive { r > 0.0 } else { r >= 0.0 };
    if ok {
        Ok(())
    } else {
        let want = if positive { "a positive" } else { "a non-negative" };
        Err(SceneError::invalid("radius", format!("must be {want} number of mm, got {r}")))
    }
}

fn unit(what: &str, n: [f64; 3]) -> Result<[f64; 3], SceneError> {
    let len = vec3::norm(n);
    if n.iter().all(|v| v.is_finite()) && len > 0.0 && len.is_finite() {
        Ok(n.map(|c| c / len))
    } else {
        Err(SceneError::invalid(what, format!("must be a finite, non-zero vector, got {n:?}")))
    }
}

impl Obstacle {
    /// The kind names of scene files, in the order of the variants.
    pub const KINDS: [&'static str; 4] = ["sphere", "half_space", "capsule", "port"];

    /// A ball. Errors: a centre that is not finite, a negative or non-finite radius.
    ///
    /// ```
    /// assert!(cc_robot::Obstacle::sphere([0.0; 3], -1.0).is_err());
    /// ```
    pub fn sphere(center: [f64; 3], radius: f64) -> Result<Self, SceneError> {
        check_point("center", center)?;
        check_radius(radius, false)?;
        Ok(Self::Sphere { center, radius })
    }

    /// A half-space; `normal` (any length but zero) points to free space and is made unit.
    ///
    /// ```
    /// let wall = cc_robot::Obstacle::half_space([0.0, 0.0, 500.0], [0.0, 0.0, -2.0]).unwrap();
    /// assert_eq!(wall.signed_distance([0.0, 0.0, 480.0_f64]), 20.0);
    /// assert!(cc_robot::Obstacle::half_space([0.0; 3], [0.0; 3]).is_err());
    /// ```
    pub fn half_space(point: [f64; 3], normal: [f64; 3]) -> Result<Self, SceneError> {
        check_point("point", point)?;
        Ok(Self::HalfSpace { point, normal: unit("normal", normal)? })
    }

    /// A capsule around the segment `from`-`to` (equal ends make a ball).
    ///
    /// ```
    /// let rod = cc_robot::Obstacle::capsule([0.0, 0.0, 0.0], [100.0, 0.0, 0.0], 5.0).unwrap();
    /// assert_eq!(rod.signed_distance([50.0, 0.0, 15.0_f64]), 10.0);
    /// ```
    pub fn capsule(from: [f64; 3], to: [f64; 3], radius: f64) -> Result<Self, SceneError> {
        check_point("from", from)?;
        check_point("to", to)?;
        check_radius(radius, false)?;
        Ok(Self::Capsule { from, to, radius })
    }

    /// A port: a wall across `normal` (made unit) with a hole of `radius` around `center`.
    ///
    /// ```
    /// let port = cc_robot::Obstacle::port([0.0, 0.0, 100.0], [0.0, 0.0, 1.0], 10.0).unwrap();
    /// assert_eq!(port.signed_distance([0.0, 0.0, 100.0_f64]), 10.0); // the hole's centre
    /// assert_eq!(port.signed_distance([30.0, 0.0, 104.0_f64]), 4.0); // over the wall
    /// assert!(cc_robot::Obstacle::port([0.0; 3], [0.0, 0.0, 1.0], 0.0).is_err());
    /// ```
    pub fn port(center: [f64; 3], normal: [f64; 3], radius: f64) -> Result<Self, SceneError> {
        check_point("center", center)?;
        check_radius(radius, true)?;
        Ok(Self::Port { center, normal: unit("normal", normal)?, radius })
    }

    /// Checks the numbers of an obstacle built by hand and makes its normal unit (what the
    /// constructors do).
    ///
    /// ```
    /// use cc_robot::Obstacle;
    /// let raw = Obstacle::HalfSpace { point: [0.0; 3], normal: [0.0, 3.0, 0.0] };
    /// assert_eq!(raw.validated().unwrap(), Obstacle::half_space([0.0; 3], [0.0, 1.0, 0.0]).unwrap());
    /// ```
    pub fn validated(self) -> Result<Self, SceneError> {
        match self {
            Self::Sphere { center, radius } => Self::sphere(center, radius),
            Self::HalfSpace { point, normal } => Self::half_space(point, normal),
            Self::Capsule { from, to, radius } => Self::capsule(from, to, radius),
            Self::Port { center, normal, radius } => Self::port(center, normal, radius),
        }
    }

    /// The kind's name in scene files (`sphere`, `half_space`, `capsule`, `port`).
    ///
    /// ```
    /// assert_eq!(cc_robot::Obstacle::port([0.0; 3], [1.0, 0.0, 0.0], 1.0).unwrap().kind(), "port");
    /// ```
    #[must_use]
    pub fn kind(&self) -> &'static str {
        match self {
            Self::Sphere { .. } => Self::KINDS[0],
            Self::HalfSpace { .. } => Self::KINDS[1],
            Self::Capsule { .. } => Self::KINDS[2],
            Self::Port { .. } => Self::KINDS[3],
        }
    }

    /// The signed distance (mm) of the point `p` to the obstacle's surface: positive
    /// outside, negative inside (a port's is never negative). Generic over the scalar, so
    /// forward AD through it gives its gradient (a unit vector wherever it is smooth).
    ///
    /// ```
    /// use dq_core::{Dual, Scalar};
    /// let ball = cc_robot::Obstacle::sphere([0.0; 3], 1.0).unwrap();
    /// let x = Dual::variable(3.0);
    /// let d = ball.signed_distance([x, Dual::constant(0.0), Dual::constant(0.0)]);
    /// assert_eq!((d.re(), d.tangent()), (2.0, 1.0));
    /// ```
    #[must_use]
    pub fn signed_distance<S: Scalar>(&self, p: [S; 3]) -> S {
        let lift = |a: [f64; 3]| a.map(S::from_f64);
        match *self {
            Self::Sphere { center, radius } => length(vec3::sub(p, lift(center))) - S::from_f64(radius),
            Self::HalfSpace { point, normal } => vec3::dot(vec3::sub(p, lift(point)), lift(normal)),
            Self::Capsule { from, to, radius } => {
                let axis = vec3::sub(to, from);
                let length2 = vec3::dot(axis, axis);
                let rel = vec3::sub(p, lift(from));
                // the nearest point of the axis: its parameter clamped to the segment
                let t = if length2 > 0.0 { vec3::dot(rel, lift(axis)) * (1.0 / length2) } else { S::from_f64(0.0) };
                let t = if t.re() < 0.0 {
                    S::from_f64(0.0)
                } else if t.re() > 1.0 {
                    S::from_f64(1.0)
                } else {
                    t
                };
                length(vec3::sub(rel, vec3::scale(t, lift(axis)))) - S::from_f64(radius)
            }
            Self::Port { center, normal, radius } => {
                let rel = vec3::sub(p, lift(center));
                let h = vec3::dot(rel, lift(normal));
                // (on the hole's axis, typical of a straight backbone, the norm's rule gives
                // the radial distance a zero derivative)
                let r = vec3::norm(vec3::sub(rel, vec3::scale(h, lift(normal))));
                if r.re() >= radius {
                    h.abs() // over the wall
                } else {
                    h.hypot(S::from_f64(radius) - r) // inside the hole's cylinder: to the rim
                }
            }
        }
    }

    /// For a port: the clearance of the chord from `a` to `b` where it crosses the wall's
    /// plane, `radius - r` at the crossing (`r` its distance from the hole's centre; negative
    /// when the chord passes through the wall), or `None` when `a` and `b` lie on one side
    /// (or for any other kind). Generic over the scalar.
    ///
    /// ```
    /// let port = cc_robot::Obstacle::port([0.0; 3], [0.0, 0.0, 1.0], 10.0).unwrap();
    /// assert_eq!(port.crossing([4.0, 0.0, -1.0_f64], [4.0, 0.0, 1.0]), Some((6.0, 0.5)));
    /// assert_eq!(port.crossing([4.0, 0.0, 1.0_f64], [4.0, 0.0, 2.0]), None);
    /// ```
    #[must_use]
    pub fn crossing<S: Scalar>(&self, a: [S; 3], b: [S; 3]) -> Option<(S, f64)> {
        let Self::Port { center, normal, radius } = *self else { return None };
        let lift = |v: [f64; 3]| v.map(S::from_f64);
        let (ha, hb) =
            (vec3::dot(vec3::sub(a, lift(center)), lift(normal)), vec3::dot(vec3::sub(b, lift(center)), lift(normal)));
        // strictly opposite sides (a point on the plane is a sample's own distance)
        if !((ha.re() < 0.0 && hb.re() > 0.0) || (ha.re() > 0.0 && hb.re() < 0.0)) {
            return None;
        }
        let t = ha / (ha - hb);
        let x = vec3::add(a, vec3::scale(t, vec3::sub(b, a)));
        let r = vec3::norm(vec3::sub(x, lift(center)));
        Some((S::from_f64(radius) - r, t.re()))
    }
}
