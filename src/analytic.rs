//! The analytical Jacobian `J_A = diag(I, T(φ)⁻¹) J` and its time derivative,
//! from the geometric Jacobian and the end-effector rotation (Siciliano et
//! al., *Robotics*, eqs. 2.19–2.22 and 3.64–3.66).
//!
//! Generated robots compute `R`, `J` and `J̇` in closed form and call these
//! helpers: the map `ω = T(φ) φ̇` is the same for every robot, and at a
//! representation singularity the answer is an `Err`, never a NaN.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

use crate::math::{atan2, sqrt};

/// Which Euler angles `φ` parametrise the orientation in `J_A`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Euler {
    /// `R = Rz(φ) Ry(ϑ) Rz(ψ)`, `φ = (φ, ϑ, ψ)` with `ϑ ∈ (0, π)`; singular
    /// at `sin ϑ = 0`.
    Zyz,
    /// Roll–pitch–yaw `R = Rz(φ) Ry(ϑ) Rx(ψ)`, `φ = (φ, ϑ, ψ)` = (yaw, pitch,
    /// roll) with `ϑ ∈ (−π/2, π/2)`; singular at `cos ϑ = 0`.
    Rpy,
}

/// The orientation is at a representation singularity of the chosen Euler
/// angles, where `T(φ)` is not invertible and `J_A` does not exist.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Singularity {
    /// The representation.
    pub euler: Euler,
    /// The middle angle `ϑ` at which it happened.
    pub theta: f64,
}

impl core::fmt::Display for Singularity {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let (name, at) = match self.euler {
            Euler::Zyz => ("ZYZ", "sin ϑ = 0"),
            Euler::Rpy => ("RPY", "cos ϑ = 0"),
        };
        write!(
            f,
            "{name} Euler angles are singular at ϑ = {:.6} rad ({at}): the analytical Jacobian does not exist there; use the geometric Jacobian or the other representation",
            self.theta
        )
    }
}

#[cfg(feature = "std")]
impl std::error::Error for Singularity {}

/// Below this `|sin ϑ|` (ZYZ) or `|cos ϑ|` (RPY), `T(φ)⁻¹` is reported singular.
pub const SINGULARITY_TOLERANCE: f64 = 1e-9;

/// The Euler angles `φ = (φ, ϑ, ψ)` of a rotation matrix.
pub fn euler_angles(r: &Matrix3<f64>, euler: Euler) -> Vector3<f64> {
    match euler {
        // Siciliano (2.19), the solution with ϑ ∈ (0, π).
        Euler::Zyz => Vector3::new(
            atan2(r[(1, 2)], r[(0, 2)]),
            atan2(
                sqrt(r[(0, 2)] * r[(0, 2)] + r[(1, 2)] * r[(1, 2)]),
                r[(2, 2)],
            ),
            atan2(r[(2, 1)], -r[(2, 0)]),
        ),
        // Siciliano (2.22), the solution with ϑ ∈ (−π/2, π/2).
        Euler::Rpy => Vector3::new(
            atan2(r[(1, 0)], r[(0, 0)]),
            atan2(
                -r[(2, 0)],
                sqrt(r[(2, 1)] * r[(2, 1)] + r[(2, 2)] * r[(2, 2)]),
            ),
            atan2(r[(2, 1)], r[(2, 2)]),
        ),
    }
}

/// The column of `R` the representation's singular factor comes from:
/// `R e_z = (cφ sϑ, sφ sϑ, cϑ)` (ZYZ) or `R e_x = (cφ cϑ, sφ cϑ, −sϑ)` (RPY).
fn axis_column(euler: Euler) -> usize {
    match euler {
        Euler::Zyz => 2,
        Euler::Rpy => 0,
    }
}

