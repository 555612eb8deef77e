//! The study's control scenarios (`symdyn_control::scenarios`) as the CLI
//! runs them: by name, with their check, and the joint kinds their plots
//! need for units.

use symdyn_control::log::Log;
use symdyn_control::scenarios::{self, CheckResult, Relation, Scenario};
use symdyn_model::{JointKind, Spec};

use crate::error::CliError;
use crate::latex::measured;

/// A scenario's run: the log, its check, and the robot's joint kinds.
pub struct Outcome {
    /// What the simulation recorded.
    pub log: Log,
    /// The scenario's measurement of its claim.
    pub check: CheckResult,
    /// Kind of each joint of the simulated robot.
    pub kinds: Vec<JointKind>,
}

/// Every scenario, in the study's order.
pub fn all() -> &'static [Scenario] {
    scenarios::all()
}

/// The names of every scenario.
pub fn names() -> Vec<String> {
    all().iter().map(|s| s.name().to_string()).collect()
}

/// The scenario called `name`, or an error listing the valid names.
pub fn find(name: &str) -> Result<&'static Scenario, CliError> {
    scenarios::find(name).ok_or_else(|| CliError::UnknownName {
        kind: "scenario",
        name: name.to_string(),
        valid: names(),
    })
}

/// Runs `scenario` and checks its claim.
pub fn run(scenario: &Scenario) -> Result<Outcome, CliError> {
    let log = scenario.run().map_err(|e| CliError::Simulation {
        scenario: scenario.name().to_string(),
        message: e.to_string(),
    })?;
    let check = scenario.check(&log);
    let kinds = joint_kinds(log.q.width());
    Ok(Outcome { log, check, kinds })
}

/// The scenarios run the study's arm (3 joints) or the 1-DoF link of
/// adaptive control; the kinds follow from the number of joints logged.
pub fn joint_kinds(dof: usize) -> Vec<JointKind> {
    let study = Spec::study_rpr();
    if dof == study.dof() {
        study.joints.iter().map(|j| j.kind).collect()
    } else {
        vec![JointKind::Revolute; dof]
    }
}

/// One line per measured quantity: name, measured, required, verdict.
pub fn check_rows(check: &CheckResult) -> Vec<Vec<String>> {
    check
        .quantities
        .iter()
        .map(|q| {
            let required = match q.relation {
                Relation::Near {
                    expected,
                    tolerance,
                } => format!("{} ± {}", measured(expected), measured(tolerance)),
                Relation::AtMost(b) => format!("≤ {}", measured(b)),
                Relation::AtLeast(b) => format!("≥ {}", measured(b)),
            };
            vec![
                crate::notation::quantity(&q.name),
                measured(q.measured),
                required,
                if q.holds() { "ok" } else { "FAIL" }.to_string(),
            ]
        })
        .collect()
}
