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
use crate::spec::JointKind;

/// Mass, first moment and inertia about a frame's origin, in its axes.
#[derive(Clone, Copy, Debug)]
struct Body {
    mass: f64,
    first_moment: Vector3<f64>,
    inertia: Matrix3<f64>,
}

impl Body {
    fn zero() -> Self {
        Body {
            mass: 0.0,
            first_moment: Vector3::zeros(),
            inertia: Matrix3::zeros(),
        }
    }

    /// The same body about another frame, where a point at `x` is at
    /// `rotation x + translation`:
    /// `h' = m t + R h`, `I' = R I Rᵀ − m [t]×² − [t]×[R h]× − [R h]×[t]×`.
    fn moved(&self, rotation: &Matrix3<f64>, translation: &Vector3<f64>) -> Body {
        let t = translation.cross_matrix();
        let h = rotation * self.first_moment;
        let hx = h.cross_matrix();
        Body {
            mass: self.mass,
            first_moment: translation * self.mass + h,
            inertia: rotation * self.inertia * rotation.transpose()
                - t * t * self.mass
                - t * hx
                - hx * t,
        }
    }

    fn add(&mut self, other: &Body) {
        self.mass += other.mass;
        self.first_moment += other.first_moment;
        self.inertia += other.inertia;
    }
}

/// `R` of a placement (destination axes → source axes).
fn rotation(placement: &Placement<f64>) -> Matrix3<f64> {
    Matrix3::from_columns(&[
        placement.to_source(&Vector3::x()),
        placement.to_source(&Vector3::y()),
        placement.to_source(&Vector3::z()),
    ])
}

/// Below this, an off-diagonal entry of `1 − u uᵀ` is too small to solve for
/// (`a` would be a large multiple of the inertia, cancelled again in the
/// parent): a diagonal entry is zeroed instead.
const OFF_DIAGONAL_MIN: f64 = 0.1;

/// The links' grouped parameters, tip to base (first-moment form, no
/// centroidal data: every mass has moved to the base).
pub fn grouped_links<const N: usize>(chain: &Chain<f64, N>) -> [ChainLink<f64>; N] {
    let mut bodies: [Body; N] = std::array::from_fn(|i| {
        let link = &chain.links[i];
        Body {
            mass: link.mass,
            first_moment: link.first_moment,
            inertia: link.inertia,
        }
    });
    for i in (0..N).rev() {
        let joint = &chain.joints[i];
        let (rest, carried) = match joint.kind {
            JointKind::Revolute => split_revolute(&bodies[i], joint.axis.unit(), &joint.post),
            JointKind::Prismatic => {
                // The link's axes are the joint frame's rotated by `post`:
                // in joint axes its rotational inertia is `R I Rᵀ`.
                let r = rotation(&joint.post);
                let carried = Body {
                    inertia: r * bodies[i].inertia * r.transpose(),
                    ..Body::zero()
                };
                let rest = Body {
                    inertia: Matrix3::zeros(),
                    ..bodies[i]
                };
                (rest, carried)
            }
        };
        bodies[i] = rest;
        if i > 0 {
            // Joint axes → parent link axes: `x ↦ R_pre x + source_offset`.
            let moved = carried.moved(&rotation(&joint.pre), &joint.pre.source_offset);
            bodies[i - 1].add(&moved);
        }
    }
    bodies.map(|b| ChainLink {
        mass: b.mass,
        first_moment: b.first_moment,
        inertia: b.inertia,
        centroidal: None,
    })
}

/// A revolute link's body split into what stays (in link axes, mass zero,
/// one first-moment entry and one inertia entry zero) and what its parent
/// carries (in joint axes: the mass at the origin, `λ u`, `a (1 − u uᵀ)`).
fn split_revolute(body: &Body, u: Vector3<f64>, post: &Placement<f64>) -> (Body, Body) {
    // In link axes the axis is `u'` through `p` (the joint frame's origin).
    let u_link = post.to_destination(&u);
    let p = -post.offset;
    let k = u_link.iamax();
    let shifted = body.first_moment - p * body.mass;
    let lambda = shifted[k] / u_link[k];
    let on_axis = Body {
        mass: body.mass,
        first_moment: u * lambda,
        inertia: Matrix3::zeros(),
    };
    // The mass and the first moment along the axis, about the link origin.
    let on_axis_link = on_axis.moved(&rotation(post).transpose(), &p);
    let mut first_moment = body.first_moment - on_axis_link.first_moment;
    first_moment[k] = 0.0;
    let inertia = body.inertia - on_axis_link.inertia;
    let symmetric = Matrix3::identity() - u_link * u_link.transpose();
    let (r, c) = zeroed_entry(&symmetric);
    let a = inertia[(r, c)] / symmetric[(r, c)];
    let mut inertia = inertia - symmetric * a;
    inertia[(r, c)] = 0.0;
    inertia[(c, r)] = 0.0;
    let rest = Body {
        mass: 0.0,
        first_moment,
        inertia,
    };
    let carried = Body {
        inertia: (Matrix3::identity() - u * u.transpose()) * a,
        ..on_axis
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::toml_spec;

    fn chain(name: &str) -> Chain<f64, 6> {
        let path = format!("{}/../robots/{name}.toml", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(path).expect("robot file");
        let spec = toml_spec::read(&text, false).expect("spec");
        Chain::from_spec(&spec).expect("chain")
    }

    /// A general arm's grouped links (revolute joints, full inertias) have
    /// no mass and a zero first-moment and inertia entry each (their τ is
    /// checked in `tests/kinematic_model.rs`).
    #[test]
    fn grouped_links_lose_parameters() {
        let links = grouped_links(&chain("general6"));
        for link in &links {
            assert_eq!(link.mass, 0.0);
            assert!(link.first_moment.iter().any(|x| *x == 0.0));
            assert!(link.inertia.iter().any(|x| *x == 0.0));
        }
    }
}
