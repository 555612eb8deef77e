//! The report's derivations and control laws as text: the Newton–Euler
//! recursion and its uses, the operational-space model (with its numbers
//! for the study arm), and for each of the study's control sections the law
//! in LaTeX with its block diagram in words.

use nalgebra::SVector;
use symdyn_model::op_space::position_operational_space;
use symdyn_model::{NumericModel, RobotModel, Spec};

use crate::document::Document;
use crate::error::CliError;
use crate::latex;

/// The study's state of its section 4.3.
pub const STUDY_STATE: ([f64; 3], [f64; 3]) = (
    [
        std::f64::consts::FRAC_PI_6,
        -0.15,
        -std::f64::consts::FRAC_PI_3,
    ],
    [9.0, 14.0, -7.0],
);

/// Section 4.1–4.2: the recursion (Siciliano eqs. 7.107–7.113, link frames)
/// and the four uses the study lists.
pub fn newton_euler(doc: &mut Document) {
    doc.paragraph("The recursion runs in each link's frame $i$, with $R_i^{i-1}$ the rotation of $T_i^{i-1}$, $r_{i-1,i}$ the origin of frame $i$ seen from frame $i-1$ (in frame $i$), $r_{i,C_i}$ the centre of mass, $z_0 = (0, 0, 1)^T$ and the joint's axis $R_{i-1}^{iT} z_0$; a revolute joint moves $\\omega$, a prismatic one the linear terms. Forward, from the base, with $\\omega_0 = \\dot\\omega_0 = 0$ and $\\ddot p_0 = -g_0$ (gravity as an upward acceleration of the base):");
    doc.math("\\begin{aligned} \\omega_i &= R_i^{i-1\\,T} \\left(\\omega_{i-1} + \\dot\\vartheta_i z_0\\right) \\\\ \\dot\\omega_i &= R_i^{i-1\\,T} \\left(\\dot\\omega_{i-1} + \\ddot\\vartheta_i z_0 + \\dot\\vartheta_i\\, \\omega_{i-1} \\times z_0\\right) \\\\ \\ddot p_i &= R_i^{i-1\\,T} \\left(\\ddot p_{i-1} + \\ddot d_i z_0\\right) + 2 \\dot d_i\\, \\omega_i \\times R_i^{i-1\\,T} z_0 + \\dot\\omega_i \\times r_{i-1,i} + \\omega_i \\times (\\omega_i \\times r_{i-1,i}) \\\\ \\ddot p_{C_i} &= \\ddot p_i + \\dot\\omega_i \\times r_{i,C_i} + \\omega_i \\times (\\omega_i \\times r_{i,C_i}) \\end{aligned}");
    doc.paragraph("($\\dot\\vartheta_i = \\dot q_i$, $\\dot d_i = 0$ for a revolute joint and the reverse for a prismatic one.) Backward, from the tip, with no force on the end effector:");
    doc.math("\\begin{aligned} f_i &= R_{i+1}^i f_{i+1} + m_i \\ddot p_{C_i} \\\\ \\mu_i &= -f_i \\times (r_{i-1,i} + r_{i,C_i}) + R_{i+1}^i \\mu_{i+1} + R_{i+1}^i f_{i+1} \\times r_{i,C_i} + I_i \\dot\\omega_i + \\omega_i \\times (I_i \\omega_i) \\\\ \\tau_i &= \\begin{cases} \\mu_i^T R_i^{i-1\\,T} z_0 & \\text{revolute} \\\\ f_i^T R_i^{i-1\\,T} z_0 & \\text{prismatic} \\end{cases} \\end{aligned}");
    doc.paragraph("with $I_i$ the inertia about the centre of mass in frame $i$ (Siciliano eqs. 7.111–7.113). One pass costs $O(n)$; the study's four uses of it (its section 4.2) are:");
    doc.math("\\begin{aligned} \\tau &= \\mathrm{NE}(q, \\dot q, \\ddot q, g_0) \\\\ g(q) &= \\mathrm{NE}(q, 0, 0, g_0) \\\\ C(q, \\dot q)\\, \\dot q &= \\mathrm{NE}(q, \\dot q, 0, 0) \\\\ B(q)\\, e_i &= \\mathrm{NE}(q, 0, e_i, 0) \\quad (i = 1, \\ldots, n) \\end{aligned}");
    doc.paragraph("The table below evaluates both formulations at the study's state. The Lagrange column is the closed-form code generated from the expressions of section 3, the Newton–Euler column the numeric recursion above, the third the Robotics Toolbox for Python (a fixture produced by a pinned script); the last row of each block is the largest difference.");
}

