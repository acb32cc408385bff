//! The `ccrobot` binary: JSON shapes, exit statuses, one-line errors.

use std::process::Command;

use crate::ccrobot;

fn json(text: &str) -> serde_json::Value {
    serde_json::from_str(text).unwrap_or_else(|e| panic!("not JSON ({e}): {text}"))
}

#[test]
fn fk_prints_the_documented_json() {
    let (code, out, _) = ccrobot(&["fk", "--q=0.50077283,0.84570048,1.037373,0.63563323", "--json"]);
    assert_eq!(code, 0);
    let v = json(&out);
    let p: Vec<f64> = v["position"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert!((p[0] - 369.8146).abs() < 1e-3 && (p[2] - 702.9017).abs() < 1e-3);
    assert_eq!(v["rotation"].as_array().unwrap().len(), 4);
    assert_eq!(v["dual_quaternion"].as_array().unwrap().len(), 8);
    assert_eq!(v["matrix"].as_array().unwrap().len(), 4);
    // every model and coordinate system
    for extra in [["--model", "dh"], ["--model", "dh-taylor"], ["--coords", "uv"]] {
        let (code, out, _) = ccrobot(&["fk", "--q=0.5,-0.8,1.0,0.6", "--json", extra[0], extra[1]]);
        assert_eq!(code, 0);
        assert!(json(&out)["position"].is_array());
    }
}

#[test]
fn jacobian_has_six_rows() {
    let (code, out, _) = ccrobot(&["jacobian", "--q=0.5,0.8,1.0,0.6", "--json"]);
    assert_eq!(code, 0);
    let rows = json(&out)["jacobian"].as_array().unwrap().clone();
    assert_eq!(rows.len(), 6);
    assert!(rows.iter().all(|r| r.as_array().unwrap().len() == 4));
}

#[test]
fn tendons_both_ways() {
    let (code, out, _) = ccrobot(&["tendons", "--q=0.5,0,0,0", "--json"]);
    assert_eq!(code, 0);
    let v = json(&out);
    assert!((v["shortening"][0][0].as_f64().unwrap() - 5.0).abs() < 1e-12);
    assert_eq!(v["tendon_radius"][0].as_f64().unwrap(), 10.0);
    let (code, out, _) = ccrobot(&["tendons", "--shortening=5,0,-5,0;0,0,0,0", "--json"]);
    assert_eq!(code, 0);
    let v = json(&out);
    assert!((v["q"][0].as_f64().unwrap() - 0.5).abs() < 1e-12);
    assert!(v["residual"].as_f64().unwrap() < 1e-12);
    // a robot with joints: every coordinate, labelled, and the ones the tendons do not set
    let (code, out, _) = ccrobot(&["tendons", "--robot", "catheter", "--shortening=1,0,-1,0;0.5,0,-0.5,0", "--json"]);
    assert_eq!(code, 0);
    let v = json(&out);
    assert_eq!(v["q"].as_array().unwrap().len(), 6);
    assert_eq!(v["undetermined"], serde_json::json!(["insertion", "roll"]));
    assert!((v["q"][2].as_f64().unwrap() - 0.1).abs() < 1e-12);
    let (_, table, _) = ccrobot(&["tendons", "--robot", "catheter", "--shortening=1,0,-1,0;0.5,0,-0.5,0"]);
    assert!(table.contains("phi1 = 0.100000000") && table.contains("insertion = 0.000000000  (not set by the tendons"));
}

#[test]
fn tendons_json_has_the_sparse_tendon_jacobian_row_per_tendon() {
    let (code, out, _) = ccrobot(&["tendons", "--q=0.5,0.3,0.2,-1", "--json"]);
    assert_eq!(code, 0);
    let v = json(&out);
    let rows = v["jacobian"].as_array().unwrap();
    assert_eq!(rows.len(), 8, "one row per tendon, section by section");
    assert_eq!(rows[5]["tendon"], "l2.2");
    // a per-section tendon depends only on its own section's coordinates
    assert_eq!(rows[0]["columns"], serde_json::json!([0, 1]));
    assert_eq!(rows[4]["columns"], serde_json::json!([2, 3]));
    // d l_1 / d phi_1 = R cos(delta_1 - 0)
    assert!((rows[0]["values"][0].as_f64().unwrap() - 10.0 * 0.3_f64.cos()).abs() < 1e-12);
    let (code, table, _) = ccrobot(&["tendons", "--q=0.5,0.3,0.2,-1"]);
    assert_eq!(code, 0);
    assert!(table.contains("  l2.1  phi2="), "{table}");
}

/// A robot file of `n` sections of 4 tendons each, routed per section.
fn long_robot(n: usize) -> std::path::PathBuf {
    let mut text = format!("name = \"long {n}\"\n");
    for k in 0..n {
        text.push_str(&format!(
            "[[links]]\nkind = \"section\"\nname = \"s{k}\"\nlength = 10\ntendons = 4\nradius = 2\n"
        ));
    }
    let path = std::env::temp_dir().join(format!("ccrobot-long-{n}-{}.toml", std::process::id()));
    std::fs::write(&path, text).unwrap();
    path
}

/// Every command's output grows linearly with the sections (4x from 1000 to 4000): its size,
/// and with it the work, which is one walk along the chain. Sizes, not times, so the test
/// cannot be fooled by a loaded machine.
#[test]
fn every_command_scales_linearly_with_the_sections() {
    let size = |n: usize, args: &[&str]| {
        let robot = long_robot(n);
        let q: Vec<String> = (0..2 * n).map(|i| format!("{:.3}", 0.001 + 0.002 * (i % 7) as f64)).collect();
        let q = format!("--q={}", q.join(","));
        let last = (n - 1).to_string();
        let mut all: Vec<&str> = args.iter().map(|a| if *a == "LAST" { last.as_str() } else { a }).collect();
        all.extend(["--robot", robot.to_str().unwrap(), &q, "--json"]);
        let (code, out, err) = ccrobot(&all);
        let _ = std::fs::remove_file(&robot);
        assert_eq!(code, 0, "{args:?} at {n} sections: {err}");
        out.len() as f64
    };
    for args in [
        &["fk"][..],
        &["jacobian"],
        &["tendons"],
        &["frames"],
        &["frames", "--jacobian", "--section", "LAST", "--s=0.5"],
        &["frames", "--jacobian", "--section", "0"],
    ] {
        let ratio = size(4000, args) / size(1000, args);
        assert!(ratio < 4.6, "{args:?}: the output grew {ratio:.2}x from 1000 to 4000 sections");
    }
    // every point's dense Jacobian on a long chain is quadratic output: refused with one line
    let robot = long_robot(4000);
    let q = format!("--q={}", vec!["0.1"; 8000].join(","));
    let (code, out, err) = ccrobot(&["frames", "--jacobian", "--robot", robot.to_str().unwrap(), &q]);
    let _ = std::fs::remove_file(&robot);
    assert_eq!(code, 2);
    assert!(out.is_empty() && err.contains("--jacobian would print 192000000 numbers"), "{err}");
}

#[test]
fn frames_prints_points_per_section_with_jacobians() {
    let (code, out, err) = ccrobot(&["frames", "--q=0.5,0,0.3,1", "--points", "3", "--json", "--jacobian"]);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    let frames = v["frames"].as_array().unwrap();
    assert_eq!(frames.len(), 6);
    let s: Vec<f64> = frames.iter().map(|f| f["s"].as_f64().unwrap()).collect();
    assert_eq!(s, [0.0, 0.5, 1.0, 0.0, 0.5, 1.0]);
    assert_eq!(frames[4]["section"], 1);
    assert_eq!(frames[0]["position"], serde_json::json!([0.0, 0.0, 0.0]));
    assert_eq!(frames[2]["position"], frames[3]["position"], "a section starts where the last ends");
    assert_eq!(frames[5]["position"], v["tool"]["position"]);
    let j = frames[1]["jacobian"].as_array().unwrap();
    assert_eq!(j.len(), 3);
    assert!(j.iter().all(|r| r.as_array().unwrap().len() == 4));
    assert_eq!(j[0][2].as_f64().unwrap(), 0.0, "a point of section 1 does not move with section 2");
    assert!(!out.contains("null"));
    // one point: section 1 at s = 0.5
    let (code, out, _) = ccrobot(&["frames", "--q=0,0,0,0", "--section", "1", "--s=0.5", "--json", "--jacobian"]);
    assert_eq!(code, 0);
    let one = json(&out);
    assert_eq!(one["frames"].as_array().unwrap().len(), 1);
    assert_eq!(one["frames"][0]["position"], serde_json::json!([0.0, 0.0, 720.0]));
    assert_eq!(one["frames"][0]["jacobian"][0][0].as_f64().unwrap(), 480.0);
    // at straight the Jacobians are finite
    let (code, out, _) = ccrobot(&["frames", "--q=0,0,0,0", "--points", "1", "--json", "--jacobian"]);
    assert_eq!(code, 0);
    assert!(!out.contains("null") && json(&out)["frames"].as_array().unwrap().len() == 2);
}

#[test]
fn workspace_draws_the_density_and_writes_every_position() {
    let dir = std::env::temp_dir().join(format!("ccrobot-ws-{}", std::process::id()));
    let (png, csv) = (dir.join("ws.png"), dir.join("ws.csv"));
    let args =
        ["workspace", "--samples", "70000", "--json", "--out", png.to_str().unwrap(), "--csv", csv.to_str().unwrap()];
    let (code, out, err) = ccrobot(&args);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    assert_eq!(v["samples"], 70000);
    assert!(v["samples_per_s"].as_f64().unwrap() > 0.0);
    assert!(png.exists());
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().count(), 70001, "a header and one line per sample");
    // every sample is reachable: within the paper robot's reach of 960 mm, above the base
    for line in text.lines().skip(1).step_by(997) {
        let p: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        assert!(dq_core_norm(&p) <= 960.0 + 1e-9 && p[2] > -960.0, "{line}");
    }
    let z = v["z"].as_array().unwrap();
    assert!(z[1].as_f64().unwrap() <= 960.0 + 1e-9);
    // seeded: the same samples again, whatever the threads did
    let (_, again, _) = ccrobot(&args);
    assert_eq!(json(&again)["x"], v["x"]);
    assert_eq!(std::fs::read_to_string(&csv).unwrap(), text);
    let _ = std::fs::remove_dir_all(dir);
}

