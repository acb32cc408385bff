//! Code generation for any model: its tip pose and geometric Jacobian traced with the
//! symbolic scalar of `dq-core` ([`dq_core::symbolic`]) into straight-line functions, printed
//! as Rust, C, JavaScript or LaTeX. The same generic `pose` runs on `f64`, on AD duals and here on
//! expressions. The Jacobian of a plain chain (sections of two coordinates) is traced
//! through the same arc-by-arc twists as the library's own geometric Jacobian, so nothing is
//! differentiated that an arc does not move; other models are forward AD on expressions
//! (`DualVec<Expr, 1>`, one pass per coordinate, the passes sharing every common
//! subexpression).
//!
//! Contract of the generated code (the same in C, Rust and JavaScript):
//! - `NAME_fk(q) -> [f64; 8]`: the tip as a unit dual quaternion, real part `(w, x, y, z)`
//!   then dual part, the numbers `ccrobot fk --json` prints under `dual_quaternion`;
//! - `NAME_jacobian(q) -> [f64; 6 * DOF]`: the geometric Jacobian `[J_v; J_w]`, row-major,
//!   as `ccrobot jacobian --json`.
//!
//! ```
//! use cc_robot::{codegen, presets};
//! let robot = presets::paper_robot();
//! let fk = codegen::fk_function(&robot, "paper_fk").unwrap();
//! assert_eq!(fk.outputs.len(), 8);
//! let q = [0.5, 0.8, 1.0, -0.6];
//! let x = cc_robot::Kinematics::pose(&robot, &q).unwrap().to_array();
//! for (e, v) in fk.outputs.iter().zip(x) {
//!     assert!((e.evaluate(&q) - v).abs() < 1e-12);
//! }
//! assert!(fk.rust().contains("pub fn paper_fk(q: &[f64; 4]) -> [f64; 8]"));
//! ```

use dq_core::symbolic::{Expr, Function, trace};
use dq_core::{DualVec, Scalar};

use crate::chain::Chain;
use crate::error::{RobotError, check_configuration};
use crate::kinematics::Kinematics;
use crate::kinematics::ad::angular;
use crate::kinematics::plain::PLAIN_SECTIONS;
use crate::model::CoordinateRole;

fn variables(dof: usize) -> Vec<Expr> {
    (0..dof).map(|i| Expr::variable(u32::try_from(i).unwrap_or(u32::MAX))).collect()
}

/// The tip pose of `model` as a function `q -> [rw, rx, ry, rz, dw, dx, dy, dz]`.
///
/// Errors: the model's own (it is evaluated at symbolic `q`), and
/// [`RobotError::Symbolic`] if its code branches on a value.
///
/// ```
/// let fk = cc_robot::codegen::fk_function(&cc_robot::examples::PaperRobot, "f").unwrap();
/// assert_eq!(fk.inputs, 4);
/// ```
pub fn fk_function<K: Kinematics>(model: &K, name: &str) -> Result<Function, RobotError> {
    fk_at(model, name, &variables(model.dof()))
}

/// The tip pose at `q`, expressions of the inputs (a variable, or a constant to
/// specialise the formula: `[0, 0, L]` is a straight extensible section).
///
/// ```
/// use dq_core::symbolic::Expr;
/// let robot = cc_robot::presets::paper_robot();
/// let straight = cc_robot::codegen::fk_at(&robot, "f", &[Expr::constant(0.0); 4]).unwrap();
/// assert_eq!(straight.outputs[7].as_constant(), Some(480.0)); // dz = 960 / 2
/// ```
pub fn fk_at<K: Kinematics>(model: &K, name: &str, q: &[Expr]) -> Result<Function, RobotError> {
    let pose = trace(|| model.pose(q))??;
    Ok(Function::new(name, model.dof(), pose.to_array().to_vec()))
}

/// The geometric Jacobian `[J_v; J_w]` of `model` as a function `q -> [f64; 6 * dof]`,
/// row-major (rows `vx, vy, vz, wx, wy, wz`): from the arcs' twists for a plain chain, by
/// forward AD on expressions otherwise.
///
/// ```
/// use cc_robot::{Kinematics, codegen, presets};
/// let robot = presets::paper_robot();
/// let j = codegen::jacobian_function(&robot, "paper_jacobian").unwrap();
/// let q = [0.3, 0.2, 0.9, -1.0];
/// let ad = robot.geometric_jacobian(&q).unwrap();
/// for row in 0..6 {
///     for col in 0..4 {
///         assert!((j.outputs[row * 4 + col].evaluate(&q) - ad[(row, col)]).abs() < 1e-12);
///     }
/// }
/// ```
pub fn jacobian_function<K: Kinematics>(model: &K, name: &str) -> Result<Function, RobotError> {
    jacobian_at(model, name, &variables(model.dof()))
}

