//! The figures of a simulation log: which plots a scenario gets and what
//! goes in them.
//!
//! Every signal the log recorded becomes a figure: joint positions and
//! velocities (desired dashed, actual solid), joint torques/forces,
//! end-effector position and ZYZ orientation, contact force and parameter
//! estimates. Signals the run did not produce (width 0, or a contact force
//! that stayed zero) get no figure.

use symdyn_control::log::{Log, Series as LogSeries};
use symdyn_control::scenarios::{ONE_LINK_PARAMETERS, contact_setup, exact_inverse_dynamics_error};
use symdyn_model::JointKind;

use crate::plot::{Figure, Panel, Series, Stroke};

/// Most parameter estimates drawn one panel each.
const MAX_PANELS: usize = 6;

/// The parameters of the 1-DoF link's adaptive controller, in the order of
/// `ONE_LINK_PARAMETERS`: name, symbol, unit.
const ONE_LINK: [(&str, &str, &str); 3] = [
    ("inertia", "I", "kg m²"),
    ("viscous friction", "F", "N m s/rad"),
    ("gravity torque", "G", "N m"),
];

/// A figure with the file-name suffix it is written under.
pub struct NamedFigure {
    /// Whether some series is dashed (a desired or reference signal).
    pub has_reference: bool,
    /// File-name suffix, e.g. `"positions"`.
    pub key: &'static str,
    /// What the figure shows, for the report's sentence.
    pub shows: &'static str,
    /// The figure.
    pub figure: Figure,
}

/// The figures of `log`, titled `"{title}: …"`; `kinds` gives each joint's
/// kind (for units).
pub fn figures(title: &str, log: &Log, kinds: &[JointKind]) -> Vec<NamedFigure> {
    let mut out = Vec::new();
    let joint_unit = |j: usize, revolute: &'static str, prismatic: &'static str| match kinds.get(j)
    {
        Some(JointKind::Prismatic) => prismatic,
        _ => revolute,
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
            "the joint positions",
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
            "the joint velocities",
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
            "the commanded joint torques and forces",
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
                "the joint errors, measured (solid) and the analytic solution of the error dynamics (dashed)"
            } else {
                "the joint errors q_d - q"
            },
            title,
            "joint errors",
            log,
            panels,
        ));
    }
    let axes = ["x", "y", "z"];
    let contact = contact_setup(title);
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
            "the end-effector position errors x_d - x_e",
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
            "the end-effector position",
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
            "the end-effector orientation as ZYZ Euler angles (each sample drawn on the 2π-branch of its reference)",
            title,
            "end-effector orientation",
            log,
            panels,
        ));
    }
    let touched = log.h_e.width() >= 3
        && (0..3).any(|j| log.h_e.component(j).any(|f| f.is_finite() && f != 0.0));
    if touched {
        let panels = (0..3)
            .map(|j| {
                let mut series = Vec::new();
                if log.f_d.width() > j {
                    push(
                        &mut series,
                        &log.f_d,
                        j,
                        format!("f{} desired", axes[j]),
                        Stroke::Dashed,
                        1,
                    );
                }
                push(
                    &mut series,
                    &log.h_e,
                    j,
                    format!("f{} contact", axes[j]),
                    Stroke::Solid,
                    6,
                );
                panel(format!("force {}", axes[j]), "N", series)
            })
            .collect();
        out.push(named(
            "force",
            "the contact force the end effector exerts on the surface",
            title,
            "contact force",
            log,
            panels,
        ));
        if let Some(zoom) = force_transient(title, log) {
            out.push(zoom);
        }
    }
    // The study's figures 49 and 51: K z_e against K z_r + f_d, equal at a
    // zero steady-state force error.
    if let (Some(c), Some(f_d), true) = (
        contact,
        contact.and_then(|c| c.desired_force),
        log.x_e.width() >= 3,
    ) {
        let series = vec![
            Series {
                label: "K z_e".into(),
                values: log.x_e.component(2).map(|z| c.stiffness * z).collect(),
                stroke: Stroke::Solid,
                colour: 0,
            },
            constant("K z_r + f_d", c.stiffness * c.surface_z + f_d, log.len(), 5),
        ];
        out.push(named(
            "force_balance",
            "K z_e against K z_r + f_d (the study's figures 49 and 51): they meet when the contact force equals f_d",
            title,
            "force balance",
            log,
            vec![panel("force balance".into(), "N", series)],
        ));
    }
    if log.estimates.width() > 0 {
        // The 1-DoF adaptive scenarios estimate π = (I, F, G) of the link,
        // whose true values the control crate publishes.
        let one_link = log.q.width() == 1 && log.estimates.width() == ONE_LINK.len();
        let width = log.estimates.width();
        let panels = if !one_link && width > MAX_PANELS {
            // Too many for a panel each: one panel with every estimate.
            let mut series = Vec::new();
            for j in 0..width {
                push(
                    &mut series,
                    &log.estimates,
                    j,
                    format!("estimate {}", j + 1),
                    Stroke::Solid,
                    j,
                );
            }
            vec![panel("parameter estimates".into(), "SI", series)]
        } else {
            (0..width)
                .map(|j| {
                    let mut series = Vec::new();
                    let (quantity, unit, label) = if one_link {
                        let (name, symbol, unit) = ONE_LINK[j];
                        series.push(Series {
                            label: format!("{symbol} true"),
                            values: vec![ONE_LINK_PARAMETERS[j]; log.len()],
                            stroke: Stroke::Dashed,
                            colour: j,
                        });
                        (
                            format!("{symbol}, {name}"),
                            unit,
                            format!("{symbol} estimate"),
                        )
                    } else {
                        (
                            format!("parameter {}", j + 1),
                            "SI",
                            format!("estimate {}", j + 1),
                        )
                    };
                    push(&mut series, &log.estimates, j, label, Stroke::Solid, j);
                    panel(quantity, unit, series)
                })
                .collect()
        };
        out.push(named(
            "estimates",
            if one_link {
                "the adaptive controller's parameter estimates (dashed: the true values)"
            } else {
                "the adaptive controller's parameter estimates"
            },
            title,
            "parameter estimates",
            log,
            panels,
        ));
    }
    out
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

