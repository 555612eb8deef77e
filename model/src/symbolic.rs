//! The symbolic derivation: the generic algorithms run on `Expr`, giving the
//! expression of every model output for code generation.
//!
//! Symbols: `q1..qN`, `qd1..qdN`, `qdd1..qddN`; for the regressor the
//! inertial parameters of link `i` (1-based) `m{i}, mx{i}, my{i}, mz{i},
//! Ixx{i}, Ixy{i}, Ixz{i}, Iyy{i}, Iyz{i}, Izz{i}` (first moments and inertia
//! about the link frame origin, link axes; see [`ChainLink`]). Constants stay
//! exact where the spec is (`"pi/2"`), and terms multiplied by exact zeros
//! never exist.

use nalgebra::{DMatrix, DVector, Matrix4, SMatrix, SVector};
use symdyn_expr::Expr;

use crate::chain::{Chain, ChainLink, PARAMS_PER_LINK};
use crate::error::ModelError;
use crate::euler::{EulerKind, analytic_jacobian_unchecked};
use crate::kinematics::forward_kinematics;
use crate::spec::{Drive, MAX_DOF, Spec};
use crate::{energy, jacobian, rne};

/// The expression of every output of one robot. Matrices are `nalgebra`
/// dynamic matrices (the DOF is a run-time value here).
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
    /// End-effector pose `T_E(q)` (4×4, world frame).
    pub end_effector: Matrix4<Expr>,
    /// World pose of each link frame.
    pub frames: Vec<Matrix4<Expr>>,
    /// Geometric Jacobian `J(q)`, 6×N, rows `[v; ω]`.
    pub jacobian: DMatrix<Expr>,
    /// `J̇(q, q̇)`, the time derivative of `J`'s graph.
    pub jacobian_dot: DMatrix<Expr>,
    /// Analytical Jacobian for ZYZ angles (singular where `sin θ = 0`).
    pub analytic_jacobian_zyz: DMatrix<Expr>,
    /// Analytical Jacobian for roll–pitch–yaw angles (singular where `cos θ = 0`).
    pub analytic_jacobian_rpy: DMatrix<Expr>,
    /// `B(q)`, armature included, column `j` = `RNE(q, 0, e_j)` without
    /// gravity (see [`mass_matrix_by_columns`]).
    pub mass_matrix: DMatrix<Expr>,
    /// `Ḃ(q, q̇) = Σ_k ∂B/∂q_k q̇_k`.
    pub mass_matrix_dot: DMatrix<Expr>,
    /// `C(q, q̇)` by Christoffel symbols (ERRATA item 6).
    pub coriolis: DMatrix<Expr>,
    /// `g(q) = RNE(q, 0, 0)`.
    pub gravity: DVector<Expr>,
    /// `τ(q, q̇, q̈)` by the symbolic RNE: rigid body plus armature, without
    /// friction (see [`Derivation::drives`]).
    pub tau: DVector<Expr>,
    /// Kinetic energy `T(q, q̇)`.
    pub kinetic_energy: Expr,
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
/// (Walker–Orin). Symbolically this beats the world-frame CRBA of
/// [`crate::crba::mass_matrix`] (Puma 560: 332 against 676 multiplications) and its
/// link-frame recursion makes structural zeros exact (the study arm's `B₁₂`).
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

fn derive_n<const N: usize>(spec: &Spec) -> Result<Derivation, ModelError> {
    let chain = Chain::<Expr, N>::from_spec(spec)?;
    let (q, qd, qdd) = (symbols::<N>("q"), symbols::<N>("qd"), symbols::<N>("qdd"));
    let zero = SVector::<Expr, N>::zeros();
    let pairs: Vec<(Expr, Expr)> = (0..N).map(|i| (q[i], qd[i])).collect();

    let kin = forward_kinematics(&chain, &q);
    let ee = kin.end_effector;
    let jac = jacobian::point_jacobian(&chain, &kin, N - 1, &ee.translation);
    let jacobian_dot = jac.map(|e| e.time_derivative(&pairs));
    let b = mass_matrix_by_columns(&chain, &q);
    // ∂B/∂q_k once; Ḃ and the Christoffel symbols share them.
    let db: Vec<SMatrix<Expr, N, N>> = (0..N).map(|k| b.map(|e| e.diff(q[k]))).collect();
    let mut b_dot = SMatrix::<Expr, N, N>::zeros();
    for (k, dbk) in db.iter().enumerate() {
        b_dot += dbk * qd[k];
    }
    let half = Expr::rational(1, 2);
    let coriolis = SMatrix::<Expr, N, N>::from_fn(|i, j| {
        let terms: Vec<Expr> = (0..N)
            .map(|k| (db[k][(i, j)] + db[j][(i, k)] - db[i][(j, k)]) * half * qd[k])
            .collect();
        Expr::sum_of(&terms)
    });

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

    Ok(Derivation {
        dof: N,
        q: q.iter().copied().collect(),
        qd: qd.iter().copied().collect(),
        qdd: qdd.iter().copied().collect(),
        end_effector: ee.to_homogeneous(),
        frames: kin.links.iter().map(|p| p.to_homogeneous()).collect(),
        jacobian: dynamic(&jac),
        jacobian_dot: dynamic(&jacobian_dot),
        analytic_jacobian_zyz: dynamic(&analytic_jacobian_unchecked(
            EulerKind::Zyz,
            &ee.rotation,
            &jac,
        )),
        analytic_jacobian_rpy: dynamic(&analytic_jacobian_unchecked(
            EulerKind::Rpy,
            &ee.rotation,
            &jac,
        )),
        mass_matrix: dynamic(&b),
        mass_matrix_dot: dynamic(&b_dot),
        coriolis: dynamic(&coriolis),
        gravity: DVector::from_iterator(
            N,
            rne::rne(&chain, &q, &zero, &zero, true).iter().copied(),
        ),
        tau: DVector::from_iterator(N, rne::rne(&chain, &q, &qd, &qdd, true).iter().copied()),
        kinetic_energy: energy::kinetic_energy(&chain, &q, &qd),
        potential_energy: energy::potential_energy(&chain, &q),
        regressor,
        parameters,
        parameter_values,
        drives: spec.joints.iter().map(|j| j.drive).collect(),
    })
}
