//! The study's closed forms term by term beside the derived ones (study
//! arm only): each coefficient of `B`, `C` and `g` as derived, its value,
//! and the number the study prints for the same term.

use symdyn_expr::{Env, Expr};

use crate::closed_form::ClosedForms;
use crate::document::Document;
use crate::hand_form;
use crate::latex;

/// Which matrix an entry is in.
#[derive(Clone, Copy)]
enum Matrix {
    Inertia,
    Coriolis,
    Gravity,
    Potential,
}

/// One term the study prints: entry (row, column, 1-based), the term's
/// velocity and configuration part as the report writes it, the study's
/// coefficient and half a unit of its last printed digit.
struct StudyTerm {
    matrix: Matrix,
    row: usize,
    col: usize,
    basis: &'static str,
    value: f64,
    resolution: f64,
}

const fn term(
    matrix: Matrix,
    row: usize,
    col: usize,
    basis: &'static str,
    value: f64,
    resolution: f64,
) -> StudyTerm {
    StudyTerm {
        matrix,
        row,
        col,
        basis,
        value,
        resolution,
    }
}

/// The study's sections 3.2–3.4, its `sin(2 q_3)` written as
/// `2 sin q_3 cos q_3` (so its 0.603 is 1.206 here, resolution doubled).
const STUDY: &[StudyTerm] = {
    use Matrix::{Coriolis as C, Gravity as G, Inertia as B, Potential as U};
    &[
        term(B, 1, 1, "d_{1}^{2}", 6.33, 0.005),
        term(B, 1, 1, "d_{1} d_{3} \\sin q_{3}", -2.41, 0.005),
        term(B, 1, 1, "d_{3}^{2} \\sin^{2} q_{3}", 1.21, 0.005),
        term(B, 1, 1, "\\sin^{2} q_{3}", 0.069, 0.0005),
        term(B, 1, 1, "", 0.232, 0.0005),
        term(B, 2, 2, "", 4.57, 0.005),
        term(B, 2, 3, "d_{3} \\sin q_{3}", -1.21, 0.005),
        term(B, 3, 3, "d_{3}^{2}", 1.21, 0.005),
        term(B, 3, 3, "", 0.0695, 0.00005),
        term(
            C,
            1,
            1,
            "d_{1} d_{3} \\dot{q}_{3} \\cos q_{3}",
            -1.21,
            0.005,
        ),
        term(
            C,
            1,
            1,
            "d_{3}^{2} \\dot{q}_{3} \\cos q_{3} \\sin q_{3}",
            1.206,
            0.001,
        ),
        term(
            C,
            1,
            1,
            "\\dot{q}_{3} \\cos q_{3} \\sin q_{3}",
            0.069,
            0.0001,
        ),
        term(C, 2, 3, "d_{3} \\dot{q}_{3} \\cos q_{3}", -1.21, 0.005),
        term(G, 2, 1, "", 45.0, 0.05),
        term(G, 3, 1, "d_{3} \\sin q_{3}", -12.0, 0.05),
        term(U, 1, 1, "d_{2}", -34.3, 0.05),
        term(U, 1, 1, "d_{3} \\cos q_{3}", -11.8, 0.05),
        term(U, 1, 1, "q_{2}", -44.9, 0.05),
    ]
};

/// The entries compared, in the order of the table.
const ENTRIES: &[(Matrix, usize, usize)] = &[
    (Matrix::Inertia, 1, 1),
    (Matrix::Inertia, 2, 2),
    (Matrix::Inertia, 2, 3),
    (Matrix::Inertia, 3, 3),
    (Matrix::Coriolis, 1, 1),
    (Matrix::Coriolis, 2, 3),
    (Matrix::Gravity, 2, 1),
    (Matrix::Gravity, 3, 1),
    (Matrix::Potential, 1, 1),
];

