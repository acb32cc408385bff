//! Tendon maps both ways, both routings, and bad input.

mod common;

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
