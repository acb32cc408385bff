//! The tendon maps: configuration -> shortening of every tendon, and back.
//!
//! A tendon at angle `sigma` (from the section's x axis) and radius `R` shortens by
//! `dl = R phi cos(delta - sigma) = R (u cos sigma + v sin sigma)` when its section bends
//! (the paper's A9 with the sign of A10 and Eq. 10, paper-notes "Tendons"), and by
//! `L0 - L` when an extensible section shortens. A through-routed tendon sums this over
//! every section it passes, keeping its radius and its angle in the cross section; across
//! an offset that turns about the backbone by `theta`, its angle in the proximal sections is
//! `sigma + theta`. The map is linear in `(u, v, L)`: its inverse is a linear least-squares
//! problem (faer, column-pivoted QR), exact for consistent input and with a residual
//! otherwise.
//!
//! Limitation: a section's twist is not reflected in its tendon lengths (a twisted tendon
//! becomes a helix, whose extra length is of second order in the twist); the tendon maps
//! read and return zero twist.

use faer::Mat;
use faer::linalg::solvers::SolveLstsq;

use crate::error::check_finite;
use crate::{ConfigurationSpace, RobotError, Routing, Section};

/// One tendon's shortening as an affine function of the sections' `(u, v, L)`:
/// `constant + sum over terms (cu u_k + cv v_k + cl L_k)`.
///
/// ```
/// use cc_robot::{Kinematics, presets};
/// let rows = presets::paper_robot().space().tendon_rows().to_vec();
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
    /// use cc_robot::{Kinematics, presets};
    /// let rows = presets::paper_robot().space().tendon_rows().to_vec();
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

/// The rows of every tendon; `turns[k]` is the turn about the backbone of the offsets
/// before section `k`.
pub(crate) fn rows(sections: &[(usize, Section)], turns: &[f64]) -> Vec<TendonRow> {
    let mut rows = Vec::new();
    for (i, (_, s)) in sections.iter().enumerate() {
        let passed = match s.tendons.routing {
            Routing::PerSection => i..=i,
            Routing::Through => 0..=i,
        };
        for (j, sigma) in s.tendons.angles.iter().enumerate() {
            let mut constant = 0.0;
            let terms = passed
                .clone()
                .map(|k| {
                    let (sin, cos) = (sigma + turns[i] - turns[k]).sin_cos();
                    let proximal = &sections[k].1;
                    let cl = if proximal.extension.is_some() {
                        constant += proximal.length;
                        -1.0
                    } else {
                        0.0
                    };
                    (k, [s.tendons.radius * cos, s.tendons.radius * sin, cl])
                })
                .collect();
            rows.push(TendonRow { section: i, tendon: j, constant, terms, max_travel: s.tendons.max_travel });
        }
    }
    rows
}

/// A configuration recovered from tendon shortenings.
///
/// ```
/// use cc_robot::{Kinematics, presets};
/// let space = presets::paper_robot().space().clone();
/// let dl = space.tendon_shortening(&[0.3, 0.2, 0.1, -1.0]).unwrap();
/// let back = space.configuration_from_tendons(&dl).unwrap();
/// assert!((back.q[0] - 0.3).abs() < 1e-12 && back.residual < 1e-9);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct TendonSolution {
    /// The least-squares configuration (twists read 0).
    pub q: Vec<f64>,
    /// Euclidean norm of the misfit (mm): 0 for consistent input.
    pub residual: f64,
}

