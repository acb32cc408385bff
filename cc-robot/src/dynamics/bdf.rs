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
//!
//! The first step from rest is one implicit Euler step (`x_t(1) = (x(1) - x(0)) / dt`):
//! BDF-alpha's own start (`x(-1) = x(0)`, `x_t(0) = 0`) assumes no acceleration at `t = 0`,
//! which a load let go at `t = 0` breaks, and the error it leaves in the rates is first
//! order in `dt` for the whole run. One Euler step errs by `O(dt^2)` once.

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
    #[cfg(test)]
    pub(crate) fn at_rest(&self, x0: f64) -> f64 {
        (self.c1 + self.c2) * x0
    }

    /// The weight of the present value in the first step, implicit Euler's `1 / dt`.
    pub(crate) fn first_c0(&self) -> f64 {
        -self.c1 / 2.0
    }

    /// The history of the first (implicit Euler) step from rest at `x0`: `-x0 / dt`.
    pub(crate) fn first_history(&self, x0: f64) -> f64 {
        -self.first_c0() * x0
    }

    /// The history of the second step from the first step's value `x1` and the start's
    /// `x0`: BDF-alpha's with the first step's rate `(x1 - x0) / dt`.
    pub(crate) fn after_first(&self, x1: f64, x0: f64) -> f64 {
        let rate = self.first_c0() * (x1 - x0);
        self.c1 * x1 + self.c2 * x0 + self.d1 * rate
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
    fn the_euler_start_is_exact_on_lines_and_second_order_after_it() {
        // x = 2 + 3 t from t = 0 (a rate at the start: no longer at rest)
        for alpha in [-0.5, -0.2, 0.0] {
            let dt = 0.01;
            let b = BdfAlpha::new(dt, alpha);
            let x = |t: f64| 2.0 + 3.0 * t;
            assert!((b.first_c0() * x(dt) + b.first_history(x(0.0)) - 3.0).abs() < 1e-10);
            let h2 = b.after_first(x(dt), x(0.0));
            assert!((b.c0 * x(2.0 * dt) + h2 - 3.0).abs() < 1e-10, "alpha {alpha}");
        }
    }

    #[test]
    fn a_start_with_a_rate_errs_by_dt_at_rest_and_not_with_euler() {
        // x_t = 1 from t = 0 on (a velocity that starts at once, as a load let go gives
        // the acceleration): x(n) solved from c0 x(n) + x_h(n) = 1, ten steps
        let end_error = |dt: f64, alpha: f64, euler: bool| {
            let b = BdfAlpha::new(dt, alpha);
            let x0 = 0.0;
            let x1 = if euler { (1.0 - b.first_history(x0)) / b.first_c0() } else { (1.0 - b.at_rest(x0)) / b.c0 };
            let mut h = if euler { b.after_first(x1, x0) } else { b.advance(x1, x0, b.at_rest(x0)) };
            let mut x = x1;
            for _ in 2..=10 {
                let next = (1.0 - h) / b.c0;
                h = b.advance(next, x, h);
                x = next;
            }
            (x - 10.0 * dt).abs()
        };
        for alpha in [-0.5, -0.2, 0.0] {
            assert!(end_error(0.01, alpha, true) < 1e-12, "alpha {alpha}");
            // at rest, BDF2 takes 2/3 of the first step's rise and keeps the lag
            let lag = end_error(0.01, alpha, false);
            assert!(lag > 1e-4 && (end_error(0.005, alpha, false) / lag - 0.5).abs() < 0.1, "alpha {alpha}: {lag}");
        }
    }

    #[test]
    fn rest_gives_no_rate() {
        let b = BdfAlpha::new(0.01, -0.2);
        let x0 = 3.5;
        assert!((b.c0 * x0 + b.at_rest(x0)).abs() < 1e-12);
    }
}
