//! `Expr` as a [`Scalar`]: arithmetic and the elementary and special functions build nodes.

use core::cmp::Ordering;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, RemAssign, Sub, SubAssign};

use num_traits::{Num, One, Zero};

use super::expr::{Expr, Node, mark_branch};
use crate::scalar::Scalar;

macro_rules! binary {
    ($tr:ident, $method:ident, $assign_tr:ident, $assign:ident, $node:ident) => {
        impl $tr for Expr {
            type Output = Expr;
            #[inline]
            fn $method(self, rhs: Expr) -> Expr {
                Expr::make(Node::$node(self, rhs))
            }
        }
        impl $assign_tr for Expr {
            #[inline]
            fn $assign(&mut self, rhs: Expr) {
                *self = Expr::make(Node::$node(*self, rhs));
            }
        }
    };
}

binary!(Add, add, AddAssign, add_assign, Add);
binary!(Sub, sub, SubAssign, sub_assign, Sub);
binary!(Mul, mul, MulAssign, mul_assign, Mul);
binary!(Div, div, DivAssign, div_assign, Div);
binary!(Rem, rem, RemAssign, rem_assign, Rem);

/// `Expr op f64` and `f64 op Expr`: the constant becomes a node.
macro_rules! mixed {
    ($tr:ident, $method:ident, $node:ident) => {
        impl $tr<f64> for Expr {
            type Output = Expr;
            #[inline]
            fn $method(self, c: f64) -> Expr {
                Expr::make(Node::$node(self, Expr::constant(c)))
            }
        }
        impl $tr<Expr> for f64 {
            type Output = Expr;
            #[inline]
            fn $method(self, x: Expr) -> Expr {
                Expr::make(Node::$node(Expr::constant(self), x))
            }
        }
    };
}

mixed!(Add, add, Add);
mixed!(Sub, sub, Sub);
mixed!(Mul, mul, Mul);
mixed!(Div, div, Div);

impl Neg for Expr {
    type Output = Expr;
    #[inline]
    fn neg(self) -> Expr {
        Expr::make(Node::Neg(self))
    }
}

impl Zero for Expr {
    fn zero() -> Self {
        Expr::constant(0.0)
    }
    fn is_zero(&self) -> bool {
        self.as_constant() == Some(0.0)
    }
}

impl One for Expr {
    fn one() -> Self {
        Expr::constant(1.0)
    }
}

impl Num for Expr {
    type FromStrRadixErr = <f64 as Num>::FromStrRadixErr;
    fn from_str_radix(text: &str, radix: u32) -> Result<Self, Self::FromStrRadixErr> {
        f64::from_str_radix(text, radix).map(Expr::constant)
    }
}

impl PartialOrd for Expr {
    /// An expression has no value to compare: `None`, and the branch is recorded (see
    /// [`trace`](super::trace)).
    fn partial_cmp(&self, _other: &Self) -> Option<Ordering> {
        mark_branch();
        None
    }
}

fn unary(node: fn(Expr) -> Node, a: Expr) -> Expr {
    Expr::make(node(a))
}

impl Scalar for Expr {
    fn from_f64(value: f64) -> Self {
        Expr::constant(value)
    }
    /// The value of a constant; NaN otherwise, and the request is recorded as a branch.
    fn re(self) -> f64 {
        match self.as_constant() {
            Some(v) => v,
            None => {
                mark_branch();
                f64::NAN
            }
        }
    }
    /// Symbols stand for finite numbers.
    fn is_finite(self) -> bool {
        true
    }
    fn sin(self) -> Self {
        unary(Node::Sin, self)
    }
    fn cos(self) -> Self {
        unary(Node::Cos, self)
    }
    fn tan(self) -> Self {
        unary(Node::Tan, self)
    }
    fn asin(self) -> Self {
        unary(Node::Asin, self)
    }
    fn acos(self) -> Self {
        unary(Node::Acos, self)
    }
    fn atan(self) -> Self {
        unary(Node::Atan, self)
    }
    fn atan2(self, x: Self) -> Self {
        Expr::make(Node::Atan2(self, x))
    }
    fn sqrt(self) -> Self {
        unary(Node::Sqrt, self)
    }
    fn exp(self) -> Self {
        unary(Node::Exp, self)
    }
    fn ln(self) -> Self {
        unary(Node::Ln, self)
    }
    fn powi(self, n: i32) -> Self {
        Expr::make(Node::Powi(self, n))
    }
    fn powf(self, n: Self) -> Self {
        Expr::make(Node::Powf(self, n))
    }
    /// `|x|` has a kink: it branches on the sign, which an expression does not have.
    fn abs(self) -> Self {
        match self.as_constant() {
            Some(v) => Expr::constant(v.abs()),
            None => {
                mark_branch();
                self
            }
        }
    }
    fn hypot(self, other: Self) -> Self {
        Expr::make(Node::Hypot(self, other))
    }
    fn sinc(self) -> Self {
        unary(Node::Sinc, self)
    }
    fn sinc_given_sin(self, _sin: Self) -> Self {
        unary(Node::Sinc, self)
    }
    /// `x g(x^2)`, `g` given `cos(x)` and `sinc(x)` (see [`Node::SincSqrtSlopeGiven`]).
    fn sinc_slope_given(self, cos: Self, sinc: Self) -> Self {
        self * (self * self).sinc_sqrt_slope_given(cos, sinc)
    }
    fn cos_sqrt(self) -> Self {
        unary(Node::CosSqrt, self)
    }
    fn sinc_sqrt(self) -> Self {
        unary(Node::SincSqrt, self)
    }
    fn cos_sinc_sqrt(self) -> (Self, Self) {
        (self.cos_sqrt(), self.sinc_sqrt())
    }
    /// `x g(x^2)`: one formula (a symbol has no value to branch on).
    fn sinc_slope(self) -> Self {
        self * (self * self).sinc_sqrt_slope()
    }
    /// The formula of `r^2`: a symbol has no value to overflow.
    fn cos_sinc_norm(a: Self, b: Self) -> (Self, Self) {
        (a * a + b * b).cos_sinc_sqrt()
    }
    fn sinc_sqrt_slope(self) -> Self {
        unary(Node::SincSqrtSlope, self)
    }
    fn sinc_sqrt_slope_given(self, c: Self, k: Self) -> Self {
        Expr::make(Node::SincSqrtSlopeGiven(self, c, k))
    }
}
