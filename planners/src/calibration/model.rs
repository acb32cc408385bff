//! The measurement model: from the tendons' commanded pulls to the measured point, generic
//! over the scalar so that the robot's parameters can be dual numbers.
//!
//! Each section is an arc (`cc_robot::arc::arc_pose_uv`, the model's own pose code) of
//! bending vector `b_k = (u_k, v_k)`; a tendon `i` of section `j` at angle `sigma_i` and
//! radius `r_i` is shortened by `s_i = sum_{k = first_i..=j} r_i (u_k cos sigma_i + v_k sin sigma_i)`
//! (through-routed tendons sum over the sections they pass). Two ways to get `b` from the
//! pulls `p_i = d_i + delta_i` (command plus the tendon's zero):
//!
//! - `cc`: the tendon map's inverse, section by section, each section's common-mode
//!   shortening `c_k` absorbed (`s_i + sum c_k = p_i` in least squares): what a
//!   kinematics-only model does; a released tendon (negative pull) is taken to push.
//! - `cc-slack`: tendons only pull. The backbone takes the least elastic energy
//!   `sum (E I / L)_k |b_k|^2 / 2 + (E A / L)_k c_k^2 / 2` (bending, and the compression
//!   `c_k` of each section, which shortens every tendon crossing it) with every tendon at
//!   least as short as its pull, `s_i + sum_{k on its path} c_k >= p_i`; the tendons where
//!   this holds with equality are taut, the others slack. (Without the compression, pulling
//!   all three tendons of a section would be infeasible: their shortenings sum to zero.)
//!   With tendon compliance `C` (mm/N) each tendon may also stretch by `e_i` at the energy
//!   `e_i^2 / (2 C)`: `s_i + sum_k c_k + e_i >= p_i` (its multiplier is then its tension, N).
//!   Solved by clarabel for the active set, then the active set's KKT system
//!   (`z = P^-1 A^T lambda`, `A P^-1 A^T lambda = p`) again on the scalar, so that
//!   derivatives are exact.
//!
//! The measured point is `R(omega) (T_tip m) + t`: the marker `m` in the tip frame, the
//! measurement frame's rotation vector `omega` and translation `t`.

use cc_robot::arc::arc_pose_uv;
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use dq_core::{DualQuaternion, Quaternion, Scalar, vec3};

use super::CalibrationError;

/// Which measurement model.
///
/// ```
/// use planners::calibration::MeasurementModel;
/// assert_eq!(MeasurementModel::parse("cc-slack"), Some(MeasurementModel::CcSlack));
/// assert_eq!(MeasurementModel::Cc.name(), "cc");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MeasurementModel {
    /// Constant curvature through the tendon map's inverse (common mode absorbed).
    Cc,
    /// Constant curvature with slack tendons: least bending energy, every tendon at least
    /// as short as its pull.
    CcSlack,
}

impl MeasurementModel {
    /// `cc` or `cc-slack`.
    ///
    /// ```
    /// assert_eq!(planners::calibration::MeasurementModel::CcSlack.name(), "cc-slack");
    /// ```
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Cc => "cc",
            Self::CcSlack => "cc-slack",
        }
    }

    /// Parses `cc` or `cc-slack`.
    ///
    /// ```
    /// assert_eq!(planners::calibration::MeasurementModel::parse("fem"), None);
    /// ```
    #[must_use]
    pub fn parse(word: &str) -> Option<Self> {
        match word {
            "cc" => Some(Self::Cc),
            "cc-slack" => Some(Self::CcSlack),
            _ => None,
        }
    }
}

/// One tendon as the model sees it.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct TendonGeometry {
    /// Its section.
    pub section: usize,
    /// The first section it passes.
    pub first: usize,
    /// Its nominal angle (rad).
    pub angle: f64,
}

/// The robot's nominal geometry, read once from its description.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Geometry {
    pub names: Vec<String>,
    pub lengths: Vec<f64>,
    pub radius: Vec<f64>,
    /// `E I` per section (N mm^2), 1 where the section has no mechanics.
    pub stiffness: Vec<f64>,
    /// `E A` per section (N), that of a solid rod of radius 0.5 mm of `E` where the section
    /// has no mechanics (a stiff backbone either way).
    pub axial: Vec<f64>,
    pub tendons: Vec<TendonGeometry>,
    pub labels: Vec<String>,
    /// The robot's base.
    pub base: DualQuaternion<f64>,
}

