//! Grouped inertial parameters (Khalil & Bennis 1995; Khalil & Dombre,
//! *Modeling, Identification and Control of Robots*, §12.5): the part of a
//! link's inertia that its own joint cannot move is carried by the parent
//! link instead, which changes no joint-space quantity (τ, B, C, g and their
//! derivatives are exactly the same functions of q, q̇, q̈) and leaves each
//! link with fewer non-zero parameters, so the RNE run on `Expr` has fewer
//! products.
//!
//! Revolute joint about the line through `p` with direction `u` (link axes):
//! a point mass at `p`, a first moment along `u` and an inertia
//! `a (1 − u uᵀ)` about `p` are invariant under the joint's rotation, so they
//! move with the parent (their kinetic energy depends on the parent's motion
//! only, their potential energy is that of a point on the axis). The mass
//! goes whole; the first moment's and the inertia's multiples are chosen to
//! make one entry of each exactly zero in the link's own axes.
//!
//! Prismatic joint: the rotational inertia (the link rotates with its
//! parent) moves whole; mass and first moment stay.
//!
//! Whatever reaches the base is dropped: the base does not move. So the
//! potential energy of the grouped chain differs by a constant, and the
//! grouped links are not the physical links: use them for joint-space
//! quantities only (not for the energies, link wrenches or the regressor).

use nalgebra::{Matrix3, Vector3};

use crate::chain::{Chain, ChainLink, Placement};
use crate::crba::Inertia;
use crate::spec::JointKind;

/// Below this, an off-diagonal entry of `1 − u uᵀ` is too small to solve for
/// (`a` would be a large multiple of the inertia, cancelled again in the
/// parent): a diagonal entry is zeroed instead.
const OFF_DIAGONAL_MIN: f64 = 0.1;

/// The links' grouped parameters, tip to base (first-moment form, no
/// centroidal data: every mass has moved to the base).
pub fn grouped_links<const N: usize>(chain: &Chain<f64, N>) -> [ChainLink<f64>; N] {
    let mut bodies: [Inertia<f64>; N] = std::array::from_fn(|i| Inertia::of_link(&chain.links[i]));
    for i in (0..N).rev() {
        let joint = &chain.joints[i];
        let (rest, carried) = match joint.kind {
            JointKind::Revolute => split_revolute(&bodies[i], joint.axis.unit(), &joint.post),
            JointKind::Prismatic => {
                // The rotational inertia alone, in joint axes (no mass, so
                // the placement's offset does not change it).
                let rotational = Inertia {
                    m: 0.0,
                    h: Vector3::zeros(),
                    i: bodies[i].i,
                };
                let rest = Inertia {
                    i: Matrix3::zeros(),
                    ..bodies[i]
                };
                (rest, rotational.to_source(&joint.post))
            }
        };
        bodies[i] = rest;
        if i > 0 {
            bodies[i - 1] = bodies[i - 1].add(&carried.to_source(&joint.pre));
        }
    }
    bodies.map(|b| ChainLink {
        mass: b.m,
        first_moment: b.h,
        inertia: b.i,
        centroidal: None,
    })
}

/// A revolute link's body split into what stays (in link axes, mass zero,
/// one first-moment entry and one inertia entry zero) and what its parent
/// carries (in joint axes: the mass at the origin, `λ u`, `a (1 − u uᵀ)`).
fn split_revolute(
    body: &Inertia<f64>,
    u: Vector3<f64>,
    post: &Placement<f64>,
) -> (Inertia<f64>, Inertia<f64>) {
    // In link axes the axis is `u'` through `p` (the joint frame's origin).
    let u_link = post.to_destination(&u);
    let p = -post.offset;
    let k = u_link.iamax();
    let lambda = (body.h - p * body.m)[k] / u_link[k];
    // The mass and the first moment `λ u'` at `p`, about the link origin.
    let on_axis = Inertia {
        m: body.m,
        h: u_link * lambda,
        i: Matrix3::zeros(),
    }
    .shifted(&p);
    let mut first_moment = body.h - on_axis.h;
    first_moment[k] = 0.0;
    let inertia = body.i - on_axis.i;
    let symmetric = Matrix3::identity() - u_link * u_link.transpose();
    let (r, c) = zeroed_entry(&symmetric);
    let a = inertia[(r, c)] / symmetric[(r, c)];
    let mut inertia = inertia - symmetric * a;
    inertia[(r, c)] = 0.0;
    inertia[(c, r)] = 0.0;
    let rest = Inertia {
        m: 0.0,
        h: first_moment,
        i: inertia,
    };
    let carried = Inertia {
        m: body.m,
        h: u * lambda,
        i: (Matrix3::identity() - u * u.transpose()) * a,
    };
    (rest, carried)
}

/// The entry of `1 − u uᵀ` to solve for: the largest off-diagonal one (a
/// zero there saves two products in every `I v`) unless it is small, else
/// the largest diagonal one.
fn zeroed_entry(m: &Matrix3<f64>) -> (usize, usize) {
    let off = [(0, 1), (0, 2), (1, 2)]
        .into_iter()
        .max_by(|a, b| m[*a].abs().total_cmp(&m[*b].abs()))
        .expect("three entries");
    if m[off].abs() >= OFF_DIAGONAL_MIN {
        return off;
    }
    let k = (0..3)
        .max_by(|a, b| m[(*a, *a)].total_cmp(&m[(*b, *b)]))
        .expect("three entries");
    (k, k)
}
