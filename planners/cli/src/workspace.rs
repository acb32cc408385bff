//! The reachable workspace: seeded samples of the configuration space inside every limit,
//! their tip positions in parallel batches, and density maps of three projections.

use std::io::Write;
use std::path::Path;

use cc_robot::{Chain, Kinematics, Link, Parallelism, RobotError, positions_batch};
use plotters::prelude::*;
use rayon::prelude::*;

use crate::AppError;
use planners::Rng;

/// The histograms of a piece of a block, and its tasks' positions (by task) when a CSV is
/// written.
type Piece = (Density, Vec<(usize, Vec<[f64; 3]>)>);

/// Bins per axis of each density map.
pub const BINS: usize = 240;
/// Samples per parallel task (each with its own seeded generator and histograms).
const TASK: usize = 1 << 16;
/// Draws per sample before a configuration space is declared too thin to sample.
const TRIES: usize = 1000;

/// Counts of tip positions on the x-z, y-z and x-y planes, `BINS x BINS` each, over the cube
/// `center +- half` (mm).
#[derive(Debug, Clone, PartialEq)]
pub struct Density {
    /// Centre of the cube (the base position).
    pub center: [f64; 3],
    /// Half its side (mm): the robot's longest reach.
    pub half: f64,
    /// `maps[k][i * BINS + j]`: projection `k` (x-z, y-z, x-y), horizontal bin `i`, vertical `j`.
    pub maps: [Vec<u64>; 3],
    /// The extreme tip coordinates reached: `[min, max]` per axis.
    pub range: [[f64; 2]; 3],
}

impl Density {
    fn new(center: [f64; 3], half: f64) -> Self {
        let empty = || vec![0; BINS * BINS];
        Self { center, half, maps: [empty(), empty(), empty()], range: [[f64::INFINITY, f64::NEG_INFINITY]; 3] }
    }

    /// Counts every position (bins by one multiplication per coordinate, the scale computed
    /// once), and widens the range to them.
    fn add_all(&mut self, positions: &[[f64; 3]]) {
        let scale = BINS as f64 / (2.0 * self.half);
        let low = self.center.map(|c| c - self.half);
        // below the cube (and NaN) to the first bin, above it to the last
        let bin = |v: f64, axis: usize| (((v - low[axis]) * scale) as usize).min(BINS - 1);
        let [xz, yz, xy] = &mut self.maps;
        for p in positions {
            for (axis, r) in self.range.iter_mut().enumerate() {
                r[0] = r[0].min(p[axis]);
                r[1] = r[1].max(p[axis]);
            }
            let [bx, by, bz] = [bin(p[0], 0), bin(p[1], 1), bin(p[2], 2)];
            xz[bx * BINS + bz] += 1;
            yz[by * BINS + bz] += 1;
            xy[bx * BINS + by] += 1;
        }
    }

    fn merge(mut self, other: Self) -> Self {
        for (a, b) in self.maps.iter_mut().zip(&other.maps) {
            for (x, y) in a.iter_mut().zip(b) {
                *x += y;
            }
        }
        for (a, b) in self.range.iter_mut().zip(&other.range) {
            a[0] = a[0].min(b[0]);
            a[1] = a[1].max(b[1]);
        }
        self
    }
}

/// The longest distance from the base the tip can reach (mm): every section at its longest,
/// every offset, joint and the tool at their lengths.
#[must_use]
pub fn reach(chain: &Chain) -> f64 {
    let links: f64 = chain
        .links()
        .iter()
        .map(|l| match l {
            Link::Section(s) => s.extension.map_or(s.length, |[_, max]| max),
            Link::Offset(o) => dq_core::vec3::norm(o.translation()),
            Link::Joint(j) => j.reach(),
        })
        .sum();
    links + dq_core::vec3::norm(chain.tool().translation())
}

