//! Code generation: a function of `q` as straight-line Rust, C or JavaScript, every shared
//! subexpression a local, the special functions as small helpers that are exact at 0.

use std::collections::{BTreeSet, HashMap, HashSet};
use std::fmt::Write as _;

use super::expr::{Expr, Node};
use crate::scalar::special::{COS, G, SERIES_LIMIT, SINC, VALUE_SERIES_LIMIT};

/// The first two terms of the series of `sinc` and `cos` (see [`VALUE_SERIES_LIMIT`]).
const SINC_2: [f64; 2] = [SINC[0], SINC[1]];
const COS_2: [f64; 2] = [COS[0], COS[1]];

/// A target language.
///
/// ```
/// assert_eq!(dq_core::symbolic::Language::parse("c"), Some(dq_core::symbolic::Language::C));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Language {
    /// Rust (`pub fn NAME(q: &[f64; N]) -> [f64; M]`, which runs `NAME_avx` on a CPU with
    /// AVX, else `NAME_portable`: the same bits), compiles alone with `#![deny(warnings)]`.
    /// Sines and cosines are an inline kernel within 1 ulp of the math library.
    Rust,
    /// C99 with `math.h` only (`void NAME(const double q[N], double out[M])`).
    C,
    /// JavaScript (ES2015, `function NAME(q) { ...; return [...]; }`), for a browser's
    /// `<script>` or Node.js (a CommonJS `module.exports` when there is one); its numbers are
    /// the same IEEE doubles.
    JavaScript,
    /// LaTeX (an `aligned` block of the shared subexpressions and the outputs).
    Latex,
}

impl Language {
    /// Parses `rust`, `c`, `js` or `latex`.
    ///
    /// ```
    /// use dq_core::symbolic::Language;
    /// assert_eq!(Language::parse("js"), Some(Language::JavaScript));
    /// assert_eq!(Language::parse("fortran"), None);
    /// ```
    #[must_use]
    pub fn parse(name: &str) -> Option<Self> {
        match name {
            "rust" => Some(Self::Rust),
            "c" => Some(Self::C),
            "js" => Some(Self::JavaScript),
            "latex" => Some(Self::Latex),
            _ => None,
        }
    }
}

/// A function `q -> outputs` to generate code for.
///
/// ```
/// use dq_core::Scalar;
/// use dq_core::symbolic::{Expr, Function, trace};
/// let f = trace(|| {
///     let [x, y] = Expr::variables::<2>();
///     Function::new("f", 2, vec![x.sin() * y, x.sin() + y])
/// }).unwrap();
/// let rust = f.rust();
/// assert!(rust.contains("pub fn f(q: &[f64; 2]) -> [f64; 2]"));
/// assert_eq!(rust.matches("sin_cos(q[0])").count(), 1); // shared, computed once
/// assert!(f.c().contains("void f(const double q[2], double out[2])"));
/// ```
#[derive(Debug, Clone)]
pub struct Function {
    /// The function's name (an identifier).
    pub name: String,
    /// Number of inputs `q[0..inputs]`.
    pub inputs: usize,
    /// The outputs, in order.
    pub outputs: Vec<Expr>,
}

/// The helpers the special functions need, by name.
#[derive(Default)]
struct Helpers {
    used: BTreeSet<&'static str>,
}

fn float(v: f64) -> String {
    let text = format!("{v:?}");
    if v < 0.0 { format!("({text})") } else { text }
}

/// `c0 + s (c1 + s (c2 + ...))` by Horner's rule, without redundant outer parentheses.
fn horner(coefficients: &[f64], var: &str) -> String {
    let mut out = float(coefficients[coefficients.len() - 1]);
    for (i, c) in coefficients.iter().rev().skip(1).enumerate() {
        let last = i + 2 == coefficients.len();
        out = if last { format!("{out} * {var} + {}", float(*c)) } else { format!("({out} * {var} + {})", float(*c)) };
    }
    out
}