/// `T(φ)⁻¹` written with the entries `(a, b, c)` of that column, trig-free:
/// with `s = a² + b²` (`sin² ϑ` resp. `cos² ϑ`) and `r = √s`,
///
/// ```text
/// φ̇ = ω_z − c ψ̇,   ϑ̇ = (a ω_y − b ω_x)/r,   ψ̇ = (a ω_x + b ω_y)/s.
/// ```
fn t_inverse_of_column(a: f64, b: f64, c: f64) -> Matrix3<f64> {
    let s = a * a + b * b;
    let r = sqrt(s);
    Matrix3::new(
        -c * a / s,
        -c * b / s,
        1.0,
        -b / r,
        a / r,
        0.0,
        a / s,
        b / s,
        0.0,
    )
}

/// `d/dt T(φ)⁻¹` from the column and its rate `(ȧ, ḃ, ċ)`.
fn t_inverse_rate(abc: Vector3<f64>, rate: Vector3<f64>) -> Matrix3<f64> {
    let (a, b, c) = (abc[0], abc[1], abc[2]);
    let (ad, bd, cd) = (rate[0], rate[1], rate[2]);
    let s = a * a + b * b;
    let r = sqrt(s);
    let sd = 2.0 * (a * ad + b * bd);
    let rd = sd / (2.0 * r);
    let over_s = |x: f64, xd: f64| (xd * s - x * sd) / (s * s);
    let over_r = |x: f64, xd: f64| (xd * r - x * rd) / (r * r);
    let (a_s, b_s) = (a / s, b / s);
    let (a_s_d, b_s_d) = (over_s(a, ad), over_s(b, bd));
    Matrix3::new(
        -(cd * a_s + c * a_s_d),
        -(cd * b_s + c * b_s_d),
        0.0,
        -over_r(b, bd),
        over_r(a, ad),
        0.0,
        a_s_d,
        b_s_d,
        0.0,
    )
}

fn column(r: &Matrix3<f64>, euler: Euler) -> Result<Vector3<f64>, Singularity> {
    let k = axis_column(euler);
    let abc = Vector3::new(r[(0, k)], r[(1, k)], r[(2, k)]);
    if sqrt(abc[0] * abc[0] + abc[1] * abc[1]) < SINGULARITY_TOLERANCE {
        return Err(Singularity {
            euler,
            theta: euler_angles(r, euler)[1],
        });
    }
    Ok(abc)
}

/// `T(φ)⁻¹` of the rotation's Euler angles, or the singularity.
pub fn t_inverse(r: &Matrix3<f64>, euler: Euler) -> Result<Matrix3<f64>, Singularity> {
    let abc = column(r, euler)?;
    Ok(t_inverse_of_column(abc[0], abc[1], abc[2]))
}

/// `J_A = diag(I, T(φ)⁻¹) J` for the end-effector rotation `r` and the
/// geometric Jacobian `j` (rows `[v; ω]`).
pub fn analytic_jacobian<const N: usize>(
    r: &Matrix3<f64>,
    j: &SMatrix<f64, 6, N>,
    euler: Euler,
) -> Result<SMatrix<f64, 6, N>, Singularity> {
    let t_inv = t_inverse(r, euler)?;
    let mut ja = *j;
    let bottom = t_inv * j.fixed_rows::<3>(3);
    ja.fixed_rows_mut::<3>(3).copy_from(&bottom);
    Ok(ja)
}

