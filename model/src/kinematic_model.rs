//! The numeric model's kinematics with what does not depend on `q` compiled
//! once (the "model" of a model/data split): the constant placement between
//! two joint motions — `post_i · pre_{i+1}`, with the base before the first
//! and the tool after the last — is one rigid transform, stored with its
//! rotation classified, because the DH and URDF rotations of real arms are
//! mostly signed permutations (`α ∈ {0, ±π/2}`), which cost no
//! multiplication. Same algorithm as [`crate::kinematics::forward_kinematics`]
//! (`T_E = T_base · Π (pre_k · M_k(q_k) · post_k) · T_tool`), specialised to
//! `f64`; the generic one stays the symbolic derivation's.

use nalgebra::{Matrix3, Matrix4, SMatrix, SVector, Vector3};
use symdyn_core::math::sin_cos_array;

use crate::chain::{Chain, JointAxis, Pose};
use crate::spec::JointKind;

/// A constant rotation `C`, by what `R C` costs (the local-frame CRBA
/// classifies `Cᵀ` with it, whose columns are the rows `C v` reads).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum ConstRotation {
    /// `C = 1`.
    Identity,
    /// Column `j` of `C` is `sign[j]` times unit vector `from[j]`, so column
    /// `j` of `R C` is `sign[j]` times column `from[j]` of `R`.
    SignedPermutation { from: [usize; 3], sign: [f64; 3] },
    /// Any other rotation.
    General(Matrix3<f64>),
}

impl ConstRotation {
    pub(crate) fn classify(c: &Matrix3<f64>) -> Self {
        if *c == Matrix3::identity() {
            return ConstRotation::Identity;
        }
        let mut from = [0; 3];
        let mut sign = [0.0; 3];
        for j in 0..3 {
            let column = c.column(j);
            let unit = (0..3).find(|&k| column[k].abs() == 1.0);
            let zeros = (0..3).filter(|&k| column[k] == 0.0).count();
            match unit {
                Some(k) if zeros == 2 => {
                    from[j] = k;
                    sign[j] = column[k];
                }
                _ => return ConstRotation::General(*c),
            }
        }
        ConstRotation::SignedPermutation { from, sign }
    }

    /// `R C`.
    #[inline]
    fn right_multiply(&self, r: &Matrix3<f64>) -> Matrix3<f64> {
        match self {
            ConstRotation::Identity => *r,
            ConstRotation::SignedPermutation { from, sign } => Matrix3::from_columns(&[
                r.column(from[0]) * sign[0],
                r.column(from[1]) * sign[1],
                r.column(from[2]) * sign[2],
            ]),
            ConstRotation::General(c) => r * c,
        }
    }
}

/// A constant rigid transform `(C, t)`, applied on the right of a pose.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ConstTransform {
    rotation: ConstRotation,
    /// `t`, with `nonzero` its non-zero components (a DH offset has at most two).
    translation: Vector3<f64>,
    nonzero: [usize; 3],
    count: usize,
}

impl ConstTransform {
    fn new(pose: &Pose<f64>) -> Self {
        let mut nonzero = [0; 3];
        let mut count = 0;
        for k in 0..3 {
            if pose.translation[k] != 0.0 {
                nonzero[count] = k;
                count += 1;
            }
        }
        ConstTransform {
            rotation: ConstRotation::classify(&pose.rotation),
            translation: pose.translation,
            nonzero,
            count,
        }
    }

    /// `(R, p) · (C, t) = (R C, p + R t)`.
    #[inline]
    fn apply(&self, pose: &Pose<f64>) -> Pose<f64> {
        let mut translation = pose.translation;
        for &k in &self.nonzero[..self.count] {
            translation += pose.rotation.column(k) * self.translation[k];
        }
        Pose {
            rotation: self.rotation.right_multiply(&pose.rotation),
            translation,
        }
    }
}

/// The joint frames at one configuration: what the Jacobian needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointFrames<const N: usize> {
    /// World origin of joint `i`'s frame (a point on its axis).
    pub origins: [Vector3<f64>; N],
    /// World unit axis `z_i` of joint `i`.
    pub axes: [Vector3<f64>; N],
    /// World pose of the end effector.
    pub end_effector: Pose<f64>,
}

/// The constant part of an `N`-joint chain's kinematics, compiled once.
#[derive(Clone, Debug, PartialEq)]
pub struct KinematicModel<const N: usize> {
    /// `before[i]`: link frame `i − 1` (the world for `i = 0`) → joint `i`'s frame.
    before: [ConstTransform; N],
    /// Link frame `N − 1` → end effector.
    after: ConstTransform,
    kinds: [JointKind; N],
    axes: [JointAxis<f64>; N],
    offsets: [f64; N],
}

