//! Composite-rigid-body algorithm for the joint-space inertia matrix `B(q)`
//! (Featherstone §6.2), every quantity in the frames the Newton–Euler
//! recursion uses (`rne.rs`): a composite inertia is carried from link to
//! link through the chain's placements, whose rotations are axial where the
//! description allows, so that a constant twist costs a few products and a
//! joint angle a few more, instead of a world-frame `R I Rᵀ` per link.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use symdyn_core::spatial::parallel_axis_shift;

use crate::chain::{Axis, Chain, ChainLink, Motion, Placement, Rotation};
use crate::scalar::Scalar;
use crate::spec::JointKind;

/// The inertia of a rigid body (or a composite of bodies) about a frame's
/// origin, in that frame's axes: mass `m`, first moment `h = m c`, and the
/// rotational inertia `I` about the origin (symmetric).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Inertia<S: Scalar> {
    pub(crate) m: S,
    pub(crate) h: Vector3<S>,
    pub(crate) i: Matrix3<S>,
}

impl<S: Scalar> Inertia<S> {
    pub(crate) fn of_link(link: &ChainLink<S>) -> Self {
        Inertia {
            m: link.mass,
            h: link.first_moment,
            i: link.inertia,
        }
    }

    pub(crate) fn add(&self, other: &Inertia<S>) -> Self {
        Inertia {
            m: self.m + other.m,
            h: self.h + other.h,
            i: self.i + other.i,
        }
    }

    /// The same body about the origin of a frame in which this frame's
    /// origin sits at `p` (same axes): the parallel-axis theorem.
    pub(crate) fn shifted(&self, p: &Vector3<S>) -> Self {
        let (h, i) = parallel_axis_shift(self.m, &self.h, &self.i, p);
        Inertia { m: self.m, h, i }
    }

    /// The same body in axes rotated by `R` (a vector `v` of this frame is
    /// `R v` in the new one): `h' = R h`, `I' = R I Rᵀ`.
    fn rotated(&self, r: &Rotation<S>) -> Self {
        let i = match *r {
            Rotation::Axial { axis, sin, cos } => {
                let (a, b) = match axis {
                    Axis::X => (1, 2),
                    Axis::Y => (2, 0),
                    Axis::Z => (0, 1),
                };
                rotate_in_plane(&self.i, a, b, sin, cos)
            }
            Rotation::Matrix(m) => {
                let mi = m * self.i;
                let mut out = Matrix3::zeros();
                for r in 0..3 {
                    for c in r..3 {
                        out[(r, c)] = mi.row(r).dot(&m.row(c));
                        out[(c, r)] = out[(r, c)];
                    }
                }
                out
            }
        };
        Inertia {
            m: self.m,
            h: r.apply(&self.h),
            i,
        }
    }

    /// This body (given about the destination origin, in destination axes)
    /// about the source origin in source axes: shift by the placement's
    /// offset and undo its rotations, last first; the shift before the
    /// rotations or after them, whichever offset has more zeros.
    pub(crate) fn to_source(self, placement: &Placement<S>) -> Self {
        let rotate = |inertia: Self| {
            placement.rotations[..placement.count]
                .iter()
                .rev()
                .fold(inertia, |inertia, r| inertia.rotated(r))
        };
        let shift = |inertia: Self, p: &Vector3<S>| {
            if *p == Vector3::zeros() {
                inertia
            } else {
                inertia.shifted(p)
            }
        };
        if placement.source_is_sparser() {
            shift(rotate(self), &placement.source_offset)
        } else {
            rotate(shift(self, &placement.offset))
        }
    }

    /// The momentum `(L, H)` of this body moving with the spatial velocity
    /// `(ω, v)` of the frame origin: `L = m v + ω × h`, `H = I ω + h × v`.
    fn momentum(&self, omega: &Vector3<S>, v: &Vector3<S>) -> (Vector3<S>, Vector3<S>) {
        (
            v * self.m + omega.cross(&self.h),
            self.i * omega + self.h.cross(v),
        )
    }
}

