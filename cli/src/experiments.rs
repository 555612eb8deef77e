//! Sections 6–15 of the report: every control experiment under the study's
//! section it reproduces, with its control law, its check and its figures.

use std::io::IsTerminal;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};

use indicatif::{ProgressBar, ProgressStyle};
use symdyn_control::scenarios::Scenario;
use symdyn_model::Spec;

use crate::document::{self, Block, Document};
use crate::error::CliError;
use crate::figures;
use crate::plot;
use crate::scenario;
use crate::theory;

/// Sections 6–14: every scenario with its plots, under the study's section
/// it reproduces; returns the scenarios whose check failed.
pub fn section(doc: &mut Document, spec: &Spec, out: &Path) -> Result<Vec<String>, CliError> {
    let entries = scenario::all();
    if spec.name != "rpr" {
        doc.heading(2, "6–14 Control");
        doc.paragraph(format!(
            "The control experiments are the study's, on its arm (and a 1-DoF link for adaptive control); they are in the study arm's report, not repeated for '{}'.",
            document::text(&spec.name)
        ));
        return Ok(Vec::new());
    }
    // Subsection numbers first: a set-up that refers to another
    // experiment names its subsection.
    let mut labels = Vec::new();
    let (mut current, mut number) = (0, 0);
    for entry in entries {
        let section = theory::study_section(entry.name());
        if section != current {
            (current, number) = (section, 0);
        }
        number += 1;
        labels.push(format!("{section}.{number}"));
    }
    let progress = progress_bar(entries.len());
    let results = run_in_parallel(entries, &labels, out, &progress);
    progress.finish_and_clear();
    let mut failures = Vec::new();
    let mut current = 0;
    for ((entry, result), label) in entries.iter().zip(results).zip(&labels) {
        let section = theory::study_section(entry.name());
        if section != current {
            current = section;
            doc.heading(2, format!("{section} {}", theory::section_title(section)));
            if section == 6 {
                doc.paragraph("Each experiment is simulated with the numeric model of the arm as the plant and the generated closed-form code as the controller's model (perturbed where the experiment says so), so every experiment also checks the generated model against an independent plant. The controller is sampled like a real one: zero-order hold at the control rate, the plant integrated in between. In the plots desired signals are dashed and actual ones solid. Each experiment's check is the study's physical claim, measured on the simulation log against a prediction computed from the set-up, with a tolerance derived from the set-up (decay rates, sampling), never tuned to the result.");
            }
            theory::control_law(doc, section);
        }
        let origin = if section <= 14 {
            format!(" (the study's {})", entry.figure())
        } else {
            String::new()
        };
        let (title, _) = theory::scenario_title(entry.name());
        doc.heading(3, format!("{label} {title}{origin}"));
        let refer = |text: &str| cross_references(text, entries, &labels);
        doc.paragraph(format!("**Claim.** {}", refer(entry.claim_latex())));
        let setup = refer(entry.parameters_latex());
        doc.paragraph(format!("**Set-up.** {setup}"));
        let section = result?;
        if !section.passed {
            failures.push(entry.name().to_string());
        }
        doc.blocks.extend(section.blocks);
    }
    Ok(failures)
}

/// One scenario's part of the report.
struct ScenarioSection {
    passed: bool,
    blocks: Vec<Block>,
}

/// Runs every scenario (and draws its plots) on worker threads, one
/// scenario at a time per worker; the results come back in `entries` order.
fn run_in_parallel(
    entries: &[Scenario],
    labels: &[String],
    out: &Path,
    progress: &ProgressBar,
) -> Vec<Result<ScenarioSection, CliError>> {
    let next = AtomicUsize::new(0);
    let workers = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .clamp(1, 4);
    let mut results: Vec<Option<Result<ScenarioSection, CliError>>> =
        entries.iter().map(|_| None).collect();
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..workers)
            .map(|_| {
                scope.spawn(|| {
                    let mut done = Vec::new();
                    loop {
                        let k = next.fetch_add(1, Ordering::Relaxed);
                        let Some(entry) = entries.get(k) else { break };
                        let section = scenario_section(entry, &labels[k], out);
                        let verdict = match &section {
                            Ok(s) if s.passed => "check passed".to_string(),
                            Ok(_) => "check FAILED".to_string(),
                            Err(e) => format!("error: {e}"),
                        };
                        progress.inc(1);
                        progress.suspend(|| println!("scenario {:<34} {verdict}", entry.name()));
                        done.push((k, section));
                    }
                    done
                })
            })
            .collect();
        for handle in handles {
            // A worker that panicked leaves its scenarios as `None`, reported below.
            if let Ok(done) = handle.join() {
                for (k, section) in done {
                    results[k] = Some(section);
                }
            }
        }
    });
    results
        .into_iter()
        .zip(entries)
        .map(|(r, entry)| {
            r.unwrap_or_else(|| {
                Err(CliError::Simulation {
                    scenario: entry.name().to_string(),
                    message: "the worker running it stopped".into(),
                })
            })
        })
        .collect()
}

