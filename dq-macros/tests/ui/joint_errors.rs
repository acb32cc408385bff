dq_macros::continuum_robot! {
    pub struct Robot {
        joint insertion { motion: prismatic, limits: [0 deg, 250.0] }
        section a { length: 100.0, tendons: 4, radius: 5.0 }
    }
}
fn main() {}
