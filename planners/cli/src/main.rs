//! `ccrobot`: the command-line program of the continuum-robot kinematics library.
//! Run `ccrobot --help`; the main job is `ccrobot reproduce`.

/// The exit status of a program whose reader closed the pipe (128 + SIGPIPE), as a shell
/// reports a program that the signal ended.
const BROKEN_PIPE_STATUS: i32 = 141;

fn main() -> std::process::ExitCode {
    // Rust ignores SIGPIPE, so `println!` panics when the reader of stdout has gone (`ccrobot
    // fk --json | head -c 10`): end quietly then, as a program that the signal ends would
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let message = info
            .payload()
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| info.payload().downcast_ref::<&str>().copied())
            .unwrap_or("");
        if message.contains("failed printing to stdout") && message.contains("Broken pipe") {
            std::process::exit(BROKEN_PIPE_STATUS);
        }
        default_hook(info);
    }));
    let status = ccrobot::cli::run(std::env::args_os());
    std::process::ExitCode::from(u8::try_from(status).unwrap_or(1))
}
