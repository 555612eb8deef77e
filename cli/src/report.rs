//! `symdyn report`: the study as a document. Sections are built as plain
//! data ([`Document`]) from the robot's spec, then written as Markdown (and
//! HTML) beside the plot files and scenario logs.

use std::time::Instant;

use symdyn_model::{Geometry, JointKind, Spec};

use crate::cli::ReportArgs;
use crate::closed_form::{self, ClosedForms, Symbols};
use crate::comparison;
use crate::document::{self, Document};
use crate::dof::with_dof;
use crate::energy;
use crate::error::CliError;
use crate::experiments;
use crate::ik;
use crate::latex;
use crate::op_counts;
use crate::robots::{self, Robot};
use crate::theory;

/// Runs `symdyn report`.
pub fn run(args: &ReportArgs) -> Result<(), CliError> {
    let started = Instant::now();
    let robot = robots::load_with(&args.robot, &args.chain)?;
    let ik_target = match args.ik_target.as_ref().map(|t| &t.0) {
        Some(t) if t.len() != 3 => {
            return Err(CliError::invalid(
                "--ik-target",
                format!(
                    "an end-effector position has 3 coordinates, {} were given",
                    t.len()
                ),
            ));
        }
        Some(t) => Some([t[0], t[1], t[2]]),
        None => None,
    };
    if ik_target.is_some() && !ik::applies_to(&robot.spec) {
        return Err(CliError::invalid(
            "--ik-target",
            format!(
                "closed-form inverse kinematics exists for the study's arm (rpr), not for '{}'",
                robot.spec.name
            ),
        ));
    }
    let plots_dir = args.out.join("plots");
    let logs_dir = args.out.join("logs");
    for dir in [&args.out, &plots_dir, &logs_dir] {
        std::fs::create_dir_all(dir).map_err(|e| CliError::io(dir, e))?;
    }

    let mut doc = Document::default();
    doc.heading(
        1,
        format!("Robot study: {}", document::text(&robot.spec.name)),
    );
    doc.paragraph(format!(
        "Written by symdyn {} from the robot description {}. The sections follow the study they reproduce (its numbering, 1 to 14), with the study's errors corrected where it has them (its errata are cited by number). Every formula is computed from the robot description by symbolic algebra (the same algorithms that the generated code and the numeric model run on numbers); every number is computed, none is copied from the study. Joint variables are $q_i$, their rates $\\dot q_i$; SI units, angles in radians.",
        env!("CARGO_PKG_VERSION"),
        document::text(&robot.origin)
    ));
    doc.heading(2, "Contents");
    doc.contents();

    let dof = robot.spec.dof();
    let study_arm = ik::applies_to(&robot.spec);
    let symbols = if study_arm {
        Symbols::Study
    } else if args.symbolic_lengths {
        Symbols::Lengths
    } else {
        Symbols::None
    };
    let forms = with_dof!(dof, N => closed_form::derive::<N>(&robot.spec, symbols)?, _ => {
        return Err(CliError::Model(format!("{dof} joints are not supported")));
    });
    doc.heading(2, "1 Kinematics");
    robot_section(&mut doc, &robot.spec, &forms);
    kinematics_section(&mut doc, &robot.spec, &forms, study_arm);
    ik_section(&mut doc, &robot.spec, ik_target)?;
    jacobian_sections(&mut doc, &forms, study_arm);
    energy::section(&mut doc, &robot.spec, &forms, study_arm);
    lagrange_section(&mut doc, &forms, study_arm, &robot.spec);
    doc.heading(2, "4 Newton–Euler formulation");
    doc.heading(3, "4.1 The recursion and its uses");
    theory::newton_euler(&mut doc);
    comparison_section(&mut doc, &robot)?;
    doc.heading(2, "5 Operational-space dynamics");
    theory::operational_space(&mut doc, &robot.spec, study_arm)?;
    let failures = if args.no_scenarios {
        doc.heading(2, "6–14 Control");
        doc.paragraph(
            "The control experiments are left out of this report (it was asked for without them).",
        );
        Vec::new()
    } else {
        experiments::section(&mut doc, &robot.spec, &args.out)?
    };
    op_counts_section(&mut doc, &robot.spec)?;

    let markdown = args.out.join("report.md");
    std::fs::write(&markdown, doc.to_markdown()).map_err(|e| CliError::io(&markdown, e))?;
    println!("wrote {}", markdown.display());
    let html = args.out.join("report.html");
    std::fs::write(
        &html,
        doc.to_html(&format!("Robot study: {}", robot.spec.name)),
    )
    .map_err(|e| CliError::io(&html, e))?;
    println!("wrote {}", html.display());
    println!(
        "{} plot files in {}, in {:.1} s",
        2 * doc.images().count(),
        plots_dir.display(),
        started.elapsed().as_secs_f64()
    );
    if !failures.is_empty() {
        return Err(CliError::ChecksFailed(failures));
    }
    Ok(())
}

