//! The kinds of joint.

/// A revolute joint rotates about its axis, a prismatic one slides along it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum JointKind {
    /// The joint variable is an angle (DH: added to `theta`).
    Revolute,
    /// The joint variable is a length (DH: added to `d`).
    Prismatic,
}
