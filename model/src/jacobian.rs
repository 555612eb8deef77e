//! Geometric Jacobians (world axes, rows `[v; ω]`) of the end effector and
//! of any link's centre of mass, and the end effector's `J̇`.

use nalgebra::{SMatrix, SVector, Vector3};

use crate::chain::Chain;
use crate::kinematics::{Kinematics, forward_kinematics};
use crate::scalar::Scalar;
use crate::spec::JointKind;

/// Jacobian of the point `p` rigidly attached to link `link`: column `j ≤ link`
/// is `[z_j × (p − p_j); z_j]` (revolute) or `[z_j; 0]` (prismatic)
/// (Siciliano eq. 3.30 with ERRATA item 2's difference); later columns are 0.
pub fn point_jacobian<S: Scalar, const N: usize>(
    chain: &Chain<S, N>,
    kin: &Kinematics<S, N>,
    link: usize,
    p: &Vector3<S>,
) -> SMatrix<S, 6, N> {
    let mut jac = SMatrix::<S, 6, N>::zeros();
    for j in 0..=link.min(N - 1) {
        let z = kin.joint_axes[j];
        match chain.joints[j].kind {
            JointKind::Revolute => {
                let v = z.cross(&(p - kin.joint_origins[j]));
                jac.fixed_view_mut::<3, 1>(0, j).copy_from(&v);
                jac.fixed_view_mut::<3, 1>(3, j).copy_from(&z);
            }
            JointKind::Prismatic => jac.fixed_view_mut::<3, 1>(0, j).copy_from(&z),
        }
    }
    jac
}

/// End-effector geometric Jacobian `J(q)`.
pub fn jacobian<S: Scalar, const N: usize>(
    chain: &Chain<S, N>,
    q: &SVector<S, N>,
) -> SMatrix<S, 6, N> {
    let kin = forward_kinematics(chain, q);
    point_jacobian(chain, &kin, N - 1, &kin.end_effector.translation)
}

/// Geometric Jacobian of link `link`'s centre of mass (0-based; clamped to
/// the last link).
pub fn com_jacobian<S: Scalar, const N: usize>(
    chain: &Chain<S, N>,
    q: &SVector<S, N>,
    link: usize,
) -> SMatrix<S, 6, N> {
    let kin = forward_kinematics(chain, q);
    let link = link.min(N - 1);
    point_jacobian(chain, &kin, link, &kin.com(chain, link))
}

/// `J̇(q, q̇)` of the end effector: with `ω_{j−1}` the angular velocity of the
/// link carrying joint `j`, `ż_j = ω_{j−1} × z_j`, and
/// `d/dt [z_j × (p_E − p_j)] = ż_j × (p_E − p_j) + z_j × (ṗ_E − ṗ_j)`.
pub fn jacobian_dot<S: Scalar, const N: usize>(
    chain: &Chain<S, N>,
    q: &SVector<S, N>,
    qd: &SVector<S, N>,
) -> SMatrix<S, 6, N> {
    let kin = forward_kinematics(chain, q);
    let p_e = kin.end_effector.translation;
    let p_e_dot = point_jacobian(chain, &kin, N - 1, &p_e).fixed_rows::<3>(0) * qd;
    let mut jd = SMatrix::<S, 6, N>::zeros();
    let mut omega = Vector3::zeros();
    for j in 0..N {
        let z = kin.joint_axes[j];
        let z_dot = omega.cross(&z);
        let p_j = kin.joint_origins[j];
        match chain.joints[j].kind {
            JointKind::Revolute => {
                let p_j_dot = if j == 0 {
                    Vector3::zeros()
                } else {
                    point_jacobian(chain, &kin, j - 1, &p_j).fixed_rows::<3>(0) * qd
                };
                let v = z_dot.cross(&(p_e - p_j)) + z.cross(&(p_e_dot - p_j_dot));
                jd.fixed_view_mut::<3, 1>(0, j).copy_from(&v);
                jd.fixed_view_mut::<3, 1>(3, j).copy_from(&z_dot);
                omega += z * qd[j];
            }
            JointKind::Prismatic => jd.fixed_view_mut::<3, 1>(0, j).copy_from(&z_dot),
        }
    }
    jd
}
