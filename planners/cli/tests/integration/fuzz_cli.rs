//! Command lines that mix each command's own options (and sometimes a foreign one) with
//! extreme or malformed values: `ccrobot` exits 0, 2 or 3; bad input is one line on stderr
//! with nothing on stdout; a success never prints `null` (a non-finite number) in its JSON.

use proptest::prelude::*;
use proptest::test_runner::RngSeed;

fn extreme() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -3.0..3.0_f64,
        1 => -1000.0..1000.0_f64,
        1 => prop::sample::select(vec![
            0.0, -0.0, 5e-324, f64::MIN_POSITIVE, 1e-300, 1e154, 1e155, 1e300, 1e308, -1e308, f64::MAX, f64::NAN,
            f64::INFINITY,
        ]),
    ]
}

fn command_line() -> impl Strategy<Value = Vec<String>> {
    let value = prop_oneof![
        3 => prop::collection::vec(extreme(), 0..9)
            .prop_map(|v| v.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>().join(",")),
        1 => prop::sample::select(vec!["", ",", "a,b", "1,,2", "1e999", "-0", "5e-324", "1;2"]).prop_map(str::to_owned),
    ];
    let commands: Vec<(&str, Vec<&str>)> = vec![
        ("fk", vec!["--q", "--coords", "--model", "--json"]),
        ("jacobian", vec!["--q", "--coords", "--model", "--json"]),
        ("tendons", vec!["--q", "--shortening", "--json"]),
        ("ik", vec!["--target", "--solver", "--q0", "--json", "--direction", "--target-pose", "--orientation-weight"]),
        ("frames", vec!["--q", "--points", "--jacobian", "--model", "--json"]),
        ("plan", vec!["--target", "--steps", "--json"]),
        ("statics", vec!["--tensions", "--tip-force", "--tip-moment", "--model", "--json"]),
    ];
    (prop::sample::select(commands), prop::collection::vec((0usize..100, value), 0..4)).prop_map(
        |((command, flags), picks)| {
            let mut args = vec![command.to_owned()];
            for (k, v) in picks {
                let f = flags.get(k % (flags.len() + 1)).copied().unwrap_or("--bogus");
                let word = |words: &[&str]| words[v.len() % words.len()].to_owned();
                match f {
                    "--json" | "--jacobian" => args.push(f.to_owned()),
                    "--points" => args.push(format!("--points={}", ["0", "1", "3", "100001", "-1"][v.len() % 5])),
                    "--steps" => args.push(format!("--steps={}", ["0", "1", "2", "5", "1000001", "-3"][v.len() % 6])),
                    "--coords" => args.push(format!("--coords={}", word(&["uv", "phi-delta", "xyz"]))),
                    "--model" if command == "statics" => {
                        args.push(format!("--model={}", word(&["cc", "cosserat", "rod"])))
                    }
                    "--model" => args.push(format!("--model={}", word(&["dq", "dh", "dh-taylor", "x"]))),
                    "--solver" => args.push(format!("--solver={}", word(&["pinv", "dls", "qp", "ga", "q"]))),
                    _ => args.push(format!("{f}={v}")),
                }
            }
            args
        },
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, rng_seed: RngSeed::Fixed(12), ..ProptestConfig::default() })]

    #[test]
    fn command_lines_keep_the_exit_status_contract(args in command_line()) {
        let out_dir = std::env::temp_dir().join(format!("ccrobot-fuzz-{}", std::process::id()));
        let mut args = args;
        if args[0] == "plan" {
            args.push(format!("--out={}", out_dir.display()));
        }
        let (status, stdout, stderr) = crate::ccrobot(&args);
        prop_assert!([0, 2, 3].contains(&status), "{args:?} exited {status}: {stderr}");
        if status == 2 {
            prop_assert!(stdout.is_empty() && stderr.lines().count() == 1, "{args:?}: {stderr}");
        }
        if status == 0 && args.iter().any(|a| a == "--json") {
            prop_assert!(!stdout.contains("null"), "{args:?}: {stdout}");
        }
    }
}