fn push(
    out: &mut Vec<Series>,
    s: &LogSeries,
    j: usize,
    label: String,
    stroke: Stroke,
    colour: usize,
) {
    if j < s.width() {
        out.push(Series {
            label,
            values: s.component(j).collect(),
            stroke,
            colour,
        });
    }
}

/// The normal contact force over the first second after contact begins,
/// where the transient is (the whole-run plot shows it a few pixels wide).
fn force_transient(title: &str, log: &Log) -> Option<NamedFigure> {
    let start = (0..log.len()).find(|&i| log.h_e.row(i)[2] != 0.0)?;
    let t0 = log.t[start];
    let end = (start..log.len())
        .find(|&i| log.t[i] > t0 + 1.0)
        .unwrap_or(log.len());
    let begin = start.saturating_sub(1);
    if end - begin < 3 {
        return None;
    }
    let window =
        |s: &LogSeries| -> Vec<f64> { s.component(2).skip(begin).take(end - begin).collect() };
    let mut series = vec![Series {
        label: "fz contact".into(),
        values: window(&log.h_e),
        stroke: Stroke::Solid,
        colour: 6,
    }];
    if log.f_d.width() > 2 {
        series.push(Series {
            label: "fz desired".into(),
            values: window(&log.f_d),
            stroke: Stroke::Dashed,
            colour: 1,
        });
    }
    Some(NamedFigure {
        has_reference: series.len() > 1,
        key: "force_transient",
        shows: "the normal contact force over the first second of contact (zoomed)",
        figure: Figure {
            title: format!("{title}: contact force, first second of contact"),
            time: log.t[begin..end].to_vec(),
            panels: vec![panel("force z".into(), "N", series)],
        },
    })
}

/// A constant line of `len` samples (a surface, a prediction).
fn constant(label: &str, value: f64, len: usize, colour: usize) -> Series {
    Series {
        label: label.to_string(),
        values: vec![value; len],
        stroke: Stroke::Dashed,
        colour,
    }
}

/// Whether every series of `p` is constant (to round-off).
fn is_flat(p: &Panel) -> bool {
    p.series.iter().all(|s| {
        let (lo, hi) = s
            .values
            .iter()
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
                (lo.min(v), hi.max(v))
            });
        // NaN (no finite sample) counts as flat.
        (hi - lo).partial_cmp(&(1e-9 * (1.0 + lo.abs().max(hi.abs()))))
            != Some(std::cmp::Ordering::Greater)
    })
}

fn panel(quantity: String, unit: &str, series: Vec<Series>) -> Panel {
    Panel {
        quantity,
        unit: unit.to_string(),
        series,
    }
}

