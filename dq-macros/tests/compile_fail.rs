//! Every mistake in a `continuum_robot!` declaration is one spanned compile error
//! (trybuild, with the expected messages checked in as `.stderr` files). The macro is
//! called by its own path, so trybuild builds only its dependencies; the case that uses the
//! declared type after an error is in `cc-robot/tests/compile_fail.rs`.

#[test]
fn declaration_errors() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/ui");
    let cases = std::fs::read_dir(&dir)
        .map(|d| d.filter_map(Result::ok).filter(|e| e.path().extension().is_some_and(|x| x == "rs")).count())
        .unwrap_or(0);
    assert!(cases >= 8, "expected at least 8 compile-fail cases in {}, found {cases}", dir.display());
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/*.rs");
}
