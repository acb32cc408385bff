//! How the types meet the outside: conversions to and from nalgebra (`conversions`), the
//! `approx` traits for comparisons with a tolerance (`approx_eq`), and `Display`
//! (`display`). Trait implementations only; nothing here is named by path.
//!
//! May use: `algebra`, `ad`, `scalar` and `error` (it sits at the top of the crate).

mod approx_eq;
mod conversions;
mod display;
