//! The backward half of the analytical derivatives of the recursive
//! Newton–Euler algorithm (Carpentier & Mansard, RSS 2018, eq. 13): from
//! each joint's motion axis, `Ψ̇`, `Ψ̈` and the composites of its subtree,
//! the entries of `∂τ/∂q` and `∂τ/∂q̇` are dot products of spatial vectors.
//! The forward pass and the composites are `symdyn-model`'s
//! `rnea_derivatives`.
//!
//! Generated code on large arms computes the [`Stage`] as straight-line
//! code and calls [`assemble`] for the rest: unrolled, the rest is a third
//! of the function, and a function that no longer fits the instruction
//! cache runs at half speed.
//!
//! Spatial vectors are `[T; 6]`, motions `(ω, v)` and forces `(n, f)`, so
//! that a motion paired with a force is a plain dot product; all are in
//! world axes about the world origin.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

use crate::OpCount;
use crate::pair::{self, Lanes, PairOf};
use crate::spatial::Field;

/// Per joint `j`: `S_j` its motion axis, `Ψ̇_j = v_λ × S_j`,
/// `Ψ̈_j = a_λ × S_j + v_λ × Ψ̇_j`, and `I^C`, `B^C`, `F`, the composite
/// inertia, Coriolis map and wrench of the bodies `k ≥ j`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stage<T, const N: usize> {
    /// `S_j`.
    pub axis: [[T; 6]; N],
    /// `Ψ̇_j`.
    pub psi_dot: [[T; 6]; N],
    /// `Ψ̈_j`.
    pub psi_ddot: [[T; 6]; N],
    /// `I^C_j` as mass, first moment `h` (3) and the rotational inertia's
    /// upper triangle `xx, xy, xz, yy, yz, zz`: `I x = (Ī x_ω + h × x_v, m x_v − h × x_ω)`.
    pub inertia: [[T; 10]; N],
    /// `B^C_j` as `B₁₁` row by row (9) and `b₂₁` (3): `B x = (B₁₁ x_ω, b₂₁ × x_ω)`
    /// (a body's Coriolis map reads only the angular half of `x`, see
    /// `symdyn-model`'s `rnea_derivatives`).
    pub coriolis: [[T; 12]; N],
    /// `F_j`.
    pub force: [[T; 6]; N],
}

impl<T: Copy, const N: usize> Stage<T, N> {
    /// The field names and the entries per joint of each, in the order of
    /// [`Stage::entries`].
    pub const FIELDS: [(&'static str, usize); 6] = [
        ("axis", 6),
        ("psi_dot", 6),
        ("psi_ddot", 6),
        ("inertia", 10),
        ("coriolis", 12),
        ("force", 6),
    ];

    /// Every entry: field by field (as [`Stage::FIELDS`]), joint by joint.
    pub fn entries<'a>(&'a self) -> impl Iterator<Item = T> + 'a {
        let flat = |field: &'a [[T; 6]; N]| field.as_flattened().iter().copied();
        [&self.axis, &self.psi_dot, &self.psi_ddot]
            .into_iter()
            .flat_map(flat)
            .chain(self.inertia.as_flattened().iter().copied())
            .chain(self.coriolis.as_flattened().iter().copied())
            .chain(flat(&self.force))
    }
}

/// A spatial vector's halves.
fn halves<T: Field>(x: &[T; 6]) -> (Vector3<T>, Vector3<T>) {
    (
        Vector3::new(x[0], x[1], x[2]),
        Vector3::new(x[3], x[4], x[5]),
    )
}

fn join<T: Field>(top: Vector3<T>, bottom: Vector3<T>) -> [T; 6] {
    [top.x, top.y, top.z, bottom.x, bottom.y, bottom.z]
}

fn dot<T: Field>(a: &[T; 6], b: &[T; 6]) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] + a[4] * b[4] + a[5] * b[5]
}

/// `I^C` as [`Stage::inertia`] holds it: mass, first moment, and the upper
/// triangle `xx, xy, xz, yy, yz, zz` of the (symmetric) rotational inertia.
pub fn inertia_entries<T: Field>(mass: T, h: &Vector3<T>, rotational: &Matrix3<T>) -> [T; 10] {
    let r = rotational;
    [
        mass,
        h.x,
        h.y,
        h.z,
        r[(0, 0)],
        r[(0, 1)],
        r[(0, 2)],
        r[(1, 1)],
        r[(1, 2)],
        r[(2, 2)],
    ]
}

