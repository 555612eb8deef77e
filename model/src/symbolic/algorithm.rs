//! The names of the derivations a quantity can come from, kept beside the
//! expressions so the emitted code can say which one it is.

use std::fmt;

use nalgebra::DMatrix;
use symdyn_expr::Expr;

/// One derivation of a quantity.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Algorithm {
    /// `B e_j = RNE(q, 0, e_j)` without gravity (Walker–Orin).
    RneColumns,
    /// The composite-rigid-body algorithm (Featherstone §6.2).
    Crba,
    /// `C = ½ ∂/∂q̇ RNE(q, q̇, 0)`: the velocity torque is the quadratic
    /// form of the Christoffel symbols, its `q̇`-Jacobian `2C`.
    RneVelocityJacobian,
    /// The Christoffel symbols of `∂B/∂q` (Siciliano eq. 7.45).
    Christoffel,
    /// `Ḃ = C + Cᵀ` (the Christoffel form's identity `Ḃ − 2C` skew).
    CoriolisSum,
    /// The time derivative `Σ_k ∂X/∂q_k q̇_k` of the quantity's graph.
    GraphTimeDerivative,
    /// `J̇` column by column from the axes' rates `ż_j = ω × z_j`.
    AxisRates,
    /// `T = ½ q̇ᵀ RNE(q, 0, q̇)` without gravity (`B q̇` by the recursion).
    RneMomentum,
    /// `T = Σ_i ½ (m_i v_ciᵀ v_ci + ω_iᵀ I_i ω_i)`.
    LinkSum,
    /// The derivatives of the Newton–Euler graph by the engine's `diff`.
    RneGraphDerivative,
    /// `τ = B q̈ + n(q, q̇)` differentiated term by term: `(∂B/∂q_k) q̈` from
    /// the CRBA, `∂n/∂q` from the recursion, `∂τ/∂q̇ = 2C` (Christoffel).
    SplitDynamics,
    /// The analytical derivatives of the Newton–Euler recursion (Carpentier
    /// & Mansard 2018), run on `Expr`.
    AnalyticRecursion,
    /// The frames' recursion `T_i = T_{i−1} · pre_i · M_i(q_i) · post_i`.
    FrameRecursion,
    /// Runs of two joints, each by the frames' recursion, multiplied as a
    /// balanced tree (`kinematics::end_effector_in_runs`).
    BalancedRuns,
}

impl Algorithm {
    /// A short phrase for documentation ("from …").
    pub fn describe(self) -> &'static str {
        match self {
            Algorithm::RneColumns => {
                "the Newton–Euler recursion, column j = RNE(q, 0, e_j) without gravity"
            }
            Algorithm::Crba => "the composite-rigid-body algorithm",
            Algorithm::RneVelocityJacobian => {
                "½ ∂/∂q̇ of the Newton–Euler velocity torque RNE(q, q̇, 0)"
            }
            Algorithm::Christoffel => "the Christoffel symbols of ∂B/∂q",
            Algorithm::CoriolisSum => "C + Cᵀ",
            Algorithm::GraphTimeDerivative => "the time derivative Σ_k ∂/∂q_k · q̇_k",
            Algorithm::AxisRates => "the joint axes' rates ż_j = ω × z_j",
            Algorithm::RneMomentum => "½ q̇ᵀ RNE(q, 0, q̇)",
            Algorithm::LinkSum => "the sum of the links' kinetic energies",
            Algorithm::RneGraphDerivative => "the Newton–Euler graph differentiated",
            Algorithm::AnalyticRecursion => {
                "the analytical derivatives of the Newton–Euler recursion (Carpentier & Mansard 2018)"
            }
            Algorithm::FrameRecursion => {
                "the frames' recursion T_i = T_{i−1} · pre_i · M_i(q_i) · post_i"
            }
            Algorithm::BalancedRuns => {
                "runs of two joints by the frames' recursion, their poses multiplied as a balanced tree"
            }
            Algorithm::SplitDynamics => {
                "τ = B q̈ + C q̇ + g differentiated term by term (the CRBA's ∂B/∂q q̈, the recursion's ∂(C q̇ + g)/∂q, ∂τ/∂q̇ = 2C)"
            }
        }
    }
}

impl fmt::Display for Algorithm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.describe())
    }
}

/// Equal expressions of one matrix quantity, each with its derivation.
pub type Forms = Vec<(Algorithm, DMatrix<Expr>)>;

/// Equal expressions of a pair of matrix quantities (`∂/∂q`, `∂/∂q̇`),
/// each with its derivation.
pub type PairForms = Vec<(Algorithm, [DMatrix<Expr>; 2])>;

/// The first (documented) form of a quantity.
///
/// # Panics
/// When `forms` is empty (every quantity of a derivation has a form).
pub fn primary(forms: &Forms) -> &DMatrix<Expr> {
    &forms[0].1
}
