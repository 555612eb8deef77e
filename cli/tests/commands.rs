//! `symdyn list`, `simulate`, `generate` and `eval`, each with its bad-input
//! paths, through the binary cargo built.

mod common;

use common::{eval_entries, eval_quantity, robot_file, scratch, symdyn, symdyn_in};

/// ERRATA.md's independent reference for the study arm at
/// q = (π/6, −0.15, −π/3), q̇ = (9, 14, −7), q̈ = (−4, 2.5, 5).
const ERRATA_B: [f64; 9] = [
    1.156187, 0.0, 0.0, 0.0, 4.57, 0.250455, 0.0, 0.250455, 0.046774,
];
const ERRATA_G: [f64; 3] = [0.0, 44.8317, 2.456959];
const ERRATA_TAU: [f64; 3] = [5.160281, 50.423573, 9.607341];

#[test]
fn list_names_every_scenario_and_robot() {
    let run = symdyn(&["list"]);
    let out = run.ok();
    for name in [
        "joint-pd-gravity",
        "joint-pd-no-gravity",
        "joint-inverse-dynamics-exact",
        "rpr",
        "puma560",
        "panda",
        "pendulum",
    ] {
        assert!(out.contains(name), "list lacks '{name}':\n{out}");
    }
    assert!(out.contains("3 DoF") && out.contains("7 DoF"), "{out}");
}

#[test]
fn an_unknown_scenario_lists_the_valid_ones() {
    let run = symdyn(&["simulate", "joint-pd-gravty"]);
    let err = run.user_error();
    assert!(err.contains("unknown scenario 'joint-pd-gravty'"), "{err}");
    assert!(
        err.contains("joint-pd-gravity") && err.contains("parallel"),
        "{err}"
    );
}

#[test]
fn simulate_writes_csv_and_plots_with_overrides() {
    let dir = scratch("simulate");
    let run = symdyn_in(
        &dir,
        &[
            "simulate",
            "joint-inverse-dynamics-fast",
            "--duration",
            "0.5",
            "--rate",
            "500",
            "--csv",
            "out/fast.csv",
            "--plot",
            "out/fast",
        ],
    );
    let out = run.ok();
    assert!(
        out.contains("duration 0.5 s") && out.contains("500 Hz"),
        "{out}"
    );
    let csv = std::fs::read_to_string(dir.join("out/fast.csv")).expect("CSV written");
    let mut lines = csv.lines();
    let header = lines.next().expect("header");
    assert!(header.starts_with("t,q1,q2,q3,qd1"), "{header}");
    // 0.5 s at 500 Hz: samples at k/500 for k = 0..=250.
    assert_eq!(lines.count(), 251);
    for key in ["positions", "velocities", "torques"] {
        let png = dir.join(format!("out/fast_{key}.png"));
        let image = image::open(&png).unwrap_or_else(|e| panic!("{}: {e}", png.display()));
        assert!(image.width() > 500 && image.height() > 300);
        let svg = std::fs::read_to_string(dir.join(format!("out/fast_{key}.svg"))).expect("SVG");
        roxmltree::Document::parse(&svg).expect("well-formed SVG");
    }
}

/// The checks measure what a scenario reaches in its own duration: a
/// shorter run is not checked (it would pass a decay bound without moving,
/// or fail a steady-state claim it never reached), and a run needs two
/// control samples at the default rate too.
#[test]
fn simulate_checks_only_runs_as_long_as_the_scenarios_own() {
    for (scenario, duration) in [
        ("joint-pd-gravity", "0.01"),
        ("joint-inverse-dynamics-perturbed", "0.002"),
    ] {
        let run = symdyn(&["simulate", scenario, "--duration", duration]);
        let out = run.ok();
        assert!(
            out.contains("check: not run") && out.contains("its own") && !out.contains("passed"),
            "{scenario}: {out}"
        );
    }
    let run = symdyn(&["simulate", "joint-pd-gravity", "--duration", "0.0015"]);
    let err = run.user_error();
    assert!(
        err.contains("--duration") && err.contains("less than two control samples"),
        "{err}"
    );
}

#[test]
fn simulate_refuses_a_directory_as_the_plot_stem() {
    let dir = scratch("plot_dir");
    std::fs::create_dir_all(dir.join("plots")).expect("scratch directory");
    let run = symdyn_in(&dir, &["simulate", "joint-pd-gravity", "--plot", "plots/"]);
    let err = run.user_error();
    assert!(
        err.contains("--plot") && err.contains("is a directory"),
        "{err}"
    );
    let written: Vec<_> = std::fs::read_dir(&dir).expect("listing").collect();
    assert_eq!(written.len(), 1, "only the directory itself: {written:?}");
}

