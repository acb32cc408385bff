//! The spatial grid: the backbone cut at section ends, point loads and stations into pieces
//! of equal steps, about `L / (nodes - 1)` each; and the columns (one per evaluation of the
//! rod's equations: one per Euler step, four per RK4 step, one more after each jump of the
//! internal wrench and at the tip) whose time derivatives the BDF-alpha history keeps.

use crate::statics::rod::Segment;

/// What happens at the end of a piece.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Mark {
    /// A station (its index in the scenario's stations): its pose is recorded.
    Station(usize),
    /// A point load (its index in the rod's inner points): the internal wrench jumps.
    Point(usize),
    /// The end of a segment that is not the last: stiffness and tendons change.
    SectionEnd,
    /// The end of the backbone.
    Tip,
}

/// How the rod's equations are integrated along the arc between nodes.
///
/// ```
/// use cc_robot::dynamics::SpaceIntegrator;
/// assert_eq!(SpaceIntegrator::parse("rk4"), Some(SpaceIntegrator::Rk4));
/// assert_eq!(SpaceIntegrator::Euler.stages(), 1);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SpaceIntegrator {
    /// Explicit Euler, first order: one evaluation per step (Till's examples).
    Euler,
    /// The classical Runge-Kutta method: four evaluations per step, each keeping its own
    /// time history.
    #[default]
    Rk4,
}

impl SpaceIntegrator {
    /// Evaluations of the rod's equations per step.
    ///
    /// ```
    /// assert_eq!(cc_robot::dynamics::SpaceIntegrator::Rk4.stages(), 4);
    /// ```
    #[must_use]
    pub fn stages(self) -> usize {
        match self {
            Self::Euler => 1,
            Self::Rk4 => 4,
        }
    }

    /// `euler` or `rk4`.
    ///
    /// ```
    /// assert_eq!(cc_robot::dynamics::SpaceIntegrator::Euler.name(), "euler");
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Euler => "euler",
            Self::Rk4 => "rk4",
        }
    }

    /// Parses `euler` or `rk4`.
    ///
    /// ```
    /// assert_eq!(cc_robot::dynamics::SpaceIntegrator::parse("rk2"), None);
    /// ```
    #[must_use]
    pub fn parse(word: &str) -> Option<Self> {
        match word {
            "euler" => Some(Self::Euler),
            "rk4" => Some(Self::Rk4),
            _ => None,
        }
    }
}

/// `steps` steps of `h` mm in `segment`, then `mark`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Piece {
    pub segment: usize,
    pub steps: usize,
    pub h: f64,
    pub mark: Mark,
}

/// The pieces from the base to the tip, the number of columns they make, and which columns
/// hold the stations and the nodes.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Grid {
    pub pieces: Vec<Piece>,
    pub columns: usize,
    pub integrator: SpaceIntegrator,
    /// The column of each station.
    pub station_columns: Vec<usize>,
    /// The columns of the nodes' states (the first stage of each step, the state after each
    /// jump, the tip), base to tip.
    pub node_columns: Vec<usize>,
}

impl Grid {
    /// The grid of `segments` with `nodes` nodes (at least 3) spread evenly, cut at the
    /// inner point loads `points` (arc lengths in `(0, L)`) and at `stations` (in `[0, L]`).
    pub(crate) fn new(
        segments: &[Segment],
        nodes: usize,
        points: &[f64],
        stations: &[f64],
        integrator: SpaceIntegrator,
    ) -> Self {
        let length: f64 = segments.iter().map(|s| s.length).sum();
        let ds = length / (nodes - 1) as f64;
        // every cut, in order of arc length: at one arc length, stations come before the
        // jump of a point load, which comes before the end of the section
        let mut cuts: Vec<(f64, u8, Mark)> = Vec::new();
        let mut end = 0.0;
        for (j, s) in segments.iter().enumerate() {
            end += s.length;
            cuts.push((end, 2, if j + 1 == segments.len() { Mark::Tip } else { Mark::SectionEnd }));
        }
        cuts.extend(points.iter().enumerate().map(|(i, &s)| (s, 1, Mark::Point(i))));
        cuts.extend(stations.iter().enumerate().map(|(i, &s)| (s, 0, Mark::Station(i))));
        cuts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let mut pieces = Vec::with_capacity(cuts.len());
        let (mut station_columns, mut node_columns) = (vec![0; stations.len()], Vec::new());
        let (mut segment, mut at, mut segment_end, mut col) = (0, 0.0, segments[0].length, 0);
        for (s, _, mark) in cuts {
            // a station at a section end belongs to the section that ends there
            let span = (s.min(segment_end) - at).max(0.0);
            let steps = if span > 0.0 { ((span / ds).round() as usize).max(1) } else { 0 };
            let h = if steps > 0 { span / steps as f64 } else { 0.0 };
            pieces.push(Piece { segment, steps, h, mark });
            for _ in 0..steps {
                node_columns.push(col);
                col += integrator.stages();
            }
            at += span;
            match mark {
                Mark::Station(i) => station_columns[i] = col,
                Mark::Point(_) => {
                    node_columns.push(col);
                    col += 1;
                }
                Mark::SectionEnd => {
                    node_columns.push(col);
                    col += 1;
                    segment += 1;
                    segment_end += segments[segment].length;
                }
                Mark::Tip => node_columns.push(col),
            }
        }
        Self { pieces, columns: col + 1, integrator, station_columns, node_columns }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn segment(length: f64) -> Segment {
        Segment { length, disks: 1, kse: [1.0; 3], kbt: [1.0; 3], first_tendon: 0, end_tendon: 0 }
    }

    #[test]
    fn one_section_has_nodes_minus_one_steps() {
        let g = Grid::new(&[segment(714.4)], 200, &[], &[], SpaceIntegrator::Euler);
        assert_eq!(g.pieces.len(), 1);
        assert_eq!(g.pieces[0].steps, 199);
        assert_eq!(g.columns, 200);
    }

    #[test]
    fn cuts_make_pieces_and_jumps_make_columns() {
        let g = Grid::new(
            &[segment(300.0), segment(300.0)],
            101,
            &[300.0, 450.0],
            &[0.0, 300.0, 600.0],
            SpaceIntegrator::Euler,
        );
        let marks: Vec<Mark> = g.pieces.iter().map(|p| p.mark).collect();
        assert_eq!(
            marks,
            [
                Mark::Station(0),
                Mark::Station(1),
                Mark::Point(0),
                Mark::SectionEnd,
                Mark::Point(1),
                Mark::Station(2),
                Mark::Tip
            ]
        );
        let steps: usize = g.pieces.iter().map(|p| p.steps).sum();
        assert_eq!(steps, 100);
        assert_eq!(g.columns, 1 + 100 + 3); // two point loads and one section end
        assert_eq!(g.node_columns.len(), g.columns);
        assert_eq!(g.station_columns, [0, 50, 103]);
        let length: f64 = g.pieces.iter().map(|p| p.h * p.steps as f64).sum();
        assert!((length - 600.0).abs() < 1e-12);
        let rk4 = Grid::new(
            &[segment(300.0), segment(300.0)],
            101,
            &[300.0, 450.0],
            &[0.0, 300.0, 600.0],
            SpaceIntegrator::Rk4,
        );
        assert_eq!(rk4.columns, 1 + 4 * 100 + 3);
        assert_eq!(rk4.node_columns.len(), 1 + 100 + 3);
        assert_eq!(rk4.station_columns, [0, 200, 403]);
    }
}
