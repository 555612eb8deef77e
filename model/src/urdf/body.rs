//! Inertial data of a rigid body in some frame, and the union of two bodies
//! (the parallel-axis theorem): what merging a link into another does.

use nalgebra::{Matrix3, Vector3};

use super::origins::Rotation;
use crate::spec::{Link, Transform};

/// Mass, centre of mass and inertia about the centre of mass, all in one frame.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Body {
    pub mass: f64,
    pub com: Vector3<f64>,
    pub inertia: Matrix3<f64>,
}

impl Body {
    /// A URDF `<inertial>` in its link's frame (a missing one is zero), its
    /// origin rotated by `rotation` when a quaternion gives it (see [`pose`]).
    pub fn from_urdf(inertial: &urdf_rs::Inertial, rotation: Option<&Rotation>) -> Self {
        let origin = pose(&inertial.origin, rotation);
        let r = matrix(&origin);
        let i = &inertial.inertia;
        let local = Matrix3::new(
            i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
        );
        Body {
            mass: inertial.mass.value,
            com: Vector3::from(origin.translation),
            inertia: r * local * r.transpose(),
        }
    }

    /// This body seen from a frame in which its own frame has pose `t`.
    pub fn moved(&self, t: &Transform) -> Body {
        let r = matrix(t);
        Body {
            mass: self.mass,
            com: r * self.com + Vector3::from(t.translation),
            inertia: r * self.inertia * r.transpose(),
        }
    }

    /// The union of two bodies: Steiner's theorem about the joint centre of
    /// mass, `I = Σ I_k + m_k (|d_k|² 1 − d_k d_kᵀ)` (Siciliano eq. 7.21).
    pub fn merged(&self, other: &Body) -> Body {
        let mass = self.mass + other.mass;
        if mass == 0.0 {
            return Body {
                mass,
                com: self.com,
                inertia: self.inertia + other.inertia,
            };
        }
        let com = (self.com * self.mass + other.com * other.mass) / mass;
        let shift = |b: &Body| {
            let d = b.com - com;
            (Matrix3::identity() * d.dot(&d) - d * d.transpose()) * b.mass
        };
        Body {
            mass,
            com,
            inertia: self.inertia + shift(self) + other.inertia + shift(other),
        }
    }

    /// As the spec's link data.
    pub fn link(&self) -> Link {
        Link {
            mass: self.mass,
            com: self.com.into(),
            inertia: std::array::from_fn(|r| std::array::from_fn(|c| self.inertia[(r, c)])),
        }
    }
}

/// A URDF `<origin>` as a transform: its rotation the one read from its
/// `quat_xyzw` when it has one (urdf-rs's `rpy` for it is inexact near a
/// pitch of ±90°), else its `rpy`.
pub(crate) fn pose(p: &urdf_rs::Pose, rotation: Option<&Rotation>) -> Transform {
    match rotation {
        Some(&rotation) => Transform {
            rotation,
            translation: p.xyz.0,
        },
        None => Transform::from_rpy(p.rpy.0, p.xyz.0),
    }
}

fn matrix(t: &Transform) -> Matrix3<f64> {
    Matrix3::from_fn(|r, c| t.rotation[r][c])
}
