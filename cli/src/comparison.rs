//! The study's section 4.3 table: B, C q̇, g and τ at one state from the
//! generated Lagrange terms (the closed-form code of `symdyn-robots`: B,
//! Christoffel C, g), from the numeric recursive Newton–Euler (B column by
//! column as `RNE(q, 0, e_i)` without gravity, as the study does), and from
//! the Robotics Toolbox fixture, with the differences.

use nalgebra::SVector;
use symdyn_model::{NumericModel, RobotModel, rne};

use crate::document::{self, Document};
use crate::error::CliError;
use crate::fixture::FixtureState;
use crate::latex::number;
use crate::robots::Robot;

/// B (row-major), C q̇, g and τ from one source.
struct Terms {
    b: Vec<f64>,
    c_qd: Vec<f64>,
    g: Vec<f64>,
    tau: Vec<f64>,
}

/// The terms from any `RobotModel` (the generated code).
fn lagrange<const M: usize, R: RobotModel<M>>(
    model: &R,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
) -> Terms {
    let q = SVector::<f64, M>::from_column_slice(q);
    let qd = SVector::<f64, M>::from_column_slice(qd);
    let qdd = SVector::<f64, M>::from_column_slice(qdd);
    let b = model.mass_matrix(&q);
    let c_qd = model.coriolis(&q, &qd) * qd;
    let g = model.gravity(&q);
    // τ = B q̈ + C q̇ + g (+ friction): the equation of motion, assembled.
    let tau = b * qdd + c_qd + g + model.friction(&qd);
    Terms {
        b: (0..M)
            .flat_map(|r| (0..M).map(move |c| b[(r, c)]))
            .collect(),
        c_qd: c_qd.as_slice().to_vec(),
        g: g.as_slice().to_vec(),
        tau: tau.as_slice().to_vec(),
    }
}

/// The generated robot of a known robot's name.
fn generated(name: &str, q: &[f64], qd: &[f64], qdd: &[f64]) -> Option<Terms> {
    use symdyn_robots::{Panda, Pendulum, Puma560, Puma560Rigid, Rpr, Stanford};
    Some(match name {
        "rpr" => lagrange::<3, _>(&Rpr, q, qd, qdd),
        "puma560" => lagrange::<6, _>(&Puma560, q, qd, qdd),
        "puma560_nodrive" => lagrange::<6, _>(&Puma560Rigid, q, qd, qdd),
        "stanford" => lagrange::<6, _>(&Stanford, q, qd, qdd),
        "panda" => lagrange::<7, _>(&Panda, q, qd, qdd),
        "pendulum" => lagrange::<1, _>(&Pendulum, q, qd, qdd),
        _ => return None,
    })
}

/// The terms of the numeric recursive Newton–Euler algorithm.
fn newton_euler<const N: usize>(
    model: &NumericModel<N>,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
) -> Terms {
    let q = SVector::<f64, N>::from_column_slice(q);
    let qd = SVector::<f64, N>::from_column_slice(qd);
    let qdd = SVector::<f64, N>::from_column_slice(qdd);
    let zero = SVector::<f64, N>::zeros();
    let chain = model.chain();
    // B e_i = RNE(q, 0, e_i) without gravity (the study's section 4.2).
    let columns: Vec<SVector<f64, N>> = (0..N)
        .map(|i| {
            rne::rne(
                chain,
                &q,
                &zero,
                &SVector::<f64, N>::from_fn(|k, _| f64::from(u8::from(k == i))),
                false,
            )
        })
        .collect();
    let c_qd = rne::rne(chain, &q, &qd, &zero, false);
    let g = rne::rne(chain, &q, &zero, &zero, true);
    let tau = rne::rne(chain, &q, &qd, &qdd, true) + model.friction(&qd);
    Terms {
        b: (0..N)
            .flat_map(|r| columns.iter().map(move |col| col[r]))
            .collect(),
        c_qd: c_qd.as_slice().to_vec(),
        g: g.as_slice().to_vec(),
        tau: tau.as_slice().to_vec(),
    }
}