/// The Rust of a sine or cosine `e` of `a`: one inline `sin_cos` defines the sine and the
/// cosine of `a` where the first of the two is defined (`None` at the second), a lone sine or
/// cosine takes its half.
fn rust_sin_cos(e: Expr, a: Expr, numbers: &HashMap<Expr, usize>, helpers: &mut Helpers) -> Option<String> {
    helpers.used.insert("sin_cos");
    let local = |node| Expr::find(node).filter(|x| numbers.contains_key(x));
    let o = |x: Expr| Function::operand(x, numbers);
    match (local(Node::Sin(a)), local(Node::Cos(a))) {
        (Some(sin), Some(cos)) if e.index() == sin.index().min(cos.index()) => {
            Some(format!("let ({}, {}) = sin_cos({});", o(sin), o(cos), o(a)))
        }
        (Some(_), Some(_)) => None,
        (Some(_), None) => Some(format!("let {} = sin_cos({}).0;", o(e), o(a))),
        _ => Some(format!("let {} = sin_cos({}).1;", o(e), o(a))),
    }
}

/// The attributes of every generated Rust function.
const ALLOW: &str = "#[allow(clippy::all, clippy::pedantic, clippy::nursery)]\n#[must_use]\n";

/// Whether generated code (its body and output expressions) reads the input array `q`.
fn reads_input(body: &str, outputs: &[String]) -> bool {
    body.contains("q[") || outputs.iter().any(|o| o.contains("q["))
}

impl Function {
    /// A new function.
    ///
    /// ```
    /// let f = dq_core::symbolic::Function::new("zero", 0, vec![dq_core::symbolic::Expr::constant(0.0)]);
    /// assert_eq!(f.outputs.len(), 1);
    /// ```
    #[must_use]
    pub fn new(name: impl Into<String>, inputs: usize, outputs: Vec<Expr>) -> Self {
        Self { name: name.into(), inputs, outputs }
    }

    /// Every node the outputs need that is not a leaf, in topological order.
    pub(crate) fn locals(&self) -> Vec<Expr> {
        let mut seen: HashSet<Expr> = HashSet::new();
        let mut stack: Vec<Expr> = self.outputs.clone();
        while let Some(e) = stack.pop() {
            if seen.insert(e) {
                stack.extend(e.children());
            }
        }
        let mut nodes: Vec<Expr> =
            seen.into_iter().filter(|e| !matches!(e.node(), Node::Constant(_) | Node::Variable(_))).collect();
        nodes.sort_by_key(|e| e.index());
        nodes
    }

    /// A leaf inline, a local by its number (`t0, t1, ...` in order of definition).
    fn operand(e: Expr, numbers: &HashMap<Expr, usize>) -> String {
        match e.node() {
            Node::Constant(bits) => float(f64::from_bits(bits)),
            Node::Variable(i) => format!("q[{i}]"),
            _ => format!("t{}", numbers.get(&e).copied().unwrap_or(usize::MAX)),
        }
    }

