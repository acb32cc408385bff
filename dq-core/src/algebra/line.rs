//! Pluecker lines `l + eps m` (direction `l`, moment `m = p x l`).

use crate::algebra::dual_quaternion::moment_shift;
use crate::algebra::quaternion::{cross, dot3, scale};
use crate::algebra::{DualQuaternion, Quaternion, Vec3};
use crate::error::DqError;
use crate::scalar::Scalar;

/// An oriented line in Pluecker coordinates: unit direction `l` and moment `m = p x l` for
/// any point `p` on it; as a dual quaternion, the pure `l + eps m` (the paper's `L = l + eps m`).
///
/// ```
/// use dq_core::Line;
/// let l = Line::through([1.0, 0.0, 0.0], [0.0, 0.0, 1.0]).unwrap();
/// assert_eq!(l.moment, [0.0, -1.0, 0.0]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line<S> {
    /// Unit direction.
    pub direction: Vec3<S>,
    /// Moment about the origin, `p x direction`.
    pub moment: Vec3<S>,
}

impl<S: Scalar> Line<S> {
    /// The line through `point` along `direction` (normalised here); error for a zero direction.
    ///
    /// ```
    /// assert!(dq_core::Line::through([0.0; 3], [0.0, 0.0, 0.0_f64]).is_err());
    /// ```
    pub fn through(point: Vec3<S>, direction: Vec3<S>) -> Result<Self, DqError> {
        let n2 = dot3(direction, direction);
        if n2.re() == 0.0 {
            return Err(DqError::ZeroNorm);
        }
        let l = scale(direction, n2.sqrt().recip());
        Ok(Self { direction: l, moment: cross(point, l) })
    }

    /// As the pure dual quaternion `l + eps m`.
    ///
    /// ```
    /// let l = dq_core::Line::through([0.0; 3], [1.0, 0.0, 0.0_f64]).unwrap();
    /// assert_eq!(l.to_dual_quaternion().real.x, 1.0);
    /// ```
    #[must_use]
    pub fn to_dual_quaternion(self) -> DualQuaternion<S> {
        DualQuaternion::new(Quaternion::pure(self.direction), Quaternion::pure(self.moment))
    }

    /// From a pure dual quaternion `l + eps m` (scalar parts ignored).
    ///
    /// ```
    /// use dq_core::Line;
    /// let l = Line::through([0.0, 1.0, 0.0], [0.0, 0.0, 1.0_f64]).unwrap();
    /// assert_eq!(Line::from_dual_quaternion(l.to_dual_quaternion()), l);
    /// ```
    #[must_use]
    pub fn from_dual_quaternion(x: DualQuaternion<S>) -> Self {
        Self { direction: x.real.vector(), moment: x.dual.vector() }
    }

    /// The active rigid motion of the line, `x L x*`: direction `R l`, moment `R m + t x R l`.
    ///
    /// ```
    /// use dq_core::{DualQuaternion, Line};
    /// let l = Line::through([0.0; 3], [0.0, 0.0, 1.0]).unwrap();
    /// let moved = l.transform(&DualQuaternion::from_translation([2.0, 0.0, 0.0]));
    /// assert_eq!(moved.closest_point_to_origin(), [2.0, 0.0, 0.0]);
    /// ```
    #[must_use]
    pub fn transform(self, x: &DualQuaternion<S>) -> Self {
        let l = x.real.rotate(self.direction);
        let m = x.real.rotate(self.moment);
        Self { direction: l, moment: moment_shift(m, x.translation(), l) }
    }

    /// The same motion computed as the sandwich `x L x*` of dual quaternions.
    ///
    /// ```
    /// use dq_core::{DualQuaternion, Line, Quaternion};
    /// let x = DualQuaternion::from_rotation_translation(
    ///     Quaternion::from_axis_angle([1.0, 0.0, 0.0], 0.7_f64), [1.0, 2.0, 3.0]);
    /// let l = Line::through([0.5, 0.0, 0.0], [0.0, 1.0, 0.0]).unwrap();
    /// let (a, b) = (l.transform(&x), l.transform_algebraic(&x));
    /// assert!((0..3).all(|i| (a.moment[i] - b.moment[i]).abs() < 1e-14));
    /// ```
    #[must_use]
    pub fn transform_algebraic(self, x: &DualQuaternion<S>) -> Self {
        Self::from_dual_quaternion(*x * self.to_dual_quaternion() * x.conj())
    }

    /// The point of the line nearest the origin, `l x m`.
    ///
    /// ```
    /// let l = dq_core::Line::through([3.0, 1.0, 0.0], [0.0, 1.0, 0.0_f64]).unwrap();
    /// assert_eq!(l.closest_point_to_origin(), [3.0, 0.0, 0.0]);
    /// ```
    #[must_use]
    pub fn closest_point_to_origin(self) -> Vec3<S> {
        cross(self.direction, self.moment)
    }
}
