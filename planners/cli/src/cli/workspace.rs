//! `ccrobot workspace`: the reachable workspace as density maps, sampled in parallel.

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;
use serde_json::json;

use super::CliError;
use super::args::Common;

/// Most samples one run may take.
pub const MAX_SAMPLES: usize = 1_000_000_000;

/// `workspace`.
#[derive(Debug, Args)]
pub struct WorkspaceArgs {
    #[command(flatten)]
    common: Common,
    /// Configurations to sample, uniformly inside every limit.
    #[arg(long, default_value_t = 1_000_000)]
    samples: usize,
    /// The PNG of the x-z, y-z and x-y projections.
    #[arg(long, default_value = "results/workspace.png")]
    out: PathBuf,
    /// Also write every tip position (x,y,z in mm, one per line) to this CSV file.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Seed of the sampler (the same seed gives the same samples on any number of cores).
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

/// `ccrobot workspace`.
pub fn workspace(a: &WorkspaceArgs) -> Result<i32, CliError> {
    use indicatif::{ProgressBar, ProgressStyle};
    if !(1..=MAX_SAMPLES).contains(&a.samples) {
        return Err(CliError::Input(format!("--samples must be 1 to {MAX_SAMPLES}, got {}", a.samples)));
    }
    // the image format comes from the extension: check it before the sampling
    if !a.out.extension().is_some_and(|e| e.eq_ignore_ascii_case("png")) {
        return Err(CliError::Input(format!("--out must name a .png file, got {}", a.out.display())));
    }
    let chain = a.common.chain()?;
    let model = a.common.model_of(&chain)?;
    let failed =
        |path: &std::path::Path, e: std::io::Error| CliError::Input(format!("cannot write {}: {e}", path.display()));
    if let Some(dir) = a.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| failed(dir, e))?;
    }
    let mut csv = match &a.csv {
        Some(path) => Some(std::io::BufWriter::new(std::fs::File::create(path).map_err(|e| failed(path, e))?)),
        None => None,
    };
    if let Some(w) = csv.as_mut() {
        use std::io::Write;
        writeln!(w, "x,y,z").map_err(|e| failed(a.csv.as_deref().unwrap_or(std::path::Path::new("csv")), e))?;
    }
    // indicatif draws only when stderr is a terminal
    let bar = ProgressBar::new(a.samples as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:30} {pos}/{len} samples").unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let started = Instant::now();
    let density = crate::workspace::sample(
        &model,
        &chain,
        a.samples,
        a.seed,
        csv.as_mut().map(|w| w as &mut dyn std::io::Write),
        |done| bar.set_position(done as u64),
    )?;
    let sampled = started.elapsed().as_secs_f64();
    bar.finish_and_clear();
    if let Some(mut w) = csv {
        use std::io::Write;
        let path = a.csv.as_deref().unwrap_or(std::path::Path::new("csv"));
        w.flush().map_err(|e| failed(path, e))?;
    }
    let title = format!(
        "{}: {} samples, reachable tip positions, to scale (shade: samples per bin, log scale)",
        chain.name(),
        a.samples
    );
    crate::workspace::draw_png(&density, &a.out, &title)?;
    let total = started.elapsed().as_secs_f64();
    let rate = a.samples as f64 / sampled;
    let threads = rayon::current_num_threads();
    if a.common.json {
        let mut out = json!({
            "samples": a.samples, "sample_time_s": sampled, "total_time_s": total,
            "samples_per_s": rate, "threads": threads, "png": a.out,
            "x": density.range[0], "y": density.range[1], "z": density.range[2],
        });
        if let Some(path) = &a.csv {
            out["csv"] = json!(path);
        }
        println!("{out}");
    } else {
        println!(
            "{} samples in {sampled:.3} s on {threads} threads: {:.1} million per second; {total:.3} s with the figure",
            a.samples,
            rate / 1e6
        );
        for (axis, r) in ["x", "y", "z"].iter().zip(&density.range) {
            println!("{axis} in [{:.3}, {:.3}] mm", r[0], r[1]);
        }
        println!("wrote {}", a.out.display());
        if let Some(path) = &a.csv {
            println!("wrote {}", path.display());
        }
    }
    Ok(0)
}