    /// The right-hand side of a local, in Rust, C or JavaScript.
    fn definition(&self, e: Expr, language: Language, numbers: &HashMap<Expr, usize>, helpers: &mut Helpers) -> String {
        let o = |x: Expr| Self::operand(x, numbers);
        // a function of the math library: a method in Rust, `math.h` in C, `Math` in JavaScript
        let call = |rust: &str, c: &str, args: &[Expr]| {
            let rest: Vec<String> = args[1..].iter().map(|a| o(*a)).collect();
            let all: Vec<String> = args.iter().map(|a| o(*a)).collect();
            match language {
                Language::Rust => format!("{}.{rust}({})", o(args[0]), rest.join(", ")),
                Language::JavaScript => format!("Math.{c}({})", all.join(", ")),
                _ => format!("{c}({})", all.join(", ")),
            }
        };
        let mut helper = |name: &'static str, args: String| {
            helpers.used.insert(name);
            if language == Language::Rust { format!("{name}({args})") } else { format!("cc_{name}({args})") }
        };
        match e.node() {
            Node::Constant(_) | Node::Variable(_) => o(e),
            Node::Add(a, b) => format!("{} + {}", o(a), o(b)),
            Node::Sub(a, b) => format!("{} - {}", o(a), o(b)),
            Node::Mul(a, b) => format!("{} * {}", o(a), o(b)),
            Node::Div(a, b) => format!("{} / {}", o(a), o(b)),
            // `%` truncates in Rust and JavaScript, as `fmod` does in C
            Node::Rem(a, b) if language == Language::C => format!("fmod({}, {})", o(a), o(b)),
            Node::Rem(a, b) => format!("{} % {}", o(a), o(b)),
            Node::Neg(a) => format!("-{}", o(a)),
            Node::Sin(a) => call("sin", "sin", &[a]),
            Node::Cos(a) => call("cos", "cos", &[a]),
            Node::Tan(a) => call("tan", "tan", &[a]),
            Node::Asin(a) => call("asin", "asin", &[a]),
            Node::Acos(a) => call("acos", "acos", &[a]),
            Node::Atan(a) => call("atan", "atan", &[a]),
            Node::Sqrt(a) => call("sqrt", "sqrt", &[a]),
            Node::Exp(a) => call("exp", "exp", &[a]),
            Node::Ln(a) => call("ln", "log", &[a]),
            Node::Atan2(a, b) => call("atan2", "atan2", &[a, b]),
            Node::Hypot(a, b) => call("hypot", "hypot", &[a, b]),
            Node::Powf(a, b) => call("powf", "pow", &[a, b]),
            Node::Powi(a, n) => match language {
                Language::Rust => format!("{}.powi({n})", o(a)),
                Language::JavaScript => format!("Math.pow({}, {n})", o(a)),
                _ => format!("pow({}, {n}.0)", o(a)),
            },
            Node::Sinc(a) => {
                // reuse sin(a) when the formula computes it anyway
                match Expr::find(Node::Sin(a)).filter(|s| numbers.contains_key(s)) {
                    Some(s) => helper("sinc_with_sin", format!("{}, {}", o(a), o(s))),
                    None => helper("sinc", o(a)),
                }
            }
            Node::CosSqrt(a) => helper("cos_sqrt", o(a)),
            Node::SincSqrt(a) => helper("sinc_sqrt", o(a)),
            Node::SincSqrtSlope(a) => helper("sinc_sqrt_slope", o(a)),
            Node::SincSqrtSlopeGiven(a, c, k) => {
                helper("sinc_sqrt_slope_given", format!("{}, {}, {}", o(a), o(c), o(k)))
            }
        }
    }

    fn body(&self, language: Language, helpers: &mut Helpers) -> (String, Vec<String>) {
        let locals = self.locals();
        let numbers: HashMap<Expr, usize> = locals.iter().enumerate().map(|(k, e)| (*e, k)).collect();
        let mut body = String::new();
        for (k, e) in locals.iter().enumerate() {
            if language == Language::Rust
                && let Node::Sin(a) | Node::Cos(a) = e.node()
            {
                if let Some(line) = rust_sin_cos(*e, a, &numbers, helpers) {
                    let _ = writeln!(body, "    {line}");
                }
                continue;
            }
            let rhs = self.definition(*e, language, &numbers, helpers);
            match language {
                Language::Rust => {
                    let _ = writeln!(body, "    let t{k} = {rhs};");
                }
                Language::JavaScript => {
                    let _ = writeln!(body, "    const t{k} = {rhs};");
                }
                _ => {
                    let _ = writeln!(body, "    const double t{k} = {rhs};");
                }
            }
        }
        let outputs = self
            .outputs
            .iter()
            .map(|e| match e.as_constant() {
                Some(v) => format!("{v:?}"),
                None => Self::operand(*e, &numbers),
            })
            .collect();
        (body, outputs)
    }

    /// The function in Rust, with the helpers it uses (see [`rust_module`](Self::rust_module)
    /// for several functions that share helpers).
    ///
    /// ```
    /// let f = dq_core::symbolic::Function::new("one", 1, vec![dq_core::symbolic::Expr::constant(1.0)]);
    /// assert!(f.rust().contains("[1.0]"));
    /// ```
    #[must_use]
    pub fn rust(&self) -> String {
        Self::rust_module(std::slice::from_ref(self))
    }

    /// Several functions in one Rust source, the helpers emitted once.
    ///
    /// ```
    /// use dq_core::symbolic::{Expr, Function};
    /// let fs = [Function::new("a", 1, vec![Expr::variable(0)]), Function::new("b", 1, vec![Expr::variable(0)])];
    /// let text = Function::rust_module(&fs);
    /// assert!(text.contains("pub fn a(") && text.contains("pub fn b("));
    /// ```
    #[must_use]
    pub fn rust_module(functions: &[Function]) -> String {
        let mut helpers = Helpers::default();
        let mut out = String::new();
        for f in functions {
            let (body, outputs) = f.body(Language::Rust, &mut helpers);
            let q = if f.inputs == 0 || reads_input(&body, &outputs) { "q" } else { "_q" };
            let _ = write!(
                out,
                "/// Generated by continuum-dq: straight-line code, do not edit. Runs [`{name}_avx`] on a\n\
                 /// CPU with AVX, else [`{name}_portable`]: the same bits.\n\
                 {ALLOW}\
                 pub fn {name}(q: &[f64; {n}]) -> [f64; {m}] {{\n\
                 \x20   #[cfg(target_arch = \"x86_64\")]\n\
                 \x20   if std::arch::is_x86_feature_detected!(\"avx\") {{\n\
                 \x20       // SAFETY: this CPU has AVX\n\
                 \x20       return unsafe {{ {name}_avx(q) }};\n\
                 \x20   }}\n\
                 \x20   {name}_portable(q)\n\
                 }}\n\n\
                 /// [`{name}`] compiled for AVX, whose three-operand instructions need fewer register\n\
                 /// copies: the same operations in the same order, so the same bits.\n\
                 #[cfg(target_arch = \"x86_64\")]\n\
                 #[target_feature(enable = \"avx\")]\n\
                 {ALLOW}\
                 pub fn {name}_avx(q: &[f64; {n}]) -> [f64; {m}] {{\n    {name}_portable(q)\n}}\n\n\
                 /// [`{name}`] for any CPU.\n\
                 #[inline(always)]\n\
                 {ALLOW}\
                 pub fn {name}_portable({q}: &[f64; {n}]) -> [f64; {m}] {{\n{body}    [{outs}]\n}}\n\n",
                name = f.name,
                n = f.inputs,
                m = f.outputs.len(),
                outs = outputs.join(", "),
            );
        }
        out.push_str(&rust_helpers(&helpers));
        out.trim_end().to_owned() + "\n"
    }

    /// The function in C99 (`math.h` only), with the helpers it uses.
    ///
    /// ```
    /// let f = dq_core::symbolic::Function::new("one", 1, vec![dq_core::symbolic::Expr::constant(1.0)]);
    /// assert!(f.c().contains("out[0] = 1.0;"));
    /// ```
    #[must_use]
    pub fn c(&self) -> String {
        Self::c_module(std::slice::from_ref(self))
    }

    /// Several functions in one C source, the helpers emitted once.
    ///
    /// ```
    /// use dq_core::symbolic::{Expr, Function};
    /// let fs = [Function::new("a", 1, vec![Expr::variable(0)]), Function::new("b", 1, vec![Expr::variable(0)])];
    /// assert!(Function::c_module(&fs).contains("void b(const double q[1], double out[1])"));
    /// ```
    #[must_use]
    pub fn c_module(functions: &[Function]) -> String {
        let mut helpers = Helpers::default();
        let mut code = String::new();
        for f in functions {
            let (body, outputs) = f.body(Language::C, &mut helpers);
            let used = reads_input(&body, &outputs);
            let q = if used { "q" } else { "q_unused" };
            let _ = writeln!(
                code,
                "void {}(const double {q}[{}], double out[{}]) {{",
                f.name,
                f.inputs.max(1),
                f.outputs.len()
            );
            if !used {
                code.push_str("    (void)q_unused;\n");
            }
            code.push_str(&body);
            for (i, o) in outputs.iter().enumerate() {
                let _ = writeln!(code, "    out[{i}] = {o};");
            }
            code.push_str("}\n\n");
        }
        let mut out =
            String::from("/* Generated by continuum-dq: straight-line code, do not edit. */\n#include <math.h>\n\n");
        out.push_str(&c_helpers(&helpers));
        out.push_str(&code);
        out.trim_end().to_owned() + "\n"
    }

    /// The function in JavaScript, with the helpers it uses.
    ///
    /// ```
    /// let f = dq_core::symbolic::Function::new("one", 1, vec![dq_core::symbolic::Expr::constant(1.0)]);
    /// assert!(f.javascript().contains("function one(q) {"));
    /// ```
    #[must_use]
    pub fn javascript(&self) -> String {
        Self::javascript_module(std::slice::from_ref(self))
    }

    /// Several functions in one JavaScript source, the helpers emitted once: plain function
    /// declarations for a `<script>`, and `module.exports` of the functions where a CommonJS
    /// `module` exists (Node.js). Each returns a new array of its outputs.
    ///
    /// ```
    /// use dq_core::Scalar;
    /// use dq_core::symbolic::{Expr, Function, trace};
    /// let f = trace(|| Function::new("f", 1, vec![Expr::variable(0).sinc()])).unwrap();
    /// let js = Function::javascript_module(&[f]);
    /// assert!(js.contains("function f(q) {") && js.contains("const t0 = cc_sinc(q[0]);") && js.contains("return [t0];"));
    /// assert!(js.contains("function cc_sinc(x) {")); // exact at 0: a series below the limit
    /// assert!(js.ends_with("module.exports = { f };\n"));
    /// ```
    #[must_use]
    pub fn javascript_module(functions: &[Function]) -> String {
        let mut helpers = Helpers::default();
        let mut code = String::new();
        for f in functions {
            let (body, outputs) = f.body(Language::JavaScript, &mut helpers);
            let _ = write!(
                code,
                "/** `{name}(q)`: {n} inputs, {m} outputs. */\nfunction {name}(q) {{\n{body}    return [{outs}];\n}}\n\n",
                name = f.name,
                n = f.inputs,
                m = f.outputs.len(),
                outs = outputs.join(", "),
            );
        }
        let mut out =
            String::from("/* Generated by continuum-dq: straight-line code, do not edit. */\n\"use strict\";\n\n");
        out.push_str(&js_helpers(&helpers));
        out.push_str(&code);
        let names: Vec<&str> = functions.iter().map(|f| f.name.as_str()).collect();
        let _ = writeln!(
            out,
            "if (typeof module === \"object\" && module.exports) module.exports = {{ {} }};",
            names.join(", ")
        );
        out
    }
}