#[test]
fn simulate_rejects_out_of_range_and_inapplicable_overrides() {
    let run = symdyn(&["simulate", "joint-pd-gravity", "--duration", "-1"]);
    let err = run.user_error();
    assert!(
        err.contains("--duration") && err.contains("out of range"),
        "{err}"
    );
    let run = symdyn(&["simulate", "joint-pd-gravity", "--rate", "1"]);
    let err = run.user_error();
    assert!(
        err.contains("--rate") && err.contains("out of range"),
        "{err}"
    );
    let run = symdyn(&["simulate", "joint-pd-gravity", "--kp", "1,2"]);
    let err = run.user_error();
    assert!(
        err.contains("--kp") && err.contains("1 value or 3"),
        "{err}"
    );
    let run = symdyn(&["simulate", "joint-pd-gravity", "--target", "0.1,0.2"]);
    let err = run.user_error();
    assert!(
        err.contains("--target") && err.contains("3 joints"),
        "{err}"
    );
    let run = symdyn(&["simulate", "compliance-stiff-environment", "--kp", "10"]);
    let err = run.user_error();
    assert!(
        err.contains("takes --rate only") && err.contains("joint-pd-gravity"),
        "{err}"
    );
}

#[test]
fn generate_prints_formatted_source_and_writes_a_file() {
    let run = symdyn(&["generate", &robot_file("rpr")]);
    let out = run.ok();
    assert!(
        out.contains("pub struct Rpr"),
        "no struct in:\n{}",
        &out[..out.len().min(2000)]
    );
    for f in [
        "fn fkine",
        "fn jacobian",
        "fn mass_matrix",
        "fn coriolis",
        "fn gravity",
        "fn inverse_dynamics",
    ] {
        assert!(out.contains(f), "generated source lacks '{f}'");
    }
    let dir = scratch("generate");
    let run = symdyn_in(
        &dir,
        &[
            "generate",
            &robot_file("pendulum"),
            "--out",
            "gen/pendulum.rs",
            "--name",
            "Link1",
        ],
    );
    run.ok();
    let text = std::fs::read_to_string(dir.join("gen/pendulum.rs")).expect("written");
    assert!(text.contains("pub struct Link1"));
    let run = symdyn(&["generate", &robot_file("rpr"), "--name", "not a type"]);
    let err = run.user_error();
    assert!(err.contains("--name"), "{err}");
}

#[test]
fn a_missing_spec_file_is_named() {
    let run = symdyn(&["generate", "/nonexistent/arm.toml"]);
    let err = run.user_error();
    assert!(
        err.contains("/nonexistent/arm.toml") && err.contains("cannot read"),
        "{err}"
    );
}

#[test]
fn an_invalid_spec_names_file_line_and_field() {
    let dir = scratch("invalid");
    let text = std::fs::read_to_string(robot_file("rpr")).expect("rpr.toml");
    // Make the second link's mass negative; remember the line it is on.
    let bad = text.replacen("mass = 2.16 ", "mass = -2.16", 1);
    assert_ne!(bad, text, "the edit applies");
    let line = bad
        .lines()
        .position(|l| l.starts_with("mass = -2.16"))
        .expect("edited line")
        + 1;
    std::fs::write(dir.join("bad.toml"), &bad).expect("write");
    for args in [
        &["generate", "bad.toml"][..],
        &["eval", "bad.toml", "--q", "0,0,0"][..],
    ] {
        let run = symdyn_in(&dir, args);
        let err = run.user_error();
        assert!(err.contains("bad.toml"), "{err}");
        assert!(
            err.contains(&format!("line {line}")),
            "line {line} not in: {err}"
        );
        assert!(err.contains("mass"), "{err}");
    }
    // A TOML syntax error, too.
    std::fs::write(dir.join("syntax.toml"), "name = \"x\"\n[[joint]\n").expect("write");
    let run = symdyn_in(&dir, &["generate", "syntax.toml"]);
    let err = run.user_error();
    assert!(
        err.contains("syntax.toml") && err.contains("line 2"),
        "{err}"
    );
}

#[test]
fn urdf_chains_are_read_and_ambiguous_tips_are_named() {
    let dir = scratch("urdf");
    let link = |name: &str| {
        format!(
            "<link name=\"{name}\"><inertial><origin xyz=\"0.1 0 0\"/><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.02\"/></inertial></link>"
        )
    };
    let joint = |name: &str, parent: &str, child: &str| {
        format!(
            "<joint name=\"{name}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"{child}\"/><origin xyz=\"0.2 0 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" effort=\"10\" velocity=\"2\"/></joint>"
        )
    };
    let two = format!(
        "<robot name=\"two\">{}{}{}{}{}</robot>",
        link("base"),
        link("l1"),
        link("l2"),
        joint("j1", "base", "l1"),
        joint("j2", "l1", "l2")
    );
    std::fs::write(dir.join("two.urdf"), &two).expect("write");
    let run = symdyn_in(&dir, &["eval", "two.urdf", "--q", "0.3,-0.2", "--json"]);
    let json: serde_json::Value = serde_json::from_str(run.ok()).expect("JSON");
    assert_eq!(json["robot"], "two");
    // Joint 1 sits 0.2 m along x of the base, joint 2 0.2 m along x of l1,
    // both about z; the end effector is l2's origin, on joint 2's axis:
    // (0.2 + 0.2 cos q1, 0.2 sin q1), whatever q2.
    let fkine = &json["quantities"][0]["numeric"];
    let x = 0.2 + 0.2 * 0.3f64.cos();
    let y = 0.2 * 0.3f64.sin();
    assert!((fkine[3].as_f64().expect("x") - x).abs() < 1e-12, "{fkine}");
    assert!((fkine[7].as_f64().expect("y") - y).abs() < 1e-12, "{fkine}");
    let run = symdyn_in(&dir, &["generate", "two.urdf"]);
    assert!(run.ok().contains("pub struct Two"));
    let forked = two.replace(
        "</robot>",
        &format!("{}{}</robot>", link("l3"), joint("j3", "l1", "l3")),
    );
    std::fs::write(dir.join("forked.urdf"), forked).expect("write");
    let run = symdyn_in(&dir, &["generate", "forked.urdf"]);
    let err = run.user_error();
    assert!(
        err.contains("forked.urdf")
            && err.contains("l2")
            && err.contains("l3")
            && err.contains("--tip-link"),
        "{err}"
    );
    let run = symdyn_in(&dir, &["generate", "forked.urdf", "--tip-link", "l3"]);
    run.ok();
    let run = symdyn_in(&dir, &["generate", "forked.urdf", "--tip-link", "nope"]);
    let err = run.user_error();
    assert!(err.contains("nope"), "{err}");
}

