//! Jacobians of plain chains (sections of two coordinates each, no offsets): each arc is
//! differentiated alone by forward AD in its own two coordinates, and the chain carries
//! the arc's motion to the tip. For the dual-quaternion Jacobian, by the product rule with
//! the zeros of the arcs:
//!
//! ```text
//! x = B A_1 ... A_n T,    d x / d q_j = (B A_1 ... A_(k-1)) (d A_k / d q_j) (A_(k+1) ... A_n T)
//! ```
//!
//! for coordinate `j` of section `k`. For the geometric and position Jacobians, by the
//! arc's twist (see `arc_twist`): with `P = B A_1 ... A_(k-1) = (R, p)`,
//!
//! ```text
//! w_j = R w_local,    v_j = R v_local + w_j x (tip - p)
//! ```
//!
//! which needs no products after the arc. Forward AD through the whole chain carries all
//! the tangents through every arc, most of them zero; these are the same exact derivatives
//! (a test compares them).

use dq_core::vec3::{add, cross, sub};
use dq_core::{DualQuaternion, DualVec, Scalar};
use nalgebra::SMatrix;

use crate::chain::Chain;
#[cfg(target_arch = "x86_64")]
use crate::cpu::has_avx2_fma;
use crate::error::RobotError;
use crate::error::check_configuration;
use crate::model::Coordinates;
use crate::model::arc::ArcPose;

/// Plain chains of up to this many sections are differentiated this way (stack buffers).
pub(crate) const PLAIN_SECTIONS: usize = 16;

/// The arc's value, and its derivatives in its two coordinates.
#[inline(always)]
fn arc_and_tangents<S: Scalar>(coordinates: Coordinates, a: S, b: S, length: f64) -> (ArcPose<S>, [ArcPose<S>; 2]) {
    type D2<S> = DualVec<S, 2>;
    let length = D2::constant(S::from_f64(length));
    let arc = crate::model::arc_in(coordinates, D2::seeded(a, 0), D2::seeded(b, 1), length);
    let value = ArcPose { c: arc.c.re, a: arc.a.re, b: arc.b.re, e: arc.e.re };
    let tangent = |j: usize| ArcPose { c: arc.c.eps[j], a: arc.a.eps[j], b: arc.b.eps[j], e: arc.e.eps[j] };
    (value, [tangent(0), tangent(1)])
}