impl<const N: usize> KinematicModel<N> {
    /// Compile the chain's constant placements.
    pub fn new(chain: &Chain<f64, N>) -> Self {
        let identity = Pose::identity();
        let before = std::array::from_fn(|i| {
            let previous = if i == 0 {
                chain.base
            } else {
                chain.joints[i - 1].post.advance(&identity)
            };
            ConstTransform::new(&chain.joints[i].pre.advance(&previous))
        });
        let last = chain.joints[N - 1].post.advance(&identity);
        KinematicModel {
            before,
            after: ConstTransform::new(&last.compose(&chain.tool)),
            kinds: chain.joints.map(|j| j.kind),
            axes: chain.joints.map(|j| j.axis),
            offsets: chain.joints.map(|j| j.offset),
        }
    }

    /// `z_i = R u` at joint `i`'s frame: a signed column of `R` for a principal axis.
    #[inline]
    fn world_axis(&self, i: usize, rotation: &Matrix3<f64>) -> Vector3<f64> {
        match self.axes[i] {
            JointAxis::Principal { axis, negative } => {
                let z = rotation.column(axis as usize).into_owned();
                if negative { -z } else { z }
            }
            JointAxis::General(u) => rotation * u,
        }
    }

    /// One pass base to tip; `visit(i, z_i, moved_i)` sees every joint's
    /// world axis and its moved frame (the joint frame after the joint's
    /// motion, whose origin is on the axis).
    #[inline]
    fn sweep(
        &self,
        q: &SVector<f64, N>,
        mut visit: impl FnMut(usize, Vector3<f64>, &Pose<f64>),
    ) -> Pose<f64> {
        let values: [f64; N] = std::array::from_fn(|i| q[i] + self.offsets[i]);
        // Every angle's sine and cosine in one vectorised call (a prismatic
        // joint's lane is computed and not read).
        let (sin, cos) = sin_cos_array(values);
        let mut pose = Pose::identity();
        for i in 0..N {
            pose = self.before[i].apply(&pose);
            let z = self.world_axis(i, &pose.rotation);
            let value = values[i];
            match self.kinds[i] {
                JointKind::Revolute => {
                    let rotation = self.axes[i].rotation(sin[i], cos[i]);
                    pose.rotation = rotation.right_multiply(&pose.rotation);
                }
                JointKind::Prismatic => pose.translation += z * value,
            }
            visit(i, z, &pose);
        }
        self.after.apply(&pose)
    }

    /// The end-effector pose `T_E(q)`.
    pub fn end_effector(&self, q: &SVector<f64, N>) -> Pose<f64> {
        self.sweep(q, |_, _, _| {})
    }

    /// `T_E(q)` as a homogeneous matrix.
    pub fn fkine(&self, q: &SVector<f64, N>) -> Matrix4<f64> {
        self.end_effector(q).to_homogeneous()
    }

    /// Every joint's world axis and origin and the end-effector pose.
    pub fn joint_frames(&self, q: &SVector<f64, N>) -> JointFrames<N> {
        let mut origins = [Vector3::zeros(); N];
        let mut axes = [Vector3::zeros(); N];
        let end_effector = self.sweep(q, |i, z, moved| {
            axes[i] = z;
            origins[i] = moved.translation;
        });
        JointFrames {
            origins,
            axes,
            end_effector,
        }
    }

    /// The end effector's geometric Jacobian (world axes, rows `[v; ω]`):
    /// column `j` is `[z_j × (p_E − p_j); z_j]` (revolute) or `[z_j; 0]`
    /// (prismatic) (Siciliano eq. 3.30), as [`crate::jacobian::jacobian`].
    pub fn jacobian(&self, q: &SVector<f64, N>) -> SMatrix<f64, 6, N> {
        let frames = self.joint_frames(q);
        let p_e = frames.end_effector.translation;
        let mut jac = SMatrix::<f64, 6, N>::zeros();
        for j in 0..N {
            let z = frames.axes[j];
            match self.kinds[j] {
                JointKind::Revolute => {
                    let v = z.cross(&(p_e - frames.origins[j]));
                    jac.fixed_view_mut::<3, 1>(0, j).copy_from(&v);
                    jac.fixed_view_mut::<3, 1>(3, j).copy_from(&z);
                }
                JointKind::Prismatic => jac.fixed_view_mut::<3, 1>(0, j).copy_from(&z),
            }
        }
        jac
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `R C` by the classified form equals the matrix product, for a
    /// signed permutation (a quarter turn about x then z) and a general rotation.
    #[test]
    fn classified_rotation_multiplies_as_the_matrix() {
        let r = nalgebra::Rotation3::from_euler_angles(0.3, -1.1, 2.0).into_inner();
        let quarter_x = Matrix3::new(1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0);
        let quarter_z = Matrix3::new(0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0);
        let general = nalgebra::Rotation3::from_euler_angles(0.2, 0.0, 0.0).into_inner();
        for (c, permutation) in [(quarter_x * quarter_z, true), (general, false)] {
            let classified = ConstRotation::classify(&c);
            assert_eq!(
                matches!(classified, ConstRotation::SignedPermutation { .. }),
                permutation
            );
            assert!((classified.right_multiply(&r) - r * c).abs().max() < 1e-15);
        }
        assert_eq!(
            ConstRotation::classify(&Matrix3::identity()),
            ConstRotation::Identity
        );
    }
}
