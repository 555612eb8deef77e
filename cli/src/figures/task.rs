//! Task-space figures: the end-effector position, its errors and its ZYZ
//! orientation, with the surface and the predicted rest height of a
//! contact scenario.

use symdyn_control::log::Log;
use symdyn_control::scenarios::ContactSetup;

use super::{NamedFigure, constant, named, panel, push};
use crate::plot::{Series, Stroke};

/// The axes' names.
pub(super) const AXES: [&str; 3] = ["x", "y", "z"];

/// The task-space figures of `log` appended to `out`.
pub(super) fn figures(
    title: &str,
    log: &Log,
    contact: Option<ContactSetup>,
    out: &mut Vec<NamedFigure>,
) {
    let axes = AXES;
    if log.x_d.width() > 0 && log.x_e.width() >= 3 {
        let panels = (0..3)
            .map(|j| {
                let values = log
                    .x_d
                    .component(j)
                    .zip(log.x_e.component(j))
                    .map(|(d, a)| d - a)
                    .collect();
                panel(
                    format!("{} error", axes[j]),
                    "m",
                    vec![Series {
                        label: format!("{0}_d - {0}_e", axes[j]),
                        values,
                        stroke: Stroke::Solid,
                        colour: 3 + j,
                    }],
                )
            })
            .collect();
        out.push(named(
            "position_errors",
            "the end-effector position errors $x_d - x_e$",
            title,
            "end-effector position errors",
            log,
            panels,
        ));
    }
    if log.x_d.width() > 0 && log.x_e.width() >= 3 {
        let panels = (0..3)
            .map(|j| {
                let mut series = Vec::new();
                push(
                    &mut series,
                    &log.x_d,
                    j,
                    format!("{} desired", axes[j]),
                    Stroke::Dashed,
                    3,
                );
                if log.x_t.width() > 0 {
                    push(
                        &mut series,
                        &log.x_t,
                        j,
                        format!("{} compliant x_t", axes[j]),
                        Stroke::Dashed,
                        4,
                    );
                }
                push(
                    &mut series,
                    &log.x_e,
                    j,
                    format!("{} actual", axes[j]),
                    Stroke::Solid,
                    3,
                );
                // Along the surface normal: the surface and where the
                // end effector is predicted to rest.
                if let (2, Some(c)) = (j, contact) {
                    series.push(constant("surface z_r", c.surface_z, log.len(), 2));
                    series.push(constant("predicted rest z_e", c.predicted_z, log.len(), 6));
                }
                panel(format!("{} end effector", axes[j]), "m", series)
            })
            .collect();
        out.push(named(
            "position",
            "the end-effector position $x_e$, with the surface $z_r$ and the predicted rest height in contact",
            title,
            "end-effector position",
            log,
            panels,
        ));
    }
    if log.orientation_d.width() > 0 && log.orientation.width() >= 3 {
        let angles = ["phi", "theta", "psi"];
        let panels = (0..3)
            .map(|j| {
                let mut series = Vec::new();
                push(
                    &mut series,
                    &log.orientation_d,
                    j,
                    format!("{} desired", angles[j]),
                    Stroke::Dashed,
                    5,
                );
                // Angles are defined up to 2π; show each sample on the
                // branch of its reference so equal orientations overlap.
                let desired: Vec<f64> = log.orientation_d.component(j).collect();
                let actual = log
                    .orientation
                    .component(j)
                    .zip(&desired)
                    .map(|(a, &d)| nearest_branch(a, d))
                    .collect();
                series.push(Series {
                    label: format!("{} actual", angles[j]),
                    values: actual,
                    stroke: Stroke::Solid,
                    colour: 5,
                });
                panel(format!("ZYZ {}", angles[j]), "rad", series)
            })
            .collect();
        out.push(named(
            "orientation",
            "the end-effector orientation as ZYZ Euler angles $(\\varphi, \\vartheta, \\psi)$ (each sample drawn on the $2\\pi$-branch of its reference)",
            title,
            "end-effector orientation",
            log,
            panels,
        ));
    }
}

/// `angle + 2πk` for the integer `k` that brings it nearest `reference`
/// (`angle` itself when the reference is missing).
fn nearest_branch(angle: f64, reference: f64) -> f64 {
    let turn = 2.0 * std::f64::consts::PI;
    if reference.is_finite() {
        angle + turn * ((reference - angle) / turn).round()
    } else {
        angle
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_are_drawn_on_the_branch_of_their_reference() {
        use std::f64::consts::PI;
        assert!((nearest_branch(-PI + 0.01, PI - 0.01) - (PI + 0.01)).abs() < 1e-12);
        assert!((nearest_branch(0.3, 0.2) - 0.3).abs() < 1e-15);
        assert!((nearest_branch(0.3, 4.0 * PI) - (0.3 + 4.0 * PI)).abs() < 1e-12);
        assert_eq!(nearest_branch(0.3, f64::NAN), 0.3);
    }
}
