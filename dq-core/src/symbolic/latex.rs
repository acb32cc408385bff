//! LaTeX: an expression as one formula, and a function as an `aligned` block in which the
//! shared subexpressions are named `t_k` (its outputs as lines, or as one matrix).

use std::collections::HashMap;

use super::codegen::Function;
use super::expr::{Expr, Node, SymbolicError};

fn number(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() < 1e15 { format!("{}", v as i64) } else { format!("{v}") }
}

struct Printer<'a> {
    names: &'a [&'a str],
    named: HashMap<Expr, String>,
}

impl Printer<'_> {
    /// A base of a power: bare for names, variables and non-negative constants.
    fn base(&self, e: Expr) -> String {
        let s = self.print(e);
        let bare = self.named.contains_key(&e)
            || matches!(e.node(), Node::Variable(_))
            || e.as_constant().is_some_and(|v| v >= 0.0);
        if bare { s } else { format!("\\left({s}\\right)") }
    }

    /// A function argument, always in parentheses (`\sin\left(x\right) y` is unambiguous).
    fn arg(&self, e: Expr) -> String {
        format!("\\left({}\\right)", self.print(e))
    }

    fn print(&self, e: Expr) -> String {
        let (negative, magnitude) = self.signed(e);
        if negative { format!("-{magnitude}") } else { magnitude }
    }

    /// `true` for a sum or difference (which needs parentheses as a factor or subtrahend).
    fn is_sum(&self, e: Expr) -> bool {
        !self.named.contains_key(&e)
            && match e.node() {
                Node::Add(..) | Node::Sub(..) => true,
                Node::Neg(a) => self.is_sum(a),
                _ => false,
            }
    }

    /// A term as (sign, magnitude): signs of negations, negative constants and factors are
    /// pulled out, so `a + (-b)` prints `a - b` and `(-a) b` prints `-a b`.
    fn signed(&self, e: Expr) -> (bool, String) {
        if let Some(n) = self.named.get(&e) {
            return (false, n.clone());
        }
        match e.node() {
            Node::Neg(a) => {
                let (n, m) = self.signed(a);
                (!n, m)
            }
            Node::Constant(bits) if f64::from_bits(bits) < 0.0 => (true, number(-f64::from_bits(bits))),
            Node::Mul(a, b) => {
                // a constant factor first
                let (a, b) = if b.as_constant().is_some() && a.as_constant().is_none() { (b, a) } else { (a, b) };
                if a == b {
                    return (false, format!("{}^{{2}}", self.base(a)));
                }
                let (na, ma) = self.factor(a);
                let (nb, mb) = self.factor(b);
                let text = match (a.as_constant().map(f64::abs), b.as_constant()) {
                    (Some(0.5), _) => format!("\\tfrac{{1}}{{2}} {mb}"),
                    (Some(_), Some(_)) => format!("{ma} \\cdot {mb}"),
                    _ => format!("{ma} {mb}"),
                };
                (na != nb, text)
            }
            Node::Add(a, b) => {
                let (nb, mb) = self.signed(b);
                let mb = if nb && self.is_sum(b) { format!("\\left({mb}\\right)") } else { mb };
                (false, format!("{} {} {mb}", self.print(a), if nb { "-" } else { "+" }))
            }
            Node::Sub(a, b) => {
                let (nb, mb) = self.signed(b);
                let mb = if !nb && self.is_sum(b) { format!("\\left({mb}\\right)") } else { mb };
                (false, format!("{} {} {mb}", self.print(a), if nb { "+" } else { "-" }))
            }
            _ => (false, self.unsigned(e)),
        }
    }

    /// A factor of a product: its sign, and its magnitude in parentheses if it is a sum.
    fn factor(&self, e: Expr) -> (bool, String) {
        let (n, m) = self.signed(e);
        if self.is_sum(e) { (n, format!("\\left({m}\\right)")) } else { (n, m) }
    }

    fn unsigned(&self, e: Expr) -> String {
        match e.node() {
            Node::Constant(bits) => number(f64::from_bits(bits)),
            Node::Variable(i) => self.names.get(i as usize).map_or_else(|| format!("q_{{{i}}}"), |n| (*n).to_owned()),
            Node::Div(a, b) => format!("\\frac{{{}}}{{{}}}", self.print(a), self.print(b)),
            Node::Rem(a, b) => format!("{} \\bmod {}", self.factor(a).1, self.factor(b).1),
            Node::Sin(a) => format!("\\sin{}", self.arg(a)),
            Node::Cos(a) => format!("\\cos{}", self.arg(a)),
            Node::Tan(a) => format!("\\tan{}", self.arg(a)),
            Node::Asin(a) => format!("\\arcsin{}", self.arg(a)),
            Node::Acos(a) => format!("\\arccos{}", self.arg(a)),
            Node::Atan(a) => format!("\\arctan{}", self.arg(a)),
            Node::Atan2(a, b) => format!("\\operatorname{{atan2}}\\left({}, {}\\right)", self.print(a), self.print(b)),
            Node::Sqrt(a) => format!("\\sqrt{{{}}}", self.print(a)),
            Node::Exp(a) => format!("e^{{{}}}", self.print(a)),
            Node::Ln(a) => format!("\\ln{}", self.arg(a)),
            Node::Powi(a, n) => format!("{}^{{{n}}}", self.base(a)),
            Node::Powf(a, b) => format!("{}^{{{}}}", self.base(a), self.print(b)),
            Node::Hypot(a, b) => format!("\\sqrt{{{}^{{2}} + {}^{{2}}}}", self.base(a), self.base(b)),
            Node::Sinc(a) => format!("\\operatorname{{sinc}}{}", self.arg(a)),
            Node::CosSqrt(a) => format!("\\cos\\sqrt{{{}}}", self.print(a)),
            Node::SincSqrt(a) => format!("\\operatorname{{sinc}}\\sqrt{{{}}}", self.print(a)),
            Node::SincSqrtSlope(a) | Node::SincSqrtSlopeGiven(a, ..) => format!("g\\left({}\\right)", self.print(a)),
            Node::Neg(_) | Node::Mul(..) | Node::Add(..) | Node::Sub(..) => self.print(e),
        }
    }
}

