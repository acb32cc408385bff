//! The benches' hand-written closed form of the paper robot's tip dual quaternion equals the
//! library's pose to 1e-12, bent, nearly straight (its series branch) and straight.

use cc_robot::{Kinematics, presets};
use ccrobot::reference_fk::paper_tip_dual_quaternion;

#[test]
fn the_closed_form_reference_is_the_librarys_pose() {
    let robot = presets::paper_robot();
    let mut rng = planners::Rng::new(17);
    let mut next = || rng.uniform();
    for k in 0..400 {
        // every fourth configuration nearly straight, below the closed form's series switch
        let bend = if k % 4 == 0 { 1e-5 * next() } else { 1.5 * next() };
        let q = [bend, 6.0 * next() - 3.0, if k == 0 { 0.0 } else { 1.5 * next() }, 6.0 * next() - 3.0];
        let q = if k == 1 { [0.0; 4] } else { q };
        let expected = robot.pose(&q).unwrap().to_array();
        let got = paper_tip_dual_quaternion(&q);
        for (a, b) in got.iter().zip(expected) {
            assert!((a - b).abs() <= 1e-12 * (1.0 + b.abs()), "{q:?}: {got:?} against {expected:?}");
        }
    }
}

/// SoRoSim's steel rod (opencr-mujoco's data, MIT): the first 50 equilibria, every station
/// (the reproduction checks all 500).
#[test]
fn the_cosserat_statics_reproduces_sorosims_steel_rod() {
    let all = ccrobot::sorosim::read(ccrobot::sorosim::STATICS_CSV).unwrap();
    assert_eq!(all.len(), 500);
    let compared = ccrobot::sorosim::compare(&all[..50]).unwrap();
    let mut errors: Vec<f64> = compared.iter().flat_map(|c| c.errors.iter().copied()).collect();
    errors.sort_by(f64::total_cmp);
    let (max, median) = (errors[errors.len() - 1], errors[errors.len() / 2]);
    assert!(max < 0.5 && median < 0.2, "max {max} median {median}");
    // the clamp: the first station is the base
    assert!(compared.iter().all(|c| c.errors[0] < 1e-12));
}

/// SoRoSim's tip releases (opencr-mujoco's data, MIT): run 9, one of the two with the
/// largest errors, over its first second at the reproduction's settings (1 ms, 21 nodes);
/// `ccrobot reproduce` runs all ten over 10 s.
#[test]
fn the_dynamics_follows_a_sorosim_tip_release() {
    use ccrobot::sorosim_release::{RUNS, Settings, compare, read};
    let run = read(RUNS[8]).unwrap();
    assert_eq!((run.damping_ratio, run.samples.len()), (0.0039, 2001));
    let c = compare(&run, &Settings { duration: 1.0, ..Settings::default() }).unwrap();
    assert_eq!(c.samples.len(), 201);
    // at t = 0 the held equilibrium, within 0.11 mm (the file rounds to 0.1 mm)
    assert!(c.samples[0].tip_distance < 0.2 && c.samples[0].mid_distance < 0.2, "{:?}", c.samples[0]);
    // measured: tip RMS 1.37 mm, middle 0.47 mm over the first second (the swing is
    // largest then; 0.94 and 0.32 over the whole 10 s)
    assert!(c.tip_rms < 1.5 && c.mid_rms < 0.55, "tip {} middle {}", c.tip_rms, c.mid_rms);
    // the swing is there: the tip moves hundreds of mm
    let xs: Vec<f64> = c.samples.iter().map(|s| s.tip[0]).collect();
    let span = xs.iter().copied().fold(f64::MIN, f64::max) - xs.iter().copied().fold(f64::MAX, f64::min);
    assert!(span > 200.0, "{span}");
}

#[test]
fn a_time_step_that_does_not_divide_the_sampling_interval_is_refused() {
    use ccrobot::sorosim_release::{RUNS, Settings, compare, read};
    let run = read(RUNS[0]).unwrap();
    let e = compare(&run, &Settings { dt: 0.003, duration: 0.01, ..Settings::default() }).unwrap_err();
    assert!(e.to_string().contains("must divide the reference's 5 ms"), "{e}");
    assert!(read("1\t2\n").is_err());
}

/// The example scenario file of run 1 is the reproduction's scenario.
#[test]
fn the_scenario_file_of_release_1_is_the_reproductions() {
    use ccrobot::sorosim_release::{RUNS, Settings, read, scenario};
    let file = cc_robot::dynamics::ScenarioFile::from_toml(include_str!(
        "../../../../cc-robot/scenarios/sorosim_release_1.toml"
    ))
    .unwrap();
    assert_eq!(file.robot.as_deref(), Some("../robots/sorosim_steel.toml"));
    assert_eq!(file.scenario, scenario(&read(RUNS[0]).unwrap(), &Settings::default()));
}
