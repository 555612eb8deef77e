//! Ordinary differential equation integrators: the classical fixed-step
//! Runge–Kutta method of order 4 and the adaptive Dormand–Prince 5(4) pair.
//!
//! Both are generic over the state type through [`OdeState`], so the robot's
//! state (q, q̇) can be integrated without a `2N` const generic (which stable
//! Rust cannot express), and both are allocation-free.
//!
//! The right-hand side is a closure `f(t, &y) -> Result<ẏ, E>`: a plant that
//! meets a singular mass matrix returns its error and the integrator hands it
//! back unchanged inside [`IntegrateError::Rhs`].

use nalgebra::SVector;
use std::fmt;

/// A state that the integrators can combine linearly and measure.
pub trait OdeState: Copy {
    /// Number of scalar components.
    const LEN: usize;
    /// `self + a·x`.
    fn axpy(&self, a: f64, x: &Self) -> Self;
    /// `a·self`.
    fn scale(&self, a: f64) -> Self;
    /// Component `i` (`0 <= i < LEN`).
    fn component(&self, i: usize) -> f64;
    /// Whether every component is finite.
    fn is_finite(&self) -> bool {
        (0..Self::LEN).all(|i| self.component(i).is_finite())
    }
}

impl<const D: usize> OdeState for SVector<f64, D> {
    const LEN: usize = D;
    fn axpy(&self, a: f64, x: &Self) -> Self {
        self + x * a
    }
    fn scale(&self, a: f64) -> Self {
        self * a
    }
    fn component(&self, i: usize) -> f64 {
        self[i]
    }
}

/// Why an integration stopped.
#[derive(Clone, Debug, PartialEq)]
pub enum IntegrateError<E> {
    /// The right-hand side failed at time `t`.
    Rhs {
        /// Time of the failed evaluation.
        t: f64,
        /// The right-hand side's own error.
        error: E,
    },
    /// The state or its derivative became NaN or infinite.
    NonFinite {
        /// Time at which it was detected.
        t: f64,
    },
    /// The adaptive step fell below the minimum: the problem is too stiff or
    /// the solution blows up.
    StepSizeUnderflow {
        /// Time at which it happened.
        t: f64,
        /// The rejected step size.
        h: f64,
    },
    /// More steps than allowed were needed for one call.
    TooManySteps {
        /// Time reached.
        t: f64,
        /// The limit.
        max_steps: usize,
    },
    /// The arguments themselves are unusable (non-finite times, t1 < t0, ...).
    InvalidArgument(&'static str),
}

impl<E: fmt::Display> fmt::Display for IntegrateError<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IntegrateError::Rhs { t, error } => write!(f, "at t = {t:.6} s: {error}"),
            IntegrateError::NonFinite { t } => {
                write!(f, "at t = {t:.6} s: the state became NaN or infinite")
            }
            IntegrateError::StepSizeUnderflow { t, h } => write!(
                f,
                "at t = {t:.6} s: the adaptive step size fell to {h:e} s (stiff or diverging solution)"
            ),
            IntegrateError::TooManySteps { t, max_steps } => {
                write!(
                    f,
                    "at t = {t:.6} s: more than {max_steps} integration steps"
                )
            }
            IntegrateError::InvalidArgument(what) => {
                write!(f, "invalid integration argument: {what}")
            }
        }
    }
}

impl<E: fmt::Debug + fmt::Display> std::error::Error for IntegrateError<E> {}

fn eval<S: OdeState, E>(
    f: &mut impl FnMut(f64, &S) -> Result<S, E>,
    t: f64,
    y: &S,
) -> Result<S, IntegrateError<E>> {
    let k = f(t, y).map_err(|error| IntegrateError::Rhs { t, error })?;
    if k.is_finite() {
        Ok(k)
    } else {
        Err(IntegrateError::NonFinite { t })
    }
}

