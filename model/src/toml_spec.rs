//! TOML spec files (serde + toml), one schema for users and tools:
//!
//! ```toml
//! name = "rpr"
//! convention = "standard"            # or "modified"; default standard
//! gravity = [0.0, 0.0, -9.81]        # default (0, 0, -9.81)
//! allow_nonphysical = false          # see `Spec::allow_nonphysical`
//! [base]                             # optional; `rotation` (3 rows) or `rpy`, and `translation`
//! translation = [0.0, 0.0, 0.15]
//! [tool]                             # optional, same fields
//! [[joint]]
//! name = "q1"                        # optional
//! type = "revolute"                  # or "prismatic": theta or d carries the joint variable
//! theta = 0.0                        # revolute: offset added to q; "pi/2" strings are exact
//! d = 0.0                            # prismatic: offset added to q
//! a = 0.40
//! alpha = 0.0
//! mass = 3.5186
//! com = [-0.20, 0.0, 0.0]            # in the link's own frame
//! inertia = [0.0014661, 0.0476477, 0.0476477, 0.0, 0.0, 0.0]  # ixx iyy izz ixy ixz iyz about the com,
//!                                    # or 3 rows of the 3x3 tensor, or `box = [x, y, z]` (solid box)
//! limits = { position = [-3.0, 3.0], velocity = 2.0, effort = 50.0 }   # optional
//! drive = { armature = 0.0, viscous = 0.0, coulomb = [0.0, 0.0] }     # optional, joint side
//! ```
//!
//! Every error (syntax, schema, validation) carries the 1-based line and
//! column it refers to.

use std::ops::Range;

use serde::Deserialize;
use serde::de::{self, Deserializer, Visitor};
use toml::Spanned;

use crate::error::ModelError;
use crate::schema;
use crate::spec::{
    Angle, Convention, Drive, Geometry, Joint, JointKind, Limits, Link, Shape, Spec, Transform,
};
use crate::validate::Location;

/// A number that may be written as a TOML integer or float.
#[derive(Clone, Copy, Debug)]
struct Num(f64);

