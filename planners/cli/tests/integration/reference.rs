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
