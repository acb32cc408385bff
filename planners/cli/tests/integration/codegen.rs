//! Generated code: up to date, compiling alone (Rust with warnings denied, C99), agreeing
//! with the generic path, and the LaTeX of one section being the paper's Eq. 10.

use std::process::Command;

use cc_robot::examples::Gripper;
use cc_robot::{Chain, Kinematics, Section, TendonLayout, presets};

mod paper {
    include!("../../src/generated/paper.rs");
}
mod gripper {
    include!("../generated/gripper.rs");
}
mod catheter {
    include!("../generated/catheter.rs");
}

const PAPER: &str = include_str!("../../src/generated/paper.rs");
const GRIPPER: &str = include_str!("../generated/gripper.rs");
const CATHETER: &str = include_str!("../generated/catheter.rs");

/// The checked-in file equals what the generator writes now (`UPDATE_GENERATED=1` rewrites it).
fn check_up_to_date(text: &str, checked_in: &str, path: &str) {
    if std::env::var_os("UPDATE_GENERATED").is_some() {
        std::fs::write(format!("{}/{path}", env!("CARGO_MANIFEST_DIR")), text).unwrap();
        return;
    }
    assert!(text == checked_in, "{path} is stale: rerun this test with UPDATE_GENERATED=1");
}

#[test]
fn generated_files_are_up_to_date() {
    let paper = ccrobot::cli::generate(&presets::paper_robot(), "paper", "rust", "all").unwrap();
    check_up_to_date(&paper, PAPER, "src/generated/paper.rs");
    let gripper = ccrobot::cli::generate(&Gripper, "gripper", "rust", "all").unwrap();
    check_up_to_date(&gripper, GRIPPER, "tests/generated/gripper.rs");
    let catheter = ccrobot::cli::generate(&presets::catheter(), "catheter", "rust", "all").unwrap();
    check_up_to_date(&catheter, CATHETER, "tests/generated/catheter.rs");
}

#[test]
fn generated_code_of_a_robot_with_joints_agrees_with_the_generic_path() {
    let robot = presets::catheter();
    for k in 0..200 {
        let q: [f64; 6] = if k == 0 {
            [0.0; 6]
        } else {
            sample_box(k, [(0.0, 250.0), (-3.0, 3.0), (0.0, 1.5), (-3.0, 3.0), (0.0, 1.5), (-3.0, 3.0)])
        };
        let j = robot.geometric_jacobian(&q).unwrap();
        agrees(&q, (&catheter::catheter_fk(&q), &catheter::catheter_jacobian(&q)), robot.pose(&q).unwrap(), |r, c| {
            j[(r, c)]
        });
    }
}

/// Generated `(fk, jacobian)` at `q` equal the generic pose and geometric Jacobian `j(row,
/// column)` (the generated Jacobian row by row).
fn agrees(
    q: &[f64],
    (fk, jacobian): (&[f64], &[f64]),
    pose: dq_core::DualQuaternion<f64>,
    j: impl Fn(usize, usize) -> f64,
) {
    assert!(close(fk, &pose.to_array()), "{q:?}");
    let expected: Vec<f64> = (0..6).flat_map(|r| (0..q.len()).map(|c| j(r, c)).collect::<Vec<_>>()).collect();
    assert!(close(jacobian, &expected), "{q:?}");
}

fn close(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-12 * (1.0 + x.abs().max(y.abs())))
}

/// A deterministic sequence in [lo, hi).
fn sample(k: usize, i: usize, lo: f64, hi: f64) -> f64 {
    let x = ((k * 7919 + i * 104_729) % 10_007) as f64 / 10_007.0;
    lo + (hi - lo) * x
}

/// The `k`-th deterministic point of a box: coordinate `i` is [`sample`] in `ranges[i]`.
fn sample_box<const N: usize>(k: usize, ranges: [(f64, f64); N]) -> [f64; N] {
    std::array::from_fn(|i| sample(k, i, ranges[i].0, ranges[i].1))
}

