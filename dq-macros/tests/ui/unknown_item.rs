dq_macros::continuum_robot! {
    pub struct Robot {
        spring s { stiffness: 1.0 }
    }
}
fn main() {}
