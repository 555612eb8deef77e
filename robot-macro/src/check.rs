//! Stage 2: the meaning of the attributes. Turns the syntax of `parse.rs`
//! into a [`Spec`] plus codegen options, every error at the span of the
//! attribute or value it is about, all errors collected.

use crate::constant::{self, Affine, Const, ValueError};
use crate::errors::Errors;
use crate::parse::{Attr, Entry, EntryValue, Input, Value, ValueKind};
use crate::spans::{Spans, field_of_key};
use crate::transform;
use proc_macro2::Span;
use std::collections::BTreeMap;
use std::path::PathBuf;
use symdyn_codegen::Options;
use symdyn_model::{Angle, BodyAxis, Convention, Geometry, Joint, JointKind, Link, Spec};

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

/// Where a spec comes from.
enum Source {
    /// `#[dh]` and `#[inertial]` rows.
    Rows,
    /// `spec = "…"` (TOML).
    Toml(PathBuf, Span),
    /// `urdf = "…"` with its chain ends.
    Urdf {
        path: PathBuf,
        span: Span,
        base_link: Option<(String, Span)>,
        tip_link: Option<(String, Span)>,
    },
}

/// Interprets the attributes.
pub fn check(input: &Input) -> Result<Checked, syn::Error> {
    let mut errors = Errors::default();
    let mut spec = Spec::new(input.ident.to_string().to_lowercase());
    let mut options = Options::new(input.ident.to_string());
    let mut spans = Spans::new(input.ident.span());
    let mut source = Source::Rows;
    let mut files = Vec::new();

    let mut base_link = None;
    let mut tip_link = None;
    let mut explicit: BTreeMap<&'static str, Span> = BTreeMap::new();
    for attr in &input.robot {
        for entry in keys(attr, ROBOT_KEYS, "robot", &mut errors) {
            let span = entry.value_span();
            let key = entry.key.to_string();
            spans.robot.insert(key_name(&key, ROBOT_KEYS), span);
            let result = match key.as_str() {
                "name" => string(entry).map(|s| spec.name = s),
                "convention" => convention(entry).map(|c| spec.convention = c),
                "gravity" => value(entry)
                    .and_then(|v| constant::numbers::<3>(v, "a gravity vector"))
                    .map(|g| spec.gravity = g),
                "base" => value(entry)
                    .and_then(transform::transform)
                    .map(|t| spec.base = t),
                "tool" => value(entry)
                    .and_then(transform::transform)
                    .map(|t| spec.tool = t),
                "allow_nonphysical" => flag(entry).map(|()| spec.allow_nonphysical = true),
                "skip" => skip(entry, &mut options),
                "spec" => string(entry).map(|s| source = Source::Toml(s.into(), span)),
                "urdf" => string(entry).map(|s| {
                    source = Source::Urdf {
                        path: s.into(),
                        span,
                        base_link: None,
                        tip_link: None,
                    }
                }),
                "base_link" => string(entry).map(|s| base_link = Some((s, span))),
                "tip_link" => string(entry).map(|s| tip_link = Some((s, span))),
                _ => unreachable!("keys() only yields known keys"),
            };
            if let Err(e) = result {
                errors.push(e.span, e.message);
            }
            if matches!(
                key.as_str(),
                "name" | "convention" | "gravity" | "base" | "tool" | "allow_nonphysical"
            ) {
                explicit.insert(key_name(&key, ROBOT_KEYS), span);
            }
        }
    }
    if let Source::Urdf {
        base_link: b,
        tip_link: t,
        ..
    } = &mut source
    {
        *b = base_link.take();
        *t = tip_link.take();
    }
    for (name, span) in [("base_link", base_link), ("tip_link", tip_link)] {
        if let Some((_, span)) = span {
            errors.push(span, format!("`{name}` only applies with `urdf = \"…\"`"));
        }
    }

    match source {
        Source::Rows => {
            rows(input, &mut spec, &mut spans, &mut errors);
        }
        Source::Toml(path, span) | Source::Urdf { path, span, .. }
            if !input.dh.is_empty() || !input.link.is_empty() =>
        {
            let _ = path;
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
                overlay(&mut spec, loaded, &explicit);
                spans.set_file(span);
            }
            Err(e) => errors.push_error(e),
        },
        Source::Urdf {
            path,
            span,
            base_link,
            tip_link,
        } => match crate::file::load_urdf(&path, span, base_link, tip_link) {
            Ok((loaded, file)) => {
                files.push(file);
                overlay(&mut spec, loaded, &explicit);
                spans.set_file(span);
            }
            Err(e) => errors.push_error(e),
        },
    }
    errors.finish(Checked {
        spec,
        options,
        spans,
        files,
    })
}

