use super::*;

const RPR: &str = include_str!("../../../robots/rpr.toml");

fn toml_error(text: &str) -> (usize, usize, String) {
    match from_str(text) {
        Err(ModelError::Toml {
            line: Some(l),
            column: Some(c),
            message,
        }) => (l, c, message),
        other => panic!("expected a located TOML error, got {other:?}"),
    }
}

#[test]
fn the_study_arm_file_is_the_study_arm() {
    let spec = from_str(RPR).unwrap();
    let mut reference = Spec::study_rpr();
    for (i, j) in reference.joints.iter_mut().enumerate() {
        j.name = Some(format!("q{}", i + 1));
    }
    assert_eq!(spec, reference);
}

#[test]
fn angles() {
    assert_eq!(parse_angle("pi/2").unwrap().pi_fraction(), Some((1, 2)));
    assert_eq!(parse_angle("-pi/2").unwrap().pi_fraction(), Some((-1, 2)));
    assert_eq!(parse_angle("2*pi/3").unwrap().pi_fraction(), Some((2, 3)));
    assert_eq!(parse_angle(" 3pi ").unwrap().pi_fraction(), Some((3, 1)));
    assert_eq!(parse_angle("0.25").unwrap().value(), 0.25);
    for bad in ["pi/0", "tau", "pi/", "x*pi", "pi/2/2", ""] {
        assert!(parse_angle(bad).is_none(), "{bad}");
    }
}

#[test]
fn syntax_error_has_line_and_column() {
    let (line, column, message) = toml_error("name = \"x\"\ngravity = [0.0, 0.0,, -9.81]\n");
    assert_eq!(line, 2);
    assert!(column > 1, "{column}");
    assert!(!message.is_empty());
}

#[test]
fn schema_errors_are_located() {
    let text = RPR.replacen("alpha = \"pi/2\"", "alpha = \"half a turn\"", 1);
    let (line, _, message) = toml_error(&text);
    assert!(
        message.contains("`half a turn` is not an angle"),
        "{message}"
    );
    assert_eq!(
        line,
        1 + RPR
            .lines()
            .position(|l| l.starts_with("alpha = \"pi/2\""))
            .unwrap()
    );

    let text = RPR.replacen(
        "box = [0.05, 0.30, 0.05]",
        "inertia = [0.01, 0.01, 0.01, 0]",
        1,
    );
    let (line, _, message) = toml_error(&text);
    assert!(
        message.contains("six numbers `[ixx, iyy, izz, ixy, ixz, iyz]` or a 3×3 matrix")
            && !message.contains("untagged"),
        "{message}"
    );
    assert_eq!(
        line,
        1 + text
            .lines()
            .position(|l| l.starts_with("inertia = [0.01, 0.01, 0.01, 0]"))
            .unwrap()
    );

    let text = RPR.replacen("type = \"prismatic\"", "type = \"helical\"", 1);
    let (_, _, message) = toml_error(&text);
    assert!(
        message.contains("joint 2: `type` is \"helical\""),
        "{message}"
    );

    let text = RPR.replacen("type = \"prismatic\"\n", "", 1);
    let (_, _, message) = toml_error(&text);
    assert!(
        message.contains("joint 2: the joint variable is missing"),
        "{message}"
    );

    let text = RPR.replacen(
        "mass = 2.16",
        "mass = 2.16\ninertia = [1, 1, 1, 0, 0, 0]",
        1,
    );
    let (_, _, message) = toml_error(&text);
    assert!(message.contains("both `inertia` and `box`"), "{message}");

    let text = RPR.replacen("mass = 2.16", "", 1);
    let (_, _, message) = toml_error(&text);
    assert!(
        message.contains("link 2 has no `mass`: every link gives mass, com and inertia"),
        "{message}"
    );

    let text = RPR.replacen("box = [0.05, 0.30, 0.05]", "", 1);
    let (_, _, message) = toml_error(&text);
    assert!(message.contains("link 2 has no `inertia`"), "{message}");

    let text = RPR.replacen("mass = 2.16", "masss = 2.16", 1);
    let (_, _, message) = toml_error(&text);
    assert!(message.contains("masss"), "{message}");

    let text = RPR.replacen("convention = \"standard\"", "convention = \"craig-ish\"", 1);
    let (line, _, message) = toml_error(&text);
    assert_eq!(
        line,
        1 + RPR
            .lines()
            .position(|l| l.starts_with("convention"))
            .unwrap()
    );
    assert!(
        message.contains("unknown convention `craig-ish`: write `standard`"),
        "{message}"
    );
    // The derive refuses `craig`; so does the file.
    let text = RPR.replacen("convention = \"standard\"", "convention = \"craig\"", 1);
    let (_, _, message) = toml_error(&text);
    assert!(message.contains("unknown convention `craig`"), "{message}");

    let text = RPR.replacen("translation = [0.0, 0.0, 0.15]", "translation = [0.0, 0.0, 0.15]\nrpy = [0, 0, 0]\nrotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]", 1);
    let (_, _, message) = toml_error(&text);
    assert!(message.contains("both `rotation` and `rpy`"), "{message}");
}