fn dq_core_norm(p: &[f64]) -> f64 {
    p.iter().map(|v| v * v).sum::<f64>().sqrt()
}

#[test]
fn ik_converges_and_reports_status() {
    let (code, out, _) = ccrobot(&["ik", "--target=369.8146,345.8315,702.9017", "--json"]);
    assert_eq!(code, 0);
    let v = json(&out);
    assert_eq!(v["converged"], true);
    assert_eq!(v["within_limits"], true);
    assert!(v.get("violation").is_none());
    assert_eq!(v["solver"], "qp");
    assert!(v["error"].as_f64().unwrap() < 1e-9);
    for key in ["q", "position", "iterations", "model", "time_s"] {
        assert!(!v[key].is_null(), "{key}");
    }
    assert_eq!(v["stop"], "converged");
    let (code, out, _) = ccrobot(&["ik", "--target=0,0,2000", "--solver", "dls", "--json"]);
    assert_eq!(code, 3, "unreachable: exit 3 with the JSON still printed");
    assert_eq!(json(&out)["converged"], false);
    assert_eq!(json(&out)["stop"], "stalled");
}

#[test]
fn ik_takes_a_full_pose_or_a_pointing_direction() {
    // the pose of q = (0.5, 0.3, 0.8, 1.2)
    let (_, out, _) = ccrobot(&["fk", "--q=0.5,0.3,0.8,1.2", "--json"]);
    let fk = json(&out);
    let p: Vec<f64> = fk["position"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    let r: Vec<f64> = fk["rotation"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    let pose = format!("--target-pose={},{},{},{},{},{},{}", p[0], p[1], p[2], r[0], r[1], r[2], r[3]);
    let (code, out, err) = ccrobot(&["ik", &pose, "--json"]);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    assert_eq!(v["stop"], "converged");
    assert!(v["orientation_error"].as_f64().unwrap() < 1e-9);
    // the tool's z axis of that pose: the third column of its rotation matrix
    let (w, x, y, z) = (r[0], r[1], r[2], r[3]);
    let axis = [2.0 * (x * z + w * y), 2.0 * (y * z - w * x), 1.0 - 2.0 * (x * x + y * y)];
    let target = format!("--target={},{},{}", p[0], p[1], p[2]);
    let direction = format!("--direction={},{},{}", axis[0] * 3.0, axis[1] * 3.0, axis[2] * 3.0);
    let (code, out, err) = ccrobot(&["ik", &target, &direction, "--json"]);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    assert!(v["error"].as_f64().unwrap() < 1e-9 && v["orientation_error"].as_f64().unwrap() < 1e-9);
    for bad in [
        vec!["ik", "--target-pose=1,2,3,1,0,0"],
        vec!["ik", "--target-pose=1,2,3,2,0,0,0"],
        vec!["ik", "--target=1,2,3", "--direction=0,0,0"],
        vec!["ik", "--target=1,2,3", "--direction=0,0,1", "--orientation=1,0,0,0"],
        vec!["ik", "--target=1,2,3", "--target-pose=1,2,3,1,0,0,0"],
        vec!["ik", "--direction=0,0,1"],
        vec!["ik", "--target=1,2,3", "--orientation-weight=-1"],
    ] {
        let (code, _, err) = ccrobot(&bad);
        assert_eq!(code, 2, "{bad:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{bad:?}: {err}");
    }
}

#[test]
fn bad_input_exits_2_with_one_line() {
    let cases: &[&[&str]] = &[
        &["fk", "--q=1,2"],
        &["fk", "--q=a,b,c,d"],
        &["fk", "--q=nan,0,0,0"],
        &["fk", "--q=0,0,0,0", "--model", "matrix"],
        &["fk", "--q=0,0,0,0", "--coords", "xyz"],
        &["fk", "--q=0,0,0,0", "--coords", "uv", "--model", "dh"],
        &["fk", "--q=0,0,0,0", "--robot", "/no/such.toml"],
        &["ik", "--target=1,2"],
        &["ik", "--target=1,2,3", "--solver", "newton"],
        &["ik", "--target=1,2,3", "--q0=9,0,0,0"],
        &["ik", "--target=1,2,3", "--tol=-1"],
        &["tendons"],
        &["tendons", "--shortening=1,2,3"],
        &["plan", "--target=1,2,3", "--steps", "1"],
        &["frobnicate"],
        &["codegen", "--lang", "cobol", "--what", "fk"],
        &[],
        &["plan", "--target=1,2,3", "--steps", "100000000"],
        &["plan", "--target=1,2,3", "--steps", "18446744073709551615"],
        &["codegen", "--lang", "rust", "--what", "everything"],
        &["codegen", "--lang", "c", "--what", "fk", "--robot", "/no/such.toml"],
        &["fk"],
        &["workspace", "--samples", "0"],
        &["workspace", "--samples", "2000000000"],
        &["workspace", "--samples", "10", "--robot", "/no/such.toml"],
        &["frames", "--q=0,0,0,0", "--points", "0"],
        &["frames", "--q=0,0,0"],
        &["frames", "--q=0,0,0,0", "--model", "dh"],
        &["frames", "--q=0,0,0,0", "--points", "-3"],
        &["frames", "--q=0,0,0,0", "--section", "2"],
        &["frames", "--q=0,0,0,0", "--s=1.5"],
        &["frames", "--q=0,0,0,0", "--s=-0.1"],
        &["frames", "--q=0,0,0,0", "--s=nan"],
        // inputs that used to fail late, silently or with an internal message
        &["tendons", "--shortening=-1e308,0,0,0;0,0,0,0"],
        &["plan", "--target=369.8146,345.8315,702.9017", "--duration", "1e-320"],
        &["plan", "--target=369.8146,345.8315,702.9017", "--tolerance", "0"],
        &["workspace", "--samples", "10", "--out", "/tmp/ccrobot-workspace-without-extension"],
        &["fk", "--q=0,0,0,0", "--robot", "/dev/zero"],
    ];
    for args in cases {
        let (code, out, err) = ccrobot(args);
        assert_eq!(code, 2, "{args:?}: stdout {out} stderr {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.starts_with("ccrobot: "), "{args:?}: {err}");
    }
}

#[test]
fn codegen_prints_the_documented_functions() {
    let (code, out, err) = ccrobot(&["codegen", "--lang", "rust", "--what", "jacobian"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("pub fn paper_jacobian(q: &[f64; 4]) -> [f64; 24]"));
    let (code, out, _) = ccrobot(&["codegen", "--lang", "c", "--what", "fk", "--coords", "uv"]);
    assert_eq!(code, 0);
    assert!(out.contains("void paper_fk(const double q[4], double out[8])") && out.contains("cc_cos_sqrt"));
    let (code, out, _) = ccrobot(&["codegen", "--lang", "latex", "--what", "fk"]);
    assert_eq!(code, 0);
    assert!(out.contains(r"\begin{aligned}"));
}

#[test]
fn plan_writes_csv_and_png() {
    let dir = std::env::temp_dir().join(format!("ccrobot-plan-{}", std::process::id()));
    let (code, out, err) = ccrobot(&[
        "plan",
        "--target=369.8146,345.8315,702.9017",
        "--steps",
        "20",
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    assert_eq!(v["points"], 20);
    assert!(v["max_error_mm"].as_f64().unwrap() < 1e-6);
    assert!(dir.join("trajectory.csv").exists() && dir.join("trajectory.png").exists());
    // rows per point: coordinates, their rates, the tendons in the order of `ccrobot tendons`
    for (key, width) in
        [("q", 4), ("qd", 4), ("qdd", 4), ("tendons", 8), ("tendons_d", 8), ("tendons_dd", 8), ("position", 3)]
    {
        let rows = v[key].as_array().unwrap_or_else(|| panic!("{key}"));
        assert_eq!(rows.len(), 20, "{key}");
        assert!(rows.iter().all(|r| r.as_array().unwrap().len() == width), "{key}");
    }
    assert_eq!(v["t"].as_array().unwrap().len(), 20);
    assert_eq!(v["t"][19].as_f64().unwrap(), 1.0);
    let q_last: Vec<String> = v["q"][19].as_array().unwrap().iter().map(|x| x.as_f64().unwrap().to_string()).collect();
    let (_, tendons, _) = ccrobot(&["tendons", &format!("--q={}", q_last.join(",")), "--json"]);
    let flat: Vec<f64> = json(&tendons)["shortening"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|s| s.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()))
        .collect();
    let last: Vec<f64> = v["tendons"][19].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    assert!(flat.iter().zip(&last).all(|(a, b)| (a - b).abs() < 1e-9), "{flat:?} vs {last:?}");
    assert!(!out.contains("null"));
    let csv = std::fs::read_to_string(dir.join("trajectory.csv")).unwrap();
    assert!(csv.starts_with("step,t,phi1,delta1,phi2,delta2,phi1_d,"), "{}", csv.lines().next().unwrap());
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn fk_of_the_snake_file_equals_the_snake_macro() {
    use cc_robot::Kinematics;
    use cc_robot::examples::Snake;
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/../../cc-robot/robots/snake.toml");
    let q = [0.7, -0.4, 0.3, -0.2, 131.0];
    // the file's own coordinates hold (the distal section is in uv): no --coords
    let (code, out, err) = ccrobot(&["fk", "--robot", file, "--q=0.7,-0.4,0.3,-0.2,131", "--json"]);
    assert_eq!(code, 0, "{err}");
    let printed: Vec<f64> =
        json(&out)["dual_quaternion"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    let expected = Snake.pose(&q).unwrap().to_array();
    assert!(printed.iter().zip(expected).all(|(a, b)| (a - b).abs() <= 1e-12 * (1.0 + b.abs())), "{printed:?}");
    // --coords, when given, applies to every section
    let (code, _, _) = ccrobot(&["fk", "--robot", file, "--q=0.7,-0.4,0.3,-0.2,131", "--coords", "phi-delta"]);
    assert_eq!(code, 0);
}

#[test]
fn statics_prints_the_documented_json() {
    let floats =
        |v: &serde_json::Value| -> Vec<f64> { v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect() };
    for model in ["cc", "cosserat"] {
        let (code, out, err) = ccrobot(&["statics", "--tensions=2,0,0,0,0,0", "--model", model, "--json"]);
        assert_eq!(code, 0, "{err}");
        let v = json(&out);
        assert_eq!(v["converged"], true);
        let tip = floats(&v["tip_position"]);
        let peer = [0.000, 115.335, 379.659];
        assert!((0..3).all(|i| (tip[i] - peer[i]).abs() < 0.05), "{model}: {tip:?}");
        assert_eq!(floats(&v["tip_rotation"]).len(), 4);
        let disks = v["disks"].as_array().unwrap();
        assert_eq!(disks.len(), 21);
        assert_eq!(floats(&disks[0]), [0.0, 0.0, 0.0]);
        assert!(v["iterations"].is_u64() && v["time_s"].as_f64().unwrap() >= 0.0);
    }
    // a file, a tip load, and the table
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/../../cc-robot/robots/peer.toml");
    let (code, out, _) = ccrobot(&["statics", "--robot", file, "--tensions=1,0,0,0,0,0", "--tip-force=0.01,0,0"]);
    assert_eq!(code, 0);
    assert!(out.contains("tip position") && out.contains("base force"));
    // tensions by label, the others 0 N: the same shape as the flat vector
    let (_, flat, _) = ccrobot(&["statics", "--tensions=2,0,0,0,1.5,0", "--model", "cc", "--json"]);
    let (code, named, err) = ccrobot(&["statics", "--tensions=l2.2=1.5, l1.1=2", "--model", "cc", "--json"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(json(&flat)["tip_position"], json(&named)["tip_position"]);
}

#[test]
fn statics_bad_input_exits_2_and_failure_exits_3() {
    for args in [
        vec!["statics", "--tensions=1,2"],
        vec!["statics", "--tensions=-1,0,0,0,0,0"],
        vec!["statics", "--tensions=nan,0,0,0,0,0"],
        vec!["statics", "--tensions=1,0,0,0,0,0", "--model", "rod"],
        vec!["statics", "--tensions=1,0,0,0,0,0", "--tip-force=1,2"],
        vec!["statics", "--tensions=1,0,0,0,0,0", "--robot", "/no/such.toml"],
        vec!["statics", "--tensions=l3.1=1"],
        vec!["statics", "--tensions=l1.1=1,l1.1=2"],
        vec!["statics", "--tensions=l1.1=1,2"],
        vec!["statics", "--tensions=l1.1=-1"],
        vec!["statics", "--tensions=l1.1=x"],
    ] {
        let (code, out, err) = ccrobot(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty() && err.lines().count() == 1, "{args:?}: {err}");
    }
    // far beyond what the backbone survives: no shape, exit 3, no null in the JSON
    let (code, out, err) = ccrobot(&["statics", "--tensions=1000,0,0,0,0,0", "--tip-force=10,0,0", "--json"]);
    assert_eq!(code, 3, "{err}");
    assert!(err.contains("did not converge") && err.lines().count() == 1, "{err}");
    let v = json(&out);
    assert_eq!(v["converged"], false);
    assert!(!out.contains("null"), "{out}");
    assert!(v["load_fraction_solved"].as_f64().unwrap() < 1.0);
    // the paper's robot describes kinematics only
    let paper = std::env::temp_dir().join(format!("paper-{}.toml", std::process::id()));
    std::fs::write(&paper, cc_robot::presets::paper_robot().to_toml()).unwrap();
    let (code, _, err) = ccrobot(&["statics", "--robot", paper.to_str().unwrap(), "--tensions=1,0,0,0,0,0,0,0"]);
    assert_eq!(code, 2);
    assert!(err.contains("no mechanics") && err.contains("per_section"), "{err}");
    let _ = std::fs::remove_file(paper);
}

#[test]
fn a_plan_that_cannot_follow_its_path_exits_3_and_names_the_point() {
    use cc_robot::Kinematics;
    let p = cc_robot::presets::paper_robot().position(&[1.5, 0.3, 1.5, -0.4]).unwrap();
    let target = format!("--target={},{},{}", p[0], p[1], p[2]);
    let dir = std::env::temp_dir().join(format!("ccrobot-plan-fail-{}", std::process::id()));
    let (code, out, err) = ccrobot(&["plan", &target, "--out", dir.to_str().unwrap(), "--json"]);
    assert_eq!(code, 3, "{err}");
    assert!(err.lines().count() == 1 && err.contains("stops at point"), "{err}");
    let v = json(&out);
    assert_eq!(v["converged"], false);
    assert!(v["failure"]["point"].as_u64().unwrap() > 0);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn bad_inputs_name_the_input_and_what_is_allowed() {
    let (_, _, err) = ccrobot(&["plan", "--target=369.8146,345.8315,702.9017", "--duration", "1e-320"]);
    assert!(err.contains("duration") && err.contains("1e-6"), "{err}");
    let (_, _, err) = ccrobot(&["tendons", "--shortening=-1e308,0,0,0;0,0,0,0"]);
    assert!(err.contains("lengthened by 1e308 mm") && err.contains("more than any bend within the limits"), "{err}");
    let (_, _, err) = ccrobot(&["workspace", "--samples", "10", "--out", "/tmp/ccrobot-workspace-without-extension"]);
    assert!(err.contains(".png"), "{err}");
    let (_, _, err) = ccrobot(&["fk", "--q=0,0,0,0", "--robot", "/dev/zero"]);
    assert!(err.contains("larger than"), "{err}");
}

#[test]
fn a_reader_that_closes_early_ends_the_program_quietly() {
    use std::io::Read as _;
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_ccrobot"))
        .args(["frames", "--q=0.5,0,0.3,1", "--points", "2000", "--json"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 100];
    child.stdout.as_mut().unwrap().read_exact(&mut first).unwrap();
    drop(child.stdout.take()); // the reader goes, as `| head -c 100` does
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(141), "stderr: {err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn built_in_robots_with_joints_are_named_and_every_command_takes_them() {
    let (code, out, err) = ccrobot(&["fk", "--robot", "catheter", "--q=100,0,0,0,0,0", "--json"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(json(&out)["position"], serde_json::json!([0.0, 0.0, 1060.0]));
    let (code, out, err) = ccrobot(&["ik", "--robot", "catheter", "--target=100,50,1100", "--json"]);
    assert_eq!(code, 0, "{err}");
    let q = json(&out)["q"].as_array().unwrap().clone();
    assert!(q[0].as_f64().unwrap() <= 250.0);
    let (code, out, _) = ccrobot(&["jacobian", "--robot", "lwr4", "--q=0.3,-0.7,1.1,-1.9,0.4,2.2,-0.5", "--json"]);
    assert_eq!(code, 0);
    assert!(json(&out)["jacobian"].as_array().unwrap().iter().all(|r| r.as_array().unwrap().len() == 7));
    let (code, _, _) = ccrobot(&["frames", "--robot", "lwr4_tdcr", "--q=0,0,0,0,0,0,0,0,0,0,0", "--jacobian"]);
    assert_eq!(code, 0);
    let (code, out, _) = ccrobot(&["codegen", "--robot", "panda", "--lang", "latex", "--what", "fk"]);
    assert_eq!(code, 0);
    assert!(out.contains(r"\theta_{7}"), "{out}");
    // statics refuses a robot with joints, naming them; an unknown name is a missing file
    let (code, _, err) = ccrobot(&["statics", "--robot", "catheter", "--tensions=1"]);
    assert_eq!(code, 2);
    assert!(err.contains("the joint `insertion`") && err.lines().count() == 1, "{err}");
    let (code, _, err) = ccrobot(&["fk", "--robot", "ur5", "--q=0"]);
    assert_eq!(code, 2);
    assert!(err.lines().count() == 1, "{err}");
}

const BALL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../cc-robot/scenes/ball.toml");
const PORT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../cc-robot/scenes/port.toml");

#[test]
fn clearance_prints_the_nearest_pair_and_exits_3_inside_the_margin() {
    let (code, out, _) = ccrobot(&["clearance", "--q=0,0,0,0", "--scene", BALL, "--json"]);
    assert_eq!(code, 0);
    let v = json(&out);
    assert!(v["min_clearance"].as_f64().unwrap() > 190.0);
    assert_eq!(v["obstacle"], 0);
    assert_eq!(v["section"], 1);
    assert!((0.0..=1.0).contains(&v["s"].as_f64().unwrap()));
    assert!(v["sampling_error_bound_mm"].as_f64().unwrap() <= 0.1);
    // the configuration half way along the straight plan runs through the ball
    let (code, out, _) = ccrobot(&["clearance", "--q=0.18,0.75,0.65,0.75", "--scene", BALL, "--json"]);
    let v = json(&out);
    assert_eq!(code, if v["keeps_margin"].as_bool().unwrap() { 0 } else { 3 });
    // bad scene files and configurations: exit 2, one line, the file's line
    let dir = std::env::temp_dir().join(format!("ccrobot-scene-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "margin = 1\n[[obstacles]]\nkind = 'sphere'\ncenter = [0, 0, 0]\nradius = -2\n").unwrap();
    let (code, _, err) = ccrobot(&["clearance", "--q=0,0,0,0", "--scene", bad.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert_eq!(
        err.trim(),
        format!("ccrobot: {}:5: obstacles[0].radius: must be a non-negative number of mm, got -2", bad.display())
    );
    let (code, _, err) = ccrobot(&["clearance", "--q=0,0", "--scene", BALL]);
    assert_eq!((code, err.lines().count()), (2, 1));
    let (code, _, err) = ccrobot(&["ik", "--target=369.8146,345.8315,702.9017", "--solver", "dls", "--scene", BALL]);
    assert_eq!(code, 2);
    assert!(err.contains("does not keep clearance"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn ik_plan_and_control_keep_the_scene() {
    let (code, out, _) = ccrobot(&["ik", "--target=369.8146,345.8315,702.9017", "--scene", BALL, "--json"]);
    assert_eq!(code, 0);
    let v = json(&out);
    assert!(v["nearest"]["min_clearance"].as_f64().unwrap() >= 2.0);
    let dir = std::env::temp_dir().join(format!("ccrobot-plan-scene-{}", std::process::id()));
    let (code, out, _) = ccrobot(&[
        "plan",
        "--target=369.8146,345.8315,702.9017",
        "--scene",
        BALL,
        "--out",
        dir.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(code, 0);
    let v = json(&out);
    assert_eq!(v["converged"], true);
    assert!(v["nearest"]["min_clearance"].as_f64().unwrap() >= 2.0);
    std::fs::remove_dir_all(&dir).unwrap();
    let (code, out, _) =
        ccrobot(&["control", "--target=369.8146,345.8315,702.9017", "--scene", BALL, "--steps", "400", "--json"]);
    assert_eq!(code, 0);
    let v = json(&out);
    assert_eq!(v["stop"], "converged");
    let steps = v["steps"].as_array().unwrap();
    assert!(steps.len() > 10);
    assert!(steps.iter().all(|s| s["min_clearance"].as_f64().unwrap() >= 2.0 && s["q"].as_array().unwrap().len() == 4));
    // the catheter through its port
    let (code, out, _) = ccrobot(&["ik", "--robot", "catheter", "--target=250,100,900", "--scene", PORT, "--json"]);
    assert_eq!(code, 0, "{out}");
    assert!(json(&out)["nearest"]["min_clearance"].as_f64().unwrap() >= 2.0);
    // a run that runs out of periods exits 3 and says so
    let (code, out, _) =
        ccrobot(&["control", "--target=369.8146,345.8315,702.9017", "--scene", BALL, "--steps", "3", "--json"]);
    assert_eq!(code, 3);
    assert_eq!(json(&out)["stop"], "max_iterations");
}

/// The book's table of commands (`book/src/tutorials.md`) lists every command of `ccrobot
/// --help`, and every option it shows is one of that command's.
#[test]
fn the_book_lists_every_command_with_real_options() {
    let page = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../book/src/tutorials.md")).unwrap();
    let rows: Vec<&str> = page.lines().filter(|l| l.starts_with("| `ccrobot ")).collect();
    let (_, help, _) = ccrobot(&["--help"]);
    let commands: Vec<&str> = help
        .lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  "))
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help")
        .collect();
    assert!(commands.len() >= 13, "{help}");
    for command in &commands {
        let row = rows.iter().find(|r| r.starts_with(&format!("| `ccrobot {command} ")));
        let row = row.unwrap_or_else(|| panic!("the book's table has no row for `ccrobot {command}`"));
        let (_, options, _) = ccrobot(&[command, "--help"]);
        for word in row.split(|c: char| c.is_whitespace() || "`[]|=(),".contains(c)) {
            if let Some(option) = word.strip_prefix("--").filter(|o| !o.is_empty()) {
                assert!(
                    options.contains(&format!("--{option} ")) || options.contains(&format!("--{option}=")),
                    "`ccrobot {command}` has no option --{option} (the book's row: {row})"
                );
            }
        }
    }
    assert_eq!(rows.len(), commands.len(), "the book's table has rows for commands that do not exist");
}

#[test]
fn view_writes_one_offline_page_for_every_robot() {
    let dir = std::env::temp_dir().join(format!("ccrobot-view-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let snake = concat!(env!("CARGO_MANIFEST_DIR"), "/../../cc-robot/robots/snake.toml");
    for robot in ["paper", "paper_through", "peer", "lwr4", "panda", "catheter", "lwr4_tdcr", snake] {
        let out = dir.join("robot.html");
        let (code, stdout, err) = ccrobot(&["view", "--robot", robot, "--out", out.to_str().unwrap()]);
        assert_eq!(code, 0, "{robot}: {err}");
        assert!(stdout.starts_with("wrote ") && stdout.contains("kB"), "{stdout}");
        let page = std::fs::read_to_string(&out).unwrap();
        // self-contained: no address to fetch, every script inline
        for outside in ["http://", "https://", "src=", "href=", "import "] {
            assert!(!page.contains(outside), "{robot}: the page refers to something outside ({outside})");
        }
        for function in ["robot_fk", "robot_ik_jacobian", "robot_tendons", "robot_backbone", "robot_disks"] {
            assert!(page.contains(&format!("function {function}(q)")), "{robot}: no {function}");
        }
    }
    // a scene and a plan
    let (code, plan, err) = ccrobot(&["plan", "--target=300,100,800", "--json", "--out", dir.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let plan_file = dir.join("plan.json");
    std::fs::write(&plan_file, plan).unwrap();
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/../../cc-robot/scenes/port.toml");
    let out = dir.join("plan.html");
    let (code, _, err) =
        ccrobot(&["view", "--plan", plan_file.to_str().unwrap(), "--scene", scene, "--out", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let page = std::fs::read_to_string(&out).unwrap();
    assert!(page.contains(r#""kind":"port""#) && page.contains(r#""plan":{"q":"#), "the scene or the plan is missing");

    // bad input: exit 2, one line that says what is wrong
    let missing = dir.join("missing.json");
    std::fs::write(dir.join("bad.json"), "{\"labels\": [\"phi1\"]}").unwrap();
    let bad = dir.join("bad.json");
    let cases: [(&[&str], &str); 5] = [
        (&["view", "--plan", missing.to_str().unwrap()], "cannot read the plan"),
        (&["view", "--plan", bad.to_str().unwrap()], "tendon_labels"),
        (&["view", "--robot", "lwr4", "--plan", plan_file.to_str().unwrap()], "are not the robot's"),
        (&["view", "--coords", "xyz"], "--coords must be phi-delta or uv"),
        (&["view", "--scene", missing.to_str().unwrap()], "missing.json"),
    ];
    for (args, message) in cases {
        let (code, _, err) = ccrobot(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(message) && err.trim_end().lines().count() == 1, "{args:?}: {err}");
    }
    let _ = std::fs::remove_dir_all(dir);
}

/// `ccrobot calibrate` on the hardware data: JSON with the errors and parameters, the
/// calibrated robot file that other commands take, and one line with exit 2 for bad input.
#[test]
fn calibrate_fits_the_hardware_and_writes_a_robot_file() {
    let data = format!("{}/data/ftdcr-v4", env!("CARGO_MANIFEST_DIR"));
    let robot = format!("{}/../../cc-robot/robots/ftdcr_v4.toml", env!("CARGO_MANIFEST_DIR"));
    let out = std::env::temp_dir().join(format!("ccrobot-calibrated-{}.toml", std::process::id()));
    let (train, val) = (format!("{data}/train.csv"), format!("{data}/val.csv"));
    let columns = ccrobot::calibration_plot::FTDCR_COLUMNS;
    let args = [
        "calibrate",
        "--robot",
        &robot,
        "--data",
        &train,
        "--validate",
        &val,
        "--columns",
        columns,
        "--marker",
        "0,0,8",
        "--model",
        "cc",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ];
    let (status, stdout, stderr) = crate::ccrobot(&args);
    assert_eq!(status, 0, "{stderr}");
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    assert!(v["validate_rmse"].as_f64().unwrap() < 12.5 && v["train_rmse"].as_f64().unwrap() < 14.0);
    assert!(v["parameters"].as_array().unwrap().iter().any(|p| p["name"] == "radius.seg1"));
    // the calibrated file is a robot every command takes
    let (status, _, stderr) = crate::ccrobot(&["fk", "--robot", out.to_str().unwrap(), "--q=0.1,0,0.1,0,0.1,0"]);
    assert_eq!(status, 0, "{stderr}");
    let _ = std::fs::remove_file(out);
    for (bad, says) in [
        ("servo_99_mm=l1.1", "no column `servo_99_mm`"),
        ("servo_4_mm=l7.1", "no tendon `l7.1`"),
        ("servo_4_mm", "has no `=`"),
    ] {
        let (status, _, stderr) = crate::ccrobot(&["calibrate", "--robot", &robot, "--data", &train, "--columns", bad]);
        assert_eq!(status, 2, "{stderr}");
        assert!(stderr.contains(says) && stderr.trim().lines().count() == 1, "{stderr}");
    }
}

/// `ccrobot identify` names the actuator of each pull and the direction the tip went.
#[test]
fn identify_finds_each_pulled_actuator() {
    let pull = format!("{}/data/ftdcr-v4/tendon_pull.csv", env!("CARGO_MANIFEST_DIR"));
    let columns = "servo_4_mm,servo_3_mm,servo_9_mm,servo_5_mm,servo_2_mm,servo_8_mm,servo_6_mm,servo_1_mm,servo_7_mm";
    let (status, stdout, stderr) = crate::ccrobot(&["identify", "--data", &pull, "--columns", columns]);
    assert_eq!(status, 0, "{stderr}");
    // tendon 0 is servo 4, and pulling it moves the tip towards -x (-175.6 deg)
    let line = stdout.lines().find(|l| l.starts_with("rep1_tendon0_id4_pull ")).unwrap();
    assert!(line.contains("servo_4_mm") && line.contains("-175.6 deg"), "{line}");
}

/// An output path that cannot be written is bad input: one line, exit 2.
#[test]
fn an_unwritable_output_exits_2() {
    for args in [
        vec!["plan", "--target=369.8146,345.8315,702.9017", "--out", "/proc/no/such/dir"],
        vec!["reproduce", "--out", "/proc/no/such/dir"],
    ] {
        let (status, _, stderr) = crate::ccrobot(&args);
        assert_eq!(status, 2, "{args:?}: {stderr}");
        assert_eq!(stderr.trim().lines().count(), 1, "{stderr}");
    }
}

/// A scenario file in a fresh directory, its robot the steel rod of the repository.
fn scenario_file(name: &str, body: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("ccrobot-simulate-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let robot = concat!(env!("CARGO_MANIFEST_DIR"), "/../../cc-robot/robots/sorosim_steel.toml");
    let path = dir.join("scenario.toml");
    std::fs::write(&path, format!("robot = {robot:?}\n{body}")).unwrap();
    path
}

#[test]
fn simulate_prints_the_documented_json_and_writes_its_files() {
    let body = "duration = 0.05\ndt = 0.005\nnodes = 11\ngravity = [-9.81, 0, 0]\ndamping = { ratio = 0.004 }\n\
                stations = [300]\n[[loads]]\nat = 600\nforce = [0.02, 0, 0]\nuntil = 0.0\n";
    let path = scenario_file("json", body);
    let out_dir = path.parent().unwrap().join("out");
    let (code, out, err) = ccrobot(&["simulate", path.to_str().unwrap(), "--out", out_dir.to_str().unwrap(), "--json"]);
    assert_eq!(code, 0, "{err}");
    assert!(!out.contains("null") && !out.contains("NaN"), "{out}");
    let v = json(&out);
    assert_eq!(v["converged"], true);
    assert_eq!(v["steps"], 10);
    assert_eq!(v["t"].as_array().unwrap().len(), 11);
    assert_eq!(v["stations"][0]["s"], 300.0);
    assert_eq!(v["stations"][0]["positions"].as_array().unwrap().len(), 11);
    for part in ["kinetic", "strain", "gravity"] {
        assert_eq!(v["energy"][part].as_array().unwrap().len(), 11, "{part}");
    }
    // at rest at first, moving after the release
    assert_eq!(v["energy"]["kinetic"][0], 0.0);
    assert!(v["energy"]["kinetic"][5].as_f64().unwrap() > 0.0);
    assert!(v["real_time_factor"].as_f64().unwrap() > 0.0);
    let csv = std::fs::read_to_string(out_dir.join("simulation.csv")).unwrap();
    assert!(csv.lines().next().unwrap().ends_with(",tip_x_mm,tip_y_mm,tip_z_mm,kinetic_Nmm,strain_Nmm,gravity_Nmm"));
    assert_eq!(csv.lines().count(), 12);
    assert!(out_dir.join("simulation.png").metadata().unwrap().len() > 1000);
}

#[test]
fn simulate_refuses_bad_scenarios_with_one_line_and_exit_2() {
    for (name, body, says) in [
        ("negative", "duration = -1\n", "duration must be a time of at least 0 s"),
        ("label", "[[tendons]]\nlabel = \"l1.1\"\ntension = 1\n", "unknown tendon label `l1.1`"),
        ("ratio", "damping = { ratio = -0.1 }\n", "damping.ratio must be a time of at least 0 s"),
        ("key", "dt = 0.01\nnodez = 3\n", "unknown key `nodez`"),
    ] {
        let path = scenario_file(name, body);
        let (code, out, err) = ccrobot(&["simulate", path.to_str().unwrap(), "--out", "/tmp"]);
        assert_eq!(code, 2, "{name}: {out} {err}");
        assert_eq!(err.trim().lines().count(), 1, "{name}: {err}");
        assert!(err.contains(says), "{name}: {err}");
    }
    let (code, _, err) = ccrobot(&["simulate", "/nonexistent/scenario.toml"]);
    assert_eq!(code, 2, "{err}");
}

#[test]
fn a_step_that_does_not_converge_exits_3_and_says_what_may_help() {
    // the undamped steel rod at 0.5 ms: single shooting amplifies rounding 1e10-fold
    let body = "duration = 0.01\ndt = 0.0005\nnodes = 21\ngravity = [-9.81, 0, 0]\n\
                [[loads]]\nat = 600\nforce = [0.02, 0, 0]\nuntil = 0.0\n";
    let path = scenario_file("stiff", body);
    let out_dir = path.parent().unwrap().join("out");
    let (code, out, err) = ccrobot(&["simulate", path.to_str().unwrap(), "--out", out_dir.to_str().unwrap(), "--json"]);
    assert_eq!(code, 3, "{out} {err}");
    assert!(err.contains("did not converge") && err.contains("a larger dt or damping lowers it"), "{err}");
    let v = json(&out);
    assert_eq!(v["converged"], false);
    assert!(!out.contains("null"), "{out}");
}

#[test]
fn view_plays_back_a_simulation_and_refuses_what_is_not_one() {
    let body = "duration = 0.02\ndt = 0.005\nnodes = 11\ngravity = [-9.81, 0, 0]\n";
    let path = scenario_file("view", body);
    let dir = path.parent().unwrap().to_path_buf();
    let (code, out, err) = ccrobot(&["simulate", path.to_str().unwrap(), "--out", dir.to_str().unwrap(), "--json"]);
    assert_eq!(code, 0, "{err}");
    let sim = dir.join("simulation.json");
    std::fs::write(&sim, &out).unwrap();
    let robot = concat!(env!("CARGO_MANIFEST_DIR"), "/../../cc-robot/robots/sorosim_steel.toml");
    let page = dir.join("page.html");
    let (code, _, err) =
        ccrobot(&["view", "--robot", robot, "--simulation", sim.to_str().unwrap(), "--out", page.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(html.contains(r#""simulation":{"backbone":"#), "the page carries no simulation");
    // a plan is not a simulation; both at once is refused by the options
    let not_one = dir.join("plan.json");
    std::fs::write(&not_one, r#"{"labels": [], "t": [0.0]}"#).unwrap();
    let (code, _, err) = ccrobot(&["view", "--robot", robot, "--simulation", not_one.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(
        err.contains("no `playback` (write it with `ccrobot simulate --json`)") && err.trim().lines().count() == 1,
        "{err}"
    );
    let (code, _, err) = ccrobot(&["view", "--plan", "a.json", "--simulation", "b.json"]);
    assert_eq!(code, 2, "{err}");
}

/// An arm's frames: one after every joint (DQ Robotics' `fkm(q, i)`), the last the tool's
/// (the LWR4 has none); a hybrid's joints then its sections' points, in the order of the
/// links; the joints' position Jacobians against central differences.
#[test]
fn frames_of_arms_and_hybrids_list_every_joint() {
    let q = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7];
    let csv = |q: &[f64]| format!("--q={}", q.iter().map(f64::to_string).collect::<Vec<_>>().join(","));
    let frames = |q: &[f64]| {
        let (code, out, err) = ccrobot(&["frames", "--robot", "lwr4", &csv(q), "--json", "--jacobian"]);
        assert_eq!(code, 0, "{err}");
        json(&out)
    };
    let v = frames(&q);
    let list = v["frames"].as_array().unwrap();
    assert_eq!(list.len(), 7, "{v}");
    assert_eq!((list[0]["joint"].as_u64(), list[0]["label"].as_str()), (Some(0), Some("a1")));
    let position = |v: &serde_json::Value, k: usize, r: usize| v["frames"][k]["position"][r].as_f64().unwrap();
    let near = |a: &serde_json::Value, b: [f64; 3]| (0..3).all(|r| (a[r].as_f64().unwrap() - b[r]).abs() < 1e-9);
    assert!(near(&list[0]["position"], [0.0, 0.0, 310.0]), "{}", list[0]);
    assert_eq!(list[6]["position"], v["tool"]["position"]);
    assert!(!v.to_string().contains("null"));
    let h = 1e-6;
    for c in 0..7 {
        let (mut plus, mut minus) = (q, q);
        plus[c] += h;
        minus[c] -= h;
        let (vp, vm) = (frames(&plus), frames(&minus));
        for k in [2, 4, 6] {
            for r in 0..3 {
                let fd = (position(&vp, k, r) - position(&vm, k, r)) / (2.0 * h);
                let ad = v["frames"][k]["jacobian"][r][c].as_f64().unwrap();
                assert!((fd - ad).abs() < 1e-5 * (1.0 + ad.abs()), "joint {k} row {r} column {c}: {ad} against {fd}");
            }
        }
    }
    // the hybrid: seven joints, then the TDCR's two sections at both ends
    let (code, out, err) =
        ccrobot(&["frames", "--robot", "lwr4_tdcr", "--q=0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.3,0.1,0.2,0.4", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    let list = v["frames"].as_array().unwrap();
    assert_eq!(list.len(), 11);
    assert!(list[..7].iter().all(|f| f["joint"].is_u64()) && list[7..].iter().all(|f| f["section"].is_u64()));
    let flange: Vec<f64> = (0..3).map(|r| list[6]["position"][r].as_f64().unwrap()).collect();
    assert!(near(&list[7]["position"], [flange[0], flange[1], flange[2]]), "the TDCR starts at the flange");
    assert_eq!(list[10]["position"], v["tool"]["position"]);
}

const PANDA_URDF: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../cc-robot/robots/urdf/panda.urdf");

#[test]
fn every_command_takes_a_urdf_arm() {
    let urdf = ["--robot", PANDA_URDF, "--tip-link", "panda_link8"];
    let with = |args: &[&str]| {
        let mut all: Vec<&str> = args.to_vec();
        all.extend(urdf);
        ccrobot(&all)
    };
    // the preset's tip minus its 41.3 mm base: the same arm
    let q = "--q=0.3,0.2,-0.1,-1.5,0.2,1.7,0.4";
    let (code, out, err) = with(&["fk", q, "--json"]);
    assert_eq!(code, 0, "{err}");
    let (_, preset, _) = ccrobot(&["fk", q, "--json", "--robot", "panda"]);
    let p = json(&out)["position"].clone();
    let expected = json(&preset)["position"].clone();
    assert!((p[0].as_f64().unwrap() + 41.3 - expected[0].as_f64().unwrap()).abs() < 1e-9, "{p} {expected}");
    let target = "--target=564.469643,147.736658,553.709622";
    let dir = std::env::temp_dir().join("ccrobot-urdf");
    std::fs::create_dir_all(&dir).unwrap();
    let page = dir.join("panda.html");
    let page = page.to_str().unwrap();
    for args in [
        vec!["jacobian", q],
        vec!["frames", q, "--json"],
        vec!["ik", target, "--solver", "qp"],
        vec!["control", target],
        vec!["codegen", "--lang", "rust", "--what", "all"],
        vec!["view", "--out", page],
    ] {
        let (code, out, err) = with(&args);
        assert_eq!(code, 0, "{args:?}: {err}");
        assert!(!out.is_empty(), "{args:?}");
    }
    // bad input: one line, exit 2
    for (args, says) in [
        (vec!["fk", "--robot", PANDA_URDF, q], "a URDF robot needs --tip-link LINK"),
        (vec!["fk", "--robot", PANDA_URDF, "--tip-link", "hand", q], "panda.urdf:6: no link `hand` (tip_link)"),
        (vec!["fk", "--tip-link", "panda_link8", "--q=0,0,0,0"], "--tip-link and --base-link go with a URDF --robot"),
        (vec!["statics", "--robot", PANDA_URDF, "--tensions=1"], "this command reads a URDF through a robot file"),
    ] {
        let (code, _, err) = ccrobot(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(says) && err.lines().count() == 1, "{args:?}: {err}");
    }
}

#[test]
fn a_negative_number_gets_the_options_range_not_a_parser_error() {
    let out = std::env::temp_dir().join("ccrobot-negative");
    let out = out.to_str().unwrap();
    for (args, says) in [
        (
            vec!["plan", "--target=100,50,900", "--duration", "-1", "--out", out],
            "duration: must be 1e-6 to 1e9 s, got -1",
        ),
        (vec!["plan", "--target=100,50,900", "--tolerance", "-1e-3", "--out", out], "tolerance"),
    ] {
        let (code, _, err) = ccrobot(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(says) && !err.contains("unexpected argument"), "{args:?}: {err}");
    }
}

#[test]
fn the_exact_dh_model_says_it_is_undefined_at_the_straight_start() {
    let out = std::env::temp_dir().join("ccrobot-dh-start");
    let out = out.to_str().unwrap();
    for args in [
        vec!["plan", "--model", "dh", "--target=100,50,900", "--out", out],
        vec!["ik", "--model", "dh", "--target=100,50,900"],
        vec!["ik", "--model", "dh", "--target=100,50,900", "--q0=0,0,0.1,0"],
    ] {
        let (code, _, err) = ccrobot(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains("0/0 at phi = 0") && !err.contains("NaN") && !err.contains("too far"), "{args:?}: {err}");
    }
    // bent, it is defined and solves
    let (code, _, err) = ccrobot(&["ik", "--model", "dh", "--target=100,50,900", "--q0=0.1,0,0.1,0"]);
    assert!(code == 0 || code == 3, "{err}"); // converged or not: a solve, not an input error
}

#[test]
fn frames_numbers_sections_from_0_in_the_table_as_in_json_and_section() {
    let (code, table, _) = ccrobot(&["frames", "--q=0.5,0,0.3,1", "--points", "2"]);
    assert_eq!(code, 0);
    let firsts: Vec<&str> = table.lines().skip(1).filter_map(|l| l.split_whitespace().next()).collect();
    assert_eq!(firsts, ["0", "0", "1", "1", "tool"], "{table}");
    let (_, one, _) = ccrobot(&["frames", "--q=0.5,0,0.3,1", "--section", "1", "--s=1"]);
    assert!(one.lines().nth(1).unwrap().trim_start().starts_with("1  1.000"), "{one}");
}
