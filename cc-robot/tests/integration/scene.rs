//! Scenes: distances against independent formulas, their Jacobians against forward AD
//! through the generic clearance and against finite differences, the sampling bound, and
//! scene files' errors with their lines.

use crate::common;

use cc_robot::{Chain, Kinematics, Obstacle, SamplePoint, Scene, presets};
use common::Rng;
use dq_core::{DualVec, Scalar};

/// A configuration inside the box limits (and every other limit), drawn from `rng`.
fn random_q(robot: &Chain, rng: &mut Rng) -> Vec<f64> {
    let space = robot.space();
    loop {
        let q: Vec<f64> = space.limits().iter().map(|[lo, hi]| rng.uniform(*lo, *hi)).collect();
        if space.violation(&q).is_none() {
            return q;
        }
    }
}

fn with_tool() -> Chain {
    let mut spec = presets::paper_robot().spec().clone();
    spec.tool = cc_robot::description::PoseSpec::translation([5.0, 0.0, 30.0]);
    Chain::from_spec(spec).unwrap()
}

fn mixed_scene() -> Scene {
    Scene::new(
        vec![
            Obstacle::sphere([250.0, 100.0, 600.0], 60.0).unwrap(),
            Obstacle::half_space([0.0, 0.0, 1100.0], [0.1, 0.0, -1.0]).unwrap(),
            Obstacle::capsule([-300.0, -300.0, 300.0], [300.0, -300.0, 900.0], 40.0).unwrap(),
            Obstacle::port([0.0, 0.0, 300.0], [0.0, 0.0, 1.0], 40.0).unwrap(),
        ],
        2.0,
    )
    .unwrap()
}

/// `d distance / d q` of every pair by forward AD through the generic `Scene::distances`.
fn ad_rows<const N: usize>(scene: &Scene, robot: &Chain, q: &[f64]) -> Vec<(cc_robot::PairDistance<f64>, Vec<f64>)> {
    let qd: Vec<DualVec<f64, N>> = q.iter().enumerate().map(|(i, v)| DualVec::seeded(*v, i)).collect();
    scene
        .distances(robot, &qd)
        .unwrap()
        .into_iter()
        .map(|p| {
            (
                cc_robot::PairDistance { obstacle: p.obstacle, point: p.point, distance: p.distance.re() },
                p.distance.eps.to_vec(),
            )
        })
        .collect()
}

fn rows_match_ad<const N: usize>(robot: &Chain, scene: &Scene, seed: u64) -> usize {
    let mut rng = Rng(seed);
    let mut compared = 0;
    for _ in 0..40 {
        let q = random_q(robot, &mut rng);
        assert_eq!(q.len(), N);
        let ad = ad_rows::<N>(scene, robot, &q);
        let fast = scene.distance_jacobians(robot, &q, f64::INFINITY).unwrap();
        assert_eq!(ad.len(), fast.len(), "every pair has a row when nothing is out of influence");
        for ((pair, grad), row) in ad.iter().zip(&fast) {
            assert_eq!(pair.obstacle, row.pair.obstacle);
            assert_eq!(pair.point, row.pair.point);
            assert!((pair.distance - row.pair.distance).abs() < 1e-9, "{pair:?} vs {:?}", row.pair);
            let scale = 1.0 + grad.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            for (a, b) in grad.iter().zip(&row.gradient) {
                assert!((a - b).abs() < 1e-9 * scale, "{:?}: AD {grad:?} vs rows {:?}", pair.point, row.gradient);
            }
            compared += 1;
        }
    }
    compared
}

#[test]
fn distance_jacobians_equal_forward_ad_through_the_generic_clearance() {
    let scene = mixed_scene();
    let crossings = |robot: &Chain| {
        let mut rng = Rng(7);
        (0..40)
            .map(|_| random_q(robot, &mut rng))
            .filter(|q| {
                scene.clearance(robot, q).unwrap().pairs.iter().any(|p| matches!(p.point, SamplePoint::Crossing { .. }))
            })
            .count()
    };
    assert!(rows_match_ad::<4>(&presets::paper_robot(), &scene, 1) > 1000);
    assert!(rows_match_ad::<4>(&with_tool(), &scene, 2) > 1000);
    assert!(rows_match_ad::<6>(&presets::catheter(), &scene, 3) > 1000);
    // the port's crossing rows were among them
    assert!(crossings(&presets::paper_robot()) > 0);
}

