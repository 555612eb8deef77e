//! The symbolic derivation: the generic algorithms run on `Expr`, giving the
//! expression of every model output for code generation. This is the only
//! place a quantity is derived; where two algorithms give the same quantity
//! both are kept, named ([`Algorithm`]), and the code generator emits the
//! cheaper per entry.
//!
//! Symbols: `q1..qN`, `qd1..qdN`, `qdd1..qddN`, `tau1..tauN` (forward
//! dynamics: the joint torque less the drive friction); for the regressor
//! the inertial parameters of link `i` (1-based) `m{i}, mx{i}, my{i}, mz{i},
//! Ixx{i}, Ixy{i}, Ixz{i}, Iyy{i}, Iyz{i}, Izz{i}` (first moments and inertia
//! about the link frame origin, link axes; see [`ChainLink`]). Constants stay
//! exact where the spec is (`"pi/2"`), and terms multiplied by exact zeros
//! never exist.

mod algorithm;
mod dynamics;

use nalgebra::{DMatrix, DVector, Matrix4, SMatrix, SVector};
use symdyn_expr::Expr;

use crate::chain::{Chain, ChainLink, PARAMS_PER_LINK};
use crate::error::ModelError;
use crate::kinematics::forward_kinematics;
use crate::spec::{Drive, MAX_DOF, Spec};
use crate::{crba, energy, gravity, grouping, jacobian, kinematics, rne, rnea_derivatives};

pub use algorithm::{Algorithm, Forms, PairForms, primary};
pub use dynamics::{ldl, ldl_inverse, ldl_solve};
use symdyn_core::rnea_derivatives::assemble;