/// Section 5: the operational-space model, and for the study arm its
/// position-only form at the study's state.
pub fn operational_space(doc: &mut Document, spec: &Spec, study_arm: bool) -> Result<(), CliError> {
    doc.paragraph("With the analytical Jacobian $J_A$ of section 1.5 and $x = (p_E, \\phi)$ the equation of motion of section 3 becomes, wherever $J_A$ is square and invertible (Siciliano §7.8),");
    doc.math("B_A(x)\\, \\ddot x + C_A(x, \\dot x)\\, \\dot x + g_A(x) = \\gamma_A - \\gamma_{Ae}");
    doc.math("\\begin{aligned} B_A &= \\left(J_A B^{-1} J_A^T\\right)^{-1} \\\\ C_A \\dot x &= B_A J_A B^{-1} C \\dot q - B_A \\dot J_A \\dot q \\\\ g_A &= B_A J_A B^{-1} g \\\\ u_e &= T_A^T(x)\\, h_e \\end{aligned}");
    doc.paragraph("The minus sign in $C_A \\dot x$ is erratum 7 (the study prints the two terms with none between them). $\\gamma_A$ is the generalised force that does work on $\\dot x$ ($\\tau = J_A^T \\gamma_A$) and $u_e$ the end-effector wrench $h_e$ expressed on the Euler-angle rates, $T_A = \\mathrm{diag}(I, T(\\phi))$.");
    if !study_arm {
        doc.paragraph(format!(
            "For a robot with {} joints, $B_A$ is defined for the task of as many coordinates as the arm has independent ones.",
            spec.dof()
        ));
        return Ok(());
    }
    doc.paragraph("**What $B_A$ means for this arm.** Its $J_A$ is $6 \\times 3$: three joints cannot command six coordinates, $J_A B^{-1} J_A^T$ is a rank-3 $6 \\times 6$ matrix and has no inverse, so the six-coordinate $B_A$ does not exist. The orientation is not free either: $\\vartheta \\equiv \\pi/2$ and $\\phi = q_1 - \\pi/2$ are fixed by the position. The model that exists is the position-only one, $x = p_E$ with the $3 \\times 3$ Jacobian $J_P$ (the first three rows of $J$), invertible away from $\\cos q_3 = 0$ and $d_1 = d_3 \\sin q_3$; there $B_A = J_P^{-T} B J_P^{-1}$. At the study's state $q = (\\pi/6, -0.15, -\\pi/3)$, $\\dot q = (9, 14, -7)$:");
    let model = NumericModel::<3>::new(spec).map_err(|e| CliError::Model(e.to_string()))?;
    let (q, qd) = (
        SVector::<f64, 3>::from(STUDY_STATE.0),
        SVector::<f64, 3>::from(STUDY_STATE.1),
    );
    let os = position_operational_space(&model, &q, &qd)
        .map_err(|e| CliError::Model(format!("the operational-space model: {e}")))?;
    let b_a: Vec<f64> = (0..3)
        .flat_map(|r| (0..3).map(move |c| os.inertia[(r, c)]))
        .collect();
    doc.math(format!(
        "B_A = {} \\ \\mathrm{{kg}}, \\quad C_A \\dot x = {} \\ \\mathrm{{N}}, \\quad g_A = {} \\ \\mathrm{{N}}",
        latex::numbers(3, 3, &b_a),
        latex::numbers(3, 1, os.coriolis_torque.as_slice()),
        latex::numbers(3, 1, os.gravity.as_slice())
    ));
    // J_Pᵀ g_A = g: the static task force maps back to the joint torques.
    let j = model.jacobian(&q);
    let j_p = j.fixed_rows::<3>(0).into_owned();
    let g = model.gravity(&q);
    let back = j_p.transpose() * os.gravity - g;
    doc.paragraph(format!(
        "Checks on these numbers: $J_P^T g_A - g(q)$ has norm {} N m against $|g(q)|$ = {} N m: the static task force maps back to the joint torques.",
        latex::number(scaled_norm(back.as_slice())),
        latex::number(scaled_norm(g.as_slice()))
    ));
    Ok(())
}

