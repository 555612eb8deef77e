//! The figures of a simulation log: which plots a scenario gets and what
//! goes in them.
//!
//! Every signal the log recorded becomes a figure: joint positions and
//! velocities (desired dashed, actual solid), joint torques/forces,
//! end-effector position and ZYZ orientation, contact force and parameter
//! estimates. Signals the run did not produce (width 0, or a contact force
//! that stayed zero) get no figure.

mod contact;
mod estimates;
mod joint;
mod task;

use symdyn_control::log::{Log, Series as LogSeries};
use symdyn_control::scenarios::contact_setup;
use symdyn_model::JointKind;

use crate::plot::{Figure, Panel, Series, Stroke};

/// A figure with the file-name suffix it is written under.
pub struct NamedFigure {
    /// Whether some series is dashed (a desired or reference signal).
    pub has_reference: bool,
    /// File-name suffix, e.g. `"positions"`.
    pub key: &'static str,
    /// What the figure shows, for the report's caption (Markdown, math in
    /// `$…$`).
    pub shows: &'static str,
    /// What is plotted, for a plot title (`"joint positions"`).
    pub what: String,
    /// The figure.
    pub figure: Figure,
}

/// The figures of `log`, titled `"{title}: …"`; `kinds` gives each joint's
/// kind (for units).
pub fn figures(title: &str, log: &Log, kinds: &[JointKind]) -> Vec<NamedFigure> {
    let mut out = Vec::new();
    joint::figures(title, log, kinds, &mut out);
    let contact = contact_setup(title);
    task::figures(title, log, contact, &mut out);
    contact::figures(title, log, contact, &mut out);
    estimates::figures(title, log, &mut out);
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
        // No finite value (lo > hi) counts as flat too.
        lo > hi || hi - lo <= 1e-9 * (1.0 + lo.abs().max(hi.abs()))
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
        what: what.to_string(),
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
    use symdyn_control::scenarios::ONE_LINK_PARAMETERS;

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
    fn the_compliance_force_balance_meets_at_the_halfway_rest_point() {
        // K = K_P: the study's claim is that the end effector rests halfway
        // between x_d and the surface, where the two sides must meet.
        let name = "compliance-equal-stiffness";
        let c = contact_setup(name).expect("a contact scenario");
        assert_eq!(c.controller_stiffness, Some(c.stiffness));
        let z_d = 2.0 * c.predicted_z - c.surface_z;
        let mut log = log();
        log.x_d = series(3, &[vec![0.0, 0.0, z_d], vec![0.0, 0.0, z_d]]);
        log.x_e = series(
            3,
            &[
                vec![0.0, 0.0, c.surface_z + 0.05],
                vec![0.0, 0.0, c.predicted_z],
            ],
        );
        let figs = figures(name, &log, &[JointKind::Revolute; 3]);
        let balance = figs
            .iter()
            .find(|f| f.key == "force_balance")
            .expect("force balance figure");
        let [k_z_e, other] = &balance.figure.panels[0].series[..] else {
            panic!("two sides")
        };
        assert!((k_z_e.values[1] - other.values[1]).abs() < 1e-12);
        // Off the rest point (above the surface) they do not meet.
        assert!((k_z_e.values[0] - other.values[0]).abs() > 1.0);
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
