//! Gravity torques `g(q)` from composite first moments: at rest the only
//! acceleration is gravity's, the same at every point, so the wrench the
//! bodies `k ≥ i` put on joint `i` is `(M_i a, h^C_i × a)` — their mass and
//! first moment about the joint's origin times the apparent acceleration
//! `a = −g` in the joint's axes. Two independent passes instead of the
//! Newton–Euler recursion's forward-then-backward one: `a` turned from the
//! base outwards, `(M, h^C)` carried from the tip inwards
//! (`h^C_parent = R h^C + M p` for a frame at `p`), and `τ_i = uᵀ (h^C_i × a_i)`
//! (revolute) or `uᵀ M_i a_i` (prismatic). Equal to `RNE(q, 0, 0)` with
//! gravity (Siciliano eq. 7.82 at `q̇ = q̈ = 0`), in about half its operations.

use nalgebra::{SVector, Vector3};

use crate::chain::{Chain, Motion};
use crate::scalar::Scalar;

/// `g(q)`, the joint torques that hold the arm still against gravity.
pub fn gravity_torques<S: Scalar, const N: usize>(
    chain: &Chain<S, N>,
    q: &SVector<S, N>,
) -> SVector<S, N> {
    // Each joint's motion, moved frame → joint frame.
    let motion: [Motion<S>; N] = std::array::from_fn(|i| Motion::of(chain, i, q[i]));
    // Forward: the apparent acceleration `a = −g` in each moved frame.
    let mut a_moved = [Vector3::<S>::zeros(); N];
    let mut a = -chain.gravity_in_base();
    for (i, joint) in chain.joints.iter().enumerate() {
        let at_joint = joint.pre.to_destination(&a);
        a_moved[i] = match &motion[i] {
            Motion::Rotate(r) => r.apply_transpose(&at_joint),
            Motion::Slide(_) => at_joint,
        };
        a = joint.post.to_destination(&a_moved[i]);
    }
    // Backward: mass and first moment of the bodies k ≥ i about each origin.
    let mut g = SVector::<S, N>::zeros();
    let mut mass = S::zero();
    let mut moment = Vector3::<S>::zeros();
    for i in (0..N).rev() {
        let joint = &chain.joints[i];
        let link = &chain.links[i];
        mass += link.mass;
        moment += link.first_moment;
        // About the moved origin: a point at `c` in the link frame is at
        // `source_offset + R c` there.
        moment = joint.post.to_source(&moment) + joint.post.source_offset * mass;
        let u = joint.axis.unit();
        g[i] = match &motion[i] {
            Motion::Rotate(r) => {
                let torque = u.dot(&moment.cross(&a_moved[i]));
                moment = r.apply(&moment);
                torque
            }
            Motion::Slide(delta) => {
                let force = u.dot(&a_moved[i]) * mass;
                moment += delta * mass;
                force
            }
        };
        moment = joint.pre.to_source(&moment) + joint.pre.source_offset * mass;
    }
    g
}