/// A file's spec with the robot-level keys the attribute gave explicitly.
fn overlay(spec: &mut Spec, loaded: Spec, explicit: &BTreeMap<&'static str, Span>) {
    let attrs = std::mem::replace(spec, loaded);
    if explicit.contains_key("name") {
        spec.name = attrs.name;
    }
    if explicit.contains_key("convention") {
        spec.convention = attrs.convention;
    }
    if explicit.contains_key("gravity") {
        spec.gravity = attrs.gravity;
    }
    if explicit.contains_key("base") {
        spec.base = attrs.base;
    }
    if explicit.contains_key("tool") {
        spec.tool = attrs.tool;
    }
    spec.allow_nonphysical |= attrs.allow_nonphysical;
}

const ROBOT_KEYS: &[&str] = &[
    "name",
    "convention",
    "gravity",
    "base",
    "tool",
    "allow_nonphysical",
    "skip",
    "spec",
    "urdf",
    "base_link",
    "tip_link",
];
const DH_KEYS: &[&str] = &[
    "theta", "d", "a", "alpha", "name", "limits", "velocity", "effort", "armature", "viscous",
    "coulomb",
];
const LINK_KEYS: &[&str] = &["mass", "com", "inertia"];

fn key_name(key: &str, known: &[&'static str]) -> &'static str {
    known.iter().find(|k| **k == key).copied().unwrap_or("")
}

/// The entries of an attribute with a known key, each key once; unknown and
/// duplicate keys are reported.
fn keys<'a>(attr: &'a Attr, known: &[&str], what: &str, errors: &mut Errors) -> Vec<&'a Entry> {
    keys_checked(attr, known, what, errors).0
}

