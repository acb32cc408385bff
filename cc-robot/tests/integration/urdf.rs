//! URDF import: the Franka Panda's URDF (example-robot-data) against the `panda` preset, robot
//! files with a `urdf` link, every joint type on a hand-written fixture, and the errors.

use cc_robot::prelude::*;
use cc_robot::{Chain, RobotError, presets, reference};
use dq_core::DualQuaternion;

const PANDA: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/urdf/panda.urdf");

/// A seeded walk through the limits (no `rand` in the tests of this crate).
fn configurations(limits: &[[f64; 2]], count: usize) -> Vec<Vec<f64>> {
    let mut state = 0x9e37_79b9_7f4a_7c15_u64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..count).map(|_| limits.iter().map(|[lo, hi]| lo + (hi - lo) * next()).collect()).collect()
}

#[test]
fn the_panda_urdf_is_the_preset_with_its_base_41_3_mm_along_x() {
    let urdf = Chain::from_urdf(PANDA, Some("panda_link0"), "panda_link8").unwrap();
    let preset = presets::franka_panda();
    assert_eq!(urdf.space().labels()[0], "panda_joint1");
    // the manufacturer's limits, the URDF's and the preset's
    assert_eq!(urdf.space().limits(), preset.space().limits());
    let base = DualQuaternion::from_translation([41.3, 0.0, 0.0]);
    let mut worst = 0.0_f64;
    for q in configurations(preset.space().limits(), 100) {
        let (a, b) = ((base * urdf.pose(&q).unwrap()).to_matrix4(), preset.pose(&q).unwrap().to_matrix4());
        for (r, c) in (0..3).flat_map(|r| (0..4).map(move |c| (r, c))) {
            let scale = if c == 3 { 1.0 } else { 1000.0 }; // rotation entries weighed by 1 m
            worst = worst.max(scale * (a[(r, c)] - b[(r, c)]).abs());
        }
        // and the homogeneous-matrix reference of the URDF joints
        let m = reference::tip_matrix(&urdf, &q).unwrap();
        assert!((m - urdf.pose(&q).unwrap().to_matrix4()).abs().max() < 1e-9, "{q:?}");
    }
    assert!(worst < 1e-9, "worst {worst:e} mm");
    println!("the Panda's URDF against the preset at 100 configurations: worst {worst:e} mm");
}

#[test]
fn a_robot_file_puts_sections_after_a_urdf_arm() {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/panda_tdcr.toml");
    let hybrid = Chain::from_file(file).unwrap();
    assert_eq!(hybrid.dof(), 11);
    let arm = presets::franka_panda();
    let tdcr = presets::paper_robot();
    let q: Vec<f64> = vec![0.3, -0.2, 0.5, -1.4, 0.1, 1.9, -0.6, 0.4, 0.3, 0.2, -1.0];
    let expected = arm.pose(&q[..7]).unwrap() * tdcr.pose(&q[7..]).unwrap();
    let got = hybrid.pose(&q).unwrap();
    assert!(got.translation().iter().zip(expected.translation()).all(|(a, b)| (a - b).abs() < 1e-9));
    // the file written back reads back as the same robot, origins included
    assert_eq!(Chain::from_toml(&hybrid.to_toml()).unwrap(), hybrid);
}

const FIXTURE: &str = r#"<?xml version="1.0"?>
<robot name="fixture">
  <link name="world"/>
  <link name="stage"/>
  <link name="turret"/>
  <link name="arm"/>
  <link name="flange"/>
  <link name="camera"/>
  <joint name="slide" type="prismatic">
    <parent link="world"/><child link="stage"/>
    <origin xyz="0.1 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 2"/>
    <limit lower="0" upper="0.25" effort="10" velocity="1"/>
  </joint>
  <joint name="spin" type="continuous">
    <parent link="stage"/><child link="turret"/>
    <origin xyz="0 0 0.2" rpy="0 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link="turret"/><child link="arm"/>
    <origin xyz="0 0.1 0" rpy="0.3 -0.4 0.5"/>
    <limit lower="-1" upper="1.5"/>
  </joint>
  <joint name="bolt" type="fixed">
    <parent link="arm"/><child link="flange"/>
    <origin xyz="0 0 0.3"/>
  </joint>
  <joint name="side" type="fixed">
    <parent link="turret"/><child link="camera"/>
  </joint>
