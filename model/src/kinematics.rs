//! Forward kinematics: the world pose of every link frame and of the end
//! effector, `T_i = T_base · Π_k (pre_k · M_k(q_k) · post_k)`, `T_E = T_N · T_tool`.

use nalgebra::{SVector, Vector3};
use symdyn_core::spatial::motion_axis;

use crate::chain::{Chain, Pose};
use crate::scalar::Scalar;
use crate::spec::JointKind;

/// Every frame of the chain at one configuration, in world coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct Kinematics<S: Scalar, const N: usize> {
    /// Pose of link frame `i`.
    pub links: [Pose<S>; N],
    /// Origin of joint `i`'s frame (a point on its axis).
    pub joint_origins: [Vector3<S>; N],
    /// Unit axis `z_i` of joint `i`.
    pub joint_axes: [Vector3<S>; N],
    /// Pose of the end effector.
    pub end_effector: Pose<S>,
}

/// Forward kinematics of all frames.
pub fn forward_kinematics<S: Scalar, const N: usize>(
    chain: &Chain<S, N>,
    q: &SVector<S, N>,
) -> Kinematics<S, N> {
    let mut pose = chain.base;
    let mut links = [Pose::identity(); N];
    let mut joint_origins = [Vector3::zeros(); N];
    let mut joint_axes = [Vector3::zeros(); N];
    let mut last_moved = chain.base;
    for i in 0..N {
        let (at_joint, z, moved) = move_joint(chain, i, q, &pose);
        joint_origins[i] = at_joint.translation;
        joint_axes[i] = z;
        pose = chain.joints[i].post.advance(&moved);
        links[i] = pose;
        last_moved = moved;
    }
    let end_effector = last_moved.compose(&tip(chain));
    Kinematics {
        links,
        joint_origins,
        joint_axes,
        end_effector,
    }
}

/// Joint `i` from the pose of the frame its placement `pre` starts at:
/// the joint's frame, its unit axis in world axes, and the frame moved by
/// `q_i` (before the placement `post`).
fn move_joint<S: Scalar, const N: usize>(
    chain: &Chain<S, N>,
    i: usize,
    q: &SVector<S, N>,
    pose: &Pose<S>,
) -> (Pose<S>, Vector3<S>, Pose<S>) {
    let joint = &chain.joints[i];
    let at_joint = joint.pre.advance(pose);
    let z = at_joint.rotation * joint.axis.unit();
    let moved = match joint.kind {
        JointKind::Revolute => {
            let (s, c) = chain.joint_angle(i, q[i]);
            Pose {
                rotation: joint.axis.rotation(s, c).right_multiply(&at_joint.rotation),
                translation: at_joint.translation,
            }
        }
        JointKind::Prismatic => Pose {
            rotation: at_joint.rotation,
            translation: at_joint.translation + z * (q[i] + joint.offset),
        },
    };
    (at_joint, z, moved)
}

/// The last placement and the tool as one constant transform: one product
/// instead of two on the end effector's path.
fn tip<S: Scalar, const N: usize>(chain: &Chain<S, N>) -> Pose<S> {
    match chain.joints.last() {
        Some(last) => last.post.advance(&Pose::identity()).compose(&chain.tool),
        None => chain.tool,
    }
}

/// The end-effector pose with the chain cut into runs of two adjacent
/// joints (the last run three when `N` is odd), each run by the frames'
/// recursion from its own first frame, the runs' poses then multiplied as
/// a balanced tree: `T_E = ((T_12 T_34) T_56)` for six joints. Every
/// operation of [`forward_kinematics`]'s product waits for the joint
/// before it; here the runs proceed side by side and the dependent chain
/// two or three joints and `⌈log₂(N/2)⌉` products long, at the price of
/// those products being general 3×3 ones (on a general arm about 6 % more
/// operations; on an arm with quarter-turn twists, whose recursion is
/// mostly sign flips, 15–50 % more).
pub fn end_effector_in_runs<S: Scalar, const N: usize>(
    chain: &Chain<S, N>,
    q: &SVector<S, N>,
) -> Pose<S> {
    let runs = (N / 2).max(1);
    let mut poses: Vec<Pose<S>> = (0..runs)
        .map(|k| {
            let mut pose = if k == 0 { chain.base } else { Pose::identity() };
            let mut last_moved = pose;
            for i in k * N / runs..(k + 1) * N / runs {
                last_moved = move_joint(chain, i, q, &pose).2;
                pose = chain.joints[i].post.advance(&last_moved);
            }
            if k + 1 == runs {
                last_moved.compose(&tip(chain))
            } else {
                pose
            }
        })
        .collect();
    while poses.len() > 1 {
        poses = poses
            .chunks(2)
            .map(|p| match p {
                [a, b] => a.compose(b),
                _ => p[0],
            })
            .collect();
    }
    poses[0]
}

/// The end-effector pose `T_E(q)`.
pub fn end_effector<S: Scalar, const N: usize>(chain: &Chain<S, N>, q: &SVector<S, N>) -> Pose<S> {
    forward_kinematics(chain, q).end_effector
}

impl<S: Scalar, const N: usize> Kinematics<S, N> {
    /// Every joint's spatial motion axis about the world origin, `(ω, v)`:
    /// `(z_i, p_i × z_i)` (revolute) or `(0, z_i)` (prismatic) (Featherstone §4.4),
    /// by [`symdyn_core::spatial::motion_axis`].
    pub fn motion_axes(&self, chain: &Chain<S, N>) -> [(Vector3<S>, Vector3<S>); N] {
        std::array::from_fn(|i| {
            motion_axis(
                chain.joints[i].kind,
                &self.joint_axes[i],
                &self.joint_origins[i],
            )
        })
    }

    /// World position of link `i`'s centre of mass, `p_i + R_i h / m`; a
    /// massless link's centre is taken at its frame origin.
    pub fn com(&self, chain: &Chain<S, N>, i: usize) -> Vector3<S> {
        let link = &chain.links[i];
        let pose = &self.links[i];
        let r_c = if link.mass == S::zero() {
            Vector3::zeros()
        } else {
            link.first_moment / link.mass
        };
        pose.translation + pose.rotation * r_c
    }
}
