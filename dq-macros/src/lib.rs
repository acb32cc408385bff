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
//! The body is the robot description of `cc-description`, the same keys, words and values
//! as a TOML robot file. Items, in order from the base: `base { .. }` (first),
//! `section NAME { .. }` and `offset { .. }`, `tool { .. }` (last). Section keys: `length`
//! (mm, required), `tendons` (a count, evenly spaced, or a list of angles; at least 3),
//! `radius` (mm, required), `routing` (`per_section` | `through`), `coordinates`
//! (`phi_delta` | `uv`), `max_bending` (rad, default pi/2), `delta: [min, max]` (default
//! `[-pi, pi]`), `extension: [min, max]` (mm), `twist: [min, max]` (rad), `max_travel` (mm).
//! Pose keys: `translation: [x, y, z]`, `rotation: [w, x, y, z]` or `axis: [x, y, z], angle: a`.
//! Numbers are arithmetic of literals and `pi` (`2 * pi / 3`), and an angle may carry `deg`
//! (`30 deg`, `30deg`); any other suffix is an error.
//!
//! The crate is laid out as parse (tokens to the description's raw form) -> interpret and
//! validate (`cc_description::interpret`, the rules robot files also use) -> expand; every
//! mistake is a `syn::Error` spanning the offending value, and after an error the type is
//! still emitted.

mod expand;
mod parse;

use proc_macro::TokenStream;

/// Declares a continuum robot type; see the crate documentation for the syntax.
#[proc_macro]
pub fn continuum_robot(input: TokenStream) -> TokenStream {
    declare(input.into()).into()
}

/// The macro on `proc_macro2` tokens (so that unit tests can call it).
fn declare(input: proc_macro2::TokenStream) -> proc_macro2::TokenStream {
    let header = syn::parse2::<parse::Header>(input.clone());
    let result = syn::parse2::<parse::Declaration>(input).and_then(|d| {
        let (spec, locations) = cc_description::interpret(&d.raw);
        match spec {
            Ok(spec) => Ok(expand::expand(&d, &spec)),
            Err(errors) => {
                let mut all: Option<syn::Error> = None;
                for e in errors {
                    // the field's path first, as robot files print it: the key and its item
                    let message = e.to_string();
                    let error = match locations.of_error(&e) {
                        Some(tokens) => syn::Error::new_spanned(tokens, message),
                        None => syn::Error::new(d.name.span(), message),
                    };
                    match &mut all {
                        Some(a) => a.combine(error),
                        None => all = Some(error),
                    }
                }
                Err(all.unwrap_or_else(|| syn::Error::new(d.name.span(), "invalid robot declaration")))
            }
        }
    });
    match result {
        Ok(tokens) => tokens,
        Err(e) => {
            let mut out = e.to_compile_error();
            if let Ok(h) = header {
                out.extend(expand::fallback(&h));
            }
            out
        }
    }
}

#[cfg(test)]
mod tests {
    /// After an error the type is still emitted, with its `Kinematics` implementation, so
    /// code that uses it adds no error (rustc stops before checking such uses after a
    /// macro's error, so the compile-fail case `error_then_use` cannot see this).
    #[test]
    fn an_error_still_declares_the_type() {
        let input: proc_macro2::TokenStream =
            "pub struct Robot { section a { length: 100.0, tendons: 4, radius: -5.0 } }".parse().unwrap();
        let out = super::declare(input).to_string();
        assert_eq!(out.matches("compile_error").count(), 1, "{out}");
        assert!(out.contains("pub struct Robot ;"), "{out}");
        assert!(out.contains("impl :: cc_robot :: Kinematics for Robot"), "{out}");
    }
}
