//! Validate: every value within its allowed range, with the span of the offending token.

use std::f64::consts::PI;

use crate::model::{Errors, Link, Pose, Robot};

fn range(r: Option<([f64; 2], proc_macro2::Span)>, what: &str, unit: &str, errors: &mut Errors) {
    if let Some(([lo, hi], span)) = r
        && (!lo.is_finite() || !hi.is_finite() || lo > hi)
    {
        errors.push(
            span,
            format!("`{what}` must be a finite range [min, max] in {unit} with min <= max, got [{lo}, {hi}]"),
        );
    }
}

fn pose(p: &Pose, errors: &mut Errors) {
    if let Some((r, span)) = p.rotation {
        let n = r.iter().map(|v| v * v).sum::<f64>().sqrt();
        if (n - 1.0).abs() > 1e-6 {
            errors.push(span, format!("`rotation` must be a unit quaternion [w, x, y, z], its norm is {n}"));
        }
        if p.axis.is_some() || p.angle.is_some() {
            errors.push(span, "give either `rotation` or `axis` + `angle`, not both");
        }
    }
    match (p.axis, p.angle) {
        (Some((a, span)), Some(_)) if a.iter().all(|v| *v == 0.0) => errors.push(span, "`axis` must not be zero"),
        (Some((_, span)), None) => errors.push(span, "`axis` needs an `angle` (rad)"),
        (None, Some((_, span))) => errors.push(span, "`angle` needs an `axis`"),
        _ => {}
    }
}

/// Checks everything; section names must be unique and at least one section declared.
pub fn validate(robot: &Robot, name_span: proc_macro2::Span) -> Result<(), syn::Error> {
    let mut errors = Errors::default();
    pose(&robot.base, &mut errors);
    pose(&robot.tool, &mut errors);
    let mut names: Vec<String> = Vec::new();
    let mut sections = 0;
    for link in &robot.links {
        let s = match link {
            Link::Offset(p) => {
                pose(p, &mut errors);
                continue;
            }
            Link::Section(s) => s,
        };
        sections += 1;
        let name = s.name.to_string();
        if names.contains(&name) {
            errors.push(s.name.span(), format!("section name `{name}` is used twice; names must be unique"));
        }
        names.push(name);
        match s.length {
            None => errors.push(s.name.span(), format!("section `{}` needs a `length` (mm)", s.name)),
            Some((l, span)) if !(l.is_finite() && l > 0.0) => {
                errors.push(span, format!("`length` must be positive (mm), got {l}"))
            }
            _ => {}
        }
        match s.radius {
            None => errors.push(s.name.span(), format!("section `{}` needs a tendon `radius` (mm)", s.name)),
            Some((r, span)) if !(r.is_finite() && r > 0.0) => {
                errors.push(span, format!("`radius` must be positive (mm), got {r}"))
            }
            _ => {}
        }
        match &s.tendons {
            None => errors.push(
                s.name.span(),
                format!("section `{}` needs `tendons` (a count >= 3 or a list of angles)", s.name),
            ),
            Some((t, span)) if t.len() < 3 => {
                errors.push(*span, format!("a section needs at least 3 tendons, got {}", t.len()))
            }
            Some((t, span)) => {
                let (mut cc, mut ss, mut cs) = (0.0, 0.0, 0.0);
                for a in t {
                    cc += a.cos() * a.cos();
                    ss += a.sin() * a.sin();
                    cs += a.cos() * a.sin();
                }
                if cc * ss - cs * cs < 1e-6 * (cc + ss).powi(2) {
                    errors.push(
                        *span,
                        "the tendons all lie on one line through the backbone: bending across it is not actuated",
                    );
                }
            }
        }
        if let Some((m, span)) = s.max_bending
            && !(m > 0.0 && m <= PI)
        {
            errors.push(span, format!("`max_bending` must be in (0, pi] rad, got {m}"));
        }
        if let Some((m, span)) = s.max_travel
            && !(m.is_finite() && m > 0.0)
        {
            errors.push(span, format!("`max_travel` must be positive (mm), got {m}"));
        }
        range(s.delta, "delta", "rad", &mut errors);
        range(s.twist, "twist", "rad", &mut errors);
        range(s.extension, "extension", "mm", &mut errors);
        if let (Some(([lo, hi], span)), Some((l, _))) = (s.extension, s.length)
            && lo <= hi
            && !(lo > 0.0 && lo <= l && l <= hi)
        {
            errors
                .push(span, format!("`extension` [{lo}, {hi}] mm must be positive and contain the rest length {l} mm"));
        }
    }
    if sections == 0 {
        errors.push(name_span, "a robot needs at least one `section NAME { length: .., tendons: .., radius: .. }`");
    }
    errors.finish()
}