/// One classical Runge–Kutta step of size `h` from `(t, y)`.
pub fn rk4_step<S: OdeState, E>(
    f: &mut impl FnMut(f64, &S) -> Result<S, E>,
    t: f64,
    y: &S,
    h: f64,
) -> Result<S, IntegrateError<E>> {
    // k1..k4 of the classical tableau (Hairer–Nørsett–Wanner I, II.1).
    let k1 = eval(f, t, y)?;
    let k2 = eval(f, t + 0.5 * h, &y.axpy(0.5 * h, &k1))?;
    let k3 = eval(f, t + 0.5 * h, &y.axpy(0.5 * h, &k2))?;
    let k4 = eval(f, t + h, &y.axpy(h, &k3))?;
    let y1 = y
        .axpy(h / 6.0, &k1)
        .axpy(h / 3.0, &k2)
        .axpy(h / 3.0, &k3)
        .axpy(h / 6.0, &k4);
    if y1.is_finite() {
        Ok(y1)
    } else {
        Err(IntegrateError::NonFinite { t: t + h })
    }
}

/// Integrates from `t0` to `t1` in `steps` equal RK4 steps.
pub fn rk4<S: OdeState, E>(
    f: &mut impl FnMut(f64, &S) -> Result<S, E>,
    t0: f64,
    y0: &S,
    t1: f64,
    steps: usize,
) -> Result<S, IntegrateError<E>> {
    if !(t0.is_finite() && t1.is_finite()) || t1 < t0 {
        return Err(IntegrateError::InvalidArgument("rk4 needs finite t0 <= t1"));
    }
    if steps == 0 {
        return Err(IntegrateError::InvalidArgument(
            "rk4 needs at least one step",
        ));
    }
    let h = (t1 - t0) / steps as f64;
    let mut y = *y0;
    for i in 0..steps {
        y = rk4_step(f, t0 + i as f64 * h, &y, h)?;
    }
    Ok(y)
}

/// Settings of the adaptive Dormand–Prince 5(4) integrator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dopri5Options {
    /// Relative tolerance per component.
    pub rtol: f64,
    /// Absolute tolerance per component.
    pub atol: f64,
    /// Smallest step accepted before giving up.
    pub h_min: f64,
    /// Largest step.
    pub h_max: f64,
    /// Most steps (accepted or rejected) in one call of [`Dopri5::integrate`].
    pub max_steps: usize,
}

impl Default for Dopri5Options {
    fn default() -> Self {
        Dopri5Options {
            rtol: 1e-8,
            atol: 1e-10,
            h_min: 1e-12,
            h_max: f64::INFINITY,
            max_steps: 100_000,
        }
    }
}

/// Adaptive Dormand–Prince 5(4) integrator (Hairer–Nørsett–Wanner I, II.4 and
/// II.5, the DOPRI5 coefficients with the first-same-as-last property and the
/// standard step-size controller).
///
/// It keeps the last step size between calls, so integrating one control
/// period after another does not restart the step-size search every time.
#[derive(Clone, Copy, Debug)]
pub struct Dopri5 {
    options: Dopri5Options,
    h: Option<f64>,
    accepted: usize,
    rejected: usize,
}

// Dormand–Prince 5(4) tableau.
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
// Fifth-order weights (also row 7 of the tableau, hence FSAL).
const B1: f64 = 35.0 / 384.0;
const B3: f64 = 500.0 / 1113.0;
const B4: f64 = 125.0 / 192.0;
const B5: f64 = -2187.0 / 6784.0;
const B6: f64 = 11.0 / 84.0;
// Fifth-order minus fourth-order weights: the embedded error estimate.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;

impl Dopri5 {
    /// A fresh integrator with the given settings.
    pub fn new(options: Dopri5Options) -> Self {
        Dopri5 {
            options,
            h: None,
            accepted: 0,
            rejected: 0,
        }
    }

    /// The settings.
    pub fn options(&self) -> &Dopri5Options {
        &self.options
    }

    /// Accepted steps so far.
    pub fn accepted_steps(&self) -> usize {
        self.accepted
    }

    /// Rejected steps so far.
    pub fn rejected_steps(&self) -> usize {
        self.rejected
    }

    fn error_norm<S: OdeState>(&self, y0: &S, y1: &S, err: &S) -> f64 {
        // RMS of the scaled error estimate (HNW I, eq. (4.11)).
        let mut sum = 0.0;
        for i in 0..S::LEN {
            let scale = self.options.atol
                + self.options.rtol * y0.component(i).abs().max(y1.component(i).abs());
            let e = err.component(i) / scale;
            sum += e * e;
        }
        (sum / S::LEN.max(1) as f64).sqrt()
    }

