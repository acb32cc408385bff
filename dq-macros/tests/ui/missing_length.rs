dq_macros::continuum_robot! {
    pub struct Robot {
        section a { tendons: 4, radius: 5.0 }
    }
}
fn main() {}