fn entry(forms: &ClosedForms, matrix: Matrix, row: usize, col: usize) -> (String, Expr) {
    match matrix {
        Matrix::Inertia => (
            format!("B_{{{row}{col}}}"),
            forms.mass_matrix.get(row - 1, col - 1),
        ),
        Matrix::Coriolis => (
            format!("C_{{{row}{col}}}"),
            forms.coriolis.get(row - 1, col - 1),
        ),
        Matrix::Gravity => (format!("g_{{{row}}}"), forms.gravity.get(row - 1, 0)),
        Matrix::Potential => ("U".into(), forms.potential_energy),
    }
}

fn same_entry(a: Matrix, b: Matrix) -> bool {
    std::mem::discriminant(&a) == std::mem::discriminant(&b)
}

/// Appends the term-by-term table (the study arm's forms, in its symbols).
pub fn section(doc: &mut Document, forms: &ClosedForms) {
    let mut env = Env::new();
    for (name, value) in &forms.lengths {
        env.set(name, *value);
    }
    let mut rows = Vec::new();
    for &(matrix, row, col) in ENTRIES {
        let (name, e) = entry(forms, matrix, row, col);
        let Some(derived) = hand_form::terms(e, &env) else {
            continue;
        };
        let study: Vec<&StudyTerm> = STUDY
            .iter()
            .filter(|t| same_entry(t.matrix, matrix) && t.row == row && t.col == col)
            .collect();
        let mut bases: Vec<&str> = derived.iter().map(|t| t.basis.as_str()).collect();
        for t in &study {
            if !bases.contains(&t.basis) {
                bases.push(t.basis);
            }
        }
        for basis in bases {
            let ours = derived.iter().find(|t| t.basis == basis);
            let theirs = study.iter().find(|t| t.basis == basis);
            let value = ours.and_then(|t| t.value);
            let verdict = match (value, theirs) {
                (Some(v), Some(t)) if (v - t.value).abs() <= t.resolution => "agrees",
                (Some(v), Some(t)) if (v + t.value).abs() <= t.resolution => "opposite sign",
                (Some(_), Some(_)) => "differs",
                (None, Some(_)) => "not in the derivation",
                (_, None) => "not in the study",
            };
            rows.push(vec![
                format!("${name}$"),
                if basis.is_empty() {
                    "$1$".into()
                } else {
                    format!("${basis}$")
                },
                ours.map_or("—".into(), |t| format!("${}$", t.coefficient)),
                value.map_or("—".into(), |v| format!("${}$", latex::number(v))),
                theirs.map_or("—".into(), |t| format!("${}$", latex::number(t.value))),
                verdict.into(),
            ]);
        }
    }
    doc.paragraph("**Term by term against the study.** Each entry of $B$, $C$ and $g$ above, and $U$ of section 2.2, one row per product of lengths, velocities, sines and cosines, with its coefficient as derived, that coefficient's value for this arm, and the number the study prints for the same product (its $\\sin 2q_3$ written as $2 \\sin q_3 \\cos q_3$, so its 0.603 is 1.206 here). A value agrees when it rounds to the study's printed digits. The $d_1 d_3$ terms and $B_{22}$, $B_{23}$ and $C_{23}$ agree; the $d_1^2$ and $d_3^2$ terms differ by the parallel-axis term counted twice (erratum 4: the study's $6.33 = m_1/2 + m_2 + m_3$, its $1.21 = m_3/2$ where $m_3/4$ is right); the terms with inertias alone ($\\sin^2 q_3$ and the constant) differ because the study's link geometry is lost with its figures (these inertias are those of the boxes of section 2.1); the study rounds $(m_2 + m_3) g_0 = 44.8$ to 45.0 in $g_2$ and $m_3 g_0 / 2 = 11.8$ to 12.0 in $g_3$; and its $U$ has every sign reversed (erratum 5), its $d_2$ and $q_2$ coefficients less than 0.1 off, and no constant $d_b$ term (which no force depends on). The one grouping the engine does not make is the study's $\\sin 2q_3$: products of sines and cosines stay products.");
    doc.table(
        [
            "entry",
            "term",
            "coefficient (derived)",
            "value",
            "the study",
            "",
        ]
        .map(String::from)
        .to_vec(),
        rows,
    );
}
