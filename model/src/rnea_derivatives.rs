//! Analytical derivatives of the recursive Newton–Euler algorithm,
//! `∂τ/∂q` and `∂τ/∂q̇` (Carpentier & Mansard, "Analytical Derivatives of
//! Rigid Body Dynamics Algorithms", RSS 2018, Algorithm 1), in world
//! coordinates: every spatial vector is about the world origin, motions
//! `(ω, v)`, forces `(n, f)`.
//!
//! With `λ = j − 1` the parent of joint `j`, `S_j` its world motion axis,
//! `Ψ̇_j = v_λ × S_j` and `Ψ̈_j = a_λ × S_j + v_λ × Ψ̇_j` (`a_0 = (0, −g)`),
//! moving `q_j` rigidly turns the subtree `k ≥ j` by `S_j` and adds
//! `δv_k = Ψ̇_j`, `δa_k = Ψ̇_j × v_k + Ψ̈_j`, so the subtree's wrench
//! changes by `S_j ×* F_i + I^C_i Ψ̈_j + B^C_i Ψ̇_j` (`I^C`, `B^C`, `F`
//! composites of the bodies `k ≥ i`, `B_k x = v_k ×* I_k x − I_k (v_k × x) + x ×* I_k v_k`,
//! the body's Coriolis map). Since `S_iᵀ (S_j ×* F) = −(S_j × S_i)ᵀ F` the
//! rotation of `S_i` cancels the rigid term, leaving (eq. 13 of the paper):
//!
//! - `∂τ_i/∂q_j = S_iᵀ (I^C_i Ψ̈_j + B^C_i Ψ̇_j)` for `j ≤ i`,
//!   `S_iᵀ (S_j ×* F_j + I^C_j Ψ̈_j + B^C_j Ψ̇_j)` for `j > i`;
//! - `∂τ_i/∂q̇_j = S_iᵀ (2 I^C_i Ψ̇_j + B^C_i S_j)` for `j ≤ i`,
//!   `S_iᵀ (2 I^C_j Ψ̇_j + B^C_j S_j)` for `j > i`.
//!
//! One forward and one backward pass of `O(N)` 3×3 work give the per-joint
//! vectors ([`rnea_derivative_stage`]), then `O(N²)` dot products of
//! 6-vectors (`symdyn_core::rnea_derivatives::assemble`). Armature adds `I_a,i q̈_i`, constant in `q, q̇`.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use symdyn_core::rnea_derivatives::{Stage, assemble, coriolis_entries, inertia_entries};
use symdyn_core::spatial::{
    centroidal_to_origin, motion_axis, parallel_axis_shift, rotate_symmetric, skew_commutator,
};

use crate::chain::Chain;
use crate::kinematics::forward_kinematics;
use crate::scalar::Scalar;

/// A spatial vector as its two halves: `(ω, v)` for a motion, `(n, f)` for a force.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Spatial<S: Scalar> {
    top: Vector3<S>,
    bottom: Vector3<S>,
}

impl<S: Scalar> Spatial<S> {
    fn zero() -> Self {
        Spatial {
            top: Vector3::zeros(),
            bottom: Vector3::zeros(),
        }
    }

    fn add(&self, o: &Spatial<S>) -> Spatial<S> {
        Spatial {
            top: self.top + o.top,
            bottom: self.bottom + o.bottom,
        }
    }

    fn scale(&self, k: S) -> Spatial<S> {
        Spatial {
            top: self.top * k,
            bottom: self.bottom * k,
        }
    }

    /// `[top; bottom]`.
    fn six(&self) -> [S; 6] {
        let (t, b) = (&self.top, &self.bottom);
        [t.x, t.y, t.z, b.x, b.y, b.z]
    }

    /// `self · o` (a motion paired with a force).
    fn dot(&self, o: &Spatial<S>) -> S {
        self.top.dot(&o.top) + self.bottom.dot(&o.bottom)
    }

    /// Motion cross product `self × m` (Featherstone eq. 2.31).
    fn cross_motion(&self, m: &Spatial<S>) -> Spatial<S> {
        Spatial {
            top: self.top.cross(&m.top),
            bottom: self.top.cross(&m.bottom) + self.bottom.cross(&m.top),
        }
    }