/// The expression of every output of one robot. Matrices are `nalgebra`
/// dynamic matrices (the DOF is a run-time value here). A quantity with
/// several derivations holds all of them, first the one the doc names.
#[derive(Clone, Debug)]
pub struct Derivation {
    /// Number of joints `N`.
    pub dof: usize,
    /// Joint position symbols `q1..qN`.
    pub q: Vec<Expr>,
    /// Joint velocity symbols `qd1..qdN`.
    pub qd: Vec<Expr>,
    /// Joint acceleration symbols `qdd1..qddN`.
    pub qdd: Vec<Expr>,
    /// Joint torque symbols `tau1..tauN` of [`Derivation::forward_dynamics`]
    /// (the applied torque less the drive friction `τ_f(q̇)`).
    pub tau_in: Vec<Expr>,
    /// The links behind the joint-space quantities (τ, C q̇, B, C, g, q̈,
    /// B⁻¹ and the derivatives): those whose τ is the cheaper.
    pub joint_space_links: JointSpaceLinks,
    /// End-effector pose `T_E(q)` (4×4, world frame), by the frames'
    /// recursion (whose rotations the Jacobian shares).
    pub end_effector: Matrix4<Expr>,
    /// `T_E(q)` alone: by the frames' recursion, and in balanced runs
    /// (from four joints).
    pub end_effector_forms: Forms,
    /// World pose of each link frame.
    pub frames: Vec<Matrix4<Expr>>,
    /// Geometric Jacobian `J(q)`, 6×N, rows `[v; ω]`.
    pub jacobian: DMatrix<Expr>,
    /// `J̇(q, q̇)`: the time derivative of `J`'s graph, and column by column
    /// from the axes' rates.
    pub jacobian_dot: Forms,
    /// `B(q)`, armature included: the CRBA, and RNE columns.
    pub mass_matrix: Forms,
    /// `Ḃ(q, q̇)`: `C + Cᵀ`, and the time derivative of `B`'s graph.
    pub mass_matrix_dot: Forms,
    /// `C(q, q̇)` (the Christoffel matrix, ERRATA item 6): `½ ∂/∂q̇` of the
    /// velocity torque, and the Christoffel symbols of `∂B/∂q`.
    pub coriolis: Forms,
    /// `C(q, q̇) q̇ = RNE(q, q̇, 0)` without gravity.
    pub coriolis_torque: DVector<Expr>,
    /// `g(q)` from composite first moments ([`gravity::gravity_torques`], equal to `RNE(q, 0, 0)`).
    pub gravity: DVector<Expr>,
    /// `τ(q, q̇, q̈)` by the symbolic RNE: rigid body plus armature, without
    /// friction (see [`Derivation::drives`]).
    pub tau: DVector<Expr>,
    /// `[∂τ/∂q, ∂τ/∂q̇]` of `τ + τ_f`: the RNE graph differentiated, and
    /// `τ = B q̈ + n` term by term; the viscous friction on the diagonal of
    /// `∂τ/∂q̇` (Coulomb friction is piecewise constant in `q̇`).
    pub tau_derivatives: PairForms,
    /// `q̈ = B⁻¹ (τ − C q̇ − g)` in the symbols `tau1..tauN` (which stand for
    /// `τ − τ_f`): an unrolled LDLᵀ of the CRBA's `B`, tip joint first, with
    /// `C q̇ + g` from one RNE pass.
    pub forward_dynamics: DVector<Expr>,
    /// `B⁻¹(q) = L⁻ᵀ D⁻¹ L⁻¹` from the same factorisation.
    pub mass_matrix_inverse: DMatrix<Expr>,
    /// `[∂q̈/∂q, ∂q̈/∂q̇]` at `q̈ = FD(q, q̇, τ)`: `−B⁻¹ ∂τ/∂(q, q̇)` (the
    /// derivative of `B q̈ + n(q, q̇) = τ − τ_f` at fixed `τ`), with either
    /// form of `∂τ`; `∂q̈/∂τ = B⁻¹`.
    pub forward_dynamics_derivatives: PairForms,
    /// The per-joint vectors of the analytical derivatives at `(q, q̇, q̈)`
    /// (the entries of `symdyn_core::rnea_derivatives::Stage`, in
    /// `Stage::entries` order), whose dot products give the
    /// `AnalyticRecursion` form of [`Derivation::tau_derivatives`] (friction
    /// excluded): large arms' generated code computes these and assembles
    /// the rest at run time.
    pub derivative_stage: Vec<Expr>,
    /// The same vectors at `q̈ = 0`, from which
    /// `symdyn_core::rnea_derivatives::forward_dynamics_derivatives` finds
    /// `B`, `q̈` and the vectors at `q̈` (they are affine in `q̈`).
    pub forward_dynamics_derivative_stage: Vec<Expr>,
    /// Kinetic energy `T(q, q̇)`: `½ q̇ᵀ RNE(q, 0, q̇)`, and the sum over links.
    pub kinetic_energy: Vec<(Algorithm, Expr)>,
    /// Potential energy `U(q)`.
    pub potential_energy: Expr,
    /// Regressor `Y(q, q̇, q̈)`, N×10N, with `τ − I_a q̈ = Y π`.
    pub regressor: DMatrix<Expr>,
    /// The parameter symbols `π`, link by link.
    pub parameters: Vec<Expr>,
    /// The robot's values of `π`, same order.
    pub parameter_values: Vec<f64>,
    /// Drive parameters per joint (friction is not polynomial: the generated
    /// code adds `viscous q̇ + coulomb(sign q̇)` itself).
    pub drives: Vec<Drive>,
}

/// Which links a [`Derivation`]'s joint-space quantities come from: both
/// give the same functions of `(q, q̇, q̈)`, at different costs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointSpaceLinks {
    /// The grouped inertial parameters (`crate::grouping`): fewer non-zero
    /// parameters, cheaper on most arms.
    Grouped,
    /// The physical links in their centroidal form, cheaper where the
    /// inertias about the centres of mass are diagonal and the grouping
    /// would fill them in (solid boxes on axis-aligned joints).
    Physical,
}

/// The parameter names of link `i` (0-based), in [`ChainLink::parameters`] order.
pub fn parameter_names(i: usize) -> [String; PARAMS_PER_LINK] {
    [
        "m", "mx", "my", "mz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz",
    ]
    .map(|p| format!("{p}{}", i + 1))
}

/// Validate the spec and derive every output.
///
/// Runs in the current thread's expression graph (call `symdyn_expr::reset()`
/// first for a fresh one).
pub fn derive(spec: &Spec) -> Result<Derivation, ModelError> {
    spec.validate()?;
    macro_rules! dispatch {
        ($($n:literal)*) => {
            match spec.dof() {
                $($n => derive_n::<$n>(spec),)*
                found => Err(ModelError::Dof { expected: MAX_DOF, found }),
            }
        };
    }
    dispatch!(1 2 3 4 5 6 7 8 9 10 11 12)
}

