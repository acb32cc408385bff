//! pyo3's `multiple-pymethods` (one `#[pymethods]` block per file) expands `inventory`'s
//! `cfg(target_os = "qnx")` into this crate: declare it so that rustc does not warn.
fn main() {
    println!("cargo::rustc-check-cfg=cfg(target_os, values(\"qnx\"))");
}
