//! Recursive Newton–Euler inverse dynamics, every quantity in the link's own
//! frame (Luh–Walker–Paul; Siciliano §7.5), with the link wrench in
//! Featherstone's first-moment form or the centroidal form.

use nalgebra::{Matrix3, SVector, Vector3};

use crate::chain::{Chain, Rotation};
use crate::scalar::Scalar;
use crate::spec::JointKind;

/// `W = [ω̇]× + [ω]×²`, so that a point at `r` on a body with angular
/// velocity `ω` and acceleration `ω̇` accelerates by `W r = ω̇ × r + ω × (ω × r)`
/// relative to the origin. Built once per link from the six products
/// `ω_j ω_k`, it serves the link offset, the centre of mass and the first
/// moment alike.
#[inline]
fn offset_acceleration<S: Scalar>(omega: &Vector3<S>, omega_dot: &Vector3<S>) -> Matrix3<S> {
    let (x, y, z) = (omega.x, omega.y, omega.z);
    let (xx, yy, zz, xy, xz, yz) = (x * x, y * y, z * z, x * y, x * z, y * z);
    Matrix3::new(
        -(yy + zz),
        xy - omega_dot.z,
        xz + omega_dot.y,
        xy + omega_dot.z,
        -(xx + zz),
        yz - omega_dot.x,
        xz - omega_dot.y,
        yz + omega_dot.x,
        -(xx + yy),
    )
}

/// `τ = RNE(q, q̇, q̈)`: the rigid-body torques plus the armature term
/// `I_a,i q̈_i` (= `B(q) q̈ + C(q, q̇) q̇ + g(q)`), without friction. With
/// `gravity = false` the base does not accelerate upwards.
///
/// Forward, base to tip, through `pre`, the joint motion and `post`:
/// `ω_i = Rᵀ ω_{i−1} + q̇_i u`, `ω̇_i = Rᵀ ω̇_{i−1} + q̈_i u + (Rᵀ ω_{i−1}) × q̇_i u`,
/// and for a rigid offset `r`: `v̇' = Rᵀ v̇ + ω̇' × r + ω' × (ω' × r) = Rᵀ v̇ + W r`
/// (`= Rᵀ (v̇ + W_source r_source)` before the joint), with
/// `v̇_0 = −g`. Link wrench about its frame origin, from the first moment
/// `h = m r_c` and the origin inertia `I_o` (linear in the parameters):
/// `F_i = m v̇_i + W_i h`, `N_i = I_o ω̇_i + ω_i × I_o ω_i + h × v̇_i`,
/// or, equal, from the centroidal data when the link has it (fewer
/// operations symbolically for the usual diagonal `I_c`):
/// `F_i = m a_c`, `a_c = v̇_i + W_i r_c`, `N_i = I_c ω̇_i + ω_i × I_c ω_i + r_c × F_i`.
/// Backward: `f_i = F_i + R f_{i+1}`, `n_i = N_i + R (n_{i+1} + r × f_{i+1})`,
/// `τ_i = uᵀ n_i` (revolute) or `uᵀ f_i` (prismatic).
pub fn rne<S: Scalar, const N: usize>(
    chain: &Chain<S, N>,
    q: &SVector<S, N>,
    qd: &SVector<S, N>,
    qdd: &SVector<S, N>,
    gravity: bool,
) -> SVector<S, N> {
    let zero = Vector3::<S>::zeros();
    let mut omega = zero;
    let mut omega_dot = zero;
    let mut v_dot = if gravity {
        -chain.gravity_in_base()
    } else {
        zero
    };
    let mut motion = [Rotation::<S>::identity(); N];
    let mut wrench = [(zero, zero); N];
    // W of the previous link (the base does not move).
    let mut w = Matrix3::<S>::zeros();
    for (i, joint) in chain.joints.iter().enumerate() {
        // The pre-joint offset in source axes, with the previous link's W:
        // `Rᵀ (v̇ + W r_source) = Rᵀ v̇ + W' r`, without building W'.
        if joint.pre.source_offset != zero {
            v_dot += w * joint.pre.source_offset;
        }
        omega = joint.pre.to_destination(&omega);
        omega_dot = joint.pre.to_destination(&omega_dot);
        v_dot = joint.pre.to_destination(&v_dot);
        let u = joint.axis.unit();
        match joint.kind {
            JointKind::Revolute => {
                let (s, c) = chain.joint_angle(i, q[i]);
                let r = joint.axis.rotation(s, c);
                motion[i] = r;
                let omega_in = r.apply_transpose(&omega);
                let spin = u * qd[i];
                omega = omega_in + spin;
                omega_dot = r.apply_transpose(&omega_dot) + u * qdd[i] + omega_in.cross(&spin);
                v_dot = r.apply_transpose(&v_dot);
            }
            JointKind::Prismatic => {
                let delta = u * (q[i] + joint.offset);
                let slide = u * qd[i];
                v_dot += omega_dot.cross(&delta)
                    + omega.cross(&omega.cross(&delta))
                    + omega.cross(&slide) * S::from_f64(2.0)
                    + u * qdd[i];
            }
        }
        omega = joint.post.to_destination(&omega);
        omega_dot = joint.post.to_destination(&omega_dot);
        w = offset_acceleration(&omega, &omega_dot);
        v_dot = joint.post.to_destination(&v_dot) + w * joint.post.offset;
        let link = &chain.links[i];
        wrench[i] = match &link.centroidal {
            Some((r_c, i_c)) => {
                // F = m a_c, a_c = v̇ + W r_c; N = I_c ω̇ + ω × I_c ω + r_c × F.
                let a_c = v_dot + w * r_c;
                let f = a_c * link.mass;
                (
                    f,
                    i_c * omega_dot + omega.cross(&(i_c * omega)) + r_c.cross(&f),
                )
            }
            None => {
                let h = link.first_moment;
                let f = v_dot * link.mass + w * h;
                let n = link.inertia * omega_dot
                    + omega.cross(&(link.inertia * omega))
                    + h.cross(&v_dot);
                (f, n)
            }
        };
    }
    let mut tau = SVector::<S, N>::zeros();
    let (mut f_child, mut n_child) = (zero, zero);
    for i in (0..N).rev() {
        let joint = &chain.joints[i];
        let f = wrench[i].0 + f_child;
        let n = wrench[i].1 + n_child;
        let f_m = joint.post.to_source(&f);
        let n_m = joint.post.moment_to_source(&n, &f, &f_m);
        let u = joint.axis.unit();
        let (f_j, n_j) = match joint.kind {
            JointKind::Revolute => {
                tau[i] = u.dot(&n_m);
                (motion[i].apply(&f_m), motion[i].apply(&n_m))
            }
            JointKind::Prismatic => {
                tau[i] = u.dot(&f_m);
                let delta = u * (q[i] + joint.offset);
                (f_m, n_m + delta.cross(&f_m))
            }
        };
        tau[i] += joint.armature * qdd[i];
        if i > 0 {
            f_child = joint.pre.to_source(&f_j);
            n_child = joint.pre.moment_to_source(&n_j, &f_j, &f_child);
        }
    }
    tau
}
