//! The chain's tendon maps: configuration -> shortening of every tendon, and back.

use faer::Mat;
use faer::linalg::solvers::SolveLstsq;

use crate::error::check_finite;
use crate::kinematics::check_configuration;
use crate::{Chain, Kinematics, RobotError, Routing};

/// One tendon's shortening as an affine function of the sections' `(u, v, L)`:
/// `constant + sum over terms (cu u_k + cv v_k + cl L_k)`.
///
/// ```
/// let rows = cc_robot::presets::paper_robot().tendon_rows();
/// assert_eq!(rows.len(), 8);
/// assert_eq!(rows[0].terms[0].1, [10.0, 0.0, 0.0]); // R cos 0, R sin 0, no extension
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct TendonRow {
    /// The section the tendon belongs to (0-based, among sections).
    pub section: usize,
    /// Its index within the section's layout.
    pub tendon: usize,
    /// The constant part (mm): the rest lengths of the extensible sections it passes.
    pub constant: f64,
    /// `(section k, [coefficient on u_k, on v_k, on L_k])` for every section it passes.
    pub terms: Vec<(usize, [f64; 3])>,
    /// Its travel limit (mm), if any.
    pub max_travel: Option<f64>,
}

impl TendonRow {
    /// The tendon's shortening (mm) given each section's bending vector and arc length
    /// `(u, v, L)` by section index. Allocation-free, for solvers' inner loops.
    ///
    /// ```
    /// let rows = cc_robot::presets::paper_robot().tendon_rows();
    /// assert!((rows[0].shortening(|_| (0.5, 0.0, 480.0)) - 5.0).abs() < 1e-12);
    /// ```
    #[must_use]
    pub fn shortening(&self, bending: impl Fn(usize) -> (f64, f64, f64)) -> f64 {
        self.constant
            + self
                .terms
                .iter()
                .map(|&(k, [cu, cv, cl])| {
                    let (u, v, l) = bending(k);
                    cu * u + cv * v + cl * l
                })
                .sum::<f64>()
    }
}

/// A configuration recovered from tendon shortenings.
///
/// ```
/// let robot = cc_robot::presets::paper_robot();
/// let dl = robot.tendon_shortening(&[0.3, 0.2, 0.1, -1.0]).unwrap();
/// let back = robot.configuration_from_tendons(&dl).unwrap();
/// assert!((back.q[0] - 0.3).abs() < 1e-12 && back.residual < 1e-9);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct TendonSolution {
    /// The least-squares configuration, in the chain's coordinates (twists read 0).
    pub q: Vec<f64>,
    /// Euclidean norm of the misfit (mm): 0 for consistent input.
    pub residual: f64,
}

impl Chain {
    /// The affine map of every tendon, honouring each layout's routing.
    ///
    /// ```
    /// use cc_robot::presets;
    /// let rows = presets::paper_robot_through_routing().tendon_rows();
    /// assert_eq!(rows[4].terms.len(), 2); // a distal tendon passes both sections
    /// ```
    #[must_use]
    pub fn tendon_rows(&self) -> Vec<TendonRow> {
        let sections: Vec<_> = self.sections().collect();
        let mut rows = Vec::new();
        for (i, s) in sections.iter().enumerate() {
            let passed = match s.tendons.routing {
                Routing::PerSection => i..=i,
                Routing::Through => 0..=i,
            };
            for (j, (cu, cv)) in s.tendons.coefficients().enumerate() {
                let mut constant = 0.0;
                let terms = passed
                    .clone()
                    .map(|k| {
                        let cl = if sections[k].extension.is_some() {
                            constant += sections[k].length;
                            -1.0
                        } else {
                            0.0
                        };
                        (k, [cu, cv, cl])
                    })
                    .collect();
                rows.push(TendonRow { section: i, tendon: j, constant, terms, max_travel: s.tendons.max_travel });
            }
        }
        rows
    }

    /// The shortening (mm, positive = shorter) of every tendon, grouped by section.
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// let dl = robot.tendon_shortening(&[0.5, 0.0, 0.0, 0.0]).unwrap();
    /// assert!((dl[0][0] - 5.0).abs() < 1e-12); // R phi = 10 mm x 0.5 rad
    /// assert_eq!(dl[1], vec![0.0; 4]);
    /// ```
    pub fn tendon_shortening(&self, q: &[f64]) -> Result<Vec<Vec<f64>>, RobotError> {
        check_configuration(q, self.dof())?;
        let uvl: Vec<(f64, f64, f64)> =
            self.sections_with_offsets().map(|(at, s)| s.bending_vector(&q[at..at + s.dof()])).collect();
        let mut out: Vec<Vec<f64>> = self.sections().map(|s| Vec::with_capacity(s.tendons.angles.len())).collect();
        for row in self.tendon_rows() {
            let value = row.shortening(|k| uvl[k]);
            out[row.section].push(value);
        }
        Ok(out)
    }

