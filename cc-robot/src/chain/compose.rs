//! Composing a chain's links into poses: the general fold and the plain-chain fast path.

use dq_core::{DualQuaternion, Scalar};

use super::{Chain, Link};
use crate::error::{RobotError, check_configuration};
use crate::model::arc::ArcPose;
use crate::model::{Coordinates, arc_in, twisted};

impl Chain {
    /// The tip pose for coordinates `q`, every section read in its own coordinates, or in
    /// `(u, v)` if `UV`: the plain path for plain chains, the fold of the links otherwise.
    /// Inlined whole (see `plain_pose`). Errors: the configuration's length and finiteness.
    #[inline(always)]
    pub(crate) fn evaluate<S: Scalar, const UV: bool>(&self, q: &[S]) -> Result<DualQuaternion<S>, RobotError> {
        check_configuration(q, self.space.dof())?;
        Ok(match &self.plain_sections {
            Some(plain) => self.plain_pose::<S, UV>(q, plain),
            None => self.fold_links(q, UV.then_some(Coordinates::BendingVector), |_, _| {}),
        })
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
