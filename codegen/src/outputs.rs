//! The symbolic outputs codegen emits, as plain data: every entry an `Expr`
//! of the thread's graph in the symbols `q1..qN`, `qd1..qdN`, `qdd1..qddN`.

use symdyn_expr::Expr;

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

/// Everything one robot's code is made of.
#[derive(Clone, Debug)]
pub struct Outputs {
    /// Number of joints.
    pub dof: usize,
    /// Joint names, base to tip.
    pub joint_names: Vec<String>,
    /// `true` for a prismatic joint.
    pub prismatic: Vec<bool>,
    /// `T_i^B` for `i = 1..N`, 4×4.
    pub frames: Vec<Mat>,
    /// World → end effector (tool included), 4×4.
    pub fkine: Mat,
    /// Geometric Jacobian of the end effector, world frame, rows `[v; ω]`, 6×N.
    pub jacobian: Mat,
    /// Its time derivative (in `q`, `q̇`): equal alternatives, the cheapest is emitted.
    pub jacobian_dot: Vec<Mat>,
    /// `B(q)`, N×N symmetric: equal alternatives, the cheapest is emitted.
    pub mass_matrix: Vec<Mat>,
    /// `Ḃ(q, q̇)`, N×N symmetric: equal alternatives (emission keeps the
    /// one with the fewest operations).
    pub mass_matrix_dot: Vec<Mat>,
    /// `C(q, q̇)` from the Christoffel symbols, N×N: equal alternatives.
    pub coriolis: Vec<Mat>,
    /// `g(q)`, N.
    pub gravity: Vec<Expr>,
    /// `τ(q, q̇, q̈)` of the symbolic Newton–Euler recursion (friction excluded), N.
    pub inverse_dynamics: Vec<Expr>,
    /// Per-joint friction (all zero: none).
    pub friction: Vec<Friction>,
    /// `T(q, q̇)`.
    pub kinetic_energy: Expr,
    /// `U(q)`.
    pub potential_energy: Expr,
    /// `Y(q, q̇, q̈)` with `τ = Y π` (friction excluded), N×10N; `None` when skipped.
    pub regressor: Option<Mat>,
    /// `π`, 10 per link: `m, m c_x, m c_y, m c_z, I_xx, I_xy, I_xz, I_yy, I_yz, I_zz`
    /// (the order the model's regressor uses).
    pub parameters: Vec<f64>,
}
