//! Operational-space kinematics for the controllers: the pose vector
//! x = (p, φ) with ZYZ Euler angles φ = (φ, ϑ, ψ), the analytic Jacobian
//! J_A = T_A(φ)⁻¹ J, the bias acceleration J̇_A q̇, the pose error with
//! wrapped angles, and the least-squares solve of J y = a that the
//! inverse-dynamics schemes need when J is not square.
//!
//! The Euler maps and J_A are `symdyn_core`'s (the ones the generated code
//! and the model use, with its one singularity tolerance); this module adds
//! what the controllers need on top: the state bundle, the wrapped error and
//! the rank-checked solve. Formulas: Siciliano et al. eqs. (2.18)–(2.19),
//! (3.64) and (3.66).

use nalgebra::{Matrix3, SMatrix, SVector, Vector3, Vector6};
use std::f64::consts::PI;
use symdyn_core::Euler;
use symdyn_core::analytic::analytic_jacobian;
use symdyn_core::euler::{self, euler_accelerations};
use symdyn_model::RobotModel;

use crate::controllers::ControlError;

/// |sin ϑ| below which the ZYZ representation is treated as singular
/// (T(φ)⁻¹ has entries 1/sin ϑ): `symdyn-core`'s one tolerance.
pub const ZYZ_SINGULARITY: f64 = symdyn_core::SINGULARITY_TOLERANCE;

/// ZYZ Euler angles (φ, ϑ, ψ) of a rotation matrix, ϑ in [0, π]
/// (Siciliano eq. (2.19)). At ϑ = 0 or π only φ ± ψ is defined; ψ = 0 is
/// returned then.
pub fn zyz_angles(r: &Matrix3<f64>) -> Vector3<f64> {
    euler::euler_angles(r, Euler::Zyz)
}

/// The rotation Rz(φ) Ry(ϑ) Rz(ψ) of ZYZ angles.
pub fn zyz_rotation(angles: &Vector3<f64>) -> Matrix3<f64> {
    euler::rotation(angles, Euler::Zyz)
}

/// T(φ) with ω = T(φ) φ̇ for ZYZ angles (Siciliano eq. (3.64)).
pub fn zyz_rate_matrix(angles: &Vector3<f64>) -> Matrix3<f64> {
    euler::t_matrix(angles, Euler::Zyz)
}

/// Ṫ(φ, φ̇), the time derivative of [`zyz_rate_matrix`].
pub fn zyz_rate_matrix_dot(angles: &Vector3<f64>, rates: &Vector3<f64>) -> Matrix3<f64> {
    euler::t_matrix_dot(angles, rates, Euler::Zyz)
}

/// `atan2`-style wrap of an angle into (−π, π].
pub fn wrap_angle(a: f64) -> f64 {
    let w = (a + PI).rem_euclid(2.0 * PI) - PI;
    if w == -PI { PI } else { w }
}

/// x_d − x with the Euler-angle differences wrapped into (−π, π], so a
/// reference that crosses the ±π cut of `atan2` gives a small error.
pub fn pose_error(x_d: &Vector6<f64>, x: &Vector6<f64>) -> Vector6<f64> {
    let mut e = x_d - x;
    for i in 3..6 {
        e[i] = wrap_angle(e[i]);
    }
    e
}

/// The end effector's operational-space state at (q, q̇).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OperationalState<const N: usize> {
    /// x = (p, φ_ZYZ).
    pub x: Vector6<f64>,
    /// Rotation matrix R_e.
    pub rotation: Matrix3<f64>,
    /// Geometric Jacobian J (rows [v; ω]).
    pub jacobian: SMatrix<f64, 6, N>,
    /// Analytic Jacobian J_A = T_A(φ)⁻¹ J.
    pub analytic_jacobian: SMatrix<f64, 6, N>,
    /// ẋ = J_A q̇.
    pub xd: Vector6<f64>,
    /// The bias acceleration J̇_A q̇ (so ẍ = J_A q̈ + J̇_A q̇).
    pub bias: Vector6<f64>,
}

