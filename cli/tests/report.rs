//! `symdyn report`: the whole study report once, every section present,
//! every plot file decodable, the comparison table equal to ERRATA's
//! independent reference; and its bad-input paths.

mod common;

use std::path::{Path, PathBuf};

use common::{robot_file, scratch, symdyn, symdyn_in};

#[test]
fn the_study_report_has_every_section_and_every_plot_decodes() {
    let dir = scratch("report");
    let run = symdyn_in(&dir, &["report", "--out", "study"]);
    let stdout = run.ok();
    assert!(stdout.contains("wrote study/report.md"), "{stdout}");
    let md = std::fs::read_to_string(dir.join("study/report.md")).expect("report.md");
    for heading in [
        "# Robot study: rpr",
        "## Contents",
        "## 1 Kinematics",
        "### 1.1 Robot model and DH table",
        "### 1.2 Direct kinematics",
        "### 1.3 Inverse kinematics",
        "### 1.4 Geometric Jacobian",
        "### 1.5 Analytical Jacobian (ZYZ Euler angles)",
        "## 2 Kinetic and potential energy",
        "### 2.1 Kinetic energy",
        "### 2.2 Potential energy",
        "## 3 Lagrangian dynamics",
        "### 3.1 Inertia matrix",
        "### 3.2 Coriolis and centrifugal matrix",
        "### 3.3 Gravity",
        "## 4 Newton–Euler formulation",
        "### 4.2 Results: Lagrange against Newton–Euler against the Robotics Toolbox",
        "## 5 Operational-space dynamics",
        "## 6 Joint-space PD control with gravity compensation",
        "## 7 Joint-space inverse dynamics control",
        "## 8 Adaptive control",
        "## 9 Operational-space PD control with gravity compensation",
        "## 10 Operational-space inverse dynamics control",
        "## 11 Compliance control",
        "## 12 Admittance control",
        "## 13 Force control with inner position loop",
        "## 14 Parallel force/position control",
        "## A Operation counts of the generated code",
    ] {
        assert!(md.contains(heading), "report lacks '{heading}'");
        // ... and the table of contents links it.
        if let Some(title) = heading
            .strip_prefix("## ")
            .or(heading.strip_prefix("### "))
            .filter(|t| *t != "Contents")
        {
            assert!(
                md.contains(&format!("[{title}](#")),
                "contents lack '{title}'"
            );
        }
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
        "\\dot B - 2C =",
        "B_A =",
    ] {
        assert!(md.contains(formula), "report lacks the formula '{formula}'");
    }
    // Numbers are written for reading: no six-digit exponent forms, no
    // signed zeros, and exact algebra leaves no rounding residue (the
    // study arm's closed forms are in symbols with rational coefficients).
    for bad in ["e0 ", "e0|", "0.000000", "e-1 ", "-0 ", "10^{-1"] {
        assert!(!md.contains(bad), "report contains the number form '{bad}'");
    }
    let c_line = md
        .lines()
        .find(|l| l.starts_with("C(q, \\dot q) ="))
        .expect("C");
    assert!(
        !c_line.contains("10^{") && !c_line.contains('.'),
        "float residue in C: {c_line}"
    );
    // The closed forms are collected like the study's hand derivation: B_11
    // by the lengths with its inertial coefficients, p_E with cos q_1 in front.
    assert!(
        md.contains("\\left(\\frac{m_{1}}{4} + m_{2} + m_{3}\\right) d_{1}^{2} - m_{3} d_{1} d_{3} \\sin q_{3}"),
        "B_11 is not collected by lengths"
    );
    assert!(md.contains("\\cos q_{1} \\left(d_{1} - d_{3} \\sin q_{3}\\right)"));
    // Term by term, the terms the study's double-counted Steiner term does
    // not touch agree with its hand-computed numbers (m_3 = 2.41 as its
    // d_1 d_3 sin q_3 coefficient, m_2 + m_3 = 4.57 as B_22).
    for row in [
        "| $B_{11}$ | $d_{1} d_{3} \\sin q_{3}$ | $-m_{3}$ | $-2.41$ | $-2.41$ | agrees |",
        "| $B_{22}$ | $1$ | $m_{2} + m_{3}$ | $4.57$ | $4.57$ | agrees |",
        "| $B_{33}$ | $d_{3}^{2}$ | $\\frac{m_{3}}{4}$ | $0.6025$ | $1.21$ | differs |",
    ] {
        assert!(md.contains(row), "term table lacks {row}");
    }
    // Ḃ − 2C was shown skew-symmetric by the computation, not assumed.
    assert!(md.contains("every entry of $N + N^T$ simplifies to exactly 0"));
    // Section 4.2 at the study's state: ERRATA's reference values (an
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
        // A subsection ("### 6.1 Gravity compensation on (the study's
        // Figure 17)") that links the log and says how to run it alone.
        assert!(
            md.contains(&format!(
                "Log: [logs/{name}.csv](logs/{name}.csv); run alone with `symdyn simulate {name}`."
            )),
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
    assert!(html.contains("<h2 id=\"11-compliance-control\">11 Compliance control</h2>"));
    assert!(
        !html.contains("<script") && !html.contains("https://"),
        "the page fetches or runs nothing"
    );
    // Every displayed formula became MathML (none left as an error).
    let displayed = md.lines().filter(|l| *l == "$$").count() / 2;
    assert_eq!(html.matches("display=\"block\"").count(), displayed);
    assert!(
        !html.contains("<code class=\"math-error\""),
        "a formula did not convert"
    );
    rendered_in_chromium(&dir.join("study/report.html"), images.len());
    for name in &scenarios {
        assert!(
            dir.join(format!("study/logs/{name}.csv")).is_file(),
            "no log for {name}"
        );
    }
}

/// Headless Chromium, installed by `.ci/install-chromium`.
fn chromium() -> Option<PathBuf> {
    ["chromium", "chromium-browser", "google-chrome"]
        .iter()
        .find_map(|name| {
            std::env::var_os("PATH").and_then(|paths| {
                std::env::split_paths(&paths)
                    .map(|p| p.join(name))
                    .find(|p| p.is_file())
            })
        })
}

/// Renders `page` in headless Chromium and checks, on the laid-out page,
/// that every formula is a MathML element with a non-zero box, that no raw
/// `$` is visible and that every image loaded. The page itself runs no
/// script: a copy gets a probe that writes the measurements into the DOM,
/// which `--dump-dom` prints (its security policy widened only for that
/// inline script).
fn rendered_in_chromium(page: &Path, images: usize) {
    let Some(browser) = chromium() else {
        assert!(
            std::env::var("CI").as_deref() != Ok("true"),
            "CI must have Chromium: .ci/run installs it with .ci/install-chromium"
        );
        eprintln!(
            "\n\n*** SKIPPED: the HTML rendering check needs Chromium; run .ci/install-chromium (as root) ***\n"
        );
        return;
    };
    let html = std::fs::read_to_string(page).expect("page");
    let probe = html
        .replace("default-src 'none';", "default-src 'none'; script-src 'unsafe-inline';")
        .replace(
            "</body>",
            "<script>window.addEventListener('load', () => {\n\
             const math = [...document.querySelectorAll('math')];\n\
             const boxed = math.filter(m => { const r = m.getBoundingClientRect(); return r.width > 0 && r.height > 0; });\n\
             const imgs = [...document.images];\n\
             const p = document.createElement('pre'); p.id = 'probe';\n\
             p.textContent = ['math', math.length, 'boxed', boxed.length, 'dollars', document.body.innerText.split('$').length - 1, 'images', imgs.length, 'loaded', imgs.filter(i => i.naturalWidth > 0).length].join(' ');\n\
             document.body.appendChild(p); });</script></body>",
        );
    let probe_path = page.with_file_name("probe.html");
    std::fs::write(&probe_path, probe).expect("probe");
    let out = std::process::Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--allow-file-access-from-files",
            "--dump-dom",
        ])
        .arg(format!(
            "file://{}",
            probe_path.canonicalize().expect("path").display()
        ))
        .output()
        .expect("chromium runs");
    let dom = String::from_utf8_lossy(&out.stdout);
    let line = dom
        .split("<pre id=\"probe\">")
        .nth(1)
        .and_then(|r| r.split('<').next())
        .unwrap_or_else(|| {
            panic!(
                "no probe result; chromium said {}",
                String::from_utf8_lossy(&out.stderr)
            )
        });
    let words: Vec<&str> = line.split_whitespace().collect();
    let value = |key: &str| -> usize {
        let at = words.iter().position(|w| *w == key).expect(key);
        words[at + 1].parse().expect("count")
    };
    let math = value("math");
    assert!(math >= 300, "{line}");
    assert_eq!(value("boxed"), math, "formulas without a box: {line}");
    assert_eq!(value("dollars"), 0, "raw $ visible: {line}");
    assert_eq!(value("images"), images, "{line}");
    assert_eq!(value("loaded"), images, "images that did not load: {line}");
}

