//! TOML robot files: round trips and errors that name the offending key.

use cc_robot::prelude::*;
use cc_robot::presets;

const THREE_SECTIONS: &str = r#"
name = "three sections"
coordinates = "uv"

[base]
translation = [0.0, 0.0, 50.0]

[[links]]
kind = "section"
name = "proximal"
length = 200.0
tendons = { count = 3, radius = 8.0, routing = "through", max_travel = 20.0 }

[[links]]
kind = "offset"
translation = [0.0, 0.0, 15.0]

[[links]]
kind = "section"
name = "middle"
length = 150.0
coordinates = "phi-delta"
max_bending = 1.2
tendons = { angles = [0.0, 2.0943951023931953, 4.1887902047863905], radius = 7.0 }

[[links]]
kind = "section"
name = "distal"
length = 100.0
extension = [80.0, 120.0]
twist = [-0.5, 0.5]
tendons = { count = 3, radius = 6.0 }

[tool]
translation = [0.0, 0.0, 5.0]
axis = [0.0, 0.0, 1.0]
angle = 0.25
"#;

#[test]
fn a_three_section_file_loads_and_round_trips() {
    let robot = Chain::from_toml(THREE_SECTIONS).unwrap();
    assert_eq!(robot.dof(), 8);
    assert_eq!(robot.coordinate_labels(), ["u1", "v1", "phi2", "delta2", "u3", "v3", "L3", "tau3"]);
    let text = RobotFile::from_chain(&robot).to_toml().unwrap();
    let again = Chain::from_toml(&text).unwrap();
    let q = [0.1, 0.2, 0.5, 1.0, -0.3, 0.2, 90.0, 0.1];
    let (a, b) = (robot.pose(&q).unwrap(), again.pose(&q).unwrap());
    assert!((0..8).all(|i| (a.to_array()[i] - b.to_array()[i]).abs() < 1e-12));
    assert_eq!(
        robot.position(&robot.straight_configuration()).unwrap(),
        [0.0, 0.0, 50.0 + 200.0 + 15.0 + 150.0 + 100.0 + 5.0]
    );
}

#[test]
fn the_preset_round_trips() {
    let robot = presets::paper_robot();
    let text = RobotFile::from_chain(&robot).to_toml().unwrap();
    assert_eq!(Chain::from_toml(&text).unwrap(), robot);
}

fn error_of(text: &str) -> String {
    Chain::from_toml(text).unwrap_err().to_string()
}

#[test]
fn errors_name_the_offending_key() {
    let bad_key = THREE_SECTIONS.replace("length = 150.0", "lenght = 150.0");
    assert!(error_of(&bad_key).contains("lenght"), "{}", error_of(&bad_key));
    let negative = THREE_SECTIONS.replace("length = 150.0", "length = -150.0");
    assert!(error_of(&negative).contains("links[2].length"), "{}", error_of(&negative));
    let radius = THREE_SECTIONS.replace("radius = 7.0", "radius = 0.0");
    assert!(error_of(&radius).contains("links[2].tendons.radius"));
    let two = THREE_SECTIONS.replace("count = 3, radius = 6.0", "count = 2, radius = 6.0");
    assert!(error_of(&two).contains("at least 3 tendons"));
    let ext = THREE_SECTIONS.replace("extension = [80.0, 120.0]", "extension = [110.0, 120.0]");
    assert!(error_of(&ext).contains("contain the rest length"));
    let reversed = THREE_SECTIONS.replace("twist = [-0.5, 0.5]", "twist = [0.5, -0.5]");
    assert!(error_of(&reversed).contains("links[3].twist"));
    let dup = THREE_SECTIONS.replace("name = \"middle\"", "name = \"proximal\"");
    assert!(error_of(&dup).contains("used twice"));
    let kind = THREE_SECTIONS.replace("kind = \"offset\"", "kind = \"spring\"");
    assert!(error_of(&kind).contains("spring"));
    let rot = THREE_SECTIONS.replace("translation = [0.0, 0.0, 15.0]", "rotation = [2.0, 0.0, 0.0, 0.0]");
    assert!(error_of(&rot).contains("unit quaternion"));
    assert!(error_of("name = 'x'\nlinks = []").contains("at least one section"));
    assert!(error_of("not toml at all [").contains("robot file"));
}
