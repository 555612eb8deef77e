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
/// The correction is symmetric, so `I'` is the upper triangle of `I`
/// corrected and mirrored (`I` is taken as symmetric).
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
    let i_shifted = symmetric_from_upper(|r, c| {
        let corrected = i[(r, c)] - (p[r] * h_shifted[c] + h[r] * p[c]);
        if r == c {
            corrected + diagonal
        } else {
            corrected
        }
    });
    (h_shifted, i_shifted)
}

/// First moment and rotational inertia about the origin of a body of mass
/// `m` with its centre of mass at `c` and inertia `I_c` about it (same
/// axes): `h = m c`, `I = I_c + m [c]×ᵀ[c]× = I_c + (hᵀc) 1 − h cᵀ`. From
/// the centre of mass the shift is one outer product (`h cᵀ = m c cᵀ` is
/// symmetric), against [`parallel_axis_shift`]'s two from another point.
#[must_use]
pub fn centroidal_to_origin<T: Field>(
    m: T,
    c: &Vector3<T>,
    i_c: &Matrix3<T>,
) -> (Vector3<T>, Matrix3<T>) {
    let h = c * m;
    let hc = h.dot(c);
    let i = symmetric_from_upper(|r, k| {
        let corrected = i_c[(r, k)] - h[r] * c[k];
        if r == k { corrected + hc } else { corrected }
    });
    (h, i)
}

/// `R I Rᵀ` of a symmetric `I`: `M = R I`, then the upper triangle of
/// `M Rᵀ` mirrored (45 multiplications instead of 54, and the result is
/// exactly symmetric, which the callers' symmetric shortcuts rely on).
#[must_use]
pub fn rotate_symmetric<T: Field>(r: &Matrix3<T>, i: &Matrix3<T>) -> Matrix3<T> {
    let row_dot = |a: &Matrix3<T>, x: usize, b: &Matrix3<T>, y: usize| {
        a[(x, 0)] * b[(y, 0)] + a[(x, 1)] * b[(y, 1)] + a[(x, 2)] * b[(y, 2)]
    };
    // I is symmetric, so (R I)_ab = R_a · I_b (row by row).
    let mut m = Matrix3::zeros();
    for a in 0..3 {
        for b in 0..3 {
            m[(a, b)] = row_dot(r, a, i, b);
        }
    }
    symmetric_from_upper(|a, b| row_dot(&m, a, r, b))
}

/// `[ω]× I − I [ω]×` of a symmetric `I`: with `M = [ω]× I`, `I [ω]× = −Mᵀ`,
/// so the commutator is the symmetric `M + Mᵀ` (18 multiplications instead
/// of 54).
#[must_use]
pub fn skew_commutator<T: Field>(omega: &Vector3<T>, i: &Matrix3<T>) -> Matrix3<T> {
    let m = Matrix3::from_columns(&[
        omega.cross(&i.column(0).into_owned()),
        omega.cross(&i.column(1).into_owned()),
        omega.cross(&i.column(2).into_owned()),
    ]);
    symmetric_from_upper(|r, c| m[(r, c)] + m[(c, r)])
}

/// The symmetric matrix whose entry `(r, c)`, `r ≤ c`, is `upper(r, c)`.
fn symmetric_from_upper<T: Field>(mut upper: impl FnMut(usize, usize) -> T) -> Matrix3<T> {
    let mut s = Matrix3::zeros();
    for r in 0..3 {
        for c in r..3 {
            let v = upper(r, c);
            s[(r, c)] = v;
            s[(c, r)] = v;
        }
    }
    s
}
