//! `symdyn eval`: every model quantity of a robot at one state, evaluated
//! from the symbolic graph of its spec and from the numeric model, side by
//! side with their largest difference.

use std::fmt::Write;

use nalgebra::SVector;
use serde::Serialize;
use symdyn_codegen::table::Shape;
use symdyn_expr::{Env, eval_many};
use symdyn_model::{NumericModel, RobotModel, Spec};

use crate::cli::{EvalArgs, readable};
use crate::dof::with_dof;
use crate::error::CliError;
use crate::robots;

/// One quantity, row-major, from both evaluations.
#[derive(Clone, Debug, Serialize)]
pub struct Quantity {
    /// Short name, e.g. `"mass_matrix"`.
    pub name: &'static str,
    /// What it is, with its symbol.
    pub description: &'static str,
    /// Rows of the matrix (1 column for a vector).
    pub rows: usize,
    /// Columns.
    pub cols: usize,
    /// From the numeric model.
    pub numeric: Vec<f64>,
    /// From the symbolic graph of the spec.
    pub symbolic: Vec<f64>,
    /// Largest absolute difference between the two; infinite (`null` in
    /// JSON) when an entry is not finite in one of them, since NaN agrees
    /// with nothing.
    pub max_abs_difference: f64,
    /// The entries (row-major, 0-based) that are NaN or infinite in the
    /// symbolic evaluation.
    pub symbolic_not_finite: Vec<usize>,
    /// The same for the numeric model.
    pub numeric_not_finite: Vec<usize>,
}

impl Quantity {
    /// Whether both evaluations are finite everywhere.
    pub fn is_finite(&self) -> bool {
        self.symbolic_not_finite.is_empty() && self.numeric_not_finite.is_empty()
    }
}

/// The whole evaluation.
#[derive(Clone, Debug, Serialize)]
pub struct Evaluation {
    /// Robot name.
    pub robot: String,
    /// Joint positions.
    pub q: Vec<f64>,
    /// Joint velocities.
    pub qd: Vec<f64>,
    /// Joint accelerations.
    pub qdd: Vec<f64>,
    /// The quantities in a fixed order.
    pub quantities: Vec<Quantity>,
}

/// Runs `symdyn eval`.
pub fn run(args: &EvalArgs) -> Result<(), CliError> {
    let robot = robots::load_with(&args.spec, &args.chain)?;
    let n = robot.spec.dof();
    let q = state_vector("--q", Some(&args.q.0), n)?;
    let qd = state_vector("--qd", args.qd.as_ref().map(|v| v.0.as_slice()), n)?;
    let qdd = state_vector("--qdd", args.qdd.as_ref().map(|v| v.0.as_slice()), n)?;
    let evaluation = evaluate(&robot.spec, &q, &qd, &qdd)?;
    if args.json {
        let text = serde_json::to_string_pretty(&evaluation)
            .map_err(|e| CliError::Model(format!("cannot write JSON: {e}")))?;
        crate::stdout::print(&format!("{text}\n"))?;
    } else {
        crate::stdout::print(&table(&evaluation))?;
    }
    let not_finite: Vec<&str> = evaluation
        .quantities
        .iter()
        .filter(|q| !q.is_finite())
        .map(|q| q.name)
        .collect();
    if not_finite.is_empty() {
        Ok(())
    } else {
        Err(CliError::Model(format!(
            "not finite at this state (NaN or overflow), so the comparison fails: {}",
            not_finite.join(", ")
        )))
    }
}

/// |a − b|, with NaN, or an infinity against anything but itself, counted
/// as the largest disagreement.
fn difference(a: f64, b: f64) -> f64 {
    if a.is_finite() && b.is_finite() {
        (a - b).abs()
    } else if a == b {
        0.0
    } else {
        f64::INFINITY
    }
}

fn not_finite(values: &[f64]) -> Vec<usize> {
    (0..values.len())
        .filter(|&i| !values[i].is_finite())
        .collect()
}