fn joint_symbol(i: usize) -> String {
    format!("q_{{{}}}", i + 1)
}

/// Section 1.1: DH table, base, tool, gravity, links, and the symbols.
fn robot_section(doc: &mut Document, spec: &Spec, forms: &ClosedForms) {
    doc.heading(3, "1.1 Robot model and DH table");
    let convention = match spec.convention {
        symdyn_model::Convention::Standard => "standard",
        symdyn_model::Convention::Modified => "modified (Craig)",
    };
    doc.paragraph(format!(
        "{} joints, {} Denavit–Hartenberg convention. Gravity in the world frame B: $g_0 = ({})$ m/s². The frames are those of the DH rows below (the study draws them in its Figure 1; here the transforms of section 1.2 place them).",
        spec.dof(),
        convention,
        spec.gravity.map(latex::number).join(", ")
    ));
    let mut rows = Vec::new();
    let mut has_axis_joints = false;
    for (i, joint) in spec.joints.iter().enumerate() {
        let kind = match joint.kind {
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
        };
        match joint.geometry {
            Geometry::Dh { theta, d, a, alpha } => {
                let q = joint_symbol(i);
                let (theta, d) = match joint.kind {
                    JointKind::Revolute => (
                        latex::plus_variable(&latex::angle(theta), &q),
                        latex::number(d),
                    ),
                    JointKind::Prismatic => (
                        latex::angle(theta),
                        latex::plus_variable(&latex::number(d), &q),
                    ),
                };
                rows.push(vec![
                    format!("{}–{}", i, i + 1),
                    document::text(&spec.joint_name(i)),
                    kind.to_string(),
                    format!("${theta}$"),
                    format!("${d}$"),
                    format!("${}$", latex::number(a)),
                    format!("${}$", latex::angle(alpha)),
                ]);
            }
            Geometry::Axis { .. } => has_axis_joints = true,
        }
    }
    if !rows.is_empty() {
        doc.table(
            [
                "frames",
                "joint",
                "type",
                "$\\theta$ [rad]",
                "$d$ [m]",
                "$a$ [m]",
                "$\\alpha$ [rad]",
            ]
            .map(String::from)
            .to_vec(),
            rows,
        );
    }
    if has_axis_joints {
        doc.paragraph("Some joints are given by an origin and an axis (a URDF joint) rather than a DH row; their transforms are in section 1.2.");
    }
    let transform = |t: &symdyn_model::Transform| {
        if t.is_identity() {
            "identity".to_string()
        } else {
            format!(
                "rotation ${}$, translation $({})$ m",
                latex::numbers(3, 3, &t.rotation.concat()),
                t.translation.map(latex::number).join(", ")
            )
        }
    };
    doc.paragraph(format!(
        "Base (world B → frame 0): {}. Tool (last frame → end effector E): {}.",
        transform(&spec.base),
        transform(&spec.tool)
    ));
    let links = spec
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| {
            let l = &j.link;
            vec![
                format!("{}", i + 1),
                latex::number(l.mass),
                format!("$({})$", l.com.map(latex::number).join(", ")),
                format!("${}$", latex::numbers(3, 3, &l.inertia.concat())),
            ]
        })
        .collect();
    doc.paragraph("Links: mass, centre of mass in the link's own frame, inertia tensor about the centre of mass in that frame.");
    doc.table(
        ["link", "mass [kg]", "centre of mass [m]", "inertia [kg m²]"]
            .map(String::from)
            .to_vec(),
        links,
    );
    if !forms.lengths.is_empty() {
        let list: Vec<String> = forms
            .lengths
            .iter()
            .map(|(name, value)| {
                format!(
                    "${} = {}$",
                    symdyn_expr::latex_name(name),
                    latex::number(*value)
                )
            })
            .collect();
        doc.paragraph(format!(
            "The closed forms below are written in the study's symbols, so they compare with its hand derivation term by term: {} (lengths in m, masses in kg, inertias about the centre of mass in kg m², gravity in m/s²). A centre of mass halfway along a link is written as half its length ($-d_1/2$). With symbols the algebra is exact: a term that cancels is gone, not left as a rounding residue.",
            list.join(", ")
        ));
    }
}