#[test]
fn the_tool_tip_is_a_sample_point_where_the_tool_is_not_the_identity() {
    let scene = mixed_scene();
    let tool = scene.clearance(&with_tool(), &[0.0; 4]).unwrap();
    assert!(tool.pairs.iter().any(|p| p.point == SamplePoint::Tool { section: 1 }));
    let plain = scene.clearance(&presets::paper_robot(), &[0.0; 4]).unwrap();
    assert!(plain.pairs.iter().all(|p| !matches!(p.point, SamplePoint::Tool { .. })));
    // the tool tip at (5, 0, 990) is 110 mm under the tilted wall
    let wall = tool.pairs.iter().find(|p| p.obstacle == 1 && matches!(p.point, SamplePoint::Tool { .. })).unwrap();
    let n = [0.1, 0.0, -1.0].map(|c: f64| c / 1.01_f64.sqrt());
    let expected = n[0] * 5.0 + n[2] * (990.0 - 1100.0);
    assert!((wall.distance - expected).abs() < 1e-9, "{} vs {expected}", wall.distance);
}

#[test]
fn distances_match_independent_formulas_and_their_gradients_finite_differences() {
    let mut rng = Rng(11);
    let obstacles = mixed_scene().obstacles().to_vec();
    for _ in 0..2000 {
        let p = [rng.uniform(-400.0, 400.0), rng.uniform(-400.0, 400.0), rng.uniform(0.0, 1200.0)];
        for o in &obstacles {
            let d = o.signed_distance(p);
            // independent: the capsule and the port by dense search over their surfaces' cores
            let brute = match *o {
                Obstacle::Sphere { center, radius } => dq_core::vec3::distance(p, center) - radius,
                Obstacle::HalfSpace { point, normal } => dq_core::vec3::dot(dq_core::vec3::sub(p, point), normal),
                Obstacle::Capsule { from, to, radius } => {
                    (0..=20000)
                        .map(|k| {
                            let t = k as f64 / 20000.0;
                            dq_core::vec3::distance(p, std::array::from_fn(|i| from[i] + t * (to[i] - from[i])))
                        })
                        .fold(f64::INFINITY, f64::min)
                        - radius
                }
                Obstacle::Port { center, normal, radius } => {
                    // the wall z = 300 outside r = 40: nearest point on the plane or the rim
                    assert_eq!(normal, [0.0, 0.0, 1.0]);
                    let r = (p[0] - center[0]).hypot(p[1] - center[1]);
                    let h = p[2] - center[2];
                    if r >= radius { h.abs() } else { h.hypot(radius - r) }
                }
            };
            let tol = if matches!(o, Obstacle::Capsule { .. }) { 1e-3 } else { 1e-9 };
            assert!((d - brute).abs() < tol, "{o:?} at {p:?}: {d} vs {brute}");
            // gradient by AD against central differences
            let (_, g) = dq_core::gradient(|x| o.signed_distance(x), p);
            for i in 0..3 {
                let h = 1e-5;
                let (mut a, mut b) = (p, p);
                a[i] += h;
                b[i] -= h;
                let fd = (o.signed_distance(a) - o.signed_distance(b)) / (2.0 * h);
                assert!((fd - g[i]).abs() < 1e-5, "{o:?} at {p:?}: d/dx{i} {} vs {fd}", g[i]);
            }
        }
    }
}

#[test]
fn the_default_sampling_is_within_a_tenth_of_a_millimetre_of_the_continuous_clearance() {
    let scene = mixed_scene();
    for robot in [presets::paper_robot(), presets::catheter()] {
        let n = scene.sample_count(&robot);
        assert!(scene.sampling_error(&robot, n) <= 0.1);
        let dense = mixed_scene().with_points_per_section(1000).unwrap();
        let mut rng = Rng(5);
        let mut worst = 0.0_f64;
        for _ in 0..200 {
            let q = random_q(&robot, &mut rng);
            let sampled = scene.clearance(&robot, &q).unwrap().per_obstacle(4);
            let fine = dense.clearance(&robot, &q).unwrap().per_obstacle(4);
            for (k, (s, f)) in sampled.iter().zip(&fine).enumerate() {
                // the bound's premise: the true clearance keeps the margin (the distance's
                // curvature near a rim is 1 / distance)
                if *f >= scene.margin() {
                    // outside a ball, a wall or a capsule, sampling can only miss the minimum;
                    // a port's crossing of a chord may err either way
                    assert!(k == 3 || *s >= f - 1e-3, "{s} vs {f}"); // (the dense samples miss by < 4e-4)
                    worst = worst.max((s - f).abs());
                }
            }
        }
        assert!(worst <= 0.1, "{}: sampled clearance {worst} mm above the dense one with {n} points", robot.name());
        println!("{}: {n} points per section, worst gap {worst:.4} mm", robot.name());
    }
}

