//! `ccrobot frames`: the frame after every joint and frames evenly spaced along the
//! backbone, with their position Jacobians.

use cc_robot::{Chain, Kinematics, LinkKind};
use clap::Args;
use dq_core::DualVec;
use serde_json::{Value, json};

use super::CliError;
use super::args::{Common, exactly};

/// The most numbers `--jacobian` prints (dense 3 x n Jacobians of every point: 1000 sections
/// with 2 points each print 12 million, about 140 MB of JSON).
const MAX_JACOBIAN_NUMBERS: usize = 20_000_000;

/// `frames`.
#[derive(Debug, Args)]
pub struct FramesArgs {
    #[command(flatten)]
    common: Common,
    /// The configuration, comma-separated (rad; mm for lengths).
    #[arg(long, allow_hyphen_values = true, value_name = "v1,v2,...")]
    q: String,
    /// Evenly spaced points per section, both ends included (1: the section's tip).
    #[arg(long, default_value_t = 2, value_name = "N")]
    points: usize,
    /// Also print each point's 3 x n position Jacobian (rows x, y, z).
    #[arg(long)]
    jacobian: bool,
    /// Only this section (from 0), instead of every one.
    #[arg(long, value_name = "I")]
    section: Option<usize>,
    /// Only the point at this arc fraction in [0, 1] (of --section, or of every section),
    /// instead of --points evenly spaced ones.
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    s: Option<f64>,
}

/// `ccrobot frames`.
pub fn frames(a: &FramesArgs) -> Result<i32, CliError> {
    let model = a.common.model()?;
    let q = exactly(&a.q, model.dof(), "--q")?;
    let chain = model.as_chain().ok_or_else(|| {
        CliError::Input(format!("the {} model has no backbone frames: use --model dq", model.model_name()))
    })?;
    let at = match a.s {
        Some(s) => {
            if !(0.0..=1.0).contains(&s) {
                return Err(CliError::Input(format!("--s must be an arc fraction in [0, 1], got {s}")));
            }
            match a.section {
                Some(i) => vec![(i, s)],
                None => (0..chain.section_count()).map(|i| (i, s)).collect(),
            }
        }
        None => chain.backbone_points(a.points, a.section)?,
    };
    let numbers = at.len().saturating_mul(3).saturating_mul(q.len());
    if a.jacobian && numbers > MAX_JACOBIAN_NUMBERS {
        return Err(CliError::Input(format!(
            "--jacobian would print {numbers} numbers ({} points x 3 x {} coordinates), at most {MAX_JACOBIAN_NUMBERS}: \
             choose the points with --section and --s, or fewer --points",
            at.len(),
            q.len()
        )));
    }
    // one walk along the chain for all points: linear in the sections (and, with --jacobian,
    // in the size of the output, points x 3 x n numbers)
    let frames: Vec<(cc_robot::BackboneFrame<f64>, Option<nalgebra::Matrix3xX<f64>>)> = if a.jacobian {
        chain.point_jacobians(&q, &at)?.into_iter().map(|(f, j)| (f, Some(j))).collect()
    } else {
        chain.frames_at(&q, &at)?.into_iter().map(|f| (f, None)).collect()
    };
    let mut out = Vec::with_capacity(frames.len());
    let jacobian_rows = |j: &nalgebra::Matrix3xX<f64>| -> Result<Vec<Vec<f64>>, CliError> {
        if j.iter().any(|v| !v.is_finite()) {
            return Err(CliError::Input("the point Jacobians are not finite at this configuration".into()));
        }
        Ok(j.row_iter().map(|r| r.iter().copied().collect()).collect())
    };
    for (f, j) in &frames {
        let (p, r) = (f.pose.translation(), f.pose.real.to_array());
        if p.iter().chain(&r).any(|v| !v.is_finite()) {
            return Err(CliError::Input("the frames are not finite at this configuration".into()));
        }
        let mut entry = json!({"section": f.section, "s": f.s, "position": p, "rotation": r});
        if let Some(j) = j {
            entry["jacobian"] = json!(jacobian_rows(j)?);
        }
        out.push(entry);
    }
    // every joint's frame too, in the order of the links, unless only sections were asked for
    let joints = chain.space().joints();
    if a.section.is_none() && a.s.is_none() && !joints.is_empty() {
        let links = chain.link_frames(&q)?;
        let jacobians = if a.jacobian { Some(joint_jacobians(chain, &q)?) } else { None };
        let labels = chain.space().labels();
        let joint_labels: Vec<&String> = joints.iter().filter_map(|(c, _)| labels.get(*c)).collect();
        let mut sections = out.into_iter().peekable();
        let mut merged = Vec::new();
        for link in &links {
            match link.kind {
                LinkKind::Joint(i) => {
                    let (p, r) = (link.pose.translation(), link.pose.real.to_array());
                    let mut entry = json!({"joint": i, "label": joint_labels.get(i), "position": p, "rotation": r});
                    if let Some(j) = jacobians.as_ref().and_then(|js| js.get(i)) {
                        entry["jacobian"] = json!(jacobian_rows(j)?);
                    }
                    merged.push(entry);
                }
                LinkKind::Section(i) => {
                    while let Some(e) = sections.next_if(|e| e["section"].as_u64() == Some(i as u64)) {
                        merged.push(e);
                    }
                }
            }
        }
        out = merged;
    }
    let tool = chain.pose(&q)?;
    let tool = json!({"position": tool.translation(), "rotation": tool.real.to_array()});
    if a.common.json {
        println!("{}", json!({"frames": out, "tool": tool}));
    } else {
        print_table(&out, &tool);
    }
    Ok(0)
}

