//! Every rule of a description, written once. Each check returns all the errors it finds,
//! with field paths.

use std::f64::consts::PI;

use crate::{
    DescriptionError, JointMotion, JointPlacement, JointSpec, LinkSpec, MAX_DISKS, MAX_PRISMATIC_TRAVEL,
    MAX_REVOLUTE_SPAN, Mechanics, PoseSpec, RobotSpec, Routing, SectionSpec, TendonLayout,
};

/// Most tendons a section may have (a larger count is refused before anything is allocated).
pub const MAX_TENDONS: usize = 1024;
/// Smallest tendon radius (mm): below it the tendon map's coefficients `R cos sigma` are so
/// small that the inverse map (tendons to configuration) is numerically singular.
pub const MIN_TENDON_RADIUS: f64 = 1e-6;
/// Most sections a robot may have.
pub const MAX_SECTIONS: usize = 100_000;

fn err(out: &mut Vec<DescriptionError>, path: impl Into<String>, message: impl Into<String>) {
    out.push(DescriptionError::new(path, message));
}

pub(crate) fn check_tendon_count(count: usize, path: &str) -> Result<(), DescriptionError> {
    if count == 0 || (3..=MAX_TENDONS).contains(&count) {
        Ok(())
    } else {
        Err(DescriptionError::new(
            path,
            format!("a section needs 3 to {MAX_TENDONS} tendons to bend in any plane (or 0: a plain rod), got {count}"),
        ))
    }
}

fn range(out: &mut Vec<DescriptionError>, r: [f64; 2], path: String, unit: &str) -> bool {
    if r[0].is_finite() && r[1].is_finite() && r[0] <= r[1] {
        true
    } else {
        err(
            out,
            path,
            format!("must be a finite range [min, max] in {unit} with min <= max, got [{}, {}]", r[0], r[1]),
        );
        false
    }
}

/// The tendon rules (paths under `path`: `.tendons`, `.radius`, `.max_travel`).
pub(crate) fn tendons(t: &TendonLayout, path: &str) -> Vec<DescriptionError> {
    let mut out = Vec::new();
    if let Err(e) = check_tendon_count(t.angles.len(), &format!("{path}.tendons")) {
        out.push(e);
    }
    if t.angles.is_empty() {
        // a plain rod: no radius, routing or travel to check
        if t.max_travel.is_some() {
            err(&mut out, format!("{path}.max_travel"), "a section without tendons has no tendon travel to limit");
        }
        return out;
    }
    if !(t.radius.is_finite() && t.radius >= MIN_TENDON_RADIUS) {
        err(
            &mut out,
            format!("{path}.radius"),
            format!("must be a positive number of mm (at least {MIN_TENDON_RADIUS:e}), got {}", t.radius),
        );
    }
    if let Some(i) = t.angles.iter().position(|a| !a.is_finite()) {
        err(&mut out, format!("{path}.tendons[{i}]"), "must be a finite angle (rad)");
    }
    if let Some(m) = t.max_travel
        && !(m.is_finite() && m > 0.0)
    {
        err(&mut out, format!("{path}.max_travel"), format!("must be a positive number of mm, got {m}"));
    }
    if out.is_empty() {
        // the [cos, sin] columns must have rank 2: the 2x2 normal matrix is well conditioned
        let (mut cc, mut ss, mut cs) = (0.0, 0.0, 0.0);
        for a in &t.angles {
            let (s, c) = a.sin_cos();
            cc += c * c;
            ss += s * s;
            cs += c * s;
        }
        if cc * ss - cs * cs < 1e-6 * (cc + ss).powi(2) {
            err(
                &mut out,
                format!("{path}.tendons"),
                "the tendons all lie on one line through the backbone: bending across it is not actuated",
            );
        }
    }
    out
}

