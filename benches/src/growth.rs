//! How cost grows with the number of joints: operation counts of the
//! symbolic derivation's outputs, the time the derive macro's work takes,
//! and the size of the code it emits, for the [`synthetic`](crate::synthetic)
//! family.

use std::time::Duration;

use symdyn_testkit::thread_cpu_time;

use symdyn_codegen::{Options, format, generate};
use symdyn_expr::{Expr, OpCount, Schedule, reset};
use symdyn_model::{JointKind, Spec, symbolic};

/// Operation counts of the functions the study follows, each scheduled on
/// its own as the generated function computes it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Counts {
    /// `τ(q, q̇, q̈)`, the symbolic Newton–Euler recursion.
    pub tau: OpCount,
    /// `B(q)`, upper triangle (the emitted function mirrors it).
    pub mass_matrix: OpCount,
    /// `C(q, q̇)`, every entry (Christoffel symbols).
    pub coriolis: OpCount,
    /// `g(q)`.
    pub gravity: OpCount,
    /// The end-effector geometric Jacobian `J(q)`.
    pub jacobian: OpCount,
}

/// Schedules the outputs of one derivation of `spec` (on a fresh graph of
/// this thread) and counts their operations.
pub fn counts(spec: &Spec) -> Result<Counts, String> {
    reset();
    let d = symbolic::derive(spec).map_err(|e| format!("{}: {e}", spec.name))?;
    let n = d.dof;
    let count = |what: &str, outputs: &[Expr]| -> Result<OpCount, String> {
        Schedule::new(outputs)
            .map(|s| s.op_count())
            .map_err(|e| format!("{}: {what}: {e}", spec.name))
    };
    let upper: Vec<Expr> = (0..n)
        .flat_map(|i| (i..n).map(move |j| (i, j)))
        .map(|(i, j)| symbolic::primary(&d.mass_matrix)[(i, j)])
        .collect();
    let counts = Counts {
        tau: count("tau", d.tau.as_slice())?,
        mass_matrix: count("B", &upper)?,
        coriolis: count("C", symbolic::primary(&d.coriolis).as_slice())?,
        gravity: count("g", d.gravity.as_slice())?,
        jacobian: count("J", d.jacobian.as_slice())?,
    };
    reset();
    Ok(counts)
}

/// What the derive macro does for `spec`, timed: derivation, scheduling and
/// emission of every function (regressor included), as `generate` runs it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Generation {
    /// Thread CPU time of `symdyn_codegen::generate` (the fastest of the
    /// runs; CPU time, so other processes on a shared machine do not count).
    pub time: Duration,
    /// Lines of the emitted code, formatted by prettyplease.
    pub lines: usize,
    /// Bytes of the formatted code.
    pub bytes: usize,
}

/// Runs `symdyn_codegen::generate` on `spec` until `budget` has been spent
/// (at least once, at most `max_runs` times) and keeps the fastest time.
pub fn generation(spec: &Spec, budget: Duration, max_runs: usize) -> Result<Generation, String> {
    let options = Options::new("Arm");
    let mut best = Duration::MAX;
    let mut spent = Duration::ZERO;
    let mut tokens = None;
    for _ in 0..max_runs.max(1) {
        let start = thread_cpu_time();
        let t = generate(spec, &options).map_err(|e| format!("{}: {e}", spec.name))?;
        let elapsed = thread_cpu_time().saturating_sub(start);
        best = best.min(elapsed);
        spent += elapsed;
        tokens = Some(t);
        if spent >= budget {
            break;
        }
    }
    reset();
    let source = format(tokens.expect("generate ran at least once"));
    Ok(Generation {
        time: best,
        lines: source.lines().count(),
        bytes: source.len(),
    })
}

/// One member of the family.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// Number of joints.
    pub dof: usize,
    /// Joint kinds, base to tip (`R`/`P`).
    pub joints: String,
    /// Operation counts.
    pub counts: Counts,
    /// The macro's work, timed, and the code size.
    pub generation: Generation,
}

