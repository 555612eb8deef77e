//! The numeric model's composite-rigid-body algorithm in local frames
//! (Featherstone, *Rigid Body Dynamics Algorithms*, §6.2 and Table 6.2, as
//! Pinocchio's `crba` runs it). The generic [`crate::crba`] carries each
//! composite through the chain's placements on any scalar, which is what the
//! symbolic derivation folds best; this is its `f64` form with what does not
//! depend on `q` compiled once.
//!
//! Every body lives in its joint's moved frame turned so that the joint
//! axis is `z` (a constant turn `A` with `A e_z = u`, the identity for DH
//! joints), so every joint motion is `Rz(θ)` or a slide along `z`, its
//! motion subspace is `S = e_z`, and `I^c S` reads entries of `I^c`. The
//! constant placement between consecutive frames (`post_{i−1} · pre_i`, the
//! same product [`crate::kinematic_model`] compiles) keeps its rotation
//! classified: a signed permutation (every DH twist in `{0, ±π/2}`, most
//! URDF origins) only moves entries and flips signs, any other rotation is
//! a matrix.
//! Per call: one [`sin_cos_array`], then per joint the transform to its
//! parent `(E, p)` with `E = C Rz(θ)`; the backward pass adds each
//! composite, carried to its parent, into the parent's link, and each
//! column's force `F = I^c_i S_i` is carried to the base joint by joint.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use symdyn_core::math::sin_cos_array;

use crate::chain::{Chain, Pose};
use crate::kinematic_model::ConstRotation;
use crate::spec::JointKind;

/// Entries of a [`Symmetric`] matrix.
const XX: usize = 0;
const YY: usize = 1;
const ZZ: usize = 2;
const XY: usize = 3;
const XZ: usize = 4;
const YZ: usize = 5;
/// `ENTRY[r][c]`: where entry `(r, c)` of a symmetric matrix is stored.
const ENTRY: [[usize; 3]; 3] = [[XX, XY, XZ], [XY, YY, YZ], [XZ, YZ, ZZ]];

/// A symmetric 3×3 matrix by its six distinct entries (`XX … YZ`): half
/// the loads, stores and products of a full one.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Symmetric([f64; 6]);

impl Symmetric {
    fn from_matrix(m: &Matrix3<f64>) -> Self {
        Symmetric(std::array::from_fn(|e| {
            let (r, c) = Self::position(e);
            m[(r, c)]
        }))
    }

    /// The row and column of entry `e`.
    fn position(e: usize) -> (usize, usize) {
        [(0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2)][e]
    }

    fn add(&self, other: &Symmetric) -> Symmetric {
        Symmetric(std::array::from_fn(|e| self.0[e] + other.0[e]))
    }

    /// `Rz(θ) Ī Rz(θ)ᵀ` with `(s, c) = (sin θ, cos θ)`: the `xy` block by
    /// the double angle (`xx, yy = a ± (d cos 2θ − xy sin 2θ)` about their
    /// mean `a`, `d` half their difference), the `z` coupling rotates as a vector.
    #[inline(always)]
    fn rotated_about_z(&self, s: f64, c: f64) -> Symmetric {
        let [xx, yy, zz, xy, xz, yz] = self.0;
        let (c2, s2) = ((c - s) * (c + s), 2.0 * s * c);
        let (mean, half_difference) = (0.5 * (xx + yy), 0.5 * (xx - yy));
        let turned = half_difference * c2 - xy * s2;
        Symmetric([
            mean + turned,
            mean - turned,
            zz,
            half_difference * s2 + xy * c2,
            c * xz - s * yz,
            s * xz + c * yz,
        ])
    }

    /// `E Ī Eᵀ` for any `E`: `M = E Ī`, then `(M Eᵀ)_rc = M_r · E_c` for
    /// the six distinct entries.
    fn rotated(&self, e: &Matrix3<f64>) -> Symmetric {
        let full = Matrix3::from_fn(|r, c| self.0[ENTRY[r][c]]);
        let m = e * full;
        Symmetric(std::array::from_fn(|k| {
            let (r, c) = Self::position(k);
            m.row(r).dot(&e.row(c))
        }))
    }
}

/// A rigid body (or a composite of bodies) about a frame's origin, in its
/// axes: mass `m`, first moment `h = m c` and rotational inertia `Ī` about
/// the origin: Featherstone's `(m, h, Ī)` form of a spatial inertia.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Body {
    m: f64,
    h: Vector3<f64>,
    i: Symmetric,
}