/// A special-function helper of the generated code: its series near 0 (in `s`, the squared
/// argument) and its closed form beyond `limit`, in each language.
struct Helper {
    name: &'static str,
    /// Doc comment of the Rust helper (`{limit}` is replaced by the series limit).
    doc: &'static str,
    /// Parameter names; when the first is `x`, the series variable is `s = x * x`.
    params: &'static [&'static str],
    series: &'static [f64],
    limit: f64,
    rust: &'static str,
    c: &'static str,
    js: &'static str,
}

/// The generated code computes values only, so the helpers whose closed form keeps full
/// accuracy down to tiny arguments switch to two series terms at [`VALUE_SERIES_LIMIT`], as
/// `f64`'s sinc does; `sinc_sqrt_slope`, whose closed form cancels, keeps its series up to
/// [`SERIES_LIMIT`].
const HELPERS: [Helper; 6] = [
    Helper {
        name: "sinc",
        doc: "`sin(x) / x`, exact at 0 (series below x^2 = {limit}).",
        params: &["x"],
        series: &SINC_2,
        limit: VALUE_SERIES_LIMIT,
        rust: "x.sin() / x",
        c: "sin(x) / x",
        js: "Math.sin(x) / x",
    },
    Helper {
        name: "sinc_with_sin",
        doc: "`sin(x) / x` given `sin(x)`, exact at 0.",
        params: &["x", "sin_x"],
        series: &SINC_2,
        limit: VALUE_SERIES_LIMIT,
        rust: "sin_x / x",
        c: "sin_x / x",
        js: "sin_x / x",
    },
    Helper {
        name: "cos_sqrt",
        doc: "`cos(sqrt(s))`, exact at 0.",
        params: &["s"],
        series: &COS_2,
        limit: VALUE_SERIES_LIMIT,
        rust: "s.sqrt().cos()",
        c: "cos(sqrt(s))",
        js: "Math.cos(Math.sqrt(s))",
    },
    Helper {
        name: "sinc_sqrt",
        doc: "`sin(sqrt(s)) / sqrt(s)`, exact at 0.",
        params: &["s"],
        series: &SINC_2,
        limit: VALUE_SERIES_LIMIT,
        rust: "let x = s.sqrt(); x.sin() / x",
        c: "sin(sqrt(s)) / sqrt(s)",
        js: "Math.sin(Math.sqrt(s)) / Math.sqrt(s)",
    },
    Helper {
        name: "sinc_sqrt_slope",
        doc: "`(cos(sqrt(s)) - sinc(sqrt(s))) / s`, exact at 0.",
        params: &["s"],
        series: &G,
        limit: SERIES_LIMIT,
        rust: "let x = s.sqrt(); (x.cos() - x.sin() / x) / s",
        c: "(cos(sqrt(s)) - sin(sqrt(s)) / sqrt(s)) / s",
        js: "(Math.cos(Math.sqrt(s)) - Math.sin(Math.sqrt(s)) / Math.sqrt(s)) / s",
    },
    Helper {
        name: "sinc_sqrt_slope_given",
        doc: "`(c - k) / s` given `c = cos(sqrt(s))` and `k = sinc(sqrt(s))`, exact at 0.",
        params: &["s", "c", "k"],
        series: &G,
        limit: SERIES_LIMIT,
        rust: "(c - k) / s",
        c: "(c - k) / s",
        js: "(c - k) / s",
    },
];