#[test]
fn every_dh_parameter_and_the_com_are_required() {
    let without = |key: &str| -> String {
        let lines: Vec<&str> = RPR.lines().collect();
        let first_joint = lines.iter().position(|l| *l == "[[joint]]").unwrap();
        let drop = first_joint
            + lines[first_joint..]
                .iter()
                .position(|l| l.starts_with(&format!("{key} =")))
                .unwrap();
        lines
            .iter()
            .enumerate()
            .filter(|(i, _)| *i != drop)
            .map(|(_, l)| format!("{l}\n"))
            .collect()
    };
    for key in ["theta", "d", "a", "alpha"] {
        let (_, _, message) = toml_error(&without(key));
        assert!(
            message.contains(&format!(
                "joint 1 has no `{key}`: every joint gives theta, d, a and alpha"
            )),
            "{key}: {message}"
        );
    }
    let (_, _, message) = toml_error(&without("com"));
    assert!(message.contains("link 1 has no `com`"), "{message}");
}

#[test]
fn box_sizes_are_positive() {
    for bad in [
        "[-0.05, 0.30, 0.05]",
        "[0.05, 0.0, 0.05]",
        "[0.05, 1e200, 0.05]",
    ] {
        let text = RPR.replacen("box = [0.05, 0.30, 0.05]", &format!("box = {bad}"), 1);
        let (_, _, message) = toml_error(&text);
        assert!(message.contains("`box`: the box"), "{bad}: {message}");
    }
}

#[test]
fn validation_errors_point_at_the_field_line() {
    let text = RPR.replacen("mass = 2.16", "mass = -2.16", 1);
    let (line, column, message) = toml_error(&text);
    assert_eq!(
        line,
        1 + text
            .lines()
            .position(|l| l.starts_with("mass = -2.16"))
            .unwrap()
    );
    assert_eq!(column, 1);
    assert!(
        message.contains("link 2 `mass`: must be a finite number > 0"),
        "{message}"
    );
    // A base or tool field's error is at its line, not the table's header.
    let text = RPR.replacen(
        "[base]\n",
        "[base]\n# a reflection\nrotation = [[1, 0, 0], [0, 1, 0], [0, 0, -1]]\n",
        1,
    );
    let (line, _, message) = toml_error(&text);
    assert!(message.contains("rotation"), "{message}");
    assert_eq!(
        line,
        1 + text
            .lines()
            .position(|l| l.starts_with("rotation = [[1, 0, 0]"))
            .unwrap()
    );
}

#[test]
fn optional_tables_and_rpy() {
    let text = format!(
            "{RPR}\n",
        )
        .replacen(
            "[base]\n",
            "allow_nonphysical = false\n[tool]\nrpy = [0.0, \"pi/2\", 0.0]\n[base]\n",
            1,
        )
        .replacen(
            "mass = 2.41",
            "limits = { position = [-1, 1], velocity = 2, effort = 3 }\ndrive = { armature = 0.5, coulomb = [0.1, -0.2] }\nmass = 2.41",
            1,
        );
    let spec = from_str(&text).unwrap();
    assert!((spec.tool.rotation[0][2] - 1.0).abs() < 1e-15);
    assert_eq!(spec.joints[2].limits.position, Some([-1.0, 1.0]));
    assert_eq!(spec.joints[2].drive.coulomb, [0.1, -0.2]);
    assert_eq!(spec.joints[2].drive.viscous, 0.0);
}
