//! Euler angles of a rotation (ZYZ and roll–pitch–yaw), the matrix `T(φ)`
//! with `ω = T(φ) φ̇`, its rate, and `T(φ)⁻¹` with its rate written with the
//! rotation's entries (Siciliano et al., *Robotics*, §2.4 and §3.6,
//! eqs. 2.18–2.22 and 3.64).
//!
//! One tolerance, [`SINGULARITY_TOLERANCE`], decides the representation
//! singularity everywhere (generated code, model, controllers); there the
//! answer is a [`Singularity`], never a NaN.

use nalgebra::{Matrix3, Vector3};

/// Which Euler angles `φ = (φ, ϑ, ψ)` parametrise an orientation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Euler {
    /// `R = Rz(φ) Ry(ϑ) Rz(ψ)` with `ϑ ∈ [0, π]`; singular at `sin ϑ = 0`.
    Zyz,
    /// Roll–pitch–yaw `R = Rz(φ) Ry(ϑ) Rx(ψ)`, `φ = (φ, ϑ, ψ)` = (yaw, pitch,
    /// roll) with `ϑ ∈ [−π/2, π/2]`; singular at `cos ϑ = 0`.
    Rpy,
}

impl Euler {
    /// The column `k` of `R` the singular factor and `T(φ)⁻¹` are written
    /// with: `R e_z = (cφ sϑ, sφ sϑ, cϑ)` (ZYZ) or `R e_x = (cφ cϑ, sφ cϑ, −sϑ)`
    /// (RPY), so `√(R₀ₖ² + R₁ₖ²)` is `|sin ϑ|` resp. `|cos ϑ|`.
    #[must_use]
    pub const fn singular_column(self) -> usize {
        match self {
            Euler::Zyz => 2,
            Euler::Rpy => 0,
        }
    }

    /// The representation's name in messages.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Euler::Zyz => "ZYZ",
            Euler::Rpy => "roll-pitch-yaw",
        }
    }
}

/// Below this `|sin ϑ|` (ZYZ) or `|cos ϑ|` (RPY) the representation is
/// singular: `T(φ)⁻¹` has entries `1/sin ϑ` (`1/cos ϑ`), and φ, ψ are not
/// unique.
pub const SINGULARITY_TOLERANCE: f64 = 1e-9;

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
        let at = match self.euler {
            Euler::Zyz => "sin ϑ = 0",
            Euler::Rpy => "cos ϑ = 0",
        };
        write!(
            f,
            "{} Euler angles are singular at ϑ = {:.6} rad ({at}): the analytical Jacobian does not exist there; use the geometric Jacobian or the other representation",
            self.euler.name(),
            self.theta
        )
    }
}

impl core::error::Error for Singularity {}

/// `|sin ϑ|` (ZYZ) or `|cos ϑ|` (RPY) of the rotation, from its entries.
#[must_use]
pub fn singular_factor(r: &Matrix3<f64>, euler: Euler) -> f64 {
    let k = euler.singular_column();
    libm::hypot(r[(0, k)], r[(1, k)])
}

/// The Euler angles `φ = (φ, ϑ, ψ)` of a rotation matrix (Siciliano 2.19 for
/// ZYZ with `ϑ ∈ [0, π]`, 2.22 for RPY with `ϑ ∈ [−π/2, π/2]`). At a
/// representation singularity only `φ ± ψ` is defined: there `ψ = 0` and `φ`
/// is the rotation about the vertical left, so that `rotation(euler_angles(R))
/// = R` always holds.
#[must_use]
pub fn euler_angles(r: &Matrix3<f64>, euler: Euler) -> Vector3<f64> {
    let factor = singular_factor(r, euler);
    let atan2 = libm::atan2;
    let theta = match euler {
        Euler::Zyz => atan2(factor, r[(2, 2)]),
        Euler::Rpy => atan2(-r[(2, 0)], factor),
    };
    if factor < SINGULARITY_TOLERANCE {
        // With ψ = 0 both representations have R e_y = (−sφ, cφ, 0).
        return Vector3::new(atan2(-r[(0, 1)], r[(1, 1)]), theta, 0.0);
    }
    match euler {
        Euler::Zyz => Vector3::new(
            atan2(r[(1, 2)], r[(0, 2)]),
            theta,
            atan2(r[(2, 1)], -r[(2, 0)]),
        ),
        Euler::Rpy => Vector3::new(
            atan2(r[(1, 0)], r[(0, 0)]),
            theta,
            atan2(r[(2, 1)], r[(2, 2)]),
        ),
    }
}

/// The rotation of Euler angles `φ = (φ, ϑ, ψ)`.
#[must_use]
pub fn rotation(phi: &Vector3<f64>, euler: Euler) -> Matrix3<f64> {
    let (sp, cp) = libm::sincos(phi[0]);
    let (st, ct) = libm::sincos(phi[1]);
    let (ss, cs) = libm::sincos(phi[2]);
    let rz = |s: f64, c: f64| Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
    let ry = Matrix3::new(ct, 0.0, st, 0.0, 1.0, 0.0, -st, 0.0, ct);
    let last = match euler {
        Euler::Zyz => rz(ss, cs),
        Euler::Rpy => Matrix3::new(1.0, 0.0, 0.0, 0.0, cs, -ss, 0.0, ss, cs),
    };
    rz(sp, cp) * ry * last
}

