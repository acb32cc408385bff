//! The dual number type and its arithmetic.

use core::cmp::Ordering;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, RemAssign, Sub, SubAssign};

use num_traits::{Num, One, Zero};

use crate::scalar::Scalar;

/// A dual number with `N` tangents: `re + eps[0] e_0 + ... + eps[N-1] e_{N-1}`, `e_i e_j = 0`.
///
/// `Copy`, no heap; `T` is any [`Scalar`], including another `DualVec` (nested duals give
/// higher derivatives). Comparisons (`==`, `<`) look at the value part only, as in
/// num-dual, so that `PartialEq` and `PartialOrd` agree; compare tangents with the `approx`
/// traits (`abs_diff_eq!`) or field by field.
///
/// ```
/// use dq_core::{DualVec, Scalar};
/// // f(x, y) = x sin(y) at (2, 0): value 0, gradient (sin 0, 2 cos 0) = (0, 2).
/// let [x, y] = dq_core::variables([2.0_f64, 0.0]);
/// let f = x * y.sin();
/// assert_eq!(f.re, 0.0);
/// assert_eq!(f.eps, [0.0, 2.0]);
/// ```
#[derive(Clone, Copy, Debug)]
pub struct DualVec<T, const N: usize> {
    /// The value.
    pub re: T,
    /// The tangents: derivatives of the value along the `N` seed directions.
    pub eps: [T; N],
}

/// A dual number with one tangent: `re + eps e`, `e^2 = 0`.
///
/// ```
/// use dq_core::{Dual, Scalar};
/// let x = Dual::variable(3.0_f64);
/// let y = x * x;
/// assert_eq!((y.re, y.eps[0]), (9.0, 6.0));
/// ```
pub type Dual<T> = DualVec<T, 1>;

impl<T: Scalar, const N: usize> DualVec<T, N> {
    /// A dual number with the given value and tangents.
    ///
    /// ```
    /// let x = dq_core::DualVec::new(1.0_f64, [0.5, 2.0]);
    /// assert_eq!(x.eps[1], 2.0);
    /// ```
    #[inline(always)]
    #[must_use]
    pub const fn new(re: T, eps: [T; N]) -> Self {
        Self { re, eps }
    }

    /// A constant: value `re`, every tangent zero.
    ///
    /// ```
    /// let c = dq_core::DualVec::<f64, 3>::constant(2.0);
    /// assert_eq!(c.eps, [0.0; 3]);
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn constant(re: T) -> Self {
        Self { re, eps: [T::zero(); N] }
    }

    /// The `i`-th independent variable: value `re`, tangent `e_i`.
    /// Returns a constant when `i >= N`.
    ///
    /// ```
    /// let x = dq_core::DualVec::<f64, 2>::seeded(4.0, 1);
    /// assert_eq!(x.eps, [0.0, 1.0]);
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn seeded(re: T, i: usize) -> Self {
        let mut d = Self::constant(re);
        if let Some(e) = d.eps.get_mut(i) {
            *e = T::one();
        }
        d
    }

    /// The chain rule, the one place where derivatives are propagated through a function:
    /// given `f(re)` and `f'(re)`, returns `f(self)` with tangents `f'(re) * eps`.
    ///
    /// ```
    /// use dq_core::{Dual, Scalar};
    /// let x = Dual::variable(0.3_f64);
    /// let y = x.chain(x.re.exp(), x.re.exp()); // exp
    /// assert_eq!(y.eps[0], 0.3_f64.exp());
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn chain(self, value: T, derivative: T) -> Self {
        Self { re: value, eps: self.eps.map(|e| e * derivative) }
    }
}

impl<T: Scalar> DualVec<T, 1> {
    /// The independent variable `x`: value `x`, tangent 1.
    ///
    /// ```
    /// let x = dq_core::Dual::variable(2.0_f64);
    /// assert_eq!(x.eps, [1.0]);
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn variable(x: T) -> Self {
        Self { re: x, eps: [T::one()] }
    }

    /// The single tangent (the derivative).
    ///
    /// ```
    /// use dq_core::{Dual, Scalar};
    /// assert_eq!(Dual::variable(1.0_f64).exp().tangent(), 1.0_f64.exp());
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn tangent(&self) -> T {
        self.eps[0]
    }
}

impl<T: Scalar, const N: usize> PartialEq for DualVec<T, N> {
    /// The values are equal (the tangents are not compared).
    #[inline(always)]
    fn eq(&self, other: &Self) -> bool {
        self.re == other.re
    }
}

impl<T: Scalar, const N: usize> PartialOrd for DualVec<T, N> {
    #[inline(always)]
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        self.re.partial_cmp(&other.re)
    }
}

impl<T: Scalar, const N: usize> Zero for DualVec<T, N> {
    #[inline(always)]
    fn zero() -> Self {
        Self::constant(T::zero())
    }
    #[inline(always)]
    fn is_zero(&self) -> bool {
        self.re.is_zero() && self.eps.iter().all(Zero::is_zero)
    }
}

impl<T: Scalar, const N: usize> One for DualVec<T, N> {
    #[inline(always)]
    fn one() -> Self {
        Self::constant(T::one())
    }
}

