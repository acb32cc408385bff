//! The expression graph: nodes, the per-thread hash-consing arena, and folding.

use std::cell::{Cell, RefCell};
use std::collections::HashMap;

use thiserror::Error;

/// One node of the graph. Children are handles created earlier (lower indices).
///
/// ```
/// use dq_core::symbolic::{Expr, Node};
/// assert_eq!(Expr::variable(2).node(), Node::Variable(2));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Node {
    /// A constant (its bits, so that it hashes).
    Constant(u64),
    /// The input `q[i]`.
    Variable(u32),
    /// `a + b`.
    Add(Expr, Expr),
    /// `a - b`.
    Sub(Expr, Expr),
    /// `a * b`.
    Mul(Expr, Expr),
    /// `a / b`.
    Div(Expr, Expr),
    /// `a % b` (remainder, as Rust's `%` on `f64`).
    Rem(Expr, Expr),
    /// `-a`.
    Neg(Expr),
    /// `sin a`.
    Sin(Expr),
    /// `cos a`.
    Cos(Expr),
    /// `tan a`.
    Tan(Expr),
    /// `asin a`.
    Asin(Expr),
    /// `acos a`.
    Acos(Expr),
    /// `atan a`.
    Atan(Expr),
    /// `atan2(a, b)` (`a` is `y`).
    Atan2(Expr, Expr),
    /// `sqrt a`.
    Sqrt(Expr),
    /// `exp a`.
    Exp(Expr),
    /// `ln a`.
    Ln(Expr),
    /// `a^n`.
    Powi(Expr, i32),
    /// `a^b`.
    Powf(Expr, Expr),
    /// `hypot(a, b)`.
    Hypot(Expr, Expr),
    /// `sin(a) / a`, 1 at 0.
    Sinc(Expr),
    /// `cos(sqrt(a))`.
    CosSqrt(Expr),
    /// `sinc(sqrt(a))`.
    SincSqrt(Expr),
    /// `(cos(sqrt(a)) - sinc(sqrt(a))) / a`, `-1/3` at 0.
    SincSqrtSlope(Expr),
    /// The same function of `a` given `c = cos(sqrt(a))` and `k = sinc(sqrt(a))` already
    /// computed: its series near 0, `(c - k) / a` beyond (no further sine or cosine).
    SincSqrtSlopeGiven(Expr, Expr, Expr),
}

/// A symbolic scalar: a `Copy` handle to a node of this thread's arena. See
/// [the module](crate::symbolic).
///
/// ```
/// use dq_core::symbolic::Expr;
/// let x = Expr::variable(0);
/// assert_eq!(x * Expr::constant(1.0), x); // folded: no new node
/// assert_eq!((x + x).evaluate(&[2.0]), 4.0);
/// ```
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct Expr(pub(crate) u32);

/// The pair in index order (for commutative nodes, so that `a + b` and `b + a` are one node).
fn ordered(a: Expr, b: Expr) -> (Expr, Expr) {
    if a.0 <= b.0 { (a, b) } else { (b, a) }
}

#[derive(Default)]
struct Arena {
    nodes: Vec<Node>,
    index: HashMap<Node, u32>,
}

thread_local! {
    static ARENA: RefCell<Arena> = RefCell::new(Arena::default());
    static BRANCHED: Cell<bool> = const { Cell::new(false) };
}

/// What can go wrong when tracing a formula.
///
/// ```
/// use dq_core::Scalar;
/// use dq_core::symbolic::{Expr, SymbolicError, trace};
/// assert_eq!(trace(|| Expr::variable(0).abs()).unwrap_err(), SymbolicError::DependsOnValue);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Error)]
pub enum SymbolicError {
    /// The traced code compared an expression with a value or asked for its value, so the
    /// formula would hold only on one side of a branch.
    #[error("the traced code branches on the value of an expression: no single formula holds everywhere")]
    DependsOnValue,
    /// A matrix of `rows x columns` entries was asked of a function with another number of
    /// outputs.
    #[error("a {rows} x {columns} matrix needs {} outputs, the function has {outputs}", rows * columns)]
    MatrixShape {
        /// Rows asked for.
        rows: usize,
        /// Columns asked for.
        columns: usize,
        /// The function's outputs.
        outputs: usize,
    },
}

/// Runs `f`, which builds expressions, and fails if it branched on the value of one.
///
/// ```
/// use dq_core::Scalar;
/// use dq_core::symbolic::{Expr, trace};
/// assert!(trace(|| Expr::variable(0).sin()).is_ok());
/// ```
pub fn trace<T>(f: impl FnOnce() -> T) -> Result<T, SymbolicError> {
    let before = BRANCHED.with(|b| b.replace(false));
    let out = f();
    let branched = BRANCHED.with(|b| b.replace(before));
    if branched { Err(SymbolicError::DependsOnValue) } else { Ok(out) }
}

