//! Tendon maps both ways, both routings, and bad input.

use crate::common;

use cc_robot::prelude::*;
use cc_robot::presets;
use common::Rng;
use std::f64::consts::PI;

#[test]
fn round_trips_for_both_routings() {
    let mut rng = Rng(9);
    for robot in [presets::paper_robot(), presets::paper_robot_through_routing()] {
        for _ in 0..100 {
            let q = [rng.uniform(0.0, 1.5), rng.uniform(-3.0, 3.0), rng.uniform(0.0, 1.5), rng.uniform(-3.0, 3.0)];
            let dl = robot.tendon_shortening(&q).unwrap();
            let back = robot.configuration_from_tendons(&dl).unwrap();
            assert!(back.residual < 1e-9);
            let p = robot.position(&q).unwrap();
            let pb = robot.position(&back.q).unwrap();
            assert!((0..3).all(|i| (p[i] - pb[i]).abs() < 1e-9), "{q:?} -> {:?}", back.q);
        }
    }
}

#[test]
fn the_paper_mapping_with_corrected_atan2() {
    // dl_j = R phi cos(delta - sigma_j): phi = sqrt((dl1-dl3)^2 + (dl2-dl4)^2) / (2R),
    // delta = atan2(dl2 - dl4, dl1 - dl3) (paper-notes, erratum to Eq. 8)
    let robot = presets::paper_robot();
    for delta in [-3.0, -1.0, 0.0, 2.0, 3.1] {
        let q = [0.9, delta, 0.0, 0.0];
        let dl = &robot.tendon_shortening(&q).unwrap()[0];
        let phi = ((dl[0] - dl[2]).powi(2) + (dl[1] - dl[3]).powi(2)).sqrt() / (2.0 * 10.0);
        let d = (dl[1] - dl[3]).atan2(dl[0] - dl[2]);
        assert!((phi - 0.9).abs() < 1e-12 && (d - delta).abs() < 1e-12);
        // the inside tendon of the bend is the shortest-lengthened... i.e. the most shortened
        let inside = (0..4).max_by(|a, b| dl[*a].total_cmp(&dl[*b])).unwrap();
        let sigma = inside as f64 * PI / 2.0;
        assert!((delta - sigma).rem_euclid(2.0 * PI).min((sigma - delta).rem_euclid(2.0 * PI)) <= PI / 4.0 + 1e-12);
    }
}

#[test]
fn through_routing_sums_over_proximal_sections() {
    let per = presets::paper_robot();
    let through = presets::paper_robot_through_routing();
    let q = [0.5, 0.3, 0.7, -1.0];
    let (a, b) = (per.tendon_shortening(&q).unwrap(), through.tendon_shortening(&q).unwrap());
    assert_eq!(a[0], b[0]);
    let prox = per.tendon_shortening(&[0.5, 0.3, 0.0, 0.0]).unwrap();
    for j in 0..4 {
        assert!((b[1][j] - (a[1][j] + prox[0][j])).abs() < 1e-12);
    }
}

#[test]
fn extensible_sections_recover_their_length() {
    let t = TendonLayout::evenly_spaced(3, 6.0).unwrap().with_routing(Routing::Through);
    let s1 = Section::new("a", 100.0, t.clone()).unwrap().with_extension(80.0, 120.0).unwrap();
    let s2 = Section::new("b", 100.0, t).unwrap().with_extension(80.0, 120.0).unwrap();
    let robot = Chain::builder("ext").section(s1).section(s2).build().unwrap();
    let q = [0.4, 1.0, 95.0, 0.8, -2.0, 110.0];
    let back = robot.configuration_from_tendons(&robot.tendon_shortening(&q).unwrap()).unwrap();
    assert!(back.residual < 1e-9);
    for i in 0..6 {
        assert!((back.q[i] - q[i]).abs() < 1e-9, "{:?}", back.q);
    }
}