/// `R A Rᵀ` for symmetric `A` and the rotation by `(s, c)` in the plane of
/// axes `a, b` (`R e_a = c e_a + s e_b`): only the entries in that plane
/// and the two coupling it to the third axis change.
fn rotate_in_plane<S: Scalar>(m: &Matrix3<S>, a: usize, b: usize, s: S, c: S) -> Matrix3<S> {
    let k = 3 - a - b;
    let (aa, bb, ab) = (m[(a, a)], m[(b, b)], m[(a, b)]);
    // X = A Rᵀ in the plane, then R X.
    let (x_aa, x_ab) = (aa * c - ab * s, aa * s + ab * c);
    let (x_ba, x_bb) = (ab * c - bb * s, ab * s + bb * c);
    let mut out = *m;
    out[(a, a)] = x_aa * c - x_ba * s;
    out[(b, b)] = x_ab * s + x_bb * c;
    out[(a, b)] = x_ab * c - x_bb * s;
    out[(b, a)] = out[(a, b)];
    let (ak, bk) = (m[(a, k)], m[(b, k)]);
    out[(a, k)] = ak * c - bk * s;
    out[(b, k)] = ak * s + bk * c;
    out[(k, a)] = out[(a, k)];
    out[(k, b)] = out[(b, k)];
    out
}

/// A wrench `(f, n)` given in a placement's destination frame (moment about
/// its origin) in the source frame: `f' = R f`, `n' = R (n + o × f)`.
fn wrench_to_source<S: Scalar>(
    placement: &Placement<S>,
    (f, n): (Vector3<S>, Vector3<S>),
) -> (Vector3<S>, Vector3<S>) {
    let f_source = placement.to_source(&f);
    (f_source, placement.moment_to_source(&n, &f, &f_source))
}

/// `B(q)`: `B_kk = S_kᵀ I^c_k S_k` and `B_jk = S_jᵀ X_{j←k}ᵀ (I^c_k S_k)` for
/// `j < k` (Featherstone eq. 6.16), plus the armature on the diagonal.
///
/// Backward, tip to base: the composite `I^c_k` of links `k..N` in link
/// frame `k` is carried into joint `k`'s moved frame (through `post`), where
/// the joint's motion is the axis `u` at the origin, `S_k = (u, 0)`
/// (revolute) or `(0, u)` (prismatic); its momentum `F = I^c_k S_k` is the
/// column's wrench, carried down the chain joint by joint (motion, `pre`,
/// the parent's `post`) and projected on each joint's axis. The composite
/// goes on to the parent's link frame through the joint's motion and `pre`.
pub fn mass_matrix<S: Scalar, const N: usize>(
    chain: &Chain<S, N>,
    q: &SVector<S, N>,
) -> SMatrix<S, N, N> {
    let zero = Vector3::<S>::zeros();
    // The joint motion of each joint, moved frame → joint frame.
    let motion: [Motion<S>; N] = std::array::from_fn(|k| Motion::of(chain, k, q[k]));
    let mut b = SMatrix::<S, N, N>::zeros();
    let mut child: Option<Inertia<S>> = None;
    for k in (0..N).rev() {
        let joint = &chain.joints[k];
        let link = Inertia::of_link(&chain.links[k]);
        let composite = child.map_or(link, |c| link.add(&c));
        let at_joint = composite.to_source(&joint.post);
        let u = joint.axis.unit();
        let (omega, v) = match joint.kind {
            JointKind::Revolute => (u, zero),
            JointKind::Prismatic => (zero, u),
        };
        let mut wrench = at_joint.momentum(&omega, &v);
        b[(k, k)] = project(joint.kind, &u, &wrench) + joint.armature;
        for j in (0..k).rev() {
            let inner = &chain.joints[j + 1];
            wrench = motion[j + 1].wrench_to_source(wrench);
            wrench = wrench_to_source(&inner.pre, wrench);
            wrench = wrench_to_source(&chain.joints[j].post, wrench);
            let b_jk = project(chain.joints[j].kind, &chain.joints[j].axis.unit(), &wrench);
            b[(j, k)] = b_jk;
            b[(k, j)] = b_jk;
        }
        if k > 0 {
            child = Some(motion[k].inertia_to_source(&at_joint).to_source(&joint.pre));
        }
    }
    b
}

/// `S_jᵀ F`: the moment about a revolute axis, the force along a prismatic one.
fn project<S: Scalar>(kind: JointKind, u: &Vector3<S>, (f, n): &(Vector3<S>, Vector3<S>)) -> S {
    match kind {
        JointKind::Revolute => u.dot(n),
        JointKind::Prismatic => u.dot(f),
    }
}

impl<S: Scalar> Motion<S> {
    fn wrench_to_source(&self, (f, n): (Vector3<S>, Vector3<S>)) -> (Vector3<S>, Vector3<S>) {
        match self {
            Motion::Rotate(r) => (r.apply(&f), r.apply(&n)),
            Motion::Slide(delta) => (f, n + delta.cross(&f)),
        }
    }

    fn inertia_to_source(&self, inertia: &Inertia<S>) -> Inertia<S> {
        match self {
            Motion::Rotate(r) => inertia.rotated(r),
            Motion::Slide(delta) => inertia.shifted(delta),
        }
    }
}
