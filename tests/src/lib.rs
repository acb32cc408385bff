//! Cross-crate integration tests (in `tests/`) and the book's and README's code blocks,
//! compiled and run as doctests: every Rust block of `book/src/*.md` is a test here.

#[doc = include_str!("../../README.md")]
mod readme {}

/// The book's chapters (mdBook markdown with KaTeX math, not rustdoc: brackets in formulas
/// are not links).
#[allow(rustdoc::broken_intra_doc_links)]
pub mod book {
    #[doc = include_str!("../../book/src/introduction.md")]
    pub mod introduction {}
    #[doc = include_str!("../../book/src/conventions.md")]
    pub mod conventions {}
    #[doc = include_str!("../../book/src/dual-numbers.md")]
    pub mod dual_numbers {}
    #[doc = include_str!("../../book/src/quaternions.md")]
    pub mod quaternions {}
    #[doc = include_str!("../../book/src/section.md")]
    pub mod section {}
    #[doc = include_str!("../../book/src/tendons.md")]
    pub mod tendons {}
    #[doc = include_str!("../../book/src/chains-jacobians.md")]
    pub mod chains_jacobians {}
    #[doc = include_str!("../../book/src/joints.md")]
    pub mod joints {}
    #[doc = include_str!("../../book/src/obstacles.md")]
    pub mod obstacles {}
    #[doc = include_str!("../../book/src/dq-robotics.md")]
    pub mod dq_robotics {}
    #[doc = include_str!("../../book/src/python.md")]
    pub mod python {}
    #[doc = include_str!("../../book/src/inverse-kinematics.md")]
    pub mod inverse_kinematics {}
    #[doc = include_str!("../../book/src/trajectory.md")]
    pub mod trajectory {}
    #[doc = include_str!("../../book/src/statics.md")]
    pub mod statics {}
    #[doc = include_str!("../../book/src/dynamics.md")]
    pub mod dynamics {}
    #[doc = include_str!("../../book/src/calibration.md")]
    pub mod calibration {}
    #[doc = include_str!("../../book/src/symbolic.md")]
    pub mod symbolic {}
    #[doc = include_str!("../../book/src/reproducing.md")]
    pub mod reproducing {}
    #[doc = include_str!("../../book/src/errata.md")]
    pub mod errata {}
    #[doc = include_str!("../../book/src/tutorials.md")]
    pub mod tutorials {}
}
