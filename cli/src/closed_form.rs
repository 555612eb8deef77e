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
use symdyn_model::chain::{Chain, ChainLink, Pose, dh_placements};
use symdyn_model::euler::{self, EulerKind};
use symdyn_model::{Geometry, Spec, coriolis, energy, jacobian, kinematics, rne, symbolic};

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

    fn scalar(e: Expr) -> ExprMatrix {
        ExprMatrix {
            rows: 1,
            cols: 1,
            entries: vec![e],
        }
    }

    /// Simplified entry by entry; an entry larger than
    /// [`MAX_SIMPLIFY_NODES`] is left as it is (the report summarises it).
    /// Returns the node count of the largest entry too.
    fn simplified(self) -> (ExprMatrix, usize) {
        let mut largest = 0;
        let entries = self
            .entries
            .into_iter()
            .map(|e| {
                let n = node_count(e);
                largest = largest.max(n);
                if n <= MAX_SIMPLIFY_NODES {
                    e.simplify()
                } else {
                    e
                }
            })
            .collect();
        (ExprMatrix { entries, ..self }, largest)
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
    /// Analytical Jacobian for ZYZ angles, written with the end effector's
    /// rotation entries (the model's `T(φ)⁻¹ ω` without atan2), so the
    /// arm's own φ(q), ϑ(q) are substituted.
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
    /// The parameter symbols and their values, when parameters are symbolic.
    pub lengths: Vec<(String, f64)>,
    /// Geometric Jacobian of each link's centre of mass (6×N), for robots
    /// small enough to print them.
    pub com_jacobians: Vec<ExprMatrix>,
    /// `Ḃ − 2C` and whether `N + Nᵀ` simplified to exactly zero, for robots
    /// small enough to print it.
    pub skew: Option<(ExprMatrix, bool)>,
    /// Graph nodes of the largest entry (entries above
    /// [`MAX_SIMPLIFY_NODES`] are summarised, not printed).
    pub largest_entry_nodes: usize,
}

/// Most joints for which the per-link Jacobians and `Ḃ − 2C` are printed.
pub const MAX_PRINTED_DOF: usize = 6;

/// Which of the robot's values become symbols in the printed closed forms.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Symbols {
    /// Every value numeric.
    None,
    /// The DH lengths and base/tool translations as `d_i` (`a_i`), `d_b`.
    Lengths,
    /// The study's symbols: lengths, masses `m_i`, centre-of-mass offsets
    /// as multiples of the link's length where they are (`−d_1/2`), inertia
    /// about the centre of mass `I_{i,xx}`…, and gravity `g_0`; the algebra
    /// is then exact (no float residue of cancelling terms).
    Study,
}

/// Largest expression (graph nodes) the report simplifies and prints; larger
/// entries are summarised, so a 12-joint robot's report stays fast.
pub const MAX_SIMPLIFY_NODES: usize = 4000;

