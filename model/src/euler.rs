//! Euler angles of a rotation (ZYZ and roll–pitch–yaw), the matrix `T(φ)`
//! with `ω = T(φ) φ̇`, and the analytical Jacobian `J_A = diag(I, T⁻¹) J`
//! (Siciliano §2.4, §3.6): the model's face of `symdyn_core::euler`, with
//! [`ModelError`]s and a scalar-generic `T⁻¹` for the symbolic derivation.
//!
//! ZYZ: `R = Rz(φ) Ry(θ) Rz(ψ)`, `θ ∈ (0, π)`, singular at `sin θ = 0`.
//! RPY: `R = Rz(φ) Ry(θ) Rx(ψ)` (yaw φ, pitch θ, roll ψ), `θ ∈ (−π/2, π/2)`,
//! singular at `cos θ = 0`. Angles are ordered `(φ, θ, ψ)`.

use nalgebra::{Matrix3, SMatrix, Vector3};
use symdyn_core::euler;

use crate::error::ModelError;
use crate::scalar::Scalar;

/// Which Euler-angle representation (`symdyn_core::Euler`).
pub use symdyn_core::Euler as EulerKind;
/// Below this `|sin θ|` (ZYZ) or `|cos θ|` (RPY) the representation is
/// treated as singular (`symdyn-core`'s one tolerance).
pub use symdyn_core::SINGULARITY_TOLERANCE;

fn check(kind: EulerKind, r: &Matrix3<f64>) -> Result<(), ModelError> {
    let factor = euler::singular_factor(r, kind);
    if factor < SINGULARITY_TOLERANCE {
        let angle = match kind {
            EulerKind::Zyz => "sin θ",
            EulerKind::Rpy => "cos θ",
        };
        return Err(ModelError::RepresentationSingularity(format!(
            "{} angles are singular here ({angle} = {factor:.3e}): φ and ψ are not unique and T(φ) is not invertible",
            kind.name()
        )));
    }
    Ok(())
}

/// Euler angles `(φ, θ, ψ)` of a rotation; `Err` at a representation singularity.
pub fn angles(kind: EulerKind, r: &Matrix3<f64>) -> Result<Vector3<f64>, ModelError> {
    check(kind, r)?;
    Ok(euler::euler_angles(r, kind))
}

/// The rotation of Euler angles `(φ, θ, ψ)`.
pub fn rotation(kind: EulerKind, phi: &Vector3<f64>) -> Matrix3<f64> {
    euler::rotation(phi, kind)
}

/// `T(φ)` with `ω = T(φ) φ̇`:
/// ZYZ `[[0, −sφ, cφ sθ], [0, cφ, sφ sθ], [1, 0, cθ]]`,
/// RPY `[[0, −sφ, cφ cθ], [0, cφ, sφ cθ], [1, 0, −sθ]]`.
pub fn t_matrix(kind: EulerKind, phi: &Vector3<f64>) -> Matrix3<f64> {
    euler::t_matrix(phi, kind)
}

/// `φ̇ = T(φ)⁻¹ ω`, written with the rotation's entries so it is a rational
/// function of them (no atan2) and runs on any scalar. With
/// `s = r13² + r23²` (ZYZ, = sin²θ) or `s = r11² + r21²` (RPY, = cos²θ):
/// ZYZ `ψ̇ = (r13 ωx + r23 ωy)/s`, `θ̇ = (r13 ωy − r23 ωx)/√s`, `φ̇ = ωz − r33 ψ̇`;
/// RPY `ψ̇ = (r11 ωx + r21 ωy)/s`, `θ̇ = (r11 ωy − r21 ωx)/√s`, `φ̇ = ωz − r31 ψ̇`.
pub fn t_inverse_apply<S: Scalar>(
    kind: EulerKind,
    r: &Matrix3<S>,
    omega: &Vector3<S>,
) -> Vector3<S> {
    let k = kind.singular_column();
    let (a, b, c) = (r[(0, k)], r[(1, k)], r[(2, k)]);
    let s = a * a + b * b;
    let psi_dot = (a * omega.x + b * omega.y) / s;
    let theta_dot = (a * omega.y - b * omega.x) / s.sqrt();
    let phi_dot = omega.z - c * psi_dot;
    Vector3::new(phi_dot, theta_dot, psi_dot)
}

/// `J_A = [J_P; T⁻¹ J_O]` for the end-effector rotation `r` (any scalar; no
/// singularity check).
pub fn analytic_jacobian_unchecked<S: Scalar, const N: usize>(
    kind: EulerKind,
    r: &Matrix3<S>,
    jacobian: &SMatrix<S, 6, N>,
) -> SMatrix<S, 6, N> {
    let mut ja = *jacobian;
    for j in 0..N {
        let omega = jacobian.fixed_view::<3, 1>(3, j).into_owned();
        ja.fixed_view_mut::<3, 1>(3, j)
            .copy_from(&t_inverse_apply(kind, r, &omega));
    }
    ja
}

/// `J_A = [J_P; T(φ)⁻¹ J_O]`; `Err` at a representation singularity.
pub fn analytic_jacobian<const N: usize>(
    kind: EulerKind,
    r: &Matrix3<f64>,
    jacobian: &SMatrix<f64, 6, N>,
) -> Result<SMatrix<f64, 6, N>, ModelError> {
    check(kind, r)?;
    symdyn_core::analytic::analytic_jacobian(r, jacobian, kind)
        .map_err(|e| ModelError::RepresentationSingularity(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_round_trip_and_t_inverse() {
        for kind in [EulerKind::Zyz, EulerKind::Rpy] {
            for phi in [Vector3::new(0.3, 0.7, -1.2), Vector3::new(-2.5, 1.2, 2.9)] {
                let phi = if kind == EulerKind::Rpy {
                    Vector3::new(phi[0], phi[1] - 0.5, phi[2])
                } else {
                    phi
                };
                let r = rotation(kind, &phi);
                let back = angles(kind, &r).unwrap();
                assert!((back - phi).abs().max() < 1e-12, "{kind:?} {phi} {back}");
                let omega = Vector3::new(0.4, -1.1, 0.8);
                let phi_dot = t_inverse_apply(kind, &r, &omega);
                assert!((t_matrix(kind, &phi) * phi_dot - omega).abs().max() < 1e-12);
                // ω from finite differences of R along φ̇ agrees with T φ̇.
                let h = 1e-6;
                let w = (rotation(kind, &(phi + phi_dot * h))
                    - rotation(kind, &(phi - phi_dot * h)))
                    / (2.0 * h)
                    * r.transpose();
                let fd = Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
                assert!((fd - omega).abs().max() < 1e-8, "{kind:?}");
            }
        }
    }

    #[test]
    fn singularities_are_errors() {
        let zyz = rotation(EulerKind::Zyz, &Vector3::new(0.3, 0.0, 0.2));
        let err = angles(EulerKind::Zyz, &zyz).unwrap_err();
        assert!(err.to_string().contains("ZYZ angles are singular"), "{err}");
        let rpy = rotation(
            EulerKind::Rpy,
            &Vector3::new(0.3, std::f64::consts::FRAC_PI_2, 0.2),
        );
        let err =
            analytic_jacobian(EulerKind::Rpy, &rpy, &SMatrix::<f64, 6, 2>::zeros()).unwrap_err();
        assert!(
            err.to_string()
                .contains("roll-pitch-yaw angles are singular"),
            "{err}"
        );
    }
}
