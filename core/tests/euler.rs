//! Euler angles, `T(φ)`, `T(φ)⁻¹` and `J_A`, checked against the rotation
//! they come from and finite differences of it.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use symdyn_core::analytic::{analytic_jacobian, analytic_jacobian_dot};
use symdyn_core::euler::{
    Euler, SINGULARITY_TOLERANCE, euler_accelerations, euler_angles, euler_rates, rotation,
    t_inverse, t_matrix, t_matrix_dot,
};

const BOTH: [Euler; 2] = [Euler::Zyz, Euler::Rpy];
const H: f64 = 1e-6;

fn phi() -> Vector3<f64> {
    Vector3::new(0.3, 1.1, -0.7)
}
fn phi_dot() -> Vector3<f64> {
    Vector3::new(0.5, -0.2, 0.9)
}

/// `ω` with `[ω]× = Ṙ Rᵀ`, `Ṙ` by central differences of `R(φ + h φ̇)`.
fn omega_fd(phi: &Vector3<f64>, phi_dot: &Vector3<f64>, euler: Euler) -> Vector3<f64> {
    let r_dot =
        (rotation(&(phi + phi_dot * H), euler) - rotation(&(phi - phi_dot * H), euler)) / (2.0 * H);
    let s = r_dot * rotation(phi, euler).transpose();
    Vector3::new(s[(2, 1)], s[(0, 2)], s[(1, 0)])
}

fn rot(axis: usize, a: f64) -> Matrix3<f64> {
    let (s, c) = a.sin_cos();
    match axis {
        0 => Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c),
        1 => Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c),
        _ => Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0),
    }
}

#[test]
fn rotation_is_the_product_of_elementary_rotations() {
    let p = phi();
    let zyz = rot(2, p[0]) * rot(1, p[1]) * rot(2, p[2]);
    let rpy = rot(2, p[0]) * rot(1, p[1]) * rot(0, p[2]);
    assert!((rotation(&p, Euler::Zyz) - zyz).norm() < 1e-15);
    assert!((rotation(&p, Euler::Rpy) - rpy).norm() < 1e-15);
}

#[test]
fn euler_angles_invert_their_rotation() {
    for euler in BOTH {
        for p in [
            phi(),
            Vector3::new(-2.5, 0.4, 2.9),
            Vector3::new(1.0, -0.3, 0.2),
        ] {
            // ZYZ takes ϑ in [0, π]: flip a negative one to its twin.
            let p = if euler == Euler::Zyz && p[1] < 0.0 {
                -p
            } else {
                p
            };
            let r = rotation(&p, euler);
            let back = euler_angles(&r, euler);
            if euler == Euler::Zyz && p[1] < 0.0 {
                assert!((rotation(&back, euler) - r).norm() < 1e-12);
            } else {
                assert!((back - p).norm() < 1e-12, "{euler:?}: {back} vs {p}");
            }
        }
    }
}

#[test]
fn at_gimbal_lock_the_angles_still_reproduce_the_rotation() {
    use core::f64::consts::{FRAC_PI_2, PI};
    for (euler, theta) in [
        (Euler::Zyz, 0.0),
        (Euler::Zyz, PI),
        (Euler::Rpy, FRAC_PI_2),
        (Euler::Rpy, -FRAC_PI_2),
    ] {
        let r = rotation(&Vector3::new(0.4, theta, -1.3), euler);
        let back = euler_angles(&r, euler);
        assert_eq!(back[2], 0.0, "{euler:?} ϑ = {theta}");
        assert!(
            (rotation(&back, euler) - r).norm() < 1e-12,
            "{euler:?} ϑ = {theta}: {back}"
        );
    }
}

#[test]
fn t_maps_euler_rates_to_the_angular_velocity() {
    for euler in BOTH {
        let w = omega_fd(&phi(), &phi_dot(), euler);
        assert!(
            (t_matrix(&phi(), euler) * phi_dot() - w).norm() < 1e-8,
            "{euler:?}"
        );
    }
}

#[test]
fn t_dot_matches_finite_differences() {
    for euler in BOTH {
        let (p, pd) = (phi(), phi_dot());
        let fd = (t_matrix(&(p + pd * H), euler) - t_matrix(&(p - pd * H), euler)) / (2.0 * H);
        assert!(
            (t_matrix_dot(&p, &pd, euler) - fd).norm() < 1e-8,
            "{euler:?}"
        );
    }
}

