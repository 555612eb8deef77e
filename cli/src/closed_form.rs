//! The closed forms the report prints: the model's generic algorithms run on
//! the symbolic scalar, simplified for reading.
//!
//! The same chain and algorithms the numeric model and the generated code
//! use, so what is printed is what is computed. With symbolic lengths every
//! non-zero DH length of the chain becomes a symbol before the run (the way
//! the study writes them: `d_b` for the base height, `d_i` for joint `i`'s
//! one length, or `a_i` and `d_i` when it has both).

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use num_traits::Zero;
use symdyn_expr::Expr;
use symdyn_model::chain::{Chain, Pose};
use symdyn_model::scalar::angle_sin_cos;
use symdyn_model::{
    Convention, Geometry, JointKind, Spec, crba, energy, jacobian, kinematics, rne,
};

use crate::error::CliError;

/// A matrix of expressions, row-major.
#[derive(Clone, Debug)]
pub struct ExprMatrix {
    /// Rows.
    pub rows: usize,
    /// Columns.
    pub cols: usize,
    /// Entries, row by row.
    pub entries: Vec<Expr>,
}

impl ExprMatrix {
    fn of<const R: usize, const C: usize>(m: &SMatrix<Expr, R, C>) -> ExprMatrix {
        ExprMatrix {
            rows: R,
            cols: C,
            entries: (0..R)
                .flat_map(|r| (0..C).map(move |c| m[(r, c)]))
                .collect(),
        }
    }

    /// Entry (row, column).
    pub fn get(&self, r: usize, c: usize) -> Expr {
        self.entries[r * self.cols + c]
    }

    fn simplified(self) -> ExprMatrix {
        ExprMatrix {
            entries: self.entries.into_iter().map(Expr::simplify).collect(),
            ..self
        }
    }
}

/// Every closed form of the report, simplified.
pub struct ClosedForms {
    /// `T_0^B`, the base transform.
    pub base: ExprMatrix,
    /// `T_i^{i-1}` for `i = 1..N`.
    pub link_transforms: Vec<ExprMatrix>,
    /// `T_i^B` for `i = 1..N`.
    pub frames: Vec<ExprMatrix>,
    /// `T_E^B` (tool included).
    pub end_effector: ExprMatrix,
    /// `p_E`, 3×1.
    pub p_e: ExprMatrix,
    /// Geometric Jacobian, rows `[v; ω]`, world frame.
    pub jacobian: ExprMatrix,
    /// Analytical Jacobian with ZYZ angles `(φ, ϑ, ψ)` of the end effector as
    /// the symbols `phi`, `theta`: `J_A = T_A(φ)⁻¹ J`.
    pub analytic_jacobian: ExprMatrix,
    /// `B(q)`.
    pub mass_matrix: ExprMatrix,
    /// `C(q, q̇)` (Christoffel symbols).
    pub coriolis: ExprMatrix,
    /// `g(q)`, N×1.
    pub gravity: ExprMatrix,
    /// `T(q, q̇)`.
    pub kinetic_energy: Expr,
    /// `U(q)`.
    pub potential_energy: Expr,
    /// The length symbols and their values, when lengths are symbolic.
    pub lengths: Vec<(String, f64)>,
}

/// Derives every closed form of `spec` (`N` joints) on this thread's
/// expression graph.
pub fn derive<const N: usize>(
    spec: &Spec,
    symbolic_lengths: bool,
) -> Result<ClosedForms, CliError> {
    let mut chain =
        Chain::<Expr, N>::from_spec(spec).map_err(|e| CliError::Model(e.to_string()))?;
    let lengths = if symbolic_lengths {
        symbolize_lengths(spec, &mut chain)
    } else {
        Vec::new()
    };
    let q = SVector::<Expr, N>::from_fn(|i, _| Expr::sym(&format!("q{}", i + 1)));
    let qd = SVector::<Expr, N>::from_fn(|i, _| Expr::sym(&format!("qd{}", i + 1)));
    let zero = SVector::<Expr, N>::zeros();

    let kin = kinematics::forward_kinematics(&chain, &q);
    let link_transforms = (0..N)
        .map(|i| ExprMatrix::of(&single_joint(&chain, i).to_homogeneous()).simplified())
        .collect();
    let frames = kin
        .links
        .iter()
        .map(|p| ExprMatrix::of(&p.to_homogeneous()).simplified())
        .collect();
    let end_effector = ExprMatrix::of(&kin.end_effector.to_homogeneous()).simplified();
    let p_e = ExprMatrix::of(&kin.end_effector.translation).simplified();

    let j = jacobian::jacobian(&chain, &q);
    let analytic = analytic_jacobian(&j);
    let b = crba::mass_matrix(&chain, &q);
    let c = christoffel(&b, &q, &qd);
    let g = rne::rne(&chain, &q, &zero, &zero, true);
    Ok(ClosedForms {
        base: ExprMatrix::of(&chain.base.to_homogeneous()).simplified(),
        link_transforms,
        frames,
        end_effector,
        p_e,
        jacobian: ExprMatrix::of(&j).simplified(),
        analytic_jacobian: ExprMatrix::of(&analytic).simplified(),
        mass_matrix: ExprMatrix::of(&b).simplified(),
        coriolis: ExprMatrix::of(&c).simplified(),
        gravity: ExprMatrix::of(&g).simplified(),
        kinetic_energy: energy::kinetic_energy(&chain, &q, &qd).simplify(),
        potential_energy: energy::potential_energy(&chain, &q).simplify(),
        lengths,
    })
}

