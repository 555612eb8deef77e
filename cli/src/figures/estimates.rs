//! The parameter estimates of an adaptive controller, with the true values
//! of the 1-DoF link dashed.

use symdyn_control::log::Log;
use symdyn_control::scenarios::ONE_LINK_PARAMETERS;

use super::{NamedFigure, named, panel, push};
use crate::plot::{Series, Stroke};

/// Most parameter estimates drawn one panel each.
const MAX_PANELS: usize = 6;

/// The parameters of the 1-DoF link's adaptive controller, in the order of
/// `ONE_LINK_PARAMETERS`: name, symbol, unit.
pub(super) const ONE_LINK: [(&str, &str, &str); 3] = [
    ("inertia", "I", "kg m²"),
    ("viscous friction", "F", "N m s/rad"),
    ("gravity torque", "G", "N m"),
];

/// The estimates figure of `log` appended to `out`, if it has estimates.
pub(super) fn figures(title: &str, log: &Log, out: &mut Vec<NamedFigure>) {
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
                "the adaptive controller's parameter estimates $\\hat\\pi = (\\hat I, \\hat F, \\hat G)$ and the true values"
            } else {
                "the adaptive controller's parameter estimates"
            },
            title,
            "parameter estimates",
            log,
            panels,
        ));
    }
}