/// The Euclidean norm without overflow: a spec's gravity may be as large as
/// 1e300, whose square is not a finite `f64`.
fn scaled_norm(v: &[f64]) -> f64 {
    let largest = v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    if largest == 0.0 || !largest.is_finite() {
        return largest;
    }
    largest * v.iter().map(|x| (x / largest).powi(2)).sum::<f64>().sqrt()
}

/// One control section's law and block diagram; `section` is the study's
/// section number (6–14).
pub fn control_law(doc: &mut Document, section: u8) {
    let (law, diagram) = match section {
        6 => (
            "\\tau = K_P \\tilde q - K_D \\dot q + \\tilde g, \\quad \\tilde q = q_d - q, \\quad \\tilde g \\in \\{ g(q),\\ 0,\\ g(q_d) \\}",
            "Block diagram: the set point $q_d$ and the measured $q$ meet in a summing junction; the error goes through the gain $K_P$, the measured velocity through $K_D$ with a minus sign, and the gravity block fed by $q$ (or by $q_d$, or removed) adds $\\tilde g$ before the torque enters the manipulator. The Lyapunov function $V = \\frac12 \\dot q^T B \\dot q + \\frac12 \\tilde q^T K_P \\tilde q$ gives $\\dot V = -\\dot q^T K_D \\dot q$ with $\\tilde g = g(q)$, so $q \\to q_d$; without $\\tilde g$ the equilibrium moves to $K_P (q_d - q) = g(q)$. For the moving reference $q_d(t) = \\bar q + \\Delta \\sin \\omega t$ the law adds $K_D \\dot q_d$.",
        ),
        7 => (
            "\\tau = \\hat B(q)\\, y + \\hat C(q, \\dot q)\\, \\dot q + \\hat g(q), \\quad y = \\ddot q_d + K_D (\\dot q_d - \\dot q) + K_P (q_d - q)",
            "Block diagram: an outer loop forms the stabilising acceleration $y$ from the reference $(q_d, \\dot q_d, \\ddot q_d)$ and the measured state; an inner loop multiplies it by the model's inertia $\\hat B(q)$ and adds the model's $\\hat n = \\hat C \\dot q + \\hat g$. With the exact model the manipulator and the inner loop together are $n$ decoupled double integrators $\\ddot q = y$, so the error obeys $\\ddot e + K_D \\dot e + K_P e = 0$; with $K_P = \\omega^2$, $K_D = 2\\omega$ (critical damping) and the 2 % settling time $t_s = 5.8335/\\omega$, the torque needed for a step scales as $\\omega^2 \\propto 1/t_s^2$.",
        ),
        8 => (
            "\\dot q_r = \\dot q_d + \\Lambda \\tilde q, \\quad \\sigma = \\dot q_r - \\dot q, \\quad \\tau = Y(q, \\dot q, \\dot q_r, \\ddot q_r)\\, \\hat\\pi + K_D \\sigma, \\quad \\dot{\\hat\\pi} = K_\\pi^{-1} Y^T \\sigma",
            "Block diagram (Slotine–Li): the reference and the measured state give the reference velocity $\\dot q_r$ and the sliding variable $\\sigma$; the regressor block $Y$ times the current estimate $\\hat\\pi$ is the model-based torque, $K_D \\sigma$ the feedback; the estimate is the integral of $K_\\pi^{-1} Y^T \\sigma$. For the 1-DoF link $I \\ddot q + F \\dot q + G \\sin q = \\tau$ the regressor is $Y = (\\ddot q_r,\\ \\dot q_r,\\ \\sin q)$ and $\\pi = (I, F, G)$. $V = \\frac12 \\sigma^T B \\sigma + \\tilde q^T \\Lambda K_D \\tilde q + \\frac12 \\tilde\\pi^T K_\\pi \\tilde\\pi$ does not grow, so $\\tilde q \\to 0$ and $\\hat \\pi$ stays bounded; $\\hat\\pi \\to \\pi$ only if $Y$ is persistently exciting.",
        ),
        9 => (
            "\\tau = g(q) + J_A^T(q) \\left(K_P \\tilde x - K_D J_A(q)\\, \\dot q\\right), \\quad \\tilde x = x_d - x_e, \\quad x_e = k(q)",
            "Block diagram: the direct kinematics $k(q)$ gives the end-effector pose, compared with $x_d$; the pose error through $K_P$ and the end-effector velocity $J_A \\dot q$ through $K_D$ form a task-space force that $J_A^T$ maps to joint torques, and $g(q)$ is added. The equilibria satisfy $J_A^T K_P \\tilde x = 0$; without $g(q)$ they satisfy $J_A^T K_P \\tilde x = g(q)$ instead.",
        ),
        10 => (
            "\\tau = B(q)\\, y + n(q, \\dot q), \\quad y = J_A^{+}(q) \\left(\\ddot x_d + K_D \\dot{\\tilde x} + K_P \\tilde x - \\dot J_A(q, \\dot q)\\, \\dot q\\right)",
            "Block diagram: the task-space reference $(x_d, \\dot x_d, \\ddot x_d)$ and the measured pose and velocity form the task acceleration, which $J_A^{+}$ (the inverse of a square $J_A$, the least-squares inverse for this $6 \\times 3$ one) turns into the joint acceleration $y$ of an inverse-dynamics inner loop. With the exact model $\\ddot{\\tilde x} + K_D \\dot{\\tilde x} + K_P \\tilde x = 0$ along the coordinates $J_A$ can move.",
        ),
        11 => (
            "\\tau = g(q) + J_P^T(q) \\left(K_P (x_d - x_e) - K_D \\dot x_e\\right), \\quad h_e = K (x_e - x_r) \\text{ along the surface normal}",
            "Block diagram: the operational-space PD loop of section 9 (position only, gains in the desired frame) closed through the environment, a spring of stiffness $K$ whose rest position $x_r$ is the surface; the contact force $h_e$ enters the manipulator as $-J_P^T h_e$. At equilibrium $K_P (x_d - x_e) = K (x_e - x_r)$, i.e. $x_e = (K_P x_d + K x_r)/(K_P + K)$: the stiffer spring wins.",
        ),
        12 => (
            "M_t \\ddot{\\tilde z} + K_{Dt} \\dot{\\tilde z} + K_{Pt} \\tilde z = f_e, \\quad x_t = x_d - \\tilde z, \\quad \\tau = B(q)\\, y + n(q, \\dot q) + J_P^T f_e",
            "Block diagram: an outer admittance block turns the measured contact force $f_e$ into the compliant reference $x_t$ through the impedance $(M_t, K_{Dt}, K_{Pt})$; an inner inverse-dynamics position loop $y = J_P^{-1}(\\ddot x_t + K_D(\\dot x_t - \\dot x_e) + K_P (x_t - x_e) - \\dot J_P \\dot q)$ tracks $x_t$ stiffly. Out of contact $x_t = x_d$; in contact the steady state is $K_{Pt}(x_d - x_e) = K (x_e - x_r)$.",
        ),
        13 => (
            "x_F = x_r + C_F(s)\\,(f_d - f_e), \\quad y = J_P^{-1} M_d^{-1} \\left(-K_D \\dot x_e + K_P (x_F - x_e) - M_d \\dot J_P \\dot q\\right), \\quad \\tau = B y + n + J_P^T f_e",
            "Block diagram: the force error $f_d - f_e$ goes through the force controller $C_F(s) = K_F$ or $K_F + K_I/s$, whose output is the position reference $x_F$ of an inner position loop (inverse dynamics with force compensation, so the end effector obeys $M_d \\ddot x_e + K_D \\dot x_e + K_P x_e = K_P x_F$). With the integral action the only steady state is $f_e = f_d$, i.e. $K x_e = K x_r + f_d$ (the study's figure 49); with $K_F$ alone $f_e = K K_F f_d/(1 + K K_F)$ (figure 51).",
        ),
        14 => (
            "y = J_P^{-1} M_d^{-1} \\left(M_d \\ddot x_d + K_D (\\dot x_d - \\dot x_e) + K_P (x_d - x_e + x_F) - M_d \\dot J_P \\dot q\\right), \\quad x_F = C_F(s)(f_d - f_e), \\quad \\tau = B y + n + J_P^T f_e",
            "Block diagram: a position loop and a force loop act in parallel on the same inner inverse-dynamics loop, the force controller's output $x_F$ added to the position error. Along the surface normal the integral force action wins ($f_e \\to f_d$ whatever $x_d$ is); in the free directions, with no force there, $x_e \\to x_d$. With P force action the normal equilibrium $x_d - x_e + K_F (f_d - f_e) = 0$ leaves a force error.",
        ),
        15 => (
            "\\tau_k = u^* - K \\tilde x_k, \\quad \\tilde x_k = \\begin{pmatrix} q_k - q^* \\\\ \\dot q_k \\end{pmatrix}, \\quad u^* = g(q^*), \\quad K = (R + B_d^T P B_d)^{-1} B_d^T P A_d",
            "Block diagram: the state error $\\tilde x$ goes through the constant gain $K$ designed offline: the model is linearised about the set point $(q^*, 0)$, discretised by the zero-order hold at the control period ($A_d$, $B_d$), and $P$ solves the discrete algebraic Riccati equation $P = Q + A_d^T P A_d - A_d^T P B_d (R + B_d^T P B_d)^{-1} B_d^T P A_d$; the static torque $u^*$ holds the arm against gravity. The closed-loop eigenvalues of $A_d - B_d K$ (spectral radius $\\rho$) predict the error envelope's decay rate $-\\ln \\rho / T$.",
        ),
        _ => return,
    };
    doc.paragraph("Control law:");
    doc.math(law);
    doc.paragraph(diagram);
}

