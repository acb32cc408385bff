//! The book's figures of the geometry, drawn from the model itself (so they cannot drift
//! from the code): one section with its frames, bending plane, angles and tendons, the
//! tendon shortenings on the base disc, a chain with a turned spacer, and the statics robot
//! with its disks, routing and loads. Plain SVG, written by the test
//! `the_book_figures_are_drawn_by_the_model`.
//!
//! ```
//! let svg = ccrobot::figures::section_svg().unwrap();
//! assert!(svg.starts_with("<svg") && svg.contains("ρ = L / φ"));
//! ```

use std::fmt::Write as _;

use cc_robot::{Chain, Kinematics, Link, RobotError, Section, TendonLayout};
use dq_core::DualQuaternion;

mod statics_sketch;
mod tendons;

pub use statics_sketch::statics_svg;
pub use tendons::tendons_svg;

pub(crate) const LENGTH: f64 = 480.0;
pub(crate) const RADIUS: f64 = 40.0; // drawn larger than the paper's 10 mm, to be visible
pub(crate) const PHI: f64 = 1.0;
pub(crate) const DELTA: f64 = 0.6;

/// An SVG document being drawn (y grows downwards; helpers take model coordinates).
pub(crate) struct Svg {
    body: String,
    width: f64,
    height: f64,
}

