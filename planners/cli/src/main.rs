//! `ccrobot`: the command-line program of the continuum-robot kinematics library.
//! Run `ccrobot --help`; the main job is `ccrobot reproduce`.

fn main() -> std::process::ExitCode {
    let status = ccrobot::cli::run(std::env::args_os());
    std::process::ExitCode::from(u8::try_from(status).unwrap_or(1))
}