/// Runs one scenario, writes its log and plots, and returns its blocks.
fn scenario_section(
    entry: &Scenario,
    label: &str,
    out: &Path,
) -> Result<ScenarioSection, CliError> {
    let mut doc = Document::default();
    let outcome = match scenario::run(entry) {
        Ok(outcome) => outcome,
        Err(e) => {
            doc.paragraph(format!(
                "The simulation stopped with an error: {e}. No plots."
            ));
            return Ok(ScenarioSection {
                passed: false,
                blocks: doc.blocks,
            });
        }
    };
    let passed = outcome.check.passed();
    let log_path = out.join("logs").join(format!("{}.csv", entry.name()));
    std::fs::write(&log_path, outcome.log.to_csv()).map_err(|e| CliError::io(&log_path, e))?;
    doc.paragraph(format!(
        "The check {}: every measured quantity below must satisfy its requirement, computed from the set-up. Log: [logs/{}.csv](logs/{1}.csv); run alone with `symdyn simulate {1}`.",
        if passed { "passed" } else { "FAILED" },
        entry.name()
    ));
    doc.table(
        ["quantity", "measured", "required", ""]
            .map(String::from)
            .to_vec(),
        scenario::check_rows(&outcome.check),
    );
    let (_, plain) = theory::scenario_title(entry.name());
    let figures = figures::figures(entry.name(), &outcome.log, &outcome.kinds);
    for (k, mut fig) in figures.into_iter().enumerate() {
        let file = format!("{}_{}", entry.name(), fig.key);
        let letter = char::from(b'a' + (k % 26) as u8);
        fig.figure.title = format!("{label}{letter} {plain}: {}", fig.what);
        plot::render(&fig.figure, &out.join("plots").join(&file))?;
        doc.image(format!("plots/{file}.png"), fig.figure.title.clone());
        let style = if fig.has_reference {
            "solid: the simulated robot, dashed: references and predictions; "
        } else {
            ""
        };
        doc.paragraph(format!(
            "*Figure {label}{letter}.* {} ({style}[SVG](plots/{file}.svg)).",
            capitalised(fig.shows)
        ));
    }
    Ok(ScenarioSection {
        passed,
        blocks: doc.blocks,
    })
}

/// A progress bar on stderr, hidden when stderr is not a terminal.
pub fn progress_bar(len: usize) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(len as u64);
    if let Ok(style) =
        ProgressStyle::with_template("{spinner} scenarios [{bar:30}] {pos}/{len} {msg}")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}

/// `text` with its first letter in upper case.
fn capitalised(text: &str) -> String {
    let mut chars = text.chars();
    chars
        .next()
        .map_or_else(String::new, |c| c.to_uppercase().chain(chars).collect())
}

/// `text` with its first letter in lower case, unless it starts a name
/// (`P force action` keeps its capital).
fn lower_first(text: &str) -> String {
    let mut chars = text.chars();
    match (chars.next(), chars.next()) {
        (Some(c), Some(d)) if d.is_lowercase() => {
            c.to_lowercase().chain([d]).chain(chars).collect()
        }
        _ => text.to_string(),
    }
}

/// `text` with every experiment it names (`as compliance-stiff-environment
/// with …`, `see adaptive-two-frequencies`) replaced by its subsection and
/// title, longer names first (`force-control-pi` before `force-control-p`).
fn cross_references(text: &str, entries: &[Scenario], labels: &[String]) -> String {
    let mut named: Vec<(&str, &String)> = entries.iter().map(|e| e.name()).zip(labels).collect();
    named.sort_by_key(|(name, _)| std::cmp::Reverse(name.len()));
    let mut out = text.to_string();
    for (name, label) in named {
        let (title, _) = theory::scenario_title(name);
        let mut rewritten = String::new();
        let mut rest = out.as_str();
        while let Some(at) = rest.find(name) {
            let after = rest[at + name.len()..].chars().next();
            let whole = !after.is_some_and(|c| c.is_ascii_alphanumeric() || c == '-');
            rewritten.push_str(&rest[..at]);
            if whole {
                let before = rewritten.ends_with("as ");
                if before {
                    rewritten.push_str("in ");
                }
                rewritten.push_str(&format!("{label} ({})", lower_first(title)));
            } else {
                rewritten.push_str(name);
            }
            rest = &rest[at + name.len()..];
        }
        rewritten.push_str(rest);
        out = rewritten;
    }
    out
}