#[test]
fn more_tendons_than_unknowns_report_a_residual() {
    let t = TendonLayout::evenly_spaced(6, 5.0).unwrap();
    let robot = Chain::builder("six").section(Section::new("s", 100.0, t).unwrap()).build().unwrap();
    let mut dl = robot.tendon_shortening(&[0.3, 0.5]).unwrap();
    let exact = robot.configuration_from_tendons(&dl).unwrap();
    assert!(exact.residual < 1e-12);
    dl[0][2] += 1.0;
    let noisy = robot.configuration_from_tendons(&dl).unwrap();
    assert!(noisy.residual > 0.5 && noisy.residual < 1.0);
}

#[test]
fn bad_tendon_input_is_an_error() {
    let robot = presets::paper_robot();
    assert!(robot.configuration_from_tendons(&[vec![0.0; 4]]).is_err());
    assert!(robot.configuration_from_tendons(&[vec![0.0; 3], vec![0.0; 4]]).is_err());
    let e = robot.configuration_from_tendons(&[vec![f64::NAN, 0.0, 0.0, 0.0], vec![0.0; 4]]).unwrap_err();
    assert!(e.to_string().contains("finite"));
    // a tendon cannot be shortened by its whole length (480 mm here; 960 mm when routed through)
    let too_short = robot.configuration_from_tendons(&[vec![480.0, 0.0, 0.0, 0.0], vec![0.0; 4]]).unwrap_err();
    assert!(too_short.to_string().contains("must stay positive"), "{too_short}");
    let through = presets::paper_robot_through_routing();
    assert!(through.configuration_from_tendons(&[vec![0.0; 4], vec![500.0, 0.0, 0.0, 0.0]]).is_ok());
    assert!(through.configuration_from_tendons(&[vec![0.0; 4], vec![960.0, 0.0, 0.0, 0.0]]).is_err());
    assert!(TendonLayout::evenly_spaced(2, 1.0).is_err());
    assert!(TendonLayout::evenly_spaced(4, 0.0).is_err());
    assert!(TendonLayout::evenly_spaced(4, f64::NAN).is_err());
    assert!(Section::new("s", -1.0, TendonLayout::evenly_spaced(4, 1.0).unwrap()).is_err());
}

/// The length of a tendon by walking its path: the point at radius `R` and the tendon's
/// angle in every cross-section frame along the backbone (a fine polyline), independent of
/// the affine tendon rows.
fn walked_length(robot: &Chain, q: &[f64], section: usize, tendon: usize) -> f64 {
    let steps = 4000;
    let target = robot.sections().nth(section).unwrap();
    let (radius, sigma) = (target.tendons.radius, target.tendons.angles[tendon]);
    // the tendon's angle in each link's frame, walking back from its section
    let mut angle_in = vec![0.0; robot.links().len()];
    let mut angle = sigma;
    let mut index = robot.links().iter().filter(|l| matches!(l, Link::Section(_))).count();
    for (k, link) in robot.links().iter().enumerate().rev() {
        match link {
            Link::Section(_) => {
                index -= 1;
                angle_in[k] = angle;
            }
            Link::Offset(o) => {
                if index <= section {
                    let r = o.real;
                    angle += 2.0 * r.z.atan2(r.w);
                }
            }
            Link::Joint(_) => {} // no tendon crosses a joint
        }
    }
    let mut x = *robot.base();
    let mut at = 0;
    let mut length = 0.0;
    let mut previous: Option<[f64; 3]> = None;
    let mut index = 0;
    for (k, link) in robot.links().iter().enumerate() {
        match link {
            Link::Section(s) => {
                let qs = &q[at..at + s.dof()];
                if index <= section && (index == section || target.tendons.routing == Routing::Through) {
                    let (sa, ca) = angle_in[k].sin_cos();
                    for i in 0..=steps {
                        let frame = x * s.partial_pose(qs, i as f64 / steps as f64).unwrap();
                        let p = frame.transform_point([radius * ca, radius * sa, 0.0]);
                        if let Some(prev) = previous {
                            length += (0..3).map(|c| (p[c] - prev[c]).powi(2)).sum::<f64>().sqrt();
                        }
                        previous = Some(p);
                    }
                }
                x = x * s.pose(qs).unwrap();
                at += s.dof();
                index += 1;
            }
            Link::Offset(o) => x = x * *o,
            Link::Joint(j) => {
                x = x * j.pose(q[at]);
                at += 1;
            }
        }
    }
    length
}

