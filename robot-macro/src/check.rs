//! Stage 2: the meaning of the attributes. Turns the syntax of `parse.rs`
//! into a [`Spec`] plus codegen options, every error at the span of the
//! attribute or value it is about, all errors collected. The `#[dh]` and
//! `#[inertial]` rows are read in `rows.rs`.

use crate::constant::{self, ValueError};
use crate::errors::Errors;
use crate::parse::{self, Attr, Entry, EntryValue, Input, Value, ValueKind};
use crate::spans::Spans;
use crate::symbol::{DERIVATIVES, REGRESSOR, ROBOT_KEYS, RobotKey, Symbol, names};
use crate::transform;
use proc_macro2::Span;
use std::path::PathBuf;
use symdyn_codegen::Options;
use symdyn_model::{Convention, Spec, schema};

/// The checked derive: a spec (not yet validated), options and the spans
/// validation errors map back to.
pub struct Checked {
    /// The robot.
    pub spec: Spec,
    /// What to emit.
    pub options: Options,
    /// Where each part of the spec was written.
    pub spans: Spans,
    /// Files read at compile time (the build reruns when they change).
    pub files: Vec<PathBuf>,
}

/// A failed check: the errors, and the robot's joint count when it is known
/// (for the stub that keeps the errors from cascading).
pub struct Failed {
    /// Every error found.
    pub error: syn::Error,
    /// The number of joints, when the rows or the file gave it.
    pub dof: Option<usize>,
}

/// Where a spec comes from.
enum Source {
    /// `#[dh]` and `#[inertial]` rows.
    Rows,
    /// `spec = "…"` (TOML).
    Toml(PathBuf, Span),
    /// `urdf = "…"`.
    Urdf(PathBuf, Span),
}

/// The `urdf` robot's chain ends and locks as written.
#[derive(Default)]
pub struct UrdfKeys {
    /// `base_link = "…"`.
    pub base_link: Option<(String, Span)>,
    /// `tip_link = "…"`.
    pub tip_link: Option<(String, Span)>,
    /// `lock(joint = value, …)`, each with its name's span.
    pub locks: Vec<(String, f64, Span)>,
    /// The span of the `lock(…)` list.
    pub lock_span: Option<Span>,
}

