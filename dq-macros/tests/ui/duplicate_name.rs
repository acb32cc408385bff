dq_macros::continuum_robot! {
    pub struct Robot {
        section a { length: 100.0, tendons: 4, radius: 5.0 }
        section a { length: 100.0, tendons: 4, radius: 5.0 }
    }
}
fn main() {}
