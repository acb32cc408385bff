//! `ccrobot reproduce` writes the nineteen files with the right structure and numbers.

use crate::ccrobot;

#[test]
fn reproduce_writes_all_files() {
    let dir = std::env::temp_dir().join(format!("ccrobot-reproduce-{}", std::process::id()));
    // --quick: Till's dynamics at his settings only (at 800 nodes it takes a minute
    // unoptimised), SoRoSim's releases over 0.25 s
    let (status, stdout, stderr) = ccrobot(&["reproduce", "--repeats", "3", "--quick", "--out", dir.to_str().unwrap()]);
    assert_eq!(status, 0, "{stderr}");
    for f in [
        "table1.csv",
        "table1.md",
        "figure5.csv",
        "figure5.png",
        "figure6.csv",
        "figure6.png",
        "statics.csv",
        "statics.png",
        "obstacles.csv",
        "obstacles.png",
        "sorosim.csv",
        "sorosim.png",
        "calibration.csv",
        "calibration.png",
        "till.csv",
        "till.png",
        "sorosim_release.csv",
        "sorosim_release.png",
        "robot.html",
    ] {
        assert!(dir.join(f).metadata().map(|m| m.len() > 100).unwrap_or(false), "{f}");
    }
    // Table 1: 3 models x 5 solvers; gradient solvers reach P2 (as the model computes it)
    let table = std::fs::read_to_string(dir.join("table1.csv")).unwrap();
    let mut lines = table.lines();
    assert_eq!(lines.next(), Some("model,solver,x,y,z,error_mm,iterations,time_s"));
    let rows: Vec<Vec<String>> = lines.map(|l| l.split(',').map(String::from).collect()).collect();
    assert!(rows.len() >= 12);
    let p2 = cc_robot::presets::PAPER_P2;
    for r in &rows {
        let xyz: Vec<f64> = r[2..5].iter().map(|v| v.parse().unwrap()).collect();
        let d = (0..3).map(|i| (xyz[i] - p2[i]).powi(2)).sum::<f64>().sqrt();
        let error_mm: f64 = r[5].parse().unwrap();
        match r[1].as_str() {
            "numerical" | "qp" => {
                assert!(d < 1e-9, "{r:?}: {d}");
                if r[0] != "dh-taylor" {
                    assert!(error_mm < 1e-9, "{r:?}");
                } else {
                    assert!(error_mm > 1e-6, "the truncation of DH-Taylor shows in error_mm: {r:?}");
                }
            }
            _ => assert!(d < 1.01e-2, "{r:?}"),
        }
    }
    let md = std::fs::read_to_string(dir.join("table1.md")).unwrap();
    assert!(md.contains("paper") && md.contains("0.45"));
    // Fig. 6: 50 points, zero rates at both ends, tiny tracking error
    let f6 = std::fs::read_to_string(dir.join("figure6.csv")).unwrap();
    let header: Vec<&str> = f6.lines().next().unwrap().split(',').collect();
    assert_eq!(header.len(), 2 + 12 + 7 + 24, "coordinates, rates, positions, error, 8 tendons x 3");
    let error_at = 2 + 12 + 6;
    assert_eq!(header[error_at], "error_mm");
    assert_eq!(header[2], "phi1");
    assert_eq!(header[header.len() - 1], "l2.4_dd");
    let data: Vec<Vec<f64>> = f6.lines().skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    assert_eq!(data.len(), 50);
    // at rest at the start; at the end only the feedback on the sub-micrometre error moves
    assert!(data[0][6..14].iter().all(|v| v.abs() < 1e-12), "rates at the start: {:?}", data[0]);
    assert!(data[49][6..14].iter().all(|v| v.abs() < 1e-5), "rates at the end: {:?}", data[49]);
    assert!(data.iter().all(|r| r[error_at] < 1e-6));
    let f5 = std::fs::read_to_string(dir.join("figure5.csv")).unwrap();
    assert!(f5.starts_with("phi1,delta1,phi2,delta2,err_dq_mm,err_dh_mm,err_dh_taylor_mm"));
    assert!(f5.lines().count() > 5000);
    // obstacles: the plan without the scene enters the ball, the plan with it keeps 2 mm
    let obstacles = std::fs::read_to_string(dir.join("obstacles.csv")).unwrap();
    let rows: Vec<Vec<f64>> =
        obstacles.lines().skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 50);
    assert!(rows.iter().any(|r| r[2] < 0.0));
    assert!(rows.iter().all(|r| r[3] >= 2.0));
    // statics: our Cosserat rod within 0.05 mm of the peer's, cc within 0.06 mm of it
    let st = std::fs::read_to_string(dir.join("statics.csv")).unwrap();
    let rows: Vec<Vec<&str>> = st.lines().skip(1).map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 8);
    for r in &rows {
        if r[2] == "cosserat" && !r[9].is_empty() {
            assert!(r[9].parse::<f64>().unwrap() < 0.05, "{r:?}");
        }
        if r[1] == "0 0 0" {
            assert!(r[10].parse::<f64>().unwrap() < 0.06, "{r:?}");
        }
    }
    // SoRoSim: every equilibrium solved; the errors the closing note of issue 41 reports
    let so = std::fs::read_to_string(dir.join("sorosim.csv")).unwrap();
    let rows: Vec<Vec<f64>> =
        so.lines().skip(1).map(|l| l.split(',').skip(1).map(|v| v.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 500);
    assert!(rows.iter().all(|r| r[0] < 0.65), "largest station error 0.603 mm when this was written");
    assert!(rows.iter().filter(|r| r[0] > 0.5).count() <= 3);
    // calibration: fitted on train, judged on val (the numbers of issue 42's note)
    let cal = std::fs::read_to_string(dir.join("calibration.csv")).unwrap();
    let val_after = |model: &str| -> f64 {
        let row = cal.lines().find(|l| l.starts_with(&format!("{model},val,after,"))).unwrap();
        row.split(',').nth(3).unwrap().parse().unwrap()
    };
    assert!(val_after("cc") < 12.5, "cc: {}", val_after("cc"));
    assert!(val_after("cc-slack") < 7.0, "cc-slack: {}", val_after("cc-slack"));
    // dynamics: Till's tendon robot within 2 mm of his solver at every step
    let till = std::fs::read_to_string(dir.join("till.csv")).unwrap();
    let rows: Vec<Vec<f64>> =
        till.lines().skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 500);
    assert!(rows.iter().all(|r| ((r[1] - r[2]).powi(2) + (r[3] - r[4]).powi(2)).sqrt() < 2.0));
    assert!(stdout.contains("dynamics (Till's tendon robot, 25 s)"), "{stdout}");
    // SoRoSim's ten releases, their first 0.25 s (--quick): the tip within 1.5 mm RMS (0.41
    // mm median, 0.65 mm largest when this was written)
    let release = std::fs::read_to_string(dir.join("sorosim_release.csv")).unwrap();
    let rows: Vec<Vec<f64>> =
        release.lines().skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 10);
    assert!(rows.iter().all(|r| r[3] < 1.5 && (r[7] - 0.25).abs() < 1e-12), "{release}");
    assert!(stdout.contains("dynamics (SoRoSim's 10 tip releases, 0.25 s each"), "{stdout}");
    // the book shows these very figures
    // (till.png and sorosim_release.png as --quick draws them: his settings only, the
    // releases' first 0.25 s)
    for f in [
        "figure5.png",
        "figure6.png",
        "statics.png",
        "obstacles.png",
        "sorosim.png",
        "calibration.png",
        "till.png",
        "sorosim_release.png",
    ] {
        check_book_figure(&dir.join(f), f);
    }
    let _ = std::fs::remove_dir_all(dir);
}

