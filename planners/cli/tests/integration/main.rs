//! The integration tests of ccrobot, in one binary (one link, and the generic code
//! they instantiate compiled once): a module per former test file.

mod cli;
mod codegen;
mod fuzz_cli;
mod reference;
mod reproduce;

/// Runs the `ccrobot` binary with `args`: its exit status (-1 when killed), stdout and stderr.
pub(crate) fn ccrobot<S: AsRef<std::ffi::OsStr>>(args: &[S]) -> (i32, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_ccrobot")).args(args).output().expect("run ccrobot");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}