#[test]
fn scene_files_say_what_is_wrong_and_on_which_line() {
    let ok = "margin = 2.0\npoints_per_section = 20\n[[obstacles]]\nkind = \"sphere\"\ncenter = [0, 0, 500]\nradius = 30\n\
              [[obstacles]]\nkind = \"half_space\"\npoint = [0, 0, 0]\nnormal = [0, 0, 2]\n\
              [[obstacles]]\nkind = \"capsule\"\nfrom = [0, 0, 0]\nto = [1, 0, 0]\nradius = 1\n\
              [[obstacles]]\nkind = \"port\"\ncenter = [0, 0, 100]\nnormal = [0, 0, 1]\nradius = 10\n";
    let scene = Scene::from_toml(ok).unwrap();
    assert_eq!(scene.obstacles().len(), 4);
    assert_eq!(scene.obstacles()[1], Obstacle::half_space([0.0; 3], [0.0, 0.0, 1.0]).unwrap());
    assert_eq!(scene.points_per_section(), Some(20));
    let cases = [
        (
            "margin = 1\n[[obstacles]]\nkind = 'sphere'\ncenter = [0, 0, 0]\nradius = -3",
            "scene:5: obstacles[0].radius: must be a non-negative number of mm, got -3",
        ),
        (
            "margin = 1\n[[obstacles]]\nkind = 'half_space'\npoint = [0, 0, 0]\nnormal = [0, 0, 0]",
            "scene:5: obstacles[0].normal: must be a finite, non-zero vector, got [0.0, 0.0, 0.0]",
        ),
        (
            "margin = 1\n[[obstacles]]\nkind = 'sphere'\ncenter = [0, nan, 0]\nradius = 3",
            "scene:4: obstacles[0].center: must be three finite numbers of mm, got [0.0, NaN, 0.0]",
        ),
        (
            "margin = 1\n[[obstacles]]\nkind = 'sphere'\ncenter = [0, 0, 0]\nradius = inf",
            "scene:5: obstacles[0].radius: must be a non-negative number of mm, got inf",
        ),
        (
            "margin = 1\n\n[[obstacles]]\nkind = 'box'",
            "scene:4: obstacles[0].kind: unknown kind; one of sphere, half_space, capsule, port",
        ),
        (
            "margin = 1\n[[obstacles]]\nkind = 'sphere'\ncentre = [0, 0, 0]\nradius = 3",
            "scene:4: obstacles[0].centre: is not a key of a sphere; its keys are center, radius",
        ),
        (
            "margin = 1\n[[obstacles]]\nkind = 'port'\ncenter = [0, 0, 0]\nnormal = [0, 0, 1]",
            "scene:2: obstacles[0].radius: missing (a port needs center, normal, radius)",
        ),
        (
            "[[obstacles]]\nkind = 'sphere'\ncenter = [0, 0, 0]\nradius = 3",
            "scene:1: margin: missing: the mm every backbone point keeps from the obstacles",
        ),
        ("margin = 1", "scene:1: obstacles: a scene needs at least one [[obstacles]] table"),
        (
            "margin = 1\npoints_per_section = 1\n[[obstacles]]\nkind = 'sphere'\ncenter = [0, 0, 0]\nradius = 3",
            "scene:2: points_per_section: must be 2 to 1000 points (both ends of a section), got 1",
        ),
        (
            "margin = 'two'\n[[obstacles]]\nkind = 'sphere'\ncenter = [0, 0, 0]\nradius = 3",
            "scene:1: margin: must be a number (mm)",
        ),
        (
            "margin = 1\n[[obstacles]]\nkind = 'sphere'\ncenter = [0, 0]\nradius = 3",
            "scene:4: obstacles[0].center: must be [x, y, z] in mm",
        ),
        (
            "margin = 1\nobstacle = 3",
            "scene:2: obstacle: is not a key of a scene; its keys are margin, points_per_section, obstacles",
        ),
    ];
    for (text, message) in cases {
        assert_eq!(Scene::from_toml(text).unwrap_err().to_string(), message, "{text}");
    }
    let dir = std::env::temp_dir().join(format!("scene-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.toml");
    std::fs::write(&path, cases[0].0).unwrap();
    let e = Scene::from_file(&path).unwrap_err().to_string();
    assert!(e.starts_with(&format!("{}:5: ", path.display())), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_coarse_first_paths_find_every_pair_the_full_sampling_finds() {
    let mut rng = Rng(21);
    let robots = [presets::paper_robot(), with_tool(), presets::catheter()];
    let (mut kept, mut broken) = (0, 0);
    for robot in &robots {
        for _ in 0..150 {
            let q = random_q(robot, &mut rng);
            let margin = rng.uniform(0.0, 15.0);
            let scene = Scene::new(mixed_scene().obstacles().to_vec(), margin).unwrap();
            let full = scene.clearance(robot, &q).unwrap();
            let fast = scene.keeps_margin(robot, &q).unwrap();
            assert_eq!(fast, full.keeps_margin(&scene), "{q:?} margin {margin}");
            if fast {
                kept += 1
            } else {
                broken += 1
            }
            let within = rng.uniform(0.0, 200.0);
            let rows = scene.distance_jacobians(robot, &q, within).unwrap();
            let expected: Vec<_> = full.pairs.iter().filter(|p| p.distance < within).collect();
            assert_eq!(rows.len(), expected.len(), "within {within}");
            for (r, e) in rows.iter().zip(&expected) {
                assert_eq!((r.pair.obstacle, r.pair.point), (e.obstacle, e.point));
                assert_eq!(r.pair.distance, e.distance);
            }
            let minima = scene.distance_jacobians_at_minima(robot, &q, within).unwrap();
            assert!(minima.iter().all(|m| rows.contains(m)));
            // each obstacle's nearest pair below `within` is among the minima
            for k in 0..4 {
                if let Some(best) =
                    expected.iter().filter(|p| p.obstacle == k).min_by(|a, b| a.distance.total_cmp(&b.distance))
                {
                    assert!(minima.iter().any(|m| m.pair.obstacle == k && m.pair.distance == best.distance));
                }
            }
        }
    }
    assert!(kept > 50 && broken > 50, "both answers were tested: {kept} kept, {broken} broken");
}

#[test]
fn the_coarse_first_nearest_pair_is_the_full_samplings() {
    let mut rng = Rng(31);
    for robot in [presets::paper_robot(), with_tool(), presets::catheter()] {
        for _ in 0..200 {
            let q = random_q(&robot, &mut rng);
            let scene = mixed_scene();
            assert_eq!(scene.nearest(&robot, &q).unwrap(), scene.clearance(&robot, &q).unwrap().nearest, "{q:?}");
        }
    }
}

#[test]
fn points_at_are_the_translations_of_frames_at() {
    let mut rng = Rng(41);
    for robot in [presets::paper_robot(), with_tool(), presets::catheter(), presets::lwr4_tdcr()] {
        let at = robot.backbone_points(17, None).unwrap();
        for _ in 0..50 {
            let q = random_q(&robot, &mut rng);
            let points = robot.points_at(&q, &at).unwrap();
            let frames = robot.frames_at(&q, &at).unwrap();
            for (p, f) in points.iter().zip(&frames) {
                let t = f.pose.translation();
                assert!(p.iter().zip(t).all(|(a, b)| (a - b).abs() < 1e-9), "{p:?} vs {t:?}");
            }
        }
    }
}

#[test]
fn a_scene_on_a_robot_without_sections_says_the_real_cause() {
    let scene = Scene::new(vec![Obstacle::sphere([0.0, 0.0, 500.0], 30.0).unwrap()], 2.0).unwrap();
    let arm = cc_robot::presets::kuka_lwr4();
    for e in [scene.clearance(&arm, &[0.0; 7]).unwrap_err(), scene.nearest(&arm, &[0.0; 7]).unwrap_err()] {
        assert!(e.to_string().contains("the robot has no section"), "{e}");
    }
    let empty = Scene::new(vec![], 2.0);
    if let Ok(empty) = empty {
        assert!(
            empty
                .clearance(&cc_robot::presets::paper_robot(), &[0.0; 4])
                .unwrap_err()
                .to_string()
                .contains("has no obstacle")
        );
    }
}
