//! Reference trajectories: set points, polynomials, sinusoids and a periodic
//! square-wave acceleration, each giving position, velocity and acceleration
//! in closed form.
//!
//! They are generic over the dimension `D`, so the same types serve joint
//! space (`D = N`) and operational space (`D = 3` for a position, `D = 6` for
//! position and Euler angles). [`OperationalFromJoint`] maps a joint
//! reference to the operational space through the forward kinematics.

use nalgebra::{SVector, Vector6};
use symdyn_model::RobotModel;

use crate::controllers::ControlError;
use crate::operational::{OperationalState, zyz_angles};

/// Position, velocity and acceleration of a reference at one instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reference<const D: usize> {
    /// Position.
    pub position: SVector<f64, D>,
    /// Velocity.
    pub velocity: SVector<f64, D>,
    /// Acceleration.
    pub acceleration: SVector<f64, D>,
}

impl<const D: usize> Reference<D> {
    /// A reference at rest at `position`.
    pub fn at_rest(position: SVector<f64, D>) -> Self {
        Reference {
            position,
            velocity: SVector::zeros(),
            acceleration: SVector::zeros(),
        }
    }
}

/// A reference defined for every `t` (before its start it holds its initial
/// value, after its end its final one).
pub trait Trajectory<const D: usize> {
    /// The reference at time `t`.
    fn sample(&self, t: f64) -> Reference<D>;
}

impl<const D: usize, T: Trajectory<D> + ?Sized> Trajectory<D> for &T {
    fn sample(&self, t: f64) -> Reference<D> {
        (**self).sample(t)
    }
}

/// A constant set point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Constant<const D: usize> {
    /// The set point.
    pub position: SVector<f64, D>,
}

impl<const D: usize> Trajectory<D> for Constant<D> {
    fn sample(&self, _t: f64) -> Reference<D> {
        Reference::at_rest(self.position)
    }
}

/// A step from `before` to `after` at `t_step`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step<const D: usize> {
    /// Set point for `t < t_step`.
    pub before: SVector<f64, D>,
    /// Set point for `t >= t_step`.
    pub after: SVector<f64, D>,
    /// Switching time.
    pub t_step: f64,
}

impl<const D: usize> Trajectory<D> for Step<D> {
    fn sample(&self, t: f64) -> Reference<D> {
        Reference::at_rest(if t < self.t_step {
            self.before
        } else {
            self.after
        })
    }
}

/// Which boundary conditions a point-to-point polynomial meets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Polynomial {
    /// Cubic: position and zero velocity at both ends (Siciliano eq. (4.1)).
    Cubic,
    /// Quintic: position and zero velocity and acceleration at both ends.
    Quintic,
}

/// A rest-to-rest polynomial from `start` at `t0` to `end` at `t0 + duration`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointToPoint<const D: usize> {
    /// Initial position.
    pub start: SVector<f64, D>,
    /// Final position.
    pub end: SVector<f64, D>,
    /// Start time.
    pub t0: f64,
    /// Duration (> 0).
    pub duration: f64,
    /// Cubic or quintic.
    pub polynomial: Polynomial,
}

impl<const D: usize> PointToPoint<D> {
    /// A cubic from `start` to `end` over `[t0, t0 + duration]`.
    pub fn cubic(start: SVector<f64, D>, end: SVector<f64, D>, t0: f64, duration: f64) -> Self {
        PointToPoint {
            start,
            end,
            t0,
            duration,
            polynomial: Polynomial::Cubic,
        }
    }

    /// A quintic from `start` to `end` over `[t0, t0 + duration]`.
    pub fn quintic(start: SVector<f64, D>, end: SVector<f64, D>, t0: f64, duration: f64) -> Self {
        PointToPoint {
            start,
            end,
            t0,
            duration,
            polynomial: Polynomial::Quintic,
        }
    }

    /// The normalised profile s(τ), s'(τ), s''(τ) for τ in [0, 1].
    fn profile(&self, tau: f64) -> (f64, f64, f64) {
        match self.polynomial {
            // s = 3τ² − 2τ³
            Polynomial::Cubic => (
                tau * tau * (3.0 - 2.0 * tau),
                6.0 * tau * (1.0 - tau),
                6.0 - 12.0 * tau,
            ),
            // s = 10τ³ − 15τ⁴ + 6τ⁵
            Polynomial::Quintic => (
                tau.powi(3) * (10.0 + tau * (-15.0 + 6.0 * tau)),
                30.0 * tau * tau * (1.0 - tau).powi(2),
                60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau),
            ),
        }
    }
}