    /// Force cross product `self ×* f` (Featherstone eq. 2.32).
    fn cross_force(&self, f: &Spatial<S>) -> Spatial<S> {
        Spatial {
            top: self.top.cross(&f.top) + self.bottom.cross(&f.bottom),
            bottom: self.top.cross(&f.bottom),
        }
    }
}

/// A spatial inertia about the world origin, `[[Ī, [h]×], [[h]×ᵀ, m 1]]`.
#[derive(Clone, Copy, Debug)]
struct Inertia<S: Scalar> {
    mass: S,
    /// First moment `m c` about the world origin.
    h: Vector3<S>,
    /// Rotational inertia about the world origin.
    rotational: Matrix3<S>,
}

impl<S: Scalar> Inertia<S> {
    /// `I x = (Ī ω + h × v, m v − h × ω)`.
    fn apply(&self, x: &Spatial<S>) -> Spatial<S> {
        Spatial {
            top: self.rotational * x.top + self.h.cross(&x.bottom),
            bottom: x.bottom * self.mass - self.h.cross(&x.top),
        }
    }

    fn accumulate(&mut self, o: &Inertia<S>) {
        self.mass += o.mass;
        self.h += o.h;
        self.rotational += o.rotational;
    }
}

/// The Coriolis map `B x = v ×* I x − I (v × x) + x ×* I v` of a body (or a
/// sum of them): in blocks `[[B₁₁, 0], [[b₂₁]×, 0]]`, with, for
/// `v = (ω, u)` and `I v = (hₙ, h_f)`,
/// `B₁₁ = [ω]× Ī − Ī [ω]× − h uᵀ − u hᵀ + 2 (uᵀh) 1 − [hₙ]×` and
/// `b₂₁ = −2 h_f`. The upper-right block `[ω × h + m u − h_f]×` vanishes
/// (`h_f = m u + ω × h`): `B x` reads only the angular half of `x`, and
/// `Bᵀ s` has no force half.
#[derive(Clone, Copy, Debug)]
struct Coriolis<S: Scalar> {
    b11: Matrix3<S>,
    b21: Vector3<S>,
}

impl<S: Scalar> Coriolis<S> {
    fn of_body(inertia: &Inertia<S>, v: &Spatial<S>, momentum: &Spatial<S>) -> Self {
        let (w, u, h, ibar) = (&v.top, &v.bottom, &inertia.h, &inertia.rotational);
        // Ī is symmetric, so the commutator and the outer products are too.
        let mut b11 = skew_commutator(w, ibar);
        let uh = u.dot(h);
        let diagonal = uh + uh;
        for r in 0..3 {
            for c in r..3 {
                let outer = if r == c {
                    let hu = h[r] * u[r];
                    hu + hu
                } else {
                    h[r] * u[c] + u[r] * h[c]
                };
                b11[(r, c)] -= outer;
                if r != c {
                    b11[(c, r)] -= outer;
                }
            }
            b11[(r, r)] += diagonal;
        }
        b11 -= symdyn_core::spatial::skew(&momentum.top);
        let b21 = -(momentum.bottom + momentum.bottom);
        Coriolis { b11, b21 }
    }

    fn accumulate(&mut self, o: &Coriolis<S>) {
        self.b11 += o.b11;
        self.b21 += o.b21;
    }
}

/// `(τ, ∂τ/∂q, ∂τ/∂q̇)` of [`crate::rne::rne`] with gravity at `(q, q̇, q̈)`,
/// by the world-frame recursion of the module documentation (no friction;
/// the armature term is in `τ`).
pub fn rnea_derivatives<S: Scalar, const N: usize>(
    chain: &Chain<S, N>,
    q: &SVector<S, N>,
    qd: &SVector<S, N>,
    qdd: &SVector<S, N>,
) -> (SVector<S, N>, SMatrix<S, N, N>, SMatrix<S, N, N>) {
    let (tau, stage) = rnea_derivative_stage(chain, q, qd, qdd);
    let (d_q, d_qd) = assemble(&stage);
    (tau, d_q, d_qd)
}

