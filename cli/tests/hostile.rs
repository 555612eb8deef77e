//! Hostile and extreme input at the command line: each ends in the exit
//! status and the one line that name the real cause (issue 15, "Wrong or
//! misleading results" and "CLI details").

mod common;

use common::{eval_entries, eval_quantity, robot_file, scratch, symdyn, symdyn_in};

/// The lines of stderr, without cargo's or clap's blank lines.
fn lines(text: &str) -> Vec<&str> {
    text.lines().filter(|l| !l.trim().is_empty()).collect()
}

#[test]
fn eval_counts_nan_and_overflow_as_disagreement_and_names_them() {
    // q̇1 = 1e200: the velocity products overflow to ±inf and inf − inf = NaN.
    let run = symdyn(&["eval", "rpr", "--q", "0,0,0", "--qd", "1e200,0,0"]);
    assert_eq!(run.code, Some(1), "{}\n{}", run.stdout, run.stderr);
    run.no_panic();
    let err = lines(&run.stderr);
    assert_eq!(err.len(), 1, "{err:?}");
    assert!(
        err[0].contains("not finite") && err[0].contains("inverse_dynamics"),
        "{}",
        err[0]
    );
    let tau = run
        .stdout
        .lines()
        .find(|l| l.starts_with("inverse_dynamics"))
        .expect("the tau section");
    assert!(
        tau.ends_with("max |symbolic - numeric| = inf"),
        "NaN must not compare as equal: {tau}"
    );
    assert!(
        run.stdout.contains("not finite (numeric)"),
        "{}",
        run.stdout
    );
    // The JSON says the same: no number for the difference, the entries listed.
    let run = symdyn(&["eval", "rpr", "--q", "0,0,0", "--qd", "1e200,0,0", "--json"]);
    assert_eq!(run.code, Some(1));
    let json: serde_json::Value = serde_json::from_str(&run.stdout).expect("JSON");
    let tau = &json["quantities"][5];
    assert_eq!(tau["name"], "inverse_dynamics");
    assert!(tau["max_abs_difference"].is_null(), "{tau}");
    assert!(!tau["numeric_not_finite"].as_array().unwrap().is_empty());
    // A finite state still agrees and succeeds.
    symdyn(&["eval", "rpr", "--q", "0,0,0", "--qd", "1,0,0"]).ok();
}

/// A robot kept with a joint that moves no mass (`allow_nonphysical`): its
/// `B` is singular at every `q`, so no forward dynamics exists, but the six
/// quantities `eval` shows do, and it shows them.
#[test]
fn eval_shows_a_robot_whose_forward_dynamics_is_undefined() {
    let dir = scratch("massless-tip");
    let spec = r#"name = "massless_tip"
convention = "standard"
gravity = [0.0, -9.81, 0.0]
allow_nonphysical = true

[[joint]]
name = "q1"
type = "revolute"
theta = 0.0
d = 0.0
a = 0.4
alpha = 0.0
mass = 2.0
com = [-0.2, 0.0, 0.0]
inertia = [0.001, 0.03, 0.03, 0.0, 0.0, 0.0]

[[joint]]
name = "q2"
type = "revolute"
theta = 0.0
d = 0.0
a = 0.3
alpha = 0.0
mass = 0.0
com = [0.0, 0.0, 0.0]
inertia = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
"#;
    std::fs::write(dir.join("tip.toml"), spec).expect("write");
    // The generated code cannot have `forward_dynamics`: `generate` says why.
    let generate = symdyn_in(&dir, &["generate", "tip.toml"]);
    let err = generate.user_error();
    assert!(
        err.contains("forward_dynamics") && err.contains("singular"),
        "{err}"
    );
    let run = symdyn_in(
        &dir,
        &[
            "eval", "tip.toml", "--q", "0.3,0.5", "--qd", "1,2", "--json",
        ],
    );
    let json: serde_json::Value = serde_json::from_str(run.ok()).expect("JSON");
    for side in ["symbolic", "numeric"] {
        // Row-major B: the massless joint's row and column are zero, and
        // the first joint carries the one link: m (a/2)² + I_zz = 0.11.
        let b = eval_entries(&eval_quantity(&json, "mass_matrix"), side);
        assert_eq!(b[1], 0.0, "{side} B12");
        assert_eq!(b[2], 0.0, "{side} B21");
        assert_eq!(b[3], 0.0, "{side} B22");
        assert!((b[0] - 0.11).abs() < 1e-12, "{side} B11 = {}", b[0]);
        // The tip's pose still follows both joints: x = 0.4 c1 + 0.3 c12.
        let pose = eval_entries(&eval_quantity(&json, "fkine"), side);
        let x = 0.4 * 0.3f64.cos() + 0.3 * 0.8f64.cos();
        assert!((pose[3] - x).abs() < 1e-12, "{side} x = {}", pose[3]);
    }
}