pub(crate) fn mark_branch() {
    BRANCHED.with(|b| b.set(true));
}

impl Expr {
    fn intern(node: Node) -> Self {
        ARENA.with(|a| {
            let mut a = a.borrow_mut();
            if let Some(&i) = a.index.get(&node) {
                return Expr(i);
            }
            let i = u32::try_from(a.nodes.len()).unwrap_or(u32::MAX);
            a.nodes.push(node);
            a.index.insert(node, i);
            Expr(i)
        })
    }

    /// The handle of `node` if it was built already (no new node is made).
    pub(crate) fn find(node: Node) -> Option<Self> {
        ARENA.with(|a| a.borrow().index.get(&node).map(|&i| Expr(i)))
    }

    /// The node behind the handle.
    ///
    /// ```
    /// use dq_core::symbolic::{Expr, Node};
    /// assert_eq!(Expr::constant(2.0).node(), Node::Constant(2.0_f64.to_bits()));
    /// ```
    #[must_use]
    pub fn node(self) -> Node {
        ARENA.with(|a| a.borrow().nodes[self.0 as usize])
    }

    /// The index of the node in the arena (a topological order).
    #[must_use]
    pub(crate) fn index(self) -> usize {
        self.0 as usize
    }

    /// A constant (`-0.0` is folded into `0.0`).
    ///
    /// ```
    /// assert_eq!(dq_core::symbolic::Expr::constant(1.5).as_constant(), Some(1.5));
    /// ```
    #[must_use]
    pub fn constant(value: f64) -> Self {
        let v = if value == 0.0 { 0.0 } else { value };
        Self::intern(Node::Constant(v.to_bits()))
    }

    /// The input `q[index]`.
    ///
    /// ```
    /// assert_eq!(dq_core::symbolic::Expr::variable(1).evaluate(&[0.0, 7.0]), 7.0);
    /// ```
    #[must_use]
    pub fn variable(index: u32) -> Self {
        Self::intern(Node::Variable(index))
    }

    /// The inputs `q[0..n]`, as an array.
    ///
    /// ```
    /// let [a, b] = dq_core::symbolic::Expr::variables::<2>();
    /// assert_eq!((a + b).evaluate(&[1.0, 2.0]), 3.0);
    /// ```
    #[must_use]
    pub fn variables<const N: usize>() -> [Self; N] {
        std::array::from_fn(|i| Self::variable(u32::try_from(i).unwrap_or(u32::MAX)))
    }

    /// The value if the expression is a constant.
    ///
    /// ```
    /// assert_eq!(dq_core::symbolic::Expr::variable(0).as_constant(), None);
    /// ```
    #[must_use]
    pub fn as_constant(self) -> Option<f64> {
        match self.node() {
            Node::Constant(bits) => Some(f64::from_bits(bits)),
            _ => None,
        }
    }

    fn is(self, value: f64) -> bool {
        self.as_constant() == Some(value)
    }

    /// A node, folded: constants are evaluated and identities applied.
    pub(crate) fn make(node: Node) -> Self {
        use Node::*;
        let c = |e: Expr| e.as_constant();
        // every child constant: evaluate
        let children = node_children(node);
        let all_constant = !children.is_empty() && children.iter().all(|e| c(*e).is_some());
        if all_constant {
            let v = Self::evaluate_node(node, &mut |e| e.as_constant().unwrap_or(f64::NAN));
            if v.is_finite() {
                return Self::constant(v);
            }
        }
        match node {
            Add(a, b) if a.is(0.0) => b,
            Add(a, b) if b.is(0.0) => a,
            Add(a, b) => {
                let (a, b) = ordered(a, b);
                Self::intern(Add(a, b))
            }
            Sub(a, b) if b.is(0.0) => a,
            Sub(a, b) if a.is(0.0) => Self::make(Neg(b)),
            Sub(a, b) if a == b => Self::constant(0.0),
            Mul(a, b) if a.is(0.0) || b.is(0.0) => Self::constant(0.0),
            Mul(a, b) if a.is(1.0) => b,
            Mul(a, b) if b.is(1.0) => a,
            Mul(a, b) if a.is(-1.0) => Self::make(Neg(b)),
            Mul(a, b) if b.is(-1.0) => Self::make(Neg(a)),
            // c (d x) = (c d) x
            Mul(a, b) if a.as_constant().is_some() || b.as_constant().is_some() => {
                let (k, x) = if a.as_constant().is_some() { (a, b) } else { (b, a) };
                match x.node() {
                    // c (-x) = (-c) x
                    Neg(y) => Self::make(Mul(Self::make(Neg(k)), y)),
                    Mul(c, y) if c.as_constant().is_some() => Self::make(Mul(Self::make(Mul(k, c)), y)),
                    Mul(y, c) if c.as_constant().is_some() => Self::make(Mul(Self::make(Mul(k, c)), y)),
                    _ => {
                        let (a, b) = ordered(a, b);
                        Self::intern(Mul(a, b))
                    }
                }
            }
            Mul(a, b) => {
                let (a, b) = ordered(a, b);
                Self::intern(Mul(a, b))
            }
            Div(a, b) if b.is(1.0) => a,
            Div(a, _) if a.is(0.0) => Self::constant(0.0),
            Neg(a) => match a.node() {
                Neg(inner) => inner,
                // -(c x) = (-c) x
                Mul(c, y) if c.as_constant().is_some() => Self::make(Mul(Self::make(Neg(c)), y)),
                Mul(y, c) if c.as_constant().is_some() => Self::make(Mul(Self::make(Neg(c)), y)),
                _ => Self::intern(Neg(a)),
            },
            Powi(_, 0) => Self::constant(1.0),
            Powi(a, 1) => a,
            Hypot(a, b) => {
                let (a, b) = ordered(a, b);
                Self::intern(Hypot(a, b))
            }
            other => Self::intern(other),
        }
    }