/// [`keys`], and whether every key was known (a row with a misspelt key is
/// not also told that the key it meant is missing).
fn keys_checked<'a>(
    attr: &'a Attr,
    known: &[&str],
    what: &str,
    errors: &mut Errors,
) -> (Vec<&'a Entry>, bool) {
    let mut all_known = true;
    let mut seen: std::collections::BTreeSet<String> = std::collections::BTreeSet::new();
    let mut out = Vec::new();
    for entry in &attr.entries {
        let key = entry.key.to_string();
        if !known.contains(&key.as_str()) {
            all_known = false;
            let hint =
                closest(&key, known).map_or(String::new(), |k| format!("; did you mean `{k}`?"));
            errors.push(
                entry.key.span(),
                format!(
                    "unknown key `{key}` in #[{what}(…)]: expected one of {}{hint}",
                    list(known)
                ),
            );
        } else if seen.insert(key.clone()) {
            out.push(entry);
        } else {
            errors.push(
                entry.key.span(),
                format!("duplicate key `{key}` in #[{what}(…)]: give each key once"),
            );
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

fn value(entry: &Entry) -> Result<&Value, ValueError> {
    match &entry.value {
        EntryValue::Value(v) => Ok(v),
        _ => Err(ValueError {
            span: entry.key.span(),
            message: format!("`{}` needs a value: write `{} = …`", entry.key, entry.key),
        }),
    }
}

fn string(entry: &Entry) -> Result<String, ValueError> {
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
    match &v.kind {
        ValueKind::Ident(i) if i == "standard" => Ok(Convention::Standard),
        ValueKind::Ident(i) if i == "modified" => Ok(Convention::Modified),
        _ => Err(ValueError {
            span: v.span,
            message: "unknown convention: write `convention = standard` (DH) or `convention = modified` (Craig)"
                .into(),
        }),
    }
}

fn skip(entry: &Entry, options: &mut Options) -> Result<(), ValueError> {
    let EntryValue::List(items, span) = &entry.value else {
        return Err(ValueError {
            span: entry.value_span(),
            message: "write `skip(regressor)`".into(),
        });
    };
    if items.is_empty() {
        return Err(ValueError {
            span: *span,
            message: "`skip()` lists what not to emit: `skip(regressor)`".into(),
        });
    }
    for item in items {
        match &item.kind {
            ValueKind::Ident(i) if i == "regressor" => options.regressor = false,
            _ => {
                return Err(ValueError {
                    span: item.span,
                    message:
                        "only `regressor` can be skipped (everything else is part of `RobotModel`)"
                            .into(),
                });
            }
        }
    }
    Ok(())
}

/// The `#[dh]` and `#[inertial]` rows into joints.
fn rows(input: &Input, spec: &mut Spec, spans: &mut Spans, errors: &mut Errors) {
    if input.dh.is_empty() {
        errors.push(
            input.ident.span(),
            "a robot needs its DH table: one `#[dh(theta = …, d = …, a = …, alpha = …)]` per joint (or `#[robot(spec = \"file.toml\")]`)",
        );
        return;
    }
    let mut variables: BTreeMap<String, Span> = BTreeMap::new();
    for (i, row) in input.dh.iter().enumerate() {
        spans.joint_rows.push(row.span);
        let joint = dh_row(i, row, spans, &mut variables, errors);
        let link = match input.link.get(i) {
            Some(link_row) => {
                spans.link_rows.push(link_row.span);
                link_attr(i, link_row, spans, errors)
            }
            None => {
                errors.push_tokens(
                    &row.tokens,
                    format!(
                        "joint {} has no `#[inertial]` row: give one `#[inertial(mass = …, com = […], inertia = …)]` per `#[dh]` row, in the same order",
                        i + 1
                    ),
                );
                None
            }
        };
        if let (Some(mut joint), Some(link)) = (joint, link) {
            joint.link = link;
            spec.joints.push(joint);
        }
    }
    for (i, extra) in input.link.iter().enumerate().skip(input.dh.len()) {
        errors.push_tokens(
            &extra.tokens,
            format!(
                "link {} has no joint: there are {} `#[dh]` rows and {} `#[inertial]` rows; remove this row or add its `#[dh]` row",
                i + 1,
                input.dh.len(),
                input.link.len()
            ),
        );
    }
}

fn dh_row(
    i: usize,
    row: &Attr,
    spans: &mut Spans,
    variables: &mut BTreeMap<String, Span>,
    errors: &mut Errors,
) -> Option<Joint> {
    let mut values: BTreeMap<&str, (Affine, Span)> = BTreeMap::new();
    let mut joint = Joint::dh(
        JointKind::Revolute,
        Angle::ZERO,
        0.0,
        0.0,
        Angle::ZERO,
        Link::point_mass(1.0, [0.0; 3]),
    );
    let mut ok = true;
    let report = |errors: &mut Errors, e: ValueError| {
        errors.push(e.span, e.message);
    };
    let (entries, all_known) = keys_checked(row, DH_KEYS, "dh", errors);
    for entry in entries {
        let key = key_name(&entry.key.to_string(), DH_KEYS);
        spans.insert(i, field_of_key(key), entry.value_span());
        let result = match key {
            "theta" | "d" | "a" | "alpha" => value(entry).and_then(constant::affine).map(|a| {
                values.insert(key, (a, entry.value_span()));
            }),
            "name" => string(entry).map(|s| joint.name = Some(s)),
            "limits" => value(entry)
                .and_then(|v| constant::numbers::<2>(v, "position limits `[lower, upper]`"))
                .map(|l| joint.limits.position = Some(l)),
            "velocity" => value(entry)
                .and_then(constant::number)
                .map(|v| joint.limits.velocity = Some(v)),
            "effort" => value(entry)
                .and_then(constant::number)
                .map(|v| joint.limits.effort = Some(v)),
            "armature" => value(entry)
                .and_then(constant::number)
                .map(|v| joint.drive.armature = v),
            "viscous" => value(entry)
                .and_then(constant::number)
                .map(|v| joint.drive.viscous = v),
            "coulomb" => value(entry)
                .and_then(|v| constant::numbers::<2>(v, "Coulomb friction `[positive, negative]`"))
                .map(|c| joint.drive.coulomb = c),
            _ => unreachable!("keys() only yields known keys"),
        };
        if let Err(e) = result {
            report(errors, e);
            ok = false;
        }
    }
    if !ok || !all_known {
        return None;
    }
    for key in ["theta", "d", "a", "alpha"] {
        if !values.contains_key(key) {
            errors.push_tokens(
                &row.tokens,
                format!("DH row {} has no `{key}`: every row gives theta, d, a and alpha (write `{key} = 0` if it is zero)", i + 1),
            );
            ok = false;
        }
    }
    if !ok {
        return None;
    }
    let mut carriers = Vec::new();
    for key in ["theta", "d", "a", "alpha"] {
        let (a, _) = &values[key];
        for var in &a.vars {
            carriers.push((key, var.clone()));
        }
    }
    let mut reused = false;
    for (_, var) in &carriers {
        let name = var.ident.to_string();
        if let std::collections::btree_map::Entry::Vacant(slot) = variables.entry(name.clone()) {
            slot.insert(var.ident.span());
        } else {
            errors.push(
                var.ident.span(),
                format!("joint variable `{name}` is already used by an earlier row: give each joint its own variable (`q{}`)", i + 1),
            );
            reused = true;
        }
    }
    let (key, var) = match carriers.as_slice() {
        [] => {
            errors.push_tokens(
                &row.tokens,
                format!(
                    "DH row {} has no joint variable: write it where it acts, `theta = q{n}` (revolute) or `d = 0.3 + q{n}` (prismatic)",
                    i + 1,
                    n = i + 1
                ),
            );
            return None;
        }
        [one] => one.clone(),
        [_, (_, second), ..] => {
            errors.push(
                second.ident.span(),
                format!(
                    "DH row {} has more than one joint variable: each row moves one joint, in `theta` or in `d`; make `{}` a constant",
                    i + 1,
                    second.ident
                ),
            );
            return None;
        }
    };
    if reused {
        return None;
    }
    let name = var.ident.to_string();
    joint.kind = match key {
        "theta" => JointKind::Revolute,
        "d" => JointKind::Prismatic,
        _ => {
            errors.push(
                var.ident.span(),
                format!("`{name}` is in `{key}`: a joint variable acts in `theta` (revolute) or `d` (prismatic)"),
            );
            return None;
        }
    };
    if joint.name.is_none() {
        joint.name = Some(name);
    }
    let angle = |c: &Const| match c.pi_fraction() {
        Some((p, q)) => Angle::pi_times(p, q),
        None => Angle::radians(c.value()),
    };
    joint.geometry = Geometry::Dh {
        theta: angle(&values["theta"].0.offset),
        d: values["d"].0.offset.value(),
        a: values["a"].0.offset.value(),
        alpha: angle(&values["alpha"].0.offset),
    };
    Some(joint)
}

fn link_attr(i: usize, row: &Attr, spans: &mut Spans, errors: &mut Errors) -> Option<Link> {
    let mut mass = None;
    let mut com = None;
    let mut inertia: Option<Inertia> = None;
    let mut ok = true;
    let (entries, all_known) = keys_checked(row, LINK_KEYS, "inertial", errors);
    ok &= all_known;
    for entry in entries {
        let key = key_name(&entry.key.to_string(), LINK_KEYS);
        spans.insert(i, field_of_key(key), entry.value_span());
        let result = match key {
            "mass" => value(entry)
                .and_then(constant::number)
                .map(|m| mass = Some(m)),
            "com" => value(entry)
                .and_then(|v| constant::numbers::<3>(v, "a centre of mass"))
                .map(|c| com = Some(c)),
            "inertia" => value(entry)
                .and_then(inertia_value)
                .map(|v| inertia = Some(v)),
            _ => unreachable!("keys() only yields known keys"),
        };
        if let Err(e) = result {
            errors.push(e.span, e.message);
            ok = false;
        }
    }
    for (key, present) in [
        ("mass", mass.is_some()),
        ("com", com.is_some()),
        ("inertia", inertia.is_some()),
    ] {
        if ok && !present {
            errors.push(
                row.span,
                format!(
                    "link {} has no `{key}`: every `#[inertial]` gives mass, com and inertia",
                    i + 1
                ),
            );
            ok = false;
        }
    }
    if !ok {
        return None;
    }
    let (mass, com) = (mass?, com?);
    Some(match inertia? {
        Inertia::Entries(e) => Link::new(mass, com, e),
        Inertia::Box(size) => Link::solid_box(mass, com, size),
        Inertia::Cylinder(radius, length, axis) => Link::cylinder(mass, com, radius, length, axis),
        Inertia::Sphere(radius) => Link::sphere(mass, com, radius),
        Inertia::Rod(length, axis) => Link::rod(mass, com, length, axis),
    })
}

/// An inertia as written: entries or a solid shape.
enum Inertia {
    Entries([f64; 6]),
    Box([f64; 3]),
    Cylinder(f64, f64, BodyAxis),
    Sphere(f64),
    Rod(f64, BodyAxis),
}

const INERTIA_HELP: &str = "write `inertia = [ixx, iyy, izz, ixy, ixz, iyz]` (about the centre of mass), `box(x, y, z)`, `cylinder(radius, length, x|y|z)`, `sphere(radius)` or `rod(length, x|y|z)`";

fn inertia_value(v: &Value) -> Result<Inertia, ValueError> {
    let wrong = |span: Span| ValueError {
        span,
        message: format!("not an inertia: {INERTIA_HELP}"),
    };
    match &v.kind {
        ValueKind::List(_) => {
            constant::numbers::<6>(v, "six inertia entries `[ixx, iyy, izz, ixy, ixz, iyz]`")
                .map(Inertia::Entries)
        }
        ValueKind::Call(f, args) => {
            let numbers = |n: usize| -> Result<Vec<f64>, ValueError> {
                if args.len() < n {
                    return Err(ValueError {
                        span: v.span,
                        message: format!("`{f}` takes {n} numbers: {INERTIA_HELP}"),
                    });
                }
                args[..n].iter().map(constant::number).collect()
            };
            let axis = |a: Option<&Value>| -> Result<BodyAxis, ValueError> {
                match a.map(|a| &a.kind) {
                    Some(ValueKind::Ident(i)) if i == "x" => Ok(BodyAxis::X),
                    Some(ValueKind::Ident(i)) if i == "y" => Ok(BodyAxis::Y),
                    Some(ValueKind::Ident(i)) if i == "z" => Ok(BodyAxis::Z),
                    _ => Err(ValueError {
                        span: a.map_or(v.span, |a| a.span),
                        message: format!("`{f}` needs its axis last: `x`, `y` or `z`"),
                    }),
                }
            };
            let arity = |n: usize| -> Result<(), ValueError> {
                if args.len() == n {
                    Ok(())
                } else {
                    Err(ValueError {
                        span: v.span,
                        message: format!(
                            "`{f}` takes {n} arguments, found {}: {INERTIA_HELP}",
                            args.len()
                        ),
                    })
                }
            };
            match f.to_string().as_str() {
                "box" => {
                    arity(3)?;
                    let n = numbers(3)?;
                    Ok(Inertia::Box([n[0], n[1], n[2]]))
                }
                "cylinder" => {
                    arity(3)?;
                    let n = numbers(2)?;
                    Ok(Inertia::Cylinder(n[0], n[1], axis(args.get(2))?))
                }
                "sphere" => {
                    arity(1)?;
                    Ok(Inertia::Sphere(numbers(1)?[0]))
                }
                "rod" => {
                    arity(2)?;
                    Ok(Inertia::Rod(numbers(1)?[0], axis(args.get(1))?))
                }
                _ => Err(wrong(f.span())),
            }
        }
        _ => Err(wrong(v.span)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn checked(input: syn::DeriveInput) -> Result<Checked, syn::Error> {
        check(&crate::parse::parse(&input)?)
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
        assert!(has("unknown convention"), "{m:?}");
        assert!(has("only `regressor` can be skipped"), "{m:?}");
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
    fn joint_variables_are_one_per_row_and_unique() {
        let e = checked(syn::parse_quote! {
            #[dh(theta = q1, d = q2, a = 0, alpha = 0)]
            #[dh(theta = q3, d = 0, a = q4, alpha = 0)]
            #[dh(theta = q1, d = 0, a = 0, alpha = 0)]
            #[dh(theta = 0, d = 0, a = 0, alpha = 0)]
            #[inertial(mass = 1, com = [0, 0, 0], inertia = sphere(0.1))]
            #[inertial(mass = 1, com = [0, 0, 0], inertia = sphere(0.1))]
            #[inertial(mass = 1, com = [0, 0, 0], inertia = sphere(0.1))]
            #[inertial(mass = 1, com = [0, 0, 0], inertia = sphere(0.1))]
            struct Arm;
        })
        .err()
        .unwrap();
        let m = messages(e);
        assert_eq!(m.len(), 4, "{m:?}");
        assert!(m[0].contains("more than one joint variable"), "{m:?}");
        assert!(m[1].contains("more than one joint variable"), "{m:?}");
        assert!(m[2].contains("already used"), "{m:?}");
        assert!(m[3].contains("no joint variable"), "{m:?}");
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