    /// The configuration whose tendon shortenings best match `shortening` (mm, grouped by
    /// section as returned by [`tendon_shortening`](Self::tendon_shortening)), by linear
    /// least squares in `(u, v, L)` over all tendons at once (faer, column-pivoted QR).
    ///
    /// Errors: wrong number of sections or tendons, non-finite values, and a shortening that
    /// would leave a tendon with no length (at least its rest length).
    ///
    /// ```
    /// let robot = cc_robot::presets::paper_robot();
    /// // the paper's convention: tendon 1 (on +x) shortened, tendon 3 lengthened
    /// let sol = robot.configuration_from_tendons(&[vec![5.0, 0.0, -5.0, 0.0], vec![0.0; 4]]).unwrap();
    /// assert!((sol.q[0] - 0.5).abs() < 1e-12 && sol.q[1].abs() < 1e-12);
    /// // inconsistent input (all shortened equally, section not extensible) leaves a residual
    /// let bad = robot.configuration_from_tendons(&[vec![1.0; 4], vec![0.0; 4]]).unwrap();
    /// assert!((bad.residual - 2.0).abs() < 1e-12);
    /// assert!(robot.configuration_from_tendons(&[vec![0.0; 3]]).is_err());
    /// ```
    pub fn configuration_from_tendons(&self, shortening: &[Vec<f64>]) -> Result<TendonSolution, RobotError> {
        let sections: Vec<_> = self.sections().collect();
        if shortening.len() != sections.len() {
            return Err(RobotError::Tendons(format!(
                "expected shortenings for {} sections, got {}",
                sections.len(),
                shortening.len()
            )));
        }
        for (i, (s, dl)) in sections.iter().zip(shortening).enumerate() {
            if dl.len() != s.tendons.angles.len() {
                return Err(RobotError::Tendons(format!(
                    "section {} has {} tendons, got {} values",
                    i + 1,
                    s.tendons.angles.len(),
                    dl.len()
                )));
            }
            check_finite(dl, &format!("shortening of section {}", i + 1))?;
        }
        // unknowns: (u, v) of every section, then L of every extensible section
        let mut column_of_length = vec![None; sections.len()];
        let mut unknowns = 2 * sections.len();
        for (k, s) in sections.iter().enumerate() {
            if s.extension.is_some() {
                column_of_length[k] = Some(unknowns);
                unknowns += 1;
            }
        }
        let rows = self.tendon_rows();
        for row in &rows {
            // a tendon shortened by its whole rest length (or more) would have no length left
            let rest: f64 = row.terms.iter().map(|(k, _)| sections[*k].length).sum();
            let dl = shortening[row.section][row.tendon];
            if dl >= rest {
                return Err(RobotError::Tendons(format!(
                    "tendon {} of section {} is shortened by {dl} mm, but its rest length is {rest} mm: its length would be {} mm (it must stay positive)",
                    row.tendon + 1,
                    row.section + 1,
                    rest - dl
                )));
            }
        }
        let mut a = Mat::<f64>::zeros(rows.len(), unknowns);
        let mut b = Mat::<f64>::zeros(rows.len(), 1);
        for (r, row) in rows.iter().enumerate() {
            b[(r, 0)] = shortening[row.section][row.tendon] - row.constant;
            for (k, [cu, cv, cl]) in &row.terms {
                a[(r, 2 * k)] = *cu;
                a[(r, 2 * k + 1)] = *cv;
                if let Some(c) = column_of_length[*k] {
                    a[(r, c)] = *cl;
                }
            }
        }
        let mut x = b.clone();
        a.col_piv_qr().solve_lstsq_in_place(&mut x);
        let fit = &a * x.get(..unknowns, ..);
        let residual = (0..rows.len()).map(|r| (fit[(r, 0)] - b[(r, 0)]).powi(2)).sum::<f64>().sqrt();
        let q = sections
            .iter()
            .enumerate()
            .flat_map(|(k, s)| {
                let length = column_of_length[k].map_or(s.length, |c| x[(c, 0)]);
                s.from_bending_vector(x[(2 * k, 0)], x[(2 * k + 1, 0)], length, 0.0)
            })
            .collect();
        Ok(TendonSolution { q, residual })
    }
}
