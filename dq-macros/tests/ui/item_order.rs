dq_macros::continuum_robot! {
    pub struct Order {
        section a { length: 100.0, tendons: 4, radius: 5.0 }
        base { translation: [0.0, 0.0, 1.0] }
        tool { translation: [0.0, 0.0, 1.0] }
        offset { translation: [0.0, 0.0, 1.0] }
    }
}
fn main() {}
