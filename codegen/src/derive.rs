//! The adapter from the model's symbolic derivation
//! ([`symdyn_model::symbolic`], the only place a quantity is derived) to the
//! plain [`Outputs`] emission works from: no algorithm here, only the
//! change of container.

use nalgebra::{DMatrix, Matrix4};
use symdyn_expr::{Expr, reset};
use symdyn_model::Spec;
use symdyn_model::symbolic::{self, Algorithm, Derivation};

use crate::Error;
use crate::outputs::{Derivatives, Friction, Mat, Outputs};

/// Derives every output of `spec` on a fresh expression graph of this
/// thread (every `Expr` made before is invalid afterwards); `regressor` and
/// `derivatives` keep those outputs.
pub fn outputs(spec: &Spec, regressor: bool, derivatives: bool) -> Result<Outputs, Error> {
    reset();
    let d = symbolic::derive(spec).map_err(|e| Error::Invalid(e.to_string()))?;
    Ok(from_derivation(spec, &d, regressor, derivatives))
}

fn mat(m: &DMatrix<Expr>) -> Mat {
    Mat::from_fn(m.nrows(), m.ncols(), |r, c| m[(r, c)])
}

fn pose(m: &Matrix4<Expr>) -> Mat {
    Mat::from_fn(4, 4, |r, c| m[(r, c)])
}

fn forms(f: &[(Algorithm, DMatrix<Expr>)]) -> Vec<(Algorithm, Mat)> {
    f.iter().map(|(a, m)| (*a, mat(m))).collect()
}

fn pair_forms(f: &symdyn_model::symbolic::PairForms) -> Vec<(Algorithm, [Mat; 2])> {
    f.iter()
        .map(|(a, [dq, dqd])| (*a, [mat(dq), mat(dqd)]))
        .collect()
}

fn from_derivation(spec: &Spec, d: &Derivation, regressor: bool, derivatives: bool) -> Outputs {
    let n = d.dof;
    Outputs {
        dof: n,
        joint_names: (0..n).map(|i| spec.joint_name(i)).collect(),
        prismatic: spec
            .joints
            .iter()
            .map(|j| j.kind == symdyn_model::JointKind::Prismatic)
            .collect(),
        limits: spec.joints.iter().map(|j| j.limits).collect(),
        frames: d.frames.iter().map(pose).collect(),
        fkine: pose(&d.end_effector),
        fkine_forms: forms(&d.end_effector_forms),
        jacobian: mat(&d.jacobian),
        jacobian_dot: forms(&d.jacobian_dot),
        mass_matrix: forms(&d.mass_matrix),
        mass_matrix_dot: forms(&d.mass_matrix_dot),
        coriolis: forms(&d.coriolis),
        coriolis_torque: d.coriolis_torque.iter().copied().collect(),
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
        armature: d.drives.iter().map(|drive| drive.armature).collect(),
        forward_dynamics: d.forward_dynamics.iter().copied().collect(),
        mass_matrix_inverse: mat(&d.mass_matrix_inverse),
        derivatives: derivatives.then(|| Derivatives {
            tau: pair_forms(&d.tau_derivatives),
            qdd: pair_forms(&d.forward_dynamics_derivatives),
            tau_stage: d.derivative_stage.clone(),
            qdd_stage: d.forward_dynamics_derivative_stage.clone(),
        }),
        kinetic_energy: d.kinetic_energy.clone(),
        potential_energy: d.potential_energy,
        regressor: regressor.then(|| mat(&d.regressor)),
        parameters: d.parameter_values.clone(),
    }
}