/// A configuration inside every limit, drawn uniformly in the coordinate boxes and kept when
/// it passes every limit (bending discs and wedges, tendon travel).
fn draw(space: &cc_robot::ConfigurationSpace, rng: &mut Rng, q: &mut [f64]) -> Result<(), RobotError> {
    for _ in 0..TRIES {
        for (v, [lo, hi]) in q.iter_mut().zip(space.limits()) {
            *v = rng.range(*lo, *hi);
        }
        if space.within_limits(q) {
            return Ok(());
        }
    }
    Err(RobotError::InvalidArgument {
        name: "robot",
        message: format!(
            "fewer than 1 in {TRIES} configurations of its coordinate boxes are inside its limits: it cannot be sampled"
        ),
    })
}

/// Samples `samples` configurations (seeded: the same seed gives the same samples on any
/// number of cores) and bins their tip positions; `csv` gets every position in sample order.
/// `progress(done)` is called after each block.
pub fn sample<K: Kinematics + Sync>(
    model: &K,
    chain: &Chain,
    samples: usize,
    seed: u64,
    mut csv: Option<&mut dyn Write>,
    mut progress: impl FnMut(usize),
) -> Result<Density, AppError> {
    let space = model.space();
    if let Some((i, _)) = space.limits().iter().enumerate().find(|(_, [lo, hi])| !(lo.is_finite() && hi.is_finite())) {
        return Err(RobotError::InvalidArgument {
            name: "robot",
            message: format!(
                "coordinate {} has an unbounded box: the workspace needs finite limits",
                space.labels()[i]
            ),
        }
        .into());
    }
    let dof = model.dof();
    let mut density = Density::new(chain.base().translation(), reach(chain).max(1e-9));
    // blocks of tasks, so that the CSV keeps the sample order and memory stays bounded
    let per_block = TASK * 16;
    let keep = csv.is_some();
    let mut done = 0;
    while done < samples {
        let block = per_block.min(samples - done);
        let first_task = done / TASK;
        let tasks: Vec<usize> = (0..block.div_ceil(TASK)).collect();
        // each of rayon's pieces of the block counts into one density of its own (not one per
        // task: a density is three maps of BINS^2 counts), merged after; sums and extremes, so
        // the result does not depend on how the block was split
        let pieces: Result<Vec<Piece>, RobotError> = tasks
            .par_iter()
            .try_fold(
                || (Density::new(density.center, density.half), Vec::new()),
                |(mut d, mut kept), &t| {
                    let n = TASK.min(block - t * TASK);
                    let mut rng = Rng::new(seed ^ ((first_task + t) as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
                    let mut qs = vec![0.0; n * dof];
                    for q in qs.chunks_exact_mut(dof) {
                        draw(space, &mut rng, q)?;
                    }
                    let mut positions = vec![[0.0; 3]; n];
                    positions_batch(model, &qs, &mut positions, Parallelism::OneCore)?;
                    d.add_all(&positions);
                    if keep {
                        kept.push((t, positions));
                    }
                    Ok((d, kept))
                },
            )
            .collect();
        let mut kept = Vec::new();
        for (d, positions) in pieces? {
            density = density.merge(d);
            kept.extend(positions);
        }
        if let Some(w) = csv.as_mut() {
            // the CSV in the order of the samples
            kept.sort_by_key(|(t, _)| *t);
            let io = |e: std::io::Error| AppError::Output { path: "the CSV file".into(), message: e.to_string() };
            for p in kept.iter().flat_map(|(_, positions)| positions) {
                writeln!(w, "{},{},{}", p[0], p[1], p[2]).map_err(io)?;
            }
        }
        done += block;
        progress(done);
    }
    Ok(density)
}

/// Draws the three projections side by side, each to scale and framed on the positions
/// reached, shaded by `log(1 + count)` on the viridis map (yellow: many samples per bin;
/// white: never reached), with the colour bar in samples per bin.
pub fn draw_png(density: &Density, path: &Path, title: &str) -> Result<(), AppError> {
    let err = |e: &dyn std::fmt::Display| AppError::Output { path: path.display().to_string(), message: e.to_string() };
    crate::plot::register_font();
    let (c, h) = (density.center, density.half);
    let cell = 2.0 * h / BINS as f64;
    // the reached range, a few bins wider (the whole cube where nothing was reached)
    let fitted = |axis: usize| {
        let [lo, hi] = density.range[axis];
        if lo <= hi { (lo - 3.0 * cell, hi + 3.0 * cell) } else { (c[axis] - h, c[axis] + h) }
    };
    let axes = [(0, 2, "x [mm]", "z [mm]"), (1, 2, "y [mm]", "z [mm]"), (0, 1, "x [mm]", "y [mm]")];
    // panels as wide as their data at one scale: plot heights H, widths H * aspect, plus
    // the label areas and margins (76 x 56 pixels) and 150 pixels for the colour bar
    let aspects = axes.map(|(a, b, ..)| {
        let ((x0, x1), (y0, y1)) = (fitted(a), fitted(b));
        (x1 - x0) / (y1 - y0)
    });
    let width = 1500_u32;
    let plot_height = ((f64::from(width) - 150.0 - 3.0 * 76.0) / aspects.iter().sum::<f64>()).clamp(200.0, 700.0);
    let height = (plot_height + 56.0 + 34.0) as u32;
    let root = BitMapBackend::new(path, (width, height)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let root = root.titled(title, ("sans-serif", 18)).map_err(|e| err(&e))?;
    let (maps_area, bar_area) = root.split_horizontally(width - 150);
    let max = density.maps.iter().flat_map(|m| m.iter()).copied().max().unwrap_or(0).max(1) as f64;
    let shade = |count: f64| (1.0 + count).ln() / (1.0 + max).ln();
    let scale = (f64::from(width) - 150.0) / aspects.iter().map(|a| plot_height * a + 76.0).sum::<f64>();
    let breaks: Vec<i32> = aspects
        .iter()
        .take(2)
        .scan(0.0, |x, a| {
            *x += (plot_height * a + 76.0) * scale;
            Some(*x as i32)
        })
        .collect();
    let areas = maps_area.split_by_breakpoints(breaks, Vec::<i32>::new());
    for ((map, (a, b, xl, yl)), area) in density.maps.iter().zip(axes).zip(areas) {
        let (w, h) = area.dim_in_pixel();
        let pixels = (f64::from(w) - 56.0 - 20.0, f64::from(h) - 36.0 - 20.0);
        let ((x0, x1), (y0, y1)) = crate::plot::to_scale(fitted(a), fitted(b), pixels);
        let mut chart = ChartBuilder::on(&area)
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(56)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| err(&e))?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(xl)
            .y_desc(yl)
            .x_label_formatter(&|v| format!("{v:.0}"))
            .y_label_formatter(&|v| format!("{v:.0}"))
            .label_style(("sans-serif", 12))
            .draw()
            .map_err(|e| err(&e))?;
        let cells = (0..BINS * BINS).filter(|&k| map[k] > 0).map(|k| {
            let (i, j) = (k / BINS, k % BINS);
            let (x, y) = (c[a] - density.half + i as f64 * cell, c[b] - density.half + j as f64 * cell);
            Rectangle::new([(x, y), (x + cell, y + cell)], crate::plot::viridis(shade(map[k] as f64)).filled())
        });
        chart.draw_series(cells).map_err(|e| err(&e))?;
    }
    let ticks = (0..)
        .map(|k| 10f64.powi(k))
        .take_while(|n| *n <= max)
        .map(|n| (shade(n), format!("{n}")))
        .chain(Some((1.0, format!("{max}"))).filter(|_| shade(10f64.powf(max.log10().floor())) < 0.9))
        .collect();
    // the side of a (square) bin; "x 8.0" more did not fit beside the plots
    let bar_title = format!("samples per {cell:.1} mm bin");
    let bar = crate::plot::ColourBar {
        title: &bar_title,
        color_of: &crate::plot::viridis,
        ticks,
        swatches: &[(WHITE, "none")],
    };
    bar.draw(&bar_area, 50, i32::try_from(height).unwrap_or(i32::MAX) - 60).map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))
}