impl Body {
    /// No body: what a tip link's children add.
    const NONE: Body = Body {
        m: 0.0,
        h: Vector3::new(0.0, 0.0, 0.0),
        i: Symmetric([0.0; 6]),
    };

    #[inline(always)]
    fn add(&self, other: &Body) -> Body {
        Body {
            m: self.m + other.m,
            h: self.h + other.h,
            i: self.i.add(&other.i),
        }
    }

    /// The same body about the origin of a frame (same axes) in which this
    /// frame's origin is at `p`: `h' = h + m p` and the parallel-axis theorem
    /// `Ī' = Ī + 2 (p·k) 1 − (p kᵀ + k pᵀ)` with `k = h + m p / 2`.
    #[inline(always)]
    fn shifted(&self, p: &Vector3<f64>) -> Body {
        let k = self.h + p * (0.5 * self.m);
        let pk = p.component_mul(&k);
        let [xx, yy, zz, xy, xz, yz] = self.i.0;
        Body {
            m: self.m,
            h: self.h + p * self.m,
            i: Symmetric([
                xx + 2.0 * (pk.y + pk.z),
                yy + 2.0 * (pk.x + pk.z),
                zz + 2.0 * (pk.x + pk.y),
                xy - (p.x * k.y + k.x * p.y),
                xz - (p.x * k.z + k.x * p.z),
                yz - (p.y * k.z + k.y * p.z),
            ]),
        }
    }

    /// The same body in axes in which this frame's vector `v` is `E v`.
    fn rotated(&self, e: &Matrix3<f64>) -> Body {
        Body {
            m: self.m,
            h: e * self.h,
            i: self.i.rotated(e),
        }
    }

    /// `F = I S` for the joint motion `S` along or about `z` at the origin:
    /// the momentum `(f, n) = (m v + ω × h, Ī ω + h × v)`; for a rotation
    /// (`ω = e_z`) `n` is `Ī`'s last column, for a slide (`v = e_z`) `f = m e_z`.
    #[inline(always)]
    fn momentum(&self, kind: JointKind) -> Force {
        let (h, zero) = (&self.h, 0.0);
        match kind {
            JointKind::Revolute => Force {
                f: Vector3::new(-h.y, h.x, zero),
                n: Vector3::new(self.i.0[XZ], self.i.0[YZ], self.i.0[ZZ]),
            },
            JointKind::Prismatic => Force {
                f: Vector3::new(zero, zero, self.m),
                n: Vector3::new(h.y, -h.x, zero),
            },
        }
    }
}

/// A spatial force: force `f` and moment `n` about the frame's origin.
#[derive(Clone, Copy, Debug)]
struct Force {
    f: Vector3<f64>,
    n: Vector3<f64>,
}

impl Force {
    /// `S_jᵀ F` for joint `j` moving along or about its frame's `z`.
    #[inline(always)]
    fn project(&self, kind: JointKind) -> f64 {
        match kind {
            JointKind::Revolute => self.n.z,
            JointKind::Prismatic => self.f.z,
        }
    }
}

/// A signed permutation `P`: row `r` of `P` is `sign[r]` times unit row
/// `from[r]`, so `(P v)_r = sign[r] v_{from[r]}` and, as a congruence,
/// entry `e` of `P Ī Pᵀ` is `entry_sign[e]` times entry `entry_from[e]` of `Ī`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct SignedPermutation {
    from: [usize; 3],
    sign: [f64; 3],
    entry_from: [usize; 6],
    entry_sign: [f64; 6],
}

impl SignedPermutation {
    fn new(from: [usize; 3], sign: [f64; 3]) -> Self {
        SignedPermutation {
            from,
            sign,
            entry_from: std::array::from_fn(|e| {
                let (r, c) = Symmetric::position(e);
                ENTRY[from[r]][from[c]]
            }),
            entry_sign: std::array::from_fn(|e| {
                let (r, c) = Symmetric::position(e);
                sign[r] * sign[c]
            }),
        }
    }

    /// `P v`.
    #[inline(always)]
    fn apply(&self, v: &Vector3<f64>) -> Vector3<f64> {
        Vector3::from_fn(|r, _| self.sign[r] * v[self.from[r]])
    }

    /// `P Ī Pᵀ`.
    #[inline(always)]
    fn congruence(&self, i: &Symmetric) -> Symmetric {
        Symmetric(std::array::from_fn(|e| {
            self.entry_sign[e] * i.0[self.entry_from[e]]
        }))
    }
}

/// The constant rotation `C` of a placement, by what applying it costs.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Rotation {
    /// A signed permutation (the identity included): entries moved, signs flipped.
    Permutation(SignedPermutation),
    /// Any other rotation.
    General(Matrix3<f64>),
}