impl<const D: usize> Trajectory<D> for PointToPoint<D> {
    fn sample(&self, t: f64) -> Reference<D> {
        if t <= self.t0 {
            return Reference::at_rest(self.start);
        }
        if t >= self.t0 + self.duration {
            return Reference::at_rest(self.end);
        }
        let tau = (t - self.t0) / self.duration;
        let (s, ds, dds) = self.profile(tau);
        let delta = self.end - self.start;
        Reference {
            position: self.start + delta * s,
            velocity: delta * (ds / self.duration),
            acceleration: delta * (dds / (self.duration * self.duration)),
        }
    }
}

/// `mean + amplitude ∘ sin(omega t)`, componentwise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sinusoid<const D: usize> {
    /// Centre q̄.
    pub mean: SVector<f64, D>,
    /// Amplitude Δ per component.
    pub amplitude: SVector<f64, D>,
    /// Angular frequency ω [rad/s].
    pub omega: f64,
}

impl<const D: usize> Trajectory<D> for Sinusoid<D> {
    fn sample(&self, t: f64) -> Reference<D> {
        let (s, c) = (self.omega * t).sin_cos();
        let w = self.omega;
        Reference {
            position: self.mean + self.amplitude * s,
            velocity: self.amplitude * (w * c),
            acceleration: self.amplitude * (-w * w * s),
        }
    }
}

/// `mean + Σ_k amplitude_k ∘ sin(omega_k t)`: several frequencies at once,
/// a persistently exciting reference for parameter identification.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SumOfSinusoids<const D: usize, const K: usize> {
    /// Centre q̄.
    pub mean: SVector<f64, D>,
    /// `(amplitude, ω [rad/s])` of each term.
    pub terms: [(SVector<f64, D>, f64); K],
}

impl<const D: usize, const K: usize> Trajectory<D> for SumOfSinusoids<D, K> {
    fn sample(&self, t: f64) -> Reference<D> {
        let mut r = Reference::at_rest(self.mean);
        for (amplitude, w) in &self.terms {
            let (s, c) = (w * t).sin_cos();
            r.position += amplitude * s;
            r.velocity += amplitude * (w * c);
            r.acceleration += amplitude * (-w * w * s);
        }
        r
    }
}

/// A periodic square-wave acceleration, `+amplitude` for the first half of
/// each period and `-amplitude` for the second, integrated in closed form to
/// q̇_d and q_d from `q0`, `qd0` at `t = 0`.
///
/// With `qd0 = -amplitude · period / 4` (what [`SquareWave::periodic`] sets)
/// the velocity is a zero-mean triangle wave and the position is periodic;
/// any other `qd0` makes the position drift by `qd0·P + A·P²/4` per period.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SquareWave<const D: usize> {
    /// Position at t = 0.
    pub q0: SVector<f64, D>,
    /// Velocity at t = 0.
    pub qd0: SVector<f64, D>,
    /// Acceleration amplitude A per component.
    pub amplitude: SVector<f64, D>,
    /// Period P (> 0).
    pub period: f64,
}

impl<const D: usize> SquareWave<D> {
    /// The square wave whose integrated position is periodic.
    pub fn periodic(q0: SVector<f64, D>, amplitude: SVector<f64, D>, period: f64) -> Self {
        SquareWave {
            q0,
            qd0: amplitude * (-period / 4.0),
            amplitude,
            period,
        }
    }
}

impl<const D: usize> Trajectory<D> for SquareWave<D> {
    fn sample(&self, t: f64) -> Reference<D> {
        let t = t.max(0.0);
        let p = self.period;
        let h = p / 2.0;
        let a = self.amplitude;
        let periods = (t / p).floor();
        let tau = t - periods * p;
        // Over a whole period the velocity returns to qd0 and the position
        // advances by qd0·P + A·P²/4.
        let q_start = self.q0 + (self.qd0 * p + a * (p * p / 4.0)) * periods;
        if tau < h {
            Reference {
                position: q_start + self.qd0 * tau + a * (tau * tau / 2.0),
                velocity: self.qd0 + a * tau,
                acceleration: a,
            }
        } else {
            let s = tau - h;
            let q_half = q_start + self.qd0 * h + a * (h * h / 2.0);
            let qd_half = self.qd0 + a * h;
            Reference {
                position: q_half + qd_half * s - a * (s * s / 2.0),
                velocity: qd_half - a * s,
                acceleration: -a,
            }
        }
    }
}

/// A joint reference mapped to the operational space through the forward
/// kinematics: x_d = (p, φ_ZYZ)(q_d), ẋ_d = J_A q̇_d, ẍ_d = J_A q̈_d + J̇_A q̇_d.
///
/// [`OperationalFromJoint::new`] checks the whole time span on a 1 ms grid
/// for Euler-angle singularities and refuses a trajectory that meets one,
/// so sampling it cannot produce NaN. The Euler angles are unwrapped
/// against the first sample, so a reference whose ψ crosses ±π stays
/// continuous.
#[derive(Debug)]
pub struct OperationalFromJoint<'m, M, T, const N: usize> {
    model: &'m M,
    joint: T,
    start: Vector6<f64>,
}

