//! Composite-rigid-body algorithm for the joint-space inertia matrix `B(q)`,
//! with spatial quantities in world axes about the world origin, so that
//! composite inertias are plain sums (Featherstone §6.2).

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

use crate::chain::Chain;
use crate::kinematics::forward_kinematics;
use crate::scalar::Scalar;

/// `B(q)`: `B_ij = S_iᵀ I^c_{max(i,j)} S_j` plus the armature on the diagonal.
///
/// A link with origin `p`, first moment `h` and origin inertia `I_p` (world
/// axes) has about the world origin `h_O = m p + h` and
/// `I_O = I_p − [h]×[p]× − [p]×[h]× − m [p]×[p]×` (computed without 3×3 products); the composite of links
/// `k..N` sums them. Joint `i`'s motion about the origin is `S_i = (z_i, p_i × z_i)`
/// (revolute) or `(0, z_i)` (prismatic); the composite's momentum for motion
/// `(ω, v)` is `L = m v + ω × h_O`, `H = I_O ω + h_O × v`, and `B_ij = ω_iᵀ H + v_iᵀ L`.
pub fn mass_matrix<S: Scalar, const N: usize>(
    chain: &Chain<S, N>,
    q: &SVector<S, N>,
) -> SMatrix<S, N, N> {
    let kin = forward_kinematics(chain, q);
    let zero = Vector3::<S>::zeros();
    let motion = kin.motion_axes(chain);
    let mut b = SMatrix::<S, N, N>::zeros();
    let mut mass = S::zero();
    let mut h_o = zero;
    let mut i_o = Matrix3::<S>::zeros();
    for k in (0..N).rev() {
        let link = &chain.links[k];
        let pose = &kin.links[k];
        let p = pose.translation;
        let h = pose.rotation * link.first_moment;
        let i_p = pose.rotation * link.inertia * pose.rotation.transpose();
        let (h_about_o, i_about_o) = shifted_inertia(link.mass, &h, &i_p, &p);
        mass += link.mass;
        h_o += h_about_o;
        i_o += i_about_o;
        let (omega, v) = motion[k];
        let linear = v * mass + omega.cross(&h_o);
        let angular = i_o * omega + h_o.cross(&v);
        for i in 0..=k {
            let (omega_i, v_i) = motion[i];
            let b_ik = omega_i.dot(&angular) + v_i.dot(&linear);
            b[(i, k)] = b_ik;
            b[(k, i)] = b_ik;
        }
        b[(k, k)] += chain.joints[k].armature;
    }
    b
}

/// First moment and rotational inertia about a point at `−p` of a body
/// with mass `m`, first moment `h` and inertia `I` about its origin (same
/// axes), by the parallel-axis theorem in outer-product form
/// (`[a]×[b]× = b aᵀ − aᵀb 1`, so no 3×3 products):
/// `h' = h + m p`, `I' = I + (2 hᵀp + m pᵀp) 1 − p (h + m p)ᵀ − h pᵀ`.
#[inline]
pub(crate) fn shifted_inertia<S: Scalar>(
    m: S,
    h: &Vector3<S>,
    i: &Matrix3<S>,
    p: &Vector3<S>,
) -> (Vector3<S>, Matrix3<S>) {
    let diagonal = h.dot(p) * S::from_f64(2.0) + p.dot(p) * m;
    let h_shifted = h + p * m;
    let mut i_shifted = *i;
    for r in 0..3 {
        for c in 0..3 {
            i_shifted[(r, c)] -= p[r] * h_shifted[c] + h[r] * p[c];
        }
        i_shifted[(r, r)] += diagonal;
    }
    (h_shifted, i_shifted)
}
