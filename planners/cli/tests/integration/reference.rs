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
