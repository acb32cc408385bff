//! `ccrobot frames`: frames evenly spaced along the backbone, with their position Jacobians.

use cc_robot::Kinematics;
use clap::Args;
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
    for (f, j) in &frames {
        let (p, r) = (f.pose.translation(), f.pose.real.to_array());
        if p.iter().chain(&r).any(|v| !v.is_finite()) {
            return Err(CliError::Input("the frames are not finite at this configuration".into()));
        }
        let mut entry = json!({"section": f.section, "s": f.s, "position": p, "rotation": r});
        if let Some(j) = j {
            if j.iter().any(|v| !v.is_finite()) {
                return Err(CliError::Input("the point Jacobians are not finite at this configuration".into()));
            }
            let rows: Vec<Vec<f64>> = j.row_iter().map(|r| r.iter().copied().collect()).collect();
            entry["jacobian"] = json!(rows);
        }
        out.push(entry);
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

fn print_table(frames: &[Value], tool: &Value) {
    let num = |v: &Value| v.as_f64().unwrap_or(f64::NAN);
    println!("section      s     x [mm]       y [mm]       z [mm]   rotation [w x y z]");
    for f in frames {
        println!("{:>7} {:>6.3} {}", f["section"].as_u64().unwrap_or(0) + 1, num(&f["s"]), pose_columns(f));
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
