// One error, not a cascade: code that names the declared type adds no error of its own.
dq_macros::continuum_robot! {
    pub struct Robot {
        section a { length: 100.0, tendons: 4, radius: -5.0 }
    }
}
fn main() {
    let _ = Robot.dof();
}