/// `τ` and the per-joint vectors ([`Stage`]) whose dot products are
/// `∂τ/∂q` and `∂τ/∂q̇`: the `O(N)` forward and backward passes.
pub fn rnea_derivative_stage<S: Scalar, const N: usize>(
    chain: &Chain<S, N>,
    q: &SVector<S, N>,
    qd: &SVector<S, N>,
    qdd: &SVector<S, N>,
) -> (SVector<S, N>, Stage<S, N>) {
    let kin = forward_kinematics(chain, q);
    let zero = Spatial::<S>::zero();
    let mut axis = [zero; N];
    let mut psi_dot = [zero; N];
    let mut psi_ddot = [zero; N];
    let mut inertia = [Inertia {
        mass: S::zero(),
        h: Vector3::zeros(),
        rotational: Matrix3::zeros(),
    }; N];
    let mut coriolis = [Coriolis {
        b11: Matrix3::zeros(),
        b21: Vector3::zeros(),
    }; N];
    let mut force = [zero; N];
    // Forward: v_i = v_λ + S_i q̇_i, a_i = a_λ + S_i q̈_i + v_i × S_i q̇_i,
    // where v_i × S_i q̇_i = (v_λ × S_i) q̇_i = Ψ̇_i q̇_i (S_i × S_i = 0).
    let mut v = zero;
    let mut a = Spatial {
        top: Vector3::zeros(),
        bottom: -chain.gravity,
    };
    for i in 0..N {
        let (top, bottom) = motion_axis(
            chain.joints[i].kind,
            &kin.joint_axes[i],
            &kin.joint_origins[i],
        );
        let s = Spatial { top, bottom };
        axis[i] = s;
        psi_dot[i] = v.cross_motion(&s);
        psi_ddot[i] = a.cross_motion(&s).add(&v.cross_motion(&psi_dot[i]));
        v = v.add(&s.scale(qd[i]));
        a = a.add(&s.scale(qdd[i])).add(&psi_dot[i].scale(qd[i]));
        let link = &chain.links[i];
        let pose = &kin.links[i];
        let (h, rotational) = match &link.centroidal {
            // From the centre of mass one outer product shifts the inertia,
            // and published inertias about it are mostly diagonal (fold).
            Some((com, inertia_c)) => centroidal_to_origin(
                link.mass,
                &(pose.rotation * com + pose.translation),
                &rotate_symmetric(&pose.rotation, inertia_c),
            ),
            None => parallel_axis_shift(
                link.mass,
                &(pose.rotation * link.first_moment),
                &rotate_symmetric(&pose.rotation, &link.inertia),
                &pose.translation,
            ),
        };
        inertia[i] = Inertia {
            mass: link.mass,
            h,
            rotational,
        };
        // f_i = I_i a_i + v_i ×* I_i v_i (Featherstone eq. 5.9).
        let momentum = inertia[i].apply(&v);
        force[i] = inertia[i].apply(&a).add(&v.cross_force(&momentum));
        coriolis[i] = Coriolis::of_body(&inertia[i], &v, &momentum);
    }
    // Backward: composites of the bodies k ≥ i (eq. 13 then reads only these).
    let mut tau = SVector::<S, N>::zeros();
    for i in (0..N).rev() {
        if i + 1 < N {
            let (child_inertia, child_coriolis, child_force) =
                (inertia[i + 1], coriolis[i + 1], force[i + 1]);
            inertia[i].accumulate(&child_inertia);
            coriolis[i].accumulate(&child_coriolis);
            force[i] = force[i].add(&child_force);
        }
        tau[i] = axis[i].dot(&force[i]) + chain.joints[i].armature * qdd[i];
    }
    let six = |vs: &[Spatial<S>; N]| vs.map(|x| x.six());
    let stage = Stage {
        axis: six(&axis),
        psi_dot: six(&psi_dot),
        psi_ddot: six(&psi_ddot),
        inertia: inertia.map(|c| inertia_entries(c.mass, &c.h, &c.rotational)),
        coriolis: coriolis.map(|c| coriolis_entries(&c.b11, &c.b21)),
        force: six(&force),
    };
    (tau, stage)
}
