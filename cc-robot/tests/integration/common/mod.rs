//! Shared helpers: the independent matrix model (`cc_robot::reference`), a seeded RNG.
#![allow(dead_code)]

use nalgebra::Matrix4;

pub use cc_robot::reference::section_matrix;

/// The tip of a chain of (phi, delta, L) sections.
pub fn chain_matrix(sections: &[(f64, f64, f64)]) -> Matrix4<f64> {
    sections.iter().fold(Matrix4::identity(), |m, &(phi, delta, l)| m * section_matrix(phi, delta, l, 0.0))
}

/// Deterministic pseudo-random numbers in [lo, hi) (SplitMix64).
pub struct Rng(pub u64);
impl Rng {
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        lo + (hi - lo) * (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

pub fn max_abs_diff(a: &Matrix4<f64>, b: &Matrix4<f64>) -> (f64, f64) {
    let rot = (a.fixed_view::<3, 3>(0, 0) - b.fixed_view::<3, 3>(0, 0)).abs().max();
    let pos = (a.fixed_view::<3, 1>(0, 3) - b.fixed_view::<3, 1>(0, 3)).abs().max();
    (pos, rot)
}
