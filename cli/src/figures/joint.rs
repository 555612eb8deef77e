//! Joint-space figures: positions and velocities (desired dashed, actual
//! solid), commanded torques and forces, and the joint errors.

use symdyn_control::log::Log;
use symdyn_control::scenarios::exact_inverse_dynamics_error;
use symdyn_model::JointKind;

use super::{NamedFigure, named, panel, push};
use crate::plot::{Series, Stroke};

/// The unit of joint `j`: `revolute` or `prismatic` by its kind.
fn joint_unit(
    kinds: &[JointKind],
    j: usize,
    revolute: &'static str,
    prismatic: &'static str,
) -> &'static str {
    match kinds.get(j) {
        Some(JointKind::Prismatic) => prismatic,
        _ => revolute,
    }
}

/// The joint figures of `log` appended to `out`.
pub(super) fn figures(title: &str, log: &Log, kinds: &[JointKind], out: &mut Vec<NamedFigure>) {
    let joint_unit = |j: usize, revolute: &'static str, prismatic: &'static str| {
        joint_unit(kinds, j, revolute, prismatic)
    };
    if log.q.width() > 0 {
        let panels = (0..log.q.width())
            .map(|j| {
                let mut series = Vec::new();
                push(
                    &mut series,
                    &log.q_d,
                    j,
                    format!("q{} desired", j + 1),
                    Stroke::Dashed,
                    0,
                );
                push(
                    &mut series,
                    &log.q,
                    j,
                    format!("q{} actual", j + 1),
                    Stroke::Solid,
                    0,
                );
                panel(format!("q{}", j + 1), joint_unit(j, "rad", "m"), series)
            })
            .collect();
        out.push(named(
            "positions",
            "the joint positions $q$",
            title,
            "joint positions",
            log,
            panels,
        ));
    }
    if log.qd.width() > 0 {
        let panels = (0..log.qd.width())
            .map(|j| {
                let mut series = Vec::new();
                push(
                    &mut series,
                    &log.qd_d,
                    j,
                    format!("qd{} desired", j + 1),
                    Stroke::Dashed,
                    1,
                );
                push(
                    &mut series,
                    &log.qd,
                    j,
                    format!("qd{} actual", j + 1),
                    Stroke::Solid,
                    1,
                );
                panel(
                    format!("qd{}", j + 1),
                    joint_unit(j, "rad/s", "m/s"),
                    series,
                )
            })
            .collect();
        out.push(named(
            "velocities",
            "the joint velocities $\\dot q$",
            title,
            "joint velocities",
            log,
            panels,
        ));
    }
    if log.tau.width() > 0 {
        let panels = (0..log.tau.width())
            .map(|j| {
                let mut series = Vec::new();
                let name = match kinds.get(j) {
                    Some(JointKind::Prismatic) => format!("force {}", j + 1),
                    _ => format!("torque {}", j + 1),
                };
                push(
                    &mut series,
                    &log.tau,
                    j,
                    format!("tau{} commanded", j + 1),
                    Stroke::Solid,
                    2,
                );
                panel(name, joint_unit(j, "N m", "N"), series)
            })
            .collect();
        out.push(named(
            "torques",
            "the commanded joint torques and forces $\\tau$",
            title,
            "joint torques and forces",
            log,
            panels,
        ));
    }
    // Where desired and actual overlap, their difference is what the eye
    // cannot see: an error panel per joint (and the analytic error of the
    // exact inverse-dynamics run beside the measured one).
    if log.q_d.width() == log.q.width() && log.q.width() > 0 {
        let analytic = (title == "joint-inverse-dynamics-exact" && log.q.width() == 3).then(|| {
            let e0 = nalgebra::Vector3::from_fn(|j, _| log.q_d.row(0)[j] - log.q.row(0)[j]);
            log.t
                .iter()
                .map(|&t| exact_inverse_dynamics_error(&e0, t))
                .collect::<Vec<_>>()
        });
        let panels = (0..log.q.width())
            .map(|j| {
                let mut series = vec![Series {
                    label: format!("e{} measured", j + 1),
                    values: log
                        .q_d
                        .component(j)
                        .zip(log.q.component(j))
                        .map(|(d, a)| d - a)
                        .collect(),
                    stroke: Stroke::Solid,
                    colour: j,
                }];
                if let Some(a) = &analytic {
                    series.push(Series {
                        label: format!("e{} analytic", j + 1),
                        values: a.iter().map(|e| e[j]).collect(),
                        stroke: Stroke::Dashed,
                        colour: j,
                    });
                }
                panel(
                    format!("e{} = q{}d - q{}", j + 1, j + 1, j + 1),
                    joint_unit(j, "rad", "m"),
                    series,
                )
            })
            .collect();
        out.push(named(
            "errors",
            if analytic.is_some() {
                "the joint errors $e = q_d - q$, measured (solid) and the analytic solution of $\\ddot e + K_D \\dot e + K_P e = 0$ (dashed)"
            } else {
                "the joint errors $e = q_d - q$"
            },
            title,
            "joint errors",
            log,
            panels,
        ));
    }
}
