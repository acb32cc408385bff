//! A fuzz-style layer: configurations, targets, robot descriptions and loads that mix valid, extreme (+-0, subnormals, 1e308, huge counts) and malformed values. Every
//! call returns a value or a typed error: it never panics, and a value inside the model's
//! domain is finite. (Command lines: `planners/cli/tests/integration/fuzz_cli.rs`.)

use cc_robot::examples::Snake;
use cc_robot::prelude::*;
use cc_robot::presets;
use cc_robot::statics::{Load, Statics, StaticsModel, StaticsOptions};
use planners::{IkOptions, IkTarget, Solver, solve};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;

/// Numbers that break code: zeros of both signs, subnormals, the ends of f64, NaN and
/// infinities, and ordinary values.
fn extreme() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -3.0..3.0_f64,
        1 => -1000.0..1000.0_f64,
        1 => prop::sample::select(vec![
            0.0, -0.0, 5e-324, -5e-324, f64::MIN_POSITIVE, 1e-300, 1e154, 1e155, 1e300, 1e308, -1e308,
            f64::MAX, f64::MIN, f64::NAN, f64::INFINITY, f64::NEG_INFINITY,
        ]),
    ]
}

fn finite(values: impl IntoIterator<Item = f64>) -> bool {
    values.into_iter().all(f64::is_finite)
}

/// `straight_defined`: false for the literal DH model, which divides 0 by 0 at `phi = 0`.
fn check_model<K: Kinematics>(model: &K, q: &[f64], straight_defined: bool) {
    let straight = model.space().kinds().iter().zip(q).any(|(k, v)| k.role == CoordinateRole::Phi && *v == 0.0);
    let inside = q.len() == model.dof() && model.space().within_limits(q) && (straight_defined || !straight);
    match model.pose(q) {
        Ok(x) => assert!(!inside || x.is_finite(), "{} at {q:?}: {x:?}", model.model_name()),
        Err(e) => assert!(!inside, "{} refused an in-limit q {q:?}: {e}", model.model_name()),
    }
    let mut cols = vec![[0.0; 6]; q.len()];
    if let Ok(x) = model.geometric_jacobian_into(q, &mut cols) {
        assert!(!inside || (x.is_finite() && cols.iter().all(|c| finite(*c))), "Jacobian at {q:?}");
    }
    if let Ok(dl) = model.tendon_shortening(q) {
        assert!(finite(dl.into_iter().flatten()), "tendons at {q:?}");
    }
    if let Ok(j) = model.tendon_jacobian(q) {
        assert!(!inside || finite(j.iter().copied()), "tendon Jacobian at {q:?}");
    }
    if let Ok((x, j)) = model.pose_jacobian(q) {
        assert!(!inside || (x.is_finite() && finite(j.iter().copied())), "pose Jacobian at {q:?}");
    }
    for (section, s) in [(0, 0.5), (1, 1.0), (3, 0.5), (0, f64::NAN), (0, -0.0), (1, 1.5)] {
        if let Ok((p, j)) = model.point_jacobian(q, section, s) {
            assert!(!inside || (finite(p) && finite(j.iter().copied())), "point Jacobian at {q:?}, {section}, {s}");
        }
    }
    let _ = model.check_limits(q);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, rng_seed: RngSeed::Fixed(12), ..ProptestConfig::default() })]

    #[test]
    fn configurations_never_panic_and_in_limit_ones_are_finite(q in prop::collection::vec(extreme(), 0..7)) {
        check_model(&presets::paper_robot(), &q, true);
        check_model(&presets::paper_robot().with_coordinates(Coordinates::BendingVector), &q, true);
        check_model(&Snake, &q, true);
        check_model(&DhModel::exact(&presets::paper_robot()), &q, false);
    }

    #[test]
    fn tendon_shortenings_never_panic(values in prop::collection::vec(extreme(), 0..10), split in 0usize..10) {
        let space = presets::paper_robot().space().clone();
        let (a, b) = values.split_at(split.min(values.len()));
        if let Ok(sol) = space.configuration_from_tendons(&[a.to_vec(), b.to_vec()]) {
            prop_assert!(finite(sol.q.iter().copied()) && sol.residual.is_finite());
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, rng_seed: RngSeed::Fixed(13), ..ProptestConfig::default() })]

    #[test]
    fn pointing_ik_never_panics_and_its_stop_agrees_with_converged(
        target in prop::array::uniform3(extreme()),
        direction in prop::array::uniform3(extreme()),
        solver in prop::sample::select(vec![Solver::Pinv, Solver::Dls, Solver::Qp]),
    ) {
        let robot = presets::paper_robot();
        if let Ok(t) = IkTarget::pointing(target, direction)
            && let Ok(r) = solve(&robot, &t, None, solver, &IkOptions::default())
        {
            prop_assert_eq!(r.converged, r.stop == planners::StopReason::Converged);
            prop_assert!(!r.converged || (r.within_limits() && r.orientation_error <= 1e-9));
            prop_assert!(finite(r.q.iter().copied()));
        }
    }

    #[test]
    fn ik_never_panics_and_converged_means_within_limits(
        target in prop::array::uniform3(extreme()),
        start in prop::option::of(prop::collection::vec(extreme(), 4)),
        solver in prop::sample::select(vec![Solver::Pinv, Solver::Dls, Solver::Qp]),
    ) {
        let robot = presets::paper_robot();
        let options = IkOptions::default();
        if let Ok(r) = solve(&robot, &IkTarget::position(target), start.as_deref(), solver, &options) {
            prop_assert!(finite(r.q.iter().copied()) && r.position_error.is_finite());
            prop_assert!(!r.converged || r.within_limits());
        }
    }

    #[test]
    fn statics_never_panics_and_never_returns_a_non_finite_shape(
        tensions in prop::collection::vec(extreme(), 0..8),
        force in prop::array::uniform3(extreme()),
    ) {
        let statics = Statics::new(&presets::peer_robot()).unwrap();
        let load = Load::tensions(tensions).with_tip_force(force.map(|f| f * 1e-3));
        let options = StaticsOptions { max_load_steps: 8, ..StaticsOptions::default() };
        for model in [StaticsModel::ConstantCurvature, StaticsModel::Cosserat] {
            if let Ok(shape) = statics.solve(&load, model, &options) {
                prop_assert!(shape.disks.iter().all(|d| d.is_finite()) && shape.tip.is_finite());
                prop_assert!(shape.residual <= options.tolerance);
            }
        }
    }
}

