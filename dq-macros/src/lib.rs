//! # dq-macros
//!
//! `continuum_robot!` declares a continuum robot at compile time: a dedicated zero-sized
//! type with a fixed number of coordinates, a typed configuration, limits as constants,
//! and a [`Kinematics`](../cc_robot/trait.Kinematics.html) implementation generic over the
//! scalar (so exact AD Jacobians work unchanged). Use it through `cc_robot::continuum_robot`.
//!
//! ```ignore
//! cc_robot::continuum_robot! {
//!     /// The robot of Li, Wang & Liu (2023).
//!     pub struct PaperRobot {
//!         section proximal { length: 480.0, tendons: 4, radius: 10.0 }
//!         section distal   { length: 480.0, tendons: 4, radius: 10.0 }
//!     }
//! }
//! ```
//!
//! Items, in order from the base: `base { .. }`, `section NAME { .. }`, `offset { .. }`,
//! `tool { .. }`. Section keys: `length` (mm, required), `tendons` (a count, evenly spaced,
//! or a list of angles in rad; at least 3), `radius` (mm, required), `routing`
//! (`per_section` | `through`), `coordinates` (`phi_delta` | `uv`), `max_bending` (rad,
//! default pi/2), `delta: [min, max]`, `extension: [min, max]` (mm), `twist: [min, max]`,
//! `max_travel` (mm). Pose keys: `translation: [x, y, z]`, `rotation: [w, x, y, z]` or
//! `axis: [x, y, z], angle: a`. Numbers may be written `pi`, `pi / 2`, `-pi * 0.5`.
//!
//! The crate is laid out as parse -> model -> validate -> expand; every mistake is a
//! `syn::Error` on the offending token, and after an error the type is still emitted.

mod expand;
mod model;
mod parse;
mod validate;

use proc_macro::TokenStream;

/// Declares a continuum robot type; see the crate documentation for the syntax.
#[proc_macro]
pub fn continuum_robot(input: TokenStream) -> TokenStream {
    let header = syn::parse::<parse::Header>(input.clone());
    let result = syn::parse::<parse::Declaration>(input).and_then(|d| {
        let robot = model::model(&d)?;
        validate::validate(&robot, d.name.span())?;
        Ok(expand::expand(&d, &robot))
    });
    match result {
        Ok(tokens) => tokens.into(),
        Err(e) => {
            let mut out = e.to_compile_error();
            if let Ok(h) = header {
                out.extend(expand::fallback(&h));
            }
            out.into()
        }
    }
}
