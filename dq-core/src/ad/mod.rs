//! Forward-mode automatic differentiation.
//!
//! [`DualVec<T, N>`] is a number `re + sum_i eps_i e_i` with `e_i e_j = 0`: the same algebra
//! (`eps^2 = 0`) as the dual unit of a dual quaternion. Evaluating any function written over
//! [`Scalar`](crate::Scalar) with `DualVec` inputs yields its value and `N` directional
//! derivatives in one pass, exactly (to rounding), on the stack.
//!
//! The derivative rule of every elementary function is written once, in [`rules`].
//! [`matrix`] has gradients, Jacobians and Hessians of functions of nalgebra vectors,
//! fixed-size and dynamic-size.

mod dual;
mod jacobian;
pub mod matrix;
pub mod rules;

pub use dual::{Dual, DualVec};
pub use jacobian::{derivative, gradient, jacobian, variables, variables_from};
