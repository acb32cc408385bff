//! The statics chapter's figure: the peer robot bent by the library's constant-curvature
//! statics under two tendon tensions and a tip force, with its disks, the tendons' routes
//! (a proximal tendon ends at its section's last disk, a through-routed one runs on to the
//! tip) and the loads as arrows.

use cc_robot::statics::{Load, Statics, StaticsModel, StaticsOptions};
use cc_robot::{Routing, presets};

use super::{Svg, sub};
use crate::AppError;
use crate::statics_plot::TIP_FORCE_CASE;

/// The peer robot under [`TIP_FORCE_CASE`] (projection on y-z), as the `cc` model solves it:
/// disks drawn across the backbone, every tendon through its holes (tensioned ones red),
/// the tensions pulling at the base and the tip force at the tip.
///
/// ```
/// let svg = ccrobot::figures::statics_svg().unwrap();
/// assert!(svg.contains("disk") && svg.contains("through"));
/// ```
pub fn statics_svg() -> Result<String, AppError> {
    let robot = presets::peer_robot();
    let statics = Statics::new(&robot)?;
    let (tensions, force) = TIP_FORCE_CASE;
    let load = Load::tensions(tensions.to_vec()).with_tip_force(force);
    let shape = statics.solve(&load, StaticsModel::ConstantCurvature, &StaticsOptions::default())?;
    let mut svg = Svg::new(820.0, 640.0);
    let (scale, ox, oy) = (1.25, 330.0, 580.0);
    let px = |p: [f64; 3]| (ox + scale * p[1], oy - scale * p[2]);
    svg.text(
        (20.0, 30.0),
        "the peer robot under tendon tensions and a tip force (cc statics, y-z projection)",
        r#"font-size="16" font-weight="bold""#,
    );
    // the base plate
    svg.line((ox - 60.0, oy), (ox + 60.0, oy), r#"stroke="black" stroke-width="3""#);
    for k in 0..8 {
        let x = ox - 56.0 + 15.0 * f64::from(k);
        svg.line((x, oy), (x - 10.0, oy + 10.0), r#"stroke="black""#);
    }
    // tendons: through their holes from the base disk to the last disk of their section
    let mut first_disk = 1;
    let mut tendon = 0;
    let mut labels = Vec::new();
    for (k, s) in robot.sections().enumerate() {
        let last = first_disk + s.mechanics.map_or(0, |m| m.disks) - 1;
        for sigma in &s.tendons.angles {
            let (sn, c) = sigma.sin_cos();
            let hole = [s.tendons.radius * c, s.tendons.radius * sn, 0.0];
            let route: Vec<(f64, f64)> = shape.disks[..=last].iter().map(|d| px(d.transform_point(hole))).collect();
            let t = tensions[tendon];
            let style = match (t > 0.0, s.tendons.routing) {
                (true, _) => r##"stroke="#c0392b" stroke-width="2.5""##,
                (false, Routing::Through) => r##"stroke="#7f8c8d" stroke-dasharray="5,3""##,
                (false, Routing::PerSection) => r##"stroke="#7f8c8d""##,
            };
            svg.polyline(&route, style);
            if t > 0.0 {
                // the tension pulls the tendon down at the base (the actuator is below it)
                let at = route[0];
                svg.arrow((at.0, at.1 + 6.0), (at.0, at.1 + 50.0), "#c0392b", "");
                labels.push((
                    at,
                    format!(
                        "{} = {t} N (section {}, σ = {:.0}°)",
                        sub("T", &(tendon + 1).to_string()),
                        k + 1,
                        sigma.to_degrees()
                    ),
                ));
                let end = route[route.len() - 1];
                svg.circle(end, 4.0, r##"fill="#c0392b""##);
            }
            tendon += 1;
        }
        first_disk = last + 1;
    }
    for (i, (at, text)) in labels.iter().enumerate() {
        let y = oy + 22.0 + 18.0 * i as f64;
        svg.line((at.0, at.1 + 30.0), (ox + 90.0, y - 4.0), r#"stroke="gray" stroke-width="0.5""#);
        svg.text((ox + 94.0, y), text, r##"fill="#c0392b" font-size="13""##);
    }
    // the backbone and the disks across it
    let backbone: Vec<(f64, f64)> = shape.disk_positions().into_iter().map(px).collect();
    svg.polyline(&backbone, r#"stroke="black" stroke-width="3""#);
    for d in &shape.disks[1..] {
        let (a, b) = (px(d.transform_point([0.0, -14.0, 0.0])), px(d.transform_point([0.0, 14.0, 0.0])));
        svg.line(a, b, r##"stroke="#34495e" stroke-width="4""##);
    }
    // the tip force
    let tip = px(shape.tip_position());
    let (fy, fz) = (force[1], force[2]);
    let n = fy.hypot(fz).max(1e-12);
    svg.arrow(tip, (tip.0 + 70.0 * fy / n, tip.1 - 70.0 * fz / n), "#8e44ad", "");
    svg.text(
        (tip.0 + 70.0 * fy / n - 10.0, tip.1 - 70.0 * fz / n - 10.0),
        &format!("tip force F = ({}, {}, {}) N", force[0], force[1], force[2]),
        r##"fill="#8e44ad" font-size="13" text-anchor="middle""##,
    );
    let mid = backbone[5];
    svg.text((mid.0 + 22.0, mid.1), "disk (10 per section, 20 mm apart)", r##"fill="#34495e" font-size="13""##);
    let legend = [
        (r##"stroke="#c0392b" stroke-width="2.5""##, "tensioned tendon (dot: where it is fixed)"),
        (r##"stroke="#7f8c8d""##, "section 1's tendons: end at its last disk"),
        (r##"stroke="#7f8c8d" stroke-dasharray="5,3""##, "section 2's tendons: routed through section 1"),
        (r#"stroke="black" stroke-width="3""#, "backbone (a NiTi rod, 200 mm per section)"),
    ];
    for (i, (style, text)) in legend.iter().enumerate() {
        let y = 70.0 + 22.0 * i as f64;
        svg.line((500.0, y - 4.0), (530.0, y - 4.0), style);
        svg.text((538.0, y), text, r#"font-size="12""#);
    }
    Ok(svg.finish())
}