// By hand: the model is only borrowed, so it need not be `Clone`.
impl<M, T: Clone, const N: usize> Clone for OperationalFromJoint<'_, M, T, N> {
    fn clone(&self) -> Self {
        OperationalFromJoint {
            model: self.model,
            joint: self.joint.clone(),
            start: self.start,
        }
    }
}

impl<'m, M: RobotModel<N>, T: Trajectory<N>, const N: usize> OperationalFromJoint<'m, M, T, N> {
    /// Maps `joint` over `[t0, t1]`; `Err` if any grid point is at a ZYZ
    /// representation singularity.
    pub fn new(model: &'m M, joint: T, t0: f64, t1: f64) -> Result<Self, ControlError> {
        let r0 = joint.sample(t0);
        let start = OperationalState::new(model, &r0.position, &r0.velocity)?.x;
        let steps = ((t1 - t0) / 1e-3).ceil().max(1.0) as usize;
        for k in 0..=steps {
            let t = t0 + (t1 - t0) * k as f64 / steps as f64;
            let r = joint.sample(t);
            OperationalState::new(model, &r.position, &r.velocity).map_err(|e| match e {
                ControlError::RepresentationSingularity(w) => {
                    ControlError::RepresentationSingularity(format!(
                        "reference at t = {t:.3} s: {w}"
                    ))
                }
                other => other,
            })?;
        }
        Ok(OperationalFromJoint {
            model,
            joint,
            start,
        })
    }
}

