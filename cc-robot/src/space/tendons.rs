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

use dq_core::{DualVec, Scalar};

use crate::error::RobotError;
use crate::error::check_finite;
use crate::model::Section;
use crate::space::ConfigurationSpace;
use cc_description::Routing;

/// One tendon: which sections it passes, and its place around the backbone. Its shortening
/// is an affine function of the bending vectors and arc lengths `(u_k, v_k, L_k)` of the
/// sections `first..=section` it passes (see [`ConfigurationSpace::tendon_terms`]):
/// `constant + sum_k (R cos(angle - T_k) u_k + R sin(angle - T_k) v_k - [k extensible] L_k)`,
/// `T_k` the turn about the backbone of the offsets before section `k`. Stored in `O(1)`,
/// whatever the number of sections it passes.
///
/// ```
/// use cc_robot::{Kinematics, presets};
/// let space = presets::paper_robot().space().clone();
/// let rows = space.tendon_rows();
/// assert_eq!(rows.len(), 8);
/// assert_eq!(space.tendon_terms(&rows[0]).collect::<Vec<_>>(), [(0, [10.0, 0.0, 0.0])]); // R cos 0, R sin 0
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct TendonRow {
    /// The section the tendon belongs to (0-based, among sections).
    pub section: usize,
    /// Its index within the section's layout.
    pub tendon: usize,
    /// The first section it passes: its own (per-section routing) or the first (through).
    pub first: usize,
    /// Its distance from the backbone (mm).
    pub radius: f64,
    /// Its angle about the backbone in the frame of the first section's base (rad):
    /// `sigma + T_section`.
    pub angle: f64,
    /// Where it runs, `radius (cos angle, sin angle)` (mm), computed once.
    pub position: [f64; 2],
    /// The constant part (mm): the rest lengths of the extensible sections it passes.
    pub constant: f64,
    /// Its travel limit (mm), if any.
    pub max_travel: Option<f64>,
}

impl TendonRow {
    /// The tendon's label `l<section>.<tendon>` (both from 1), as in plans and `ccrobot
    /// tendons`.
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// let space = presets::paper_robot().space().clone();
    /// assert_eq!(space.tendon_rows()[5].label(), "l2.2");
    /// ```
    #[must_use]
    pub fn label(&self) -> String {
        format!("l{}.{}", self.section + 1, self.tendon + 1)
    }
}

/// The rows of every tendon, section by section; `turns[k]` is the turn about the backbone
/// of the offsets before section `k`. `O(sections + tendons)`.
/// Coordinates up to which [`ConfigurationSpace::tendon_motion`] keeps its jets on the stack.
const STACK_DOF: usize = 32;

