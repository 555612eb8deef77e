//! `symdyn report`: the whole study report once, every section present,
//! every plot file decodable, the comparison table equal to ERRATA's
//! independent reference; and its bad-input paths.

mod common;

use common::{scratch, symdyn, symdyn_in};

#[test]
fn the_study_report_has_every_section_and_every_plot_decodes() {
    let dir = scratch("report");
    let run = symdyn_in(&dir, &["report", "--out", "study", "--html"]);
    let stdout = run.ok();
    assert!(stdout.contains("wrote study/report.md"), "{stdout}");
    let md = std::fs::read_to_string(dir.join("study/report.md")).expect("report.md");
    for heading in [
        "# symdyn report: rpr",
        "## 1 The robot",
        "## 2 Kinematics",
        "### 2.1 Frame to frame",
        "### 2.2 Every frame in the base frame",
        "### 2.3 End-effector position",
        "### 2.4 Geometric Jacobian",
        "### 2.5 Analytical Jacobian (ZYZ Euler angles)",
        "## 3 Inverse kinematics",
        "## 4 Dynamics",
        "### 4.1 Inertia matrix",
        "### 4.2 Coriolis and centrifugal matrix",
        "### 4.3 Gravity",
        "### 4.4 Energies",
        "### 4.5 Lagrange against Newton–Euler against the Robotics Toolbox",
        "## 5 Control scenarios",
        "## 6 Operation counts of the generated code",
    ] {
        assert!(md.contains(heading), "report lacks '{heading}'");
    }
    for formula in [
        "T_0^B =",
        "T_{3}^{2} =",
        "T_{3}^B =",
        "p_E =",
        "J(q) =",
        "J_A =",
        "B(q) =",
        "C(q, \\dot q) =",
        "g(q) =",
        "T(q, \\dot q) =",
        "U(q) =",
    ] {
        assert!(md.contains(formula), "report lacks the formula '{formula}'");
    }
    // Section 4.5 at the study's state: ERRATA's reference values (an
    // independent symbolic Lagrange derivation), as the report prints them.
    // (Prefixes of five significant digits, so rounding of the sixth cannot matter.)
    for value in [
        "1.1561", "4.57", "0.25045", "0.04677", "9.785", "-7.0854", "6.2903", "44.831", "2.4569",
        "5.1602", "50.423", "9.6073",
    ] {
        assert!(
            md.contains(value),
            "comparison table lacks the ERRATA value {value}"
        );
    }
    // Every scenario has a section and passed its check.
    let list = symdyn(&["list"]);
    let scenarios: Vec<String> = list
        .ok()
        .lines()
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .filter_map(|l| {
            l.trim_start_matches([' ', '*'])
                .split_whitespace()
                .next()
                .map(String::from)
        })
        .collect();
    assert!(scenarios.len() >= 20, "{scenarios:?}");
    for name in &scenarios {
        assert!(
            md.contains(&format!(" {name} (the study's")),
            "no section for scenario {name}"
        );
        assert!(
            stdout.contains(&format!("scenario {name}")),
            "no verdict line for {name}"
        );
    }
    assert!(!md.contains("FAILED"), "a scenario check failed");
    // Every image the report refers to exists beside it, with its SVG, and decodes.
    let images: Vec<&str> = md
        .lines()
        .filter_map(|l| {
            l.strip_prefix("![")
                .and_then(|r| r.split("](").nth(1))
                .and_then(|r| r.strip_suffix(')'))
        })
        .collect();
    assert!(
        images.len() >= 3 * scenarios.len(),
        "{} images",
        images.len()
    );
    for image in &images {
        let png = dir.join("study").join(image);
        let decoded = image::open(&png).unwrap_or_else(|e| panic!("{}: {e}", png.display()));
        assert!(decoded.width() >= 800, "{}", png.display());
        let svg = std::fs::read_to_string(png.with_extension("svg")).expect("SVG beside the PNG");
        let doc = roxmltree::Document::parse(&svg).expect("well-formed SVG");
        assert_eq!(doc.root_element().tag_name().name(), "svg");
    }
    for kind in [
        "contact force",
        "parameter estimates",
        "end-effector position",
        "end-effector orientation",
    ] {
        assert!(md.contains(kind), "no '{kind}' plot in the report");
    }
    let html = std::fs::read_to_string(dir.join("study/report.html")).expect("report.html");
    assert!(html.contains("<h2>5 Control scenarios</h2>") && html.contains("MathJax"));
    for name in &scenarios {
        assert!(
            dir.join(format!("study/logs/{name}.csv")).is_file(),
            "no log for {name}"
        );
    }
}

#[test]
fn an_unreachable_ik_target_is_a_clear_error() {
    let dir = scratch("report-ik");
    let run = symdyn_in(
        &dir,
        &["report", "--ik-target", "2,0,0.5", "--no-scenarios"],
    );
    let err = run.user_error();
    assert!(
        err.contains("unreachable") && err.contains("radius"),
        "{err}"
    );
    let run = symdyn_in(&dir, &["report", "--ik-target", "1,2", "--no-scenarios"]);
    let err = run.user_error();
    assert!(
        err.contains("--ik-target") && err.contains("3 coordinates"),
        "{err}"
    );
}

#[test]
fn an_unknown_robot_lists_the_known_ones() {
    let run = symdyn(&["report", "--robot", "r2d2"]);
    let err = run.user_error();
    assert!(
        err.contains("unknown robot 'r2d2'") && err.contains("rpr, puma560"),
        "{err}"
    );
}

#[test]
fn symbolic_lengths_use_the_studys_names() {
    let dir = scratch("report-symbolic");
    let run = symdyn_in(
        &dir,
        &[
            "report",
            "--symbolic-lengths",
            "--no-scenarios",
            "--out",
            "sym",
        ],
    );
    run.ok();
    let md = std::fs::read_to_string(dir.join("sym/report.md")).expect("report.md");
    for symbol in ["d_{b} = 0.15", "d_{1} = 0.4", "d_{2} = 0.3", "d_{3} = 0.24"] {
        assert!(md.contains(symbol), "no '{symbol}'");
    }
    assert!(md.contains("5 Control scenarios") && md.contains("--no-scenarios"));
    // The lengths appear as symbols in the formulas, e.g. p_E's d_{3}.
    let p_e = md.lines().find(|l| l.starts_with("p_E =")).expect("p_E");
    assert!(
        p_e.contains("d_{1}") && p_e.contains("d_{3}") && p_e.contains("d_{b}"),
        "{p_e}"
    );
}
