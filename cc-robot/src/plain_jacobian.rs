//! Jacobians of plain chains (sections of two coordinates each, no offsets): each arc is
//! differentiated alone by forward AD in its own two coordinates, and the product rule
//! carries it through the chain, with the zeros of the arcs:
//!
//! ```text
//! x = B A_1 ... A_n T,    d x / d q_j = (B A_1 ... A_(k-1)) (d A_k / d q_j) (A_(k+1) ... A_n T)
//! ```
//!
//! for coordinate `j` of section `k`. Forward AD through the whole chain carries all the
//! tangents through every arc, most of them zero; this is the same exact derivative.

use dq_core::{DualQuaternion, DualVec, Quaternion};

use crate::arc::ArcPose;
use crate::kinematics::check_configuration;
use crate::{Chain, Coordinates, RobotError};

/// Plain chains of up to this many sections are differentiated this way (stack buffers).
pub(crate) const PLAIN_SECTIONS: usize = 16;

type D2 = DualVec<f64, 2>;

/// The arc's value, and its derivatives in its two coordinates.
#[inline(always)]
fn arc_and_tangents(coordinates: Coordinates, a: f64, b: f64, length: f64) -> (ArcPose<f64>, [ArcPose<f64>; 2]) {
    let arc = crate::section::arc_in(coordinates, D2::seeded(a, 0), D2::seeded(b, 1), D2::constant(length));
    let value = ArcPose { c: arc.c.re, a: arc.a.re, b: arc.b.re, e: arc.e.re };
    let tangent = |j: usize| ArcPose { c: arc.c.eps[j], a: arc.a.eps[j], b: arc.b.eps[j], e: arc.e.eps[j] };
    (value, [tangent(0), tangent(1)])
}

impl Chain {
    /// The plain sections, when the chain's Jacobians are computed by
    /// [`plain_columns`](Self::plain_columns), after checking `q` and the number of columns.
    fn plain_jacobian_sections(&self, q: &[f64], columns: usize) -> Result<Option<&[(Coordinates, f64)]>, RobotError> {
        match self.plain_sections() {
            Some(plain) if plain.len() <= PLAIN_SECTIONS => {
                crate::jacobian::check_columns(columns, q.len())?;
                check_configuration(q, 2 * plain.len())?;
                Ok(Some(plain))
            }
            _ => Ok(None),
        }
    }

    /// The geometric Jacobian (and the pose) of a plain chain, every section read in
    /// `read_as` if given; `None` for other chains.
    pub(crate) fn plain_geometric_into(
        &self,
        q: &[f64],
        columns: &mut [[f64; 6]],
        read_as: Option<Coordinates>,
    ) -> Result<Option<DualQuaternion<f64>>, RobotError> {
        let Some(plain) = self.plain_jacobian_sections(q, columns.len())? else { return Ok(None) };
        Ok(Some(self.plain_columns(plain, read_as, q, |j, x, dx| {
            let (v, w) = (translation_rate(x, dx), angular_rate(&x.real, &dx.real));
            columns[j] = [v[0], v[1], v[2], w[0], w[1], w[2]];
        })))
    }

    /// As [`plain_geometric_into`](Self::plain_geometric_into), the position rows (and the
    /// position).
    pub(crate) fn plain_position_into(
        &self,
        q: &[f64],
        columns: &mut [[f64; 3]],
        read_as: Option<Coordinates>,
    ) -> Result<Option<[f64; 3]>, RobotError> {
        let Some(plain) = self.plain_jacobian_sections(q, columns.len())? else { return Ok(None) };
        let x = self.plain_columns(plain, read_as, q, |j, x, dx| columns[j] = translation_rate(x, dx));
        Ok(Some(x.translation()))
    }

    /// As [`plain_geometric_into`](Self::plain_geometric_into), the 8 rows of `d x / d q`.
    pub(crate) fn plain_dual_quaternion_into(
        &self,
        q: &[f64],
        columns: &mut [[f64; 8]],
        read_as: Option<Coordinates>,
    ) -> Result<Option<DualQuaternion<f64>>, RobotError> {
        let Some(plain) = self.plain_jacobian_sections(q, columns.len())? else { return Ok(None) };
        Ok(Some(self.plain_columns(plain, read_as, q, |j, _, dx| columns[j] = dx.to_array())))
    }

