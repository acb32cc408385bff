dq_macros::continuum_robot! {
    pub struct BaseTwice {
        base { translation: [0.0, 0.0, 10.0] }
        base { translation: [0.0, 0.0, 20.0] }
        section a { length: 100.0, tendons: 4, radius: 5.0 }
    }
}
fn main() {}
