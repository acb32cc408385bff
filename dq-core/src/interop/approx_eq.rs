//! Comparisons with a tolerance: the `approx` traits for quaternions, dual quaternions and
//! dual numbers, component by component (every tangent of a dual number included).
//!
//! ```
//! use approx::{assert_abs_diff_eq, assert_relative_eq};
//! use dq_core::{DualQuaternion, Quaternion};
//! let a = DualQuaternion::from_translation([1.0, 2.0, 3.0]);
//! let b = DualQuaternion::from_translation([1.0, 2.0, 3.0 + 1e-12]);
//! assert_abs_diff_eq!(a, b, epsilon = 1e-9);
//! assert_relative_eq!(Quaternion::new(1.0, 0.0, 0.0, 0.0), Quaternion::identity());
//! ```

use approx::{AbsDiffEq, RelativeEq};

use crate::ad::DualVec;
use crate::algebra::{DualQuaternion, Quaternion};

impl<S: AbsDiffEq> AbsDiffEq for Quaternion<S>
where
    S::Epsilon: Copy,
{
    type Epsilon = S::Epsilon;

    fn default_epsilon() -> S::Epsilon {
        S::default_epsilon()
    }

    fn abs_diff_eq(&self, other: &Self, epsilon: S::Epsilon) -> bool {
        self.w.abs_diff_eq(&other.w, epsilon)
            && self.x.abs_diff_eq(&other.x, epsilon)
            && self.y.abs_diff_eq(&other.y, epsilon)
            && self.z.abs_diff_eq(&other.z, epsilon)
    }
}

impl<S: RelativeEq> RelativeEq for Quaternion<S>
where
    S::Epsilon: Copy,
{
    fn default_max_relative() -> S::Epsilon {
        S::default_max_relative()
    }

    fn relative_eq(&self, other: &Self, epsilon: S::Epsilon, max_relative: S::Epsilon) -> bool {
        self.w.relative_eq(&other.w, epsilon, max_relative)
            && self.x.relative_eq(&other.x, epsilon, max_relative)
            && self.y.relative_eq(&other.y, epsilon, max_relative)
            && self.z.relative_eq(&other.z, epsilon, max_relative)
    }
}

impl<S: AbsDiffEq> AbsDiffEq for DualQuaternion<S>
where
    S::Epsilon: Copy,
{
    type Epsilon = S::Epsilon;

    fn default_epsilon() -> S::Epsilon {
        S::default_epsilon()
    }

    fn abs_diff_eq(&self, other: &Self, epsilon: S::Epsilon) -> bool {
        self.real.abs_diff_eq(&other.real, epsilon) && self.dual.abs_diff_eq(&other.dual, epsilon)
    }
}

impl<S: RelativeEq> RelativeEq for DualQuaternion<S>
where
    S::Epsilon: Copy,
{
    fn default_max_relative() -> S::Epsilon {
        S::default_max_relative()
    }

    fn relative_eq(&self, other: &Self, epsilon: S::Epsilon, max_relative: S::Epsilon) -> bool {
        self.real.relative_eq(&other.real, epsilon, max_relative)
            && self.dual.relative_eq(&other.dual, epsilon, max_relative)
    }
}

/// Values and every tangent within the tolerance.
///
/// ```
/// use approx::abs_diff_eq;
/// let (a, b) = (dq_core::Dual::new(1.0, [2.0]), dq_core::Dual::new(1.0, [2.5]));
/// assert!(a == b); // `==` compares values only
/// assert!(!abs_diff_eq!(a, b, epsilon = 0.1)); // the tangents differ
/// ```
impl<T: AbsDiffEq, const N: usize> AbsDiffEq for DualVec<T, N>
where
    T::Epsilon: Copy,
    Self: PartialEq,
{
    type Epsilon = T::Epsilon;

    fn default_epsilon() -> T::Epsilon {
        T::default_epsilon()
    }

    fn abs_diff_eq(&self, other: &Self, epsilon: T::Epsilon) -> bool {
        self.re.abs_diff_eq(&other.re, epsilon)
            && self.eps.iter().zip(&other.eps).all(|(a, b)| a.abs_diff_eq(b, epsilon))
    }
}

impl<T: RelativeEq, const N: usize> RelativeEq for DualVec<T, N>
where
    T::Epsilon: Copy,
    Self: PartialEq,
{
    fn default_max_relative() -> T::Epsilon {
        T::default_max_relative()
    }

    fn relative_eq(&self, other: &Self, epsilon: T::Epsilon, max_relative: T::Epsilon) -> bool {
        self.re.relative_eq(&other.re, epsilon, max_relative)
            && self.eps.iter().zip(&other.eps).all(|(a, b)| a.relative_eq(b, epsilon, max_relative))
    }
}