    /// Calls `column(j, x, d x / d q_j)` for every coordinate `j` and returns the pose `x`
    /// (the same value as `pose`, or as `pose_bending_vector` when `read_as` is
    /// `BendingVector`: every section read in `read_as` if given). `plain` holds at most
    /// [`PLAIN_SECTIONS`] sections and `q` is two finite coordinates per section.
    fn plain_columns(
        &self,
        plain: &[(Coordinates, f64)],
        read_as: Option<Coordinates>,
        q: &[f64],
        column: impl FnMut(usize, &DualQuaternion<f64>, &DualQuaternion<f64>),
    ) -> DualQuaternion<f64> {
        // buffers sized to the chain
        match plain.len() {
            0..=2 => self.plain_columns_in::<2, 3>(plain, read_as, q, column),
            3..=4 => self.plain_columns_in::<4, 5>(plain, read_as, q, column),
            5..=8 => self.plain_columns_in::<8, 9>(plain, read_as, q, column),
            _ => self.plain_columns_in::<PLAIN_SECTIONS, { PLAIN_SECTIONS + 1 }>(plain, read_as, q, column),
        }
    }

    /// [`plain_columns`](Self::plain_columns) with buffers of `M` arcs and `P = M + 1` poses.
    #[inline(always)]
    fn plain_columns_in<const M: usize, const P: usize>(
        &self,
        plain: &[(Coordinates, f64)],
        read_as: Option<Coordinates>,
        q: &[f64],
        mut column: impl FnMut(usize, &DualQuaternion<f64>, &DualQuaternion<f64>),
    ) -> DualQuaternion<f64> {
        let n = plain.len();
        let zero = ArcPose { c: 0.0, a: 0.0, b: 0.0, e: 0.0 };
        let (mut value, mut tangent) = ([zero; M], [[zero; 2]; M]);
        for (k, &(coordinates, length)) in plain.iter().enumerate() {
            let coordinates = read_as.unwrap_or(coordinates);
            (value[k], tangent[k]) = arc_and_tangents(coordinates, q[2 * k], q[2 * k + 1], length);
        }
        let fused = self.base_is_identity() && n >= 2;
        // before[k]: the pose before arc k, composed as `pose` composes it
        let mut before = [DualQuaternion::identity(); P];
        before[0] = *self.base();
        let end = self.compose_plain(n, |k| value[k], |k, x| before[k] = *x);
        // rest[k]: the arcs from k on and the tool (only rest[1..] is used, rest[2..] if fused)
        let mut rest = [DualQuaternion::identity(); P];
        rest[n] = *self.tool();
        for k in (if fused { 2 } else { 1 }..n).rev() {
            rest[k] =
                if k + 1 == n && self.tool_is_identity() { value[k].pose() } else { value[k].pose() * rest[k + 1] };
        }
        let then_rest = |y: DualQuaternion<f64>, from: usize| {
            if from == n && self.tool_is_identity() { y } else { y * rest[from] }
        };
        let x = self.with_tool(end);
        for k in 0..n {
            for (j, t) in tangent[k].iter().enumerate() {
                let dx = match k {
                    0 if fused => then_rest(t.then(&value[1]), 2),
                    0 if self.base_is_identity() => then_rest(t.pose(), 1),
                    1 if fused => then_rest(value[0].then(t), 2),
                    _ => then_rest(t.after(&before[k]), k + 1),
                };
                column(2 * k + j, &x, &dx);
            }
        }
        x
    }
}

/// `vec(p q*) = q_w p_v - p_w q_v - p_v x q_v`, without the scalar part.
#[inline(always)]
fn vector_of_product_with_conjugate(p: &Quaternion<f64>, q: &Quaternion<f64>) -> [f64; 3] {
    let (pv, qv) = ([p.x, p.y, p.z], [q.x, q.y, q.z]);
    let c = dq_core::vec3::cross(pv, qv);
    std::array::from_fn(|i| q.w * pv[i] - p.w * qv[i] - c[i])
}

/// The rate of the translation `2 vec(d r*)` of `x` along `dx`.
#[inline(always)]
fn translation_rate(x: &DualQuaternion<f64>, dx: &DualQuaternion<f64>) -> [f64; 3] {
    let a = vector_of_product_with_conjugate(&dx.dual, &x.real);
    let b = vector_of_product_with_conjugate(&x.dual, &dx.real);
    std::array::from_fn(|i| 2.0 * (a[i] + b[i]))
}

/// The angular velocity `2 vec(dr r*)` of rotation `r` along `dr`.
#[inline(always)]
fn angular_rate(r: &Quaternion<f64>, dr: &Quaternion<f64>) -> [f64; 3] {
    vector_of_product_with_conjugate(dr, r).map(|c| 2.0 * c)
}