impl<T: Scalar, const N: usize> Num for DualVec<T, N> {
    type FromStrRadixErr = T::FromStrRadixErr;
    fn from_str_radix(str: &str, radix: u32) -> Result<Self, Self::FromStrRadixErr> {
        T::from_str_radix(str, radix).map(Self::constant)
    }
}

impl<T: Scalar, const N: usize> Neg for DualVec<T, N> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self { re: -self.re, eps: self.eps.map(|e| -e) }
    }
}

impl<T: Scalar, const N: usize> Add for DualVec<T, N> {
    type Output = Self;
    #[inline(always)]
    fn add(mut self, rhs: Self) -> Self {
        self.re += rhs.re;
        for (a, b) in self.eps.iter_mut().zip(rhs.eps) {
            *a += b;
        }
        self
    }
}

impl<T: Scalar, const N: usize> Sub for DualVec<T, N> {
    type Output = Self;
    #[inline(always)]
    fn sub(mut self, rhs: Self) -> Self {
        self.re -= rhs.re;
        for (a, b) in self.eps.iter_mut().zip(rhs.eps) {
            *a -= b;
        }
        self
    }
}

impl<T: Scalar, const N: usize> Mul for DualVec<T, N> {
    type Output = Self;
    /// Product rule: `(a b)' = a' b + a b'`.
    #[inline(always)]
    fn mul(self, rhs: Self) -> Self {
        let mut eps = self.eps;
        for (e, b) in eps.iter_mut().zip(rhs.eps) {
            *e = *e * rhs.re + self.re * b;
        }
        Self { re: self.re * rhs.re, eps }
    }
}

impl<T: Scalar, const N: usize> Div for DualVec<T, N> {
    type Output = Self;
    /// Quotient rule: `(a / b)' = (a' - (a / b) b') / b`.
    #[inline(always)]
    fn div(self, rhs: Self) -> Self {
        let re = self.re / rhs.re;
        let inv = T::one() / rhs.re;
        let mut eps = self.eps;
        for (e, b) in eps.iter_mut().zip(rhs.eps) {
            *e = (*e - re * b) * inv;
        }
        Self { re, eps }
    }
}

impl<T: Scalar, const N: usize> Rem for DualVec<T, N> {
    type Output = Self;
    /// `a mod b = a - b trunc(a / b)`; the integer part has derivative zero.
    #[inline(always)]
    fn rem(self, rhs: Self) -> Self {
        let re = self.re % rhs.re;
        let k = (self.re - re) / rhs.re;
        let mut eps = self.eps;
        for (e, b) in eps.iter_mut().zip(rhs.eps) {
            *e -= k * b;
        }
        Self { re, eps }
    }
}

macro_rules! assign_ops {
    ($($tr:ident $method:ident $op:tt),*) => {$(
        impl<T: Scalar, const N: usize> $tr for DualVec<T, N> {
            #[inline(always)]
            fn $method(&mut self, rhs: Self) {
                *self = *self $op rhs;
            }
        }
    )*};
}
assign_ops!(AddAssign add_assign +, SubAssign sub_assign -, MulAssign mul_assign *, DivAssign div_assign /, RemAssign rem_assign %);

// Mixed arithmetic with `f64` constants (num-dual's `x * 2.0`, `2.0 * x`): the constant
// has zero tangents, so these are the all-dual operations with the zero products skipped.

impl<T: Scalar, const N: usize> Add<f64> for DualVec<T, N> {
    type Output = Self;
    #[inline(always)]
    fn add(self, c: f64) -> Self {
        Self { re: self.re + c, eps: self.eps }
    }
}

impl<T: Scalar, const N: usize> Sub<f64> for DualVec<T, N> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, c: f64) -> Self {
        Self { re: self.re - c, eps: self.eps }
    }
}

impl<T: Scalar, const N: usize> Mul<f64> for DualVec<T, N> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, c: f64) -> Self {
        Self { re: self.re * c, eps: self.eps.map(|e| e * c) }
    }
}

impl<T: Scalar, const N: usize> Div<f64> for DualVec<T, N> {
    type Output = Self;
    #[inline(always)]
    fn div(self, c: f64) -> Self {
        Self { re: self.re / c, eps: self.eps.map(|e| e / c) }
    }
}

impl<T: Scalar, const N: usize> Add<DualVec<T, N>> for f64 {
    type Output = DualVec<T, N>;
    #[inline(always)]
    fn add(self, x: DualVec<T, N>) -> DualVec<T, N> {
        x + self
    }
}

impl<T: Scalar, const N: usize> Sub<DualVec<T, N>> for f64 {
    type Output = DualVec<T, N>;
    #[inline(always)]
    fn sub(self, x: DualVec<T, N>) -> DualVec<T, N> {
        -x + self
    }
}

impl<T: Scalar, const N: usize> Mul<DualVec<T, N>> for f64 {
    type Output = DualVec<T, N>;
    #[inline(always)]
    fn mul(self, x: DualVec<T, N>) -> DualVec<T, N> {
        x * self
    }
}

impl<T: Scalar, const N: usize> Div<DualVec<T, N>> for f64 {
    type Output = DualVec<T, N>;
    #[inline(always)]
    fn div(self, x: DualVec<T, N>) -> DualVec<T, N> {
        DualVec::constant(T::from_f64(self)) / x
    }
}
