//! Forward dynamics by the articulated-body algorithm (Featherstone,
//! *Rigid Body Dynamics Algorithms*, 2008, §7.3, Table 7.1), in each link's
//! own frame, spatial vectors ordered `[angular; linear]`.
//!
//! `O(N)` and free of a factorisation of `B`: the articulated inertias are
//! propagated tip to base, and their joint-space pivots `D_i` are those of a
//! block `LDLᵀ` of `B`, so `B` is positive definite exactly when every
//! `D_i > 0` (which the numeric model checks).

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

use crate::chain::{Chain, Pose};
use crate::scalar::Scalar;
use crate::spec::JointKind;

/// A spatial vector `[angular; linear]` (a motion `(ω, v)` or a force `(n, f)`).
type Spatial<S> = SVector<S, 6>;

/// The result of [`aba`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForwardDynamics<S: Scalar, const N: usize> {
    /// `q̈` with `RNE(q, q̇, q̈) = τ`.
    pub qdd: SVector<S, N>,
    /// The articulated pivots `D_i = S_iᵀ I^A_i S_i + I_a,i`, all positive
    /// exactly when `B(q)` is positive definite.
    pub pivots: [S; N],
}

/// `(ω, v)` from its halves.
#[inline]
fn spatial<S: Scalar>(angular: &Vector3<S>, linear: &Vector3<S>) -> Spatial<S> {
    Spatial::new(
        angular.x, angular.y, angular.z, linear.x, linear.y, linear.z,
    )
}

#[inline]
fn angular<S: Scalar>(x: &Spatial<S>) -> Vector3<S> {
    x.fixed_rows::<3>(0).into_owned()
}

#[inline]
fn linear<S: Scalar>(x: &Spatial<S>) -> Vector3<S> {
    x.fixed_rows::<3>(3).into_owned()
}

/// Motion cross product `v × m = (ω × m_ω, ω × m_v + v_v × m_ω)` (Featherstone eq. 2.31).
#[inline]
fn cross_motion<S: Scalar>(v: &Spatial<S>, m: &Spatial<S>) -> Spatial<S> {
    let (w, vv, mw, mv) = (angular(v), linear(v), angular(m), linear(m));
    spatial(&w.cross(&mw), &(w.cross(&mv) + vv.cross(&mw)))
}

/// Force cross product `v ×* f = (ω × n + v_v × f, ω × f)` (Featherstone eq. 2.32).
#[inline]
fn cross_force<S: Scalar>(v: &Spatial<S>, f: &Spatial<S>) -> Spatial<S> {
    let (w, vv, n, ff) = (angular(v), linear(v), angular(f), linear(f));
    spatial(&(w.cross(&n) + vv.cross(&ff)), &w.cross(&ff))
}

/// `[a]×`.
#[inline]
fn skew<S: Scalar>(a: &Vector3<S>) -> Matrix3<S> {
    let z = S::zero();
    Matrix3::new(z, -a.z, a.y, a.z, z, -a.x, -a.y, a.x, z)
}

/// The pose of link `i`'s frame in its parent's frame at joint value `q`:
/// `pre · motion(q) · post` (as in [`crate::kinematics::forward_kinematics`]).
#[inline]
pub(crate) fn local_pose<S: Scalar, const N: usize>(
    chain: &Chain<S, N>,
    i: usize,
    q: S,
) -> Pose<S> {
    let joint = &chain.joints[i];
    let at_joint = joint.pre.advance(&Pose::identity());
    let moved = match joint.kind {
        JointKind::Revolute => {
            let (s, c) = chain.joint_angle(i, q);
            Pose {
                rotation: joint.axis.rotation(s, c).right_multiply(&at_joint.rotation),
                translation: at_joint.translation,
            }
        }
        JointKind::Prismatic => Pose {
            rotation: at_joint.rotation,
            translation: at_joint.translation
                + at_joint.rotation * joint.axis.unit() * (q + joint.offset),
        },
    };
    joint.post.advance(&moved)
}

/// Joint `i`'s motion subspace in its link's frame: `(ω_s, ω_s × r)` for a
/// revolute joint (`r` the link origin relative to the joint origin), `(0, u)`
/// for a prismatic one. Constant, since `post` is.
#[inline]
pub(crate) fn motion_subspace<S: Scalar, const N: usize>(
    chain: &Chain<S, N>,
    i: usize,
) -> Spatial<S> {
    let joint = &chain.joints[i];
    let u = joint.post.to_destination(&joint.axis.unit());
    match joint.kind {
        JointKind::Revolute => spatial(&u, &u.cross(&joint.post.offset)),
        JointKind::Prismatic => spatial(&Vector3::zeros(), &u),
    }
}

