dq_macros::continuum_robot! {
    pub struct Robot {
        joint roll { motion: revolute, limits: [-1.0, 1.0], axis: [1.0, 1.0, 0.0] }
        section a { length: 100.0, tendons: 4, radius: 5.0 }
        joint wrist { motion: revolute, limits: [-1.0, 1.0] }
        section b { length: 100.0, tendons: 4, radius: 5.0, routing: through }
    }
}
fn main() {}