impl Rotation {
    fn classify(c: &Matrix3<f64>) -> Self {
        // Row r of C is column r of Cᵀ, which the kinematics' classification reads.
        match ConstRotation::classify(&c.transpose()) {
            ConstRotation::Identity => {
                Rotation::Permutation(SignedPermutation::new([0, 1, 2], [1.0; 3]))
            }
            ConstRotation::SignedPermutation { from, sign } => {
                Rotation::Permutation(SignedPermutation::new(from, sign))
            }
            ConstRotation::General(_) => Rotation::General(*c),
        }
    }
}

/// Joint `i`'s frame (before its motion) in its parent's, `λ(i) = i − 1`:
/// a vector `v` of the joint frame is `C v` in the parent's axes, and its
/// origin is at `t` in the parent.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Placement {
    rotation: Rotation,
    t: Vector3<f64>,
    /// `C e_z`: the joint's slide direction in the parent's axes.
    axis: Vector3<f64>,
}

impl Placement {
    fn new(rotation: &Matrix3<f64>, t: Vector3<f64>) -> Self {
        Placement {
            rotation: Rotation::classify(rotation),
            t,
            axis: rotation.column(2).into_owned(),
        }
    }

    /// The joint's frame after its motion in the parent's,
    /// `^λX_i = placement · motion(q_i)`: `(C Rz(θ), t)` for a rotation by
    /// `θ` (`(s, c)` its sine and cosine), `(C, t + δ C e_z)` for a slide by `δ`.
    #[inline(always)]
    fn step(&self, kind: JointKind, s: f64, c: f64, value: f64) -> Step<'_> {
        let (s, c, p) = match kind {
            JointKind::Revolute => (s, c, self.t),
            JointKind::Prismatic => (0.0, 1.0, self.t + self.axis * value),
        };
        let rotation = match &self.rotation {
            Rotation::Permutation(permutation) => StepRotation::Permuted { permutation, s, c },
            // E = C Rz(θ): columns c C₀ + s C₁, c C₁ − s C₀, C₂.
            Rotation::General(m) => StepRotation::Matrix(Matrix3::from_columns(&[
                m.column(0) * c + m.column(1) * s,
                m.column(1) * c - m.column(0) * s,
                m.column(2).into_owned(),
            ])),
        };
        Step { rotation, p }
    }
}

/// The rotation `E` of a [`Step`].
#[derive(Clone, Copy, Debug)]
enum StepRotation<'a> {
    /// `E = P Rz(θ)`, `(s, c) = (sin θ, cos θ)`.
    Permuted {
        permutation: &'a SignedPermutation,
        s: f64,
        c: f64,
    },
    /// `E` as a matrix.
    Matrix(Matrix3<f64>),
}

/// A joint's moved frame in its parent's, at one configuration: a vector
/// `v` of the frame is `E v` in the parent's axes, its origin is at `p`.
#[derive(Clone, Copy, Debug)]
struct Step<'a> {
    rotation: StepRotation<'a>,
    p: Vector3<f64>,
}

impl Step<'_> {
    /// `E v`.
    #[inline(always)]
    fn rotate(&self, v: &Vector3<f64>) -> Vector3<f64> {
        match self.rotation {
            StepRotation::Permuted { permutation, s, c } => {
                permutation.apply(&Vector3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z))
            }
            StepRotation::Matrix(e) => e * v,
        }
    }

    /// `E Ī Eᵀ`.
    #[inline(always)]
    fn rotate_inertia(&self, i: &Symmetric) -> Symmetric {
        match self.rotation {
            StepRotation::Permuted { permutation, s, c } => {
                permutation.congruence(&i.rotated_about_z(s, c))
            }
            StepRotation::Matrix(e) => i.rotated(&e),
        }
    }

    /// The body in the parent's frame, `^λX*_i I ^iX_λ`: rotated to the
    /// parent's axes, then about the parent's origin.
    #[inline(always)]
    fn body_to_parent(&self, body: &Body) -> Body {
        Body {
            m: body.m,
            h: self.rotate(&body.h),
            i: self.rotate_inertia(&body.i),
        }
        .shifted(&self.p)
    }

    /// The force in the parent's frame, `^λX*_i F`: `f' = E f`,
    /// `n' = E n + p × f'` (the moment moves to the parent's origin).
    #[inline(always)]
    fn force_to_parent(&self, force: &Force) -> Force {
        let f = self.rotate(&force.f);
        Force {
            n: self.rotate(&force.n) + self.p.cross(&f),
            f,
        }
    }
}