/// The spatial motion transform `X` from parent to child coordinates for a
/// child at pose `(R, p)` in the parent: `ω' = Rᵀ ω`, `v' = Rᵀ (v − p × ω)`
/// (Featherstone eq. 2.24).
#[inline]
fn motion_transform<S: Scalar>(pose: &Pose<S>) -> SMatrix<S, 6, 6> {
    let rt = pose.rotation.transpose();
    let mut x = SMatrix::<S, 6, 6>::zeros();
    x.fixed_view_mut::<3, 3>(0, 0).copy_from(&rt);
    x.fixed_view_mut::<3, 3>(3, 3).copy_from(&rt);
    x.fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&(-(rt * skew(&pose.translation))));
    x
}

/// A link's spatial inertia about its frame origin, `[[I_o, [h]×], [[h]×ᵀ, m 1]]`
/// (Featherstone eq. 2.63 with `h = m c`).
#[inline]
fn rigid_inertia<S: Scalar, const N: usize>(chain: &Chain<S, N>, i: usize) -> SMatrix<S, 6, 6> {
    let link = &chain.links[i];
    let hx = skew(&link.first_moment);
    let mut inertia = SMatrix::<S, 6, 6>::zeros();
    inertia
        .fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&link.inertia);
    inertia.fixed_view_mut::<3, 3>(0, 3).copy_from(&hx);
    inertia
        .fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&hx.transpose());
    inertia
        .fixed_view_mut::<3, 3>(3, 3)
        .copy_from(&(Matrix3::identity() * link.mass));
    inertia
}

/// `q̈ = FD(q, q̇, τ)`: the joint accelerations with `RNE(q, q̇, q̈) = τ`
/// (rigid bodies, armature and gravity; friction is the caller's, as `τ` is
/// the torque net of it).
///
/// Pass 1 (base to tip): `v_i = X_i v_λ + S_i q̇_i`, `c_i = v_i × S_i q̇_i`,
/// `I^A_i = I_i`, `p^A_i = v_i ×* I_i v_i`.
/// Pass 2 (tip to base): `U_i = I^A_i S_i`, `D_i = S_iᵀ U_i + I_a,i`,
/// `u_i = τ_i − S_iᵀ p^A_i`; the parent gets `X_iᵀ (I^A_i − U_i U_iᵀ / D_i) X_i`
/// and `X_iᵀ (p^A_i + I^a_i c_i + U_i u_i / D_i)`.
/// Pass 3 (base to tip), from `a_0 = −g`: `a'_i = X_i a_λ + c_i`,
/// `q̈_i = (u_i − U_iᵀ a'_i) / D_i`, `a_i = a'_i + S_i q̈_i`.
pub fn aba<S: Scalar, const N: usize>(
    chain: &Chain<S, N>,
    q: &SVector<S, N>,
    qd: &SVector<S, N>,
    tau: &SVector<S, N>,
) -> ForwardDynamics<S, N> {
    let zero = Spatial::<S>::zeros();
    let mut transform = [SMatrix::<S, 6, 6>::zeros(); N];
    let mut axis = [zero; N];
    let mut bias = [zero; N];
    let mut inertia = [SMatrix::<S, 6, 6>::zeros(); N];
    let mut force = [zero; N];
    let mut v = zero;
    for i in 0..N {
        transform[i] = motion_transform(&local_pose(chain, i, q[i]));
        axis[i] = motion_subspace(chain, i);
        let joint_velocity = axis[i] * qd[i];
        v = transform[i] * v + joint_velocity;
        bias[i] = cross_motion(&v, &joint_velocity);
        inertia[i] = rigid_inertia(chain, i);
        force[i] = cross_force(&v, &(inertia[i] * v));
    }
    let mut u_vec = [zero; N];
    let mut pivots = [S::zero(); N];
    let mut u = [S::zero(); N];
    for i in (0..N).rev() {
        u_vec[i] = inertia[i] * axis[i];
        pivots[i] = axis[i].dot(&u_vec[i]) + chain.joints[i].armature;
        u[i] = tau[i] - axis[i].dot(&force[i]);
        if i > 0 {
            let inv_d = S::one() / pivots[i];
            let articulated = inertia[i] - u_vec[i] * u_vec[i].transpose() * inv_d;
            let p = force[i] + articulated * bias[i] + u_vec[i] * (u[i] * inv_d);
            let x = &transform[i];
            inertia[i - 1] += x.transpose() * articulated * x;
            force[i - 1] += x.tr_mul(&p);
        }
    }
    let g = chain.gravity_in_base();
    let mut a = spatial(&Vector3::zeros(), &(-g));
    let mut qdd = SVector::<S, N>::zeros();
    for i in 0..N {
        let a_prime = transform[i] * a + bias[i];
        qdd[i] = (u[i] - u_vec[i].dot(&a_prime)) / pivots[i];
        a = a_prime + axis[i] * qdd[i];
    }
    ForwardDynamics { qdd, pivots }
}
