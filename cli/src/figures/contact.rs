//! Contact figures: the contact force, its first second zoomed, and the
//! force balance at the surface (the study's figures 49 and 51).

use symdyn_control::log::{Log, Series as LogSeries};
use symdyn_control::scenarios::ContactSetup;

use super::task::AXES;
use super::{NamedFigure, constant, named, panel, push};
use crate::plot::{Figure, Series, Stroke};

/// The contact figures of `log` appended to `out` (none when the end
/// effector never touched anything).
pub(super) fn figures(
    title: &str,
    log: &Log,
    contact: Option<ContactSetup>,
    out: &mut Vec<NamedFigure>,
) {
    let axes = AXES;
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
            "the contact force $h_e$ the end effector exerts on the surface",
            title,
            "contact force",
            log,
            panels,
        ));
        if let Some(zoom) = force_transient(title, log) {
            out.push(zoom);
        }
    }
    if let Some(balance) = contact.and_then(|c| force_balance(title, log, c)) {
        out.push(balance);
    }
}

/// The study's figures 49 and 51, K z_e against K z_r + f_d, which meet
/// when the contact force K (z_e − z_r) equals f_d; for compliance and
/// admittance control the force the controller presses with is its spring
/// K_P (z_d − z_e) instead of f_d, so the same two sides meet at their
/// equilibrium K_P (z_d − z_e) = K (z_e − z_r). Both sides are read off the
/// log (z_d and z_e measured), except the constant f_d.
fn force_balance(title: &str, log: &Log, c: ContactSetup) -> Option<NamedFigure> {
    if log.x_e.width() < 3 {
        return None;
    }
    let k = c.stiffness;
    let k_z_e = Series {
        label: "K z_e".into(),
        values: log.x_e.component(2).map(|z| k * z).collect(),
        stroke: Stroke::Solid,
        colour: 0,
    };
    let (other, shows) = match (c.desired_force, c.controller_stiffness) {
        (Some(f_d), _) => (
            constant("K z_r + f_d", k * c.surface_z + f_d, log.len(), 1),
            "$K z_e$ against $K z_r + f_d$ (the study's figures 49 and 51): they meet when the contact force equals $f_d$",
        ),
        (None, Some(k_p)) if log.x_d.width() >= 3 => (
            Series {
                label: if log.x_t.width() > 0 {
                    "K z_r + K_Pt (z_d - z_e)".into()
                } else {
                    "K z_r + K_P (z_d - z_e)".into()
                },
                values: log
                    .x_d
                    .component(2)
                    .zip(log.x_e.component(2))
                    .map(|(z_d, z_e)| k * c.surface_z + k_p * (z_d - z_e))
                    .collect(),
                stroke: Stroke::Dashed,
                colour: 1,
            },
            "$K z_e$ against $K z_r + K_P (z_d - z_e)$, both from the measured $z_e$ (the analogue of the study's figures 49 and 51, with the controller's spring force in place of $f_d$; $K_{Pt}$ and the same balance for admittance control): they meet where the surface's force balances the controller's",
        ),
        _ => return None,
    };
    Some(named(
        "force_balance",
        shows,
        title,
        "force balance",
        log,
        vec![panel("force balance".into(), "N", vec![k_z_e, other])],
    ))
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
        what: "contact force, first second of contact".into(),
        shows: "the normal contact force $h_{e,z}$ over the first second of contact (zoomed)",
        figure: Figure {
            title: format!("{title}: contact force, first second of contact"),
            time: log.t[begin..end].to_vec(),
            panels: vec![panel("force z".into(), "N", series)],
        },
    })
}