impl<const N: usize> OperationalState<N> {
    /// Evaluates x, J, J_A, ẋ and J̇_A q̇. `Err` at a ZYZ representation
    /// singularity (sin ϑ ≈ 0), where J_A does not exist.
    pub fn new<M: RobotModel<N>>(
        model: &M,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
    ) -> Result<Self, ControlError> {
        let t = model.fkine(q);
        let rotation: Matrix3<f64> = t.fixed_view::<3, 3>(0, 0).into_owned();
        let p = Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]);
        let phi = zyz_angles(&rotation);
        let singular = |e: symdyn_core::Singularity| {
            ControlError::RepresentationSingularity(format!(
                "ZYZ angle theta = {:.3e} rad (sin theta = 0: T(phi) is not invertible)",
                e.theta
            ))
        };
        let j = model.jacobian(q);
        let j_a = analytic_jacobian(&rotation, &j, Euler::Zyz).map_err(singular)?;
        let xd = j_a * qd;
        // ẍ_P = J_P q̈ + J̇_P q̇;  φ̈ = (d/dt T⁻¹) ω + T⁻¹ ω̇ with ω̇ = J_O q̈ + J̇_O q̇,
        // so the bias is φ̈ at q̈ = 0.
        let jd_qd = model.jacobian_dot(q, qd) * qd;
        let omega = j.fixed_rows::<3>(3) * qd;
        let omega_dot = jd_qd.fixed_rows::<3>(3).into_owned();
        let bias_o =
            euler_accelerations(&rotation, &omega, &omega_dot, Euler::Zyz).map_err(singular)?;
        let bias = Vector6::new(
            jd_qd[0], jd_qd[1], jd_qd[2], bias_o[0], bias_o[1], bias_o[2],
        );
        let mut x = Vector6::zeros();
        x.fixed_rows_mut::<3>(0).copy_from(&p);
        x.fixed_rows_mut::<3>(3).copy_from(&phi);
        Ok(OperationalState {
            x,
            rotation,
            jacobian: j,
            analytic_jacobian: j_a,
            xd,
            bias,
        })
    }
}

/// Position-only state: p, J_P (top three rows of J), ṗ and J̇_P q̇.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PositionState<const N: usize> {
    /// End-effector position p_e.
    pub p: Vector3<f64>,
    /// Rotation R_e.
    pub rotation: Matrix3<f64>,
    /// Positional Jacobian J_P.
    pub jacobian: SMatrix<f64, 3, N>,
    /// ṗ_e = J_P q̇.
    pub pd: Vector3<f64>,
    /// J̇_P q̇.
    pub bias: Vector3<f64>,
}

impl<const N: usize> PositionState<N> {
    /// Evaluates the position quantities (no representation singularity).
    pub fn new<M: RobotModel<N>>(model: &M, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> Self {
        let t = model.fkine(q);
        let jacobian = model.jacobian(q).fixed_rows::<3>(0).into_owned();
        let bias = (model.jacobian_dot(q, qd) * qd)
            .fixed_rows::<3>(0)
            .into_owned();
        PositionState {
            p: Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]),
            rotation: t.fixed_view::<3, 3>(0, 0).into_owned(),
            jacobian,
            pd: jacobian * qd,
            bias,
        }
    }
}

/// Smallest ratio (σ_min/σ_max)² accepted before a Jacobian counts as singular.
pub const SINGULAR_RATIO: f64 = 1e-12;