#[test]
fn names_from_a_robot_file_cannot_inject_markup() {
    let dir = scratch("report-hostile");
    let spec = std::fs::read_to_string(robot_file("rpr")).expect("rpr.toml");
    let hostile = "<script>alert(1)</script> *x* [a](javascript:b) $x$ `y`";
    let spec = spec.replacen("name = \"q1\"", &format!("name = \"{hostile}\""), 1);
    std::fs::write(dir.join("hostile.toml"), spec).expect("write");
    symdyn_in(
        &dir,
        &[
            "report",
            "--robot",
            "hostile.toml",
            "--no-scenarios",
            "--out",
            "h",
        ],
    )
    .ok();
    let md = std::fs::read_to_string(dir.join("h/report.md")).expect("report.md");
    assert!(
        md.contains("\\<script\\>alert\\(1\\)\\<\\/script\\>"),
        "not escaped in Markdown"
    );
    assert!(!md.replace("\\<", "").contains("<script") && !md.contains("](javascript"));
    let html = std::fs::read_to_string(dir.join("h/report.html")).expect("report.html");
    assert!(html.contains("&lt;script&gt;alert(1)&lt;/script&gt; *x* [a](javascript:b) $x$ `y`"));
    assert!(!html.contains("<script") && !html.contains("href=\"javascript"));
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
    assert!(md.contains("6–14 Control") && md.contains("left out"));
    // The lengths appear as symbols in the formulas, e.g. p_E's d_{3}.
    let p_e = md.lines().find(|l| l.starts_with("p_E =")).expect("p_E");
    assert!(
        p_e.contains("d_{1}") && p_e.contains("d_{3}") && p_e.contains("d_{b}"),
        "{p_e}"
    );
}