/// Section 1.2: transforms, p_E.
fn kinematics_section(doc: &mut Document, spec: &Spec, forms: &ClosedForms, study_arm: bool) {
    doc.heading(3, "1.2 Direct kinematics");
    if forms.largest_entry_nodes > closed_form::MAX_SIMPLIFY_NODES
        || forms.largest_entry_nodes > latex::MAX_ENTRY_CHARS
    {
        doc.paragraph(format!(
            "Some closed forms of this robot are too large to read (the largest entry is a graph of {} nodes): those entries are summarised by their size instead of printed. The code `symdyn generate` emits holds every one of them; appendix A counts its operations.",
            forms.largest_entry_nodes
        ));
    }
    doc.paragraph("Frame to frame ($T_i^{i-1}$, the DH row of joint $i$), sines and cosines written in full and the products simplified ($\\sin^2 q + \\cos^2 q = 1$):");
    doc.math(format!("T_0^B = {}", latex::matrix(&forms.base)));
    for (i, t) in forms.link_transforms.iter().enumerate() {
        doc.math(format!("T_{{{}}}^{{{}}} = {}", i + 1, i, latex::matrix(t)));
    }
    doc.paragraph("Every frame in the base frame, $T_i^B = T_0^B T_1^0 \\cdots T_i^{i-1}$:");
    for (i, t) in forms.frames.iter().enumerate() {
        doc.math(format!("T_{{{}}}^B = {}", i + 1, latex::matrix(t)));
    }
    if !spec.tool.is_identity() {
        doc.math(format!("T_E^B = {}", latex::matrix(&forms.end_effector)));
    }
    doc.paragraph(if study_arm {
        "The end-effector position, the study's $p_E^B$ with its factor $\\cos q_1 (d_1 - d_3 \\sin q_3)$ (the study's $\\cos(q_3 + \\pi/2) = -\\sin q_3$):"
    } else {
        "The end-effector position:"
    });
    doc.math(format!("p_E = {}", latex::matrix(&forms.p_e)));
}

/// Section 1.3: closed-form inverse kinematics (study arm).
fn ik_section(doc: &mut Document, spec: &Spec, target: Option<[f64; 3]>) -> Result<(), CliError> {
    doc.heading(3, "1.3 Inverse kinematics");
    if !ik::applies_to(spec) {
        doc.paragraph(format!(
            "The closed-form inverse kinematics is the study arm's (erratum 1); '{}' is solved numerically (damped least squares) by the model.",
            document::text(&spec.name)
        ));
        return Ok(());
    }
    let section = ik::section(spec, target)?;
    doc.blocks.extend(section.blocks);
    Ok(())
}