impl Expr {
    /// The expression as one LaTeX formula; `names[i]` is the name of `q[i]` (default `q_{i}`).
    /// `sinc(x) = sin(x)/x`; `g(s) = (cos(sqrt s) - sinc(sqrt s))/s`.
    ///
    /// ```
    /// use dq_core::Scalar;
    /// use dq_core::symbolic::Expr;
    /// let [phi, l] = Expr::variables::<2>();
    /// let e = l * Expr::from_f64(0.5) * (phi * Expr::from_f64(0.5)).sinc();
    /// assert_eq!(e.to_latex(&[r"\varphi", "L"]), r"\tfrac{1}{2} L \operatorname{sinc}\left(\tfrac{1}{2} \varphi\right)");
    /// ```
    #[must_use]
    pub fn to_latex(self, names: &[&str]) -> String {
        Printer { names, named: HashMap::new() }.print(self)
    }
}

impl Function {
    /// The function as a LaTeX `aligned` block: every subexpression used more than once and
    /// not a leaf is named `t_k` first, then each output `output_names[i] = ...`.
    ///
    /// ```
    /// use dq_core::Scalar;
    /// use dq_core::symbolic::{Expr, Function};
    /// let x = Expr::variable(0);
    /// let s = x.sin();
    /// let f = Function::new("f", 1, vec![s * s, s + Expr::from_f64(1.0)]);
    /// let tex = f.latex(&["x"], &["a", "b"]);
    /// assert!(tex.contains(r"t_{1} &= \sin\left(x\right)"));
    /// assert!(tex.contains(r"a &= t_{1}^{2}"));
    /// ```
    #[must_use]
    pub fn latex(&self, input_names: &[&str], output_names: &[&str]) -> String {
        let (mut lines, outputs) = self.latex_lines(input_names);
        for (i, o) in outputs.into_iter().enumerate() {
            let name = output_names.get(i).map_or_else(|| format!("y_{{{i}}}"), |n| (*n).to_owned());
            lines.push(format!("{name} &= {o}"));
        }
        format!("\\begin{{aligned}}\n{}\n\\end{{aligned}}", lines.join(" \\\\\n"))
    }

    /// The function as a LaTeX `aligned` block whose last line is `name = ` a `bmatrix` of
    /// its outputs read row by row (`rows x columns` of them), after the shared
    /// subexpressions `t_k` as in [`latex`](Self::latex).
    ///
    /// ```
    /// use dq_core::Scalar;
    /// use dq_core::symbolic::{Expr, Function};
    /// let x = Expr::variable(0);
    /// let f = Function::new("j", 1, vec![x.cos(), Expr::from_f64(0.0), Expr::from_f64(0.0), x]);
    /// let tex = f.latex_matrix(&["x"], "A", 2, 2).unwrap();
    /// assert!(tex.contains(r"A &= \begin{bmatrix}"));
    /// assert!(tex.contains(r"\cos\left(x\right) & 0 \\"));
    /// assert!(f.latex_matrix(&["x"], "A", 3, 2).is_err());
    /// ```
    pub fn latex_matrix(
        &self,
        input_names: &[&str],
        name: &str,
        rows: usize,
        columns: usize,
    ) -> Result<String, SymbolicError> {
        if rows * columns != self.outputs.len() {
            return Err(SymbolicError::MatrixShape { rows, columns, outputs: self.outputs.len() });
        }
        let (mut lines, outputs) = self.latex_lines(input_names);
        let body: Vec<String> = outputs.chunks(columns.max(1)).map(|row| row.join(" & ")).collect();
        lines.push(format!("{name} &= \\begin{{bmatrix}}\n{}\n\\end{{bmatrix}}", body.join(" \\\\\n")));
        Ok(format!("\\begin{{aligned}}\n{}\n\\end{{aligned}}", lines.join(" \\\\\n")))
    }

    /// The lines `t_k &= ...` of the shared subexpressions, and every output printed with them.
    fn latex_lines(&self, input_names: &[&str]) -> (Vec<String>, Vec<String>) {
        let locals = self.locals();
        let mut uses: HashMap<Expr, usize> = HashMap::new();
        for e in &locals {
            for c in e.children() {
                *uses.entry(c).or_default() += 1;
            }
        }
        for o in &self.outputs {
            *uses.entry(*o).or_default() += 1;
        }
        let mut printer = Printer { names: input_names, named: HashMap::new() };
        let mut lines = Vec::new();
        for e in &locals {
            let shared = uses.get(e).copied().unwrap_or(0) > 1;
            if shared && !matches!(e.node(), Node::Neg(_)) {
                lines.push(format!("t_{{{}}} &= {}", lines.len() + 1, printer.print(*e)));
                printer.named.insert(*e, format!("t_{{{}}}", lines.len()));
            }
        }
        let outputs = self.outputs.iter().map(|o| printer.print(*o)).collect();
        (lines, outputs)
    }
}