/// A 12-joint arm (the most the model takes): its closed forms are too
/// large to print, so the report summarises them instead of expanding them
/// (which took minutes and gigabytes), and still writes every section.
#[test]
fn a_twelve_joint_report_summarises_what_is_too_large_to_print() {
    let dir = scratch("report-twelve");
    let mut toml = String::from(
        "name = \"chain12\"\nconvention = \"standard\"\ngravity = [0.0, 0.0, -9.81]\n",
    );
    for i in 0..12 {
        let alpha = if i % 2 == 0 { "pi/2" } else { "-pi/2" };
        let d = if i % 2 == 0 { 0.1 } else { 0.0 };
        let a = if i % 3 == 2 { 0.05 } else { 0.2 };
        toml.push_str(&format!(
            "\n[[joint]]\nname = \"j{}\"\ntype = \"revolute\"\ntheta = 0.0\nd = {d}\na = {a}\nalpha = \"{alpha}\"\nmass = 1.0\ncom = [-0.05, 0.0, 0.0]\nbox = [0.1, 0.05, 0.05]\n",
            i + 1
        ));
    }
    std::fs::write(dir.join("chain12.toml"), toml).expect("write");
    symdyn_in(&dir, &["report", "--robot", "chain12.toml", "--out", "r12"]).ok();
    let md = std::fs::read_to_string(dir.join("r12/report.md")).expect("report.md");
    assert!(md.contains("12 joints") && md.contains("## A Operation counts"));
    assert!(md.contains("too large to read"), "no summary note");
    assert!(md.contains("in the generated code, counted in appendix A"));
    // No displayed formula is unreadably long.
    let longest = md.lines().map(str::len).max().unwrap_or(0);
    assert!(longest < 40_000, "a line of {longest} characters");
}

/// The Puma 560's drives have friction, which its τ includes: the report's
/// equation of motion and comparison say so, and the rigid variant's do not.
#[test]
fn the_equation_of_motion_names_the_drives_friction_when_there_is_some() {
    let dir = scratch("report-friction");
    for (robot, friction) in [("puma560", true), ("puma560_nodrive", false)] {
        symdyn_in(
            &dir,
            &["report", "--robot", robot, "--no-scenarios", "--out", robot],
        )
        .ok();
        let md = std::fs::read_to_string(dir.join(robot).join("report.md")).expect("report.md");
        let eom = "g(q) + \\tau_f(\\dot q)";
        assert_eq!(md.contains(eom), friction, "{robot}: `{eom}`");
        assert_eq!(
            md.contains("C\\dot q + g + \\tau_f(\\dot q)"),
            friction,
            "{robot}: the comparison's τ"
        );
        assert_eq!(md.contains("the armature $G^2 J_m$"), friction, "{robot}");
    }
}