/// A robot file assembled from fragments, some of them broken.
fn robot_file() -> impl Strategy<Value = String> {
    let number = prop_oneof![
        extreme().prop_map(|v| format!("{v:?}").replace("inf", "1e999").replace("NaN", "\"nan\"")),
        prop::sample::select(vec!["\"pi / 0\"", "\"1e400\"", "\"30 deg\"", "\"2 * pi\"", "true", "[1, 2]", "\"x\""])
            .prop_map(str::to_owned),
    ];
    let count = prop::sample::select(vec!["3", "4", "0", "2", "1025", "18446744073709551615", "-3", "2.5"]);
    (number.clone(), number.clone(), count, number.clone(), number, any::<bool>()).prop_map(
        |(length, radius, tendons, axis, disks, through)| {
            let routing = if through { "through" } else { "per_section" };
            format!(
                "name = \"fuzz\"\n[[links]]\nkind = \"section\"\nname = \"a\"\nlength = {length}\ntendons = {tendons}\nradius = {radius}\n\
                 [[links]]\nkind = \"offset\"\ntranslation = [0, 0, 1]\naxis = [0, 0, {axis}]\nangle = 0.5\n\
                 [[links]]\nkind = \"section\"\nname = \"b\"\nlength = 100\ntendons = 3\nradius = 5\nrouting = \"{routing}\"\n\
                 youngs_modulus = 1000\npoisson = 0.3\nbackbone_radius = 1\ndisks = {disks}\n"
            )
        },
    )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, rng_seed: RngSeed::Fixed(14), ..ProptestConfig::default() })]

    #[test]
    fn robot_files_load_or_say_why(text in robot_file()) {
        match Chain::from_toml(&text) {
            Ok(chain) => {
                let straight = chain.space().straight();
                prop_assert!(chain.pose(&straight).unwrap().is_finite());
            }
            Err(e) => prop_assert!(!e.to_string().is_empty()),
        }
    }
}