fn named(
    key: &'static str,
    shows: &'static str,
    title: &str,
    what: &str,
    log: &Log,
    panels: Vec<Panel>,
) -> NamedFigure {
    // A panel whose every curve is constant carries nothing (fx, fy of a
    // vertical contact, θ ≡ π/2 of the study arm): left out, unless every
    // panel is, so a figure always has one.
    let informative: Vec<Panel> = panels.iter().filter(|p| !is_flat(p)).cloned().collect();
    let panels = if informative.is_empty() {
        panels
    } else {
        informative
    };
    NamedFigure {
        has_reference: panels
            .iter()
            .flat_map(|p| &p.series)
            .any(|s| s.stroke == Stroke::Dashed),
        key,
        shows,
        figure: Figure {
            title: format!("{title}: {what}"),
            time: log.t.clone(),
            panels,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn series(width: usize, rows: &[Vec<f64>]) -> LogSeries {
        let mut s = LogSeries::new(width);
        for r in rows {
            s.push(r);
        }
        s
    }

    /// A two-sample log of an operational-space run without contact.
    fn log() -> Log {
        let three = |v: f64| vec![vec![v; 3], vec![v + 1.0; 3]];
        Log {
            t: vec![0.0, 0.001],
            q: series(3, &three(0.0)),
            qd: series(3, &three(0.0)),
            tau: series(3, &three(1.0)),
            x_e: series(3, &three(0.5)),
            x_d: series(3, &three(0.6)),
            orientation: series(3, &three(0.1)),
            h_e: series(6, &[vec![0.0; 6], vec![0.0; 6]]),
            ..Log::default()
        }
    }

    #[test]
    fn a_figure_per_recorded_signal_with_units_by_joint_kind() {
        let kinds = [
            JointKind::Revolute,
            JointKind::Prismatic,
            JointKind::Revolute,
        ];
        let figs = figures("os", &log(), &kinds);
        let keys: Vec<&str> = figs.iter().map(|f| f.key).collect();
        // No joint reference, no orientation reference, no contact: no
        // orientation or force figure, and the joint plots have no dashes.
        assert_eq!(
            keys,
            [
                "positions",
                "velocities",
                "torques",
                "position_errors",
                "position"
            ]
        );
        assert!(!figs[0].has_reference && figs[4].has_reference);
        let units: Vec<&str> = figs[0]
            .figure
            .panels
            .iter()
            .map(|p| p.unit.as_str())
            .collect();
        assert_eq!(units, ["rad", "m", "rad"]);
        let torque_units: Vec<&str> = figs[2]
            .figure
            .panels
            .iter()
            .map(|p| p.unit.as_str())
            .collect();
        assert_eq!(torque_units, ["N m", "N", "N m"]);
        assert_eq!(figs[4].figure.title, "os: end-effector position");
        // Every series has one value per sample.
        for f in &figs {
            for p in &f.figure.panels {
                assert!(p.series.iter().all(|s| s.values.len() == 2), "{}", f.key);
            }
        }
    }

    #[test]
    fn angles_are_drawn_on_the_branch_of_their_reference() {
        use std::f64::consts::PI;
        assert!((nearest_branch(-PI + 0.01, PI - 0.01) - (PI + 0.01)).abs() < 1e-12);
        assert!((nearest_branch(0.3, 0.2) - 0.3).abs() < 1e-15);
        assert!((nearest_branch(0.3, 4.0 * PI) - (0.3 + 4.0 * PI)).abs() < 1e-12);
        assert_eq!(nearest_branch(0.3, f64::NAN), 0.3);
    }

    #[test]
    fn contact_and_estimates_get_their_figures() {
        let mut log = log();
        log.h_e = series(6, &[vec![0.0; 6], vec![0.0, 0.0, -3.0, 0.0, 0.0, 0.0]]);
        log.q = series(1, &[vec![0.0], vec![0.1]]);
        log.estimates = series(3, &[vec![0.04, 0.0, 1.2], vec![0.05, 0.01, 1.3]]);
        let figs = figures("x", &log, &[JointKind::Revolute]);
        let force = figs
            .iter()
            .find(|f| f.key == "force")
            .expect("contact force figure");
        // Only z carries a force: the flat x and y panels are left out.
        assert_eq!(force.figure.panels.len(), 1);
        assert_eq!(force.figure.panels[0].series[0].values, [0.0, -3.0]);
        let estimates = figs
            .iter()
            .find(|f| f.key == "estimates")
            .expect("estimates figure");
        // The 1-DoF link's (I, F, G) with their true values dashed.
        assert_eq!(estimates.figure.panels[2].unit, "N m");
        assert_eq!(
            estimates.figure.panels[0].series[0].values,
            [ONE_LINK_PARAMETERS[0]; 2]
        );
        assert!(estimates.has_reference);
        // Thirty estimates of an arm share one panel.
        log.q = series(3, &[vec![0.0; 3], vec![0.1; 3]]);
        log.estimates = series(30, &[vec![1.0; 30], vec![2.0; 30]]);
        let figs = figures("x", &log, &[JointKind::Revolute; 3]);
        let estimates = figs
            .iter()
            .find(|f| f.key == "estimates")
            .expect("estimates figure");
        assert_eq!(estimates.figure.panels.len(), 1);
        assert_eq!(estimates.figure.panels[0].series.len(), 30);
    }
}
