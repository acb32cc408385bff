//! Composing a chain's links into poses: the general fold and the plain-chain fast path.

use dq_core::{DualQuaternion, Scalar};

use super::{Chain, Link, TwoSections};
use crate::error::{RobotError, check_configuration, configuration_error};
use crate::model::arc::ArcPose;
use crate::model::{Coordinates, arc_in, twisted};

impl Chain {
    /// The tip pose for coordinates `q`, every section read in its own coordinates, or in
    /// `(u, v)` if `UV`: the plain path for plain chains, the fold of the links otherwise.
    /// Inlined whole (see `plain_pose`). Errors: the configuration's length and finiteness.
    #[inline(always)]
    pub(crate) fn evaluate<S: Scalar, const UV: bool>(&self, q: &[S]) -> Result<DualQuaternion<S>, RobotError> {
        if let (Some(two), [a0, b0, a1, b1]) = (&self.two_sections, q) {
            return self.two_arcs::<S, UV>(two, [*a0, *b0, *a1, *b1]).ok_or_else(|| configuration_error(q, 4));
        }
        check_configuration(q, self.space.dof())?;
        Ok(match &self.plain_sections {
            Some(plain) => self.plain_pose::<S, UV>(q, plain),
            None => self.fold_links(q, UV.then_some(Coordinates::BendingVector), |_, _| {}),
        })
    }

    /// The pose of a chain of [`TwoSections`] at `q`, `None` if `q` is not finite: the two
    /// arcs with their coordinates known, so that the four sines and cosines and the
    /// arithmetic are scheduled as one block (the same products as `plain_pose`).
    // inlined whole in optimised builds (the benches' figure); in debug builds, where every
    // inlined copy keeps its own stack slots, a call (the AD dispatch inlines `pose` for
    // several sizes of dual into one frame)
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline)]
    fn two_arcs<S: Scalar, const UV: bool>(&self, two: &TwoSections, q: [S; 4]) -> Option<DualQuaternion<S>> {
        if !S::all_finite(&q) {
            return None;
        }
        let [a0, b0, a1, b1] = q;
        let [l0, l1] = two.lengths.map(S::from_f64);
        let x = match (UV, two.coordinates) {
            (false, Coordinates::PhiDelta) => ArcPose::phi_delta(a0, b0, l0).then(&ArcPose::phi_delta(a1, b1, l1)),
            _ => ArcPose::uv(a0, b0, l0).then(&ArcPose::uv(a1, b1, l1)),
        };
        Some(self.with_tool(x))
    }

    /// Evaluates the chain with every section read in `coordinates` (its own when `None`),
    /// calling `visit` with the frame after every link. `q` has the right length.
    #[inline]
    pub(crate) fn fold_links<S: Scalar>(
        &self,
        q: &[S],
        coordinates: Option<Coordinates>,
        mut visit: impl FnMut(&Link, &DualQuaternion<S>),
    ) -> DualQuaternion<S> {
        let mut x = self.base.map(S::from_f64);
        let mut first = self.base_is_identity;
        // `Some(arc)` while `x` is exactly that untwisted arc: the next section then
        // composes arc by arc, with the zeros of both
        let mut pending: Option<ArcPose<S>> = None;
        let mut at = 0;
        for link in &self.links {
            match link {
                Link::Section(s) => {
                    let n = s.dof();
                    let qs = &q[at..at + n];
                    let (arc, twist) = s.arc(qs, coordinates.unwrap_or(s.coordinates));
                    // skip the product with an identity base (the usual case)
                    let bent = match (first, pending) {
                        (true, _) => arc.pose(),
                        (false, Some(previous)) => previous.then(&arc),
                        (false, None) => arc.after(&x),
                    };
                    pending = if first && twist.is_none() { Some(arc) } else { None };
                    x = twisted(bent, twist);
                    at += n;
                }
                Link::Offset(o) => {
                    x = x * o.map(S::from_f64);
                    pending = None;
                }
                Link::Joint(j) => {
                    x = if first { j.pose(q[at]) } else { j.then(x, q[at]) };
                    pending = None;
                    at += 1;
                }
            }
            first = false;
            visit(link, &x);
        }
        self.with_tool(x)
    }
}

impl Chain {
    /// `(coordinates, rest length)` of every section of a plain chain (see `plain_pose`).
    pub(crate) fn plain_sections(&self) -> Option<&[(Coordinates, f64)]> {
        self.plain_sections.as_deref()
    }

    /// Whether the base is the identity (its product is skipped).
    pub(crate) fn base_is_identity(&self) -> bool {
        self.base_is_identity
    }

    /// Whether the tool is the identity (its product is skipped).
    pub(crate) fn tool_is_identity(&self) -> bool {
        self.tool_is_identity
    }

    /// [`fold_links`](Self::fold_links) for a chain of plain sections (see
    /// `plain_sections`), with the same products in the same order. Every section read in
    /// bending-vector coordinates if `UV` (as `fold_links` reads them when asked to).
    /// Inlined whole, arcs included, so that the batches' AVX2 copy compiles all of it.
    #[inline(always)]
    fn plain_pose<S: Scalar, const UV: bool>(&self, q: &[S], plain: &[(Coordinates, f64)]) -> DualQuaternion<S> {
        let x = self.compose_plain(
            plain.len(),
            #[inline(always)]
            |k: usize| {
                let (coordinates, length) = plain[k];
                let coordinates = if UV { Coordinates::BendingVector } else { coordinates };
                arc_in(coordinates, q[2 * k], q[2 * k + 1], S::from_f64(length))
            },
            |_, _| {},
        );
        self.with_tool(x)
    }