/// The book's copy of a figure the CLI writes is what it writes now (`UPDATE_GENERATED=1`
/// copies it): the same size, and at most 0.2% of the pixels differ (room for the last bit
/// of a libm function moving one pixel of a curve; a changed figure moves far more).
fn check_book_figure(written: &std::path::Path, name: &str) {
    let book = format!("{}/../../book/src/images/{name}", env!("CARGO_MANIFEST_DIR"));
    if std::env::var_os("UPDATE_GENERATED").is_some() {
        std::fs::copy(written, &book).unwrap();
        return;
    }
    let stale = format!("book/src/images/{name} is stale: rerun this test with UPDATE_GENERATED=1");
    let (new, old) = (image::open(written).unwrap().to_rgb8(), image::open(&book).expect(&stale).to_rgb8());
    assert_eq!(new.dimensions(), old.dimensions(), "{stale}");
    let differing = new.pixels().zip(old.pixels()).filter(|(a, b)| a != b).count();
    let total = (new.width() * new.height()) as usize;
    assert!(differing * 500 <= total, "{stale} ({differing} of {total} pixels differ)");
}

/// The book's workspace figure is `ccrobot workspace --samples 200000` of the paper robot.
#[test]
fn the_book_workspace_figure_is_the_cli_output() {
    let png = std::env::temp_dir().join(format!("ccrobot-workspace-{}.png", std::process::id()));
    let (status, _, stderr) = ccrobot(&["workspace", "--samples", "200000", "--out", png.to_str().unwrap()]);
    assert_eq!(status, 0, "{stderr}");
    check_book_figure(&png, "workspace.png");
    let _ = std::fs::remove_file(png);
}