    /// The value of a node given the values of its children.
    pub(crate) fn evaluate_node(node: Node, value: &mut impl FnMut(Expr) -> f64) -> f64 {
        use crate::scalar::special;
        use Node::*;
        match node {
            Constant(bits) => f64::from_bits(bits),
            Variable(_) => f64::NAN,
            Add(a, b) => value(a) + value(b),
            Sub(a, b) => value(a) - value(b),
            Mul(a, b) => value(a) * value(b),
            Div(a, b) => value(a) / value(b),
            Rem(a, b) => value(a) % value(b),
            Neg(a) => -value(a),
            Sin(a) => value(a).sin(),
            Cos(a) => value(a).cos(),
            Tan(a) => value(a).tan(),
            Asin(a) => value(a).asin(),
            Acos(a) => value(a).acos(),
            Atan(a) => value(a).atan(),
            Atan2(a, b) => value(a).atan2(value(b)),
            Sqrt(a) => value(a).sqrt(),
            Exp(a) => value(a).exp(),
            Ln(a) => value(a).ln(),
            Powi(a, n) => value(a).powi(n),
            Powf(a, b) => value(a).powf(value(b)),
            Hypot(a, b) => value(a).hypot(value(b)),
            Sinc(a) => special::sinc(value(a)),
            CosSqrt(a) => special::cos_sqrt(value(a)),
            SincSqrt(a) => special::sinc_sqrt(value(a)),
            SincSqrtSlope(a) => special::cos_minus_sinc_over_sq(value(a)),
            SincSqrtSlopeGiven(a, c, k) => {
                let (a, c, k) = (value(a), value(c), value(k));
                crate::scalar::Scalar::sinc_sqrt_slope_given(a, c, k)
            }
        }
    }

    /// The value at `q` (the inputs `q[i]`), computed node by node in `f64`.
    ///
    /// ```
    /// use dq_core::Scalar;
    /// let x = dq_core::symbolic::Expr::variable(0);
    /// assert_eq!(x.sinc().evaluate(&[0.0]), 1.0);
    /// ```
    #[must_use]
    pub fn evaluate(self, q: &[f64]) -> f64 {
        let mut memo: HashMap<Expr, f64> = HashMap::new();
        fn go(e: Expr, q: &[f64], memo: &mut HashMap<Expr, f64>) -> f64 {
            if let Some(v) = memo.get(&e) {
                return *v;
            }
            let v = match e.node() {
                Node::Variable(i) => q.get(i as usize).copied().unwrap_or(f64::NAN),
                node => Expr::evaluate_node(node, &mut |c| go(c, q, memo)),
            };
            memo.insert(e, v);
            v
        }
        go(self, q, &mut memo)
    }

    /// The children of the node.
    pub(crate) fn children(self) -> Vec<Expr> {
        node_children(self.node())
    }
}

/// The children of a node, in order.
fn node_children(node: Node) -> Vec<Expr> {
    use Node::*;
    match node {
        Constant(_) | Variable(_) => Vec::new(),
        Add(a, b) | Sub(a, b) | Mul(a, b) | Div(a, b) | Rem(a, b) | Atan2(a, b) | Powf(a, b) | Hypot(a, b) => {
            vec![a, b]
        }
        Neg(a)
        | Sin(a)
        | Cos(a)
        | Tan(a)
        | Asin(a)
        | Acos(a)
        | Atan(a)
        | Sqrt(a)
        | Exp(a)
        | Ln(a)
        | Powi(a, _)
        | Sinc(a)
        | CosSqrt(a)
        | SincSqrt(a)
        | SincSqrtSlope(a) => vec![a],
        SincSqrtSlopeGiven(a, c, k) => vec![a, c, k],
    }
}

impl std::fmt::Debug for Expr {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Expr#{} {:?}", self.0, self.node())
    }
}