impl Svg {
    pub(crate) fn new(width: f64, height: f64) -> Self {
        Self { body: String::new(), width, height }
    }
    pub(crate) fn line(&mut self, a: (f64, f64), b: (f64, f64), style: &str) {
        let _ =
            writeln!(self.body, r#"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" {style}/>"#, a.0, a.1, b.0, b.1);
    }
    pub(crate) fn polyline(&mut self, points: &[(f64, f64)], style: &str) {
        let p: Vec<String> = points.iter().map(|(x, y)| format!("{x:.1},{y:.1}")).collect();
        let _ = writeln!(self.body, r#"<polyline points="{}" fill="none" {style}/>"#, p.join(" "));
    }
    pub(crate) fn circle(&mut self, c: (f64, f64), r: f64, style: &str) {
        let _ = writeln!(self.body, r#"<circle cx="{:.1}" cy="{:.1}" r="{r:.1}" {style}/>"#, c.0, c.1);
    }
    pub(crate) fn text(&mut self, at: (f64, f64), text: &str, style: &str) {
        let _ = writeln!(self.body, r#"<text x="{:.1}" y="{:.1}" {style}>{text}</text>"#, at.0, at.1);
    }
    /// An arrow from `a` to `b` (a frame axis).
    pub(crate) fn arrow(&mut self, a: (f64, f64), b: (f64, f64), color: &str, label: &str) {
        self.line(a, b, &format!(r#"stroke="{color}" stroke-width="2""#));
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let n = dx.hypot(dy).max(1e-9);
        let (ux, uy) = (dx / n, dy / n);
        let head = [
            (b.0 - 8.0 * ux + 4.0 * uy, b.1 - 8.0 * uy - 4.0 * ux),
            b,
            (b.0 - 8.0 * ux - 4.0 * uy, b.1 - 8.0 * uy + 4.0 * ux),
        ];
        self.polyline(&head, &format!(r#"stroke="{color}" stroke-width="2""#));
        self.text((b.0 + 6.0 * ux + 2.0, b.1 + 6.0 * uy + 4.0), label, &format!(r#"fill="{color}" font-size="14""#));
    }
    pub(crate) fn finish(self) -> String {
        format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" font-family=\"sans-serif\">\n<rect width=\"{w}\" height=\"{h}\" fill=\"white\"/>\n{}</svg>\n",
            self.body,
            w = self.width,
            h = self.height
        )
    }
}

/// `name` with a subscript (SVG `tspan`).
pub(crate) fn sub(name: &str, index: &str) -> String {
    format!(r#"{name}<tspan baseline-shift="sub" font-size="70%">{index}</tspan>"#)
}

pub(crate) fn section() -> Result<Section, RobotError> {
    Section::new("section", LENGTH, TendonLayout::evenly_spaced(4, RADIUS)?)
}

/// A point of the bending plane: in-plane distance from the backbone axis, and height.
fn in_plane(x: &DualQuaternion<f64>, offset: [f64; 3]) -> (f64, f64) {
    let p = x.transform_point(offset);
    (p[0] * DELTA.cos() + p[1] * DELTA.sin(), p[2])
}

/// One section: a side view of the bending plane (the arc, its centre of curvature, `rho`,
/// `phi`, the base and tip frames, the inner and outer tendon) and a top view of the base
/// disc (the tendons at `sigma_j` on radius `R`, and the bending plane at `delta`).
///
/// ```
/// assert!(ccrobot::figures::section_svg().unwrap().contains("= 90°"));
/// ```
pub fn section_svg() -> Result<String, RobotError> {
    let s = section()?;
    let q = [PHI, DELTA];
    let mut svg = Svg::new(900.0, 560.0);
    // side view: model (r, z) in mm -> pixels
    let (scale, ox, oy) = (0.8, 80.0, 520.0);
    let px = |(r, z): (f64, f64)| (ox + scale * r, oy - scale * z);
    let samples = 60;
    let frame = |t: f64| s.partial_pose(&q, t);
    let mut backbone = Vec::new();
    let (mut inner, mut outer) = (Vec::new(), Vec::new());
    let (cd, sd) = (DELTA.cos(), DELTA.sin());
    for k in 0..=samples {
        let x = frame(k as f64 / samples as f64)?;
        backbone.push(px(in_plane(&x, [0.0; 3])));
        inner.push(px(in_plane(&x, [RADIUS * cd, RADIUS * sd, 0.0])));
        outer.push(px(in_plane(&x, [-RADIUS * cd, -RADIUS * sd, 0.0])));
    }
    let rho = LENGTH / PHI;
    let centre = px((rho, 0.0));
    let tip = s.pose(&q)?;
    let tip_point = px(in_plane(&tip, [0.0; 3]));
    svg.text((20.0, 30.0), "the bending plane (side view)", r#"font-size="16" font-weight="bold""#);
    svg.line(px((0.0, 0.0)), centre, r#"stroke="gray" stroke-dasharray="6,4""#);
    svg.line(tip_point, centre, r#"stroke="gray" stroke-dasharray="6,4""#);
    svg.text(
        ((px((0.0, 0.0)).0 + centre.0) / 2.0 - 10.0, centre.1 + 20.0),
        "ρ = L / φ",
        r#"fill="gray" font-size="14""#,
    );
    // the angle phi at the centre of curvature
    let arc: Vec<(f64, f64)> = (0..=20)
        .map(|k| {
            let a = PHI * f64::from(k) / 20.0;
            (centre.0 - 50.0 * a.cos(), centre.1 - 50.0 * a.sin())
        })
        .collect();
    svg.polyline(&arc, r#"stroke="gray""#);
    svg.text((centre.0 - 75.0, centre.1 - 25.0), "φ", r#"fill="gray" font-size="15""#);
    svg.polyline(&inner, r##"stroke="#c0392b" stroke-width="1.5""##);
    svg.polyline(&outer, r##"stroke="#7f8c8d" stroke-width="1.5""##);
    svg.polyline(&backbone, r#"stroke="black" stroke-width="4""#);
    let (mid_inner, mid_outer) = (inner[samples / 3], outer[samples * 2 / 3]);
    svg.text((mid_inner.0 + 12.0, mid_inner.1), "inside tendon: shortens", r##"fill="#c0392b" font-size="13""##);
    svg.text(
        (mid_outer.0 - 12.0, mid_outer.1 - 8.0),
        "outside: lengthens",
        r##"fill="#7f8c8d" font-size="13" text-anchor="end""##,
    );
    svg.text((backbone[samples / 2].0 + 8.0, backbone[samples / 2].1 + 6.0), "L", r#"font-size="15""#);
    // frames: x_delta (in the bending plane) and z, at the base and the tip
    let axis = 70.0;
    let base = px((0.0, 0.0));
    svg.arrow(base, (base.0 + axis, base.1), "#c0392b", "x (at δ)");
    svg.arrow(base, (base.0, base.1 - axis), "#2980b9", "z");
    let along = |x: &DualQuaternion<f64>, d: [f64; 3]| {
        let (a, b) = (in_plane(x, [0.0; 3]), in_plane(x, d));
        let n = (b.0 - a.0).hypot(b.1 - a.1).max(1e-9);
        (tip_point.0 + axis * (b.0 - a.0) / n, tip_point.1 - axis * (b.1 - a.1) / n)
    };
    svg.arrow(tip_point, along(&tip, [cd, sd, 0.0]), "#c0392b", "x");
    svg.arrow(tip_point, along(&tip, [0.0, 0.0, 1.0]), "#2980b9", "z (tip)");
    svg.text((base.0 - 40.0, base.1 + 25.0), "base frame", r#"font-size="13""#);
    // top view of the base disc
    let (cx, cy, disc) = (660.0, 210.0, 90.0);
    svg.text((540.0, 30.0), "the base disc (top view)", r#"font-size="16" font-weight="bold""#);
    svg.circle((cx, cy), disc, r#"fill="none" stroke="black""#);
    svg.arrow((cx, cy), (cx + 130.0, cy), "#c0392b", "x");
    svg.arrow((cx, cy), (cx, cy - 130.0), "#27ae60", "y");
    svg.line((cx, cy), (cx + 140.0 * cd, cy - 140.0 * sd), r#"stroke="black" stroke-dasharray="6,4""#);
    svg.text((cx + 120.0 * cd + 6.0, cy - 140.0 * sd - 8.0), "bending plane", r#"font-size="13""#);
    let delta_arc: Vec<(f64, f64)> = (0..=20)
        .map(|k| (DELTA * f64::from(k) / 20.0).sin_cos())
        .map(|(s, c)| (cx + 40.0 * c, cy - 40.0 * s))
        .collect();
    svg.polyline(&delta_arc, r#"stroke="black""#);
    svg.text((cx + 44.0, cy - 10.0), "δ", r#"font-size="13""#);
    for (j, sigma) in s.tendons.angles.iter().enumerate() {
        let (sn, c) = sigma.sin_cos();
        let p = (cx + disc * c, cy - disc * sn);
        svg.circle(p, 6.0, r##"fill="#c0392b""##);
        let label = format!("{} ({} = {:.0}°)", j + 1, sub("σ", &(j + 1).to_string()), sigma.to_degrees());
        let anchor = if c < -0.5 { "end" } else { "start" };
        svg.text(
            (p.0 + 10.0 * c.signum().max(0.0) - 10.0 * (-c).max(0.0).signum(), p.1 - 10.0),
            &label,
            &format!(r#"font-size="12" text-anchor="{anchor}""#),
        );
    }
    svg.text((cx - 20.0, cy + disc + 30.0), "tendons on radius R", r#"font-size="13""#);
    svg.text((540.0, 400.0), &format!("Δ{} = R φ cos(δ − {})", sub("l", "j"), sub("σ", "j")), r#"font-size="14""#);
    svg.text((540.0, 422.0), "(positive: the tendon gets shorter)", r#"font-size="12" fill="gray""#);
    Ok(svg.finish())
}

/// A chain of two sections with a spacer turned by 30 degrees about the backbone: the
/// backbone, the section ends and the frames between the links (projection on `x-z`).
///
/// ```
/// assert!(ccrobot::figures::chain_svg().unwrap().contains("offset"));
/// ```
pub fn chain_svg() -> Result<String, RobotError> {
    let turn = DualQuaternion::from_rotation_translation(
        dq_core::Quaternion::from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_6),
        [0.0, 0.0, 90.0],
    );
    let robot = Chain::builder("chain")
        .section(section()?.with_name("proximal")?)
        .offset(turn)
        .section(section()?.with_name("distal")?)
        .tool(DualQuaternion::from_translation([0.0, 0.0, 90.0]))
        .build()?;
    let q = [0.45, 0.0, 0.6, 0.0];
    let mut svg = Svg::new(760.0, 640.0);
    let (scale, ox, oy) = (0.5, 160.0, 620.0);
    let px = |p: [f64; 3]| (ox + scale * p[0], oy - scale * p[2]);
    svg.text(
        (20.0, 30.0),
        &format!(
            "a chain: {} = {} {} {} {} {} (projection on x-z)",
            sub("x", "tip"),
            sub("x", "base"),
            sub("x", "1"),
            sub("x", "offset"),
            sub("x", "2"),
            sub("x", "tool")
        ),
        r#"font-size="16" font-weight="bold""#,
    );
    let mut x = *robot.base();
    let mut at = 0;
    let mut frames = vec![(x, "base")];
    let colors = ["black", "#8e44ad"];
    let mut section_index = 0;
    for link in robot.links() {
        match link {
            Link::Section(s) => {
                let qs = &q[at..at + s.dof()];
                let points: Vec<(f64, f64)> = (0..=40)
                    .map(|k| s.partial_pose(qs, f64::from(k) / 40.0).map(|f| px((x * f).translation())))
                    .collect::<Result<_, _>>()?;
                svg.polyline(&points, &format!(r#"stroke="{}" stroke-width="4""#, colors[section_index % 2]));
                let mid = points[20];
                svg.text((mid.0 + 14.0, mid.1), &format!("section {}", section_index + 1), r#"font-size="14""#);
                x = x * s.pose(qs)?;
                frames.push((x, if section_index == 0 { "tip of 1" } else { "tip of 2" }));
                at += s.dof();
                section_index += 1;
            }
            Link::Joint(j) => {
                x = x * j.pose(q[at]);
                at += 1;
            }
            Link::Offset(o) => {
                let a = px(x.translation());
                x = x * *o;
                let b = px(x.translation());
                svg.line(a, b, r##"stroke="#e67e22" stroke-width="8""##);
                svg.text(
                    (b.0 + 70.0, (a.1 + b.1) / 2.0 + 14.0),
                    "offset (spacer, turned 30°)",
                    r##"fill="#e67e22" font-size="13""##,
                );
                frames.push((x, "base of 2"));
            }
        }
    }
    let tool = robot.pose(&q)?;
    let (a, b) = (px(x.translation()), px(tool.translation()));
    svg.line(a, b, r#"stroke="gray" stroke-width="3""#);
    frames.push((tool, "tool"));
    for (f, name) in frames {
        let o = px(f.translation());
        for (axis, color) in [([60.0, 0.0, 0.0], "#c0392b"), ([0.0, 0.0, 60.0], "#2980b9")] {
            let e = px(f.transform_point(axis));
            svg.arrow(o, e, color, "");
        }
        let right = name == "tool" || name == "base of 2";
        let (dx, anchor) = if right { (14.0, "start") } else { (-12.0, "end") };
        svg.text((o.0 + dx, o.1 + 4.0), name, &format!(r#"font-size="12" text-anchor="{anchor}""#));
    }
    svg.text(
        (20.0, 60.0),
        "frames: x red, z blue; each link is given in the frame of the previous one",
        r#"font-size="13" fill="gray""#,
    );
    Ok(svg.finish())
}