/// The generated Jacobian's derivatives of the special functions reuse the sines and
/// cosines of the pose: it computes no sine or cosine the pose does not, the four angles'
/// in one `sin_cos_lanes`, and calls no math-library function.
#[test]
fn the_generated_jacobian_computes_no_further_sine_or_cosine() {
    let calls = |f: &str| {
        let body = &PAPER[PAPER.find(&format!("fn {f}_with<")).unwrap()..];
        let body = &body[..body.find("\n}\n").unwrap()];
        let library = [".sin()", ".cos()", ".sqrt()", ".sin_cos()", "sin_cos("].map(|call| body.matches(call).count());
        (body.matches("sin_cos_lanes::<AVX2, 4>([t0, q[1], t").count(), library)
    };
    assert_eq!(calls("paper_jacobian"), calls("paper_fk"));
    assert_eq!(calls("paper_fk"), (1, [0; 5]));
    assert!(!PAPER.contains("fn sinc_sqrt_slope("), "the slope helper that computes its own sine and cosine");
}

/// The AVX2 copies of the generated functions give the bits of the portable ones (what the
/// dispatching functions promise).
#[test]
fn the_generated_avx2_copies_give_the_portable_bits() {
    if !std::arch::is_x86_feature_detected!("avx2") {
        eprintln!("this CPU has no AVX2: nothing to compare");
        return;
    }
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    for k in 0..200 {
        let q: [f64; 4] =
            std::array::from_fn(|i| if i % 2 == 0 { sample(k, i, 0.0, 1.5) } else { sample(k, i, -3.0, 3.0) });
        // SAFETY: this CPU has AVX2 (checked above)
        let (fk, jacobian) = unsafe { (paper::paper_fk_avx2(&q), paper::paper_jacobian_avx2(&q)) };
        assert_eq!(bits(&fk), bits(&paper::paper_fk_portable(&q)), "{q:?}");
        assert_eq!(bits(&jacobian), bits(&paper::paper_jacobian_portable(&q)), "{q:?}");
        assert_eq!(bits(&fk), bits(&paper::paper_fk(&q)), "{q:?}");
    }
}

/// A batch gives, in order, the bits of one call per configuration.
#[test]
fn the_generated_batches_give_the_bits_of_one_call_each() {
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    let qs: Vec<[f64; 4]> = (0..100)
        .map(|k| std::array::from_fn(|i| if i % 2 == 0 { sample(k, i, 0.0, 1.5) } else { sample(k, i, -3.0, 3.0) }))
        .collect();
    let (poses, jacobians) = (paper::paper_fk_batch(&qs), paper::paper_jacobian_batch(&qs));
    assert_eq!((poses.len(), jacobians.len()), (100, 100));
    for ((q, pose), jacobian) in qs.iter().zip(&poses).zip(&jacobians) {
        assert_eq!(bits(pose), bits(&paper::paper_fk(q)), "{q:?}");
        assert_eq!(bits(jacobian), bits(&paper::paper_jacobian(q)), "{q:?}");
    }
    assert!(paper::paper_fk_batch(&[]).is_empty());
    // the declared robots' too (5 and 6 coordinates; the catheter's five angles fill two
    // sets of lanes)
    let gripper: Vec<[f64; 5]> =
        (1..40).map(|k| sample_box(k, [(0.0, 1.5), (-3.0, 3.0), (0.0, 1.5), (-3.0, 3.0), (100.0, 140.0)])).collect();
    let catheter: Vec<[f64; 6]> = (1..40)
        .map(|k| sample_box(k, [(0.0, 250.0), (-3.0, 3.0), (0.0, 1.5), (-3.0, 3.0), (0.0, 1.5), (-3.0, 3.0)]))
        .collect();
    let (g_fk, g_jacobian) = (gripper::gripper_fk_batch(&gripper), gripper::gripper_jacobian_batch(&gripper));
    let (c_fk, c_jacobian) = (catheter::catheter_fk_batch(&catheter), catheter::catheter_jacobian_batch(&catheter));
    for (k, q) in gripper.iter().enumerate() {
        assert_eq!(bits(&g_fk[k]), bits(&gripper::gripper_fk(q)), "{q:?}");
        assert_eq!(bits(&g_jacobian[k]), bits(&gripper::gripper_jacobian(q)), "{q:?}");
    }
    for (k, q) in catheter.iter().enumerate() {
        assert_eq!(bits(&c_fk[k]), bits(&catheter::catheter_fk(q)), "{q:?}");
        assert_eq!(bits(&c_jacobian[k]), bits(&catheter::catheter_jacobian(q)), "{q:?}");
    }
}