    /// Integrates from `t0` to `t1` (exactly: the last step is shortened).
    pub fn integrate<S: OdeState, E>(
        &mut self,
        f: &mut impl FnMut(f64, &S) -> Result<S, E>,
        t0: f64,
        y0: &S,
        t1: f64,
    ) -> Result<S, IntegrateError<E>> {
        let o = self.options;
        if !(t0.is_finite() && t1.is_finite()) || t1 < t0 {
            return Err(IntegrateError::InvalidArgument(
                "dopri5 needs finite t0 <= t1",
            ));
        }
        if !(o.rtol > 0.0 && o.atol > 0.0 && o.h_min > 0.0 && o.h_max > o.h_min) {
            return Err(IntegrateError::InvalidArgument(
                "dopri5 needs rtol > 0, atol > 0 and 0 < h_min < h_max",
            ));
        }
        let mut t = t0;
        let mut y = *y0;
        if t1 == t0 {
            return Ok(y);
        }
        let mut k1 = eval(f, t, &y)?;
        let mut h = self
            .h
            .unwrap_or_else(|| initial_step(&y, &k1, &o, t1 - t0))
            .min(o.h_max);
        let mut steps = 0;
        while t < t1 {
            steps += 1;
            if steps > o.max_steps {
                return Err(IntegrateError::TooManySteps {
                    t,
                    max_steps: o.max_steps,
                });
            }
            // Do not leave a sliver shorter than h_min before t1.
            let last = t + h >= t1 - o.h_min;
            let h_step = if last { t1 - t } else { h };
            let k2 = eval(f, t + C2 * h_step, &y.axpy(h_step * A21, &k1))?;
            let k3 = eval(
                f,
                t + C3 * h_step,
                &y.axpy(h_step * A31, &k1).axpy(h_step * A32, &k2),
            )?;
            let k4 = eval(
                f,
                t + C4 * h_step,
                &y.axpy(h_step * A41, &k1)
                    .axpy(h_step * A42, &k2)
                    .axpy(h_step * A43, &k3),
            )?;
            let k5 = eval(
                f,
                t + C5 * h_step,
                &y.axpy(h_step * A51, &k1)
                    .axpy(h_step * A52, &k2)
                    .axpy(h_step * A53, &k3)
                    .axpy(h_step * A54, &k4),
            )?;
            let k6 = eval(
                f,
                t + h_step,
                &y.axpy(h_step * A61, &k1)
                    .axpy(h_step * A62, &k2)
                    .axpy(h_step * A63, &k3)
                    .axpy(h_step * A64, &k4)
                    .axpy(h_step * A65, &k5),
            )?;
            let y_new = y
                .axpy(h_step * B1, &k1)
                .axpy(h_step * B3, &k3)
                .axpy(h_step * B4, &k4)
                .axpy(h_step * B5, &k5)
                .axpy(h_step * B6, &k6);
            if !y_new.is_finite() {
                return Err(IntegrateError::NonFinite { t: t + h_step });
            }
            let k7 = eval(f, t + h_step, &y_new)?;
            let err = k1
                .scale(h_step * E1)
                .axpy(h_step * E3, &k3)
                .axpy(h_step * E4, &k4)
                .axpy(h_step * E5, &k5)
                .axpy(h_step * E6, &k6)
                .axpy(h_step * E7, &k7);
            let norm = self.error_norm(&y, &y_new, &err);
            // Step-size controller: safety 0.9, growth limited to [0.2, 10].
            let factor = if norm == 0.0 {
                10.0
            } else {
                (0.9 * norm.powf(-0.2)).clamp(0.2, 10.0)
            };
            if norm <= 1.0 {
                self.accepted += 1;
                t = if last { t1 } else { t + h_step };
                y = y_new;
                k1 = k7;
                // A shortened last step says nothing about the next one.
                if !last || h_step >= h {
                    h = (h_step * factor).min(o.h_max);
                }
            } else {
                self.rejected += 1;
                h = h_step * factor.min(1.0);
                if h < o.h_min {
                    return Err(IntegrateError::StepSizeUnderflow { t, h });
                }
            }
        }
        self.h = Some(h);
        Ok(y)
    }
}