impl ConfigurationSpace {
    /// The shortening (mm, positive = shorter) of every tendon, grouped by section. A
    /// shortening beyond `f64` (a bend near `1e308` rad) is [`RobotError::Overflow`].
    ///
    /// ```
    /// use cc_robot::{Kinematics, RobotError, presets};
    /// let dl = presets::paper_robot().space().tendon_shortening(&[0.5, 0.0, 0.0, 0.0]).unwrap();
    /// assert!((dl[0][0] - 5.0).abs() < 1e-12); // R phi = 10 mm x 0.5 rad
    /// assert_eq!(dl[1], vec![0.0; 4]);
    /// let e = presets::paper_robot().space().tendon_shortening(&[1e308, 0.0, 0.0, 0.0]).unwrap_err();
    /// assert!(matches!(e, RobotError::Overflow { .. }) && e.to_string().contains("tendon 1 of section 1"));
    /// ```
    pub fn tendon_shortening(&self, q: &[f64]) -> Result<Vec<Vec<f64>>, RobotError> {
        self.check_configuration(q)?;
        let mut out: Vec<Vec<f64>> =
            self.sections().iter().map(|(_, s)| Vec::with_capacity(s.tendons.angles.len())).collect();
        for row in self.tendon_rows() {
            let dl = row.shortening(|k| self.bending(q, k));
            if !dl.is_finite() {
                return Err(RobotError::Overflow {
                    quantity: format!("the shortening of tendon {} of section {}", row.tendon + 1, row.section + 1),
                });
            }
            out[row.section].push(dl);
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
    /// use cc_robot::{Kinematics, presets};
    /// let space = presets::paper_robot().space().clone();
    /// // the paper's convention: tendon 1 (on +x) shortened, tendon 3 lengthened
    /// let sol = space.configuration_from_tendons(&[vec![5.0, 0.0, -5.0, 0.0], vec![0.0; 4]]).unwrap();
    /// assert!((sol.q[0] - 0.5).abs() < 1e-12 && sol.q[1].abs() < 1e-12);
    /// // inconsistent input (all shortened equally, section not extensible) leaves a residual
    /// let bad = space.configuration_from_tendons(&[vec![1.0; 4], vec![0.0; 4]]).unwrap();
    /// assert!((bad.residual - 2.0).abs() < 1e-12);
    /// assert!(space.configuration_from_tendons(&[vec![0.0; 3]]).is_err());
    /// ```
    pub fn configuration_from_tendons(&self, shortening: &[Vec<f64>]) -> Result<TendonSolution, RobotError> {
        let sections = self.sections();
        if shortening.len() != sections.len() {
            return Err(RobotError::TendonSections { expected: sections.len(), got: shortening.len() });
        }
        for (i, ((_, s), dl)) in sections.iter().zip(shortening).enumerate() {
            if dl.len() != s.tendons.angles.len() {
                return Err(RobotError::TendonCount {
                    section: i + 1,
                    expected: s.tendons.angles.len(),
                    got: dl.len(),
                });
            }
            check_finite(dl, &format!("shortening of section {}", i + 1))?;
        }
        // unknowns: (u, v) of every section, then L of every extensible section
        let mut column_of_length = vec![None; sections.len()];
        let mut unknowns = 2 * sections.len();
        for (k, (_, s)) in sections.iter().enumerate() {
            if s.extension.is_some() {
                column_of_length[k] = Some(unknowns);
                unknowns += 1;
            }
        }
        let rows = self.tendon_rows();
        for row in rows {
            // a tendon shortened by its whole rest length (or more) would have no length left
            let rest: f64 = row.terms.iter().map(|(k, _)| sections[*k].1.length).sum();
            let dl = shortening[row.section][row.tendon];
            if dl >= rest {
                return Err(RobotError::TendonTooShort {
                    section: row.section + 1,
                    tendon: row.tendon + 1,
                    shortening: dl,
                    rest_length: rest,
                });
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
        let mut q = Vec::with_capacity(self.dof());
        for (k, (_, s)) in sections.iter().enumerate() {
            let length = column_of_length[k].map_or(s.length, |c| x[(c, 0)]);
            s.push_from_bending_vector(x[(2 * k, 0)], x[(2 * k + 1, 0)], length, 0.0, &mut q);
        }
        Ok(TendonSolution { q, residual })
    }
}