/// `T(φ)` with `ω = T(φ) φ̇` (Siciliano 3.64):
/// ZYZ `[[0, −sφ, cφ sϑ], [0, cφ, sφ sϑ], [1, 0, cϑ]]`,
/// RPY `[[0, −sφ, cφ cϑ], [0, cφ, sφ cϑ], [1, 0, −sϑ]]`.
#[must_use]
pub fn t_matrix(phi: &Vector3<f64>, euler: Euler) -> Matrix3<f64> {
    let (sp, cp) = libm::sincos(phi[0]);
    let (st, ct) = libm::sincos(phi[1]);
    match euler {
        Euler::Zyz => Matrix3::new(0.0, -sp, cp * st, 0.0, cp, sp * st, 1.0, 0.0, ct),
        Euler::Rpy => Matrix3::new(0.0, -sp, cp * ct, 0.0, cp, sp * ct, 1.0, 0.0, -st),
    }
}

/// `Ṫ(φ, φ̇)`, the time derivative of [`t_matrix`].
#[must_use]
pub fn t_matrix_dot(phi: &Vector3<f64>, phi_dot: &Vector3<f64>, euler: Euler) -> Matrix3<f64> {
    let (sp, cp) = libm::sincos(phi[0]);
    let (st, ct) = libm::sincos(phi[1]);
    let (dp, dt) = (phi_dot[0], phi_dot[1]);
    // The third column is (cφ f, sφ f, g) with f = sϑ, g = cϑ (ZYZ) or
    // f = cϑ, g = −sϑ (RPY).
    let (f, f_dot, g_dot) = match euler {
        Euler::Zyz => (st, ct * dt, -st * dt),
        Euler::Rpy => (ct, -st * dt, -ct * dt),
    };
    Matrix3::new(
        0.0,
        -cp * dp,
        -sp * f * dp + cp * f_dot,
        0.0,
        -sp * dp,
        cp * f * dp + sp * f_dot,
        0.0,
        0.0,
        g_dot,
    )
}

/// The singular column `(a, b, c)` of `R` (see [`Euler::singular_column`]),
/// or the singularity when `√(a² + b²) <` [`SINGULARITY_TOLERANCE`].
pub fn checked_column(r: &Matrix3<f64>, euler: Euler) -> Result<Vector3<f64>, Singularity> {
    if singular_factor(r, euler) < SINGULARITY_TOLERANCE {
        return Err(Singularity {
            euler,
            theta: euler_angles(r, euler)[1],
        });
    }
    Ok(r.column(euler.singular_column()).into_owned())
}

/// `T(φ)⁻¹` written with the singular column `(a, b, c)`, trig-free: with
/// `s = a² + b²` (`sin² ϑ` resp. `cos² ϑ`) and `r = √s`,
///
/// ```text
/// φ̇ = ω_z − c ψ̇,   ϑ̇ = (a ω_y − b ω_x)/r,   ψ̇ = (a ω_x + b ω_y)/s.
/// ```
///
/// Unchecked: infinite at the singularity (take the column from
/// [`checked_column`]).
#[must_use]
pub fn t_inverse_of_column(abc: &Vector3<f64>) -> Matrix3<f64> {
    let (a, b, c) = (abc[0], abc[1], abc[2]);
    let s = a * a + b * b;
    let r = libm::sqrt(s);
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

/// `d/dt T(φ)⁻¹` from the singular column and its rate `(ȧ, ḃ, ċ)` (the
/// column moves as `ω × (R e_k)`). Unchecked, like [`t_inverse_of_column`].
#[must_use]
pub fn t_inverse_rate_of_column(abc: &Vector3<f64>, rate: &Vector3<f64>) -> Matrix3<f64> {
    let (a, b, c) = (abc[0], abc[1], abc[2]);
    let (ad, bd, cd) = (rate[0], rate[1], rate[2]);
    let s = a * a + b * b;
    let r = libm::sqrt(s);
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

/// `T(φ)⁻¹` of the rotation's Euler angles, or the singularity.
pub fn t_inverse(r: &Matrix3<f64>, euler: Euler) -> Result<Matrix3<f64>, Singularity> {
    Ok(t_inverse_of_column(&checked_column(r, euler)?))
}

/// `φ̇ = T(φ)⁻¹ ω`, or the singularity.
pub fn euler_rates(
    r: &Matrix3<f64>,
    omega: &Vector3<f64>,
    euler: Euler,
) -> Result<Vector3<f64>, Singularity> {
    Ok(t_inverse(r, euler)? * omega)
}

/// `φ̈ = d/dt (T⁻¹ ω) = (d/dt T⁻¹) ω + T⁻¹ ω̇` along the motion `Ṙ = [ω]× R`,
/// or the singularity.
pub fn euler_accelerations(
    r: &Matrix3<f64>,
    omega: &Vector3<f64>,
    omega_dot: &Vector3<f64>,
    euler: Euler,
) -> Result<Vector3<f64>, Singularity> {
    let abc = checked_column(r, euler)?;
    let rate = omega.cross(&abc);
    Ok(t_inverse_rate_of_column(&abc, &rate) * omega + t_inverse_of_column(&abc) * omega_dot)
}
