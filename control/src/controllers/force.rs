//! Force control with an inner position loop (report section 13; Siciliano
//! et al. sec. 9.4.1):
//!
//! x_F = x_o + C_F(f_d − f_e),  C_F = K_F or K_F + K_I/s,
//! y = J_P⁺ M_d⁻¹ (−K_D ẋ_e + K_P (x_F − x_e) − M_d J̇_P q̇),
//! τ = B(q) y + n(q, q̇) + J_Pᵀ f_e.
//!
//! With the exact model the end effector obeys M_d ẍ_e + K_D ẋ_e + K_P x_e =
//! K_P x_F. Against f_e = K (x_e − x_r): with PI action the steady state has
//! f_e = f_d (K x_e = K x_r + f_d); with P only, measuring x_F from the
//! surface (x_o = x_r), x_e − x_r = K_F (f_d − f_e) and so
//! f_e = K K_F f_d / (1 + K K_F) ≠ f_d.
//!
//! x_o is the origin the force loop's position command is measured from.
//! Siciliano's 1-D analysis takes x_o = 0; on a 3-D arm that would send the
//! unconstrained directions to the base origin, so it is a parameter here.

use nalgebra::{Matrix3, SVector, Vector3};
use symdyn_model::RobotModel;

use super::{ControlError, Controller, Desired, Measurement, check_finite};
use crate::operational::{PositionState, solve_jacobian};

/// The force regulator C_F(s) = K_F + K_I/s (K_I = 0: proportional only),
/// with its integral state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceLaw {
    /// K_F [m/N].
    pub kf: f64,
    /// K_I [m/(N s)], zero for a P regulator.
    pub ki: f64,
    /// ∫ (f_d − f_e) dt.
    pub integral: Vector3<f64>,
}

impl ForceLaw {
    /// C_F = K_F.
    pub fn proportional(kf: f64) -> Self {
        ForceLaw {
            kf,
            ki: 0.0,
            integral: Vector3::zeros(),
        }
    }

    /// C_F = K_F + K_I/s.
    pub fn proportional_integral(kf: f64, ki: f64) -> Self {
        ForceLaw {
            kf,
            ki,
            integral: Vector3::zeros(),
        }
    }

    /// The output x_F for force error `error`, then the integral advanced by
    /// one period `dt` (explicit Euler, as a digital controller does).
    pub fn update(&mut self, error: &Vector3<f64>, dt: f64) -> Vector3<f64> {
        let out = error * self.kf + self.integral * self.ki;
        self.integral += error * dt;
        out
    }
}

/// The inner position loop shared by force and parallel control:
/// τ = B y + n + J_Pᵀ f_e with y = J_P⁺ M_d⁻¹ (a − M_d J̇_P q̇).
pub(crate) fn inner_loop<M: RobotModel<N>, const N: usize>(
    model: &M,
    m: &Measurement<N>,
    s: &PositionState<N>,
    m_d: &Matrix3<f64>,
    a: &Vector3<f64>,
) -> Result<SVector<f64, N>, ControlError> {
    let m_d_inv = m_d.try_inverse().ok_or_else(|| {
        ControlError::InvalidParameter(format!("the desired mass M_d is singular: {m_d}"))
    })?;
    let f_e = m.h_e.fixed_rows::<3>(0).into_owned();
    let y = solve_jacobian(
        &s.jacobian,
        &(m_d_inv * a - s.bias),
        "positional Jacobian J_P",
    )?;
    Ok(model.inverse_dynamics(&m.q, &m.qd, &y) + s.jacobian.tr_mul(&f_e))
}

/// Force control with inner position loop.
#[derive(Clone, Debug)]
pub struct ForceControl<'m, M> {
    /// The controller's model.
    pub model: &'m M,
    /// Force reference f_d (force on the environment, base axes).
    pub f_d: Vector3<f64>,
    /// Origin x_o of the force loop's position command.
    pub x_o: Vector3<f64>,
    /// The force regulator C_F.
    pub law: ForceLaw,
    /// Desired mass M_d.
    pub m_d: Matrix3<f64>,
    /// K_P of the inner position loop.
    pub kp: Matrix3<f64>,
    /// K_D of the inner position loop.
    pub kd: Matrix3<f64>,
    x_f: Vector3<f64>,
}

impl<'m, M> ForceControl<'m, M> {
    /// A force controller with isotropic inner-loop gains.
    pub fn new(
        model: &'m M,
        f_d: Vector3<f64>,
        x_o: Vector3<f64>,
        law: ForceLaw,
        m_d: f64,
        kp: f64,
        kd: f64,
    ) -> Self {
        ForceControl {
            model,
            f_d,
            x_o,
            law,
            m_d: Matrix3::from_diagonal_element(m_d),
            kp: Matrix3::from_diagonal_element(kp),
            kd: Matrix3::from_diagonal_element(kd),
            x_f: x_o,
        }
    }
}

impl<M: RobotModel<N>, const N: usize> Controller<N> for ForceControl<'_, M> {
    fn step(&mut self, m: &Measurement<N>) -> Result<SVector<f64, N>, ControlError> {
        m.check_finite()?;
        check_finite("the force reference f_d", self.f_d.as_slice())?;
        check_finite("the position reference x_o", self.x_o.as_slice())?;
        let s = PositionState::new(self.model, &m.q, &m.qd);
        let f_e = m.h_e.fixed_rows::<3>(0).into_owned();
        self.x_f = self.x_o + self.law.update(&(self.f_d - f_e), m.dt);
        let a = self.kp * (self.x_f - s.p) - self.kd * s.pd;
        inner_loop(self.model, m, &s, &self.m_d, &a)
    }

    fn desired(&self) -> Desired<N> {
        Desired {
            position: Some(self.x_f),
            force: Some(self.f_d),
            ..Default::default()
        }
    }
}
