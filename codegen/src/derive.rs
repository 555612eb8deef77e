//! The derivation driver: a spec's symbolic derivation as the plain
//! [`Outputs`] emission works from.
//!
//! Kinematics, `g`, `τ`, `U` and the regressor are the model's derivation
//! (its generic algorithms run on `Expr`). The velocity-dependent dynamics
//! are re-derived here from the symbolic Newton–Euler recursion, which works
//! in link frames and so folds far better than world-frame formulas (the
//! base rotation of a vertical first joint never enters):
//!
//! - `B(q)`, column `j` = `RNE(q, 0, e_j)` without gravity (exact zeros and
//!   ones fold the recursion down to what the column needs);
//! - `C(q, q̇) = ½ ∂/∂q̇ [RNE(q, q̇, 0)]` without gravity: the velocity torque
//!   is the quadratic form `Γ(q̇, q̇)` of the Christoffel symbols `c_ijk`
//!   (symmetric in `j, k`), so its `q̇`-Jacobian is `2 Σ_k c_ijk q̇_k`, the
//!   Christoffel matrix itself;
//! - `Ḃ` both as `C + Cᵀ` (the Christoffel form's identity `Ḃ − 2C` skew)
//!   and as the time derivative of `B`'s graph; emission keeps the cheaper;
//! - `T = ½ q̇ᵀ (B q̇)` with `B q̇ = RNE(q, 0, q̇)` without gravity.
//!
//! `J̇` is also taken column by column (`ż_j = ω × z_j`, the model's
//! `jacobian_dot` on `Expr`) beside the time derivative of `J`'s graph.
//! The model's own `B`, `Ḃ` and Christoffel `C` are kept as alternatives:
//! emission schedules each and keeps the one with the fewest operations.

use nalgebra::SVector;
use symdyn_expr::{Expr, reset};
use symdyn_model::symbolic::{self, Derivation};
use symdyn_model::{Chain, Spec, jacobian, rne};

use crate::Error;
use crate::outputs::{Friction, Mat, Outputs};

/// Derives every output of `spec` on a fresh expression graph of this
/// thread (every `Expr` made before is invalid afterwards).
pub fn outputs(spec: &Spec, regressor: bool) -> Result<Outputs, Error> {
    reset();
    let d = symbolic::derive(spec).map_err(|e| Error::Invalid(e.to_string()))?;
    let dynamics = velocity_dynamics(spec)?;
    Ok(from_derivation(spec, &d, dynamics, regressor))
}

/// `B`, `Ḃ`, `C` and `T` from the Newton–Euler recursion.
struct Dynamics {
    jacobian_dot: Mat,
    mass_matrix: Mat,
    mass_matrix_dot: Vec<Mat>,
    coriolis: Mat,
    kinetic_energy: Expr,
}

fn velocity_dynamics(spec: &Spec) -> Result<Dynamics, Error> {
    macro_rules! dispatch {
        ($($n:literal)*) => {
            match spec.dof() {
                $($n => velocity_dynamics_n::<$n>(spec),)*
                n => Err(Error::Invalid(format!("{n} joints: a chain has 1 to 12"))),
            }
        };
    }
    dispatch!(1 2 3 4 5 6 7 8 9 10 11 12)
}

fn symbols<const N: usize>(prefix: &str) -> SVector<Expr, N> {
    SVector::from_fn(|i, _| Expr::sym(&format!("{prefix}{}", i + 1)))
}

fn velocity_dynamics_n<const N: usize>(spec: &Spec) -> Result<Dynamics, Error> {
    let chain = Chain::<Expr, N>::from_spec(spec).map_err(|e| Error::Invalid(e.to_string()))?;
    let (q, qd) = (symbols::<N>("q"), symbols::<N>("qd"));
    let zero = SVector::<Expr, N>::zeros();
    let columns: Vec<SVector<Expr, N>> = (0..N)
        .map(|j| {
            let e_j = SVector::<Expr, N>::from_fn(
                |i, _| if i == j { Expr::int(1) } else { Expr::int(0) },
            );
            rne::rne(&chain, &q, &zero, &e_j, false)
        })
        .collect();
    // B is symmetric: read the lower triangle from the upper one's columns.
    let mass_matrix = Mat::from_fn(
        N,
        N,
        |r, c| if r <= c { columns[c][r] } else { columns[r][c] },
    );
    let velocity_torque = rne::rne(&chain, &q, &qd, &zero, false);
    let half = Expr::rational(1, 2);
    let coriolis = Mat::from_fn(N, N, |i, j| velocity_torque[i].diff(qd[j]) * half);
    let pairs: Vec<(Expr, Expr)> = (0..N).map(|i| (q[i], qd[i])).collect();
    let mass_matrix_dot = vec![
        Mat::from_fn(N, N, |i, j| coriolis.get(i, j) + coriolis.get(j, i)),
        Mat::from_fn(N, N, |i, j| mass_matrix.get(i, j).time_derivative(&pairs)),
    ];
    let momentum = rne::rne(&chain, &q, &zero, &qd, false);
    let kinetic_energy =
        Expr::sum_of(&(0..N).map(|i| qd[i] * momentum[i]).collect::<Vec<_>>()) * half;
    // J̇ column by column from the axes' and origins' velocities.
    let jd = jacobian::jacobian_dot(&chain, &q, &qd);
    let jacobian_dot = Mat::from_fn(6, N, |r, c| jd[(r, c)]);
    Ok(Dynamics {
        jacobian_dot,
        mass_matrix,
        mass_matrix_dot,
        coriolis,
        kinetic_energy,
    })
}

fn from_derivation(spec: &Spec, d: &Derivation, dynamics: Dynamics, regressor: bool) -> Outputs {
    let n = d.dof;
    let mat = |m: &nalgebra::DMatrix<Expr>| Mat::from_fn(m.nrows(), m.ncols(), |r, c| m[(r, c)]);
    let pose = |m: &nalgebra::Matrix4<Expr>| Mat::from_fn(4, 4, |r, c| m[(r, c)]);
    Outputs {
        dof: n,
        joint_names: (0..n).map(|i| spec.joint_name(i)).collect(),
        prismatic: spec
            .joints
            .iter()
            .map(|j| j.kind == symdyn_model::JointKind::Prismatic)
            .collect(),
        frames: d.frames.iter().map(pose).collect(),
        fkine: pose(&d.end_effector),
        jacobian: mat(&d.jacobian),
        jacobian_dot: vec![mat(&d.jacobian_dot), dynamics.jacobian_dot],
        mass_matrix: vec![dynamics.mass_matrix, mat(&d.mass_matrix)],
        mass_matrix_dot: [dynamics.mass_matrix_dot, vec![mat(&d.mass_matrix_dot)]].concat(),
        coriolis: vec![dynamics.coriolis, mat(&d.coriolis)],
        gravity: d.gravity.iter().copied().collect(),
        inverse_dynamics: d.tau.iter().copied().collect(),
        friction: d
            .drives
            .iter()
            .map(|drive| Friction {
                viscous: drive.viscous,
                coulomb: drive.coulomb,
            })
            .collect(),
        kinetic_energy: dynamics.kinetic_energy,
        potential_energy: d.potential_energy,
        regressor: regressor.then(|| mat(&d.regressor)),
        parameters: d.parameter_values.clone(),
    }
}