#[test]
fn generated_code_agrees_with_the_generic_path() {
    let robot = presets::paper_robot();
    for k in 0..200 {
        let q: [f64; 4] = if k == 0 {
            [0.0; 4] // straight
        } else {
            std::array::from_fn(|i| if i % 2 == 0 { sample(k, i, 0.0, 1.5) } else { sample(k, i, -3.0, 3.0) })
        };
        let (_, j) = robot.geometric_jacobian_fixed(&q).unwrap();
        agrees(&q, (&paper::paper_fk(&q), &paper::paper_jacobian(&q)), robot.pose(&q).unwrap(), |r, c| j[(r, c)]);
    }
    for k in 0..200 {
        let q: [f64; 5] = if k == 0 {
            [0.0, 0.0, 0.0, 0.0, 120.0]
        } else {
            sample_box(k, [(0.0, 1.5), (-3.0, 3.0), (0.0, 1.5), (-3.0, 3.0), (100.0, 140.0)])
        };
        let (_, j) = Gripper.geometric_jacobian_fixed(&q).unwrap();
        agrees(&q, (&gripper::gripper_fk(&q), &gripper::gripper_jacobian(&q)), Gripper.pose(&q).unwrap(), |r, c| {
            j[(r, c)]
        });
    }
}

#[test]
fn generated_rust_and_c_compile_alone() {
    let dir = std::env::temp_dir().join(format!("ccrobot-codegen-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let lib = dir.join("paper.rs");
    std::fs::write(&lib, format!("#![deny(warnings)]\n{PAPER}")).unwrap();
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let out = Command::new(rustc)
        .args(["--crate-type", "lib", "--edition", "2021", "--out-dir"])
        .arg(&dir)
        .arg(&lib)
        .output()
        .expect("rustc runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let c = ccrobot::cli::generate(&Gripper, "gripper", "c", "all").unwrap();
    let source = dir.join("gripper.c");
    std::fs::write(&source, &c).unwrap();
    match Command::new("cc")
        .args(["-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror", "-c", "-o"])
        .arg(dir.join("gripper.o"))
        .arg(&source)
        .output()
    {
        Ok(out) => assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr)),
        Err(e) => eprintln!("no C compiler to check the C output: {e}"),
    }
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn the_latex_of_one_section_is_eq_10() {
    let one = Chain::builder("one")
        .section(Section::new("s", 480.0, TendonLayout::evenly_spaced(4, 10.0).unwrap()).unwrap())
        .build()
        .unwrap();
    let tex = ccrobot::cli::generate(&one, "one", "latex", "fk").unwrap();
    let body: Vec<&str> = tex.lines().skip(1).collect();
    assert_eq!(
        body,
        [
            r"\begin{aligned}",
            r"t_{1} &= \tfrac{1}{2} \varphi_{1} \\",
            r"t_{2} &= \sin\left(t_{1}\right) \\",
            r"r_w &= \cos\left(t_{1}\right) \\",
            r"r_x &= -t_{2} \sin\left(\delta_{1}\right) \\",
            r"r_y &= t_{2} \cos\left(\delta_{1}\right) \\",
            r"r_z &= 0 \\",
            r"d_w &= 0 \\",
            r"d_x &= 0 \\",
            r"d_y &= 0 \\",
            r"d_z &= 240 \operatorname{sinc}\left(t_{1}\right)",
            r"\end{aligned}",
        ]
    );
}

/// The formulas of the book's chapter "Deriving the model with the framework", as the
/// framework prints them (`UPDATE_GENERATED=1` rewrites them).
#[test]
fn the_book_formulas_are_the_printed_output() {
    use dq_core::symbolic::Expr;
    let section = |coordinates, extension: bool| {
        let s = Section::new("s", 480.0, TendonLayout::evenly_spaced(4, 10.0).unwrap())
            .unwrap()
            .with_coordinates(coordinates);
        let s = if extension { s.with_extension(400.0, 560.0).unwrap() } else { s };
        Chain::builder("one").section(s).build().unwrap()
    };
    let pose = ccrobot::cli::generate(&section(cc_robot::Coordinates::PhiDelta, false), "one", "latex", "fk").unwrap();
    check_up_to_date(
        &pose,
        include_str!("../../../../book/src/generated/section-pose.tex"),
        "../../book/src/generated/section-pose.tex",
    );
    let uv =
        ccrobot::cli::generate(&section(cc_robot::Coordinates::BendingVector, false), "one", "latex", "fk").unwrap();
    check_up_to_date(
        &uv,
        include_str!("../../../../book/src/generated/section-pose-uv.tex"),
        "../../book/src/generated/section-pose-uv.tex",
    );
    // the Jacobian of an extensible section in (u, v) at the straight configuration: u = v = 0
    let robot = section(cc_robot::Coordinates::BendingVector, true);
    let j = cc_robot::codegen::jacobian_at(&robot, "j", &[Expr::constant(0.0), Expr::constant(0.0), Expr::variable(2)])
        .unwrap();
    let names = cc_robot::codegen::latex_names(&robot);
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let tex = format!(
        "% generated by the test the_book_formulas_are_the_printed_output (ccrobot, tests/integration/codegen.rs)\n{}\n",
        j.latex_matrix(&names, "J", 6, 3).unwrap()
    );
    check_up_to_date(
        &tex,
        include_str!("../../../../book/src/generated/section-jacobian-straight.tex"),
        "../../book/src/generated/section-jacobian-straight.tex",
    );
}

/// The book's figures of the geometry are drawn by the model (`UPDATE_GENERATED=1` redraws).
#[test]
fn the_book_figures_are_drawn_by_the_model() {
    let section = ccrobot::figures::section_svg().unwrap();
    check_up_to_date(
        &section,
        include_str!("../../../../book/src/images/section.svg"),
        "../../book/src/images/section.svg",
    );
    let chain = ccrobot::figures::chain_svg().unwrap();
    check_up_to_date(&chain, include_str!("../../../../book/src/images/chain.svg"), "../../book/src/images/chain.svg");
    let tendons = ccrobot::figures::tendons_svg().unwrap();
    check_up_to_date(
        &tendons,
        include_str!("../../../../book/src/images/tendons.svg"),
        "../../book/src/images/tendons.svg",
    );
    let statics = ccrobot::figures::statics_svg().unwrap();
    check_up_to_date(
        &statics,
        include_str!("../../../../book/src/images/statics-sketch.svg"),
        "../../book/src/images/statics-sketch.svg",
    );
}

/// Runs `script` in Node.js and returns what it prints, or `None` when Node.js is not
/// installed (any other failure fails the test).
fn node(script: &str) -> Option<String> {
    let file = std::env::temp_dir().join(format!("ccrobot-codegen-{}.js", std::process::id()));
    std::fs::write(&file, script).unwrap();
    let out = match Command::new("node").arg(&file).output() {
        Ok(out) => out,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            eprintln!("no Node.js to check the JavaScript output: {e}");
            return None;
        }
        Err(e) => panic!("cannot run node: {e}"),
    };
    let _ = std::fs::remove_file(file);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    Some(String::from_utf8(out.stdout).unwrap())
}

#[test]
fn generated_javascript_agrees_with_the_generic_path() {
    // the tip pose and Jacobian of two robots, and the page's five functions of the Snake
    let paper = presets::paper_robot();
    let catheter = presets::catheter();
    let snake = Chain::from_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../../cc-robot/robots/snake.toml")).unwrap();
    let mut configurations: Vec<(String, Vec<f64>)> = Vec::new();
    for k in 0..40 {
        let bend = |i| if k == 0 { 0.0 } else { sample(k, i, 0.0, 1.5) };
        let angle = |i| if k == 0 { 0.0 } else { sample(k, i, -3.0, 3.0) };
        configurations.push(("paper".into(), vec![bend(0), angle(1), bend(2), angle(3)]));
        let stage = if k == 0 { 0.0 } else { sample(k, 6, 0.0, 250.0) };
        configurations.push(("catheter".into(), vec![stage, angle(1), bend(2), angle(3), bend(4), angle(5)]));
        let (u, v) = if k == 0 { (0.0, 0.0) } else { (sample(k, 7, -1.0, 1.0), sample(k, 8, -1.0, 1.0)) };
        configurations.push(("snake".into(), vec![bend(0), angle(1), u, v, sample(k, 9, 100.0, 140.0)]));
    }
    let sources = [
        ccrobot::cli::generate(&paper, "paper", "js", "all").unwrap(),
        ccrobot::cli::generate(&catheter, "catheter", "js", "all").unwrap(),
        ccrobot::view::generated(&snake).unwrap(),
    ];
    let calls = configurations
        .iter()
        .map(|(robot, q)| {
            let q = format!("{q:?}");
            match robot.as_str() {
                "snake" => format!(
                    "[robot_fk({q}), robot_tendons({q}), robot_backbone({q}), robot_disks({q}), robot_ik_jacobian({q})]"
                ),
                name => format!("[{name}_fk({q}), {name}_jacobian({q})]"),
            }
        })
        .collect::<Vec<_>>()
        .join(",\n");
    let script = format!("{}\nconsole.log(JSON.stringify([{calls}]));", sources.join("\n"));
    let Some(printed) = node(&script) else { return };
    let results: Vec<Vec<Vec<f64>>> = serde_json::from_str(&printed).unwrap();
    let uv = snake.with_coordinates(cc_robot::Coordinates::BendingVector);
    for ((robot, q), got) in configurations.iter().zip(&results) {
        let expected: Vec<Vec<f64>> = match robot.as_str() {
            "paper" | "catheter" => {
                let model = if robot == "paper" { &paper } else { &catheter };
                let j = model.geometric_jacobian(q).unwrap();
                let jac = row_major(&j);
                vec![model.pose(q).unwrap().to_array().to_vec(), jac]
            }
            _ => {
                let dl = snake.space().tendon_shortening(q).unwrap().concat();
                let backbone = snake.backbone_poses(q, ccrobot::view::INTERVALS_PER_SECTION).unwrap();
                // the page's disks: the Snake has none
                let j = uv.geometric_jacobian(q).unwrap();
                let jac = row_major(&j);
                vec![
                    snake.pose(q).unwrap().to_array().to_vec(),
                    dl,
                    backbone.iter().flat_map(|x| x.to_array()).collect(),
                    Vec::new(),
                    jac,
                ]
            }
        };
        assert_eq!(got.len(), expected.len());
        for (g, e) in got.iter().zip(&expected) {
            assert!(g.len() == e.len() && close(g, e), "{robot} at {q:?}: JavaScript {g:?}, library {e:?}");
        }
    }
}

fn row_major(j: &nalgebra::Matrix6xX<f64>) -> Vec<f64> {
    (0..j.nrows()).flat_map(|r| (0..j.ncols()).map(move |c| j[(r, c)])).collect()
}
