//! # cc-description
//!
//! What a tendon-driven continuum robot *is*, written once. The `continuum_robot!` macro
//! (`dq-macros`), TOML robot files and the runtime builders of `cc-robot` all go through
//! this crate, so they share:
//!
//! - the **vocabulary** ([`vocabulary`]): item kinds, keys and words, and the messages for
//!   the old spellings;
//! - **numbers** ([`expr`]): arithmetic of literals and `pi`, with an optional `deg`;
//! - the **defaults** (`max_bending = pi/2`, `delta = [-pi, pi]`, even tendon spacing);
//! - the **coordinate layout** of a section ([`CoordinateLayout`]): the bending pair, then
//!   the arc length if extensible, then the twist;
//! - the **mechanics** of a backbone for statics ([`Mechanics`]): modulus, radius, disks;
//! - every **validation rule**, reporting `(field path, message)` ([`DescriptionError`]).
//!
//! Front ends turn their syntax into a [`RawRobot`] whose values carry a location of the
//! front end's choosing (a span in the macro, a byte range in a file); [`interpret`] gives a
//! validated [`RobotSpec`] or every error with its path, and [`Locations`] maps a path back
//! to the location of the whole offending value.
//!
//! ```
//! use cc_description::{RawEntry, RawItem, RawRobot, RawValue, interpret};
//! let text = |s: &str| RawValue::Text(s.to_owned(), ());
//! let section = RawItem::new("section", (), vec![
//!     RawEntry::new("name", text("proximal")),
//!     RawEntry::new("length", RawValue::Number(300.0, ())),
//!     RawEntry::new("tendons", text("4")),
//!     RawEntry::new("radius", text("9")),
//!     RawEntry::new("max_bending", text("90 deg")),
//! ]);
//! let raw = RawRobot { name: Some(("Snake".into(), ())), items: vec![section], extra: vec![] };
//! let (spec, _locations) = interpret(&raw);
//! let spec = spec.unwrap();
//! assert_eq!(spec.sections().next().unwrap().max_bending, std::f64::consts::FRAC_PI_2);
//! ```

mod error;
pub mod expr;
mod interpret;
mod joint;
mod layout;
mod mechanics;
mod raw;
mod spec;
mod validate;
pub mod vocabulary;

pub use error::DescriptionError;
pub use interpret::{Locations, interpret};
pub use joint::{DhRow, JointMotion, JointPlacement, JointSpec, MAX_PRISMATIC_TRAVEL, MAX_REVOLUTE_SPAN};
pub use layout::{CoordinateLayout, CoordinateRole};
pub use mechanics::{MAX_DISKS, Mechanics, shear_from_poisson};
pub use raw::{RawEntry, RawItem, RawRobot, RawValue};
pub use spec::{Coordinates, LinkSpec, PoseSpec, RobotSpec, Routing, SectionSpec, TendonLayout, evenly_spaced_angles};
pub use validate::{MAX_SECTIONS, MAX_TENDONS, MIN_TENDON_RADIUS};