/// The geometric Jacobian at `q`, expressions of the inputs (see [`fk_at`]).
///
/// ```
/// use dq_core::symbolic::Expr;
/// let robot = cc_robot::presets::paper_robot().with_coordinates(cc_robot::Coordinates::BendingVector);
/// let j = cc_robot::codegen::jacobian_at(&robot, "j", &[Expr::constant(0.0); 4]).unwrap();
/// assert_eq!(j.outputs[0].as_constant(), Some(720.0)); // d x / d u1 at straight: L1 / 2 + L2
/// ```
pub fn jacobian_at<K: Kinematics>(model: &K, name: &str, q: &[Expr]) -> Result<Function, RobotError> {
    let dof = model.dof();
    let columns = trace(|| -> Result<Vec<[Expr; 6]>, RobotError> {
        if let Some(columns) = twist_columns(model, q)? {
            return Ok(columns);
        }
        let mut columns = Vec::with_capacity(dof);
        for j in 0..dof {
            let seeded: Vec<DualVec<Expr, 1>> = q
                .iter()
                .enumerate()
                .map(|(i, v)| if i == j { DualVec::new(*v, [Expr::from_f64(1.0)]) } else { DualVec::constant(*v) })
                .collect();
            let x = model.pose(&seeded)?;
            let p = x.translation();
            let r0 = x.real.map(|c| c.re);
            let w = angular(&x.real, r0, 0);
            columns.push([p[0].eps[0], p[1].eps[0], p[2].eps[0], w[0], w[1], w[2]]);
        }
        Ok(columns)
    })??;
    let outputs = (0..6).flat_map(|row| columns.iter().map(move |c| c[row])).collect();
    Ok(Function::new(name, dof, outputs))
}

/// The Jacobian's columns of a model that is a plain chain, from each arc's twist (the
/// library's `geometric_jacobian` of such chains, traced); `None` for other models.
fn twist_columns<K: Kinematics>(model: &K, q: &[Expr]) -> Result<Option<Vec<[Expr; 6]>>, RobotError> {
    let Some(chain) = model.as_chain() else { return Ok(None) };
    let Some(plain) = chain.plain_sections().filter(|p| p.len() <= PLAIN_SECTIONS) else { return Ok(None) };
    check_configuration(q, chain.dof())?;
    let mut columns = vec![[Expr::constant(0.0); 6]; q.len()];
    chain.plain_tip_columns(plain, q, |j, v, w| columns[j] = [v[0], v[1], v[2], w[0], w[1], w[2]]);
    Ok(Some(columns))
}

/// The shortening of every tendon of `chain` (mm, in the order of
/// [`tendon_rows`](crate::ConfigurationSpace::tendon_rows)) as a function of `q`.
///
/// ```
/// let robot = cc_robot::presets::paper_robot();
/// let f = cc_robot::codegen::tendons_function(&robot, "l").unwrap();
/// let q = [0.5, 0.0, 0.0, 0.0];
/// assert!((f.outputs[0].evaluate(&q) - 5.0).abs() < 1e-12); // R phi = 10 mm x 0.5 rad
/// ```
pub fn tendons_function(chain: &Chain, name: &str) -> Result<Function, RobotError> {
    let space = chain.space();
    let q = variables(space.dof());
    let out = trace(|| -> Result<Vec<Expr>, RobotError> {
        let mut out = vec![Expr::constant(0.0); space.tendon_rows().len()];
        space.tendon_shortenings_into(&q, &mut out)?;
        Ok(out)
    })??;
    Ok(Function::new(name, space.dof(), out))
}

/// The frames of `at` (`(section, s)` as in [`Chain::frames_at`]) as a function of `q`:
/// eight numbers per frame, as [`fk_function`]'s.
///
/// ```
/// let robot = cc_robot::presets::paper_robot();
/// let f = cc_robot::codegen::frames_function(&robot, "x", &[(1, 0.5)]).unwrap();
/// assert_eq!(f.outputs.len(), 8);
/// assert_eq!(f.outputs[7].evaluate(&[0.0; 4]), 360.0); // z = 720 mm, halved in the dual part
/// ```
pub fn frames_function(chain: &Chain, name: &str, at: &[(usize, f64)]) -> Result<Function, RobotError> {
    let q = variables(chain.dof());
    let frames = trace(|| chain.frames_at(&q, at))??;
    Ok(Function::new(name, chain.dof(), frames.iter().flat_map(|f| f.pose.to_array()).collect()))
}

/// The frames of [`Chain::backbone_poses`] (`per_section` intervals a section) as a function
/// of `q`: eight numbers per frame, in the order of [`Chain::backbone_layout`].
///
/// ```
/// let robot = cc_robot::presets::paper_robot();
/// let f = cc_robot::codegen::backbone_function(&robot, "b", 4).unwrap();
/// assert_eq!(f.outputs.len(), 8 * 9);
/// ```
pub fn backbone_function(chain: &Chain, name: &str, per_section: usize) -> Result<Function, RobotError> {
    let q = variables(chain.dof());
    let poses = trace(|| chain.backbone_poses(&q, per_section))??;
    Ok(Function::new(name, chain.dof(), poses.into_iter().flat_map(|x| x.to_array()).collect()))
}