impl Chain {
    /// The plain sections, when the chain's Jacobians are computed arc by arc
    /// ([`plain_columns`](Self::plain_columns), [`plain_twists`](Self::plain_twists)), after
    /// checking `q` and the number of columns.
    fn plain_jacobian_sections(&self, q: &[f64], columns: usize) -> Result<Option<&[(Coordinates, f64)]>, RobotError> {
        match self.plain_sections() {
            Some(plain) if plain.len() <= PLAIN_SECTIONS => {
                crate::kinematics::ad::check_columns(columns, q.len())?;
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
        Ok(Some(self.plain_twists(plain, read_as, q, |j, v, w| {
            columns[j] = [v[0], v[1], v[2], w[0], w[1], w[2]];
        })))
    }

    /// As [`plain_geometric_into`](Self::plain_geometric_into), into a fixed-size matrix.
    pub(crate) fn plain_geometric_fixed<const N: usize>(
        &self,
        q: &[f64; N],
        m: &mut SMatrix<f64, 6, N>,
    ) -> Result<Option<DualQuaternion<f64>>, RobotError> {
        let Some(plain) = self.plain_jacobian_sections(q, N)? else { return Ok(None) };
        Ok(Some(self.plain_twists(plain, None, q, |j, v, w| {
            m.fixed_view_mut::<3, 1>(0, j).copy_from_slice(&v);
            m.fixed_view_mut::<3, 1>(3, j).copy_from_slice(&w);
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
        let x = self.plain_twists(plain, read_as, q, |j, v, _| columns[j] = v);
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

    /// Calls `column(j, v, w)` with the tip's linear and angular velocity (base frame) along
    /// every coordinate `j`, and returns the pose (the same value as `pose`): see
    /// [`arc_twist`] for the formula. The arguments are those of
    /// [`plain_columns`](Self::plain_columns). On a CPU with AVX2 and FMA this runs the
    /// copy compiled for them, with the same bits (see `crate::cpu`).
    fn plain_twists(
        &self,
        plain: &[(Coordinates, f64)],
        read_as: Option<Coordinates>,
        q: &[f64],
        column: impl FnMut(usize, [f64; 3], [f64; 3]),
    ) -> DualQuaternion<f64> {
        #[cfg(target_arch = "x86_64")]
        if has_avx2_fma() {
            // SAFETY: the CPU has AVX2 and FMA
            return unsafe { self.plain_twists_avx2(plain, read_as, q, column) };
        }
        self.plain_twists_sized(plain, read_as, q, column)
    }

    /// [`plain_twists_sized`](Self::plain_twists_sized) compiled for AVX2 and FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn plain_twists_avx2(
        &self,
        plain: &[(Coordinates, f64)],
        read_as: Option<Coordinates>,
        q: &[f64],
        column: impl FnMut(usize, [f64; 3], [f64; 3]),
    ) -> DualQuaternion<f64> {
        self.plain_twists_sized(plain, read_as, q, column)
    }

    /// [`plain_twists`](Self::plain_twists) on buffers sized to the chain, over any scalar
    /// (code generation traces it with expressions).
    #[inline(always)]
    pub(crate) fn plain_twists_sized<S: Scalar>(
        &self,
        plain: &[(Coordinates, f64)],
        read_as: Option<Coordinates>,
        q: &[S],
        column: impl FnMut(usize, [S; 3], [S; 3]),
    ) -> DualQuaternion<S> {
        match plain.len() {
            0..=2 => self.plain_twists_in::<S, 2, 3>(plain, read_as, q, column),
            3..=4 => self.plain_twists_in::<S, 4, 5>(plain, read_as, q, column),
            5..=8 => self.plain_twists_in::<S, 8, 9>(plain, read_as, q, column),
            _ => self.plain_twists_in::<S, PLAIN_SECTIONS, { PLAIN_SECTIONS + 1 }>(plain, read_as, q, column),
        }
    }

    /// [`plain_twists`](Self::plain_twists) with buffers of `M` arcs and `P = M + 1` poses.
    #[inline(always)]
    fn plain_twists_in<S: Scalar, const M: usize, const P: usize>(
        &self,
        plain: &[(Coordinates, f64)],
        read_as: Option<Coordinates>,
        q: &[S],
        mut column: impl FnMut(usize, [S; 3], [S; 3]),
    ) -> DualQuaternion<S> {
        let n = plain.len();
        let zero = S::zero();
        let zero = ArcPose { c: zero, a: zero, b: zero, e: zero };
        let (mut value, mut tangent) = ([zero; M], [[zero; 2]; M]);
        for (k, &(coordinates, length)) in plain.iter().enumerate() {
            let coordinates = read_as.unwrap_or(coordinates);
            (value[k], tangent[k]) = arc_and_tangents(coordinates, q[2 * k], q[2 * k + 1], length);
        }
        let mut before = [DualQuaternion::identity(); P];
        before[0] = self.base().map(S::from_f64);
        let end = self.compose_plain(n, |k| value[k], |k, x| before[k] = *x);
        let x = self.with_tool(end);
        let tip = x.translation();
        for k in 0..n {
            if k == 0 && self.base_is_identity() {
                // the base frame itself: no rotation, the origin
                for (j, t) in tangent[0].iter().enumerate() {
                    let (v, w) = arc_twist(&value[0], t);
                    column(j, add(v, cross(w, tip)), w);
                }
                continue;
            }
            // after the first arc alone (a base that is the identity), from its four numbers
            let (rotation, origin) = if k == 1 && self.base_is_identity() {
                (value[0].rotation_matrix(), value[0].translation())
            } else {
                (before[k].real.to_rotation_matrix(), before[k].translation())
            };
            let arm = sub(tip, origin);
            for (j, t) in tangent[k].iter().enumerate() {
                let (v, w) = arc_twist(&value[k], t);
                let (v, w) = (times(&rotation, v), times(&rotation, w));
                column(2 * k + j, add(v, cross(w, arm)), w);
            }
        }
        x
    }
}

impl Chain {
    /// The geometric Jacobian's columns of a plain chain with the fewest operations, for
    /// straight-line code (code generation traces it; the library's own path is
    /// [`plain_twists`](Self::plain_twists), whose columns a test compares with these):
    /// with `R_k` the rotation before arc `k`, `p_k` the arc's own tip, `R_Ak` its rotation
    /// and the offsets accumulated from the tip backwards, `t_(n+1)` the tool's translation
    /// and `t_k = p_k + R_Ak t_(k+1)`,
    ///
    /// ```text
    /// w_j = R_k w_local,    v_j = R_k (d p_k / d q_j + w_local x (R_Ak t_(k+1)))
    /// ```
    ///
    /// so the last arc's columns are its rotated position derivatives, and no product with
    /// the tip's dual quaternion is formed. `d p_k / d q_j` is forward AD through the arc's
    /// translation, `w_local` the arc's angular velocity (see [`arc_twist`]; along `phi` in
    /// (phi, delta) its exact form `(-sin delta, cos delta, 0)`). `q` is two coordinates per
    /// section of `plain`.
    pub(crate) fn plain_tip_columns<S: Scalar>(
        &self,
        plain: &[(Coordinates, f64)],
        q: &[S],
        mut column: impl FnMut(usize, [S; 3], [S; 3]),
    ) {
        type D2<S> = DualVec<S, 2>;
        let n = plain.len();
        let mut arcs = Vec::with_capacity(n);
        for (k, &(coordinates, length)) in plain.iter().enumerate() {
            let length = D2::constant(S::from_f64(length));
            arcs.push(crate::model::arc_in(coordinates, D2::seeded(q[2 * k], 0), D2::seeded(q[2 * k + 1], 1), length));
        }
        let value = |arc: &ArcPose<D2<S>>| ArcPose { c: arc.c.re, a: arc.a.re, b: arc.b.re, e: arc.e.re };
        let tangent = |arc: &ArcPose<D2<S>>, j: usize| ArcPose {
            c: arc.c.eps[j],
            a: arc.a.eps[j],
            b: arc.b.eps[j],
            e: arc.e.eps[j],
        };
        // the rotation before each arc (`None`: the identity), the poses composed as `pose`
        // composes them
        let mut before = vec![self.base().map(S::from_f64); n + 1];
        self.compose_plain(n, |k| value(&arcs[k]), |k, x| before[k] = *x);
        let rotations: Vec<Option<[[S; 3]; 3]>> = (0..n)
            .map(|k| match k {
                0 if self.base_is_identity() => None,
                1 if self.base_is_identity() => Some(value(&arcs[0]).rotation_matrix()),
                _ => Some(before[k].real.to_rotation_matrix()),
            })
            .collect();
        let rotate = |r: &Option<[[S; 3]; 3]>, v: [S; 3]| match r {
            Some(m) => times(m, v),
            None => v,
        };
        // from the tip backwards: the offset of the tip from arc k's tip, in arc k's frame
        let mut rest: Option<[S; 3]> = (!self.tool_is_identity()).then(|| self.tool().map(S::from_f64).translation());
        for k in (0..n).rev() {
            let arc = value(&arcs[k]);
            let offset = rest.map(|t| times(&arc.rotation_matrix(), t));
            let position = arcs[k].translation();
            for j in 0..2 {
                let w = match (plain[k].0, j) {
                    // bending about the axis at angle delta + pi/2 in the base plane: exactly
                    // (-sin delta, cos delta, 0) (the quaternion's form rounds its zero)
                    (Coordinates::PhiDelta, 0) => [-q[2 * k + 1].sin(), q[2 * k + 1].cos(), S::zero()],
                    _ => arc_twist(&arc, &tangent(&arcs[k], j)).1,
                };
                let mut v = position.map(|p| p.eps[j]);
                if let Some(o) = offset {
                    v = add(v, cross(w, o));
                }
                let r = &rotations[k];
                column(2 * k + j, rotate(r, v), rotate(r, w));
            }
            let p = position.map(|p| p.re);
            rest = Some(match offset {
                Some(o) => add(p, o),
                None => p,
            });
        }
    }
}

/// The twist of an arc `A` moving along its tangent `dA`, in the frame at the arc's base:
/// `(v, w)` with `w = 2 vec(dA_r A_r*)` and `v = 2 vec(dA A*)_dual`, the velocity of the
/// point at that frame's origin. A point `t` (in that frame) moving with the arc has the
/// velocity `v + w x t`; for the tip behind a pose `P = (R, p)` in the base frame that is
/// `R v + (R w) x (tip - p)`, which [`Chain::plain_twists`] uses. With `A = (c, a, b, 0) +
/// eps (0, 0, 0, e)` and `dA` alike, only twelve products.
#[inline(always)]
fn arc_twist<S: Scalar>(arc: &ArcPose<S>, d: &ArcPose<S>) -> ([S; 3], [S; 3]) {
    let ArcPose { c, a, b, e } = *arc;
    let w = [(c * d.a - a * d.c) * 2.0, (c * d.b - b * d.c) * 2.0, (a * d.b - b * d.a) * 2.0];
    let v = [(b * d.e - e * d.b) * 2.0, (e * d.a - a * d.e) * 2.0, (c * d.e - e * d.c) * 2.0];
    (v, w)
}

/// `m v` for a row-major 3 x 3 matrix.
#[inline(always)]
fn times<S: Scalar>(m: &[[S; 3]; 3], v: [S; 3]) -> [S; 3] {
    std::array::from_fn(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::*;
    use crate::chain::plain_test_chain;

    /// Every column and the pose of `plain_twists`, as bits.
    fn twist_bits(chain: &Chain, q: &[f64], read_as: Option<Coordinates>, avx2: bool) -> Vec<u64> {
        let plain = chain.plain_sections().unwrap();
        let mut bits = Vec::new();
        let column = |j: usize, v: [f64; 3], w: [f64; 3]| {
            bits.extend([j as f64].iter().chain(&v).chain(&w).map(|x| x.to_bits()))
        };
        let x = if avx2 {
            chain.plain_twists(plain, read_as, q, column)
        } else {
            chain.plain_twists_sized(plain, read_as, q, column)
        };
        bits.extend(x.to_array().map(f64::to_bits));
        bits
    }

    #[test]
    fn the_avx2_copy_of_the_twists_gives_the_baseline_bits() {
        if !has_avx2_fma() {
            return; // nothing to compare on this CPU
        }
        for n in [1, 2, 3, 5, 9] {
            for framed in [false, true] {
                let chain = plain_test_chain(n, None, framed);
                for t in 0..20 {
                    let q: Vec<f64> = (0..2 * n).map(|i| ((7 * t + 3 * i) as f64 * 0.37).sin() * 1.4).collect();
                    for read_as in [None, Some(Coordinates::BendingVector)] {
                        assert_eq!(
                            twist_bits(&chain, &q, read_as, true),
                            twist_bits(&chain, &q, read_as, false),
                            "{n} sections"
                        );
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tip_column_tests {
    use crate::chain::plain_test_chain;

    /// The columns code generation traces equal the library's twists, on chains with and
    /// without a base and a tool, in both coordinates, straight included.
    #[test]
    fn tip_columns_equal_the_twists() {
        for n in [1, 2, 3, 5] {
            for framed in [false, true] {
                let chain = plain_test_chain(n, None, framed);
                let plain = chain.plain_sections().unwrap();
                for t in 0..20 {
                    let q: Vec<f64> = if t == 0 {
                        vec![0.0; 2 * n]
                    } else {
                        (0..2 * n).map(|i| ((7 * t + 3 * i) as f64 * 0.37).sin() * 1.4).collect()
                    };
                    let mut expected = vec![[0.0; 6]; 2 * n];
                    chain.plain_twists_sized(plain, None, &q, |j, v, w| {
                        expected[j] = [v[0], v[1], v[2], w[0], w[1], w[2]];
                    });
                    let mut got = vec![[0.0; 6]; 2 * n];
                    chain.plain_tip_columns(plain, &q, |j, v, w| got[j] = [v[0], v[1], v[2], w[0], w[1], w[2]]);
                    for (e, g) in expected.iter().flatten().zip(got.iter().flatten()) {
                        assert!((e - g).abs() <= 1e-10 * (1.0 + e.abs()), "n {n} framed {framed} q {q:?}: {e} vs {g}");
                    }
                }
            }
        }
    }
}