#[test]
fn eval_matches_the_errata_reference_symbolically_and_numerically() {
    let run = symdyn(&[
        "eval",
        &robot_file("rpr"),
        "--q",
        "pi/6,-0.15,-pi/3",
        "--qd",
        "9,14,-7",
        "--qdd=-4,2.5,5",
        "--json",
    ]);
    let json: serde_json::Value = serde_json::from_str(run.ok()).expect("JSON");
    for (name, reference) in [
        ("mass_matrix", &ERRATA_B[..]),
        ("gravity", &ERRATA_G[..]),
        ("inverse_dynamics", &ERRATA_TAU[..]),
    ] {
        let q = eval_quantity(&json, name);
        for key in ["numeric", "symbolic"] {
            for (got, want) in eval_entries(&q, key).iter().zip(reference) {
                // ERRATA gives six or seven significant digits.
                assert!(
                    (got - want).abs() < 1e-5 * want.abs().max(1.0),
                    "{name} {key}: {got} vs {want}"
                );
            }
        }
    }
    for q in json["quantities"].as_array().expect("array") {
        let d = q["max_abs_difference"].as_f64().expect("difference");
        assert!(
            d < 1e-9,
            "{}: symbolic and numeric differ by {d}",
            q["name"]
        );
    }
    // The table form has every quantity too.
    let run = symdyn(&["eval", "rpr", "--q", "0,0,0"]);
    let out = run.ok();
    for name in [
        "fkine",
        "jacobian",
        "mass_matrix",
        "coriolis",
        "gravity",
        "inverse_dynamics",
    ] {
        assert!(out.contains(name), "{out}");
    }
}

#[test]
fn eval_rejects_a_state_of_the_wrong_size_and_unknown_robots() {
    let run = symdyn(&["eval", "rpr", "--q", "0,0"]);
    let err = run.user_error();
    assert!(
        err.contains("--q") && err.contains("3 joints") && err.contains("2 values"),
        "{err}"
    );
    let run = symdyn(&["eval", "rpr", "--q", "0,0,0", "--qd", "1"]);
    let err = run.user_error();
    assert!(err.contains("--qd"), "{err}");
    let run = symdyn(&["eval", "r2d2", "--q", "0"]);
    let err = run.user_error();
    assert!(
        err.contains("unknown robot 'r2d2'") && err.contains("rpr") && err.contains("puma560"),
        "{err}"
    );
    let dir = scratch("robot_dir");
    let run = symdyn(&["eval", dir.to_str().expect("UTF-8 path"), "--q", "0"]);
    let err = run.user_error();
    assert!(err.contains("is a directory"), "{err}");
}

#[test]
fn an_unwritable_output_is_a_failure_naming_the_path() {
    let run = symdyn(&[
        "generate",
        &robot_file("pendulum"),
        "--out",
        "/proc/symdyn/none.rs",
    ]);
    assert_eq!(run.code, Some(1), "stderr: {}", run.stderr);
    run.no_panic();
    assert!(run.stderr.contains("/proc/symdyn"), "{}", run.stderr);
}

/// A reader that closes the pipe before the command writes (`symdyn eval …
/// | head -0`): the command ends quietly with success instead of panicking
/// on the broken pipe.
#[test]
fn a_closed_pipe_ends_the_output_quietly() {
    let rpr = robot_file("rpr");
    let commands: [&[&str]; 4] = [
        &["list"],
        &["eval", &rpr, "--q", "0.1,0.2,0.3"],
        &["generate", &rpr],
        &["simulate", "joint-pd-gravity", "--duration", "0.2"],
    ];
    for args in commands {
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_symdyn"))
            .args(args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("the symdyn binary runs");
        drop(child.stdout.take());
        let out = child.wait_with_output().expect("symdyn ends");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!stderr.contains("panicked"), "symdyn {args:?}:\n{stderr}");
        assert_eq!(out.status.code(), Some(0), "symdyn {args:?}:\n{stderr}");
    }
}