/// Derives every closed form of `spec` (`N` joints) on this thread's
/// expression graph, from the model's chain and its generic algorithms
/// (the same ones `symdyn_model::symbolic` and the generated code use).
pub fn derive<const N: usize>(spec: &Spec, symbols: Symbols) -> Result<ClosedForms, CliError> {
    let mut chain =
        Chain::<Expr, N>::from_spec(spec).map_err(|e| CliError::Model(e.to_string()))?;
    let mut lengths = match symbols {
        Symbols::None => Vec::new(),
        Symbols::Lengths | Symbols::Study => symbolize_lengths(spec, &mut chain),
    };
    if symbols == Symbols::Study {
        symbolize_links(spec, &mut chain, &mut lengths);
    }
    let q = SVector::<Expr, N>::from_fn(|i, _| Expr::sym(&format!("q{}", i + 1)));
    let qd = SVector::<Expr, N>::from_fn(|i, _| Expr::sym(&format!("qd{}", i + 1)));
    let zero = SVector::<Expr, N>::zeros();

    let mut largest = 0;
    let mut simplified = |m: ExprMatrix| {
        let (m, n) = m.simplified();
        largest = largest.max(n);
        m
    };
    let kin = kinematics::forward_kinematics(&chain, &q);
    let link_transforms = (0..N)
        .map(|i| simplified(ExprMatrix::of(&single_joint(&chain, i).to_homogeneous())))
        .collect();
    let frames = kin
        .links
        .iter()
        .map(|p| simplified(ExprMatrix::of(&p.to_homogeneous())))
        .collect();
    let end_effector = simplified(ExprMatrix::of(&kin.end_effector.to_homogeneous()));
    let p_e = simplified(ExprMatrix::of(&kin.end_effector.translation));

    let j = jacobian::point_jacobian(&chain, &kin, N - 1, &kin.end_effector.translation);
    let analytic =
        euler::analytic_jacobian_unchecked(EulerKind::Zyz, &kin.end_effector.rotation, &j);
    let b = symbolic::mass_matrix_by_columns(&chain, &q);
    let c = coriolis::coriolis_matrix(&chain, &q, &qd);
    let g = rne::rne(&chain, &q, &zero, &zero, true);
    let base = simplified(ExprMatrix::of(&chain.base.to_homogeneous()));
    let jacobian = simplified(ExprMatrix::of(&j));
    let analytic_jacobian = simplified(ExprMatrix::of(&analytic));
    let mass_matrix = simplified(ExprMatrix::of(&b));
    let coriolis = simplified(ExprMatrix::of(&c));
    let gravity = simplified(ExprMatrix::of(&g));
    let small = N <= MAX_PRINTED_DOF;
    let com_jacobians = if small {
        (0..N)
            .map(|i| simplified(ExprMatrix::of(&jacobian::com_jacobian(&chain, &q, i))))
            .collect()
    } else {
        Vec::new()
    };
    let skew = small.then(|| {
        // Ḃ from B's graph (before simplification), then N = Ḃ − 2C.
        let pairs: Vec<(Expr, Expr)> = (0..N).map(|i| (q[i], qd[i])).collect();
        let n = b.map(|e| e.time_derivative(&pairs)) - c * Expr::int(2);
        let zero = (n + n.transpose()).iter().all(|e| e.simplify().is_zero());
        (simplified(ExprMatrix::of(&n)), zero)
    });
    let kinetic = simplified(ExprMatrix::scalar(energy::kinetic_energy(&chain, &q, &qd)));
    let potential = simplified(ExprMatrix::scalar(energy::potential_energy(&chain, &q)));
    Ok(ClosedForms {
        base,
        link_transforms,
        frames,
        end_effector,
        p_e,
        jacobian,
        analytic_jacobian,
        mass_matrix,
        coriolis,
        gravity,
        kinetic_energy: kinetic.get(0, 0),
        potential_energy: potential.get(0, 0),
        lengths,
        com_jacobians,
        skew,
        largest_entry_nodes: largest,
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

/// The study's link symbols: mass `m_i`; each non-zero centre-of-mass
/// offset as ±½ or ±1 times one of the joint's length symbols when it is
/// (`−d_1/2`), else `c_{i,x}`…; the inertia about the centre of mass
/// entry by entry (`I_{i,xx}`…, zeros kept exact); gravity's non-zero
/// components `g_0` (when it has one) or `g_x`, `g_y`, `g_z`.
fn symbolize_links<const N: usize>(
    spec: &Spec,
    chain: &mut Chain<Expr, N>,
    symbols: &mut Vec<(String, f64)>,
) {
    let symbol = |name: String, value: f64, symbols: &mut Vec<(String, f64)>| {
        let e = Expr::sym(&name);
        if !symbols.iter().any(|(n, _)| *n == name) {
            symbols.push((name, value));
        }
        e
    };
    let axes = ["x", "y", "z"];
    for (i, joint) in spec.joints.iter().enumerate() {
        let n = i + 1;
        let link = &joint.link;
        let own_lengths: Vec<(String, f64)> = symbols
            .iter()
            .filter(|(name, _)| *name == format!("d{n}") || *name == format!("a{n}"))
            .cloned()
            .collect();
        let m = symbol(format!("m{n}"), link.mass, symbols);
        let com = Vector3::from_fn(|r, _| {
            let c = link.com[r];
            if c == 0.0 {
                return Expr::zero();
            }
            for (name, value) in &own_lengths {
                for (p, q) in [(1, 2), (-1, 2), (1, 1), (-1, 1)] {
                    if (c - value * p as f64 / q as f64).abs() <= 1e-12 * value.abs() {
                        return Expr::sym(name) * Expr::rational(p, q);
                    }
                }
            }
            symbol(format!("c_{n}{}", axes[r]), c, symbols)
        });
        let ic = Matrix3::from_fn(|r, k| {
            let (r, k) = (r.min(k), r.max(k));
            let v = link.inertia[r][k];
            if v == 0.0 {
                Expr::zero()
            } else {
                symbol(format!("I_{n}{}{}", axes[r], axes[k]), v, symbols)
            }
        });
        let io = ic + (Matrix3::identity() * com.dot(&com) - com * com.transpose()) * m;
        chain.links[i] = ChainLink {
            mass: m,
            first_moment: com * m,
            inertia: io,
            centroidal: Some((com, ic)),
        };
    }
    let g = spec.gravity;
    let nonzero = g.iter().filter(|v| **v != 0.0).count();
    chain.gravity = Vector3::from_fn(|r, _| {
        let v = g[r];
        if v == 0.0 {
            Expr::zero()
        } else if nonzero == 1 {
            symbol("g0".into(), v.abs(), symbols) * v.signum()
        } else {
            symbol(format!("g_{}", axes[r]), v, symbols)
        }
    });
}

/// Whether `name` is one of the inertial symbols [`Symbols::Study`] makes
/// (mass `m_i`, centre-of-mass offset `c_…`, inertia `I_…`, gravity `g0` or
/// `g_x`…): the coefficients a hand derivation collects by, as opposed to
/// the lengths and joint variables.
pub fn is_inertial_symbol(name: &str) -> bool {
    let mass = name
        .strip_prefix('m')
        .is_some_and(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()));
    mass || name == "g0" || ["I_", "c_", "g_"].iter().any(|p| name.starts_with(p))
}

/// Number of graph nodes `e` is built of.
fn node_count(e: Expr) -> usize {
    symdyn_expr::with_graph(|g| g.reachable(&[e.id()]).len())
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
        let (pre, offset, post) =
            dh_placements(spec.convention, joint.kind, theta, d_sym, a_sym, alpha);
        let cj = &mut chain.joints[i];
        (cj.pre, cj.offset, cj.post) = (pre, offset, post);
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
        for symbols in [Symbols::None, Symbols::Lengths, Symbols::Study] {
            symdyn_expr::reset();
            let forms = derive::<3>(&spec, symbols).expect("derives");
            let mut env = env(&q, &qd);
            for (name, value) in &forms.lengths {
                env.set(name, *value);
            }
            let names: Vec<&str> = forms.lengths.iter().map(|(n, _)| n.as_str()).collect();
            match symbols {
                Symbols::None => assert!(names.is_empty()),
                Symbols::Lengths => {
                    assert_eq!(names, ["d_b", "d1", "d2", "d3"], "the study's names")
                }
                Symbols::Study => {
                    for name in ["d_b", "d1", "m1", "m3", "I_3yy", "g0"] {
                        assert!(names.contains(&name), "{name} in {names:?}");
                    }
                    // Exact algebra: no float constant is left in B or C.
                    for e in forms
                        .mass_matrix
                        .entries
                        .iter()
                        .chain(&forms.coriolis.entries)
                    {
                        let text = symdyn_expr::latex(*e);
                        assert!(!text.contains('.'), "a float in {text}");
                    }
                }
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
