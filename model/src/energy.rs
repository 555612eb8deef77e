//! Kinetic and potential energy, from link velocities and heights (not from
//! `B(q)`, so that `dE/dt = q̇ᵀτ` checks the RNE against an independent path).

use nalgebra::SVector;

use crate::chain::Chain;
use crate::jacobian::point_jacobian;
use crate::kinematics::forward_kinematics;
use crate::scalar::Scalar;

/// `T = Σ_i ½ (m_i v_iᵀ v_i + 2 v_iᵀ (ω_i × h_i) + ω_iᵀ I_o,i ω_i) + Σ_i ½ I_a,i q̇_i²`,
/// with `v_i`, `ω_i` the velocity of link `i`'s frame origin and its angular
/// velocity (world axes, `h_i` and `I_o,i` rotated to world axes).
pub fn kinetic_energy<S: Scalar, const N: usize>(
    chain: &Chain<S, N>,
    q: &SVector<S, N>,
    qd: &SVector<S, N>,
) -> S {
    let kin = forward_kinematics(chain, q);
    let half = S::from_f64(0.5);
    let mut t = S::zero();
    for (i, link) in chain.links.iter().enumerate() {
        let pose = &kin.links[i];
        let twist = point_jacobian(chain, &kin, i, &pose.translation) * qd;
        let v = twist.fixed_rows::<3>(0).into_owned();
        let omega_local = pose.rotation.tr_mul(&twist.fixed_rows::<3>(3).into_owned());
        let v_local = pose.rotation.tr_mul(&v);
        t += half
            * (v_local.dot(&v_local) * link.mass
                + v_local.dot(&omega_local.cross(&link.first_moment)) * S::from_f64(2.0)
                + omega_local.dot(&(link.inertia * omega_local)));
        t += half * chain.joints[i].armature * qd[i] * qd[i];
    }
    t
}

/// `U = −Σ_i m_i gᵀ p_c,i = −Σ_i gᵀ (m_i p_i + R_i h_i)` (ERRATA item 5: with
/// `g = (0, 0, −9.81)`, `U = +9.81 Σ m_i z_i`).
pub fn potential_energy<S: Scalar, const N: usize>(chain: &Chain<S, N>, q: &SVector<S, N>) -> S {
    let kin = forward_kinematics(chain, q);
    let mut u = S::zero();
    for (i, link) in chain.links.iter().enumerate() {
        let pose = &kin.links[i];
        let moment = pose.translation * link.mass + pose.rotation * link.first_moment;
        u -= chain.gravity.dot(&moment);
    }
    u
}
