//! The Christoffel-consistent Coriolis matrix `C(q, q̇)` in one pass, from
//! world-frame spatial quantities (Echeandia & Wensing, "Numerical methods to
//! compute the Coriolis matrix and Christoffel symbols for rigid-body
//! systems", 2021): `C = Σ_k J_kᵀ (I_k J̇_k + B_k J_k)` with the body's
//! Coriolis inertia `B_k = ½ ((v_k×*) I_k − I_k (v_k×) + (I_k v_k)×̄*)`.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

use crate::chain::Chain;
use crate::kinematics::forward_kinematics;
use crate::scalar::Scalar;
use symdyn_core::spatial::parallel_axis_shift as shifted_inertia;

/// A spatial motion `(ω, v)`, `v` the velocity of the point at the world origin.
type Motion<S> = (Vector3<S>, Vector3<S>);

/// Inertia parameters about the world origin in world axes (mass, first
/// moment `h`, rotational inertia `I`), or their time derivatives.
#[derive(Clone, Copy)]
struct WorldInertia<S: Scalar> {
    m: S,
    h: Vector3<S>,
    i: Matrix3<S>,
}

impl<S: Scalar> WorldInertia<S> {
    /// The force `(n, f)` of motion `(ω, v)`: `n = I ω + h × v`, `f = m v + ω × h`.
    #[inline]
    fn act(&self, (omega, v): &Motion<S>) -> Motion<S> {
        (
            self.i * omega + self.h.cross(v),
            v * self.m + omega.cross(&self.h),
        )
    }

    #[inline]
    fn add(&mut self, other: &Self) {
        self.m += other.m;
        self.h += other.h;
        self.i += other.i;
    }
}

/// `C(q, q̇)`, Christoffel symbols of the first kind contracted with `q̇`.
///
/// With `S_j` joint `j`'s world motion axis, `v_j = Σ_{i≤j} S_i q̇_i` its
/// body's velocity and `Ṡ_j = v_j × S_j`, the sum over the bodies `k ≥ max(a, b)`
/// of `S_aᵀ (I_k Ṡ_b + B_k S_b)` collapses to composites of the subtree:
/// `C_ab = S_aᵀ (I^c Ṡ_b + ½ İ^c S_b + ½ S_b ×* h^c)`, because
/// `(v×*) I − I (v×) = İ` and `Σ_k I_k v_k = h^c` (the subtree's momentum).
/// For a body moving with `(ω, v)`: `ḣ = m v + ω × h` and
/// `İ = [ω]× I − I [ω]× + 2 (hᵀv) 1 − v hᵀ − h vᵀ` (`ṁ = 0`).
pub fn coriolis_matrix<S: Scalar, const N: usize>(
    chain: &Chain<S, N>,
    q: &SVector<S, N>,
    qd: &SVector<S, N>,
) -> SMatrix<S, N, N> {
    let kin = forward_kinematics(chain, q);
    let zero = Vector3::<S>::zeros();
    let axes: [Motion<S>; N] = kin.motion_axes(chain);
    let mut velocity = [(zero, zero); N];
    let mut v_body = (zero, zero);
    for j in 0..N {
        v_body = (v_body.0 + axes[j].0 * qd[j], v_body.1 + axes[j].1 * qd[j]);
        velocity[j] = v_body;
    }
    // Ṡ_j = v_j × S_j (spatial motion cross product).
    let axes_dot: [Motion<S>; N] = std::array::from_fn(|j| {
        let ((omega, v), (s_w, s_v)) = (velocity[j], axes[j]);
        (omega.cross(&s_w), omega.cross(&s_v) + v.cross(&s_w))
    });
    let half = S::from_f64(0.5);
    let two = S::from_f64(2.0);
    let mut composite = WorldInertia {
        m: S::zero(),
        h: zero,
        i: Matrix3::zeros(),
    };
    let mut composite_dot = composite;
    let mut momentum = (zero, zero);
    let mut c = SMatrix::<S, N, N>::zeros();
    for k in (0..N).rev() {
        let link = &chain.links[k];
        let pose = &kin.links[k];
        let p = pose.translation;
        let h_p = pose.rotation * link.first_moment;
        let i_p = pose.rotation * link.inertia * pose.rotation.transpose();
        // About the world origin, by the parallel-axis theorem.
        let (h, i) = shifted_inertia(link.mass, &h_p, &i_p, &p);
        let body = WorldInertia { m: link.mass, h, i };
        let (omega, v) = velocity[k];
        let (n_k, f_k) = body.act(&velocity[k]);
        let omega_x = skew(&omega);
        let mut i_dot = omega_x * i - i * omega_x;
        let hv = h.dot(&v) * two;
        for r in 0..3 {
            for col in 0..3 {
                i_dot[(r, col)] -= v[r] * h[col] + h[r] * v[col];
            }
            i_dot[(r, r)] += hv;
        }
        composite.add(&body);
        composite_dot.add(&WorldInertia {
            m: S::zero(),
            h: v * link.mass + omega.cross(&h),
            i: i_dot,
        });
        momentum = (momentum.0 + n_k, momentum.1 + f_k);
        // X_b = I^c Ṡ_b + ½ (İ^c S_b + S_b ×* h^c), for every b ≤ k.
        let x = |b: usize| -> Motion<S> {
            let (a_n, a_f) = composite.act(&axes_dot[b]);
            let (d_n, d_f) = composite_dot.act(&axes[b]);
            let (s_w, s_v) = axes[b];
            let (h_n, h_f) = momentum;
            (
                a_n + (d_n + s_w.cross(&h_n) + s_v.cross(&h_f)) * half,
                a_f + (d_f + s_w.cross(&h_f)) * half,
            )
        };
        let dot = |a: usize, (n, f): &Motion<S>| axes[a].0.dot(n) + axes[a].1.dot(f);
        let x_k = x(k);
        c[(k, k)] = dot(k, &x_k);
        for b in 0..k {
            c[(k, b)] = dot(k, &x(b));
            c[(b, k)] = dot(b, &x_k);
        }
    }
    c
}

/// `[v]×`.
#[inline]
fn skew<S: Scalar>(v: &Vector3<S>) -> Matrix3<S> {
    let z = S::zero();
    Matrix3::new(z, -v.z, v.y, v.z, z, -v.x, -v.y, v.x, z)
}
