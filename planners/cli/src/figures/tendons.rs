//! The tendon chapter's figure: the base disc seen from above, the bending direction at
//! `delta`, and each tendon's lever arm `R cos(delta - sigma_j)` to the neutral axis, labelled
//! with the shortening the library computes.

use cc_robot::{Chain, Kinematics, RobotError};

use super::{DELTA, PHI, RADIUS, Svg, section, sub};

/// The base disc of one section at `(phi, delta) = (1, 0.6)`: the tendons at `sigma_j` on
/// radius `R`, the bending direction, the neutral axis across it, and every tendon's lever
/// arm with its shortening `Δl_j` (mm, from `Chain::tendon_shortening`).
///
/// ```
/// let svg = ccrobot::figures::tendons_svg().unwrap();
/// assert!(svg.contains("neutral axis") && svg.contains("mm"));
/// ```
pub fn tendons_svg() -> Result<String, RobotError> {
    let robot = Chain::builder("one section").section(section()?).build()?;
    let shortening = robot.space().tendon_shortening(&[PHI, DELTA])?;
    let angles = robot.sections().next().map(|s| s.tendons.angles.clone()).unwrap_or_default();
    let mut svg = Svg::new(880.0, 520.0);
    let (cx, cy, scale) = (380.0, 270.0, 4.0);
    let px = |x: f64, y: f64| (cx + scale * x, cy - scale * y);
    let (sd, cd) = DELTA.sin_cos();
    svg.text(
        (20.0, 30.0),
        &format!("the base disc from above: why tendon j shortens by R φ cos(δ − {})", sub("σ", "j")),
        r#"font-size="16" font-weight="bold""#,
    );
    svg.circle((cx, cy), scale * RADIUS, r##"fill="#f4f4f4" stroke="black""##);
    // the neutral axis: the backbone's line across the bending plane (tendons on it keep their length)
    let reach = 1.35 * RADIUS;
    svg.line(px(sd * reach, -cd * reach), px(-sd * reach, cd * reach), r#"stroke="gray" stroke-dasharray="6,4""#);
    svg.text(px(-sd * reach - 4.0, cd * reach + 2.0), "neutral axis", r#"font-size="13" fill="gray""#);
    svg.arrow((cx, cy), px(cd * reach, sd * reach), "#c0392b", "bending direction");
    svg.arrow((cx, cy), px(0.5 * RADIUS, 0.0), "black", "");
    svg.text(px(0.5 * RADIUS - 2.0, -4.5), "x", r#"font-size="14""#);
    let delta_arc: Vec<(f64, f64)> =
        (0..=20).map(|k| (DELTA * f64::from(k) / 20.0).sin_cos()).map(|(s, c)| px(12.0 * c, 12.0 * s)).collect();
    svg.polyline(&delta_arc, r#"stroke="black""#);
    svg.text(px(13.5, 3.0), "δ", r#"font-size="14""#);
    let values = shortening.first().cloned().unwrap_or_default();
    for (j, (sigma, dl)) in angles.iter().zip(&values).enumerate() {
        let (s, c) = sigma.sin_cos();
        let hole = (RADIUS * c, RADIUS * s);
        // the foot of the lever arm on the bending direction
        let arm = RADIUS * (DELTA - sigma).cos();
        let foot = (arm * cd, arm * sd);
        svg.line(px(hole.0, hole.1), px(foot.0, foot.1), r##"stroke="#2980b9" stroke-dasharray="3,3""##);
        svg.line((cx, cy), px(foot.0, foot.1), r##"stroke="#2980b9" stroke-width="3""##);
        svg.circle(px(hole.0, hole.1), 7.0, r##"fill="#2980b9""##);
        let name = format!(
            "{} = {:.0}°: Δ{} = {dl:.2} mm",
            sub("σ", &(j + 1).to_string()),
            sigma.to_degrees(),
            sub("l", &(j + 1).to_string())
        );
        let anchor = if c < -0.1 { "end" } else { "start" };
        let lift = if s < 0.0 { 8.0 * s } else { 4.0 * s };
        let at = px(hole.0 + 4.0 * c.signum() * f64::from(u8::from(c.abs() > 0.1)), hole.1 + lift + 2.5);
        svg.text(at, &name, &format!(r#"font-size="13" text-anchor="{anchor}""#));
    }
    svg.text((600.0, 430.0), &format!("lever arm R cos(δ − {}) (blue)", sub("σ", "j")), r#"font-size="13""#);
    svg.text((600.0, 452.0), &format!("Δ{} = φ × lever arm", sub("l", "j")), r#"font-size="13""#);
    svg.text((600.0, 474.0), &format!("here φ = {PHI}, δ = {DELTA}, R = {RADIUS} mm"), r#"font-size="12" fill="gray""#);
    svg.text((600.0, 494.0), "(positive: shorter; negative: longer)", r#"font-size="12" fill="gray""#);
    Ok(svg.finish())
}
