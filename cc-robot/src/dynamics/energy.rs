//! The rod's mechanical energy at one instant: kinetic, strain and gravitational, integrated
//! over the grid's nodes by the trapezoidal rule (second order in the node spacing). The
//! work of tendons, point loads, damping and drag is not in it: without them (a load let go,
//! tendons slack or at constant tension) BDF-alpha never lets it grow.

use super::grid::{Grid, Mark};
use super::pde::{Material, State};

/// Energies in N mm (= mJ).
///
/// ```
/// let e = cc_robot::dynamics::Energy { kinetic: 1.0, strain: 2.0, gravity: -0.5 };
/// assert_eq!(e.total(), 2.5);
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Energy {
    /// `1/2 rho A |q|^2 + 1/2 w . rho J w`, integrated (N mm).
    pub kinetic: f64,
    /// `1/2 (v - e3) . K_se (v - e3) + 1/2 u . K_bt u`, integrated (N mm).
    pub strain: f64,
    /// `-rho A g . p`, integrated (N mm; 0 at the base's height).
    pub gravity: f64,
}

impl Energy {
    /// Kinetic plus strain plus gravitational (N mm).
    ///
    /// ```
    /// assert_eq!(cc_robot::dynamics::Energy::default().total(), 0.0);
    /// ```
    #[must_use]
    pub fn total(&self) -> f64 {
        self.kinetic + self.strain + self.gravity
    }
}

/// The three densities (N mm per mm) at a node of `material`.
fn densities(y: &State<f64>, m: &Material) -> [f64; 3] {
    let (v, u, q, w) = (&y[7..10], &y[10..13], &y[13..16], &y[16..19]);
    let mut kinetic = 0.0;
    let mut strain = 0.0;
    for i in 0..3 {
        kinetic += 0.5 * (m.rho_a * q[i] * q[i] + m.rho_j[i] * w[i] * w[i]);
        let shear = v[i] - if i == 2 { 1.0 } else { 0.0 };
        strain += 0.5 * (m.kse[i] * shear * shear + m.kbt[i] * u[i] * u[i]);
    }
    let gravity = -(0..3).map(|i| m.force[i] * y[i]).sum::<f64>();
    [kinetic, strain, gravity]
}

/// The energy of the states `columns` on `grid` with the segments' `materials`.
pub(crate) fn energy(grid: &Grid, materials: &[Material], columns: &[State<f64>]) -> Energy {
    let mut total = [0.0; 3];
    let mut nodes = grid.node_columns.iter();
    let mut before = nodes.next().map(|&c| columns[c]);
    for piece in &grid.pieces {
        let m = &materials[piece.segment];
        // the piece's steps (the last ends at the piece's end, before any jump there), then
        // at a point load or a section end the next piece's first column, after the jump
        // at the same arc length: an interval of length 0
        let jumps = matches!(piece.mark, Mark::Point(_) | Mark::SectionEnd);
        for k in 0..piece.steps + usize::from(jumps) {
            let (Some(a), Some(&next)) = (before, nodes.next()) else { return sum(total) };
            let b = columns[next];
            let h = if k < piece.steps { piece.h } else { 0.0 };
            let (da, db) = (densities(&a, m), densities(&b, m));
            for i in 0..3 {
                total[i] += 0.5 * h * (da[i] + db[i]);
            }
            before = Some(b);
        }
    }
    sum(total)
}

fn sum(t: [f64; 3]) -> Energy {
    Energy { kinetic: t[0], strain: t[1], gravity: t[2] }
}