/// `B^C` as [`Stage::coriolis`] holds it: `B₁₁` row by row, then `b₂₁`.
pub fn coriolis_entries<T: Field>(b11: &Matrix3<T>, b21: &Vector3<T>) -> [T; 12] {
    let b = b11;
    [
        b[(0, 0)],
        b[(0, 1)],
        b[(0, 2)],
        b[(1, 0)],
        b[(1, 1)],
        b[(1, 2)],
        b[(2, 0)],
        b[(2, 1)],
        b[(2, 2)],
        b21.x,
        b21.y,
        b21.z,
    ]
}

/// A composite of [`Stage`] unpacked (the inverse of [`inertia_entries`]
/// and [`coriolis_entries`]).
struct Composite<T: Field> {
    mass: T,
    h: Vector3<T>,
    rotational: Matrix3<T>,
    b11: Matrix3<T>,
    b21: Vector3<T>,
}

impl<T: Field> Composite<T> {
    fn new<const N: usize>(stage: &Stage<T, N>, j: usize) -> Self {
        let [m, hx, hy, hz, xx, xy, xz, yy, yz, zz] = stage.inertia[j];
        let b = &stage.coriolis[j];
        Composite {
            mass: m,
            h: Vector3::new(hx, hy, hz),
            rotational: Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz),
            b11: Matrix3::new(b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7], b[8]),
            b21: Vector3::new(b[9], b[10], b[11]),
        }
    }

    fn all<const N: usize>(stage: &Stage<T, N>) -> [Self; N] {
        core::array::from_fn(|j| Composite::new(stage, j))
    }

    /// Each joint's row `I^C_i S_i`, which `B` and the backward loops share.
    fn rows<const N: usize>(composites: &[Self; N], stage: &Stage<T, N>) -> [[T; 6]; N] {
        core::array::from_fn(|i| composites[i].inertia(&stage.axis[i]))
    }

    /// `I x = (Ī x_ω + h × x_v, m x_v − h × x_ω)`.
    fn inertia(&self, x: &[T; 6]) -> [T; 6] {
        let (w, v) = halves(x);
        join(
            mat_vec(&self.rotational, &w) + self.h.cross(&v),
            v * self.mass - self.h.cross(&w),
        )
    }

    /// [`Composite::inertia`] of both lanes.
    fn inertia_pairs<P: PairOf<T>>(&self, x: &[P; 6]) -> [P; 6] {
        let s = P::splat;
        let (r, h) = (&self.rotational, &self.h);
        let (w, v) = (&x[..3], &x[3..]);
        let h_cross = |u: &[P]| {
            [
                s(h.y) * u[2] - s(h.z) * u[1],
                s(h.z) * u[0] - s(h.x) * u[2],
                s(h.x) * u[1] - s(h.y) * u[0],
            ]
        };
        let (hv, hw) = (h_cross(v), h_cross(w));
        let m = s(self.mass);
        core::array::from_fn(|k| {
            if k < 3 {
                s(r[(k, 0)]) * w[0] + s(r[(k, 1)]) * w[1] + s(r[(k, 2)]) * w[2] + hv[k]
            } else {
                m * v[k - 3] - hw[k - 3]
            }
        })
    }

    /// `B x = (B₁₁ x_ω, b₂₁ × x_ω)` on both lanes, from their angular halves.
    fn coriolis_pairs<P: PairOf<T>>(&self, w: &[P; 3]) -> [P; 6] {
        let s = P::splat;
        let (b, c) = (&self.b11, &self.b21);
        let cross = [
            s(c.y) * w[2] - s(c.z) * w[1],
            s(c.z) * w[0] - s(c.x) * w[2],
            s(c.x) * w[1] - s(c.y) * w[0],
        ];
        core::array::from_fn(|k| {
            if k < 3 {
                s(b[(k, 0)]) * w[0] + s(b[(k, 1)]) * w[1] + s(b[(k, 2)]) * w[2]
            } else {
                cross[k - 3]
            }
        })
    }

    /// The moment half of `Bᵀ s` (its force half is zero): `B₁₁ᵀ s_ω + s_v × b₂₁`.
    fn coriolis_transpose(&self, s: &[T; 6]) -> Vector3<T> {
        let (w, v) = halves(s);
        mat_vec(&self.b11.transpose(), &w) + v.cross(&self.b21)
    }
}

/// `s ×* F` (Featherstone eq. 2.32).
fn cross_force<T: Field>(s: &[T; 6], force: &[T; 6]) -> [T; 6] {
    let ((w, v), (n, f)) = (halves(s), halves(force));
    join(w.cross(&n) + v.cross(&f), w.cross(&f))
}