</robot>
"#;

#[test]
fn every_joint_type_of_a_urdf_in_mm() {
    let chain = Chain::from_urdf_str(FIXTURE, None, "flange").unwrap();
    assert_eq!(chain.space().labels(), ["slide", "spin", "elbow"]);
    let limits = chain.space().limits();
    assert_eq!(limits[0], [0.0, 250.0]); // metres to mm
    assert_eq!(limits[1], [-4.0 * std::f64::consts::PI, 4.0 * std::f64::consts::PI]);
    assert_eq!(limits[2], [-1.0, 1.5]);
    // written out by hand: the prismatic axis normalised, the default axis x, rpy = Rz Ry Rx
    use nalgebra::{Matrix4, Rotation3, Vector3};
    let t = |x: f64, y: f64, z: f64| Matrix4::new_translation(&Vector3::new(x, y, z));
    let r = |axis: Vector3<f64>, a: f64| {
        Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), a).to_homogeneous()
    };
    let (x, y, z) = (Vector3::x(), Vector3::y(), Vector3::z());
    for q in [[0.0, 0.0, 0.0], [120.0, 2.5, -0.7], [250.0, -9.0, 1.4]] {
        let expected = t(100.0, 0.0, 50.0)
            * t(0.0, 0.0, q[0])
            * t(0.0, 0.0, 200.0)
            * r(z, std::f64::consts::FRAC_PI_2)
            * r(z, q[1])
            * t(0.0, 100.0, 0.0)
            * r(z, 0.5)
            * r(y, -0.4)
            * r(x, 0.3)
            * r(x, q[2])
            * t(0.0, 0.0, 300.0);
        let got = chain.pose(&q).unwrap().to_matrix4();
        assert!((got - expected).abs().max() < 1e-9, "{q:?}\n{got}\n{expected}");
    }
    // a branch: the camera's path leaves the arm out; a base link cuts the path
    assert_eq!(Chain::from_urdf_str(FIXTURE, None, "camera").unwrap().dof(), 2);
    assert_eq!(Chain::from_urdf_str(FIXTURE, Some("turret"), "flange").unwrap().space().labels(), ["elbow"]);
}

fn error(text: &str, base: Option<&str>, tip: &str) -> String {
    match Chain::from_urdf_str(text, base, tip).unwrap_err() {
        e @ RobotError::Urdf { .. } => e.to_string(),
        other => panic!("not a URDF error: {other:?}"),
    }
}