/// Sections 1.4–1.5: the Jacobians.
fn jacobian_sections(doc: &mut Document, forms: &ClosedForms, study_arm: bool) {
    doc.heading(3, "1.4 Geometric Jacobian");
    doc.paragraph("World frame, rows $(\\dot p_E, \\omega_E)$; column $i$ is $(z_{i-1}, 0)$ for a prismatic joint and $(z_{i-1} \\times (p_E - p_{i-1}), z_{i-1})$ for a revolute one (erratum 2: the study's formula has $p_E \\times p_{i-1}$, its result is right).");
    doc.math(format!("J(q) = {}", latex::matrix(&forms.jacobian)));
    doc.heading(3, "1.5 Analytical Jacobian (ZYZ Euler angles)");
    doc.paragraph("$J_A = T_A(\\phi)^{-1} J$ with $T_A = \\mathrm{diag}(I, T(\\phi))$ and $T(\\phi) = \\begin{pmatrix} 0 & -\\sin\\varphi & \\cos\\varphi\\sin\\vartheta \\\\ 0 & \\cos\\varphi & \\sin\\varphi\\sin\\vartheta \\\\ 1 & 0 & \\cos\\vartheta \\end{pmatrix}$, singular where $\\sin\\vartheta = 0$.");
    if study_arm {
        doc.paragraph("For this arm the end effector's $z$ axis is $(\\sin q_1, -\\cos q_1, 0)$, horizontal, so its ZYZ angles are $\\vartheta = \\pi/2$ for every $q$ and $\\varphi = q_1 - \\pi/2$. Substituted, the study's rows $\\sin(\\phi - q_1)\\cos\\vartheta/\\sin\\vartheta$, $-\\cos(\\phi - q_1)$, $-\\sin(\\phi - q_1)/\\sin\\vartheta$ become constants, as the computation from the rotation entries gives:");
    } else {
        doc.paragraph("Written with the end effector's rotation entries $r_{ij}(q)$ in place of the angles ($\\sin^2\\vartheta = r_{13}^2 + r_{23}^2$):");
    }
    doc.math(format!("J_A = {}", latex::matrix(&forms.analytic_jacobian)));
}

/// Whether a joint's drive has viscous or Coulomb friction, which
/// `inverse_dynamics` adds to the torque.
pub fn has_friction(spec: &Spec) -> bool {
    spec.joints.iter().any(|j| j.drive.has_friction())
}