/// A turn `A` of joint frame axes with `A e_z = u`, so that in the turned
/// frame the joint axis is `z`: the shortest-arc rotation (for `u_z ≥ 0`;
/// for `u_z < 0` that of `−u`, then a half turn about `x`), which is exact,
/// and a signed permutation, for a principal axis.
fn turn_to_axis(u: &Vector3<f64>) -> Matrix3<f64> {
    let flip = u.z < 0.0;
    let w = if flip { -u } else { *u };
    // Rodrigues about e_z × w by the angle whose cosine is w_z.
    let k = 1.0 / (1.0 + w.z);
    let a = Matrix3::new(
        1.0 - w.x * w.x * k,
        -w.x * w.y * k,
        w.x,
        -w.x * w.y * k,
        1.0 - w.y * w.y * k,
        w.y,
        -w.x,
        -w.y,
        w.z,
    );
    if flip {
        // A Rx(π): A's y and z columns reversed.
        Matrix3::from_columns(&[a.column(0).into_owned(), -a.column(1), -a.column(2)])
    } else {
        a
    }
}

/// The constant inertial and geometric data of an `N`-joint chain, compiled once.
#[derive(Clone, Debug, PartialEq)]
pub struct CompositeModel<const N: usize> {
    /// Link `i`'s body about joint `i`'s moved-frame origin, in that frame's
    /// axes turned to put the joint axis on `z`.
    links: [Body; N],
    /// Joint `i`'s (turned) frame in joint `i − 1`'s moved (turned) frame;
    /// for `i = 0` in the world, which `B` does not depend on.
    placements: [Placement; N],
    kinds: [JointKind; N],
    /// Constant added to `q` (angle or length).
    offsets: [f64; N],
    /// Each joint's drive armature, added to `B`'s diagonal.
    armature: [f64; N],
}

impl<const N: usize> CompositeModel<N> {
    /// Turn every joint frame to put its axis on `z`, put every link's body
    /// in its joint's turned moved frame, and compile the placements
    /// between consecutive frames.
    pub fn new(chain: &Chain<f64, N>) -> Self {
        let identity = Pose::identity();
        let turns: [Matrix3<f64>; N] = chain.joints.map(|j| turn_to_axis(&j.axis.unit()));
        CompositeModel {
            links: std::array::from_fn(|i| {
                let link = &chain.links[i];
                let body = Body {
                    m: link.mass,
                    h: link.first_moment,
                    i: Symmetric::from_matrix(&link.inertia),
                };
                // The link frame in the turned moved frame: Aᵀ · post.
                let post = chain.joints[i].post.advance(&identity);
                let turn = turns[i].transpose();
                body.rotated(&(turn * post.rotation))
                    .shifted(&(turn * post.translation))
            }),
            placements: std::array::from_fn(|i| {
                // Aᵀ_{i−1} · post_{i−1} · pre_i · A_i (the base for i = 0).
                let (parent, turn) = if i == 0 {
                    (chain.base, Matrix3::identity())
                } else {
                    (
                        chain.joints[i - 1].post.advance(&identity),
                        turns[i - 1].transpose(),
                    )
                };
                let before = chain.joints[i].pre.advance(&parent);
                Placement::new(
                    &(turn * before.rotation * turns[i]),
                    turn * before.translation,
                )
            }),
            kinds: chain.joints.map(|j| j.kind),
            offsets: chain.joints.map(|j| j.offset),
            armature: chain.joints.map(|j| j.armature),
        }
    }

    /// `B(q)` (Featherstone Table 6.2), equal to [`crate::crba::mass_matrix`]
    /// on the chain it was compiled from.
    pub fn mass_matrix(&self, q: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        let values: [f64; N] = std::array::from_fn(|i| q[i] + self.offsets[i]);
        // Every angle's sine and cosine in one vectorised call (a prismatic
        // joint's lane is computed and not read).
        let (sin, cos) = sin_cos_array(values);
        // ^λX_i for every joint (step 0, in the world, is not read).
        let steps: [Step<'_>; N] = std::array::from_fn(|i| {
            self.placements[i].step(self.kinds[i], sin[i], cos[i], values[i])
        });
        let mut b = SMatrix::<f64, N, N>::zeros();
        // ^iX*_{i+1} I^c_{i+1} ^{i+1}X_i, what the child adds to link i.
        let mut from_child = Body::NONE;
        for i in (0..N).rev() {
            // I^c_i = I_i + ^iX*_{i+1} I^c_{i+1} ^{i+1}X_i.
            let composite = self.links[i].add(&from_child);
            // F = I^c_i S_i; B_ii = S_iᵀ F (plus the drive's armature).
            let mut force = composite.momentum(self.kinds[i]);
            b[(i, i)] = force.project(self.kinds[i]) + self.armature[i];
            // F = ^λX*_j F down to the base; B_ji = B_ij = S_jᵀ F.
            for j in (0..i).rev() {
                force = steps[j + 1].force_to_parent(&force);
                let b_ji = force.project(self.kinds[j]);
                b[(j, i)] = b_ji;
                b[(i, j)] = b_ji;
            }
            if i > 0 {
                from_child = steps[i].body_to_parent(&composite);
            }
        }
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rotation() -> Matrix3<f64> {
        nalgebra::Rotation3::from_euler_angles(0.3, -1.1, 2.0).into_inner()
    }