impl Geometry {
    /// The geometry of `chain`: sections only, joined end to end (offsets between sections
    /// and joints are not modelled here).
    pub(crate) fn of(chain: &cc_robot::Chain) -> Result<Self, CalibrationError> {
        use cc_robot::description::LinkSpec;
        let spec = chain.spec();
        let mut geometry = Self {
            names: Vec::new(),
            lengths: Vec::new(),
            radius: Vec::new(),
            stiffness: Vec::new(),
            axial: Vec::new(),
            tendons: Vec::new(),
            labels: Vec::new(),
            base: *chain.base(),
        };
        for (k, link) in spec.links.iter().enumerate() {
            let LinkSpec::Section(s) = link else {
                return Err(CalibrationError::Input(format!(
                    "links[{k}] is not a section: calibration models sections joined end to end"
                )));
            };
            geometry.names.push(s.name.clone());
            geometry.lengths.push(s.length);
            geometry.radius.push(s.tendons.radius);
            geometry.stiffness.push(s.mechanics.map_or(1.0, |m| m.bending_stiffness()));
            // without mechanics: E I = 1 of a rod of 0.5 mm, whose E A is 16 E I (A / I = 4 / r^2)
            geometry.axial.push(s.mechanics.map_or(16.0, |m| m.youngs_modulus * m.area()));
        }
        if geometry.lengths.is_empty() {
            return Err(CalibrationError::Input("the robot has no section to calibrate".to_owned()));
        }
        for row in cc_robot::Kinematics::space(chain).tendon_rows() {
            geometry.tendons.push(TendonGeometry { section: row.section, first: row.first, angle: row.angle });
            geometry.labels.push(row.label());
        }
        Ok(geometry)
    }
}

/// The model's values for one evaluation: the nominal geometry with the parameters applied.
#[derive(Debug, Clone)]
pub(crate) struct Values<S> {
    pub lengths: Vec<S>,
    pub radius: Vec<S>,
    /// Per tendon: its angle (rad).
    pub angles: Vec<S>,
    /// Per tendon: its zero (mm).
    pub offsets: Vec<S>,
    /// Per section: its tendons' compliance (mm of stretch per N of tension), or none
    /// (inextensible tendons).
    pub compliance: Option<Vec<S>>,
    pub rotation: [S; 3],
    pub translation: [S; 3],
    pub marker: [S; 3],
}