/// The section rules.
pub(crate) fn section(s: &SectionSpec, path: &str) -> Vec<DescriptionError> {
    let mut out = Vec::new();
    if s.name.is_empty() {
        err(&mut out, format!("{path}.name"), "must not be empty");
    }
    if !(s.length.is_finite() && s.length > 0.0) {
        err(&mut out, format!("{path}.length"), format!("must be a positive number of mm, got {}", s.length));
    }
    if !(s.max_bending.is_finite() && s.max_bending > 0.0 && s.max_bending <= PI) {
        err(&mut out, format!("{path}.max_bending"), format!("must be in (0, pi] rad, got {}", s.max_bending));
    }
    range(&mut out, s.delta, format!("{path}.delta"), "rad");
    if let Some(r) = s.extension
        && range(&mut out, r, format!("{path}.extension"), "mm")
        && !(r[0] > 0.0 && r[0] <= s.length && s.length <= r[1])
    {
        err(
            &mut out,
            format!("{path}.extension"),
            format!("the range [{}, {}] mm must be positive and contain the rest length {} mm", r[0], r[1], s.length),
        );
    }
    if let Some(r) = s.twist {
        range(&mut out, r, format!("{path}.twist"), "rad");
    }
    out.extend(tendons(&s.tendons, path));
    if let Some(m) = &s.mechanics {
        out.extend(mechanics(m, path));
        if s.tendons.angles.is_empty() && m.pretension != 0.0 {
            err(&mut out, format!("{path}.pretension"), "a section without tendons has no tendon to pretension");
        }
        if s.tendons.angles.is_empty() && m.motor_distance != 0.0 {
            err(&mut out, format!("{path}.motor_distance"), "a section without tendons has no tendon to reach a motor");
        }
    }
    out
}

fn positive(out: &mut Vec<DescriptionError>, value: f64, path: String, unit: &str) {
    if !(value.is_finite() && value > 0.0) {
        err(out, path, format!("must be a positive number of {unit}, got {value}"));
    }
}

/// The mechanics rules (paths under `path`: `.youngs_modulus`, `.shear_modulus`, ...).
pub(crate) fn mechanics(m: &Mechanics, path: &str) -> Vec<DescriptionError> {
    let mut out = Vec::new();
    positive(&mut out, m.youngs_modulus, format!("{path}.youngs_modulus"), "MPa (N/mm^2)");
    positive(&mut out, m.shear_modulus, format!("{path}.shear_modulus"), "MPa (N/mm^2)");
    positive(&mut out, m.backbone_radius, format!("{path}.backbone_radius"), "mm");
    let inner = m.backbone_inner_radius;
    if !(inner.is_finite() && inner >= 0.0 && inner < m.backbone_radius) {
        err(
            &mut out,
            format!("{path}.backbone_inner_radius"),
            format!("must be at least 0 and less than the backbone_radius {} mm, got {inner}", m.backbone_radius),
        );
    }
    if !(1..=MAX_DISKS).contains(&m.disks) {
        err(&mut out, format!("{path}.disks"), format!("a section needs 1 to {MAX_DISKS} disks, got {}", m.disks));
    }
    if let Some(rho) = m.density {
        positive(&mut out, rho, format!("{path}.density"), "kg/m^3");
    }
    let c = m.tendon_compliance;
    if !(c.is_finite() && c >= 0.0) {
        err(
            &mut out,
            format!("{path}.tendon_compliance"),
            format!("must be a finite strain per newton (1/N) of at least 0, got {c}"),
        );
    }
    let t = m.pretension;
    if !(t.is_finite() && t >= 0.0) {
        err(&mut out, format!("{path}.pretension"), format!("must be a finite tension of at least 0 N, got {t}"));
    }
    let d = m.motor_distance;
    if !(d.is_finite() && d >= 0.0) {
        err(&mut out, format!("{path}.motor_distance"), format!("must be a finite length of at least 0 mm, got {d}"));
    }
    out
}

/// A pose built by a front end or a builder: finite, with a unit rotation (to 1e-9).
pub(crate) fn pose(p: &PoseSpec, path: &str) -> Vec<DescriptionError> {
    let mut out = Vec::new();
    if p.translation.iter().any(|v| !v.is_finite()) {
        err(&mut out, format!("{path}.translation"), format!("must be finite (mm), got {:?}", p.translation));
    }
    let n = p.rotation.iter().map(|v| v * v).sum::<f64>().sqrt();
    if (n - 1.0).abs() > 1e-9 || n.is_nan() {
        err(
            &mut out,
            format!("{path}.rotation"),
            format!("must be a unit quaternion [w, x, y, z] (norm 1 to 1e-9), got norm {n}"),
        );
    }
    out
}