/// `J̇_A`: the top rows are `J̇`'s, the bottom ones
/// `d/dt (T⁻¹ J_ω) = (d/dt T⁻¹) J_ω + T⁻¹ J̇_ω`, where the column of `R`
/// that `T⁻¹` is written with moves as `ω × (R e_k)`, `ω = J_ω q̇`.
pub fn analytic_jacobian_dot<const N: usize>(
    r: &Matrix3<f64>,
    j: &SMatrix<f64, 6, N>,
    j_dot: &SMatrix<f64, 6, N>,
    qd: &SVector<f64, N>,
    euler: Euler,
) -> Result<SMatrix<f64, 6, N>, Singularity> {
    let abc = column(r, euler)?;
    let j_omega = j.fixed_rows::<3>(3);
    let omega = j_omega * qd;
    let rate = omega.cross(&abc);
    let t_inv = t_inverse_of_column(abc[0], abc[1], abc[2]);
    let t_inv_dot = t_inverse_rate(abc, rate);
    let mut out = *j_dot;
    let bottom = t_inv_dot * j_omega + t_inv * j_dot.fixed_rows::<3>(3);
    out.fixed_rows_mut::<3>(3).copy_from(&bottom);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::sin_cos;

    fn rot_z(a: f64) -> Matrix3<f64> {
        let (s, c) = sin_cos(a);
        Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
    }
    fn rot_y(a: f64) -> Matrix3<f64> {
        let (s, c) = sin_cos(a);
        Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
    }
    fn rot_x(a: f64) -> Matrix3<f64> {
        let (s, c) = sin_cos(a);
        Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
    }
    fn rotation(phi: &Vector3<f64>, euler: Euler) -> Matrix3<f64> {
        match euler {
            Euler::Zyz => rot_z(phi[0]) * rot_y(phi[1]) * rot_z(phi[2]),
            Euler::Rpy => rot_z(phi[0]) * rot_y(phi[1]) * rot_x(phi[2]),
        }
    }
    /// `ω = T(φ) φ̇` from finite differences of `R(φ + h φ̇)`: `S(ω) = Ṙ Rᵀ`.
    fn omega(phi: &Vector3<f64>, phi_dot: &Vector3<f64>, euler: Euler) -> Vector3<f64> {
        let h = 1e-6;
        let r_dot = (rotation(&(phi + phi_dot * h), euler) - rotation(&(phi - phi_dot * h), euler))
            / (2.0 * h);
        let s = r_dot * rotation(phi, euler).transpose();
        Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)])
    }

    #[test]
    fn euler_angles_invert_their_rotation() {
        for euler in [Euler::Zyz, Euler::Rpy] {
            let phi = Vector3::new(0.3, 1.1, -0.7);
            let back = euler_angles(&rotation(&phi, euler), euler);
            assert!((back - phi).norm() < 1e-12, "{euler:?}: {back}");
        }
    }

    #[test]
    fn t_inverse_maps_the_angular_velocity_back_to_euler_rates() {
        for euler in [Euler::Zyz, Euler::Rpy] {
            let phi = Vector3::new(0.3, 1.1, -0.7);
            let phi_dot = Vector3::new(0.5, -0.2, 0.9);
            let t_inv = t_inverse(&rotation(&phi, euler), euler).unwrap();
            assert!(
                (t_inv * omega(&phi, &phi_dot, euler) - phi_dot).norm() < 1e-8,
                "{euler:?}"
            );
        }
    }

    #[test]
    fn the_rate_of_t_inverse_matches_finite_differences() {
        let h = 1e-6;
        for euler in [Euler::Zyz, Euler::Rpy] {
            let phi = Vector3::new(0.3, 1.1, -0.7);
            let phi_dot = Vector3::new(0.5, -0.2, 0.9);
            let t_inv = |p: Vector3<f64>| t_inverse(&rotation(&p, euler), euler).unwrap();
            let fd = (t_inv(phi + phi_dot * h) - t_inv(phi - phi_dot * h)) / (2.0 * h);
            let abc = column(&rotation(&phi, euler), euler).unwrap();
            let rate = omega(&phi, &phi_dot, euler).cross(&abc);
            assert!((t_inverse_rate(abc, rate) - fd).norm() < 1e-7, "{euler:?}");
        }
    }

    #[test]
    fn singular_orientations_are_errors() {
        let err = analytic_jacobian(
            &Matrix3::identity(),
            &SMatrix::<f64, 6, 2>::zeros(),
            Euler::Zyz,
        )
        .unwrap_err();
        assert_eq!(err.euler, Euler::Zyz);
        let pitched = rot_y(core::f64::consts::FRAC_PI_2);
        assert!(analytic_jacobian(&pitched, &SMatrix::<f64, 6, 2>::zeros(), Euler::Rpy).is_err());
        assert!(analytic_jacobian(&pitched, &SMatrix::<f64, 6, 2>::zeros(), Euler::Zyz).is_ok());
    }
}