/// How `cc-slack` knows its taut tendons.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Taut<'a> {
    /// Found on `f64` here (a QP).
    Find,
    /// Found here, trying this set first: taken if it satisfies the KKT conditions (then it
    /// is the QP's solution: the problem is convex), else a QP.
    Try(&'a [bool]),
    /// Given (found on `f64` before, for the same values).
    Given(&'a [bool]),
}

/// The measured point predicted for the pulls `d` (mm, one per tendon), and for `cc-slack`
/// the taut tendons.
pub(crate) fn predict<S: Scalar>(
    model: MeasurementModel,
    geometry: &Geometry,
    values: &Values<S>,
    d: &[f64],
    taut: Taut<'_>,
) -> ([S; 3], Vec<bool>) {
    let pulls: Vec<S> = d.iter().zip(&values.offsets).map(|(&di, &o)| o + di).collect();
    let (bending, active) = match model {
        MeasurementModel::Cc => (inverse_map(geometry, values, &pulls), Vec::new()),
        MeasurementModel::CcSlack => {
            let active = match taut {
                Taut::Given(a) => a.to_vec(),
                Taut::Try(a) if is_optimal(geometry, values, &pulls, a) => a.to_vec(),
                Taut::Try(_) | Taut::Find => taut_tendons(geometry, values, &pulls),
            };
            (least_energy(geometry, values, &pulls, &active).0, active)
        }
    };
    let mut pose = geometry.base.map(S::from_f64);
    for (k, b) in bending.iter().enumerate() {
        pose = pose * arc_pose_uv(b[0], b[1], values.lengths[k]);
    }
    let tip = pose.transform_point(values.marker);
    let measured = vec3::add(Quaternion::from_rotation_vector(values.rotation).rotate(tip), values.translation);
    (measured, active)
}

/// A tendon's row of the shortening map: its coefficients on `(u_k, v_k)` of every section.
fn row<S: Scalar>(geometry: &Geometry, values: &Values<S>, i: usize) -> Vec<[S; 2]> {
    let t = &geometry.tendons[i];
    let (s, c) = values.angles[i].sin_cos();
    let r = values.radius[t.section];
    (0..geometry.lengths.len())
        .map(|k| if (t.first..=t.section).contains(&k) { [r * c, r * s] } else { [S::zero(), S::zero()] })
        .collect()
}

/// `cc`: section by section, least squares of `(u_k, v_k, c_k)` over the section's tendons,
/// less what the proximal sections already shorten them by.
fn inverse_map<S: Scalar>(geometry: &Geometry, values: &Values<S>, pulls: &[S]) -> Vec<[S; 2]> {
    let sections = geometry.lengths.len();
    let mut bending = vec![[S::zero(); 2]; sections];
    let mut common = vec![S::zero(); sections];
    for k in 0..sections {
        let mut normal = vec![vec![S::zero(); 3]; 3];
        let mut rhs = vec![S::zero(); 3];
        for (i, t) in geometry.tendons.iter().enumerate().filter(|(_, t)| t.section == k) {
            let coefficients = row(geometry, values, i);
            let mut target = pulls[i];
            for j in t.first..k {
                target = target - coefficients[j][0] * bending[j][0] - coefficients[j][1] * bending[j][1] - common[j];
            }
            let a = [coefficients[k][0], coefficients[k][1], S::one()];
            for p in 0..3 {
                for q in 0..3 {
                    normal[p][q] += a[p] * a[q];
                }
                rhs[p] += a[p] * target;
            }
        }
        if let Some(x) = solve_dense(normal, rhs) {
            bending[k] = [x[0], x[1]];
            common[k] = x[2];
        }
    }
    bending
}

/// `P`'s diagonal for the energy `z^T P z / 2` of `z = (b_1, .., b_n, c_1, .., c_n)`: `E I / L`
/// twice per section, then `E A / L` per section.
fn energy_weights<S: Scalar>(geometry: &Geometry, values: &Values<S>) -> Vec<S> {
    let n = geometry.lengths.len();
    let mut p = Vec::with_capacity(3 * n);
    for (k, &ei) in geometry.stiffness.iter().enumerate() {
        let w = S::from_f64(ei) / values.lengths[k];
        p.extend([w, w]);
    }
    for (k, &ea) in geometry.axial.iter().enumerate() {
        p.push(S::from_f64(ea) / values.lengths[k]);
    }
    // the tendons' stretch: energy e^2 / (2 C)
    if let Some(c) = &values.compliance {
        for t in &geometry.tendons {
            p.push(c[t.section].recip());
        }
    }
    p
}

/// A tendon's row of the `cc-slack` constraints over `z`: its bending coefficients, then 1
/// for every section it passes (the section's compression shortens it).
fn qp_row<S: Scalar>(geometry: &Geometry, values: &Values<S>, i: usize) -> Vec<S> {
    let t = &geometry.tendons[i];
    let mut r: Vec<S> = row(geometry, values, i).into_iter().flatten().collect();
    r.extend(
        (0..geometry.lengths.len()).map(|k| if (t.first..=t.section).contains(&k) { S::one() } else { S::zero() }),
    );
    if values.compliance.is_some() {
        // its own stretch lets it be shorter than the pull
        r.extend((0..geometry.tendons.len()).map(|j| if j == i { S::one() } else { S::zero() }));
    }
    r
}

/// `true` when the taut set `active` solves the QP for these values: its KKT solution has
/// non-negative multipliers and shortens every slack tendon at least by its pull (to 1e-9
/// of the largest pull).
fn is_optimal<S: Scalar>(geometry: &Geometry, values: &Values<S>, pulls: &[S], active: &[bool]) -> bool {
    if active.len() != geometry.tendons.len() {
        return false;
    }
    let re = real(values);
    let pulls: Vec<f64> = pulls.iter().map(|p| p.re()).collect();
    let (_, z, lambda) = least_energy(geometry, &re, &pulls, active);
    if lambda.iter().any(|l| *l < 0.0) || (active.iter().any(|a| *a) && lambda.is_empty()) {
        return false;
    }
    let tolerance = 1e-9 * pulls.iter().fold(1.0_f64, |m, p| m.max(p.abs()));
    (0..geometry.tendons.len()).all(|i| {
        active[i] || qp_row(geometry, &re, i).iter().zip(&z).map(|(a, x)| a * x).sum::<f64>() >= pulls[i] - tolerance
    })
}

/// The values on `f64`.
fn real<S: Scalar>(values: &Values<S>) -> Values<f64> {
    Values {
        lengths: values.lengths.iter().map(|v| v.re()).collect(),
        radius: values.radius.iter().map(|v| v.re()).collect(),
        angles: values.angles.iter().map(|v| v.re()).collect(),
        offsets: values.offsets.iter().map(|v| v.re()).collect(),
        compliance: values.compliance.as_ref().map(|c| c.iter().map(|v| v.re()).collect()),
        rotation: values.rotation.map(Scalar::re),
        translation: values.translation.map(Scalar::re),
        marker: values.marker.map(Scalar::re),
    }
}

/// `cc-slack`, given the taut tendons: `z = P^-1 A^T lambda` with
/// `(A P^-1 A^T) lambda = p` over the taut rows. Returns the bending per section, all of `z`,
/// and the taut rows' multipliers (empty when their system is singular).
#[allow(clippy::type_complexity)] // three parts of one solution
fn least_energy<S: Scalar>(
    geometry: &Geometry,
    values: &Values<S>,
    pulls: &[S],
    active: &[bool],
) -> (Vec<[S; 2]>, Vec<S>, Vec<S>) {
    let sections = geometry.lengths.len();
    let p = energy_weights(geometry, values);
    let rows: Vec<(usize, Vec<S>)> = (0..geometry.tendons.len())
        .filter(|&i| active.get(i).copied().unwrap_or(false))
        .map(|i| (i, qp_row(geometry, values, i)))
        .collect();
    let n = rows.len();
    let mut bending = vec![[S::zero(); 2]; sections];
    let mut z = vec![S::zero(); p.len()];
    if n == 0 {
        return (bending, z, Vec::new());
    }
    let mut m = vec![vec![S::zero(); n]; n];
    for (a, (_, ra)) in rows.iter().enumerate() {
        for (b, (_, rb)) in rows.iter().enumerate() {
            m[a][b] = (0..p.len()).fold(S::zero(), |acc, c| acc + ra[c] * rb[c] / p[c]);
        }
    }
    let rhs: Vec<S> = rows.iter().map(|(i, _)| pulls[*i]).collect();
    let Some(lambda) = solve_dense(m, rhs) else {
        return (bending, z, Vec::new());
    };
    for (c, zc) in z.iter_mut().enumerate() {
        *zc = rows.iter().zip(&lambda).fold(S::zero(), |acc, ((_, r), l)| acc + r[c] * *l) / p[c];
    }
    // the bending part of z (the compressions move no point of a constant-length arc)
    for c in 0..2 * sections {
        bending[c / 2][c % 2] = z[c];
    }
    (bending, z, lambda)
}

/// The taut tendons of `cc-slack` on `f64`: the rows of clarabel's solution with a clearly
/// positive multiplier, largest first, each kept only if it is independent of those before
/// (a degenerate vertex has more active rows than unknowns; the kept ones give the same
/// solution and a regular KKT system).
fn taut_tendons<S: Scalar>(geometry: &Geometry, values: &Values<S>, pulls: &[S]) -> Vec<bool> {
    let re = real(values);
    let pulls: Vec<f64> = pulls.iter().map(|p| p.re()).collect();
    let tendons = geometry.tendons.len();
    let mut active = vec![false; tendons];
    // nothing pulls: straight
    if pulls.iter().all(|&p| p <= 0.0) {
        return active;
    }
    let multipliers = clarabel_multipliers(geometry, &re, &pulls).unwrap_or_else(|| pulls.clone());
    let largest = multipliers.iter().fold(0.0_f64, |m, v| m.max(*v));
    let mut order: Vec<usize> = (0..tendons).filter(|&i| multipliers[i] > 1e-7 * largest).collect();
    order.sort_by(|&a, &b| multipliers[b].total_cmp(&multipliers[a]));
    // Gram-Schmidt in the metric P^-1 of the KKT system
    let p = energy_weights(geometry, &re);
    let mut basis: Vec<Vec<f64>> = Vec::new();
    for i in order {
        let mut v: Vec<f64> = qp_row(geometry, &re, i);
        let norm0 = v.iter().zip(&p).map(|(a, w)| a * a / w).sum::<f64>().sqrt();
        for e in &basis {
            let dot: f64 = v.iter().zip(e).zip(&p).map(|((a, b), w)| a * b / w).sum();
            for (a, b) in v.iter_mut().zip(e) {
                *a -= dot * b;
            }
        }
        let norm = v.iter().zip(&p).map(|(a, w)| a * a / w).sum::<f64>().sqrt();
        if norm > 1e-9 * norm0 {
            basis.push(v.iter().map(|a| a / norm).collect());
            active[i] = true;
        }
    }
    active
}

/// clarabel on `min b^T P b / 2` subject to `A b >= p`: each row's multiplier.
fn clarabel_multipliers(geometry: &Geometry, values: &Values<f64>, pulls: &[f64]) -> Option<Vec<f64>> {
    let tendons = geometry.tendons.len();
    let p = energy_weights(geometry, values);
    let n = p.len();
    let pm = CscMatrix::new_from_triplets(n, n, (0..n).collect(), (0..n).collect(), p);
    let (mut ai, mut aj, mut av) = (Vec::new(), Vec::new(), Vec::new());
    for i in 0..tendons {
        for (c, a) in qp_row(geometry, values, i).into_iter().enumerate() {
            if a != 0.0 {
                ai.push(i);
                aj.push(c);
                av.push(-a);
            }
        }
    }
    let am = CscMatrix::new_from_triplets(tendons, n, ai, aj, av);
    let b: Vec<f64> = pulls.iter().map(|p| -p).collect();
    let settings = DefaultSettings { verbose: false, ..DefaultSettings::default() };
    let mut solver =
        DefaultSolver::new(&pm, &vec![0.0; n], &am, &b, &[SupportedConeT::NonnegativeConeT(tendons)], settings).ok()?;
    solver.solve();
    if !matches!(solver.solution.status, SolverStatus::Solved | SolverStatus::AlmostSolved) {
        return None;
    }
    Some(solver.solution.z.clone())
}

/// Solves the square system `a x = b` by Gaussian elimination with partial pivoting on the
/// values, on any scalar; `None` when it is singular.
pub(crate) fn solve_dense<S: Scalar>(mut a: Vec<Vec<S>>, mut b: Vec<S>) -> Option<Vec<S>> {
    let n = b.len();
    for col in 0..n {
        let pivot = (col..n).max_by(|&i, &j| a[i][col].re().abs().total_cmp(&a[j][col].re().abs()))?;
        if a[pivot][col].re() == 0.0 {
            return None;
        }
        a.swap(col, pivot);
        b.swap(col, pivot);
        for r in col + 1..n {
            let f = a[r][col] / a[col][col];
            for c in col..n {
                let v = a[col][c];
                a[r][c] -= f * v;
            }
            let v = b[col];
            b[r] -= f * v;
        }
    }
    let mut x = vec![S::zero(); n];
    for r in (0..n).rev() {
        let mut s = b[r];
        for c in r + 1..n {
            s -= a[r][c] * x[c];
        }
        x[r] = s / a[r][r];
    }
    Some(x)
}