    /// The base followed by the `n` arcs `arc(k)` of a plain chain (the tool not yet):
    /// the first two arc by arc when the base is the identity, then each arc after the
    /// pose so far. `visit(k, x)` sees the pose after the first `k` arcs.
    #[inline(always)]
    pub(crate) fn compose_plain<S: Scalar>(
        &self,
        n: usize,
        arc: impl Fn(usize) -> ArcPose<S>,
        mut visit: impl FnMut(usize, &DualQuaternion<S>),
    ) -> DualQuaternion<S> {
        let (mut x, mut k) = (self.base.map(S::from_f64), 0);
        if self.base_is_identity && n > 0 {
            let first = arc(0);
            x = first.pose();
            visit(1, &x);
            k = 1;
            if n > 1 {
                x = first.then(&arc(1));
                visit(2, &x);
                k = 2;
            }
        }
        while k < n {
            x = arc(k).after(&x);
            k += 1;
            visit(k, &x);
        }
        x
    }

    /// `x` followed by the tool (skipped when it is the identity).
    #[inline(always)]
    pub(crate) fn with_tool<S: Scalar>(&self, x: DualQuaternion<S>) -> DualQuaternion<S> {
        if self.tool_is_identity { x } else { x * self.tool.map(S::from_f64) }
    }
}

#[cfg(test)]
mod tests {
    use dq_core::{DualQuaternion, DualVec, Scalar, variables};

    use crate::chain::{Chain, plain_test_chain};
    use crate::error::RobotError;
    use crate::kinematics::Kinematics;
    use crate::model::Coordinates;

    /// Every shape of chain the fast paths (two sections, plain chains) take, and one each
    /// they leave to the fold.
    fn chains() -> Vec<Chain> {
        let mut all = Vec::new();
        for n in [1, 2, 3] {
            for coordinates in [Some(Coordinates::PhiDelta), Some(Coordinates::BendingVector), None] {
                for framed in [false, true] {
                    all.push(plain_test_chain(n, coordinates, framed));
                }
            }
        }
        all
    }

    fn bits<S: Scalar>(x: &DualQuaternion<S>, part: impl Fn(S) -> Vec<f64>) -> Vec<u64> {
        x.to_array().into_iter().flat_map(part).map(f64::to_bits).collect()
    }

    #[test]
    fn every_path_of_pose_gives_the_bits_of_the_fold_of_the_links() {
        let qs = [[0.0, 0.0, 0.0, 0.0, 0.0, 0.0], [0.7, -1.2, 1e-5, 2.5, -0.3, 0.4], [2.9, 0.2, -0.8, -3.0, 1e-9, 0.0]];
        for chain in chains() {
            for q in &qs {
                let q = &q[..chain.dof()];
                for uv in [false, true] {
                    let read = uv.then_some(Coordinates::BendingVector);
                    let fold = chain.fold_links(q, read, |_, _| {});
                    let pose = if uv { chain.pose_bending_vector(q) } else { chain.pose(q) }.unwrap();
                    assert_eq!(bits(&pose, |v| vec![v]), bits(&fold, |v| vec![v]), "{q:?} uv {uv}");
                    // and with derivatives (the two-section path needs exactly four coordinates)
                    if let Ok(q4) = <[f64; 4]>::try_from(q) {
                        let d: [DualVec<f64, 4>; 4] = variables(q4);
                        let fold = chain.fold_links(&d, read, |_, _| {});
                        let pose = if uv { chain.pose_bending_vector(&d) } else { chain.pose(&d) }.unwrap();
                        let parts = |v: DualVec<f64, 4>| [v.re].into_iter().chain(v.eps).collect();
                        assert_eq!(bits(&pose, parts), bits(&fold, parts), "{q:?} uv {uv}");
                    }
                }
            }
        }
    }

    #[test]
    fn every_path_of_pose_names_the_coordinate_that_is_not_finite() {
        for chain in chains() {
            for i in 0..chain.dof() {
                for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    let mut q = vec![0.3; chain.dof()];
                    q[i] = bad;
                    let err = chain.pose(&q).unwrap_err();
                    assert!(
                        matches!(&err, RobotError::NonFinite { what } if what == &format!("q[{i}] = {bad}")),
                        "{err}"
                    );
                    assert!(chain.pose_bending_vector(&q).is_err());
                }
                if chain.dof() == 4 {
                    let mut d: [DualVec<f64, 1>; 4] = [DualVec::seeded(0.3, 0); 4];
                    d[i].eps[0] = f64::NAN;
                    let err = chain.pose(&d).unwrap_err();
                    let expected = format!("the derivative part of q[{i}]");
                    assert!(matches!(&err, RobotError::NonFinite { what } if what == &expected), "{err}");
                }
            }
            let err = chain.pose(&vec![0.0; chain.dof() + 1]).unwrap_err();
            assert!(matches!(err, RobotError::WrongDof { .. }), "{err}");
        }
    }
}
