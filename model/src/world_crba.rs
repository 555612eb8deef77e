//! The numeric model's composite-rigid-body algorithm in world axes
//! (Featherstone §6.2 with the composites about the world origin). The
//! generic [`crate::crba`] carries each composite through the chain's
//! placements on any scalar, which is what the symbolic derivation folds
//! best; on `f64` one pass of the compiled kinematics ([`KinematicModel`])
//! gives every joint's world axis and moved frame, each link's inertia
//! (put once, at build time, in its joint's moved frame) goes to world axes
//! about the world origin, the composites are plain sums, and
//! `B_jk = S_jᵀ (I^c_k S_k)` is a dot product of 6-vectors.

use nalgebra::{SMatrix, SVector, Vector3};

use crate::chain::{Chain, Rotation};
use crate::crba::Inertia;
use crate::kinematic_model::KinematicModel;
use crate::spec::JointKind;

/// The constant inertial data of an `N`-joint chain, compiled once.
#[derive(Clone, Debug, PartialEq)]
pub struct CompositeModel<const N: usize> {
    /// Link `i`'s inertia about joint `i`'s moved-frame origin, in its axes.
    links: [Inertia<f64>; N],
    /// Each joint's drive armature, added to `B`'s diagonal.
    armature: [f64; N],
}

impl<const N: usize> CompositeModel<N> {
    /// Put every link's inertia in its joint's moved frame (the placement
    /// `post` between them is constant).
    pub fn new(chain: &Chain<f64, N>) -> Self {
        CompositeModel {
            links: std::array::from_fn(|i| {
                Inertia::of_link(&chain.links[i]).to_source(&chain.joints[i].post)
            }),
            armature: chain.joints.map(|j| j.armature),
        }
    }

    /// `B(q)`, equal to [`crate::crba::mass_matrix`] on the chain
    /// `kinematic` was compiled from.
    pub fn mass_matrix(
        &self,
        kinematic: &KinematicModel<N>,
        q: &SVector<f64, N>,
    ) -> SMatrix<f64, N, N> {
        let zero = Vector3::zeros();
        // Forward: each link's inertia about the world origin in world axes,
        // and each joint's motion S_k = (ω, v) at the origin (v = p × z for
        // a rotation about the axis through p).
        let mut world = [Inertia::zero(); N];
        let mut motion = [(zero, zero); N];
        let kinds = kinematic.kinds();
        kinematic.sweep(q, |i, z, moved| {
            world[i] = self.links[i]
                .rotated(&Rotation::Matrix(moved.rotation))
                .shifted(&moved.translation);
            motion[i] = match kinds[i] {
                JointKind::Revolute => (z, moved.translation.cross(&z)),
                JointKind::Prismatic => (zero, z),
            };
        });
        // Backward: I^c_k = Σ_{l ≥ k} I_l, F_k = I^c_k S_k = (L, H), and
        // B_jk = S_jᵀ F_k = ω_j · H + v_j · L for j ≤ k (eq. 6.16).
        let mut b = SMatrix::<f64, N, N>::zeros();
        let mut composite = Inertia::zero();
        for k in (0..N).rev() {
            composite = composite.add(&world[k]);
            let (omega_k, v_k) = &motion[k];
            let (l, h) = composite.momentum(omega_k, v_k);
            for (j, (omega_j, v_j)) in motion.iter().enumerate().take(k + 1) {
                let b_jk = omega_j.dot(&h) + v_j.dot(&l);
                b[(j, k)] = b_jk;
                b[(k, j)] = b_jk;
            }
            b[(k, k)] += self.armature[k];
        }
        b
    }
}
