//! SIMD lanes as a [`Scalar`](crate::Scalar): [`F64x4`] holds four `f64`s (four configurations) and runs the
//! same generic kinematics on all four at once (`wide`'s lanes), with vectorised sine and
//! cosine within 2 ulps of `std`'s (a test checks). [`Lanes`] is the same scalar on any
//! four-lane register type that implements [`LaneVector`]: `cc-robot`'s batches run it on
//! AVX2 registers where the CPU has them.
//!
//! Comparisons (`==`, `<`) and [`Scalar::re`](crate::Scalar::re) look at lane 0, like a dual number's look at
//! its value. Generic code must therefore not branch on values; the kinematics does not,
//! except inside the special functions, which this type evaluates lane by lane (each lane
//! takes its own series or closed form, exactly as `f64` does).
//!
//! ```
//! use dq_core::{Scalar, simd::F64x4};
//! let x = F64x4::new([0.0, 0.5, 1.0, 2.0]);
//! let y = (x * 0.5).sinc();
//! assert_eq!(y.to_array()[0], 1.0);
//! assert_eq!(y.to_array()[3], 1.0_f64.sin());
//! ```
//!
//! Owns the register operations the lanes need ([`LaneVector`], `lane_vector`), the lanes'
//! sine and cosine (`trig`, on any `LaneVector`), and the [`Scalar`](crate::Scalar) on four
//! lanes ([`Lanes`], `lanes`, which uses both). May use: `scalar` (the trait and the special
//! functions' series) and nothing else of the crate.

mod lane_vector;
mod lanes;
mod trig;

pub use lane_vector::LaneVector;
pub use lanes::{F64x4, Lanes};
