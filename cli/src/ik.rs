//! The report's inverse-kinematics section: every closed-form solution of
//! the study arm for a target position, each checked by forward kinematics.

use nalgebra::{Matrix4, SVector, Vector3};
use symdyn_model::ik::{IkOptions, RprLengths, rpr_closed_form, solve_dls};
use symdyn_model::{ModelError, NumericModel, RobotModel, Spec};

use crate::document::Document;
use crate::error::CliError;
use crate::latex::number;

/// The study's state q = (π/6, −0.15, −π/3): its end-effector position is
/// the default target.
const STUDY_Q: [f64; 3] = [
    std::f64::consts::FRAC_PI_6,
    -0.15,
    -std::f64::consts::FRAC_PI_3,
];

/// Whether `spec` is the study arm, whose closed-form inverse kinematics
/// symdyn has.
pub fn applies_to(spec: &Spec) -> bool {
    RprLengths::from_spec(spec).is_ok()
}

/// The section for `target` (default: the position at the study's state).
pub fn section(spec: &Spec, target: Option<[f64; 3]>) -> Result<Document, CliError> {
    let model = NumericModel::<3>::new(spec).map_err(|e| CliError::Model(e.to_string()))?;
    let (target, origin) = match target {
        Some(t) => (Vector3::from(t), "the requested target".to_string()),
        None => {
            let p = model
                .fkine(&SVector::from(STUDY_Q))
                .fixed_view::<3, 1>(0, 3)
                .into_owned();
            (
                p,
                "the end-effector position at the study's state $q = (\\pi/6, -0.15, -\\pi/3)$"
                    .to_string(),
            )
        }
    };
    let lengths = RprLengths::from_spec(spec).map_err(|e| CliError::Model(e.to_string()))?;
    let solutions = rpr_closed_form(&lengths, &target).map_err(|e| match e {
        ModelError::Unreachable(why) => CliError::Unreachable(why),
        other => CliError::invalid("--ik-target", other.to_string()),
    })?;
    let mut doc = Document::default();
    doc.paragraph(format!(
        "Target $p_E = ({}, {}, {})$ m, {origin}. With $\\rho = \\sqrt{{x^2 + y^2}}$: $q_1 = \\mathrm{{atan2}}(y, x)$, $\\sin q_3 = (d_1 - \\rho)/d_3$ with both $q_3$ and $\\pi - q_3$, $q_2 = z - d_b - d_2 - d_3 \\cos q_3$ (erratum 1: the study's own formula mixes $x$ and $y$, uses $\\arccos$ with $d_2$ and misses the second solution). Each solution is put through forward kinematics; the last column is the distance of the reached position from the target.",
        number(target.x),
        number(target.y),
        number(target.z)
    ));
    let limited = spec.joints.iter().any(|j| j.limits.position.is_some());
    let rows = solutions
        .iter()
        .enumerate()
        .map(|(k, q)| {
            let reached = model.fkine(q).fixed_view::<3, 1>(0, 3).into_owned();
            let mut row = vec![
                format!("{}", k + 1),
                number(q[0]),
                number(q[1]),
                number(q[2]),
                format!(
                    "({}, {}, {})",
                    number(reached.x),
                    number(reached.y),
                    number(reached.z)
                ),
                number((reached - target).norm()),
            ];
            if limited {
                row.push(within_limits(spec, q));
            }
            row
        })
        .collect();
    let mut header = vec![
        "solution",
        "$q_1$ [rad]",
        "$q_2$ [m]",
        "$q_3$ [rad]",
        "FK position [m]",
        "|FK − target| [m]",
    ];
    if limited {
        header.push("within the joint limits");
    }
    doc.table(header.into_iter().map(String::from).collect(), rows);
    limits(&mut doc, spec, &lengths, &model, &target, &solutions);
    Ok(doc)
}

/// Whether a solution lies within the spec's position limits: "yes", "yes,
/// as …" for a revolute angle a turn away, or which joint it violates.
fn within_limits(spec: &Spec, q: &SVector<f64, 3>) -> String {
    let mut turned = Vec::new();
    for (i, joint) in spec.joints.iter().enumerate() {
        match joint.limits.admit(joint.kind, q[i]) {
            None => {
                let [lo, hi] = joint.limits.position.unwrap_or_default();
                return format!(
                    "no: $q_{}$ outside $[{}, {}]$",
                    i + 1,
                    number(lo),
                    number(hi)
                );
            }
            Some(admitted) if admitted != q[i] => {
                turned.push(format!("$q_{} = {}$", i + 1, number(admitted)));
            }
            Some(_) => {}
        }
    }
    if turned.is_empty() {
        "yes".into()
    } else {
        format!("yes, as {}", turned.join(", "))
    }
}