impl<'de> Deserialize<'de> for Num {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl Visitor<'_> for V {
            type Value = Num;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a number")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Num, E> {
                Ok(Num(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Num, E> {
                Ok(Num(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Num, E> {
                Ok(Num(v as f64))
            }
        }
        d.deserialize_any(V)
    }
}

/// An angle: a number (radians) or an exact string such as `"-pi/2"`, `"2*pi/3"`.
#[derive(Clone, Copy, Debug)]
struct AngleText(Angle);

impl<'de> Deserialize<'de> for AngleText {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl Visitor<'_> for V {
            type Value = AngleText;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("an angle in radians or a string like \"pi/2\"")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<AngleText, E> {
                Ok(AngleText(Angle::radians(v)))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<AngleText, E> {
                Ok(AngleText(Angle::radians(v as f64)))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<AngleText, E> {
                Ok(AngleText(Angle::radians(v as f64)))
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<AngleText, E> {
                parse_angle(v).map(AngleText).ok_or_else(|| {
                    E::custom(format!(
                        "`{v}` is not an angle: write radians or `[-][k*]pi[/n]`, e.g. \"-pi/2\""
                    ))
                })
            }
        }
        d.deserialize_any(V)
    }
}

/// `[-][k[*]]pi[/n]` with integers `k`, `n`, or a plain number.
pub fn parse_angle(text: &str) -> Option<Angle> {
    let compact: String = text.chars().filter(|c| !c.is_whitespace()).collect();
    if let Ok(v) = compact.parse::<f64>() {
        return Some(Angle::radians(v));
    }
    let (sign, rest) = match compact.strip_prefix('-') {
        Some(rest) => (-1i64, rest),
        None => (1, compact.strip_prefix('+').unwrap_or(&compact)),
    };
    let at = rest.find("pi")?;
    let coefficient = rest[..at].strip_suffix('*').unwrap_or(&rest[..at]);
    let k: i64 = if coefficient.is_empty() {
        1
    } else {
        coefficient.parse().ok()?
    };
    let tail = &rest[at + 2..];
    let n: i64 = if tail.is_empty() {
        1
    } else {
        tail.strip_prefix('/')?.parse().ok()?
    };
    if n <= 0 || k.checked_abs()? > 1_000_000 || n > 1_000_000 {
        return None;
    }
    Some(Angle::pi_times(sign * k, n))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    name: String,
    convention: Option<Spanned<String>>,
    gravity: Option<[Num; 3]>,
    base: Option<Spanned<TransformText>>,
    tool: Option<Spanned<TransformText>>,
    allow_nonphysical: Option<bool>,
    #[serde(default)]
    joint: Vec<Spanned<JointText>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TransformText {
    rotation: Option<[[Num; 3]; 3]>,
    rpy: Option<[AngleText; 3]>,
    translation: Option<[Num; 3]>,
}

#[derive(Deserialize)]
#[serde(
    untagged,
    expecting = "an inertia tensor about the centre of mass: six numbers `[ixx, iyy, izz, ixy, ixz, iyz]` or a 3×3 matrix `[[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]]`"
)]
enum InertiaText {
    Entries([Num; 6]),
    Matrix([[Num; 3]; 3]),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LimitsText {
    position: Option<[Num; 2]>,
    velocity: Option<Num>,
    effort: Option<Num>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DriveText {
    armature: Option<Num>,
    viscous: Option<Num>,
    coulomb: Option<[Num; 2]>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct JointText {
    name: Option<String>,
    #[serde(rename = "type")]
    kind: Option<Spanned<String>>,
    theta: Option<AngleText>,
    d: Option<Num>,
    a: Option<Num>,
    alpha: Option<AngleText>,
    mass: Option<Num>,
    com: Option<[Num; 3]>,
    inertia: Option<InertiaText>,
    #[serde(rename = "box")]
    box_size: Option<[Num; 3]>,
    limits: Option<LimitsText>,
    drive: Option<DriveText>,
}

/// 1-based line and column of a byte offset.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = &text.as_bytes()[..offset];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let line_start = before
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |p| p + 1);
    let column = String::from_utf8_lossy(&before[line_start..])
        .chars()
        .count()
        + 1;
    (line, column)
}

fn error_at(text: &str, span: Option<Range<usize>>, message: impl Into<String>) -> ModelError {
    let (line, column) = match span {
        Some(s) => {
            let (l, c) = line_column(text, s.start);
            (Some(l), Some(c))
        }
        None => (None, None),
    };
    ModelError::Toml {
        line,
        column,
        message: message.into(),
    }
}

fn nums<const K: usize>(v: [Num; K]) -> [f64; K] {
    v.map(|n| n.0)
}

fn transform(text: &str, t: &Spanned<TransformText>, what: &str) -> Result<Transform, ModelError> {
    let inner = t.get_ref();
    let rotation = match (&inner.rotation, &inner.rpy) {
        (Some(_), Some(_)) => {
            return Err(error_at(
                text,
                Some(t.span()),
                format!("[{what}] gives both `rotation` and `rpy`; give one"),
            ));
        }
        (Some(rows), None) => rows.map(nums),
        (None, Some(rpy)) => Transform::from_rpy(rpy.map(|a| a.0.value()), [0.0; 3]).rotation,
        (None, None) => Transform::IDENTITY.rotation,
    };
    Ok(Transform {
        rotation,
        translation: inner.translation.map(nums).unwrap_or([0.0; 3]),
    })
}

fn joint(text: &str, index: usize, spanned: &Spanned<JointText>) -> Result<Joint, ModelError> {
    let j = spanned.get_ref();
    let at = |message: String| error_at(text, Some(spanned.span()), message);
    let kind = match &j.kind {
        None => {
            return Err(at(format!(
                "joint {}: the joint variable is missing: add `type = \"revolute\"` (q in theta) or `type = \"prismatic\"` (q in d)",
                index + 1
            )));
        }
        Some(kind) => match kind.get_ref().as_str() {
            "revolute" => JointKind::Revolute,
            "prismatic" => JointKind::Prismatic,
            other => {
                return Err(error_at(
                    text,
                    Some(kind.span()),
                    format!(
                        "joint {}: `type` is \"{other}\", expected \"revolute\" or \"prismatic\"",
                        index + 1
                    ),
                ));
            }
        },
    };
    let n = index + 1;
    let mass = j.mass.ok_or_else(|| at(schema::missing_link(n, "mass")))?.0;
    let com = nums(j.com.ok_or_else(|| at(schema::missing_link(n, "com")))?);
    let link = match (&j.inertia, &j.box_size) {
        (Some(_), Some(_)) => {
            return Err(at(format!(
                "link {n} gives both `inertia` and `box`; give one"
            )));
        }
        (None, None) => return Err(at(schema::missing_link(n, "inertia"))),
        (Some(InertiaText::Entries(e)), None) => Link::new(mass, com, nums(*e)),
        (Some(InertiaText::Matrix(rows)), None) => Link {
            mass,
            com,
            inertia: rows.map(nums),
        },
        (None, Some(size)) => {
            let shape = Shape::Box(nums(*size));
            shape.check().map_err(|e| at(format!("`box`: {e}")))?;
            shape.link(mass, com)
        }
    };
    let limits = j.limits.as_ref().map_or(Limits::default(), |l| Limits {
        position: l.position.map(nums),
        velocity: l.velocity.map(|n| n.0),
        effort: l.effort.map(|n| n.0),
    });
    let drive = j.drive.as_ref().map_or(Drive::default(), |d| Drive {
        armature: d.armature.map_or(0.0, |n| n.0),
        viscous: d.viscous.map_or(0.0, |n| n.0),
        coulomb: d.coulomb.map_or([0.0; 2], nums),
    });
    Ok(Joint {
        name: j.name.clone(),
        kind,
        geometry: Geometry::Dh {
            theta: j.theta.ok_or_else(|| at(schema::missing_dh(n, "theta")))?.0,
            d: j.d.ok_or_else(|| at(schema::missing_dh(n, "d")))?.0,
            a: j.a.ok_or_else(|| at(schema::missing_dh(n, "a")))?.0,
            alpha: j.alpha.ok_or_else(|| at(schema::missing_dh(n, "alpha")))?.0,
        },
        limits,
        drive,
        link,
    })
}

/// Parse a TOML spec **and validate it**; every error names its line and
/// column.
pub fn from_str(text: &str) -> Result<Spec, ModelError> {
    read(text, false)
}

/// [`from_str`], keeping nonphysical inertial data when `allow_nonphysical`
/// is set here or in the file ([`Spec::allow_nonphysical`]).
pub fn read(text: &str, allow_nonphysical: bool) -> Result<Spec, ModelError> {
    let (mut spec, spans) = parse(text)?;
    spec.allow_nonphysical |= allow_nonphysical;
    if let Err(e) = spec.validate() {
        let span = match e.location() {
            Location::Joint(i) => spans
                .joints
                .get(i)
                .cloned()
                .map(|s| field_span(text, s, e.field().key())),
            Location::Base | Location::Tool => {
                let header = if e.location() == Location::Base {
                    &spans.base
                } else {
                    &spans.tool
                };
                header
                    .clone()
                    .map(|s| field_span(text, table_region(text, s), e.field().key()))
            }
            Location::Robot => Some(field_span(text, 0..text.len(), e.field().key())),
        };
        return Err(error_at(text, span, e.to_string()));
    }
    Ok(spec)
}

/// Parse without validating (for tools that inspect invalid files).
pub fn parse_unvalidated(text: &str) -> Result<Spec, ModelError> {
    parse(text).map(|(spec, _)| spec)
}

struct Spans {
    joints: Vec<Range<usize>>,
    base: Option<Range<usize>>,
    tool: Option<Range<usize>>,
}

/// A `[table]`'s header span extended to the next table header (or the end
/// of the file): the lines that assign its keys.
fn table_region(text: &str, header: Range<usize>) -> Range<usize> {
    let body = header.end.min(text.len());
    let mut offset = body;
    for line in text[body..].split_inclusive('\n') {
        // `[tool]`, `[[joint]]`; not a row of a multi-line array (`[1, 0, 0],`).
        let header_line = line.trim_start().starts_with('[')
            && line
                .trim_start()
                .trim_start_matches('[')
                .starts_with(|c: char| c.is_alphabetic() || c == '_');
        if header_line && offset > body {
            return header.start..offset;
        }
        offset += line.len();
    }
    header.start..text.len()
}

/// The span of the line in `within` that assigns `key` (its first segment),
/// or `within` itself.
fn field_span(text: &str, within: Range<usize>, key: &str) -> Range<usize> {
    let key = key.split('.').next().unwrap_or(key);
    let (start, end) = (within.start.min(text.len()), within.end.min(text.len()));
    let Some(region) = text.get(start..end) else {
        return within;
    };
    let mut offset = start;
    for line in region.split_inclusive('\n') {
        let trimmed = line.trim_start();
        if let Some(rest) = trimmed.strip_prefix(key)
            && rest.trim_start().starts_with('=')
        {
            let indent = line.len() - trimmed.len();
            return offset + indent..offset + line.trim_end().len();
        }
        offset += line.len();
    }
    within
}

fn parse(text: &str) -> Result<(Spec, Spans), ModelError> {
    let file: File = toml::from_str(text)
        .map_err(|e| error_at(text, e.span(), e.message().trim().to_string()))?;
    let convention = match &file.convention {
        None => Convention::Standard,
        Some(c) => {
            schema::convention(c.get_ref()).map_err(|e| error_at(text, Some(c.span()), e))?
        }
    };
    let mut spec = Spec::new(file.name.clone());
    spec.convention = convention;
    if let Some(g) = file.gravity {
        spec.gravity = nums(g);
    }
    if let Some(base) = &file.base {
        spec.base = transform(text, base, "base")?;
    }
    if let Some(tool) = &file.tool {
        spec.tool = transform(text, tool, "tool")?;
    }
    spec.allow_nonphysical = file.allow_nonphysical.unwrap_or(false);
    spec.joints = file
        .joint
        .iter()
        .enumerate()
        .map(|(i, j)| joint(text, i, j))
        .collect::<Result<_, _>>()?;
    // A table's span may cover only its header: each joint runs to the next.
    let starts: Vec<usize> = file.joint.iter().map(|j| j.span().start).collect();
    let spans = Spans {
        joints: (0..starts.len())
            .map(|i| starts[i]..starts.get(i + 1).copied().unwrap_or(text.len()))
            .collect(),
        base: file.base.as_ref().map(|b| b.span()),
        tool: file.tool.as_ref().map(|t| t.span()),
    };
    Ok((spec, spans))
}

#[cfg(test)]
mod tests;