#[test]
fn through_routing_across_a_turning_offset_matches_the_walked_tendon() {
    let proximal = Section::new("proximal", 300.0, TendonLayout::evenly_spaced(4, 9.0).unwrap()).unwrap();
    let distal = Section::new(
        "distal",
        120.0,
        TendonLayout::new(vec![0.0, 2.0 * PI / 3.0, 4.0 * PI / 3.0], 6.0).unwrap().with_routing(Routing::Through),
    )
    .unwrap();
    let turn =
        DualQuaternion::from_rotation_translation(Quaternion::from_axis_angle([0.0, 0.0, 1.0], 0.5), [0.0, 0.0, 20.0]);
    let robot = Chain::builder("turned").section(proximal).offset(turn).section(distal).build().unwrap();
    let mut rng = Rng(4);
    for _ in 0..5 {
        let q = [rng.uniform(0.1, 1.5), rng.uniform(-PI, PI), rng.uniform(0.1, 1.5), rng.uniform(-PI, PI)];
        let dl = robot.tendon_shortening(&q).unwrap();
        for (section, rest) in [(0, 300.0), (1, 300.0 + 20.0 + 120.0)] {
            for (tendon, shortening) in dl[section].iter().enumerate() {
                let walked = rest - walked_length(&robot, &q, section, tendon);
                assert!(
                    (walked - shortening).abs() < 1e-4,
                    "section {section} tendon {tendon}: {walked} vs {shortening}"
                );
            }
        }
        // ignoring the turn would be wrong by millimetres: the test can fail
        let unturned = Chain::builder("unturned")
            .section(robot.sections().next().unwrap().clone())
            .offset(DualQuaternion::from_translation([0.0, 0.0, 20.0]))
            .section(robot.sections().nth(1).unwrap().clone())
            .build()
            .unwrap();
        let wrong = unturned.tendon_shortening(&q).unwrap();
        assert!((0..3).any(|j| (wrong[1][j] - dl[1][j]).abs() > 0.1));
    }
}

#[test]
fn the_inverse_map_is_solved_section_by_section_and_equals_the_whole_system() {
    use cc_robot::{Routing, Section, TendonLayout};
    // per-section routing; through routing with a turned spacer; through with every section
    // extensible: the structured O(n) solve against the dense least squares of the whole system
    let layout = |routing| TendonLayout::new(vec![0.1, 2.0, 4.2, 5.0], 7.0).unwrap().with_routing(routing);
    let build = |routing: Routing, extensible: bool, turned: bool| {
        let mut b = Chain::builder("blocks");
        for k in 0..6 {
            let mut s = Section::new(
                format!("s{k}"),
                100.0 + 10.0 * k as f64,
                layout(if k == 0 { Routing::PerSection } else { routing }),
            )
            .unwrap();
            if extensible {
                s = s.with_extension(50.0, 200.0).unwrap();
            }
            b = b.section(s);
            if turned && k == 2 {
                let turn = dq_core::Quaternion::from_axis_angle([0.0, 0.0, 1.0], 0.7);
                b = b.offset(dq_core::DualQuaternion::from_rotation_translation(turn, [0.0, 0.0, 5.0]));
            }
        }
        b.build().unwrap()
    };
    for (routing, extensible, turned) in [
        (Routing::PerSection, false, false),
        (Routing::PerSection, true, true),
        (Routing::Through, false, true),
        (Routing::Through, true, true),
    ] {
        let robot = build(routing, extensible, turned);
        let space = robot.space();
        let q: Vec<f64> = space
            .kinds()
            .iter()
            .enumerate()
            .map(|(i, k)| match k.role {
                CoordinateRole::Length => 120.0 + i as f64,
                _ => 0.1 + 0.05 * i as f64,
            })
            .collect();
        let dl = space.tendon_shortening(&q).unwrap();
        let back = space.configuration_from_tendons(&dl).unwrap();
        assert!(back.residual < 1e-9, "{routing:?} {extensible} {turned}: residual {}", back.residual);
        for (a, b) in back.q.iter().zip(&q) {
            assert!((a - b).abs() < 1e-9 * (1.0 + b.abs()), "{routing:?} {extensible} {turned}: {:?} vs {q:?}", back.q);
        }
        // inconsistent input: the same residual as the least squares of the whole system
        let mut noisy = dl.clone();
        noisy[3][1] += 0.5;
        noisy[5][0] -= 0.2;
        let fit = space.configuration_from_tendons(&noisy).unwrap();
        let refit = space.tendon_shortening(&fit.q).unwrap();
        let misfit: f64 =
            refit.iter().flatten().zip(noisy.iter().flatten()).map(|(a, b)| (a - b).powi(2)).sum::<f64>().sqrt();
        assert!((misfit - fit.residual).abs() < 1e-9, "{misfit} vs {}", fit.residual);
        assert!(fit.residual > 0.1 && fit.residual < 0.55);
    }
}