/// `M x` (the `Field` bound has no `One`, which nalgebra's product asks for).
fn mat_vec<T: Field>(m: &Matrix3<T>, x: &Vector3<T>) -> Vector3<T> {
    Vector3::from_fn(|r, _| m[(r, 0)] * x.x + m[(r, 1)] * x.y + m[(r, 2)] * x.z)
}

fn add<T: Field>(a: [T; 6], b: [T; 6]) -> [T; 6] {
    core::array::from_fn(|k| a[k] + b[k])
}

/// `(∂τ/∂q, ∂τ/∂q̇)` (eq. 13): for `j ≤ i`
/// `∂τ_i/∂q_j = (I^C_i S_i) · Ψ̈_j + (B^Cᵀ_i S_i) · Ψ̇_j` and
/// `∂τ_i/∂q̇_j = 2 (I^C_i S_i) · Ψ̇_j + (B^Cᵀ_i S_i) · S_j` (`I^C` is
/// symmetric); above the diagonal (`k < i`) `∂τ_k/∂q_i = S_k · (S_i ×* F_i
/// + I^C_i Ψ̈_i + B^C_i Ψ̇_i)` and `∂τ_k/∂q̇_i = S_k · (2 I^C_i Ψ̇_i + B^C_i S_i)`,
/// the subtree of `i` moved by `q_i` and by `q̇_i`.
///
/// Inlined whole into its caller: generated code calls it through the
/// facade's `symdyn::rnea_derivatives`, a function of its own compiled on
/// both instruction sets of `symdyn::simd`.
#[inline(always)]
#[must_use]
pub fn assemble<T: Lanes, const N: usize>(
    stage: &Stage<T, N>,
) -> (SMatrix<T, N, N>, SMatrix<T, N, N>) {
    let composites = Composite::all(stage);
    let rows = Composite::rows(&composites, stage);
    let mut d_q = SMatrix::<T, N, N>::zeros();
    let mut d_qd = SMatrix::<T, N, N>::zeros();
    backward(
        stage,
        &composites,
        &rows,
        &stage.psi_ddot,
        &stage.force,
        d_q.as_mut_slice(),
        d_qd.as_mut_slice(),
    );
    (d_q, d_qd)
}

/// The loops of [`assemble`] into column-major `n × n` slices, from the
/// composites unpacked, their rows `I^C_i S_i`, and `Ψ̈` and `F` passed
/// apart (the staged `∂q̈` corrects them for `q̈`).
///
/// Each `∂τ/∂q` entry is computed with its `∂τ/∂q̇` twin in the two lanes
/// of a [`Pair`]: the lanes `(Ψ̈_j, 2 Ψ̇_j)` and `(Ψ̇_j, S_j)` against one row
/// give both entries of `(i, j)`, and one composite applied to them gives
/// both subtree terms. Over slices, so that they stay loops (unrolled at a
/// fixed `N` they would be a third of a large arm's derivative function);
/// inlined into [`assemble`] and [`forward_dynamics_derivatives`], which
/// generated code reaches through the facade's own (not inlined) functions,
/// so that it is compiled for the instruction set the caller runs on.
#[inline(always)]
fn backward<T: Lanes, const N: usize>(
    stage: &Stage<T, N>,
    composites: &[Composite<T>; N],
    rows: &[[T; 6]; N],
    psi_ddot: &[[T; 6]; N],
    force: &[[T; 6]; N],
    d_q: &mut [T],
    d_qd: &mut [T],
) {
    let n = stage.axis.len();
    let at = |r: usize, c: usize| c * n + r;
    let (pair, splat) = (T::Pair::new, T::Pair::splat);
    let motion: [[T::Pair; 6]; N] = core::array::from_fn(|j| {
        let psi_dot = &stage.psi_dot[j];
        core::array::from_fn(|k| pair(psi_ddot[j][k], psi_dot[k] + psi_dot[k]))
    });
    let angular: [[T::Pair; 3]; N] = core::array::from_fn(|j| {
        core::array::from_fn(|k| pair(stage.psi_dot[j][k], stage.axis[j][k]))
    });
    let axis: [[T::Pair; 6]; N] = core::array::from_fn(|j| stage.axis[j].map(splat));
    for i in 0..n {
        let composite = &composites[i];
        let row_inertia = rows[i].map(splat);
        let c = composite.coriolis_transpose(&stage.axis[i]);
        let row_coriolis = [c.x, c.y, c.z].map(splat);
        // Eq. 13, j ≤ i: (∂τ_i/∂q_j, ∂τ_i/∂q̇_j) = I^C_i S_i · (Ψ̈_j, 2Ψ̇_j) + B^Cᵀ_i S_i · (Ψ̇_j, S_j).
        for j in 0..=i {
            let [dq, dqd] = (pair::dot(&row_inertia, &motion[j])
                + pair::dot(&row_coriolis, &angular[j]))
            .lanes();
            d_q[at(i, j)] = dq;
            d_qd[at(i, j)] = dqd;
        }
        if i == 0 {
            // No joint above the first: its subtree terms would be unused.
            continue;
        }
        // Eq. 13, k < i: S_k · (S_i ×* F_i + I^C_i Ψ̈_i + B^C_i Ψ̇_i, 2 I^C_i Ψ̇_i + B^C_i S_i).
        let moved = cross_force(&stage.axis[i], &force[i]);
        let inertial = composite.inertia_pairs(&motion[i]);
        let coriolis = composite.coriolis_pairs(&angular[i]);
        let subtree: [T::Pair; 6] =
            core::array::from_fn(|k| (inertial[k] + coriolis[k]).add_first(moved[k]));
        for k in 0..i {
            let [dq, dqd] = pair::dot(&axis[k], &subtree).lanes();
            d_q[at(k, i)] = dq;
            d_qd[at(k, i)] = dqd;
        }
    }
}