/// Two coaxial revolute joints with a massless link between them move the
/// tip link the same way: B's two columns are equal, B is singular at every
/// q, and `generate` names that cause.
#[test]
fn coaxial_joints_with_a_massless_link_between_them() {
    let dir = scratch("coaxial");
    let spec = r#"name = "coaxial"
gravity = [0.0, -9.81, 0.0]

[[joint]]
type = "revolute"
theta = 0.0
d = 0.1
a = 0.0
alpha = 0.0
mass = 0.0
com = [0.0, 0.0, 0.0]
inertia = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]

[[joint]]
type = "revolute"
theta = 0.0
d = 0.0
a = 0.3
alpha = 0.0
mass = 2.0
com = [-0.15, 0.0, 0.0]
box = [0.3, 0.05, 0.05]
"#;
    std::fs::write(dir.join("coaxial.toml"), spec).expect("write");
    let generate = symdyn_in(&dir, &["generate", "coaxial.toml"]);
    let err = generate.user_error();
    assert!(err.contains("coaxial revolute joints"), "{err}");
    let run = symdyn_in(
        &dir,
        &[
            "eval",
            "coaxial.toml",
            "--q",
            "0.3,0.5",
            "--qd",
            "1,2",
            "--json",
        ],
    );
    let json: serde_json::Value = serde_json::from_str(run.ok()).expect("JSON");
    let b = eval_entries(&eval_quantity(&json, "mass_matrix"), "numeric");
    // m (a/2)² + I_zz of the box, in all four entries.
    let inertia = 2.0 * 0.15f64.powi(2) + 2.0 * (0.3f64.powi(2) + 0.05f64.powi(2)) / 12.0;
    for (k, entry) in b.iter().enumerate() {
        assert!(
            (entry - inertia).abs() < 1e-12,
            "B[{k}] = {entry}, not {inertia}"
        );
    }
}

#[test]
fn huge_values_print_in_scientific_form() {
    // q2 = 1e100 m: the state, the pose and (by cancellation) B11 are huge.
    let run = symdyn(&["eval", "rpr", "--q", "0,1e100,0"]);
    let out = run.ok();
    assert!(out.contains("1e100"), "{out}");
    let longest = out
        .split(|c: char| !c.is_ascii_digit())
        .map(str::len)
        .max()
        .unwrap_or(0);
    assert!(longest <= 12, "a {longest}-digit number in:\n{out}");
}

#[test]
fn a_doubled_sign_is_an_error_not_a_plus() {
    for q in ["--1,0,0", "0,-+1,0", "0,0,+-pi"] {
        let run = symdyn(&["eval", "rpr", &format!("--q={q}")]);
        let err = run.user_error();
        assert!(err.contains("more than one sign"), "{q}: {err}");
    }
    // The separate-value form, as the issue typed it.
    let run = symdyn(&["eval", "rpr", "--q", "--1,0,0"]);
    assert!(run.user_error().contains("more than one sign"));
}

#[test]
fn report_out_must_be_a_directory() {
    let dir = scratch("report-out");
    std::fs::write(dir.join("file"), "x").expect("write");
    for out in ["/dev/null", "file"] {
        let run = symdyn_in(&dir, &["report", "--no-scenarios", "--out", out]);
        let err = run.user_error();
        assert!(
            err.contains(out) && err.contains("exists and is not a directory"),
            "{out}: {err}"
        );
    }
}