/// A tendon may lengthen by more than its section's rest length (a short section bent far
/// away from it): the inverse of the forward map's image is the configuration again, up to
/// the largest bend; beyond every bend the limits allow it is refused with the bound.
#[test]
fn a_short_section_bent_far_round_trips() {
    // three tendons at 1 mm: bent away from the first, it lengthens by r phi (up to pi mm)
    // while the others shorten by r phi / 2
    let section =
        Section::new("short", 2.5, TendonLayout::evenly_spaced(3, 1.0).unwrap()).unwrap().with_max_bending(PI).unwrap();
    let robot = Chain::builder("short").section(section).build().unwrap();
    for q in [[3.0, PI - 0.01], [2.8, PI - 0.2], [3.1, 2.95]] {
        let dl = robot.tendon_shortening(&q).unwrap();
        assert!(dl[0].iter().any(|d| *d < -2.5), "a tendon lengthened past the rest length: {dl:?}");
        let back = robot.space().configuration_from_tendons(&dl).unwrap();
        assert!(back.residual < 1e-9, "{back:?}");
        assert!(
            (back.q[0] - q[0]).abs() < 1e-9 && (cc_robot::wrap_angle(back.q[1] - q[1])).abs() < 1e-9,
            "{q:?} -> {back:?}"
        );
    }
    let e = robot.space().configuration_from_tendons(&[vec![-4.0, 1.0, 1.0]]).unwrap_err();
    assert!(e.to_string().contains("more than any bend within the limits allows"), "{e}");
}

#[test]
fn the_inverse_map_returns_every_coordinate_and_names_the_ones_tendons_do_not_set() {
    let catheter = cc_robot::presets::catheter();
    let q = [120.0, 0.7, 0.4, 0.3, 0.2, -1.1];
    let back = catheter.configuration_from_tendons(&catheter.tendon_shortening(&q).unwrap()).unwrap();
    assert_eq!(back.q.len(), catheter.dof());
    assert_eq!(back.undetermined, [0, 1]); // insertion and roll
    assert_eq!(back.q[..2], catheter.straight_configuration()[..2]);
    assert!(back.q[2..].iter().zip(&q[2..]).all(|(a, b)| (a - b).abs() < 1e-9), "{:?}", back.q);
    let paper = cc_robot::presets::paper_robot();
    assert!(
        paper
            .configuration_from_tendons(&paper.tendon_shortening(&[0.3, 0.2, 0.1, -1.0]).unwrap())
            .unwrap()
            .undetermined
            .is_empty()
    );
}
