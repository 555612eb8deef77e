//! The `#[dh]` and `#[inertial]` rows into joints: one DH row per joint,
//! the joint variable where it acts, one inertial row per link, every error
//! at its value's span.

use crate::check::{keys_checked, string, value};
use crate::constant::{self, Affine, Const, ValueError};
use crate::errors::Errors;
use crate::parse::{Attr, Input, Value, ValueKind};
use crate::spans::{Spans, field_of_dh, field_of_link};
use crate::symbol::{DH_KEYS, DhKey, LINK_KEYS, LinkKey};
use proc_macro2::Span;
use std::collections::BTreeMap;
use symdyn_model::{Angle, BodyAxis, Geometry, Joint, JointKind, Link, Shape, Spec, schema};

/// The `#[dh]` and `#[inertial]` rows into joints.
pub fn rows(input: &Input, spec: &mut Spec, spans: &mut Spans, errors: &mut Errors) {
    if input.dh.is_empty() {
        errors.push(
            input.ident.span(),
            "a robot needs its DH table: one `#[dh(theta = …, d = …, a = …, alpha = …)]` per joint (or `#[robot(spec = \"file.toml\")]`)",
        );
        return;
    }
    let mut variables: BTreeMap<String, (usize, Span)> = BTreeMap::new();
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
    variables: &mut BTreeMap<String, (usize, Span)>,
    errors: &mut Errors,
) -> Option<Joint> {
    let mut values: BTreeMap<DhKey, (Affine, Span)> = BTreeMap::new();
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
    for (key, _, entry) in entries {
        spans.insert(i, field_of_dh(key), entry.value_span());
        let result = match key {
            DhKey::Theta | DhKey::D | DhKey::A | DhKey::Alpha => {
                value(entry).and_then(constant::affine).map(|a| {
                    values.insert(key, (a, entry.value_span()));
                })
            }
            DhKey::Name => string(entry).map(|s| joint.name = Some(s)),
            DhKey::Limits => value(entry)
                .and_then(|v| constant::numbers::<2>(v, "position limits `[lower, upper]`"))
                .map(|l| joint.limits.position = Some(l)),
            DhKey::Velocity => value(entry)
                .and_then(constant::number)
                .map(|v| joint.limits.velocity = Some(v)),
            DhKey::Effort => value(entry)
                .and_then(constant::number)
                .map(|v| joint.limits.effort = Some(v)),
            DhKey::Armature => value(entry)
                .and_then(constant::number)
                .map(|v| joint.drive.armature = v),
            DhKey::Viscous => value(entry)
                .and_then(constant::number)
                .map(|v| joint.drive.viscous = v),
            DhKey::Coulomb => value(entry)
                .and_then(|v| constant::numbers::<2>(v, "Coulomb friction `[positive, negative]`"))
                .map(|c| joint.drive.coulomb = c),
        };
        if let Err(e) = result {
            report(errors, e);
            ok = false;
        }
    }
    if !ok || !all_known {
        return None;
    }
    const DH_PARAMETERS: [DhKey; 4] = [DhKey::Theta, DhKey::D, DhKey::A, DhKey::Alpha];
    for (key, name) in DH_PARAMETERS.iter().zip(schema::DH_KEYS) {
        if !values.contains_key(key) {
            errors.push_tokens(&row.tokens, schema::missing_dh(i + 1, name));
            ok = false;
        }
    }
    if !ok {
        return None;
    }
    let mut carriers = Vec::new();
    for (key, name) in DH_PARAMETERS.iter().zip(schema::DH_KEYS) {
        let (a, _) = &values[key];
        for var in &a.vars {
            carriers.push((*key, name, var.clone()));
        }
    }
    let (key, key_name, var) = match carriers.as_slice() {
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
        [(_, _, first), rest @ ..] => {
            let second = &rest[0].2;
            let message = if rest.iter().all(|(_, _, v)| v.ident == first.ident) {
                format!(
                    "joint variable `{}` appears more than once in DH row {}: a row moves one joint, with coefficient +1; write it once, in `theta` (revolute) or `d` (prismatic)",
                    first.ident,
                    i + 1
                )
            } else {
                format!(
                    "DH row {} has more than one joint variable: each row moves one joint, in `theta` or in `d`; make `{}` a constant",
                    i + 1,
                    second.ident
                )
            };
            errors.push(second.ident.span(), message);
            return None;
        }
    };
    let name = var.ident.to_string();
    if let Some((row_of_first, _)) = variables.get(&name) {
        errors.push(
            var.ident.span(),
            format!(
                "joint variable `{name}` is already used by DH row {row_of_first}: give each joint its own variable (`q{}`)",
                i + 1
            ),
        );
        return None;
    }
    variables.insert(name.clone(), (i + 1, var.ident.span()));
    joint.kind = match key {
        DhKey::Theta => JointKind::Revolute,
        DhKey::D => JointKind::Prismatic,
        _ => {
            errors.push(
                var.ident.span(),
                format!("`{name}` is in `{key_name}`: a joint variable acts in `theta` (revolute) or `d` (prismatic)"),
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
        theta: angle(&values[&DhKey::Theta].0.offset),
        d: values[&DhKey::D].0.offset.value(),
        a: values[&DhKey::A].0.offset.value(),
        alpha: angle(&values[&DhKey::Alpha].0.offset),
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
    for (key, _, entry) in entries {
        spans.insert(i, field_of_link(key), entry.value_span());
        let result = match key {
            LinkKey::Mass => value(entry)
                .and_then(constant::number)
                .map(|m| mass = Some(m)),
            LinkKey::Com => value(entry)
                .and_then(|v| constant::numbers::<3>(v, "a centre of mass"))
                .map(|c| com = Some(c)),
            LinkKey::Inertia => value(entry)
                .and_then(inertia_value)
                .map(|v| inertia = Some(v)),
        };
        if let Err(e) = result {
            errors.push(e.span, e.message);
            ok = false;
        }
    }
    let present = [mass.is_some(), com.is_some(), inertia.is_some()];
    for (key, present) in schema::LINK_KEYS.iter().zip(present) {
        if ok && !present {
            errors.push(row.span, schema::missing_link(i + 1, key));
            ok = false;
        }
    }
    if !ok {
        return None;
    }
    let (mass, com) = (mass?, com?);
    Some(match inertia? {
        Inertia::Entries(e) => Link::new(mass, com, e),
        Inertia::Shape(shape) => shape.link(mass, com),
    })
}

/// An inertia as written: entries or a solid shape.
enum Inertia {
    Entries([f64; 6]),
    Shape(Shape),
}

const INERTIA_HELP: &str = schema::INERTIA_HELP;

fn inertia_value(v: &Value) -> Result<Inertia, ValueError> {
    let inertia = inertia_syntax(v)?;
    if let Inertia::Shape(shape) = &inertia {
        shape.check().map_err(|message| ValueError {
            span: v.span,
            message,
        })?;
    }
    Ok(inertia)
}

fn inertia_syntax(v: &Value) -> Result<Inertia, ValueError> {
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
                    Ok(Inertia::Shape(Shape::Box([n[0], n[1], n[2]])))
                }
                "cylinder" => {
                    arity(3)?;
                    let n = numbers(2)?;
                    Ok(Inertia::Shape(Shape::Cylinder {
                        radius: n[0],
                        length: n[1],
                        axis: axis(args.get(2))?,
                    }))
                }
                "sphere" => {
                    arity(1)?;
                    Ok(Inertia::Shape(Shape::Sphere(numbers(1)?[0])))
                }
                "rod" => {
                    arity(2)?;
                    Ok(Inertia::Shape(Shape::Rod {
                        length: numbers(1)?[0],
                        axis: axis(args.get(1))?,
                    }))
                }
                _ => Err(wrong(f.span())),
            }
        }
        _ => Err(wrong(v.span)),
    }
}