/// `T_i^{i-1}`: joint `i` alone, from its parent link frame to its link frame.
fn single_joint<const N: usize>(chain: &Chain<Expr, N>, i: usize) -> Pose<Expr> {
    let one = Chain::<Expr, 1> {
        joints: [chain.joints[i]],
        links: [chain.links[i]],
        base: Pose::identity(),
        tool: Pose::identity(),
        gravity: chain.gravity,
        drives: [chain.drives[i]],
    };
    let q = SVector::<Expr, 1>::new(Expr::sym(&format!("q{}", i + 1)));
    kinematics::forward_kinematics(&one, &q).links[0]
}

/// `C_ij = Σ_k c_ijk q̇_k`, `c_ijk = ½ (∂b_ij/∂q_k + ∂b_ik/∂q_j − ∂b_jk/∂q_i)`
/// (Siciliano eq. 7.45; the minus sign of ERRATA item 6).
fn christoffel<const N: usize>(
    b: &SMatrix<Expr, N, N>,
    q: &SVector<Expr, N>,
    qd: &SVector<Expr, N>,
) -> SMatrix<Expr, N, N> {
    SMatrix::<Expr, N, N>::from_fn(|i, j| {
        let mut c = Expr::zero();
        for k in 0..N {
            let c_ijk = (b[(i, j)].diff(q[k]) + b[(i, k)].diff(q[j]) - b[(j, k)].diff(q[i])) * 0.5;
            c += c_ijk * qd[k];
        }
        c
    })
}

/// `J_A = diag(I, T(φ)⁻¹) J` with the ZYZ rate matrix
/// `T(φ) = [[0, −sφ, cφ sϑ], [0, cφ, sφ sϑ], [1, 0, cϑ]]`, whose inverse is
/// `(1/sϑ) [[−cφ cϑ, −sφ cϑ, sϑ], [−sφ sϑ, cφ sϑ, 0], [cφ, sφ, 0]]`
/// (undefined at sϑ = 0, the representation singularity).
fn analytic_jacobian<const N: usize>(j: &SMatrix<Expr, 6, N>) -> SMatrix<Expr, 6, N> {
    let (s_phi, c_phi) = Expr::sym("phi").sin_cos();
    let (s_theta, c_theta) = Expr::sym("theta").sin_cos();
    let zero = Expr::zero();
    let t_inv = Matrix3::new(
        -(c_phi * c_theta),
        -(s_phi * c_theta),
        s_theta,
        -(s_phi * s_theta),
        c_phi * s_theta,
        zero,
        c_phi,
        s_phi,
        zero,
    ) / s_theta;
    let mut out = *j;
    let omega = j.fixed_rows::<3>(3).into_owned();
    out.fixed_rows_mut::<3>(3).copy_from(&(t_inv * omega));
    out
}

/// Replaces the chain's non-zero DH lengths and base/tool translations by
/// symbols; returns the symbols with their values.
fn symbolize_lengths<const N: usize>(
    spec: &Spec,
    chain: &mut Chain<Expr, N>,
) -> Vec<(String, f64)> {
    let mut lengths = Vec::new();
    let mut symbol = |name: String, value: f64| {
        let e = Expr::sym(&name);
        lengths.push((name, value));
        e
    };
    chain.base.translation = translation_symbols(&spec.base.translation, "b", &mut symbol);
    chain.tool.translation = translation_symbols(&spec.tool.translation, "t", &mut symbol);
    for (i, joint) in spec.joints.iter().enumerate() {
        let Geometry::Dh { theta, d, a, alpha } = joint.geometry else {
            continue;
        };
        let n = i + 1;
        let both = d != 0.0 && a != 0.0;
        // Symbol names print as d_{n}, a_{n} (`symdyn_expr::latex_name`).
        let d_sym = if d != 0.0 {
            symbol(format!("d{n}"), d)
        } else {
            Expr::zero()
        };
        let a_sym = match (a != 0.0, both) {
            (false, _) => Expr::zero(),
            (true, true) => symbol(format!("a{n}"), a),
            (true, false) => symbol(format!("d{n}"), a),
        };
        let (sa, ca) = angle_sin_cos::<Expr>(alpha);
        let (st, ct) = angle_sin_cos::<Expr>(theta);
        let zero = Expr::zero();
        let cj = &mut chain.joints[i];
        match (spec.convention, joint.kind) {
            (Convention::Standard, JointKind::Revolute) => {
                cj.post.offset = Vector3::new(a_sym, d_sym * sa, d_sym * ca);
            }
            (Convention::Standard, JointKind::Prismatic) => {
                cj.offset = d_sym;
                cj.post.offset = Vector3::new(a_sym, zero, zero);
            }
            (Convention::Modified, JointKind::Revolute) => {
                cj.pre.offset = Vector3::new(a_sym, zero, d_sym);
            }
            (Convention::Modified, JointKind::Prismatic) => {
                cj.pre.offset = Vector3::new(a_sym * ct, -(a_sym * st), zero);
                cj.offset = d_sym;
            }
        }
    }
    lengths
}