/// The joint rules: a name, a unit axis, limits in range, a finite DH row.
pub(crate) fn joint(j: &JointSpec, path: &str) -> Vec<DescriptionError> {
    let mut out = Vec::new();
    if j.name.is_empty() {
        err(&mut out, format!("{path}.name"), "must not be empty");
    }
    let unit = j.motion.unit();
    if range(&mut out, j.limits, format!("{path}.limits"), unit) {
        let [lo, hi] = j.limits;
        match j.motion {
            JointMotion::Revolute if hi - lo > MAX_REVOLUTE_SPAN => err(
                &mut out,
                format!("{path}.limits"),
                format!("a revolute joint may span at most four turns ({MAX_REVOLUTE_SPAN:.4} rad), got [{lo}, {hi}]"),
            ),
            JointMotion::Prismatic if lo.abs().max(hi.abs()) > MAX_PRISMATIC_TRAVEL => err(
                &mut out,
                format!("{path}.limits"),
                format!("a prismatic joint's limits must be within +-{MAX_PRISMATIC_TRAVEL} mm, got [{lo}, {hi}]"),
            ),
            _ => {}
        }
    }
    let unit_axis = |out: &mut Vec<DescriptionError>, a: [f64; 3]| {
        let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        if (n - 1.0).abs() > 1e-9 || n.is_nan() {
            err(
                out,
                format!("{path}.axis"),
                format!("must be a finite unit vector [x, y, z] (norm 1 to 1e-9), got {a:?}"),
            );
        }
    };
    match j.placement {
        JointPlacement::Axis(a) => unit_axis(&mut out, a),
        JointPlacement::Origin { origin, axis } => {
            unit_axis(&mut out, axis);
            out.extend(pose(&origin, &format!("{path}.origin")));
        }
        JointPlacement::Dh(row) | JointPlacement::ModifiedDh(row) => {
            for (key, v) in [("theta", row.theta), ("d", row.d), ("a", row.a), ("alpha", row.alpha)] {
                if !v.is_finite() {
                    err(&mut out, format!("{path}.{key}"), format!("must be finite, got {v}"));
                }
            }
        }
    }
    out
}

/// Through-routed tendons run from the first section to their own: no joint may sit between
/// (a tendon cannot follow a joint's motion, and a rigid stage or arm has no tendon path).
fn through_joints(r: &RobotSpec, out: &mut Vec<DescriptionError>) {
    let Some(first) = r.links.iter().position(|l| matches!(l, LinkSpec::Section(_))) else { return };
    let mut joint_since_first = None;
    for (k, link) in r.links.iter().enumerate().skip(first) {
        match link {
            LinkSpec::Joint(_) => joint_since_first = joint_since_first.or(Some(k)),
            LinkSpec::Section(s) if s.tendons.routing == Routing::Through => {
                if let Some(at) = joint_since_first {
                    err(
                        out,
                        format!("links[{k}].routing"),
                        format!(
                            "the through-routed tendons of section `{}` would cross the joint links[{at}]: a tendon \
                             cannot follow a joint; route them per_section",
                            s.name
                        ),
                    );
                }
            }
            _ => {}
        }
    }
}

/// The robot rules.
pub(crate) fn robot(r: &RobotSpec) -> Vec<DescriptionError> {
    let mut out = Vec::new();
    out.extend(pose(&r.base, "base"));
    out.extend(pose(&r.tool, "tool"));
    let sections = r.sections().count();
    if sections == 0 && r.joints().count() == 0 {
        err(&mut out, "links", "a robot needs at least one section or joint");
    }
    if sections > MAX_SECTIONS {
        err(&mut out, "links", format!("a robot may have at most {MAX_SECTIONS} sections, got {sections}"));
        return out;
    }
    through_offsets(r, &mut out);
    through_joints(r, &mut out);
    let mut names: std::collections::HashSet<&str> = std::collections::HashSet::new();
    for (i, link) in r.links.iter().enumerate() {
        let path = format!("links[{i}]");
        match link {
            LinkSpec::Offset(p) => out.extend(pose(p, &path)),
            LinkSpec::Section(s) => out.extend(section(s, &path)),
            LinkSpec::Joint(j) => out.extend(joint(j, &path)),
        }
        let name = match link {
            LinkSpec::Section(s) => &s.name,
            LinkSpec::Joint(j) => &j.name,
            LinkSpec::Offset(_) => continue,
        };
        if !names.insert(name.as_str()) {
            err(&mut out, format!("{path}.name"), format!("the name {name:?} is used twice; names must be unique"));
        }
    }
    out
}