/// `values` as a state of `n` joints; absent means zero.
fn state_vector(option: &str, values: Option<&[f64]>, n: usize) -> Result<Vec<f64>, CliError> {
    match values {
        None => Ok(vec![0.0; n]),
        Some(v) if v.len() == n => Ok(v.to_vec()),
        Some(v) => Err(CliError::invalid(
            option,
            format!("the robot has {n} joints but {} values were given", v.len()),
        )),
    }
}

/// Evaluates every quantity at `(q, qd, qdd)`.
pub fn evaluate(spec: &Spec, q: &[f64], qd: &[f64], qdd: &[f64]) -> Result<Evaluation, CliError> {
    let numeric = with_dof!(spec.dof(), N => numeric::<N>(spec, q, qd, qdd)?, _ => {
        return Err(CliError::Model(format!("{} joints are not supported", spec.dof())))
    });
    let symbolic = symbolic(spec, q, qd, qdd)?;
    let quantities = numeric
        .into_iter()
        .zip(symbolic)
        .zip(QUANTITIES)
        .map(|((numeric, symbolic), (name, description))| {
            let max_abs_difference = numeric
                .values
                .iter()
                .zip(&symbolic)
                .map(|(a, b)| difference(*a, *b))
                .fold(0.0, f64::max);
            Quantity {
                name,
                description,
                rows: numeric.rows,
                cols: numeric.cols,
                symbolic_not_finite: not_finite(&symbolic),
                numeric_not_finite: not_finite(&numeric.values),
                numeric: numeric.values,
                symbolic,
                max_abs_difference,
            }
        })
        .collect();
    Ok(Evaluation {
        robot: spec.name.clone(),
        q: q.to_vec(),
        qd: qd.to_vec(),
        qdd: qdd.to_vec(),
        quantities,
    })
}

/// Names and descriptions, in the order of [`numeric`] and [`symbolic`].
const QUANTITIES: [(&str, &str); 6] = [
    ("fkine", "end-effector pose T_E^B (world frame)"),
    (
        "jacobian",
        "geometric Jacobian J(q), rows [v; w], world frame",
    ),
    ("mass_matrix", "inertia matrix B(q)"),
    ("coriolis", "Coriolis matrix C(q, qd) (Christoffel form)"),
    ("gravity", "gravity torques g(q)"),
    (
        "inverse_dynamics",
        "inverse dynamics tau = B qdd + C qd + g (+ friction)",
    ),
];

/// A row-major matrix.
struct Values {
    rows: usize,
    cols: usize,
    values: Vec<f64>,
}

impl Values {
    fn of<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> Values {
        Values {
            rows: R,
            cols: C,
            values: (0..R)
                .flat_map(|r| (0..C).map(move |c| m[(r, c)]))
                .collect(),
        }
    }
}

fn numeric<const N: usize>(
    spec: &Spec,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
) -> Result<Vec<Values>, CliError> {
    let model = NumericModel::<N>::new(spec).map_err(|e| CliError::Spec {
        path: spec.name.clone().into(),
        message: e.to_string(),
    })?;
    let q = SVector::<f64, N>::from_column_slice(q);
    let qd = SVector::<f64, N>::from_column_slice(qd);
    let qdd = SVector::<f64, N>::from_column_slice(qdd);
    Ok(vec![
        Values::of(&model.fkine(&q)),
        Values::of(&model.jacobian(&q)),
        Values::of(&model.mass_matrix(&q)),
        Values::of(&model.coriolis(&q, &qd)),
        Values::of(&model.gravity(&q)),
        Values::of(&model.inverse_dynamics(&q, &qd, &qdd)),
    ])
}

