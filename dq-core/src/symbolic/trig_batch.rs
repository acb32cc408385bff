//! The sines and cosines of generated Rust: those whose arguments need no sine or cosine
//! themselves (in kinematics, every angle) are computed together, four lanes at a time with
//! AVX2, by `sin_cos_lanes` (`sin_cos.rs`); any other pair of one argument is one `sin_cos`.

use std::collections::{HashMap, HashSet};

use super::expr::{Expr, Node};

/// The order in which generated Rust defines its locals.
pub(super) enum Step {
    /// One local (a lone `sin_cos` when it is a sine or cosine outside the batch).
    Local(Expr),
    /// Every sine and cosine of the batch's arguments, in one `sin_cos_lanes`.
    Batch,
}

/// The batch: its arguments, in order, and the sines and cosines it defines.
#[derive(Default)]
pub(super) struct Batch {
    pub(super) arguments: Vec<Expr>,
    pub(super) members: HashSet<Expr>,
}

/// The order of `locals` (topological, as given) with the batch of sines and cosines: first
/// the locals the batch's arguments need, then the batch, then the rest in their order. A
/// batch of fewer than two arguments is none.
pub(super) fn plan(locals: &[Expr]) -> (Vec<Step>, Batch) {
    // what depends on a sine or cosine (those included, and `sinc`, which may read a sine)
    let mut after_trig: HashSet<Expr> = HashSet::new();
    for e in locals {
        if matches!(e.node(), Node::Sin(_) | Node::Cos(_) | Node::Sinc(_))
            || e.children().iter().any(|c| after_trig.contains(c))
        {
            after_trig.insert(*e);
        }
    }
    let mut batch = Batch::default();
    for e in locals {
        if let Node::Sin(a) | Node::Cos(a) = e.node()
            && !after_trig.contains(&a)
        {
            batch.members.insert(*e);
            if !batch.arguments.contains(&a) {
                batch.arguments.push(a);
            }
        }
    }
    if batch.arguments.len() < 2 {
        return (locals.iter().map(|e| Step::Local(*e)).collect(), Batch::default());
    }
    // the locals the arguments need
    let local: HashSet<Expr> = locals.iter().copied().collect();
    let mut needed: HashSet<Expr> = HashSet::new();
    let mut stack: Vec<Expr> = batch.arguments.clone();
    while let Some(e) = stack.pop() {
        if local.contains(&e) && needed.insert(e) {
            stack.extend(e.children());
        }
    }
    let first = locals.iter().filter(|e| needed.contains(e)).map(|e| Step::Local(*e));
    let rest = locals.iter().filter(|e| !needed.contains(e) && !batch.members.contains(e)).map(|e| Step::Local(*e));
    (first.chain([Step::Batch]).chain(rest).collect(), batch)
}

/// The node `node`, when it is one of the function's locals (`numbers`).
pub(super) fn local(node: Node, numbers: &HashMap<Expr, usize>) -> Option<Expr> {
    Expr::find(node).filter(|x| numbers.contains_key(x))
}

/// The Rust line of the batch: `let ([sines], [cosines]) = sin_cos_lanes::<AVX2, N>([args]);`
/// with `_` where a sine or cosine is not used.
pub(super) fn batch_line(batch: &Batch, operand: impl Fn(Expr) -> String, numbers: &HashMap<Expr, usize>) -> String {
    let name = |node| local(node, numbers).map_or_else(|| "_".to_owned(), &operand);
    let sines: Vec<String> = batch.arguments.iter().map(|a| name(Node::Sin(*a))).collect();
    let cosines: Vec<String> = batch.arguments.iter().map(|a| name(Node::Cos(*a))).collect();
    let arguments: Vec<String> = batch.arguments.iter().map(|a| operand(*a)).collect();
    format!(
        "let ([{}], [{}]) = sin_cos_lanes::<AVX2, {}>([{}]);",
        sines.join(", "),
        cosines.join(", "),
        arguments.len(),
        arguments.join(", ")
    )
}

/// The Rust of a sine or cosine `e` of `a` outside the batch: one `sin_cos` defines the sine
/// and the cosine of `a` where the first of the two is defined (`None` at the second), a
/// lone sine or cosine takes its half.
pub(super) fn lone_line(
    e: Expr,
    a: Expr,
    operand: impl Fn(Expr) -> String,
    numbers: &HashMap<Expr, usize>,
) -> Option<String> {
    match (local(Node::Sin(a), numbers), local(Node::Cos(a), numbers)) {
        (Some(sin), Some(cos)) if e.index() == sin.index().min(cos.index()) => {
            Some(format!("let ({}, {}) = sin_cos({});", operand(sin), operand(cos), operand(a)))
        }
        (Some(_), Some(_)) => None,
        (Some(_), None) => Some(format!("let {} = sin_cos({}).0;", operand(e), operand(a))),
        _ => Some(format!("let {} = sin_cos({}).1;", operand(e), operand(a))),
    }
}
