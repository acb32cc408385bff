//! Hot paths compiled twice on x86-64: for the baseline (SSE2), and for CPUs with AVX2 and
//! FMA, chosen at run time by [`has_avx2_fma`]. The second copy has the same operations in
//! the same order (Rust never fuses a product and a sum on its own), encoded with
//! three-operand AVX instructions that need fewer register copies, so both copies give the
//! same bits (the Jacobians' tests compare them).

/// Whether this CPU has AVX2 and FMA (detected once, then read from a cached flag).
#[inline(always)]
pub(crate) fn has_avx2_fma() -> bool {
    std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
}