/// The helpers `h` uses, in name order, each written by `write(helper, squares, series, limit)`.
fn helpers_text(h: &Helpers, write: impl Fn(&Helper, bool, String, &str) -> String) -> String {
    let mut out = String::new();
    for name in &h.used {
        if let Some(helper) = HELPERS.iter().find(|x| x.name == *name) {
            let squares = helper.params[0] == "x";
            out.push_str(&write(helper, squares, horner(helper.series, "s"), &float(helper.limit)));
            out.push('\n');
        }
    }
    out
}

/// The Rust helpers `h` uses. `sin_cos` is the file `sin_cos.rs` beside this one, as it is:
/// the integration tests include that file and check it against the math library.
fn rust_helpers(h: &Helpers) -> String {
    let kernel = if h.used.contains("sin_cos") { include_str!("sin_cos.rs").to_owned() + "\n" } else { String::new() };
    kernel
        + &helpers_text(h, |helper, squares, series, limit| {
            let params: Vec<String> = helper.params.iter().map(|p| format!("{p}: f64")).collect();
            format!(
                "/// {}\nfn {}({}) -> f64 {{\n{}    if s < {limit} {{ {series} }} else {{ {} }}\n}}\n",
                helper.doc.replace("{limit}", limit),
                helper.name,
                params.join(", "),
                if squares { "    let s = x * x;\n" } else { "" },
                helper.rust,
            )
        })
}

fn c_helpers(h: &Helpers) -> String {
    helpers_text(h, |helper, squares, series, limit| {
        let params: Vec<String> = helper.params.iter().map(|p| format!("double {p}")).collect();
        format!(
            "static double cc_{}({}) {{\n{}    return s < {limit} ? {series} : {};\n}}\n",
            helper.name,
            params.join(", "),
            if squares { "    const double s = x * x;\n" } else { "" },
            helper.c,
        )
    })
}

fn js_helpers(h: &Helpers) -> String {
    helpers_text(h, |helper, squares, series, limit| {
        format!(
            "/** {} */\nfunction cc_{}({}) {{\n{}    return s < {limit} ? {series} : {};\n}}\n",
            helper.doc.replace("{limit}", limit).replace('`', ""),
            helper.name,
            helper.params.join(", "),
            if squares { "    const s = x * x;\n" } else { "" },
            helper.js,
        )
    })
}
