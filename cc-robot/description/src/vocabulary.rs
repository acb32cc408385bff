//! The words of a description, shared by `continuum_robot!` and robot files, and the
//! messages for the spellings they replaced.
//!
//! A robot file is the macro's body in TOML: the same keys, words and values.
//!
//! | item | keys |
//! |---|---|
//! | `section` | `name`, `length` (mm), `tendons` (a count or a list of angles), `radius` (mm), `routing` (`per_section` \| `through`), `coordinates` (`phi_delta` \| `uv`), `max_bending` (rad), `delta` (`[min, max]` rad), `extension` (`[min, max]` mm), `twist` (`[min, max]` rad), `max_travel` (mm); for statics `youngs_modulus` (MPa), `poisson` or `shear_modulus` (MPa), `backbone_radius` (mm), `backbone_inner_radius` (mm, default 0), `disks` (a count), `density` (kg/m^3, optional), `tendon_compliance` (1/N, default 0), `pretension` (N, default 0), `motor_distance` (mm, default 0: tendon between motor and base); `tendons = 0` is a plain rod (no `radius`) |
//! | `joint` | `name`, `motion` (`revolute` \| `prismatic`), `limits` (`[min, max]`, rad or mm), `axis` (`[x, y, z]`, default z) or a DH row: `convention` (`dh` \| `mdh`), `theta` (rad), `d` (mm), `a` (mm), `alpha` (rad) |
//! | `offset`, `base`, `tool` | `translation` (`[x, y, z]` mm), `rotation` (`[w, x, y, z]`) or `axis` (`[x, y, z]`) with `angle` (rad) |

use std::f64::consts::{FRAC_PI_2, PI};

/// Default largest bending angle (rad): the paper's `phi in (0, pi/2)`.
pub const DEFAULT_MAX_BENDING: f64 = FRAC_PI_2;
/// Default bending-plane range (rad): the whole circle.
pub const DEFAULT_DELTA: [f64; 2] = [-PI, PI];

/// The item kinds, in the order they may appear: `base` first, `tool` last.
pub const ITEMS: [&str; 5] = ["base", "section", "joint", "offset", "tool"];
/// The section keys of its mechanics (statics); a section gives all or none of them.
pub const MECHANICS_KEYS: [&str; 10] = [
    "youngs_modulus",
    "poisson",
    "shear_modulus",
    "backbone_radius",
    "backbone_inner_radius",
    "disks",
    "density",
    "tendon_compliance",
    "pretension",
    "motor_distance",
];
/// The keys of a section's kinematics and tendons.
const KINEMATIC_SECTION_KEYS: [&str; 11] = [
    "name",
    "length",
    "tendons",
    "radius",
    "routing",
    "coordinates",
    "max_bending",
    "delta",
    "extension",
    "twist",
    "max_travel",
];
/// The keys of a section: its kinematics' and tendons', then its mechanics'.
pub const SECTION_KEYS: [&str; 21] = join(KINEMATIC_SECTION_KEYS, MECHANICS_KEYS);

/// `a` then `b`, at compile time.
const fn join<const A: usize, const B: usize, const C: usize>(
    a: [&'static str; A],
    b: [&'static str; B],
) -> [&'static str; C] {
    let mut out = [""; C];
    let mut i = 0;
    while i < A {
        out[i] = a[i];
        i += 1;
    }
    let mut j = 0;
    while j < B {
        out[A + j] = b[j];
        j += 1;
    }
    out
}

/// The keys of a joint: an `axis` (default `[0, 0, 1]`), after an optional `origin` pose (a
/// table of the pose keys, URDF's joint origin), or a DH row (`convention` = `dh` or `mdh`,
/// with `theta`, `d`, `a`, `alpha`, each 0 when not given).
pub const JOINT_KEYS: [&str; 10] =
    ["name", "motion", "limits", "axis", "origin", "convention", "theta", "d", "a", "alpha"];
/// The keys of a pose (`offset`, `base`, `tool`).
pub const POSE_KEYS: [&str; 4] = ["translation", "rotation", "axis", "angle"];
/// Keys whose values are angles, and so may use `deg`.
/// (A joint's `limits` too when it is revolute.)
pub const ANGLE_KEYS: [&str; 7] = ["max_bending", "delta", "twist", "angle", "tendons", "theta", "alpha"];

/// The unit of a key's value, for messages.
///
/// ```
/// assert_eq!(cc_description::vocabulary::unit_of("youngs_modulus"), "MPa");
/// assert_eq!(cc_description::vocabulary::unit_of("radius"), "mm");
/// ```
#[must_use]
pub fn unit_of(key: &str) -> &'static str {
    match key {
        "youngs_modulus" | "shear_modulus" => "MPa",
        "poisson" => "a ratio",
        "disks" => "a count",
        "density" => "kg/m^3",
        "tendon_compliance" => "1/N",
        "pretension" => "N",
        k if ANGLE_KEYS.contains(&k) => "rad",
        _ => "mm",
    }
}

/// The message for a spelling that the vocabulary replaced, naming the new word.
///
/// ```
/// use cc_description::vocabulary::old_spelling;
/// assert!(old_spelling("delta_range").unwrap().contains("`delta`"));
/// assert_eq!(old_spelling("delta"), None);
/// ```
#[must_use]
pub fn old_spelling(word: &str) -> Option<&'static str> {
    Some(match word {
        "delta_range" => "`delta_range` is now `delta`: `delta = [min, max]` (rad)",
        "per-section" => "`per-section` is now `per_section`",
        "phi-delta" => "`phi-delta` is now `phi_delta`",
        "count" => "`tendons = { count = .. }` is now `tendons = N` (or a list of angles) on the section",
        "angles" => "`tendons = { angles = [..] }` is now `tendons = [..]` on the section",
        _ => return None,
    })
}

/// The message for a table of tendons, the old spelling of the tendon keys.
pub const OLD_TENDON_TABLE: &str = "`tendons = { count, radius, routing, max_travel }` is now flat: \
     `tendons = 4` (or a list of angles), `radius = ..`, `routing = ..` and `max_travel = ..` on the section";

/// The message for the robot-wide `coordinates` of the old robot files.
pub const OLD_ROBOT_COORDINATES: &str =
    "a robot-wide `coordinates` is no longer read: set `coordinates = \"uv\"` (or \"phi_delta\") on each section";

/// `a, b or c`, for messages.
///
/// ```
/// assert_eq!(cc_description::vocabulary::one_of(&["x", "y", "z"]), "`x`, `y` or `z`");
/// ```
#[must_use]
pub fn one_of(words: &[&str]) -> String {
    let quoted: Vec<String> = words.iter().map(|w| format!("`{w}`")).collect();
    match quoted.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
        Some((last, _)) => last.clone(),
        None => String::new(),
    }
}
