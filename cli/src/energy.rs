//! Section 2 of the report: the kinetic energy step by step (link
//! inertias, the parallel-axis term, each link's Jacobians, `B`, `T`) and
//! the potential energy.

use symdyn_model::Spec;

use crate::closed_form::{ClosedForms, ExprMatrix};
use crate::document::Document;
use crate::latex;

/// Rows `from..from + 3` of a 6×N matrix.
fn rows3(m: &ExprMatrix, from: usize) -> ExprMatrix {
    ExprMatrix {
        rows: 3,
        cols: m.cols,
        entries: m.entries[from * m.cols..(from + 3) * m.cols].to_vec(),
    }
}

/// Section 2.
pub fn section(doc: &mut Document, spec: &Spec, forms: &ClosedForms, study_arm: bool) {
    doc.heading(2, "2 Kinetic and potential energy");
    doc.heading(3, "2.1 Kinetic energy");
    if study_arm {
        doc.paragraph("**Link inertias.** Each link is a solid box of homogeneous density along its length, with a 0.05 m × 0.05 m cross-section (the study's figures with its geometry are lost); the masses are the study's (it labels them $V$, erratum 8). About its centre of mass, in the link frame, a box of sides $a$, $b$, $c$ along $x$, $y$, $z$ has");
        doc.math("I_C = \\frac{m}{12} \\begin{pmatrix} b^2 + c^2 & 0 & 0 \\\\ 0 & a^2 + c^2 & 0 \\\\ 0 & 0 & a^2 + b^2 \\end{pmatrix}");
        doc.paragraph("(a solid cylinder of radius $r$ and length $h$ along $x$ has $I_{xx} = m r^2/2$, $I_{yy} = I_{zz} = m (3 r^2 + h^2)/12$: erratum 3). The values are in section 1.1.");
    }
    doc.paragraph("**Parallel axis.** About the link frame's origin, with $r$ the centre of mass in that frame, $I_O = I_C + m (r^T r\\, I_3 - r r^T)$ (Steiner). This shifted inertia belongs with the Jacobian of the frame origin; used with the centre-of-mass Jacobian below it counts the $m r^2$ term twice (erratum 4). The derivation uses $I_C$ with the centre-of-mass Jacobian, once.");
    doc.paragraph("**Each link's Jacobians.** Column $j \\le i$ of the Jacobian of link $i$'s centre of mass $p_{C_i}$ is $J_{P_j}^{(i)} = z_{j-1}$ (prismatic) or $z_{j-1} \\times (p_{C_i} - p_{j-1})$ (revolute), and $J_{O_j}^{(i)} = 0$ (prismatic) or $z_{j-1}$ (revolute); columns $j > i$ are zero.");
    if forms.com_jacobians.is_empty() {
        doc.paragraph(format!(
            "For {} joints the {} per-link Jacobians are not printed.",
            spec.dof(),
            2 * spec.dof()
        ));
    }
    for (i, j) in forms.com_jacobians.iter().enumerate() {
        doc.math(format!(
            "J_P^{{({n})}} = {}, \\quad J_O^{{({n})}} = {}",
            latex::matrix(&rows3(j, 0)),
            latex::matrix(&rows3(j, 3)),
            n = i + 1
        ));
    }
    doc.paragraph(
        "**Inertia matrix and kinetic energy.** With $R_i$ the rotation of link $i$'s frame,",
    );
    doc.math("B(q) = \\sum_{i=1}^{n} \\left( m_i J_P^{(i)T} J_P^{(i)} + J_O^{(i)T} R_i I_{C_i} R_i^T J_O^{(i)} \\right), \\qquad T(q, \\dot q) = \\frac12 \\dot q^T B(q)\\, \\dot q");
    doc.paragraph("($B$ is printed in section 3.1.) Expanded:");
    // Written as ½ (q̇ᵀ B q̇), the way T is defined, so its coefficients
    // are B's.
    let twice = latex::expr(forms.kinetic_energy * symdyn_expr::Expr::int(2));
    let kinetic = if twice.starts_with("\\text") {
        twice
    } else {
        format!("\\frac{{1}}{{2}} \\left({twice}\\right)")
    };
    doc.math(format!("T(q, \\dot q) = {kinetic}"));
    doc.heading(3, "2.2 Potential energy");
    doc.paragraph("$U = -\\sum_i m_i g_0^T p_{C_i}$; with $g_0$ pointing down this is $+g_0 \\sum_i m_i z_{C_i}$ (erratum 5: the study's signs are reversed, its $g(q)$ is right).");
    doc.math(format!("U(q) = {}", latex::expr(forms.potential_energy)));
}
