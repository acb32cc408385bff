// One error, not a cascade: the type still exists and implements Kinematics.
use cc_robot::Kinematics;
cc_robot::continuum_robot! {
    pub struct Robot {
        section a { length: 100.0, tendons: 4, radius: -5.0 }
    }
}
fn main() {
    let _ = Robot.dof();
}