fn symbols<const N: usize>(prefix: &str) -> SVector<Expr, N> {
    SVector::from_fn(|i, _| Expr::sym(&format!("{prefix}{}", i + 1)))
}

fn dynamic<const R: usize, const C: usize>(m: &SMatrix<Expr, R, C>) -> DMatrix<Expr> {
    DMatrix::from_fn(R, C, |r, c| m[(r, c)])
}

/// `B(q)` column by column, `B e_j = RNE(q, 0, e_j)` without gravity
/// (Walker–Orin). Its link-frame recursion makes structural zeros exact
/// (the study arm's `B₁₂`) and usually folds further than the world-frame
/// CRBA; both are kept.
pub fn mass_matrix_by_columns<const N: usize>(
    chain: &Chain<Expr, N>,
    q: &SVector<Expr, N>,
) -> SMatrix<Expr, N, N> {
    let zero = SVector::<Expr, N>::zeros();
    let mut b = SMatrix::<Expr, N, N>::zeros();
    for j in 0..N {
        let mut e_j = zero;
        e_j[j] = Expr::int(1);
        let column = rne::rne(chain, q, &zero, &e_j, false);
        for i in j..N {
            b[(i, j)] = column[i];
            b[(j, i)] = column[i];
        }
    }
    b
}

/// The Christoffel matrix `C_ij = Σ_k c_ijk q̇_k`,
/// `c_ijk = ½ (∂b_ij/∂q_k + ∂b_ik/∂q_j − ∂b_jk/∂q_i)` (Siciliano eq. 7.45).
fn christoffel<const N: usize>(
    db: &[SMatrix<Expr, N, N>],
    qd: &SVector<Expr, N>,
) -> SMatrix<Expr, N, N> {
    let half = Expr::rational(1, 2);
    SMatrix::<Expr, N, N>::from_fn(|i, j| {
        let terms: Vec<Expr> = (0..N)
            .map(|k| (db[k][(i, j)] + db[j][(i, k)] - db[i][(j, k)]) * half * qd[k])
            .collect();
        Expr::sum_of(&terms)
    })
}

