//! The symbolic outputs codegen emits, as plain data: every entry an `Expr`
//! of the thread's graph in the symbols `q1..qN`, `qd1..qdN`, `qdd1..qddN`,
//! `tau1..tauN`. Quantities with several derivations keep each, named by
//! the model's [`Algorithm`]; emission picks the cheapest per entry.

use symdyn_expr::Expr;
pub use symdyn_model::symbolic::Algorithm;

/// A dense matrix of expressions, column-major (as nalgebra stores it).
#[derive(Clone, Debug)]
pub struct Mat {
    /// Rows.
    pub rows: usize,
    /// Columns.
    pub cols: usize,
    /// Entries, column by column.
    pub data: Vec<Expr>,
}

impl Mat {
    /// A matrix from a function of (row, column).
    pub fn from_fn(rows: usize, cols: usize, mut f: impl FnMut(usize, usize) -> Expr) -> Mat {
        let mut data = Vec::with_capacity(rows * cols);
        for c in 0..cols {
            for r in 0..rows {
                data.push(f(r, c));
            }
        }
        Mat { rows, cols, data }
    }

    /// Entry (row, column).
    pub fn get(&self, r: usize, c: usize) -> Expr {
        self.data[c * self.rows + r]
    }
}

/// Friction of one joint's drive, added to the inverse-dynamics torque:
/// `viscous · q̇ + (coulomb[0] if q̇ > 0, coulomb[1] if q̇ < 0, else 0)`.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Friction {
    /// Viscous coefficient.
    pub viscous: f64,
    /// `[τ_c⁺, τ_c⁻]`.
    pub coulomb: [f64; 2],
}

/// The analytical derivatives of the dynamics.
#[derive(Clone, Debug)]
pub struct Derivatives {
    /// `[∂τ/∂q, ∂τ/∂q̇]` (friction-free in `q`; viscous friction on the
    /// diagonal of `∂τ/∂q̇`), N×N each, in every derivation.
    pub tau: Vec<(Algorithm, [Mat; 2])>,
    /// `[∂q̈/∂q, ∂q̈/∂q̇]` at `q̈ = FD(q, q̇, τ)`, in the symbols
    /// `tau1..tauN` = `τ − τ_f`, in every derivation.
    pub qdd: Vec<(Algorithm, [Mat; 2])>,
    /// The analytical recursion's per-joint vectors at `(q, q̇, q̈)`
    /// (`symdyn_core::rnea_derivatives::Stage::entries` order), from which
    /// a large arm's `∂τ` is assembled at run time.
    pub tau_stage: Vec<Expr>,
    /// The same at `q̈ = 0`, from which a large arm's `∂q̈` is found at run time.
    pub qdd_stage: Vec<Expr>,
}

/// Everything one robot's code is made of.
#[derive(Clone, Debug)]
pub struct Outputs {
    /// Number of joints.
    pub dof: usize,
    /// Joint names, base to tip.
    pub joint_names: Vec<String>,
    /// `true` for a prismatic joint.
    pub prismatic: Vec<bool>,
    /// Each joint's position, velocity and effort limits, base to tip.
    pub limits: Vec<symdyn_model::Limits>,
    /// `T_i^B` for `i = 1..N`, 4×4.
    pub frames: Vec<Mat>,
    /// World → end effector (tool included), 4×4, by the frames' recursion
    /// (the analytical Jacobian's rotation, which shares the Jacobian's).
    pub fkine: Mat,
    /// The same pose alone, each derivation.
    pub fkine_forms: Vec<(Algorithm, Mat)>,
    /// Geometric Jacobian of the end effector, world frame, rows `[v; ω]`, 6×N.
    pub jacobian: Mat,
    /// Its time derivative (in `q`, `q̇`), each derivation.
    pub jacobian_dot: Vec<(Algorithm, Mat)>,
    /// `B(q)`, N×N symmetric, each derivation.
    pub mass_matrix: Vec<(Algorithm, Mat)>,
    /// `Ḃ(q, q̇)`, N×N symmetric, each derivation.
    pub mass_matrix_dot: Vec<(Algorithm, Mat)>,
    /// `C(q, q̇)`, the Christoffel matrix, N×N, each derivation.
    pub coriolis: Vec<(Algorithm, Mat)>,
    /// `C(q, q̇) q̇` by the recursion, N.
    pub coriolis_torque: Vec<Expr>,
    /// `g(q)`, N.
    pub gravity: Vec<Expr>,
    /// `τ(q, q̇, q̈)` of the symbolic Newton–Euler recursion (friction excluded), N.
    pub inverse_dynamics: Vec<Expr>,
    /// Per-joint friction (all zero: none).
    pub friction: Vec<Friction>,
    /// Per-joint drive armature (in `B`'s diagonal).
    pub armature: Vec<f64>,
    /// `q̈` of `B q̈ + C q̇ + g = tau1..tauN` (the symbols standing for `τ − τ_f`), N.
    pub forward_dynamics: Vec<Expr>,
    /// `B⁻¹(q)`, N×N symmetric.
    pub mass_matrix_inverse: Mat,
    /// The derivatives of the dynamics; `None` when skipped.
    pub derivatives: Option<Derivatives>,
    /// `T(q, q̇)`, each derivation.
    pub kinetic_energy: Vec<(Algorithm, Expr)>,
    /// `U(q)`.
    pub potential_energy: Expr,
    /// `Y(q, q̇, q̈)` with `τ = Y π` (friction excluded), N×10N; `None` when skipped.
    pub regressor: Option<Mat>,
    /// `π`, 10 per link: `m, m c_x, m c_y, m c_z, I_xx, I_xy, I_xz, I_yy, I_yz, I_zz`
    /// (the order the model's regressor uses).
    pub parameters: Vec<f64>,
}

impl Outputs {
    /// `true` when some drive has friction.
    pub fn has_friction(&self) -> bool {
        self.friction.iter().any(|f| *f != Friction::default())
    }
}