/// The 3 x n position Jacobian of every joint's frame, column by column with one dual
/// number (exact; `n` walks along the chain).
fn joint_jacobians(chain: &Chain, q: &[f64]) -> Result<Vec<nalgebra::Matrix3xX<f64>>, CliError> {
    let mut out = Vec::new();
    for c in 0..q.len() {
        let seeded: Vec<DualVec<f64, 1>> =
            q.iter().enumerate().map(|(i, &v)| DualVec::seeded(v, usize::from(i != c))).collect();
        let joints = chain.link_frames(&seeded)?.into_iter().filter(|f| matches!(f.kind, LinkKind::Joint(_)));
        for (k, f) in joints.enumerate() {
            if out.len() <= k {
                out.push(nalgebra::Matrix3xX::zeros(q.len()));
            }
            let p = f.pose.translation();
            for (r, v) in p.iter().enumerate() {
                out[k][(r, c)] = v.tangent();
            }
        }
    }
    Ok(out)
}

fn print_table(frames: &[Value], tool: &Value) {
    let num = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
    println!("section      s     x [mm]       y [mm]       z [mm]   rotation [w x y z]");
    for f in frames {
        if let Some(label) = f["label"].as_str() {
            println!("{:>14} {}", format!("joint {label}"), pose_columns(f));
        } else {
            println!("{:>7} {:>6.3} {}", f["section"].as_u64().unwrap_or(0), num(&f["s"]), pose_columns(f));
        }
        if let Some(rows) = f["jacobian"].as_array() {
            for (axis, row) in ["x", "y", "z"].iter().zip(rows) {
                let values: Vec<String> =
                    row.as_array().into_iter().flatten().map(|v| format!("{:>11.4}", num(v))).collect();
                println!("        d{axis}/dq {}", values.join(" "));
            }
        }
    }
    println!("   tool        {}", pose_columns(tool));
}

/// The position and rotation columns of a frame's row.
fn pose_columns(frame: &Value) -> String {
    let num = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
    let (p, r) = (&frame["position"], &frame["rotation"]);
    format!(
        "{:>10.4} {:>12.4} {:>12.4}   {:.6} {:.6} {:.6} {:.6}",
        num(&p[0]),
        num(&p[1]),
        num(&p[2]),
        num(&r[0]),
        num(&r[1]),
        num(&r[2]),
        num(&r[3])
    )
}