/// Solves J y = a in the least-squares sense when J has at least as many
/// rows as columns (y = (JᵀJ)⁻¹Jᵀa, exact when a lies in the range of J, as
/// it does along a feasible trajectory), and with minimum norm otherwise
/// (y = Jᵀ(JJᵀ)⁻¹a, redundant arms). Square J gives J⁻¹a. `Err` when J has
/// lost rank.
pub fn solve_jacobian<const R: usize, const C: usize>(
    j: &SMatrix<f64, R, C>,
    a: &SVector<f64, R>,
    what: &str,
) -> Result<SVector<f64, C>, ControlError> {
    fn spd_solve<const K: usize>(
        g: SMatrix<f64, K, K>,
        b: SVector<f64, K>,
        what: &str,
    ) -> Result<SVector<f64, K>, ControlError> {
        let singular =
            || ControlError::SingularJacobian(format!("{what}: rank lost (Gram matrix {g:.3e})"));
        let chol = g.cholesky().ok_or_else(singular)?;
        let l = chol.l_dirty();
        let diag = (0..K).map(|i| l[(i, i)].abs());
        let (lo, hi) = diag.fold((f64::INFINITY, 0.0f64), |(lo, hi), d| {
            (lo.min(d), hi.max(d))
        });
        // L_ii² are the Cholesky pivots of the Gram matrix: their spread tracks σ_min/σ_max of J.
        if hi.is_nan() || hi <= 0.0 || (lo / hi).powi(2) < SINGULAR_RATIO {
            return Err(singular());
        }
        Ok(chol.solve(&b))
    }
    if C <= R {
        spd_solve(j.tr_mul(j), j.tr_mul(a), what)
    } else {
        let w = spd_solve(j * j.transpose(), *a, what)?;
        Ok(j.tr_mul(&w))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use symdyn_model::{NumericModel, Spec};

    fn rpr() -> NumericModel<3> {
        NumericModel::new(&Spec::study_rpr()).unwrap()
    }

    #[test]
    fn zyz_round_trip_and_rate_matrix() {
        let a = Vector3::new(0.3, 1.1, -2.4);
        let r = zyz_rotation(&a);
        assert!((zyz_angles(&r) - a).norm() < 1e-12);
        // ω from finite differences of R(φ(t)): [ω]× = Ṙ Rᵀ equals T(φ) φ̇.
        let rate = Vector3::new(0.7, -0.2, 1.3);
        let h = 1e-6;
        let rd = (zyz_rotation(&(a + rate * h)) - zyz_rotation(&(a - rate * h))) / (2.0 * h);
        let w = rd * r.transpose();
        let omega = Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
        assert!((omega - zyz_rate_matrix(&a) * rate).norm() < 1e-8);
        let td = (zyz_rate_matrix(&(a + rate * h)) - zyz_rate_matrix(&(a - rate * h))) / (2.0 * h);
        assert!((td - zyz_rate_matrix_dot(&a, &rate)).norm() < 1e-8);
    }

    #[test]
    fn wrapped_pose_error_is_small_across_the_cut() {
        let mut a = Vector6::zeros();
        let mut b = Vector6::zeros();
        a[5] = PI - 0.01;
        b[5] = -PI + 0.01;
        assert!((pose_error(&a, &b)[5] + 0.02).abs() < 1e-12);
        assert_eq!(wrap_angle(PI), PI);
        assert_eq!(wrap_angle(-PI), PI);
    }

    #[test]
    fn analytic_jacobian_and_bias_match_finite_differences() {
        let m = rpr();
        let q = SVector::<f64, 3>::new(0.4, 0.1, -0.7);
        let qd = SVector::<f64, 3>::new(0.9, -0.3, 1.2);
        let qdd = SVector::<f64, 3>::new(-0.5, 0.8, 0.2);
        let s = OperationalState::new(&m, &q, &qd).unwrap();
        let h = 1e-6;
        // J_A q̇ = d/dt x(q(t)).
        let xp = OperationalState::new(&m, &(q + qd * h), &qd).unwrap().x;
        let xm = OperationalState::new(&m, &(q - qd * h), &qd).unwrap().x;
        assert!((pose_error(&xp, &xm) / (2.0 * h) - s.xd).norm() < 1e-7);
        // ẍ = J_A q̈ + J̇_A q̇ along q(t) = q + q̇ t + q̈ t²/2.
        let at = |t: f64| {
            let qt = q + qd * t + qdd * (t * t / 2.0);
            let qdt = qd + qdd * t;
            OperationalState::new(&m, &qt, &qdt).unwrap().xd
        };
        let xdd = (at(h) - at(-h)) / (2.0 * h);
        assert!((xdd - (s.analytic_jacobian * qdd + s.bias)).norm() < 1e-6);
        // The position part agrees with PositionState.
        let p = PositionState::new(&m, &q, &qd);
        assert!((p.p - s.x.fixed_rows::<3>(0)).norm() < 1e-15);
        assert!((p.bias - s.bias.fixed_rows::<3>(0)).norm() < 1e-15);
    }

    #[test]
    fn least_squares_and_minimum_norm_solves() {
        let m = rpr();
        let q = SVector::<f64, 3>::new(0.4, 0.1, -0.7);
        let j = m.jacobian(&q);
        let y = SVector::<f64, 3>::new(1.0, -2.0, 0.5);
        // Consistent tall system: exact.
        assert!((solve_jacobian(&j, &(j * y), "J").unwrap() - y).norm() < 1e-12);
        // Wide system: J (Jᵀ w) = a exactly.
        let jt = j.transpose();
        let a = SVector::<f64, 3>::new(0.3, 0.2, -0.1);
        let z = solve_jacobian(&jt, &a, "Jt").unwrap();
        assert!((jt * z - a).norm() < 1e-12);
        // Rank loss is an Err naming the matrix.
        let mut singular = j;
        singular.set_column(2, &j.column(0));
        let e = solve_jacobian(&singular, &(j * y), "J_A").unwrap_err();
        assert!(e.to_string().contains("J_A"), "{e}");
    }

    #[test]
    fn representation_singularity_is_an_err() {
        // A 1-joint arm rotating about z keeps R = Rz(q): ZYZ ϑ = 0 always.
        let mut spec = Spec::new("spinner");
        spec.joints = vec![symdyn_model::Joint::dh(
            symdyn_model::JointKind::Revolute,
            symdyn_model::Angle::ZERO,
            0.0,
            0.5,
            symdyn_model::Angle::ZERO,
            symdyn_model::Link::solid_box(1.0, [-0.25, 0.0, 0.0], [0.5, 0.05, 0.05]),
        )];
        let m = NumericModel::<1>::new(&spec).unwrap();
        let e =
            OperationalState::new(&m, &SVector::<f64, 1>::new(0.2), &SVector::zeros()).unwrap_err();
        assert!(
            matches!(e, ControlError::RepresentationSingularity(_)),
            "{e}"
        );
    }
}