/// Through-routed tendons cross every offset between the first section and their own: each
/// such offset must be a turn about the backbone plus a shift along it, or the tendon map is
/// undefined. One pass from the tip (each offset is reported once, for the nearest
/// through-routed section after it).
fn through_offsets(r: &RobotSpec, out: &mut Vec<DescriptionError>) {
    let Some(first_section) = r.links.iter().position(|l| matches!(l, LinkSpec::Section(_))) else { return };
    let mut next_through = None;
    let mut found = Vec::new();
    for (k, link) in r.links.iter().enumerate().rev() {
        match link {
            LinkSpec::Section(s) if s.tendons.routing == Routing::Through => next_through = Some(k),
            LinkSpec::Offset(p) if k > first_section && p.turn_about_backbone().is_none() => {
                if let Some(at) = next_through {
                    found.push((k, at));
                }
            }
            _ => {}
        }
    }
    for (k, at) in found.into_iter().rev() {
        err(
            out,
            format!("links[{k}]"),
            format!(
                "the through-routed tendons of links[{at}] cross this offset, which is not a turn about and a shift \
                 along the backbone (z): a tendon cannot follow it; make it a rotation about z plus a translation \
                 along z, or route those tendons per_section"
            ),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn section_spec() -> SectionSpec {
        SectionSpec::new("s", 100.0, TendonLayout::evenly_spaced(4, 5.0).unwrap())
    }

    #[test]
    fn every_rule_reports_its_path() {
        let mut s = section_spec();
        s.length = 0.0;
        s.max_bending = 4.0;
        s.delta = [1.0, 0.0];
        s.extension = Some([10.0, 20.0]);
        s.twist = Some([f64::NAN, 1.0]);
        s.tendons.radius = -1.0;
        s.tendons.max_travel = Some(0.0);
        let paths: Vec<String> = section(&s, "links[3]").into_iter().map(|e| e.path).collect();
        for p in ["length", "max_bending", "delta", "extension", "twist", "radius", "max_travel"] {
            assert!(paths.contains(&format!("links[3].{p}")), "{p}: {paths:?}");
        }
    }

    #[test]
    fn through_routing_rejects_offsets_that_tendons_cannot_follow() {
        let through = {
            let mut s = section_spec();
            s.name = "distal".into();
            s.tendons.routing = Routing::Through;
            s
        };
        let robot = |offset: PoseSpec| RobotSpec {
            name: "r".into(),
            base: PoseSpec::IDENTITY,
            links: vec![
                LinkSpec::Section(section_spec()),
                LinkSpec::Offset(offset),
                LinkSpec::Section(through.clone()),
            ],
            tool: PoseSpec::IDENTITY,
        };
        let turn = PoseSpec::from_axis_angle([0.0, 0.0, 20.0], [0.0, 0.0, 1.0], 0.5).unwrap();
        assert!(robot(turn).validate().is_empty());
        let tilt = PoseSpec::from_axis_angle([0.0, 0.0, 20.0], [1.0, 0.0, 0.0], 0.5).unwrap();
        let e = robot(tilt).validate();
        assert_eq!(e.len(), 1);
        assert_eq!(e[0].path, "links[1]");
        assert!(e[0].message.contains("through-routed"));
        assert!(!robot(PoseSpec::translation([3.0, 0.0, 0.0])).validate().is_empty());
    }

    #[test]
    fn counts_are_refused_before_allocation() {
        assert!(crate::evenly_spaced_angles(usize::MAX).unwrap_err().message.contains("3 to 1024"));
        assert!(crate::evenly_spaced_angles(2).is_err());
        // no tendons: a plain rod
        assert_eq!(crate::evenly_spaced_angles(0).unwrap(), Vec::<f64>::new());
    }
}