/// Interprets the attributes.
pub fn check(input: &Input) -> Result<Checked, Failed> {
    let mut errors = Errors::default();
    let mut spec = Spec::new(input.ident.to_string().to_lowercase());
    let mut options = Options::new(input.ident.to_string());
    let mut spans = Spans::new(input.ident.span());
    let mut source = Source::Rows;
    let mut files = Vec::new();
    let mut urdf_keys = UrdfKeys::default();
    let mut explicit: Vec<RobotKey> = Vec::new();
    // `keys` catches a key doubled within one attribute; a key given again
    // in a later `#[robot(…)]` would silently override the first.
    let mut given: Vec<Symbol> = Vec::new();
    for attr in &input.robot {
        for (key, symbol, entry) in keys(attr, ROBOT_KEYS, "robot", &mut errors) {
            if given.contains(&symbol) {
                errors.push(
                    entry.key.span(),
                    format!(
                        "duplicate key `{symbol}`: an earlier #[robot(…)] attribute gives it; give each key once"
                    ),
                );
                continue;
            }
            given.push(symbol);
            let span = entry.value_span();
            spans.robot.insert(symbol.as_str(), span);
            let result = match key {
                RobotKey::Name => string(entry).map(|s| spec.name = s),
                RobotKey::Convention => convention(entry).map(|c| spec.convention = c),
                RobotKey::Gravity => value(entry)
                    .and_then(|v| constant::numbers::<3>(v, "a gravity vector"))
                    .map(|g| spec.gravity = g),
                RobotKey::Base => value(entry)
                    .and_then(transform::transform)
                    .map(|t| spec.base = t),
                RobotKey::Tool => value(entry)
                    .and_then(transform::transform)
                    .map(|t| spec.tool = t),
                RobotKey::AllowNonphysical => flag(entry).map(|()| spec.allow_nonphysical = true),
                RobotKey::Skip => skip(entry, &mut options),
                RobotKey::Spec | RobotKey::Urdf => string(entry).and_then(|s| {
                    let new = if key == RobotKey::Spec {
                        Source::Toml(s.into(), span)
                    } else {
                        Source::Urdf(s.into(), span)
                    };
                    match source {
                        Source::Rows => {
                            source = new;
                            Ok(())
                        }
                        _ => Err(ValueError {
                            span: entry.key.span(),
                            message: "a robot comes from one file: give `spec = \"….toml\"` or `urdf = \"….urdf\"`, not both".into(),
                        }),
                    }
                }),
                RobotKey::BaseLink => {
                    string(entry).map(|s| urdf_keys.base_link = Some((s, span)))
                }
                RobotKey::TipLink => string(entry).map(|s| urdf_keys.tip_link = Some((s, span))),
                RobotKey::Lock => locks(entry, &mut urdf_keys),
            };
            if let Err(e) = result {
                errors.push(e.span, e.message);
            }
            if matches!(
                key,
                RobotKey::Name
                    | RobotKey::Convention
                    | RobotKey::Gravity
                    | RobotKey::Base
                    | RobotKey::Tool
                    | RobotKey::AllowNonphysical
            ) {
                explicit.push(key);
            }
        }
    }
    if !matches!(source, Source::Urdf(..)) {
        let ends = [
            ("base_link", urdf_keys.base_link.as_ref().map(|b| b.1)),
            ("tip_link", urdf_keys.tip_link.as_ref().map(|t| t.1)),
            ("lock", urdf_keys.lock_span),
        ];
        for (name, span) in ends {
            if let Some(span) = span {
                errors.push(span, format!("`{name}` only applies with `urdf = \"…\"`"));
            }
        }
    }

    let mut dof = None;
    match source {
        Source::Rows => {
            crate::rows::rows(input, &mut spec, &mut spans, &mut errors);
            dof = Some(input.dh.len()).filter(|n| *n > 0);
        }
        Source::Toml(_, span) | Source::Urdf(_, span)
            if !input.dh.is_empty() || !input.link.is_empty() =>
        {
            let row = input
                .dh
                .first()
                .or(input.link.first())
                .map_or(span, |a| a.span);
            errors.push(row, "a robot comes either from `#[dh]`/`#[inertial]` rows or from a file, not both: remove these rows or the `spec`/`urdf` key");
        }
        Source::Toml(path, span) => match crate::file::load_toml(&path, span) {
            Ok((loaded, file)) => {
                files.push(file);
                dof = Some(loaded.dof());
                overlay(&mut spec, loaded, &explicit);
                spans.set_file(span);
            }
            Err(e) => errors.push_error(e),
        },
        Source::Urdf(path, span) => match crate::file::load_urdf(&path, span, &urdf_keys) {
            Ok((loaded, file)) => {
                files.push(file);
                dof = Some(loaded.dof());
                overlay(&mut spec, loaded, &explicit);
                spans.set_file(span);
            }
            Err(e) => errors.push_error(e),
        },
    }
    errors
        .finish(Checked {
            spec,
            options,
            spans,
            files,
        })
        .map_err(|error| Failed { error, dof })
}

/// A file's spec with the robot-level keys the attribute gave explicitly.
fn overlay(spec: &mut Spec, loaded: Spec, explicit: &[RobotKey]) {
    let attrs = std::mem::replace(spec, loaded);
    for key in explicit {
        match key {
            RobotKey::Name => spec.name = attrs.name.clone(),
            RobotKey::Convention => spec.convention = attrs.convention,
            RobotKey::Gravity => spec.gravity = attrs.gravity,
            RobotKey::Base => spec.base = attrs.base,
            RobotKey::Tool => spec.tool = attrs.tool,
            RobotKey::AllowNonphysical => spec.allow_nonphysical = true,
            _ => {}
        }
    }
}

/// The entries of an attribute with a known key, each key once, with what
/// the key sets; unknown and duplicate keys are reported.
pub fn keys<'a, K: Copy>(
    attr: &'a Attr,
    table: &[(Symbol, K)],
    what: &str,
    errors: &mut Errors,
) -> Vec<(K, Symbol, &'a Entry)> {
    keys_checked(attr, table, what, errors).0
}

