//! Spatial helpers the dynamics recursions share (Featherstone §2, §6.2),
//! generic over the scalar so that they run on `f64` and on symbolic
//! expressions alike.

use core::ops::Neg;
use nalgebra::{ClosedAddAssign, ClosedMulAssign, ClosedSubAssign, Matrix3, Scalar, Vector3};
use num_traits::Zero;

use crate::joint::JointKind;

/// The operations the helpers need of a scalar (`f64`, a symbolic
/// expression).
pub trait Field:
    Scalar + Copy + Zero + ClosedAddAssign + ClosedSubAssign + ClosedMulAssign + Neg<Output = Self>
{
}

impl<T> Field for T where
    T: Scalar + Copy + Zero + ClosedAddAssign + ClosedSubAssign + ClosedMulAssign + Neg<Output = T>
{
}

/// The skew-symmetric `[v]×` with `[v]× w = v × w`.
#[must_use]
pub fn skew<T: Field>(v: &Vector3<T>) -> Matrix3<T> {
    let o = T::zero();
    Matrix3::new(o, -v.z, v.y, v.z, o, -v.x, -v.y, v.x, o)
}

/// Joint `i`'s motion subspace about the world origin, `S = (ω, v)`: a
/// revolute joint with axis `z` through `p` moves as `(z, p × z)`, a
/// prismatic one as `(0, z)` (Featherstone table 4.1, in world axes).
#[must_use]
pub fn motion_axis<T: Field>(
    kind: JointKind,
    z: &Vector3<T>,
    p: &Vector3<T>,
) -> (Vector3<T>, Vector3<T>) {
    match kind {
        JointKind::Revolute => (*z, p.cross(z)),
        JointKind::Prismatic => (Vector3::zeros(), *z),
    }
}

/// First moment and rotational inertia about a point at `−p` of a body with
/// mass `m`, first moment `h` and inertia `I` about its origin (same axes),
/// by the parallel-axis theorem in outer-product form
/// (`[a]×[b]× = b aᵀ − aᵀb 1`, so no 3×3 products):
/// `h' = h + m p`, `I' = I + (2 hᵀp + m pᵀp) 1 − p (h + m p)ᵀ − h pᵀ`.
#[must_use]
pub fn parallel_axis_shift<T: Field>(
    m: T,
    h: &Vector3<T>,
    i: &Matrix3<T>,
    p: &Vector3<T>,
) -> (Vector3<T>, Matrix3<T>) {
    let hp = h.dot(p);
    let diagonal = hp + hp + p.dot(p) * m;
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