/// Initial step size (HNW I, II.4, "Starting step size", simplified: the
/// second-derivative probe is replaced by the span limit).
fn initial_step<S: OdeState>(y0: &S, f0: &S, o: &Dopri5Options, span: f64) -> f64 {
    let mut d0 = 0.0;
    let mut d1 = 0.0;
    for i in 0..S::LEN {
        let scale = o.atol + o.rtol * y0.component(i).abs();
        d0 += (y0.component(i) / scale).powi(2);
        d1 += (f0.component(i) / scale).powi(2);
    }
    let n = S::LEN.max(1) as f64;
    let (d0, d1) = ((d0 / n).sqrt(), (d1 / n).sqrt());
    let h = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    h.min(span).min(o.h_max).max(o.h_min * 10.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Vector1, Vector2};
    use std::convert::Infallible;

    fn decay(_: f64, y: &Vector1<f64>) -> Result<Vector1<f64>, Infallible> {
        Ok(-y)
    }

    fn oscillator(_: f64, y: &Vector2<f64>) -> Result<Vector2<f64>, Infallible> {
        Ok(Vector2::new(y[1], -y[0]))
    }

    #[test]
    fn rk4_is_fourth_order_on_exponential_decay() {
        // y' = -y, y(0) = 1: y(1) = e^-1. Halving h divides the error by 2^4.
        let exact = (-1.0f64).exp();
        let e = |n| (rk4(&mut decay, 0.0, &Vector1::new(1.0), 1.0, n).unwrap()[0] - exact).abs();
        let (e10, e20, e40) = (e(10), e(20), e(40));
        for ratio in [e10 / e20, e20 / e40] {
            assert!((ratio - 16.0).abs() < 1.0, "ratio {ratio}");
        }
        assert!(e10 < 1e-6);
    }

    #[test]
    fn rk4_matches_harmonic_oscillator() {
        // y = (cos t, -sin t) solves x'' = -x with x(0) = 1, x'(0) = 0.
        let t1 = 2.0 * std::f64::consts::PI;
        let y = rk4(&mut oscillator, 0.0, &Vector2::new(1.0, 0.0), t1, 1000).unwrap();
        // Global error of RK4 with h = 2pi/1000: about t1 * h^4 / 120.
        let h: f64 = t1 / 1000.0;
        let bound = t1 * h.powi(4);
        assert!((y[0] - 1.0).abs() < bound && y[1].abs() < bound, "{y:?}");
    }

    #[test]
    fn dopri5_meets_its_tolerance_on_known_solutions() {
        // y' = -2 t y, y(0) = 1: y = exp(-t^2).
        let mut gauss = |t: f64, y: &Vector1<f64>| -> Result<_, Infallible> { Ok(y * (-2.0 * t)) };
        for rtol in [1e-4, 1e-7, 1e-10] {
            let mut dp = Dopri5::new(Dopri5Options {
                rtol,
                atol: rtol * 1e-2,
                ..Default::default()
            });
            let y = dp
                .integrate(&mut gauss, 0.0, &Vector1::new(1.0), 2.0)
                .unwrap();
            let exact = (-4.0f64).exp();
            // Local tolerances accumulate over the steps: allow 100 x rtol.
            assert!((y[0] - exact).abs() < 100.0 * rtol, "rtol {rtol}: {}", y[0]);
        }
        // Oscillator over ten periods.
        let mut dp = Dopri5::new(Dopri5Options::default());
        let t1 = 20.0 * std::f64::consts::PI;
        let y = dp
            .integrate(&mut oscillator, 0.0, &Vector2::new(1.0, 0.0), t1)
            .unwrap();
        assert!((y[0] - 1.0).abs() < 1e-6 && y[1].abs() < 1e-6, "{y:?}");
        assert!(dp.accepted_steps() > 0);
    }

    #[test]
    fn dopri5_is_resumable_across_intervals() {
        // Integrating [0, 1] in 1000 pieces gives the same result as one call.
        let opts = Dopri5Options::default();
        let mut whole = Dopri5::new(opts);
        let y_whole = whole
            .integrate(&mut oscillator, 0.0, &Vector2::new(1.0, 0.0), 1.0)
            .unwrap();
        let mut pieces = Dopri5::new(opts);
        let mut y = Vector2::new(1.0, 0.0);
        for k in 0..1000 {
            y = pieces
                .integrate(&mut oscillator, k as f64 * 1e-3, &y, (k + 1) as f64 * 1e-3)
                .unwrap();
        }
        let exact = Vector2::new(1.0f64.cos(), -1.0f64.sin());
        assert!((y - exact).norm() < 1e-8 && (y_whole - exact).norm() < 1e-8);
    }

    #[test]
    fn dopri5_rejects_steps_and_reports_blow_up() {
        // y' = y^2, y(0) = 1 blows up at t = 1.
        let mut blow =
            |_: f64, y: &Vector1<f64>| -> Result<_, Infallible> { Ok(y.component_mul(y)) };
        let mut dp = Dopri5::new(Dopri5Options::default());
        let r = dp.integrate(&mut blow, 0.0, &Vector1::new(1.0), 2.0);
        match r {
            Err(IntegrateError::StepSizeUnderflow { t, .. })
            | Err(IntegrateError::NonFinite { t })
            | Err(IntegrateError::TooManySteps { t, .. }) => {
                assert!((t - 1.0).abs() < 1e-2, "stopped at {t}")
            }
            other => panic!("expected a blow-up error, got {other:?}"),
        }
        // Before the blow-up, the solution 1/(1 - t) is met.
        let mut dp = Dopri5::new(Dopri5Options::default());
        let y = dp
            .integrate(&mut blow, 0.0, &Vector1::new(1.0), 0.5)
            .unwrap();
        assert!((y[0] - 2.0).abs() < 1e-6);
    }

    #[test]
    fn right_hand_side_errors_and_bad_arguments_come_back() {
        let mut failing = |t: f64, _: &Vector1<f64>| -> Result<Vector1<f64>, &'static str> {
            if t > 0.5 {
                Err("singular")
            } else {
                Ok(Vector1::new(1.0))
            }
        };
        let r = rk4(&mut failing, 0.0, &Vector1::new(0.0), 1.0, 10);
        assert!(matches!(r, Err(IntegrateError::Rhs { error: "singular", t }) if t > 0.5));
        let r = rk4(&mut decay, 1.0, &Vector1::new(0.0), 0.0, 10);
        assert!(matches!(r, Err(IntegrateError::InvalidArgument(_))));
        let mut nan =
            |_: f64, _: &Vector1<f64>| -> Result<_, Infallible> { Ok(Vector1::new(f64::NAN)) };
        let r =
            Dopri5::new(Dopri5Options::default()).integrate(&mut nan, 0.0, &Vector1::new(0.0), 1.0);
        assert!(matches!(r, Err(IntegrateError::NonFinite { t }) if t == 0.0));
    }

    #[test]
    fn rk4_and_dopri5_agree_on_a_nonlinear_pendulum() {
        // No closed form: a large-amplitude pendulum. RK4 with h = 2.5e-4 is
        // converged to ~1e-12 (halving h changes it by less); Dormand–Prince
        // must approach it as its tolerance shrinks, within the accumulated
        // local tolerance (100 rtol |y|, a bound on 5 s of error growth).
        let mut pendulum = |_: f64, y: &Vector2<f64>| -> Result<_, Infallible> {
            Ok(Vector2::new(y[1], -9.81 * y[0].sin()))
        };
        let y0 = Vector2::new(2.5, 0.0);
        let a = rk4(&mut pendulum, 0.0, &y0, 5.0, 20_000).unwrap();
        let a2 = rk4(&mut pendulum, 0.0, &y0, 5.0, 40_000).unwrap();
        assert!((a - a2).norm() < 1e-11);
        let mut previous = f64::INFINITY;
        for rtol in [1e-6, 1e-8, 1e-10] {
            let mut dp = Dopri5::new(Dopri5Options {
                rtol,
                atol: rtol * 1e-2,
                ..Default::default()
            });
            let b = dp.integrate(&mut pendulum, 0.0, &y0, 5.0).unwrap();
            let gap = (a - b).norm();
            assert!(gap < 100.0 * rtol * a.norm(), "rtol {rtol}: gap {gap}");
            assert!(gap < previous);
            previous = gap;
        }
    }
}
