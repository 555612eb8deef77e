//! The report's inverse-kinematics section: every closed-form solution of
//! the study arm for a target position, each checked by forward kinematics.

use nalgebra::{SVector, Vector3};
use symdyn_model::ik::{RprLengths, rpr_closed_form};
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
        Some(t) => (Vector3::from(t), "given with `--ik-target`".to_string()),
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
        "Target $p_E = ({}, {}, {})$ m, {origin}. With $\\rho = \\sqrt{{x^2 + y^2}}$: $q_1 = \\mathrm{{atan2}}(y, x)$, $\\sin q_3 = (d_1 - \\rho)/d_3$ with both $q_3$ and $\\pi - q_3$, $q_2 = z - d_b - d_2 - d_3 \\cos q_3$ (ERRATA item 1; the study's own formula mixes x and y and misses the second solution). Each solution is put through forward kinematics; the last column is the distance of the reached position from the target.",
        number(target.x),
        number(target.y),
        number(target.z)
    ));
    let rows = solutions
        .iter()
        .enumerate()
        .map(|(k, q)| {
            let reached = model.fkine(q).fixed_view::<3, 1>(0, 3).into_owned();
            vec![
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
                format!("{:.1e}", (reached - target).norm()),
            ]
        })
        .collect();
    doc.table(
        [
            "solution",
            "q1 [rad]",
            "q2 [m]",
            "q3 [rad]",
            "FK position [m]",
            "|FK − target| [m]",
        ]
        .map(String::from)
        .to_vec(),
        rows,
    );
    Ok(doc)
}
