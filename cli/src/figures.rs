//! The figures of a simulation log: which plots a scenario gets and what
//! goes in them.
//!
//! Every signal the log recorded becomes a figure: joint positions and
//! velocities (desired dashed, actual solid), joint torques/forces,
//! end-effector position and ZYZ orientation, contact force and parameter
//! estimates. Signals the run did not produce (width 0, or a contact force
//! that stayed zero) get no figure.

use symdyn_control::log::{Log, Series as LogSeries};
use symdyn_control::scenarios::ONE_LINK_PARAMETERS;
use symdyn_model::JointKind;

use crate::plot::{Figure, Panel, Series, Stroke};

/// The parameters of the 1-DoF link's adaptive controller, in the order of
/// `ONE_LINK_PARAMETERS`: name, symbol, unit.
const ONE_LINK: [(&str, &str, &str); 3] = [
    ("inertia", "I", "kg m²"),
    ("viscous friction", "F", "N m s/rad"),
    ("gravity torque", "G", "N m"),
];

/// A figure with the file-name suffix it is written under.
pub struct NamedFigure {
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
            "the joint positions against their reference",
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
            "the joint velocities against their reference",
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
    let axes = ["x", "y", "z"];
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
                panel(format!("{} end effector", axes[j]), "m", series)
            })
            .collect();
        out.push(named(
            "position",
            "the end-effector position against its reference",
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
                push(
                    &mut series,
                    &log.orientation,
                    j,
                    format!("{} actual", angles[j]),
                    Stroke::Solid,
                    5,
                );
                panel(format!("ZYZ {}", angles[j]), "rad", series)
            })
            .collect();
        out.push(named(
            "orientation",
            "the end-effector orientation (ZYZ Euler angles) against its reference",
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
                        6,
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
    }
    if log.estimates.width() > 0 {
        // The 1-DoF adaptive scenarios estimate π = (I, F, G) of the link,
        // whose true values the control crate publishes.
        let one_link = log.q.width() == 1 && log.estimates.width() == ONE_LINK.len();
        let panels = (0..log.estimates.width())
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
            .collect();
        out.push(named(
            "estimates",
            "the adaptive controller's parameter estimates against the true values",
            title,
            "parameter estimates",
            log,
            panels,
        ));
    }
    out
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
    NamedFigure {
        key,
        shows,
        figure: Figure {
            title: format!("{title}: {what}"),
            time: log.t.clone(),
            panels,
        },
    }
}