/// Section 3: B, C, g, the equation of motion and Ḃ − 2C.
fn lagrange_section(doc: &mut Document, forms: &ClosedForms, study_arm: bool, spec: &Spec) {
    doc.heading(2, "3 Lagrangian dynamics");
    doc.paragraph("From $\\mathcal{L} = T - U$ (section 2), $\\frac{d}{dt} \\frac{\\partial \\mathcal{L}}{\\partial \\dot q} - \\frac{\\partial \\mathcal{L}}{\\partial q} = \\tau$ gives the equation of motion $B(q) \\ddot q + C(q, \\dot q) \\dot q + g(q) = \\tau$.");
    let friction = has_friction(spec);
    let mut drives = Vec::new();
    if spec.joints.iter().any(|j| j.drive.armature != 0.0) {
        drives.push("the armature $G^2 J_m$ adds to the diagonal of $B(q)$ below");
    }
    if friction {
        drives.push("the friction $\\tau_f(\\dot q)$, viscous $b_i \\dot q_i$ plus Coulomb $\\tau_{c,i}^{\\pm}$ by the sign of $\\dot q_i$, adds to the torque: $\\tau = B(q)\\, \\ddot q + C(q, \\dot q)\\, \\dot q + g(q) + \\tau_f(\\dot q)$ in the equations and tables below");
    }
    if !drives.is_empty() {
        doc.paragraph(format!(
            "This robot's joints have drive terms (joint side): {}.",
            drives.join(", and ")
        ));
    }
    doc.heading(3, "3.1 Inertia matrix");
    doc.paragraph("$B(q)$ of section 2.1, the inertia about each centre of mass with the centre-of-mass Jacobian, counted once (erratum 4: the study adds the parallel-axis term twice, which is why its $B_{11}$ and $B_{33}$ differ).");
    doc.math(format!("B(q) = {}", latex::matrix(&forms.mass_matrix)));
    doc.heading(3, "3.2 Coriolis and centrifugal matrix");
    doc.paragraph("$C_{ij} = \\sum_k c_{ijk} \\dot q_k$ with the Christoffel symbols $c_{ijk} = \\frac12 \\left(\\frac{\\partial b_{ij}}{\\partial q_k} + \\frac{\\partial b_{ik}}{\\partial q_j} - \\frac{\\partial b_{jk}}{\\partial q_i}\\right)$ (erratum 6: the last sign is minus).");
    doc.math(format!(
        "C(q, \\dot q) = {}",
        latex::matrix(&forms.coriolis)
    ));
    doc.heading(3, "3.3 Gravity");
    doc.paragraph("$g_i(q) = \\partial U / \\partial q_i = -\\sum_j m_j g_0^T \\partial p_{C_j} / \\partial q_i$:");
    doc.math(format!("g(q) = {}", latex::matrix(&forms.gravity)));
    if study_arm {
        crate::study_terms::section(doc, forms);
    }
    doc.heading(
        3,
        "3.4 Equation of motion and the skew-symmetry of $\\dot B - 2C$",
    );
    doc.math(if friction {
        "\\tau = B(q)\\, \\ddot q + C(q, \\dot q)\\, \\dot q + g(q) + \\tau_f(\\dot q)"
    } else {
        "\\tau = B(q)\\, \\ddot q + C(q, \\dot q)\\, \\dot q + g(q)"
    });
    match &forms.skew {
        Some((n, zero)) => {
            doc.paragraph("With the Christoffel $C$, $N = \\dot B - 2C$ is skew-symmetric ($\\dot q^T N \\dot q = 0$: the Coriolis forces do no work). Computed from the two matrices above, $\\dot B = \\sum_k \\frac{\\partial B}{\\partial q_k} \\dot q_k$:");
            doc.math(format!("\\dot B - 2C = {}", latex::matrix(n)));
            doc.paragraph(if *zero {
                "and every entry of $N + N^T$ simplifies to exactly 0."
            } else {
                "but $N + N^T$ does not simplify to 0 symbolically here: this is a defect, not a property of the robot."
            });
        }
        None => doc.paragraph("$N = \\dot B - 2C$ is skew-symmetric with the Christoffel $C$; for this many joints it is checked numerically on random states by the model's tests instead of printed."),
    }
}

/// Section 4.3: the study's section 4.3 table.
fn comparison_section(doc: &mut Document, robot: &Robot) -> Result<(), CliError> {
    doc.heading(
        3,
        "4.2 Results: Lagrange against Newton–Euler against the Robotics Toolbox",
    );
    let Some(fixture) = &robot.fixture else {
        doc.paragraph("No Robotics Toolbox fixture exists for a robot read from a file; the comparison is made for the robots symdyn ships.");
        return Ok(());
    };
    let state = &fixture.states[0];
    let table = with_dof!(robot.spec.dof(), N => comparison::compare::<N>(robot, state)?, _ => {
        return Err(CliError::Model("unsupported number of joints".into()));
    });
    doc.blocks.extend(table.blocks);
    Ok(())
}

/// Appendix A: op counts of the generated functions.
fn op_counts_section(doc: &mut Document, spec: &Spec) -> Result<(), CliError> {
    doc.heading(2, "A Operation counts of the generated code");
    let section = op_counts::section(spec)?;
    for block in section.blocks {
        doc.blocks.push(block);
    }
    Ok(())
}