#[test]
fn urdf_errors_name_the_element_and_its_line() {
    let with = |from: &str, to: &str| FIXTURE.replacen(from, to, 1);
    let cases = [
        (with(r#"type="continuous""#, r#"type="floating""#), "<text>:15: joint `spin` is floating: only revolute"),
        (
            with(r#"<axis xyz="0 0 1"/>"#, r#"<axis xyz="0 0 1"/><mimic joint="slide"/>"#),
            "<text>:18: joint `spin` mimics another joint",
        ),
        (with(r#"<limit lower="-1" upper="1.5"/>"#, ""), "<text>:20: revolute joint `elbow` needs <limit"),
        (
            with(r#"rpy="0.3 -0.4 0.5""#, r#"rpy="0.3 nan 0.5""#),
            "<text>:22: <origin rpy=\"0.3 nan 0.5\">: expected 3 finite numbers",
        ),
        (
            with(r#"<child link="arm"/>"#, r#"<child link="elbow"/>"#),
            "<text>:21: joint `elbow`: no link `elbow` is declared",
        ),
        (
            with(r#"<child link="camera"/>"#, r#"<child link="arm"/>"#),
            "<text>:29: link `arm` has two parent joints, `elbow` and `side`",
        ),
        (with(r#"type="revolute""#, r#"type="hinge""#), "<text>:20: joint `elbow` has type `hinge`"),
        (with(r#"upper="1.5""#, r#"upper="-2""#), "<text>:20: joint `elbow`: must be a finite range"),
        (with("</robot>", ""), "<text>:1: not valid XML: the root node was opened but never closed"),
        (with(r#"<axis xyz="0 0 2"/>"#, r#"<axis xyz="0 0 0"/>"#), "<text>:12: joint `slide` has a zero axis"),
    ];
    for (text, start) in &cases {
        let e = error(text, None, "flange");
        assert!(e.starts_with(start), "{e}\nexpected {start}");
    }
    assert!(error(FIXTURE, None, "gripper").contains("no link `gripper` (tip_link); the links are `arm`, `camera`"));
    assert!(
        error(FIXTURE, Some("arm"), "camera")
            .contains("link `camera` does not descend from base_link `arm`: its root is `world`")
    );
    // a mimic joint off the path does not matter (the Panda's fingers)
    assert!(Chain::from_urdf(PANDA, None, "panda_hand").is_ok());
    assert!(Chain::from_urdf(PANDA, None, "panda_rightfinger").unwrap_err().to_string().contains("mimics"));
}

#[test]
fn robot_file_urdf_links_say_what_they_need() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/robots");
    let text = |body: &str| format!("name = 'r'\n[[links]]\nkind = 'urdf'\n{body}\n");
    let load = |body: &str| {
        let path = std::env::temp_dir().join(format!("urdf-link-{}.toml", body.len()));
        std::fs::write(&path, text(body)).unwrap();
        let r = Chain::from_file(&path);
        let _ = std::fs::remove_file(&path);
        r
    };
    let e = Chain::from_toml(&text("file = 'x.urdf'")).unwrap_err().to_string();
    assert_eq!(e, "<text>:3: links[0].tip_link: a `urdf` link needs `tip_link` (the URDF link where the chain ends)");
    let e = Chain::from_toml(&text("file = 'x.urdf'\ntip_link = 'a'\ncolour = 'red'")).unwrap_err().to_string();
    assert!(e.starts_with("<text>:6: links[0].colour: unknown key `colour` in `urdf`"), "{e}");
    let absolute = format!("file = '{dir}/urdf/panda.urdf'\ntip_link = 'panda_link8'");
    assert_eq!(load(&absolute).unwrap().dof(), 7);
    assert!(load("file = 'nowhere.urdf'\ntip_link = 'a'").unwrap_err().to_string().contains("nowhere.urdf"));
}

#[test]
fn a_joints_origin_in_a_robot_file_is_a_pose_table() {
    let joint = |origin: &str, extra: &str| {
        format!(
            "name = 'r'\n[[links]]\nkind = 'joint'\nname = 'j'\nmotion = 'revolute'\nlimits = [-1, 1]\n{extra}origin = {origin}\n"
        )
    };
    let chain =
        Chain::from_toml(&joint("{ translation = [0, 0, 300], axis = [1, 0, 0], angle = 'pi / 2' }", "")).unwrap();
    let p = chain.position(&[0.0]).unwrap();
    assert!((p[2] - 300.0).abs() < 1e-12 && p[0].abs() < 1e-12, "{p:?}");
    let e = Chain::from_toml(&joint("[0, 0, 300]", "")).unwrap_err().to_string();
    assert!(e.starts_with("<text>:7: links[0].origin: `origin` takes a table of a pose"), "{e}");
    let e = Chain::from_toml(&joint("{ translation = [0, 0, 1] }", "convention = 'dh'\n")).unwrap_err().to_string();
    assert!(e.contains("links[0].origin: `origin` belongs to an axis joint"), "{e}");
    let e = Chain::from_toml(&joint("{ rotation = [2, 0, 0, 0] }", "")).unwrap_err().to_string();
    assert!(e.contains("links[0].origin.rotation: must be a unit quaternion"), "{e}");
}
