//! The TOML and URDF readers never panic: arbitrary bytes and mutations of
//! valid files (truncated, lines deleted or duplicated, numbers replaced by
//! strings, NaN, huge values, names swapped) give `Ok` or an `Err` with a
//! one-paragraph message, each within a time bound. 10 500 cases run in CI;
//! the `#[ignore]`d `long_*` tests run 1 000 000 (README, "Fuzzing").

use proptest::prelude::*;
use std::path::PathBuf;
use std::time::{Duration, Instant};
use symdyn_model::{toml_spec, urdf};

fn robot_files() -> Vec<String> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../robots");
    ["rpr", "puma560", "stanford", "panda", "pendulum"]
        .iter()
        .map(|stem| std::fs::read_to_string(dir.join(format!("{stem}.toml"))).unwrap())
        .collect()
}

const URDF: &str = r#"<robot name="two"><link name="base"/>
<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.3" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="5" velocity="2"/><dynamics damping="0.1" friction="0.2"/></joint>
<link name="l1"><inertial><origin xyz="0.1 0 0" rpy="0 0.2 0"/><mass value="1.5"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
<joint name="j2" type="prismatic"><parent link="l1"/><child link="l2"/><origin xyz="0.2 0 0" rpy="1.5707963 0 0"/><axis xyz="0 1 0"/><limit lower="0" upper="0.5" effort="5" velocity="2"/></joint>
<link name="l2"><inertial><origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.001"/></inertial></link>
<joint name="f" type="fixed"><parent link="l2"/><child link="tip"/><origin xyz="0 0 0.2" rpy="0 0 0"/></joint>
<link name="tip"><inertial><mass value="0.1"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
</robot>"#;

#[derive(Clone, Debug)]
enum Mutation {
    Truncate(usize),
    DeleteLine(usize),
    DuplicateLine(usize),
    Rename(usize, &'static str),
    ReplaceNumber(usize, &'static str),
    Byte(usize, u8),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        any::<usize>().prop_map(Mutation::Truncate),
        any::<usize>().prop_map(Mutation::DeleteLine),
        any::<usize>().prop_map(Mutation::DuplicateLine),
        (
            any::<usize>(),
            prop::sample::select(vec!["base", "tip", "l1", "l2", "j1", "", "fn", "a b"])
        )
            .prop_map(|(i, s)| Mutation::Rename(i, s)),
        (
            any::<usize>(),
            prop::sample::select(vec![
                "\"x\"", "nan", "inf", "-inf", "1e308", "-1e308", "1e400", "0", "-0.0", "\"pi/0\"",
                "[]", "{}", "\"-1.5\""
            ])
        )
            .prop_map(|(i, s)| Mutation::ReplaceNumber(i, s)),
        (any::<usize>(), any::<u8>()).prop_map(|(i, b)| Mutation::Byte(i, b)),
    ]
}

fn apply(text: &str, m: &Mutation) -> String {
    match *m {
        Mutation::Truncate(i) => {
            let mut end = i % (text.len() + 1);
            while !text.is_char_boundary(end) {
                end -= 1;
            }
            text[..end].to_string()
        }
        Mutation::DeleteLine(i) => {
            let lines: Vec<&str> = text.lines().collect();
            let k = i % lines.len().max(1);
            lines
                .iter()
                .enumerate()
                .filter(|(j, _)| *j != k)
                .map(|(_, l)| *l)
                .collect::<Vec<_>>()
                .join("\n")
        }
        Mutation::DuplicateLine(i) => {
            let lines: Vec<&str> = text.lines().collect();
            let k = i % lines.len().max(1);
            let mut out: Vec<&str> = lines.clone();
            if let Some(line) = lines.get(k) {
                out.insert(k, line);
            }
            out.join("\n")
        }
        Mutation::Rename(i, to) => {
            // Replace the i-th quoted string: a name, a type, a link reference.
            let quotes: Vec<usize> = text.match_indices('"').map(|(k, _)| k).collect();
            if quotes.len() < 2 {
                return text.to_string();
            }
            let pair = (i % (quotes.len() / 2)) * 2;
            let (start, end) = (quotes[pair] + 1, quotes[pair + 1]);
            format!("{}{}{}", &text[..start], to, &text[end..])
        }
        Mutation::ReplaceNumber(i, with) => {
            let starts: Vec<usize> = text
                .char_indices()
                .filter(|&(k, c)| {
                    c.is_ascii_digit()
                        && (k == 0
                            || !text.as_bytes()[k - 1].is_ascii_alphanumeric()
                                && text.as_bytes()[k - 1] != b'.')
                })
                .map(|(k, _)| k)
                .collect();
            if starts.is_empty() {
                return text.to_string();
            }
            let start = starts[i % starts.len()];
            let end = text[start..]
                .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == 'e' || c == '-'))
                .map_or(text.len(), |e| start + e);
            format!("{}{}{}", &text[..start], with, &text[end..])
        }
        Mutation::Byte(i, b) => {
            let mut bytes = text.as_bytes().to_vec();
            if !bytes.is_empty() {
                let k = i % bytes.len();
                bytes[k] = b;
            }
            String::from_utf8_lossy(&bytes).into_owned()
        }
    }
}