/// The study section (6–14) of a scenario, from its name.
pub fn study_section(scenario: &str) -> u8 {
    match scenario {
        s if s.starts_with("joint-pd") => 6,
        s if s.starts_with("joint-inverse-dynamics") => 7,
        s if s.starts_with("adaptive") => 8,
        s if s.starts_with("op-space-pd") => 9,
        s if s.starts_with("op-space-inverse") => 10,
        s if s.starts_with("compliance") => 11,
        s if s.starts_with("admittance") => 12,
        s if s.starts_with("force-control") => 13,
        s if s.starts_with("parallel") => 14,
        _ => 15,
    }
}

/// The title of a scenario's subsection, as the study names its cases
/// (Markdown with math), and a plain-text one for plot titles; the
/// scenario's own name for one the study does not have.
pub fn scenario_title(scenario: &str) -> (&str, &str) {
    match scenario {
        "joint-pd-gravity" => ("Gravity compensation on", "gravity compensation on"),
        "joint-pd-no-gravity" => ("Gravity compensation off", "gravity compensation off"),
        "joint-pd-constant-gravity" => (
            "Constant gravity compensation $g(q_d)$",
            "constant gravity compensation g(q_d)",
        ),
        "joint-pd-sinusoid" => (
            "Time-varying desired position $q_d(t) = \\bar q_d + \\Delta \\sin \\omega t$",
            "time-varying desired position",
        ),
        "joint-inverse-dynamics-exact" => ("Correct model", "correct model"),
        "joint-inverse-dynamics-perturbed" => (
            "Wrong model: $\\hat B$, $\\hat C$, $\\hat g$ 20 % low",
            "wrong model, B C g 20 % low",
        ),
        "joint-inverse-dynamics-wrong-link" => (
            "Wrong model: link 3's mass 50 % high",
            "wrong model, link 3's mass 50 % high",
        ),
        "joint-inverse-dynamics-fast" => ("Short settling time", "short settling time"),
        "adaptive-sinusoid" => (
            "Sinusoidal reference $q_d = A \\sin \\omega t$",
            "sinusoidal reference",
        ),
        "adaptive-square-wave" => (
            "Square-wave acceleration $\\ddot q_d$",
            "square-wave acceleration",
        ),
        "adaptive-two-frequencies" => (
            "Persistently exciting reference (two frequencies)",
            "persistently exciting reference",
        ),
        "op-space-pd-gravity" => ("Gravity compensation on", "gravity compensation on"),
        "op-space-pd-no-gravity" => ("Gravity compensation off", "gravity compensation off"),
        "op-space-inverse-dynamics" => (
            "Cubic trajectory in position and orientation",
            "cubic trajectory",
        ),
        "compliance-stiff-environment" => (
            "Stiff environment, $K \\gg K_P$",
            "stiff environment, K = 500, K_P = 50",
        ),
        "compliance-equal-stiffness" => (
            "Equal stiffness, $K = K_P$",
            "equal stiffness, K = K_P = 50",
        ),
        "compliance-soft-environment" => (
            "Soft environment, $K \\ll K_P$",
            "soft environment, K = 1, K_P = 50",
        ),
        "admittance" => (
            "Contact through the compliant reference $x_t$",
            "admittance control, K_Pt = 50, K = 10",
        ),
        "force-control-pi" => (
            "PI force controller $C_F = K_F + K_I / s$",
            "PI force controller",
        ),
        "force-control-p" => ("P force controller $C_F = K_F$", "P force controller"),
        "parallel-force-position-pi" => {
            ("PI force action $C_F = K_F + K_I / s$", "PI force action")
        }
        "parallel-force-position-p" => ("P force action $C_F = K_F$", "P force action"),
        "lqr-impulse" => ("Impulse rejection", "impulse rejection"),
        other => (other, other),
    }
}

/// The study's title of control section `section`.
pub fn section_title(section: u8) -> &'static str {
    match section {
        6 => "Joint-space PD control with gravity compensation",
        7 => "Joint-space inverse dynamics control",
        8 => "Adaptive control",
        9 => "Operational-space PD control with gravity compensation",
        10 => "Operational-space inverse dynamics control",
        11 => "Compliance control",
        12 => "Admittance control",
        13 => "Force control with inner position loop",
        14 => "Parallel force/position control",
        _ => "Beyond the study: linear-quadratic regulation",
    }
}

#[cfg(test)]
mod tests {
    use super::scaled_norm;

    #[test]
    fn the_norm_of_huge_entries_does_not_overflow() {
        assert_eq!(scaled_norm(&[3e300, -4e300]), 5e300);
        assert_eq!(scaled_norm(&[3.0, 4.0, 0.0]), 5.0);
        assert_eq!(scaled_norm(&[0.0, 0.0]), 0.0);
        assert!(scaled_norm(&[f64::NAN, 1.0]).is_nan());
    }
}
