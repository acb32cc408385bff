//! BDF-alpha, the implicit time discretisation of Till, Aloi and Rucker (IJRR 2019): every
//! time derivative at step `n` is a linear combination of the variable now and a history
//! of earlier steps,
//!
//! ```text
//! x_t(n) = c0 x(n) + x_h(n)
//! x_h(n) = c1 x(n-1) + c2 x(n-2) + d1 x_t(n-1)
//! c0 = (1.5 + a) / (dt (1 + a)),  c1 = -2 / dt,  c2 = (0.5 + a) / (dt (1 + a)),  d1 = a / (1 + a)
//! ```
//!
//! with `a` in `[-0.5, 0]`, second order throughout (exact on quadratics): `a = 0` is BDF2,
//! which damps the highest frequencies (L-stable), `a = -0.5` the trapezoidal rule, which
//! damps nothing; values between blend the two.

/// The coefficients of BDF-alpha for one time step `dt` (s) and `alpha`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct BdfAlpha {
    /// The weight of the present value (1/s).
    pub c0: f64,
    c1: f64,
    c2: f64,
    d1: f64,
}

impl BdfAlpha {
    /// The coefficients for `dt` (s, positive) and `alpha` (in `[-0.5, 0]`; checked by the
    /// caller).
    pub(crate) fn new(dt: f64, alpha: f64) -> Self {
        let scale = dt * (1.0 + alpha);
        Self { c0: (1.5 + alpha) / scale, c1: -2.0 / dt, c2: (0.5 + alpha) / scale, d1: alpha / (1.0 + alpha) }
    }

    /// The history of the first step after rest at `x0` (the same value at every earlier
    /// step, no rate): `(c1 + c2) x0`.
    pub(crate) fn at_rest(&self, x0: f64) -> f64 {
        (self.c1 + self.c2) * x0
    }

    /// The history of the next step from this step's value `x`, the previous step's value
    /// `previous` and this step's history `history`: `x_h(n+1) = (c1 + d1 c0) x(n) + c2
    /// x(n-1) + d1 x_h(n)`, since `x_t(n) = c0 x(n) + x_h(n)`.
    pub(crate) fn advance(&self, x: f64, previous: f64, history: f64) -> f64 {
        (self.c1 + self.d1 * self.c0) * x + self.c2 * previous + self.d1 * history
    }
}

#[cfg(test)]
mod tests {
    use super::BdfAlpha;

    /// Drives the scheme along `f` with its exact derivative `df` at the start and returns
    /// the largest error of `x_t` over `steps` steps.
    fn worst(alpha: f64, f: impl Fn(f64) -> f64, df: impl Fn(f64) -> f64) -> f64 {
        let dt = 0.05;
        let b = BdfAlpha::new(dt, alpha);
        // the history of step 1 from x(0), x(-1) and the exact x_t(0)
        let t0 = 0.0;
        let mut history = b.c1 * f(t0) + b.c2 * f(t0 - dt) + b.d1 * df(t0);
        let (mut previous, mut worst) = (f(t0), 0.0_f64);
        for n in 1..=40 {
            let t = n as f64 * dt;
            let x = f(t);
            let rate = b.c0 * x + history;
            worst = worst.max((rate - df(t)).abs());
            history = b.advance(x, previous, history);
            previous = x;
        }
        worst
    }

    #[test]
    fn every_alpha_is_second_order_exact_on_parabolas_not_on_cubics() {
        for alpha in [-0.5, -0.3, -0.1, 0.0] {
            assert!(worst(alpha, |t| 2.0 - 3.0 * t, |_| -3.0) < 1e-12, "alpha {alpha}");
            assert!(worst(alpha, |t| 1.0 + t - 4.0 * t * t, |t| 1.0 - 8.0 * t) < 1e-11, "alpha {alpha}");
            assert!(worst(alpha, |t| t * t * t, |t| 3.0 * t * t) > 1e-5, "alpha {alpha}");
        }
    }

    #[test]
    fn rest_gives_no_rate() {
        let b = BdfAlpha::new(0.01, -0.2);
        let x0 = 3.5;
        assert!((b.c0 * x0 + b.at_rest(x0)).abs() < 1e-12);
    }
}