/// Per-case bound on a debug build; a case takes well under a millisecond.
const TIME_BOUND: Duration = Duration::from_secs(2);

/// A clear rejection: one non-empty paragraph.
fn clear(message: &str) {
    assert!(!message.trim().is_empty(), "empty error message");
    assert!(!message.contains("\n\n"), "not one paragraph: {message}");
}

fn timed(what: &str, f: impl FnOnce()) {
    let start = Instant::now();
    f();
    let took = start.elapsed();
    assert!(took < TIME_BOUND, "{what} took {took:?}");
}

fn toml_outcome(text: &str) {
    timed("TOML", || {
        if let Err(e) = toml_spec::from_str(text) {
            clear(&e.to_string());
        }
    });
}

fn urdf_outcome(text: &str) {
    timed("URDF", || {
        for tip in ["tip", "l2"] {
            let mut options = urdf::Options::new("base", tip);
            options.locks.push(("j2".into(), 0.1));
            for result in [
                urdf::from_str(text, "base", tip),
                urdf::read(text, &options),
            ] {
                if let Err(e) = result {
                    clear(&e.to_string());
                }
            }
        }
    });
}

fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        ..ProptestConfig::default()
    }
}

fn toml_case(file: usize, mutations: &[Mutation]) {
    let files = robot_files();
    let text = mutations
        .iter()
        .fold(files[file].clone(), |t, m| apply(&t, m));
    toml_outcome(&text);
}

fn urdf_case(mutations: &[Mutation]) {
    let text = mutations.iter().fold(URDF.to_string(), |t, m| apply(&t, m));
    urdf_outcome(&text);
}

fn bytes_case(bytes: &[u8]) {
    let text = String::from_utf8_lossy(bytes);
    toml_outcome(&text);
    urdf_outcome(&text);
}

proptest! {
    #![proptest_config(config(4000))]
    #[test]
    fn toml_mutations(file in 0usize..5, mutations in prop::collection::vec(mutation(), 1..4)) {
        toml_case(file, &mutations);
    }
}

proptest! {
    #![proptest_config(config(4000))]
    #[test]
    fn urdf_mutations(mutations in prop::collection::vec(mutation(), 1..4)) {
        urdf_case(&mutations);
    }
}

proptest! {
    #![proptest_config(config(2500))]
    #[test]
    fn arbitrary_bytes(bytes in prop::collection::vec(any::<u8>(), 0..400)) {
        bytes_case(&bytes);
    }
}

proptest! {
    #![proptest_config(config(400_000))]
    #[test]
    #[ignore = "long run: cargo test -p symdyn-model --release --test readers_never_panic -- --ignored"]
    fn long_toml_mutations(file in 0usize..5, mutations in prop::collection::vec(mutation(), 1..6)) {
        toml_case(file, &mutations);
    }
}

proptest! {
    #![proptest_config(config(400_000))]
    #[test]
    #[ignore = "long run: cargo test -p symdyn-model --release --test readers_never_panic -- --ignored"]
    fn long_urdf_mutations(mutations in prop::collection::vec(mutation(), 1..6)) {
        urdf_case(&mutations);
    }
}

proptest! {
    #![proptest_config(config(200_000))]
    #[test]
    #[ignore = "long run: cargo test -p symdyn-model --release --test readers_never_panic -- --ignored"]
    fn long_arbitrary_bytes(bytes in prop::collection::vec(any::<u8>(), 0..2000)) {
        bytes_case(&bytes);
    }
}

#[test]
fn the_unmutated_files_read() {
    for text in robot_files() {
        toml_spec::from_str(&text).unwrap();
    }
    let spec = urdf::from_str(URDF, "base", "tip").unwrap();
    assert_eq!(spec.dof(), 2);
    assert_eq!(spec.joints[0].drive.coulomb, [0.2, -0.2]);
    assert_eq!(spec.tool.translation, [0.0, 0.0, 0.2]);
}
