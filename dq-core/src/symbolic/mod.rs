//! A symbolic scalar: the same generic kinematics, traced into an expression graph that
//! prints as LaTeX and compiles to straight-line Rust, C and JavaScript.
//!
//! Design, in four rules:
//!
//! 1. **A `Copy` handle into a per-thread arena.** [`Expr`] is a `u32` index; the nodes live
//!    in a thread-local arena, so expressions are as cheap to pass as `f64` and every generic
//!    function of the project (`Scalar` code, `DualVec<Expr, N>` for Jacobians) runs on them
//!    unchanged.
//! 2. **Hash-consing.** A node is created once: building `a * b` twice returns the same handle,
//!    so common subexpressions are shared by construction (across the passes of an AD
//!    Jacobian too), and the arena's index order is a topological order.
//! 3. **Folding at construction.** Constants fold, and the obvious identities (`x * 0`,
//!    `x * 1`, `x + 0`, `x - x`, `--x`, `sin`/`cos` of constants) never create nodes.
//! 4. **The special functions are primitives.** `sinc`, `cos_sqrt`, `sinc_sqrt` and the slope
//!    `g(s)` are nodes with their exact derivative rules (those of `DualVec`), not traces of
//!    their series branches; the code generators emit them as small helpers that are exact
//!    at 0.
//!
//! **Branches on values.** An expression has no value, so it cannot answer `<` or
//! [`Scalar::re`](crate::Scalar::re) truthfully. It answers `partial_cmp` with `None` and
//! `re()` with NaN, and records that a branch was asked for: [`trace`] returns
//! [`SymbolicError::DependsOnValue`] instead of a formula that would silently hold for one
//! sample point only. `is_finite` answers `true` (symbols stand for finite numbers). `==`
//! compares expressions structurally (same handle, same expression).
//!
//! ```
//! use dq_core::Scalar;
//! use dq_core::symbolic::{Expr, trace};
//! let f = trace(|| {
//!     let x = Expr::variable(0);
//!     (x * x).sinc_sqrt() * Expr::from_f64(2.0) + Expr::from_f64(0.0)
//! }).unwrap();
//! assert_eq!(f.to_latex(&["x"]), r"2 \operatorname{sinc}\sqrt{x^{2}}");
//! assert_eq!(f.evaluate(&[0.0]), 2.0);
//! assert!(trace(|| Expr::variable(0).abs()).is_err()); // |x| branches on the value of x
//! ```

mod codegen;
mod expr;
mod latex;
mod scalar;
mod trig_batch;

pub use codegen::{Function, Language};
pub use expr::{Expr, Node, SymbolicError, trace};