pub(crate) fn rows(sections: &[(usize, Section)], turns: &[f64]) -> Vec<TendonRow> {
    // rest lengths of the extensible sections, summed from the base
    let mut rest = vec![0.0; sections.len() + 1];
    for (k, (_, s)) in sections.iter().enumerate() {
        rest[k + 1] = rest[k] + if s.extension.is_some() { s.length } else { 0.0 };
    }
    let mut rows = Vec::new();
    for (i, (_, s)) in sections.iter().enumerate() {
        let first = match s.tendons.routing {
            Routing::PerSection => i,
            Routing::Through => 0,
        };
        for (j, sigma) in s.tendons.angles.iter().enumerate() {
            let angle = sigma + turns[i];
            let (sin, cos) = angle.sin_cos();
            rows.push(TendonRow {
                section: i,
                tendon: j,
                first,
                radius: s.tendons.radius,
                angle,
                position: [s.tendons.radius * cos, s.tendons.radius * sin],
                constant: rest[i + 1] - rest[first],
                max_travel: s.tendons.max_travel,
            });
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
    /// The least-squares configuration, one value per coordinate of the robot; the
    /// coordinates the tendons do not determine ([`undetermined`](Self::undetermined)) read
    /// their straight value (a joint 0 or its limit nearer 0, a twist 0).
    pub q: Vec<f64>,
    /// Euclidean norm of the misfit (mm): 0 for consistent input.
    pub residual: f64,
    /// The indices of the coordinates the tendons do not determine: joints and twists.
    pub undetermined: Vec<usize>,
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
        let mut overflow = None;
        self.for_each_tendon_shortening(q, |_, row, dl| {
            if !dl.is_finite() && overflow.is_none() {
                overflow = Some((row.tendon, row.section));
            }
            out[row.section].push(dl);
        });
        if let Some((tendon, section)) = overflow {
            return Err(RobotError::Overflow {
                quantity: format!("the shortening of tendon {} of section {}", tendon + 1, section + 1),
            });
        }
        Ok(out)
    }

    /// The coefficients `[on u_k, on v_k, on L_k]` of section `k`'s bending vector and arc
    /// length in `row`'s shortening (`k` among the sections it passes).
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// let space = presets::paper_robot_through_routing().space().clone();
    /// let distal = &space.tendon_rows()[4]; // tendon 1 of section 2, through section 1
    /// assert_eq!(space.tendon_coefficients(distal, 0), [10.0, 0.0, 0.0]);
    /// ```
    #[must_use]
    pub fn tendon_coefficients(&self, row: &TendonRow, k: usize) -> [f64; 3] {
        let (sin, cos) = (row.angle - self.turns()[k]).sin_cos();
        let cl = if self.sections()[k].1.extension.is_some() { -1.0 } else { 0.0 };
        [row.radius * cos, row.radius * sin, cl]
    }

    /// `(k, coefficients)` for every section `k` that `row` passes, base first.
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// let space = presets::paper_robot_through_routing().space().clone();
    /// assert_eq!(space.tendon_terms(&space.tendon_rows()[4]).count(), 2);
    /// ```
    pub fn tendon_terms<'a>(&'a self, row: &'a TendonRow) -> impl Iterator<Item = (usize, [f64; 3])> + 'a {
        (row.first..=row.section).map(move |k| (k, self.tendon_coefficients(row, k)))
    }

    /// `(coordinate index, coefficient)` of `row`'s shortening in this space's coordinates
    /// when every section it passes is read in `(u, v)`: the shortening is then the row's
    /// constant plus these terms (affine), and they are its gradient. The constraint rows of
    /// tendon travel in the QP of IK and in a plan's rate law.
    ///
    /// ```
    /// use cc_robot::{Coordinates, Kinematics, presets};
    /// let uv = presets::paper_robot_through_routing().with_coordinates(Coordinates::BendingVector);
    /// let space = uv.space();
    /// assert_eq!(space.tendon_gradient(&space.tendon_rows()[4]), [(0, 10.0), (1, 0.0), (2, 10.0), (3, 0.0)]);
    /// ```
    #[must_use]
    pub fn tendon_gradient(&self, row: &TendonRow) -> Vec<(usize, f64)> {
        let mut gradient = Vec::new();
        for (k, [cu, cv, cl]) in self.tendon_terms(row) {
            let (at, s) = &self.sections()[k];
            gradient.push((*at, cu));
            gradient.push((at + 1, cv));
            if let Some(i) = s.layout().length_index() {
                gradient.push((at + i, cl));
            }
        }
        gradient
    }

    /// Calls `f(index, row, shortening)` for every tendon row in order, from running sums of
    /// the sections' bends turned into the base's frame and of their extensions: `O(sections
    /// + tendons)` whatever the routing, and no allocation (it runs in solvers' inner loops).
    /// Generic over the scalar, so forward AD through it gives the tendon Jacobian
    /// ([`Kinematics::tendon_jacobian`](crate::Kinematics::tendon_jacobian)) and nested AD its
    /// derivatives. `q` has this space's length.
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// let space = presets::paper_robot_through_routing().space().clone();
    /// let mut dl = Vec::new();
    /// space.for_each_tendon_shortening(&[0.5, 0.0, 0.0, 0.0], |_, _, d: f64| dl.push(d));
    /// assert!((dl[4] - 5.0).abs() < 1e-12); // the distal tendon feels the proximal bend
    /// ```
    pub fn for_each_tendon_shortening<S: Scalar>(&self, q: &[S], mut f: impl FnMut(usize, &TendonRow, S)) {
        // Z, E up to the current section, and up to the one before
        let zero = S::zero();
        let (mut z, mut e) = ([zero; 2], zero);
        let (mut z_before, mut e_before) = ([zero; 2], zero);
        let mut at = None;
        for (index, row) in self.tendon_rows().iter().enumerate() {
            if at != Some(row.section) {
                for k in at.map_or(0, |a| a + 1)..=row.section {
                    let (u, v, l) = self.bending(q, k);
                    let [sn, cs] = self.turn_sin_cos()[k];
                    let s = &self.sections()[k].1;
                    (z_before, e_before) = (z, e);
                    z = [z[0] + u * cs - v * sn, z[1] + u * sn + v * cs];
                    if s.extension.is_some() {
                        e += l - s.length;
                    }
                }
                at = Some(row.section);
            }
            let d = row.position;
            // `rows` makes `first` the row's own section or the first one
            let (z0, e0) = if row.first == 0 { ([zero; 2], zero) } else { (z_before, e_before) };
            let dl = (z[0] - z0[0]) * d[0] + (z[1] - z0[1]) * d[1] - (e - e0);
            f(index, row, dl);
        }
    }

    /// The shortening of every tendon (mm), flattened in the order of
    /// [`tendon_rows`](Self::tendon_rows) (section by section), written to `out`: generic over
    /// the scalar and allocation-free.
    ///
    /// Errors: [`RobotError::WrongDof`], [`RobotError::NonFinite`], and
    /// [`RobotError::OutputSize`] when `out` is not one entry per tendon.
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// use dq_core::{Dual, Scalar};
    /// let space = presets::paper_robot().space().clone();
    /// // d (shortening of tendon 1) / d phi_1 at phi_1 = 0.5 is the radius, 10 mm
    /// let q = [Dual::variable(0.5), Dual::constant(0.0), Dual::constant(0.0), Dual::constant(0.0)];
    /// let mut dl = [Dual::constant(0.0); 8];
    /// space.tendon_shortenings_into(&q, &mut dl).unwrap();
    /// assert!((dl[0].re - 5.0).abs() < 1e-12 && (dl[0].eps[0] - 10.0).abs() < 1e-12);
    /// ```
    pub fn tendon_shortenings_into<S: Scalar>(&self, q: &[S], out: &mut [S]) -> Result<(), RobotError> {
        crate::error::check_configuration(q, self.dof())?;
        let n = self.tendon_rows().len();
        if out.len() != n {
            return Err(RobotError::OutputSize { expected: n, got: out.len() });
        }
        self.for_each_tendon_shortening(q, |i, _, dl| out[i] = dl);
        Ok(())
    }

    /// The tendon Jacobian `d l / d q` by rows, sparse: for each tendon in the order of
    /// [`tendon_rows`](Self::tendon_rows), `(coordinate, d l / d q_coordinate)` for every
    /// coordinate of the sections it passes (the others are exactly 0), by the chain rule
    /// through each section's bending vector (forward AD on its own coordinates). `O(sections
    /// + entries)`: linear in the sections for tendons routed per section.
    ///
    /// Errors: the configuration's ([`RobotError::WrongDof`], [`RobotError::NonFinite`]).
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// let space = presets::paper_robot().space().clone();
    /// let rows = space.tendon_jacobian_rows(&[0.5, 0.0, 0.0, 0.0]).unwrap();
    /// assert_eq!(rows[0], [(0, 10.0), (1, 0.0)]); // d l_1 / d phi_1 = R cos(delta_1)
    /// assert_eq!(rows[4][0].0, 2); // section 2's tendons depend on section 2 only
    /// ```
    pub fn tendon_jacobian_rows(&self, q: &[f64]) -> Result<Vec<Vec<(usize, f64)>>, RobotError> {
        self.check_configuration(q)?;
        // d (u, v, L) / d (the section's own coordinates), per section
        let local: Vec<[[f64; 4]; 3]> = self
            .sections()
            .iter()
            .map(|(at, s)| {
                let d: [DualVec<f64, 4>; 4] =
                    std::array::from_fn(|i| DualVec::seeded(if i < s.dof() { q[at + i] } else { 0.0 }, i));
                let (u, v, l) = s.bending_vector_of(&d[..s.dof()]);
                [u.eps, v.eps, l.eps]
            })
            .collect();
        Ok(self
            .tendon_rows()
            .iter()
            .map(|row| {
                let mut entries = Vec::new();
                for (k, c) in self.tendon_terms(row) {
                    let (at, s) = &self.sections()[k];
                    let [du, dv, dl] = &local[k];
                    entries.extend((0..s.dof()).map(|i| (at + i, c[0] * du[i] + c[1] * dv[i] + c[2] * dl[i])));
                }
                entries
            })
            .collect())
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
        if let Some(i) = sections.iter().position(|(_, s)| s.tendons.angles.is_empty()) {
            return Err(RobotError::InvalidArgument {
                name: "shortening",
                message: format!(
                    "section {} has no tendons (a plain rod): tendon lengths do not determine its bending",
                    i + 1
                ),
            });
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
        let mut rests = vec![0.0; sections.len() + 1];
        for (k, (_, s)) in sections.iter().enumerate() {
            rests[k + 1] = rests[k] + s.length;
        }
        for row in self.tendon_rows() {
            // a tendon shortened by its whole rest length (or more) would have no length left
            let rest = rests[row.section + 1] - rests[row.first];
            let dl = shortening[row.section][row.tendon];
            if dl >= rest {
                return Err(RobotError::TendonTooShort {
                    section: row.section + 1,
                    tendon: row.tendon + 1,
                    shortening: dl,
                    rest_length: rest,
                });
            }
            // nor lengthen by more than any bend within the limits allows: on each section it
            // passes, its radius times the largest bend, plus the largest extension (rounding
            // at that very bend allowed for)
            let most: f64 = sections[row.first..=row.section]
                .iter()
                .map(|(_, s)| row.radius * s.max_bending + s.extension.map_or(0.0, |r| r[1] - s.length))
                .sum();
            if -dl > most * (1.0 + 1e-12) {
                return Err(RobotError::InvalidArgument {
                    name: "shortening",
                    message: format!(
                        "tendon {} of section {} is lengthened by {} mm, more than any bend within the limits allows ({most} mm)",
                        row.tendon + 1,
                        row.section + 1,
                        // a huge value in exponent form, not three hundred digits
                        if dl.abs() < 1e9 { format!("{}", -dl) } else { format!("{:e}", -dl) }
                    ),
                });
            }
        }
        let (sections_q, residual) = match self.sectionwise_from_tendons(shortening) {
            Some(solution) => solution,
            None => self.whole_from_tendons(shortening),
        };
        Ok(self.whole_configuration(&sections_q, residual))
    }

    /// Every coordinate: the sections' solved ones (each section's in order, as
    /// `push_from_bending_vector` writes them) at their places, the rest straight.
    fn whole_configuration(&self, sections_q: &[f64], residual: f64) -> TendonSolution {
        let mut q = self.straight();
        let mut solved = vec![false; q.len()];
        let mut next = 0;
        for (start, s) in self.sections() {
            let n = s.dof();
            q[*start..start + n].copy_from_slice(&sections_q[next..next + n]);
            solved[*start..start + n].fill(true);
            if let Some(i) = s.layout().twist_index() {
                solved[start + i] = false;
            }
            next += n;
        }
        let undetermined = solved.iter().enumerate().filter(|(_, s)| !**s).map(|(i, _)| i).collect();
        TendonSolution { q, residual, undetermined }
    }

    /// The inverse map as one dense least-squares problem over all sections (faer,
    /// column-pivoted QR): for robots whose structure `sectionwise_from_tendons` does not
    /// cover. Input checked by the caller.
    fn whole_from_tendons(&self, shortening: &[Vec<f64>]) -> (Vec<f64>, f64) {
        let sections = self.sections();
        let rows = self.tendon_rows();
        // unknowns: (u, v) of every section, then L of every extensible section
        let mut column_of_length = vec![None; sections.len()];
        let mut unknowns = 2 * sections.len();
        for (k, (_, s)) in sections.iter().enumerate() {
            if s.extension.is_some() {
                column_of_length[k] = Some(unknowns);
                unknowns += 1;
            }
        }
        let mut a = Mat::<f64>::zeros(rows.len(), unknowns);
        let mut b = Mat::<f64>::zeros(rows.len(), 1);
        for (r, row) in rows.iter().enumerate() {
            b[(r, 0)] = shortening[row.section][row.tendon] - row.constant;
            for (k, [cu, cv, cl]) in self.tendon_terms(row) {
                a[(r, 2 * k)] = cu;
                a[(r, 2 * k + 1)] = cv;
                if let Some(c) = column_of_length[k] {
                    a[(r, c)] = cl;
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
        (q, residual)
    }

    /// The inverse map by independent least squares per section, `O(n)`, where the
    /// structure allows it: every tendon of section `i` sees only the cumulative bend
    /// `Z_i = sum_{k <= i} Rot(T_k) (u_k, v_k)` (`T_k` the turn of the offsets before section
    /// `k`) and the cumulative extension `E_i = sum_{k <= i} (L_k - L0_k)` when every section
    /// after the first routes its tendons through (a per-section tendon of the first section
    /// sees the same), and each section's own `(u, v, L)` when all are routed per section.
    /// The change of unknowns is invertible, so the least-squares solution and residual are
    /// those of the whole system. `None` for other robots (mixed routing, or some but not all
    /// sections extensible with through routing): the caller solves the whole system.
    fn sectionwise_from_tendons(&self, shortening: &[Vec<f64>]) -> Option<(Vec<f64>, f64)> {
        let sections = self.sections();
        let through = sections.iter().skip(1).all(|(_, s)| s.tendons.routing == Routing::Through);
        let per_section = sections.iter().all(|(_, s)| s.tendons.routing == Routing::PerSection);
        let extensible = sections.iter().filter(|(_, s)| s.extension.is_some()).count();
        let cumulative = match (per_section, through) {
            (true, _) => false,
            (false, true) if extensible == 0 || extensible == sections.len() => true,
            _ => return None,
        };
        let turns = self.turns();
        // per section: the solved (Z or b, E or e) of that block
        let mut blocks = Vec::with_capacity(sections.len());
        let mut residual2 = 0.0;
        let mut rows = self.tendon_rows().iter().peekable();
        for (i, (_, s)) in sections.iter().enumerate() {
            let ext = s.extension.is_some();
            let columns = if ext { 3 } else { 2 };
            let count = s.tendons.angles.len();
            let mut a = nalgebra::DMatrix::<f64>::zeros(count, columns);
            let mut b = nalgebra::DVector::<f64>::zeros(count);
            for r in 0..count {
                let row = rows.next()?;
                if row.section != i {
                    return None;
                }
                let own = self.tendon_coefficients(row, i);
                // the coefficients on section i's own (u, v), turned into the base's frame
                let (sn, cs) = turns[i].sin_cos();
                a[(r, 0)] = own[0] * cs - own[1] * sn;
                a[(r, 1)] = own[0] * sn + own[1] * cs;
                if ext {
                    a[(r, 2)] = -1.0;
                }
                // shortening = d . Z - E: the rest lengths in the row's constant cancel
                // those in -(L_k - L0_k)
                b[r] = shortening[i][row.tendon];
            }
            let x = a.clone().svd(true, true).solve(&b, 1e-14).ok()?;
            residual2 += (&a * &x - &b).norm_squared();
            let (z, e) = ([x[0], x[1]], if ext { x[2] } else { 0.0 });
            blocks.push((z, e));
        }
        let mut q = Vec::with_capacity(self.dof());
        let (mut z_before, mut e_before) = ([0.0; 2], 0.0);
        for (i, ((_, s), (z, e))) in sections.iter().zip(&blocks).enumerate() {
            let (bend, ext) =
                if cumulative { ([z[0] - z_before[0], z[1] - z_before[1]], e - e_before) } else { (*z, *e) };
            (z_before, e_before) = (*z, *e);
            let (sn, cs) = turns[i].sin_cos();
            // back from the base's frame: Rot(-T_i)
            let (u, v) = (bend[0] * cs + bend[1] * sn, -bend[0] * sn + bend[1] * cs);
            s.push_from_bending_vector(u, v, s.length + ext, 0.0, &mut q);
        }
        Some((q, residual2.sqrt()))
    }
}

#[cfg(test)]
mod tests {
    use crate::chain::Chain;
    use crate::kinematics::Kinematics;
    use crate::model::Section;
    use cc_description::{Routing, TendonLayout};

    #[test]
    fn sectionwise_and_whole_least_squares_agree_on_noisy_input() {
        let layout = |routing| TendonLayout::new(vec![0.3, 1.9, 3.7, 5.1, 5.9], 6.0).unwrap().with_routing(routing);
        for (routing, extensible) in [(Routing::PerSection, true), (Routing::Through, false), (Routing::Through, true)]
        {
            let mut b = Chain::builder("blocks");
            for k in 0..5 {
                let r = if k == 0 { Routing::PerSection } else { routing };
                let mut s = Section::new(format!("s{k}"), 90.0 + 7.0 * k as f64, layout(r)).unwrap();
                if extensible {
                    s = s.with_extension(50.0, 200.0).unwrap();
                }
                b = b.section(s);
                if k == 1 {
                    let turn = dq_core::Quaternion::from_axis_angle([0.0, 0.0, 1.0], -0.9);
                    b = b.offset(dq_core::DualQuaternion::from_rotation_translation(turn, [0.0, 0.0, 3.0]));
                }
            }
            let space = b.build().unwrap().space().clone();
            let noisy: Vec<Vec<f64>> =
                (0..5).map(|i| (0..5).map(|j| ((i * 5 + j) as f64 * 0.77).sin() * 3.0).collect()).collect();
            let (aq, ar) = space.sectionwise_from_tendons(&noisy).expect("a structured robot");
            let (wq, wr) = space.whole_from_tendons(&noisy);
            assert!((ar - wr).abs() < 1e-9 * (1.0 + wr), "{ar} vs {wr}");
            for (x, y) in aq.iter().zip(&wq) {
                assert!((x - y).abs() < 1e-9 * (1.0 + y.abs()), "{routing:?}: {aq:?} vs {wq:?}");
            }
        }
    }
}

/// Tendon shortenings with their first and second time derivatives along a motion.
///
/// ```
/// use cc_robot::{Kinematics, presets};
/// let space = presets::paper_robot().space().clone();
/// let m = space.tendon_motion(&[0.5, 0.0, 0.0, 0.0], &[1.0, 0.0, 0.0, 0.0], &[0.0; 4]).unwrap();
/// assert!((m.rate[0] - 10.0).abs() < 1e-12); // R phi_dot
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TendonMotion {
    /// Shortenings (mm), in the order of [`ConfigurationSpace::tendon_rows`].
    pub shortening: Vec<f64>,
    /// Their rates (mm/s): `J q_dot`.
    pub rate: Vec<f64>,
    /// Their accelerations (mm/s^2): `J q_ddot + J_dot q_dot`.
    pub acceleration: Vec<f64>,
}

impl ConfigurationSpace {
    /// The tendon shortenings, rates and accelerations of the motion through `q` with
    /// velocity `q_dot` and acceleration `q_ddot`, exactly: one pass of the generic tendon
    /// map on hyper-dual numbers `q + q_dot (e1 + e2) + q_ddot e1 e2`, whose `e1 e2` part
    /// is `d^2 l / dt^2`.
    ///
    /// Errors: a wrong length or a non-finite value in any of the three.
    ///
    /// ```
    /// use cc_robot::{Kinematics, presets};
    /// let space = presets::paper_robot().space().clone();
    /// // phi = 0.5 fixed, delta turning at 1 rad/s: l_1 = R phi cos(delta)
    /// let m = space.tendon_motion(&[0.5, 0.0, 0.0, 0.0], &[0.0, 1.0, 0.0, 0.0], &[0.0; 4]).unwrap();
    /// assert!(m.rate[0].abs() < 1e-12 && (m.acceleration[0] + 5.0).abs() < 1e-12);
    /// ```
    pub fn tendon_motion(&self, q: &[f64], q_dot: &[f64], q_ddot: &[f64]) -> Result<TendonMotion, RobotError> {
        for (v, name) in [(q, "q"), (q_dot, "q_dot"), (q_ddot, "q_ddot")] {
            if v.len() != self.dof() {
                return Err(RobotError::WrongDof { expected: self.dof(), got: v.len() });
            }
            check_finite(v, name)?;
        }
        type Hyper = dq_core::DualVec<dq_core::Dual<f64>, 1>;
        let jet =
            |i: usize| Hyper::new(dq_core::Dual::new(q[i], [q_dot[i]]), [dq_core::Dual::new(q_dot[i], [q_ddot[i]])]);
        // the jets on the stack up to STACK_DOF coordinates
        let mut stack = [Hyper::constant(dq_core::Dual::constant(0.0)); STACK_DOF];
        let heap: Vec<Hyper>;
        let x: &[Hyper] = if q.len() <= STACK_DOF {
            for (i, v) in stack.iter_mut().take(q.len()).enumerate() {
                *v = jet(i);
            }
            &stack[..q.len()]
        } else {
            heap = (0..q.len()).map(jet).collect();
            &heap
        };
        let n = self.tendon_rows().len();
        let mut m = TendonMotion {
            shortening: Vec::with_capacity(n),
            rate: Vec::with_capacity(n),
            acceleration: Vec::with_capacity(n),
        };
        self.for_each_tendon_shortening(x, |_, _, l| {
            m.shortening.push(l.re.re);
            m.rate.push(l.re.eps[0]);
            m.acceleration.push(l.eps[0].eps[0]);
        });
        Ok(m)
    }
}
