//! TOML robot files: the macro's vocabulary, round trips, old spellings, and errors that
//! name the offending field and its line.

use cc_robot::prelude::*;
use cc_robot::presets;

const THREE_SECTIONS: &str = r#"
name = "three sections"

[base]
translation = [0.0, 0.0, 50.0]

[[links]]
kind = "section"
name = "proximal"
length = 200.0
tendons = 3
radius = 8.0
routing = "through"
max_travel = 20.0
coordinates = "uv"

[[links]]
kind = "offset"
translation = [0.0, 0.0, 15.0]

[[links]]
kind = "section"
name = "middle"
length = 150.0
max_bending = "1.2"
tendons = [0.0, "2 * pi / 3", "4 * pi / 3"]
radius = 7.0

[[links]]
kind = "section"
name = "distal"
length = 100.0
extension = [80.0, 120.0]
twist = ["-0.5", 0.5]
tendons = 3
radius = 6.0
coordinates = "uv"

[tool]
translation = [0.0, 0.0, 5.0]
axis = [0.0, 0.0, 1.0]
angle = "0.25"
"#;

#[test]
fn a_three_section_file_loads_and_round_trips() {
    let robot = Chain::from_toml(THREE_SECTIONS).unwrap();
    assert_eq!(robot.dof(), 8);
    assert_eq!(robot.space().labels(), ["u1", "v1", "phi2", "delta2", "u3", "v3", "L3", "tau3"]);
    let again = Chain::from_toml(&robot.to_toml()).unwrap();
    assert_eq!(again, robot);
    let q = [0.1, 0.2, 0.5, 1.0, -0.3, 0.2, 90.0, 0.1];
    let (a, b) = (robot.pose(&q).unwrap(), again.pose(&q).unwrap());
    assert_eq!(a, b);
    assert_eq!(
        robot.position(&robot.straight_configuration()).unwrap(),
        [0.0, 0.0, 50.0 + 200.0 + 15.0 + 150.0 + 100.0 + 5.0]
    );
    let middle = robot.sections().nth(1).unwrap();
    assert_eq!(middle.tendons.angles[1], 2.0 * std::f64::consts::PI / 3.0);
}

#[test]
fn the_preset_round_trips() {
    let robot = presets::paper_robot();
    assert_eq!(Chain::from_toml(&robot.to_toml()).unwrap(), robot);
}

fn error_of(text: &str) -> String {
    Chain::from_toml(text).unwrap_err().to_string()
}

/// The error names the field and the line of the offending value: the line of `marker`.
fn assert_error(text: &str, marker: &str, needle: &str) {
    let line = text.lines().position(|l| l.contains(marker)).expect("marker in the text") + 1;
    let e = error_of(text);
    assert!(e.starts_with(&format!("<text>:{line}: ")), "line {line} expected: {e}");
    assert!(e.contains(needle), "{needle:?} expected: {e}");
}

#[test]
fn errors_name_the_offending_field_and_line() {
    assert_error(&THREE_SECTIONS.replace("length = 150.0", "lenght = 150.0"), "lenght", "unknown key `lenght`");
    assert_error(&THREE_SECTIONS.replace("length = 150.0", "length = -150.0"), "-150", "links[2].length");
    assert_error(&THREE_SECTIONS.replace("radius = 7.0", "radius = 0.0"), "radius = 0.0", "links[2].radius");
    assert_error(
        &THREE_SECTIONS.replace("tendons = 3\nradius = 6.0", "tendons = 2\nradius = 6.0"),
        "tendons = 2",
        "3 to 1024 tendons",
    );
    assert_error(
        &THREE_SECTIONS.replace("extension = [80.0, 120.0]", "extension = [110.0, 120.0]"),
        "extension",
        "contain the rest length",
    );
    assert_error(&THREE_SECTIONS.replace("twist = [\"-0.5\", 0.5]", "twist = [0.5, -0.5]"), "twist", "links[3].twist");
    assert_error(&THREE_SECTIONS.replace("name = \"middle\"", "name = 'proximal'"), "'proximal'", "used twice");
    assert_error(&THREE_SECTIONS.replace("kind = \"offset\"", "kind = \"spring\""), "spring", "unknown item `spring`");
    assert_error(
        &THREE_SECTIONS.replace("translation = [0.0, 0.0, 15.0]", "rotation = [2.0, 0.0, 0.0, 0.0]"),
        "rotation",
        "unit quaternion",
    );
    assert_error(
        &THREE_SECTIONS.replace("max_bending = \"1.2\"", "max_bending = \"1.2 mm\""),
        "max_bending",
        "unknown suffix `mm`",
    );
    assert_error(
        &THREE_SECTIONS.replace("max_bending = \"1.2\"", "max_bending = \"pi / 0\""),
        "max_bending",
        "division by zero",
    );
    assert_error(
        &THREE_SECTIONS.replace("max_travel = 20.0", "max_travel = \"20 deg\""),
        "max_travel",
        "only to angles",
    );
    assert_error(&THREE_SECTIONS.replace("radius = 7.0", "radius = true"), "radius = true", "takes a number");
    assert_error(
        &THREE_SECTIONS.replace("tendons = 3\nradius = 8.0", "tendons = 1e9\nradius = 8.0"),
        "tendons = 1e9",
        "3 to 1024",
    );
    assert!(error_of("name = 'x'\nlinks = []").contains("at least one section"));
    assert!(error_of("not toml at all [").starts_with("<text>: "));
}