/// LaTeX names of the coordinates of `model` (`\varphi_{1}`, `\delta_{1}`, `u_{2}`, `L_{2}`, `\tau_{1}`;
/// `\theta_{k}` and `d_{k}` for the `k`-th joint, revolute or prismatic).
///
/// ```
/// let names = cc_robot::codegen::latex_names(&cc_robot::presets::paper_robot());
/// assert_eq!(names[1], r"\delta_{1}");
/// ```
#[must_use]
pub fn latex_names<K: Kinematics>(model: &K) -> Vec<String> {
    model
        .space()
        .kinds()
        .iter()
        .map(|k| {
            let symbol = match k.role {
                CoordinateRole::Phi => r"\varphi",
                CoordinateRole::Delta => r"\delta",
                CoordinateRole::U => "u",
                CoordinateRole::V => "v",
                CoordinateRole::Length => "L",
                CoordinateRole::Twist => r"\tau",
                // joints numbered among joints, as in a DH table
                CoordinateRole::Angle => r"\theta",
                CoordinateRole::Displacement => "d",
            };
            format!("{symbol}_{{{}}}", k.section + 1)
        })
        .collect()
}

/// A robot name as a lower-case Rust, C and JavaScript identifier (`"paper (through routing)"` ->
/// `paper_through_routing`).
///
/// ```
/// assert_eq!(cc_robot::codegen::identifier("Snake 2"), "snake_2");
/// assert_eq!(cc_robot::codegen::identifier("2x"), "robot_2x");
/// ```
#[must_use]
pub fn identifier(name: &str) -> String {
    let mut out = String::new();
    for c in name.chars() {
        if c.is_ascii_alphanumeric() {
            out.push(c.to_ascii_lowercase());
        } else if !out.ends_with('_') && !out.is_empty() {
            out.push('_');
        }
    }
    let out = out.trim_end_matches('_').to_owned();
    if out.is_empty() || out.starts_with(|c: char| c.is_ascii_digit()) { format!("robot_{out}") } else { out }
}

/// Which functions [`source`] writes.
///
/// ```
/// use cc_robot::codegen::Generated;
/// assert_eq!(Generated::parse("all"), Some(Generated::All));
/// assert_eq!(Generated::parse("ik"), None);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Generated {
    /// `NAME_fk`, the tip pose.
    Fk,
    /// `NAME_jacobian`, the geometric Jacobian.
    Jacobian,
    /// Both, sharing the helpers.
    All,
}

impl Generated {
    /// Parses `fk`, `jacobian` or `all`.
    ///
    /// ```
    /// assert_eq!(cc_robot::codegen::Generated::parse("fk"), Some(cc_robot::codegen::Generated::Fk));
    /// ```
    #[must_use]
    pub fn parse(word: &str) -> Option<Self> {
        match word {
            "fk" => Some(Self::Fk),
            "jacobian" => Some(Self::Jacobian),
            "all" => Some(Self::All),
            _ => None,
        }
    }
}

/// The source text of `what` for `model` in `language`, the functions named `PREFIX_fk`
/// and `PREFIX_jacobian`, with `header` as the first comment: what `ccrobot codegen` prints
/// and `continuum_dq`'s `Robot.codegen` returns.
///
/// ```
/// use cc_robot::codegen::{Generated, source};
/// use dq_core::symbolic::Language;
/// let text = source(&cc_robot::presets::paper_robot(), "paper", Language::C, Generated::Fk, "made here").unwrap();
/// assert!(text.starts_with("/* made here */"));
/// assert!(text.contains("void paper_fk(const double q[4], double out[8])"));
/// ```
pub fn source<K: Kinematics>(
    model: &K,
    prefix: &str,
    language: dq_core::symbolic::Language,
    what: Generated,
    header: &str,
) -> Result<String, RobotError> {
    use dq_core::symbolic::Language;
    let fk = || fk_function(model, &format!("{prefix}_fk"));
    let jacobian = || jacobian_function(model, &format!("{prefix}_jacobian"));
    let functions = match what {
        Generated::Fk => vec![fk()?],
        Generated::Jacobian => vec![jacobian()?],
        Generated::All => vec![fk()?, jacobian()?],
    };
    Ok(match language {
        Language::Rust => format!("// {header}\n\n{}", Function::rust_module(&functions)),
        Language::C => format!("/* {header} */\n{}", Function::c_module(&functions)),
        Language::JavaScript => format!("// {header}\n{}", Function::javascript_module(&functions)),
        Language::Latex => {
            let names = latex_names(model);
            let names: Vec<&str> = names.iter().map(String::as_str).collect();
            let mut out = format!("% {header}\n");
            for f in &functions {
                let outputs: Vec<String> = if f.name.ends_with("_fk") {
                    ["r_w", "r_x", "r_y", "r_z", "d_w", "d_x", "d_y", "d_z"].map(str::to_owned).to_vec()
                } else {
                    let dof = model.dof();
                    (0..6 * dof).map(|k| format!("J_{{{},{}}}", k / dof + 1, k % dof + 1)).collect()
                };
                let outputs: Vec<&str> = outputs.iter().map(String::as_str).collect();
                out.push_str(&f.latex(&names, &outputs));
                out.push('\n');
            }
            out
        }
    })
}