#[test]
fn t_inverse_inverts_t() {
    for euler in BOTH {
        let r = rotation(&phi(), euler);
        let product = t_inverse(&r, euler).unwrap() * t_matrix(&phi(), euler);
        assert!((product - Matrix3::identity()).norm() < 1e-12, "{euler:?}");
    }
}

#[test]
fn euler_rates_and_their_rates_match_finite_differences() {
    for euler in BOTH {
        // A motion φ(t) = φ + t φ̇ + t² φ̈/2 with ω(t) = T(φ(t)) φ̇(t)
        // (T itself is checked against differences of R above).
        let (p, pd, pdd) = (phi(), phi_dot(), Vector3::new(0.3, 0.8, -0.4));
        let at = |t: f64| p + pd * t + pdd * (t * t / 2.0);
        let omega_at = |t: f64| t_matrix(&at(t), euler) * (pd + pdd * t);
        let r = rotation(&p, euler);
        let w = omega_at(0.0);
        let rates = euler_rates(&r, &w, euler).unwrap();
        assert!((rates - pd).norm() < 1e-12, "{euler:?}");
        let h = 1e-4;
        let w_dot = (omega_at(h) - omega_at(-h)) / (2.0 * h);
        let acc = euler_accelerations(&r, &w, &w_dot, euler).unwrap();
        assert!((acc - pdd).norm() < 1e-7, "{euler:?}: {acc} vs {pdd}");
    }
}

/// A 6×2 "Jacobian" whose angular rows are the angular velocities of two
/// Euler-rate directions at `φ`: `J_A` must turn them back into the directions.
#[test]
fn analytic_jacobian_recovers_euler_rates_and_its_rate_matches_differences() {
    for euler in BOTH {
        let dirs = [phi_dot(), Vector3::new(-0.1, 0.6, 0.2)];
        let jacobian_at = |p: &Vector3<f64>| {
            let mut j = SMatrix::<f64, 6, 2>::zeros();
            for (c, d) in dirs.iter().enumerate() {
                j.fixed_view_mut::<3, 1>(0, c).copy_from(&(d * 2.0));
                j.fixed_view_mut::<3, 1>(3, c)
                    .copy_from(&(t_matrix(p, euler) * d));
            }
            j
        };
        let p = phi();
        let r = rotation(&p, euler);
        let ja = analytic_jacobian(&r, &jacobian_at(&p), euler).unwrap();
        for (c, d) in dirs.iter().enumerate() {
            assert!(
                (ja.fixed_view::<3, 1>(3, c) - d).norm() < 1e-12,
                "{euler:?}"
            );
        }
        // Move along φ̇ = J_A q̇ and compare J̇_A with differences of J_A.
        let qd = SVector::<f64, 2>::new(0.7, -0.3);
        let pd = dirs[0] * qd[0] + dirs[1] * qd[1];
        let ja_at = |t: f64| {
            let pt = p + pd * t;
            analytic_jacobian(&rotation(&pt, euler), &jacobian_at(&pt), euler).unwrap()
        };
        let j_dot = (jacobian_at(&(p + pd * H)) - jacobian_at(&(p - pd * H))) / (2.0 * H);
        let fd = (ja_at(H) - ja_at(-H)) / (2.0 * H);
        let exact = analytic_jacobian_dot(&r, &jacobian_at(&p), &j_dot, &qd, euler).unwrap();
        assert!((exact - fd).norm() < 1e-7, "{euler:?}");
    }
}

#[test]
fn singular_orientations_are_errors_with_one_tolerance() {
    let zeros = SMatrix::<f64, 6, 2>::zeros();
    let err = analytic_jacobian(&Matrix3::identity(), &zeros, Euler::Zyz).unwrap_err();
    assert_eq!(err.euler, Euler::Zyz);
    assert!(
        err.to_string().contains("ZYZ Euler angles are singular"),
        "{err}"
    );
    let pitched = rot(1, core::f64::consts::FRAC_PI_2);
    assert!(analytic_jacobian(&pitched, &zeros, Euler::Rpy).is_err());
    assert!(analytic_jacobian(&pitched, &zeros, Euler::Zyz).is_ok());
    // Just inside and just outside the tolerance.
    let near = |f: f64| rot(1, f.asin());
    assert!(t_inverse(&near(0.5 * SINGULARITY_TOLERANCE), Euler::Zyz).is_err());
    assert!(t_inverse(&near(2.0 * SINGULARITY_TOLERANCE), Euler::Zyz).is_ok());
}