fn derive_n<const N: usize>(spec: &Spec) -> Result<Derivation, ModelError> {
    use Algorithm::*;
    let chain = Chain::<Expr, N>::from_spec(spec)?;
    let (q, qd, qdd) = (symbols::<N>("q"), symbols::<N>("qd"), symbols::<N>("qdd"));
    // Joint-space quantities from the links that give the cheaper τ: the
    // grouped parameters (fewer non-zero ones, the same τ, B, C, g) or the
    // physical links, whose centroidal form folds better where the
    // inertias about the centres of mass are diagonal and the grouping
    // fills them in (solid boxes on axis-aligned joints). The energies and
    // the regressor are always from the physical links.
    let (joint_space, joint_space_links, tau) = {
        let mut grouped = chain.clone();
        let links = grouping::grouped_links(&Chain::<f64, N>::from_spec(spec)?);
        for (link, g) in grouped.links.iter_mut().zip(links) {
            *link = ChainLink::from_parameters(&g.parameters().map(Expr::num));
        }
        let grouped_tau = rne::rne(&grouped, &q, &qd, &qdd, true);
        let physical_tau = rne::rne(&chain, &q, &qd, &qdd, true);
        if symdyn_expr::dag_cost(physical_tau.as_slice())
            < symdyn_expr::dag_cost(grouped_tau.as_slice())
        {
            (chain.clone(), JointSpaceLinks::Physical, physical_tau)
        } else {
            (grouped, JointSpaceLinks::Grouped, grouped_tau)
        }
    };
    let tau_in = symbols::<N>("tau");
    let zero = SVector::<Expr, N>::zeros();
    let pairs: Vec<(Expr, Expr)> = (0..N).map(|i| (q[i], qd[i])).collect();
    let half = Expr::rational(1, 2);

    let kin = forward_kinematics(&chain, &q);
    let ee = kin.end_effector;
    let jac = jacobian::point_jacobian(&chain, &kin, N - 1, &ee.translation);
    let jacobian_dot = vec![
        (
            GraphTimeDerivative,
            dynamic(&jac.map(|e| e.time_derivative(&pairs))),
        ),
        (AxisRates, dynamic(&jacobian::jacobian_dot(&chain, &q, &qd))),
    ];

    let b_columns = mass_matrix_by_columns(&joint_space, &q);
    // The composite-rigid-body B carries the composite inertias through the
    // chain's axial placements: fewer operations than the columns on every
    // shipped robot, so the factorisation and ∂B/∂q start from it.
    let b = crba::mass_matrix(&joint_space, &q);
    // Velocity torque h(q, q̇) = C q̇ = Γ(q̇, q̇): its q̇-Jacobian is 2C.
    let velocity_torque = rne::rne(&joint_space, &q, &qd, &zero, false);
    let c_rne = SMatrix::<Expr, N, N>::from_fn(|i, j| velocity_torque[i].diff(qd[j]) * half);
    // ∂B/∂q_k once; Ḃ and the Christoffel symbols share them.
    let db: Vec<SMatrix<Expr, N, N>> = (0..N).map(|k| b.map(|e| e.diff(q[k]))).collect();
    let mut b_dot = SMatrix::<Expr, N, N>::zeros();
    for (k, dbk) in db.iter().enumerate() {
        b_dot += dbk * qd[k];
    }
    let momentum = rne::rne(&chain, &q, &zero, &qd, false);
    let kinetic_by_momentum =
        Expr::sum_of(&(0..N).map(|i| qd[i] * momentum[i]).collect::<Vec<_>>()) * half;

    let gravity = gravity::gravity_torques(&joint_space, &q);
    let drives: Vec<Drive> = spec.joints.iter().map(|j| j.drive).collect();
    let with_viscous = |m: SMatrix<Expr, N, N>| {
        SMatrix::<Expr, N, N>::from_fn(|i, k| {
            if i == k && drives[i].viscous != 0.0 {
                m[(i, k)] + Expr::num(drives[i].viscous)
            } else {
                m[(i, k)]
            }
        })
    };
    let tau_dq = SMatrix::<Expr, N, N>::from_fn(|i, k| tau[i].diff(q[k]));
    let tau_dqd = with_viscous(SMatrix::<Expr, N, N>::from_fn(|i, k| tau[i].diff(qd[k])));
    // n = C q̇ + g by one RNE pass with gravity (q̈ = 0), not the sum of
    // the two passes above: one recursion instead of two (~15 % of q̈).
    let bias = rne::rne(&joint_space, &q, &qd, &zero, true);
    let dynamics = dynamics::forward(&b, &bias, &tau_in);
    // τ = B q̈ + n(q, q̇) term by term: ∂τ/∂q_k = (∂B/∂q_k) q̈ + ∂n/∂q_k with
    // the ∂B/∂q the Christoffel symbols already use, and ∂τ/∂q̇ = 2C.
    let bias_dq = SMatrix::<Expr, N, N>::from_fn(|i, k| bias[i].diff(q[k]));
    let split_dq = |qdd: &SVector<Expr, N>| {
        SMatrix::<Expr, N, N>::from_fn(|i, k| {
            let inertial: Vec<Expr> = (0..N).map(|j| db[k][(i, j)] * qdd[j]).collect();
            Expr::sum_of(&inertial) + bias_dq[(i, k)]
        })
    };
    let c_christoffel = christoffel(&db, &qd);
    let split_dqd = with_viscous(c_christoffel * Expr::int(2));
    // At q̈ = FD: B q̈ + n = τ − τ_f, so ∂q̈/∂x = −B⁻¹ ∂τ/∂x with q̈ fixed.
    let at_qdd: Vec<(Expr, Expr)> = (0..N).map(|i| (qdd[i], dynamics.qdd[i])).collect();
    let neg_inv = -dynamics.inverse;
    let fd_dq = neg_inv * tau_dq.map(|e| e.subs(&at_qdd));
    let fd_dqd = neg_inv * tau_dqd.map(|e| e.subs(&at_qdd));
    let split_fd_dq = neg_inv * split_dq(&dynamics.qdd);
    let split_fd_dqd = neg_inv * split_dqd;
    let (_, stage) = rnea_derivatives::rnea_derivative_stage(&joint_space, &q, &qd, &qdd);
    let (analytic_dq, analytic_dqd) = assemble(&stage);
    let analytic_dqd = with_viscous(analytic_dqd);
    let (_, fd_stage) =
        rnea_derivatives::rnea_derivative_stage(&joint_space, &q, &qd, &dynamics.qdd);
    let (analytic_fd_dq, analytic_fd_dqd) = assemble(&fd_stage);
    let (analytic_fd_dq, analytic_fd_dqd) = (
        neg_inv * analytic_fd_dq,
        neg_inv * with_viscous(analytic_fd_dqd),
    );

    // Below four joints the runs are one, the recursion itself.
    let mut end_effector_forms = vec![(FrameRecursion, dynamic(&ee.to_homogeneous()))];
    if N >= 4 {
        let runs = kinematics::end_effector_in_runs(&chain, &q).to_homogeneous();
        end_effector_forms.push((BalancedRuns, dynamic(&runs)));
    }

    let mut symbolic = chain.clone();
    let mut parameters = Vec::with_capacity(PARAMS_PER_LINK * N);
    let mut parameter_values = Vec::with_capacity(PARAMS_PER_LINK * N);
    for i in 0..N {
        let names = parameter_names(i);
        let p: [Expr; PARAMS_PER_LINK] = std::array::from_fn(|k| Expr::sym(&names[k]));
        parameters.extend_from_slice(&p);
        parameter_values.extend(ChainLink::<f64>::from_link(&spec.joints[i].link).parameters());
        symbolic.links[i] = ChainLink::from_parameters(&p);
        symbolic.joints[i].armature = Expr::int(0);
    }
    let tau_pi = rne::rne(&symbolic, &q, &qd, &qdd, true);
    let regressor = DMatrix::from_fn(N, PARAMS_PER_LINK * N, |i, k| tau_pi[i].diff(parameters[k]));
    let vector = |v: &SVector<Expr, N>| DVector::from_iterator(N, v.iter().copied());

    Ok(Derivation {
        dof: N,
        q: q.iter().copied().collect(),
        qd: qd.iter().copied().collect(),
        qdd: qdd.iter().copied().collect(),
        tau_in: tau_in.iter().copied().collect(),
        joint_space_links,
        end_effector: ee.to_homogeneous(),
        end_effector_forms,
        frames: kin.links.iter().map(|p| p.to_homogeneous()).collect(),
        jacobian: dynamic(&jac),
        jacobian_dot,
        mass_matrix: vec![(Crba, dynamic(&b)), (RneColumns, dynamic(&b_columns))],
        mass_matrix_dot: vec![
            (CoriolisSum, dynamic(&(c_rne + c_rne.transpose()))),
            (GraphTimeDerivative, dynamic(&b_dot)),
        ],
        coriolis: vec![
            (RneVelocityJacobian, dynamic(&c_rne)),
            (Christoffel, dynamic(&c_christoffel)),
        ],
        coriolis_torque: vector(&velocity_torque),
        gravity: vector(&gravity),
        tau: vector(&tau),
        tau_derivatives: vec![
            (RneGraphDerivative, [dynamic(&tau_dq), dynamic(&tau_dqd)]),
            (
                SplitDynamics,
                [dynamic(&split_dq(&qdd)), dynamic(&split_dqd)],
            ),
            (
                AnalyticRecursion,
                [dynamic(&analytic_dq), dynamic(&analytic_dqd)],
            ),
        ],
        forward_dynamics: vector(&dynamics.qdd),
        mass_matrix_inverse: dynamic(&dynamics.inverse),
        forward_dynamics_derivatives: vec![
            (RneGraphDerivative, [dynamic(&fd_dq), dynamic(&fd_dqd)]),
            (
                SplitDynamics,
                [dynamic(&split_fd_dq), dynamic(&split_fd_dqd)],
            ),
            (
                AnalyticRecursion,
                [dynamic(&analytic_fd_dq), dynamic(&analytic_fd_dqd)],
            ),
        ],
        derivative_stage: stage.entries().collect(),
        forward_dynamics_derivative_stage: rnea_derivatives::rnea_derivative_stage(
            &joint_space,
            &q,
            &qd,
            &zero,
        )
        .1
        .entries()
        .collect(),
        kinetic_energy: vec![
            (RneMomentum, kinetic_by_momentum),
            (LinkSum, energy::kinetic_energy(&chain, &q, &qd)),
        ],
        potential_energy: energy::potential_energy(&chain, &q),
        regressor,
        parameters,
        parameter_values,
        drives,
    })
}