/// The evaluation as a plain-text table.
pub fn table(e: &Evaluation) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "robot {}", e.robot);
    let _ = writeln!(out, "q   = {}", row(&e.q));
    let _ = writeln!(out, "qd  = {}", row(&e.qd));
    let _ = writeln!(out, "qdd = {}", row(&e.qdd));
    for quantity in &e.quantities {
        let _ = writeln!(
            out,
            "\n{} ({}x{}): {}; max |symbolic - numeric| = {:.3e}",
            quantity.name,
            quantity.rows,
            quantity.cols,
            quantity.description,
            quantity.max_abs_difference
        );
        for (side, entries) in [
            ("symbolic", &quantity.symbolic_not_finite),
            ("numeric", &quantity.numeric_not_finite),
        ] {
            if !entries.is_empty() {
                let at: Vec<String> = entries
                    .iter()
                    .map(|i| format!("({}, {})", i / quantity.cols + 1, i % quantity.cols + 1))
                    .collect();
                let _ = writeln!(out, "  not finite ({side}): {}", at.join(", "));
            }
        }
        let width = 13 * quantity.cols;
        let _ = writeln!(out, "  {:<width$}   numeric", "symbolic");
        for r in 0..quantity.rows {
            let span = r * quantity.cols..(r + 1) * quantity.cols;
            let _ = writeln!(
                out,
                "  {:<width$}   {}",
                row(&quantity.symbolic[span.clone()]),
                row(&quantity.numeric[span])
            );
        }
    }
    out
}

fn row(values: &[f64]) -> String {
    values
        .iter()
        .map(|v| format!("{:>12}", readable(*v)))
        .collect::<Vec<_>>()
        .join(" ")
}

/// The same quantities from the expressions the generated code computes
/// (`symdyn_codegen::compiled_named`: the derivation's cheapest form per
/// entry, of these functions only), evaluated at the state.
fn symbolic(spec: &Spec, q: &[f64], qd: &[f64], qdd: &[f64]) -> Result<Vec<Vec<f64>>, CliError> {
    let names = QUANTITIES.map(|(name, _)| name);
    let compiled =
        symdyn_codegen::compiled_named(spec, &names).map_err(|e| CliError::Model(e.to_string()))?;
    let n = spec.dof();
    let mut env = Env::new();
    for (i, ((q, qd), qdd)) in q.iter().zip(qd).zip(qdd).enumerate() {
        env.set(&format!("q{}", i + 1), *q);
        env.set(&format!("qd{}", i + 1), *qd);
        env.set(&format!("qdd{}", i + 1), *qdd);
    }
    // Row-major values of one function's matrix, from its emitted layout.
    let values = |name: &str| -> Result<Vec<f64>, CliError> {
        let function = compiled
            .iter()
            .find(|c| c.name == name)
            .ok_or_else(|| CliError::Model(format!("no generated `{name}`")))?;
        let v = eval_many(&function.outputs, &env)
            .map_err(|e| CliError::Model(format!("evaluating the generated `{name}`: {e}")))?;
        let row_major = |rows: usize, cols: usize, at: &dyn Fn(usize, usize) -> f64| {
            (0..rows)
                .flat_map(|r| (0..cols).map(move |c| (r, c)))
                .map(|(r, c)| at(r, c))
                .collect::<Vec<f64>>()
        };
        Ok(match function.shape {
            Shape::Pose => row_major(4, 4, &|r, c| match r {
                3 => f64::from(u8::from(c == 3)),
                _ => v[3 * c + r],
            }),
            Shape::Jacobian => row_major(6, n, &|r, c| v[6 * c + r]),
            Shape::Square => row_major(n, n, &|r, c| v[n * c + r]),
            Shape::Symmetric => row_major(n, n, &|r, c| {
                let (i, j) = (r.min(c), r.max(c));
                v[i * n - i * (i + 1) / 2 + j]
            }),
            _ => v,
        })
    };
    // Friction is not polynomial; the generated code adds it the same way.
    let friction = spec.joints.iter().zip(qd).map(|(j, &v)| {
        let d = &j.drive;
        d.viscous * v
            + if v > 0.0 {
                d.coulomb[0]
            } else if v < 0.0 {
                d.coulomb[1]
            } else {
                0.0
            }
    });
    let mut tau = values("inverse_dynamics")?;
    for (t, f) in tau.iter_mut().zip(friction) {
        *t += f;
    }
    Ok(vec![
        values("fkine")?,
        values("jacobian")?,
        values("mass_matrix")?,
        values("coriolis")?,
        values("gravity")?,
        tau,
    ])
}