#[test]
fn a_robot_named_self_blames_the_file_not_the_option() {
    let dir = scratch("self");
    let text = std::fs::read_to_string(robot_file("rpr")).expect("rpr.toml");
    let text = text.replacen("name = \"rpr\"", "name = \"self\"", 1);
    std::fs::write(dir.join("self.toml"), text).expect("write");
    // The type name made from the robot's own name is a valid one
    // (`RobotSelf`), so nothing blames an option the user did not give.
    let run = symdyn_in(&dir, &["generate", "self.toml"]);
    assert!(run.ok().contains("pub struct RobotSelf"), "{}", run.stdout);
    assert!(!run.stderr.contains("--name"), "{}", run.stderr);
    // With --name the option is what is wrong, and a good one fixes it.
    let run = symdyn_in(&dir, &["generate", "self.toml", "--name", "Self"]);
    assert!(run.user_error().contains("--name"));
    let run = symdyn_in(&dir, &["generate", "self.toml", "--name", "Arm"]);
    assert!(run.ok().contains("pub struct Arm"));
}

#[test]
fn every_urdf_reading_command_takes_base_and_tip_links() {
    let dir = scratch("links");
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
    // base → l1 → {l2, l3}: two tips.
    let forked = format!(
        "<robot name=\"forked\">{}{}{}{}{}{}{}</robot>",
        link("base"),
        link("l1"),
        link("l2"),
        link("l3"),
        joint("j1", "base", "l1"),
        joint("j2", "l1", "l2"),
        joint("j3", "l1", "l3")
    );
    std::fs::write(dir.join("forked.urdf"), forked).expect("write");
    let run = symdyn_in(&dir, &["eval", "forked.urdf", "--q", "0.3,0.1"]);
    assert!(run.user_error().contains("--tip-link"));
    let run = symdyn_in(
        &dir,
        &["eval", "forked.urdf", "--q", "0.3,0.1", "--tip-link", "l3"],
    );
    assert!(run.ok().contains("robot forked"));
    // From l1 to l3 the chain is one joint.
    let run = symdyn_in(
        &dir,
        &[
            "eval",
            "forked.urdf",
            "--q",
            "0.3",
            "--base-link",
            "l1",
            "--tip-link",
            "l3",
        ],
    );
    run.ok();
    // A robot without links says so for eval and report alike.
    for args in [
        &["eval", "rpr", "--q", "0,0,0", "--tip-link", "l3"][..],
        &[
            "report",
            "--robot",
            "rpr",
            "--base-link",
            "l1",
            "--out",
            "r",
        ][..],
    ] {
        let run = symdyn_in(&dir, args);
        let err = run.user_error();
        assert!(
            err.contains("only a URDF file has links"),
            "{args:?}: {err}"
        );
    }
}

#[test]
fn a_diverging_simulation_is_one_line_naming_time_joint_and_size() {
    let run = symdyn(&["simulate", "joint-pd-gravity", "--kp", "1e5"]);
    assert_eq!(run.code, Some(1), "{}\n{}", run.stdout, run.stderr);
    run.no_panic();
    let err = lines(&run.stderr);
    assert_eq!(err.len(), 1, "{err:?}");
    assert!(
        err[0].contains("diverged at t = ") && err[0].contains("exceeds the divergence limit"),
        "{}",
        err[0]
    );
    assert!(!err[0].contains("positive definite"), "{}", err[0]);
}

#[test]
fn a_run_beyond_the_memory_bound_streams_every_sample_and_skips_the_check() {
    let dir = scratch("bounded");
    let run = symdyn_in(
        &dir,
        &[
            "simulate",
            "joint-pd-gravity",
            "--duration",
            "2",
            "--rate",
            "1000",
            "--max-samples",
            "500",
            "--csv",
            "run.csv",
        ],
    );
    let out = run.ok();
    assert!(out.contains("2001 samples"), "{out}");
    assert!(
        out.contains("check: not run") && out.contains("--max-samples to 2001"),
        "{out}"
    );
    let csv = std::fs::read_to_string(dir.join("run.csv")).expect("csv");
    assert_eq!(csv.lines().count(), 2002, "header + every sample");
    // Within the bound the same run is checked on its full-rate log.
    let run = symdyn_in(
        &dir,
        &[
            "simulate",
            "joint-pd-gravity",
            "--duration",
            "5",
            "--rate",
            "1000",
        ],
    );
    assert!(run.ok().contains("check passed"), "{}", run.stdout);
    let run = symdyn(&["simulate", "joint-pd-gravity", "--max-samples", "3"]);
    assert!(run.user_error().contains("--max-samples"));
}