/// [`keys`], and whether every key was known (a row with a misspelt key is
/// not also told that the key it meant is missing).
pub fn keys_checked<'a, K: Copy>(
    attr: &'a Attr,
    table: &[(Symbol, K)],
    what: &str,
    errors: &mut Errors,
) -> (Vec<(K, Symbol, &'a Entry)>, bool) {
    let mut all_known = true;
    let mut seen: Vec<Symbol> = Vec::new();
    let mut out = Vec::new();
    let known = names(table);
    for entry in &attr.entries {
        match table.iter().find(|(symbol, _)| entry.key == *symbol) {
            None => {
                all_known = false;
                let key = entry.key.to_string();
                let hint = closest(&key, &known)
                    .map_or(String::new(), |k| format!("; did you mean `{k}`?"));
                errors.push(
                    entry.key.span(),
                    format!(
                        "unknown key `{key}` in #[{what}(…)]: expected one of {}{hint}",
                        list(&known)
                    ),
                );
            }
            Some((symbol, _)) if seen.contains(symbol) => errors.push(
                entry.key.span(),
                format!("duplicate key `{symbol}` in #[{what}(…)]: give each key once"),
            ),
            Some((symbol, key)) => {
                seen.push(*symbol);
                out.push((*key, *symbol, entry));
            }
        }
    }
    (out, all_known)
}

fn list(keys: &[&str]) -> String {
    keys.iter()
        .map(|k| format!("`{k}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The known key nearest to a misspelt one (edit distance at most 2).
fn closest<'k>(key: &str, known: &[&'k str]) -> Option<&'k str> {
    fn distance(a: &str, b: &str) -> usize {
        let b: Vec<char> = b.chars().collect();
        let mut row: Vec<usize> = (0..=b.len()).collect();
        for (i, ca) in a.chars().enumerate() {
            let mut prev = row[0];
            row[0] = i + 1;
            for (j, cb) in b.iter().enumerate() {
                let sub = prev + usize::from(ca != *cb);
                prev = row[j + 1];
                row[j + 1] = sub.min(row[j] + 1).min(prev + 1);
            }
        }
        row[b.len()]
    }
    known
        .iter()
        .map(|k| (distance(key, k), *k))
        .filter(|(d, _)| *d <= 2)
        .min()
        .map(|(_, k)| k)
}

/// The value of `key = value`.
pub fn value(entry: &Entry) -> Result<&Value, ValueError> {
    match &entry.value {
        EntryValue::Value(v) => Ok(v),
        _ => Err(ValueError {
            span: entry.key.span(),
            message: format!("`{}` needs a value: write `{} = …`", entry.key, entry.key),
        }),
    }
}

/// The string of `key = "…"`.
pub fn string(entry: &Entry) -> Result<String, ValueError> {
    let v = value(entry)?;
    match &v.kind {
        ValueKind::Str(s) => Ok(s.clone()),
        _ => Err(ValueError {
            span: v.span,
            message: format!(
                "`{}` takes a string: write `{} = \"…\"`",
                entry.key, entry.key
            ),
        }),
    }
}

fn flag(entry: &Entry) -> Result<(), ValueError> {
    match entry.value {
        EntryValue::Flag => Ok(()),
        _ => Err(ValueError {
            span: entry.value_span(),
            message: format!("`{}` is a flag: write it alone, without a value", entry.key),
        }),
    }
}

fn convention(entry: &Entry) -> Result<Convention, ValueError> {
    let v = value(entry)?;
    let name = match &v.kind {
        ValueKind::Ident(i) => i.to_string(),
        ValueKind::Str(s) => s.clone(),
        _ => String::from("(not a name)"),
    };
    schema::convention(&name).map_err(|message| ValueError {
        span: v.span,
        message,
    })
}

fn syntax(e: syn::Error) -> ValueError {
    ValueError {
        span: e.span(),
        message: e.to_string(),
    }
}

fn skip(entry: &Entry, options: &mut Options) -> Result<(), ValueError> {
    let EntryValue::List(tokens, span) = &entry.value else {
        return Err(ValueError {
            span: entry.value_span(),
            message: "write `skip(regressor)`, `skip(derivatives)` or both".into(),
        });
    };
    let items = parse::list_values(tokens).map_err(syntax)?;
    if items.is_empty() {
        return Err(ValueError {
            span: *span,
            message: "`skip()` lists what not to emit: `skip(regressor, derivatives)`".into(),
        });
    }
    for item in items {
        match &item.kind {
            ValueKind::Ident(i) if *i == REGRESSOR => options.regressor = false,
            ValueKind::Ident(i) if *i == DERIVATIVES => options.derivatives = false,
            _ => {
                return Err(ValueError {
                    span: item.span,
                    message: "only `regressor` and `derivatives` can be skipped (everything else is part of `RobotModel`)"
                        .into(),
                });
            }
        }
    }
    Ok(())
}

fn locks(entry: &Entry, keys: &mut UrdfKeys) -> Result<(), ValueError> {
    let EntryValue::List(tokens, span) = &entry.value else {
        return Err(ValueError {
            span: entry.value_span(),
            message: "write `lock(joint_name = value, …)`: the positions (rad or m) of joints off the chain".into(),
        });
    };
    keys.lock_span = Some(*span);
    for item in parse::assignments(tokens).map_err(syntax)? {
        let value = constant::number(&item.value)?;
        if let Some((_, _, first)) = keys.locks.iter().find(|(n, _, _)| *n == item.name) {
            let _ = first;
            return Err(ValueError {
                span: item.name_span,
                message: format!("joint `{}` is locked twice: give one value", item.name),
            });
        }
        keys.locks.push((item.name, value, item.name_span));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use symdyn_model::{BodyAxis, Geometry, JointKind, Link};

    fn checked(input: syn::DeriveInput) -> Result<Checked, syn::Error> {
        check(&crate::parse::parse(&input)?).map_err(|f| f.error)
    }

    fn messages(e: syn::Error) -> Vec<String> {
        e.into_iter().map(|e| e.to_string()).collect()
    }

    #[test]
    fn the_study_arm_reads_like_its_dh_table() {
        let c = checked(syn::parse_quote! {
            #[robot(base = translate(0, 0, 0.15), gravity = [0, 0, -9.81])]
            #[dh(theta = q1,        d = 0,         a = 0.40, alpha = 0)]
            #[dh(theta = 0,         d = 0.30 + q2, a = 0,    alpha = PI/2)]
            #[dh(theta = PI/2 + q3, d = 0,         a = 0.24, alpha = 0)]
            #[inertial(mass = 3.5186, com = [-0.20, 0, 0], inertia = box(0.40, 0.05, 0.05))]
            #[inertial(mass = 2.16,   com = [0, -0.15, 0], inertia = box(0.05, 0.30, 0.05))]
            #[inertial(mass = 2.41,   com = [-0.12, 0, 0], inertia = box(0.24, 0.05, 0.05))]
            pub struct Rpr;
        })
        .unwrap_or_else(|e| panic!("{:?}", messages(e)));
        let mut spec = c.spec;
        let names: Vec<_> = spec.joints.iter_mut().map(|j| j.name.take()).collect();
        assert_eq!(
            names,
            [Some("q1".into()), Some("q2".into()), Some("q3".into())]
        );
        assert_eq!(spec, Spec::study_rpr());
        assert!(c.options.regressor);
        assert!(c.options.derivatives);
    }

    #[test]
    fn both_outputs_can_be_skipped() {
        let c = checked(syn::parse_quote! {
            #[robot(skip(regressor, derivatives))]
            #[dh(theta = q1, d = 0, a = 0.4, alpha = 0)]
            #[inertial(mass = 1.0, com = [-0.2, 0, 0], inertia = box(0.4, 0.05, 0.05))]
            struct One;
        })
        .unwrap_or_else(|e| panic!("{:?}", messages(e)));
        assert!(!c.options.regressor && !c.options.derivatives);
    }

    #[test]
    fn every_mistake_is_reported_at_once() {
        let e = checked(syn::parse_quote! {
            #[robot(convention = craig, skip(coriolis))]
            #[dh(theta = q1, d = 0, a = 0.4, alfa = 0)]
            #[dh(theta = 0, d = 0, a = "long", alpha = 0, a = 1)]
            #[inertial(mass = 1.0, com = [0, 0], inertia = box(0.4, 0.05, 0.05))]
            struct Arm;
        })
        .err()
        .unwrap();
        let m = messages(e);
        let has = |s: &str| m.iter().any(|x| x.contains(s));
        assert!(has("unknown convention `craig`"), "{m:?}");
        assert!(
            has("only `regressor` and `derivatives` can be skipped"),
            "{m:?}"
        );
        assert!(
            has("unknown key `alfa`") && has("did you mean `alpha`"),
            "{m:?}"
        );
        assert!(has("duplicate key `a`"), "{m:?}");
        assert!(has("expected a number, found the string"), "{m:?}");
        assert!(has("3 numbers, found 2"), "{m:?}");
        assert!(has("joint 2 has no `#[inertial]` row"), "{m:?}");
    }

    #[test]
    fn a_robot_key_given_in_two_attributes_is_a_duplicate() {
        let e = checked(syn::parse_quote! {
            #[robot(gravity = [0, 0, -9.81], name = "first")]
            #[robot(gravity = [0, 0, 0], skip(regressor))]
            #[dh(theta = q1, d = 0, a = 0.4, alpha = 0)]
            #[inertial(mass = 1.0, com = [-0.2, 0, 0], inertia = box(0.4, 0.05, 0.05))]
            struct Arm;
        })
        .err()
        .unwrap();
        let m = messages(e);
        assert_eq!(m.len(), 1, "{m:?}");
        assert!(
            m[0].contains("duplicate key `gravity`: an earlier #[robot(…)] attribute gives it"),
            "{m:?}"
        );
    }

    #[test]
    fn joint_variables_are_one_per_row_and_unique() {
        let e = checked(syn::parse_quote! {
            #[dh(theta = q1, d = q2, a = 0, alpha = 0)]
            #[dh(theta = q3, d = 0, a = q3, alpha = 0)]
            #[dh(theta = q4 + q4, d = 0, a = 0, alpha = 0)]
            #[dh(theta = 0, d = 0, a = 0, alpha = 0)]
            #[dh(theta = q5, d = 0, a = 0, alpha = 0)]
            #[dh(theta = q5, d = 0, a = 0, alpha = 0)]
            #[inertial(mass = 1, com = [0, 0, 0], inertia = sphere(0.1))]
            #[inertial(mass = 1, com = [0, 0, 0], inertia = sphere(0.1))]
            #[inertial(mass = 1, com = [0, 0, 0], inertia = sphere(0.1))]
            #[inertial(mass = 1, com = [0, 0, 0], inertia = sphere(0.1))]
            #[inertial(mass = 1, com = [0, 0, 0], inertia = sphere(0.1))]
            #[inertial(mass = 1, com = [0, 0, 0], inertia = sphere(0.1))]
            struct Arm;
        })
        .err()
        .unwrap();
        let m = messages(e);
        assert_eq!(m.len(), 5, "{m:?}");
        assert!(
            m[0].contains("DH row 1 has more than one joint variable"),
            "{m:?}"
        );
        assert!(
            m[1].contains("`q3` appears more than once in DH row 2"),
            "{m:?}"
        );
        assert!(
            m[2].contains("`q4` appears more than once in DH row 3"),
            "{m:?}"
        );
        assert!(m[3].contains("DH row 4 has no joint variable"), "{m:?}");
        assert!(m[4].contains("`q5` is already used by DH row 5"), "{m:?}");
    }

    #[test]
    fn modified_convention_shapes_and_drives_are_read() {
        let c = checked(syn::parse_quote! {
            #[robot(convention = modified, tool = translate(0, 0, 0.1) * rot_z(-PI/4), name = "two", skip(regressor))]
            #[dh(theta = q1, d = 0.3, a = 0, alpha = 0, name = "shoulder", limits = [-1, 1], armature = 0.5, viscous = 0.1, coulomb = [0.2, -0.3])]
            #[dh(theta = 0, d = q2, a = 0.1, alpha = -PI/2)]
            #[inertial(mass = 1, com = [0, 0, 0.1], inertia = cylinder(0.05, 0.3, z))]
            #[inertial(mass = 2, com = [0, 0, 0], inertia = [0.1, 0.2, 0.25, 0.01, 0, 0])]
            struct Two;
        })
        .unwrap_or_else(|e| panic!("{:?}", messages(e)));
        let s = &c.spec;
        assert_eq!(s.name, "two");
        assert_eq!(s.convention, Convention::Modified);
        assert!(!c.options.regressor);
        assert!(c.options.derivatives);
        assert_eq!(s.joints[0].name.as_deref(), Some("shoulder"));
        assert_eq!(s.joints[0].limits.position, Some([-1.0, 1.0]));
        assert_eq!(s.joints[0].drive.coulomb, [0.2, -0.3]);
        assert_eq!(s.joints[1].kind, JointKind::Prismatic);
        assert_eq!(
            s.joints[0].link,
            Link::cylinder(1.0, [0.0, 0.0, 0.1], 0.05, 0.3, BodyAxis::Z)
        );
        let Geometry::Dh { alpha, .. } = s.joints[1].geometry else {
            panic!()
        };
        assert_eq!(alpha.pi_fraction(), Some((-1, 2)));
        assert!((s.tool.rotation[0][0] - 0.5f64.sqrt()).abs() < 1e-15);
    }
}
