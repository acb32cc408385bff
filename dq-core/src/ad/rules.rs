//! The derivative rules: each elementary function's value and derivative, written once.
//!
//! Every rule calls [`DualVec::chain`] with `f(x)` and `f'(x)` computed on the value part,
//! which is itself a [`Scalar`]; so nested duals (second derivatives) follow for free.
//! The special functions have rules too, from exact identities (`g(s) = (cos x - sinc x)/x^2`
//! at `x = sqrt(s)`, itself exact at 0, see [`crate::special`]):
//!
//! ```text
//! sinc'(x) = x g(x^2)      d/ds cos(sqrt s) = -sinc(sqrt s) / 2      d/ds sinc(sqrt s) = g(s) / 2
//! ```
//!
//! so a dual number pays one chain-rule step instead of a series evaluated on duals.

use crate::ad::DualVec;
use crate::scalar::Scalar;

impl<T: Scalar, const N: usize> Scalar for DualVec<T, N> {
    #[inline(always)]
    fn from_f64(value: f64) -> Self {
        Self::constant(T::from_f64(value))
    }
    #[inline(always)]
    fn re(self) -> f64 {
        self.re.re()
    }
    #[inline(always)]
    fn is_finite(self) -> bool {
        self.re.is_finite() && self.eps.iter().all(|e| e.is_finite())
    }
    #[inline(always)]
    fn sin(self) -> Self {
        let (s, c) = self.re.sin_cos();
        self.chain(s, c)
    }
    #[inline(always)]
    fn cos(self) -> Self {
        let (s, c) = self.re.sin_cos();
        self.chain(c, -s)
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.re.sin_cos();
        (self.chain(s, c), self.chain(c, -s))
    }
    #[inline(always)]
    fn tan(self) -> Self {
        let t = self.re.tan();
        self.chain(t, T::one() + t * t)
    }
    #[inline(always)]
    fn asin(self) -> Self {
        let x = self.re;
        self.chain(x.asin(), (T::one() - x * x).sqrt().recip())
    }
    #[inline(always)]
    fn acos(self) -> Self {
        let x = self.re;
        self.chain(x.acos(), -(T::one() - x * x).sqrt().recip())
    }
    #[inline(always)]
    fn atan(self) -> Self {
        let x = self.re;
        self.chain(x.atan(), (T::one() + x * x).recip())
    }
    #[inline(always)]
    fn atan2(self, x: Self) -> Self {
        // d atan2(y, x) = (x dy - y dx) / (x^2 + y^2)
        let (y0, x0) = (self.re, x.re);
        let r2 = x0 * x0 + y0 * y0;
        let (a, b) = (x0 / r2, -y0 / r2);
        let mut eps = self.eps;
        for (e, dx) in eps.iter_mut().zip(x.eps) {
            *e = a * *e + b * dx;
        }
        Self { re: y0.atan2(x0), eps }
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        let r = self.re.sqrt();
        self.chain(r, (r + r).recip())
    }
    #[inline(always)]
    fn exp(self) -> Self {
        let e = self.re.exp();
        self.chain(e, e)
    }
    #[inline(always)]
    fn ln(self) -> Self {
        self.chain(self.re.ln(), self.re.recip())
    }
    #[inline(always)]
    fn powi(self, n: i32) -> Self {
        if n == 0 {
            return <Self as num_traits::One>::one();
        }
        let p = self.re.powi(n - 1);
        self.chain(p * self.re, T::from_f64(f64::from(n)) * p)
    }
    #[inline(always)]
    fn powf(self, n: Self) -> Self {
        // x^n = exp(n ln x)
        (n * self.ln()).exp()
    }
    #[inline(always)]
    fn abs(self) -> Self {
        if self.re.re() < 0.0 { -self } else { self }
    }
    #[inline(always)]
    fn sinc(self) -> Self {
        let x = self.re;
        self.chain(x.sinc(), x.sinc_slope())
    }
    #[inline(always)]
    fn sinc_given_sin(self, sin: Self) -> Self {
        let x = self.re;
        self.chain(x.sinc_given_sin(sin.re), x.sinc_slope())
    }
    #[inline(always)]
    fn sinc_given_sin_cos(self, sin: Self, cos: Self) -> Self {
        let x = self.re;
        let k = x.sinc_given_sin_cos(sin.re, cos.re);
        self.chain(k, x.sinc_slope_given(cos.re, k))
    }
    #[inline(always)]
    fn cos_sqrt(self) -> Self {
        let s = self.re;
        self.chain(s.cos_sqrt(), -s.sinc_sqrt() * T::from_f64(0.5))
    }
    #[inline(always)]
    fn sinc_sqrt(self) -> Self {
        let s = self.re;
        self.chain(s.sinc_sqrt(), s.sinc_sqrt_slope() * T::from_f64(0.5))
    }
    #[inline(always)]
    fn cos_sinc_sqrt(self) -> (Self, Self) {
        let s = self.re;
        let (c, k) = s.cos_sinc_sqrt();
        let half = T::from_f64(0.5);
        // g(s) = (c - k)/s away from 0 reuses (c, k); its series near 0
        let g = s.sinc_sqrt_slope_given(c, k);
        (self.chain(c, -k * half), self.chain(k, g * half))
    }
    #[inline(always)]
    fn cos_sinc_norm(a: Self, b: Self) -> (Self, Self) {
        // values from the inner scalar (finite where r^2 overflows); with s = r^2,
        // dc = -(k/2) ds, dk = (g/2) ds and ds / 2 = a da + b db
        let (c, k) = T::cos_sinc_norm(a.re, b.re);
        let g = (a.re * a.re + b.re * b.re).sinc_sqrt_slope_given(c, k);
        let mut ce = a.eps;
        let mut ke = a.eps;
        for ((ci, ki), (da, db)) in ce.iter_mut().zip(ke.iter_mut()).zip(a.eps.iter().zip(b.eps)) {
            let half_ds = a.re * *da + b.re * db;
            *ci = -k * half_ds;
            *ki = g * half_ds;
        }
        (Self { re: c, eps: ce }, Self { re: k, eps: ke })
    }
    #[inline(always)]
    fn hypot(self, other: Self) -> Self {
        // d hypot = (x dx + y dy) / hypot. At (0, 0) hypot has no derivative; its tangent is
        // taken as 0 there, which makes nested norms exact: |(0, 0, z)| = hypot(hypot(0, 0), z)
        // has the derivative sign(z) dz at z != 0.
        let h = self.re.hypot(other.re);
        let (a, b) = if h > T::zero() { (self.re / h, other.re / h) } else { (T::zero(), T::zero()) };
        let mut eps = self.eps;
        for (e, dy) in eps.iter_mut().zip(other.eps) {
            *e = a * *e + b * dy;
        }
        Self { re: h, eps }
    }
}