/// `(∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ = B⁻¹)` at `q̈ = FD(q, q̇, τ)`, from the stage
/// at `q̈ = 0` (`tau` is the torque less the drive friction, `armature` and
/// `viscous` the drives'):
///
/// 1. `B_ij = (I^C_i S_i) · S_j + δ_ij armature_i` for `i ≥ j` (the CRBA in
///    world axes) and `n_i = S_i · F_i`, the torque at `q̈ = 0`;
/// 2. `B⁻¹` by `LDLᵀ` ([`crate::cholesky`]) and `q̈ = B⁻¹ (τ − n)`;
/// 3. the stage at `q̈`: the accelerations grow by `A_j = Σ_{k ≤ j} S_k q̈_k`,
///    so `Ψ̈_j += A_{j−1} × S_j` and the composite wrench
///    `F_j += I^C_j A_{j−1} + Σ_{m ≥ j} (I^C_m S_m) q̈_m`;
/// 4. `∂τ` by [`assemble`], the viscous friction on `∂τ/∂q̇`'s diagonal, and
///    `∂q̈/∂x = −B⁻¹ ∂τ/∂x` (differentiating `B q̈ + n + τ_f = τ`).
///
/// Every entry is NaN when `B` is not positive definite.
///
/// Inlined whole into its caller, as [`assemble`].
#[inline(always)]
#[must_use]
pub fn forward_dynamics_derivatives<const N: usize>(
    stage: &Stage<f64, N>,
    tau: &SVector<f64, N>,
    armature: &[f64; N],
    viscous: &[f64; N],
) -> (SMatrix<f64, N, N>, SMatrix<f64, N, N>, SMatrix<f64, N, N>) {
    let composites = Composite::all(stage);
    let rows = Composite::rows(&composites, stage);
    let mut b = SMatrix::<f64, N, N>::zeros();
    for i in 0..N {
        for j in 0..=i {
            b[(i, j)] = dot(&rows[i], &stage.axis[j]);
            b[(j, i)] = b[(i, j)];
        }
        b[(i, i)] += armature[i];
    }
    let Some(b_inv) = crate::cholesky::spd_inverse(&b) else {
        let nan = SMatrix::from_element(f64::NAN);
        return (nan, nan, nan);
    };
    let bias = SVector::<f64, N>::from_fn(|i, _| dot(&stage.axis[i], &stage.force[i]));
    let qdd = b_inv * (tau - bias);
    let (mut psi_ddot, mut force) = (stage.psi_ddot, stage.force);
    let mut reach = [0.0; 6];
    for j in 0..N {
        let (a, s) = (halves(&reach), halves(&stage.axis[j]));
        // A_{j−1} × S_j (Featherstone eq. 2.31).
        let cross = join(a.0.cross(&s.0), a.0.cross(&s.1) + a.1.cross(&s.0));
        psi_ddot[j] = add(psi_ddot[j], cross);
        force[j] = add(force[j], composites[j].inertia(&reach));
        reach = add(reach, stage.axis[j].map(|x| x * qdd[j]));
    }
    let mut subtree = [0.0; 6];
    for j in (0..N).rev() {
        subtree = add(subtree, rows[j].map(|x| x * qdd[j]));
        force[j] = add(force[j], subtree);
    }
    let mut d_q = SMatrix::<f64, N, N>::zeros();
    let mut d_qd = SMatrix::<f64, N, N>::zeros();
    backward(
        stage,
        &composites,
        &rows,
        &psi_ddot,
        &force,
        d_q.as_mut_slice(),
        d_qd.as_mut_slice(),
    );
    for (i, v) in viscous.iter().enumerate() {
        d_qd[(i, i)] += v;
    }
    let (dqdd_dq, dqdd_dqd) = neg_products(&b_inv, &d_q, &d_qd);
    (dqdd_dq, dqdd_dqd, b_inv)
}