/// A translation with its non-zero components as symbols: `d_b` when only z
/// is non-zero (the study's base height), else `b_x`, `b_y`, `b_z`.
fn translation_symbols(
    t: &[f64; 3],
    prefix: &str,
    symbol: &mut impl FnMut(String, f64) -> Expr,
) -> Vector3<Expr> {
    if t[0] == 0.0 && t[1] == 0.0 && t[2] != 0.0 {
        return Vector3::new(
            Expr::zero(),
            Expr::zero(),
            symbol(format!("d_{prefix}"), t[2]),
        );
    }
    Vector3::from_fn(|r, _| {
        if t[r] == 0.0 {
            Expr::zero()
        } else {
            symbol(format!("{prefix}_{}", ["x", "y", "z"][r]), t[r])
        }
    })
}

/// A 4×4 of numbers as expressions (used for checks in tests).
#[cfg(test)]
fn numeric_matrix(m: &ExprMatrix, env: &symdyn_expr::Env) -> Vec<f64> {
    symdyn_expr::eval_many(&m.entries, env).expect("evaluates")
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix4;
    use symdyn_model::{NumericModel, RobotModel};

    fn env(q: &[f64], qd: &[f64]) -> symdyn_expr::Env {
        let mut env = symdyn_expr::Env::new();
        for (i, (q, qd)) in q.iter().zip(qd).enumerate() {
            env.set(&format!("q{}", i + 1), *q);
            env.set(&format!("qd{}", i + 1), *qd);
        }
        env
    }

    /// The printed closed forms, evaluated, equal the numeric model: with
    /// numeric and with symbolic lengths (symbols set to their values).
    #[test]
    fn closed_forms_evaluate_to_the_numeric_model() {
        let spec = Spec::study_rpr();
        let model = NumericModel::<3>::new(&spec).expect("valid");
        let (q, qd) = ([0.3, -0.1, 1.1], [0.7, -0.4, 0.9]);
        let qv = SVector::<f64, 3>::from_column_slice(&q);
        let qdv = SVector::<f64, 3>::from_column_slice(&qd);
        for symbolic in [false, true] {
            symdyn_expr::reset();
            let forms = derive::<3>(&spec, symbolic).expect("derives");
            let mut env = env(&q, &qd);
            for (name, value) in &forms.lengths {
                env.set(name, *value);
            }
            if symbolic {
                let names: Vec<&str> = forms.lengths.iter().map(|(n, _)| n.as_str()).collect();
                assert_eq!(names, ["d_b", "d1", "d2", "d3"], "the study's names");
            }
            let close = |a: &[f64], b: &[f64], what: &str| {
                for (x, y) in a.iter().zip(b) {
                    assert!((x - y).abs() < 1e-9, "{what}: {a:?} vs {b:?}");
                }
            };
            let fk = model.fkine(&qv);
            let fk_rows: Vec<f64> = (0..4)
                .flat_map(|r| (0..4).map(move |c| fk[(r, c)]))
                .collect();
            close(
                &numeric_matrix(&forms.end_effector, &env),
                &fk_rows,
                "T_E^B",
            );
            let b = model.mass_matrix(&qv);
            let b_rows: Vec<f64> = (0..3)
                .flat_map(|r| (0..3).map(move |c| b[(r, c)]))
                .collect();
            close(&numeric_matrix(&forms.mass_matrix, &env), &b_rows, "B");
            let c = model.coriolis(&qv, &qdv);
            let c_rows: Vec<f64> = (0..3)
                .flat_map(|r| (0..3).map(move |k| c[(r, k)]))
                .collect();
            close(&numeric_matrix(&forms.coriolis, &env), &c_rows, "C");
            close(
                &numeric_matrix(&forms.gravity, &env),
                model.gravity(&qv).as_slice(),
                "g",
            );
            let t = forms.kinetic_energy.eval(&env).expect("T");
            close(&[t], &[model.kinetic_energy(&qv, &qdv)], "T");
            let u = forms.potential_energy.eval(&env).expect("U");
            close(&[u], &[model.potential_energy(&qv)], "U");
            // Chaining the link transforms gives the frames.
            let mut pose = Matrix4::<f64>::identity();
            let base = numeric_matrix(&forms.base, &env);
            pose.copy_from(&Matrix4::from_row_slice(&base));
            for (i, link) in forms.link_transforms.iter().enumerate() {
                pose *= Matrix4::from_row_slice(&numeric_matrix(link, &env));
                let frame = numeric_matrix(&forms.frames[i], &env);
                close(
                    pose.transpose().as_slice(),
                    &frame,
                    "T_i^B = T_0^B T_1^0 ... T_i^{i-1}",
                );
            }
        }
    }
}