#[test]
fn old_spellings_are_errors_that_name_the_new_word() {
    let old = [
        ("tendons = 3\nradius = 8.0", "tendons = { count = 3, radius = 8.0 }\nradius = 8.0", "is now flat"),
        ("routing = \"through\"", "routing = \"per-section\"", "`per_section`"),
        (
            "coordinates = \"uv\"\n\n[[links]]\nkind = \"offset\"",
            "coordinates = \"phi-delta\"\n\n[[links]]\nkind = \"offset\"",
            "`phi_delta`",
        ),
        ("max_bending = \"1.2\"", "delta_range = [-1.0, 1.0]", "is now `delta`"),
        ("name = \"three sections\"", "name = \"three sections\"\ncoordinates = \"uv\"", "on each section"),
    ];
    for (new, old, needle) in old {
        let text = THREE_SECTIONS.replacen(new, old, 1);
        assert_ne!(text, THREE_SECTIONS, "{new}");
        let e = error_of(&text);
        assert!(e.contains(needle), "{needle}: {e}");
    }
}

#[test]
fn io_and_toml_errors_keep_their_source() {
    use std::error::Error as _;
    let e = Chain::from_file("/no/such/robot.toml").unwrap_err();
    assert!(matches!(e, RobotError::Io { .. }));
    assert!(e.source().unwrap().downcast_ref::<std::io::Error>().is_some());
    let e = Chain::from_toml("name = [").unwrap_err();
    assert!(e.source().unwrap().downcast_ref::<toml::de::Error>().is_some());
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]
    /// Any chain of sections and turned offsets reads back from its robot file exactly: the
    /// rotations are written as the reader normalises them.
    #[test]
    fn random_chains_with_turned_offsets_read_back_exactly(
        turns in proptest::collection::vec((-3.2f64..3.2, -1.0f64..1.0, -1.0f64..1.0, 0.1f64..1.0, -50.0f64..50.0), 1..5),
        base_angle in -3.2f64..3.2,
    ) {
        let section = |k: usize| {
            cc_robot::Section::new(format!("s{k}"), 100.0 + 10.0 * k as f64, cc_robot::TendonLayout::evenly_spaced(4, 5.0).unwrap()).unwrap()
        };
        let rotation = |axis: [f64; 3], angle: f64| {
            let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
            dq_core::Quaternion::from_axis_angle(axis.map(|a| a / n), angle)
        };
        let mut b = cc_robot::Chain::builder("random")
            .base(dq_core::DualQuaternion::from_rotation(rotation([0.3, -0.2, 1.0], base_angle)));
        for (k, &(angle, ax, ay, az, shift)) in turns.iter().enumerate() {
            b = b.section(section(k)).offset(dq_core::DualQuaternion::from_rotation_translation(
                rotation([ax, ay, az], angle),
                [shift, 0.5 * shift, 10.0],
            ));
        }
        // a turn that is not about z cannot carry through-routed tendons: per-section tendons
        let chain = b.section(section(99)).build().unwrap();
        let text = chain.to_toml();
        let back = cc_robot::Chain::from_toml(&text).unwrap();
        proptest::prop_assert_eq!(&back, &chain, "{}", text);
        proptest::prop_assert_eq!(back.to_toml(), text);
    }
}
