//! 3-vectors as plain arrays `[S; 3]` (no heap, any scalar), and their operations.
//!
//! Named `Vec3` so that it does not collide with nalgebra's `Vector3` under glob imports;
//! [`DualQuaternion`](crate::DualQuaternion) and [`Line`](crate::Line) take and return it,
//! and `nalgebra::Vector3::from(v)` converts.
//!
//! ```
//! use dq_core::vec3;
//! let (a, b) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
//! assert_eq!(vec3::cross(a, b), [0.0, 0.0, 1.0]);
//! assert_eq!(vec3::distance([0.0, 3.0, 0.0], [4.0, 0.0, 0.0]), 5.0);
//! ```

use crate::scalar::Scalar;

/// A 3-vector as a plain array.
pub type Vec3<S> = [S; 3];

/// `a + b`.
///
/// ```
/// assert_eq!(dq_core::vec3::add([1.0, 2.0, 3.0], [1.0, 1.0, 1.0]), [2.0, 3.0, 4.0]);
/// ```
#[inline]
#[must_use]
pub fn add<S: Scalar>(a: Vec3<S>, b: Vec3<S>) -> Vec3<S> {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `a - b`.
///
/// ```
/// assert_eq!(dq_core::vec3::sub([1.0, 2.0, 3.0], [1.0, 1.0, 1.0]), [0.0, 1.0, 2.0]);
/// ```
#[inline]
#[must_use]
pub fn sub<S: Scalar>(a: Vec3<S>, b: Vec3<S>) -> Vec3<S> {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `k a`.
///
/// ```
/// assert_eq!(dq_core::vec3::scale(2.0, [1.0, 2.0, 3.0]), [2.0, 4.0, 6.0]);
/// ```
#[inline]
#[must_use]
pub fn scale<S: Scalar>(k: S, a: Vec3<S>) -> Vec3<S> {
    [k * a[0], k * a[1], k * a[2]]
}

/// `a . b`.
///
/// ```
/// assert_eq!(dq_core::vec3::dot([1.0, 2.0, 3.0], [4.0, 5.0, 6.0]), 32.0);
/// ```
#[inline]
#[must_use]
pub fn dot<S: Scalar>(a: Vec3<S>, b: Vec3<S>) -> S {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `a x b`.
///
/// ```
/// assert_eq!(dq_core::vec3::cross([0.0, 1.0, 0.0], [0.0, 0.0, 1.0]), [1.0, 0.0, 0.0]);
/// ```
#[inline]
#[must_use]
pub fn cross<S: Scalar>(a: Vec3<S>, b: Vec3<S>) -> Vec3<S> {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// `|a|`, scaled so that it neither overflows nor underflows (`|[1e200; 3]|` is finite).
///
/// ```
/// assert_eq!(dq_core::vec3::norm([3.0, 4.0, 0.0]), 5.0);
/// assert!(dq_core::vec3::norm([1e200_f64, 1e200, 0.0]).is_finite());
/// ```
#[inline]
#[must_use]
pub fn norm<S: Scalar>(a: Vec3<S>) -> S {
    a[0].hypot(a[1]).hypot(a[2])
}

/// `|a - b|`.
///
/// ```
/// assert_eq!(dq_core::vec3::distance([1.0, 1.0, 1.0], [1.0, 1.0, 3.0]), 2.0);
/// ```
#[inline]
#[must_use]
pub fn distance<S: Scalar>(a: Vec3<S>, b: Vec3<S>) -> S {
    norm(sub(a, b))
}