    fn body() -> Body {
        let i = Matrix3::new(0.5, 0.02, -0.03, 0.02, 0.4, 0.05, -0.03, 0.05, 0.3);
        Body {
            m: 2.0,
            h: Vector3::new(0.1, -0.2, 0.3),
            i: Symmetric::from_matrix(&i),
        }
    }

    fn full(i: &Symmetric) -> Matrix3<f64> {
        Matrix3::from_fn(|r, c| i.0[ENTRY[r][c]])
    }

    /// Every shortcut equals the full formula: `Rz Ī Rzᵀ` by the double
    /// angle, `P Ī Pᵀ` and `P v` by index, `E Ī Eᵀ` by six entries, a
    /// turned axis onto `z`, and the parallel-axis shift.
    #[test]
    fn shortcuts_match_the_matrices() {
        let i = full(&body().i);
        let (s, c) = 0.7f64.sin_cos();
        let rz = nalgebra::Rotation3::from_euler_angles(0.0, 0.0, 0.7).into_inner();
        let err = (full(&body().i.rotated_about_z(s, c)) - rz * i * rz.transpose()).amax();
        assert!(err < 1e-15, "Rz: {err:e}");
        let e = rotation();
        let err = (full(&body().i.rotated(&e)) - e * i * e.transpose()).amax();
        assert!(err < 1e-15, "E: {err:e}");
        // A quarter turn about x (row form: (x, −z, y)) and a cyclic swap.
        for (from, sign) in [
            ([0, 2, 1], [1.0, -1.0, 1.0]),
            ([2, 0, 1], [-1.0, 1.0, -1.0]),
        ] {
            let p = SignedPermutation::new(from, sign);
            let m = Matrix3::from_fn(|r, c| if c == from[r] { sign[r] } else { 0.0 });
            let err = (full(&p.congruence(&body().i)) - m * i * m.transpose()).amax();
            assert_eq!(err, 0.0);
            let v = Vector3::new(1.0, 2.0, 3.0);
            assert_eq!(p.apply(&v), m * v);
        }
        for u in [
            Vector3::new(0.6, 0.0, 0.8),
            Vector3::new(0.36, -0.48, -0.8),
            Vector3::new(0.0, 0.0, -1.0),
            Vector3::new(0.0, 1.0, 0.0),
            Vector3::new(-1.0, 0.0, 0.0),
        ] {
            let a = turn_to_axis(&u);
            assert!((a.column(2) - u).amax() < 1e-15);
            assert!((a.transpose() * a - Matrix3::identity()).amax() < 1e-15);
            assert!((a.determinant() - 1.0).abs() < 1e-15);
        }
        assert_eq!(turn_to_axis(&Vector3::z()), Matrix3::identity());
        // Shifted: Σ m (|r'|² 1 − r' r'ᵀ) of a body of point masses.
        let points = [
            (1.5, Vector3::new(0.1, 0.2, -0.3)),
            (0.5, Vector3::new(-0.4, 0.0, 0.2)),
        ];
        let of = |shift: Vector3<f64>| {
            points.iter().fold(
                Body {
                    m: 0.0,
                    h: Vector3::zeros(),
                    i: Symmetric([0.0; 6]),
                },
                |sum, (m, r)| {
                    let r = r + shift;
                    sum.add(&Body {
                        m: *m,
                        h: r * *m,
                        i: Symmetric::from_matrix(
                            &((Matrix3::identity() * r.dot(&r) - r * r.transpose()) * *m),
                        ),
                    })
                },
            )
        };
        let p = Vector3::new(0.3, -0.1, 0.25);
        let (shifted, direct) = (of(Vector3::zeros()).shifted(&p), of(p));
        assert!((shifted.h - direct.h).amax() < 1e-15);
        assert!((full(&shifted.i) - full(&direct.i)).amax() < 1e-15);
    }
}