/// `(−A X, −A Y)`, column by column: each column of `A` is loaded once for
/// both products and scaled by the entries of `X` and `Y` (whole columns
/// at a time, which LLVM keeps in SIMD registers; nalgebra's general
/// product took twice as long on two 6 × 6 products here).
#[inline(always)]
fn neg_products<const N: usize>(
    a: &SMatrix<f64, N, N>,
    x: &SMatrix<f64, N, N>,
    y: &SMatrix<f64, N, N>,
) -> (SMatrix<f64, N, N>, SMatrix<f64, N, N>) {
    let a = &a.data.0;
    let (x, y) = (&x.data.0, &y.data.0);
    let mut ax = [[0.0; N]; N];
    let mut ay = [[0.0; N]; N];
    for j in 0..N {
        for k in 0..N {
            let (u, v) = (-x[j][k], -y[j][k]);
            for r in 0..N {
                ax[j][r] += a[k][r] * u;
                ay[j][r] += a[k][r] * v;
            }
        }
    }
    (
        SMatrix::from_data(nalgebra::ArrayStorage(ax)),
        SMatrix::from_data(nalgebra::ArrayStorage(ay)),
    )
}

/// The arithmetic [`forward_dynamics_derivatives`] does for `n` joints
/// beyond [`assemble`]'s (whose rows `I^C S` it shares), as its formulas
/// are written: `B` and `n` (a 6-term dot per entry), the `LDLᵀ` inverse
/// (about `n³/2` multiply–adds and `n` divisions), `q̈` (a
/// matrix–vector product), the stage at `q̈` (54 mul, 57 add per joint),
/// the viscous diagonal and the two products by `−B⁻¹` (whose negation is
/// not counted).
#[must_use]
pub const fn forward_dynamics_ops(n: u32) -> OpCount {
    let lower = n * (n + 1) / 2;
    let cholesky = n * n * n / 2;
    let dots = lower + n;
    OpCount {
        mul: dots * 6 + cholesky + n * n + n * 54 + 2 * n * n * n,
        add: dots * 5
            + n
            + cholesky
            + n
            + n * n.saturating_sub(1)
            + n * 57
            + n
            + 2 * n * n * n.saturating_sub(1),
        div: n,
        ..OpCount::ZERO
    }
}

/// The arithmetic [`assemble`] does for `n` joints, as its formulas are
/// written, counting each lane of a [`PairOf`] operation (a dot product of
/// two 6-vectors is 6 multiplications and 5 additions, a cross product 6
/// and 3, `Ī x` 9 and 6).
#[must_use]
pub const fn assemble_ops(n: u32) -> OpCount {
    let lower = n * (n + 1) / 2;
    let upper = n * n.saturating_sub(1) / 2;
    // Per joint: I S (9 + 6 + 3 + 6 mul, 6 + 3 + 3 + 3 add), Bᵀ S (9 + 6,
    // 6 + 3 + 3) and the doubled Ψ̇ (6 add); per joint below the first (the
    // first has no joint above it): S ×* F (18, 9 + 3 + 3), I on both lanes
    // (48, 30), B on both lanes (30, 18) and the subtree's two lane-wise
    // sums (24 add).
    let (per_joint_mul, per_joint_add) = (24 + 15, 15 + 12 + 6);
    let (subtree_mul, subtree_add) = (18 + 48 + 30, 15 + 30 + 18 + 24);
    let below_first = n.saturating_sub(1);
    OpCount {
        // Per lower entry: a 6- and a 3-term dot on both lanes and their
        // sum; per upper entry one 6-term dot on both lanes.
        mul: n * per_joint_mul + below_first * subtree_mul + lower * 18 + upper * 12,
        add: n * per_joint_add + below_first * subtree_add + lower * 16 + upper * 10,
        ..OpCount::ZERO
    }
}