/// The table at the fixture's `state` as document blocks.
pub fn compare<const N: usize>(robot: &Robot, state: &FixtureState) -> Result<Document, CliError> {
    let (q, qd, qdd) = (&state.q, &state.qd, &state.qdd);
    if q.len() != N || qd.len() != N || qdd.len() != N {
        return Err(CliError::Model(format!(
            "the fixture of '{}' has states of {} joints, the robot has {N}",
            robot.spec.name,
            q.len()
        )));
    }
    let model = NumericModel::<N>::new(&robot.spec).map_err(|e| CliError::Model(e.to_string()))?;
    let rne = newton_euler(&model, q, qd, qdd);
    let lag = generated(&robot.spec.name, q, qd, qdd);
    let toolbox = Terms {
        b: state.inertia.iter().flatten().copied().collect(),
        c_qd: state.coriolis_times_qd(),
        g: state.gravload.clone(),
        tau: state.rne.clone(),
    };
    let friction = if crate::report::has_friction(&robot.spec) {
        (
            " + \\tau_f(\\dot q)",
            " (the drives' friction $\\tau_f$ is in the $\\tau$ rows only, not in $C \\dot q$ or $g$)",
        )
    } else {
        ("", "")
    };
    let mut doc = Document::default();
    doc.paragraph(format!(
        "At the state $q = ({})$, $\\dot q = ({})$, $\\ddot q = ({})$ (for the study arm, the study's state). Lagrange: the generated closed-form code, $\\tau = B\\ddot q + C\\dot q + g{}${}. Newton–Euler: the numeric recursion, $B e_i = \\mathrm{{NE}}(q, 0, e_i, 0)$. Toolbox: the Robotics Toolbox for Python, the values written by the repository's pinned fixture script (its record of the model: `{}`).",
        join(q),
        join(qd),
        join(qdd),
        friction.0,
        friction.1,
        robot
            .fixture
            .as_ref()
            .map_or(String::new(), |f| f.source.replace('`', "'"))
    ));
    let Some(lag) = lag else {
        doc.paragraph(format!(
            "No generated code of '{}' is built into symdyn to compare.",
            document::text(&robot.spec.name)
        ));
        return Ok(doc);
    };
    let mut rows = Vec::new();
    let mut worst_rne: f64 = 0.0;
    let mut worst_toolbox: f64 = 0.0;
    let mut push = |label: String, l: f64, r: f64, t: f64| {
        worst_rne = worst_rne.max((l - r).abs());
        worst_toolbox = worst_toolbox.max((l - t).abs());
        rows.push(vec![
            label,
            number(l),
            number(r),
            number(t),
            number(l - r),
            number(l - t),
        ]);
    };
    for i in 0..N {
        for j in i..N {
            let k = i * N + j;
            push(
                format!("$B_{{{}{}}}$", i + 1, j + 1),
                lag.b[k],
                rne.b[k],
                toolbox.b[k],
            );
        }
    }
    for i in 0..N {
        push(
            format!("$(C\\dot q)_{{{}}}$", i + 1),
            lag.c_qd[i],
            rne.c_qd[i],
            toolbox.c_qd[i],
        );
    }
    for i in 0..N {
        push(
            format!("$g_{{{}}}$", i + 1),
            lag.g[i],
            rne.g[i],
            toolbox.g[i],
        );
    }
    for i in 0..N {
        push(
            format!("$\\tau_{{{}}}$", i + 1),
            lag.tau[i],
            rne.tau[i],
            toolbox.tau[i],
        );
    }
    doc.table(
        [
            "",
            "Lagrange (generated)",
            "Newton–Euler (numeric)",
            "Robotics Toolbox",
            "Lagrange − NE",
            "Lagrange − toolbox",
        ]
        .map(String::from)
        .to_vec(),
        rows,
    );
    doc.paragraph(format!(
        "Largest difference: {} between Lagrange and Newton–Euler, {} between Lagrange and the toolbox (B is symmetric; its lower triangle is not repeated).",
        number(worst_rne),
        number(worst_toolbox)
    ));
    if robot.spec.name == "rpr" {
        doc.paragraph("The study's own table ($B_{11} = 1.5$, $B_{33} = 0.14$, $C \\dot q = (15.0, -7.1, 9.5)$, $\\tau = (8.7, 50, 13)$) differs in $B_{11}$, $B_{33}$, $(C \\dot q)_1$, $(C \\dot q)_3$ and $\\tau$ because it counts the parallel-axis term twice (erratum 4); $B_{22}$, $B_{23}$, $g$ and $(C \\dot q)_2$ agree with the values above.");
    }
    Ok(doc)
}

fn join(v: &[f64]) -> String {
    v.iter().map(|x| number(*x)).collect::<Vec<_>>().join(", ")
}