/// `RPRR…` for `spec`'s joints.
pub fn joint_letters(spec: &Spec) -> String {
    spec.joints
        .iter()
        .map(|j| match j.kind {
            JointKind::Revolute => 'R',
            JointKind::Prismatic => 'P',
        })
        .collect()
}

/// `mul/add` of one count.
pub fn cell(ops: &OpCount) -> String {
    format!("{}/{}", ops.mul, ops.add)
}

/// The Markdown table of `rows`; `other_times` (the derivation times of a
/// build with the other profile, by DOF) adds a column when given.
pub fn markdown(
    rows: &[Row],
    profile: &str,
    other: Option<(&str, &[(usize, Duration)])>,
) -> String {
    let mut header = "| DOF | joints | τ | B | C | g | J |".to_string();
    let mut rule = "|---:|---|---:|---:|---:|---:|---:|".to_string();
    if let Some((other_profile, _)) = other {
        header += &format!(" derive, {other_profile} [ms CPU] |");
        rule += "---:|";
    }
    header += &format!(" derive, {profile} [ms CPU] | code [lines] | code [KiB] |\n");
    rule += "---:|---:|---:|\n";
    let mut s = header + &rule;
    for r in rows {
        let c = &r.counts;
        s += &format!(
            "| {} | {} | {} | {} | {} | {} | {} |",
            r.dof,
            r.joints,
            cell(&c.tau),
            cell(&c.mass_matrix),
            cell(&c.coriolis),
            cell(&c.gravity),
            cell(&c.jacobian)
        );
        if let Some((_, times)) = other {
            let t = times.iter().find(|(dof, _)| *dof == r.dof).map(|(_, t)| *t);
            s += &t.map_or(" – |".to_string(), |t| format!(" {} |", milliseconds(t)));
        }
        s += &format!(
            " {} | {} | {:.1} |\n",
            milliseconds(r.generation.time),
            r.generation.lines,
            r.generation.bytes as f64 / 1024.0
        );
    }
    s
}

/// Milliseconds with three significant digits.
pub fn milliseconds(t: Duration) -> String {
    let ms = t.as_secs_f64() * 1e3;
    if ms >= 100.0 {
        format!("{ms:.0}")
    } else if ms >= 10.0 {
        format!("{ms:.1}")
    } else {
        format!("{ms:.2}")
    }
}

/// `dof,milliseconds` lines, the file one profile's run hands to the other.
pub fn times_csv(rows: &[Row]) -> String {
    rows.iter()
        .map(|r| format!("{},{}\n", r.dof, r.generation.time.as_secs_f64() * 1e3))
        .collect()
}

/// Parses [`times_csv`]'s output; `Err` names the bad line.
pub fn parse_times_csv(text: &str) -> Result<Vec<(usize, Duration)>, String> {
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(i, line)| {
            let bad = || format!("line {}: expected `dof,milliseconds`, got `{line}`", i + 1);
            let (dof, ms) = line.split_once(',').ok_or_else(bad)?;
            let dof = dof.trim().parse::<usize>().map_err(|_| bad())?;
            let ms = ms.trim().parse::<f64>().map_err(|_| bad())?;
            if !(ms.is_finite() && ms >= 0.0) {
                return Err(bad());
            }
            Ok((dof, Duration::from_secs_f64(ms / 1e3)))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn times_round_trip_through_the_csv_and_bad_lines_are_named() {
        let text = "1,0.5\n12,1234.25\n";
        let parsed = parse_times_csv(text).unwrap();
        assert_eq!(parsed[1].0, 12);
        assert!((parsed[1].1.as_secs_f64() - 1.23425).abs() < 1e-12);
        assert!(
            parse_times_csv("1,0.5\n2;3\n")
                .unwrap_err()
                .starts_with("line 2")
        );
        assert!(parse_times_csv("1,-4\n").is_err());
    }
}