impl<M: RobotModel<N>, T: Trajectory<N>, const N: usize> Trajectory<6>
    for OperationalFromJoint<'_, M, T, N>
{
    fn sample(&self, t: f64) -> Reference<6> {
        let r = self.joint.sample(t);
        let unwrap = |x: &mut Vector6<f64>| {
            for i in 3..6 {
                x[i] = self.start[i] + crate::operational::wrap_angle(x[i] - self.start[i]);
            }
        };
        match OperationalState::new(self.model, &r.position, &r.velocity) {
            Ok(s) => {
                let mut x = s.x;
                unwrap(&mut x);
                Reference {
                    position: x,
                    velocity: s.xd,
                    acceleration: s.analytic_jacobian * r.acceleration + s.bias,
                }
            }
            // Only between grid points checked by `new`: hold the pose, zero rates.
            Err(_) => {
                let pose = self.model.fkine(&r.position);
                let phi = zyz_angles(&pose.fixed_view::<3, 3>(0, 0).into_owned());
                let mut x = Vector6::new(
                    pose[(0, 3)],
                    pose[(1, 3)],
                    pose[(2, 3)],
                    phi[0],
                    phi[1],
                    phi[2],
                );
                unwrap(&mut x);
                Reference::at_rest(x)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::rk4;
    use nalgebra::{Vector1, Vector2, Vector3};
    use std::convert::Infallible;
    use symdyn_model::{NumericModel, Spec};

    #[test]
    fn operational_reference_is_consistent_with_its_joint_reference() {
        let m = NumericModel::<3>::new(&Spec::study_rpr()).unwrap();
        let joint = PointToPoint::cubic(Vector3::zeros(), Vector3::new(-1.0, 0.3, 1.5), 0.0, 2.0);
        let op = OperationalFromJoint::new(&m, joint, 0.0, 2.0).unwrap();
        check_derivatives(&op, &[0.3, 1.0, 1.7], 1e-5);
        // The position is the forward kinematics of the joint reference.
        let t = 0.8;
        let pose = m.fkine(&joint.sample(t).position);
        let x = op.sample(t).position;
        assert!(
            (x[0] - pose[(0, 3)]).abs() + (x[1] - pose[(1, 3)]).abs() + (x[2] - pose[(2, 3)]).abs()
                < 1e-14
        );
        // ψ starts at the ±π cut (q3 = 0) and stays continuous.
        let psi: Vec<f64> = (0..=200)
            .map(|k| op.sample(k as f64 * 0.01).position[5])
            .collect();
        assert!(psi.windows(2).all(|w| (w[1] - w[0]).abs() < 0.1));
    }

    /// Central differences of position and velocity must give velocity and
    /// acceleration.
    fn check_derivatives<const D: usize>(traj: &impl Trajectory<D>, times: &[f64], tol: f64) {
        let h = 1e-6;
        for &t in times {
            let (m, r, p) = (traj.sample(t - h), traj.sample(t), traj.sample(t + h));
            let v = (p.position - m.position) / (2.0 * h);
            let a = (p.velocity - m.velocity) / (2.0 * h);
            assert!(
                (v - r.velocity).norm() < tol,
                "velocity at {t}: {v:?} vs {:?}",
                r.velocity
            );
            assert!((a - r.acceleration).norm() < tol, "acceleration at {t}");
        }
    }

    #[test]
    fn a_sum_of_sinusoids_has_consistent_derivatives() {
        let traj = SumOfSinusoids {
            mean: Vector3::new(0.1, 0.0, -0.2),
            terms: [
                (Vector3::new(0.5, 0.2, 0.0), 1.3),
                (Vector3::new(0.1, 0.0, 0.3), 4.0),
            ],
        };
        check_derivatives(&traj, &[0.0, 0.4, 2.7], 1e-6);
        assert_eq!(traj.sample(0.0).position, traj.mean);
    }

    #[test]
    fn polynomials_meet_their_boundary_conditions() {
        let (a, b) = (Vector3::new(0.0, 0.0, 0.0), Vector3::new(1.0, -0.5, 2.0));
        for traj in [
            PointToPoint::cubic(a, b, 1.0, 2.0),
            PointToPoint::quintic(a, b, 1.0, 2.0),
        ] {
            let start = traj.sample(1.0);
            let end = traj.sample(3.0);
            assert_eq!(start.position, a);
            assert!((end.position - b).norm() < 1e-15);
            assert!(start.velocity.norm() < 1e-15 && end.velocity.norm() < 1e-15);
            // Midpoint by symmetry.
            assert!((traj.sample(2.0).position - (a + b) / 2.0).norm() < 1e-15);
            check_derivatives(&traj, &[1.3, 2.0, 2.7], 1e-5);
        }
        let q = PointToPoint::quintic(a, b, 0.0, 1.0);
        assert!(
            q.sample(0.0).acceleration.norm() < 1e-15 && q.sample(1.0).acceleration.norm() < 1e-12
        );
        // The cubic's peak velocity is 1.5 Δ / T (at the midpoint).
        let c = PointToPoint::cubic(a, b, 0.0, 2.0);
        assert!((c.sample(1.0).velocity - (b - a) * 0.75).norm() < 1e-14);
        // Before and after: at rest.
        assert_eq!(c.sample(-1.0), Reference::at_rest(a));
        assert_eq!(c.sample(5.0), Reference::at_rest(b));
    }

    #[test]
    fn sinusoid_derivatives() {
        let s = Sinusoid {
            mean: Vector2::new(0.5, -1.0),
            amplitude: Vector2::new(0.2, 0.1),
            omega: 3.0,
        };
        check_derivatives(&s, &[0.0, 0.4, 1.7], 1e-6);
        assert_eq!(s.sample(0.0).position, s.mean);
    }

    #[test]
    fn set_points() {
        let c = Constant {
            position: Vector1::new(2.0),
        };
        assert_eq!(c.sample(7.0), Reference::at_rest(Vector1::new(2.0)));
        let s = Step {
            before: Vector1::new(0.0),
            after: Vector1::new(1.0),
            t_step: 0.5,
        };
        assert_eq!(s.sample(0.49).position[0], 0.0);
        assert_eq!(s.sample(0.5).position[0], 1.0);
    }

    #[test]
    fn square_wave_equals_the_integral_of_its_acceleration() {
        // Integrate the piecewise-constant acceleration numerically (RK4 with
        // the switching instants on step boundaries, so it is exact up to
        // round-off) and compare with the closed form.
        let w = SquareWave::periodic(Vector1::new(0.3), Vector1::new(2.0), 1.0);
        let mut y = Vector2::new(0.3, w.qd0[0]);
        let h = 1e-3;
        for k in 0..3500 {
            let t = k as f64 * h;
            // The acceleration inside the step picks its half period.
            let acc = w.sample(t + 0.5 * h).acceleration[0];
            let mut g =
                |_: f64, y: &Vector2<f64>| -> Result<_, Infallible> { Ok(Vector2::new(y[1], acc)) };
            y = rk4(&mut g, t, &y, t + h, 1).unwrap();
            let r = w.sample(t + h);
            assert!((y[0] - r.position[0]).abs() < 1e-9, "q at {}", t + h);
            assert!((y[1] - r.velocity[0]).abs() < 1e-9, "qd at {}", t + h);
        }
        // Periodic: same state one period later, zero-mean velocity.
        let (a, b) = (w.sample(0.2), w.sample(1.2));
        assert!(
            (a.position - b.position).norm() < 1e-12 && (a.velocity - b.velocity).norm() < 1e-12
        );
        // A non-periodic start drifts by qd0 P + A P²/4 per period.
        let drift = SquareWave {
            qd0: Vector1::new(0.0),
            ..w
        };
        assert!((drift.sample(2.0).position[0] - 0.3 - 2.0 * (2.0 / 4.0)).abs() < 1e-12);
    }
}