/// The workspace's limits (an unreachable target, the base axis) and the
/// numeric inverse kinematics against the closed form.
fn limits(
    doc: &mut Document,
    spec: &Spec,
    lengths: &RprLengths,
    model: &NumericModel<3>,
    target: &Vector3<f64>,
    solutions: &[SVector<f64, 3>],
) {
    let RprLengths { d1, d3, .. } = *lengths;
    let far = Vector3::new(d1 + d3 + 0.2, 0.0, target.z);
    let far_answer = match rpr_closed_form(lengths, &far) {
        Err(ModelError::Unreachable(_)) => format!(
            "is reported unreachable by the solver (radius {} m), not answered with a wrong angle",
            number(far.x)
        ),
        Err(e) => format!("fails otherwise: {e}"),
        Ok(s) => format!("unexpectedly gives {} solutions", s.len()),
    };
    let height = match spec.joints[1].limits.position {
        None => "at any height (the prismatic joint has no limit in the model)".to_string(),
        Some([lo, hi]) => format!(
            "at the heights its prismatic joint's limits $q_2 \\in [{}, {}]$ m allow (the closed form solves without limits; the table marks the solutions within them)",
            number(lo),
            number(hi)
        ),
    };
    doc.paragraph(format!(
        "**Unreachable targets.** The arm reaches the radii $|d_1 - \\rho| \\le d_3$, i.e. $\\rho \\in [{}, {}]$ m, {height}. The target $({}, 0, {})$ m {far_answer}.",
        number((d1 - d3).max(0.0)),
        number(d1 + d3),
        number(far.x),
        number(far.z)
    ));
    let axis = Vector3::new(0.0, 0.0, target.z);
    let axis_answer = match rpr_closed_form(lengths, &axis) {
        Ok(s) => format!(
            "has {} solutions, printed with $q_1 = 0$: $q_1$ is arbitrary there, since turning joint 1 moves no point of the axis",
            s.len()
        ),
        Err(ModelError::Unreachable(_)) => format!(
            "is unreachable for this arm, since $d_1 = {} > d_3 = {}$: the wrist cannot bring the end effector back to the axis; an arm with $d_1 \\le d_3$ would reach it with $q_1$ arbitrary",
            number(d1),
            number(d3)
        ),
        Err(e) => format!("fails: {e}"),
    };
    doc.paragraph(format!(
        "**On the base axis** ($\\rho = 0$, where $\\mathrm{{atan2}}(0, 0)$ is undefined) the target $(0, 0, {})$ m {axis_answer}.",
        number(axis.z)
    ));
    let mut pose = Matrix4::identity();
    pose.fixed_view_mut::<3, 1>(0, 3).copy_from(target);
    let options = IkOptions {
        orientation: false,
        ..IkOptions::default()
    };
    let text = match solve_dls(model, &pose, &SVector::zeros(), &options) {
        Ok(q) => {
            let nearest = solutions
                .iter()
                .enumerate()
                .map(|(k, s)| (k, (s - q).norm()))
                .min_by(|a, b| a.1.total_cmp(&b.1));
            let reached = model.fkine(&q).fixed_view::<3, 1>(0, 3).into_owned();
            match nearest {
                Some((k, distance)) => format!(
                    "converges to $q = ({}, {}, {})$, {} m from the target, which is closed-form solution {} to within {} (the iteration finds one solution, the one its start leads to; the closed form finds all)",
                    number(q[0]),
                    number(q[1]),
                    number(q[2]),
                    number((reached - target).norm()),
                    k + 1,
                    number(distance)
                ),
                None => "converges, but there is no closed-form solution to compare".into(),
            }
        }
        Err(e) => format!("does not converge: {e}"),
    };
    doc.paragraph(format!(
        "**Numeric inverse kinematics.** Damped least squares on the position rows of $J$, started at $q = 0$, {text}."
    ));
}

#[cfg(test)]
mod tests {
    use super::section;
    use symdyn_model::Spec;

    /// The closed form solves without limits; the section marks which of its
    /// solutions the joints' position limits admit, and stops saying the
    /// prismatic joint is unlimited.
    #[test]
    fn solutions_outside_the_position_limits_are_marked() {
        let mut spec = Spec::study_rpr();
        spec.joints[1].limits.position = Some([-1.0, 1.0]);
        let text = section(&spec, Some([0.4, 0.0, 5.0]))
            .expect("the target is reachable without limits")
            .to_markdown();
        assert!(text.contains("within the joint limits"), "{text}");
        assert!(text.contains("no: $q_2$ outside $[-1, 1]$"), "{text}");
        assert!(!text.contains("has no limit in the model"), "{text}");
        let text = section(&spec, None)
            .expect("the study's target")
            .to_markdown();
        assert!(text.contains("| yes"), "{text}");
        let text = section(&Spec::study_rpr(), None)
            .expect("the study's target")
            .to_markdown();
        assert!(!text.contains("within the joint limits"), "{text}");
        assert!(text.contains("has no limit in the model"), "{text}");
    }
}
