//! Two statements of one shape computed in the two lanes of one SIMD
//! register.
//!
//! Generic x86-64 code has SSE2's two-operand instructions only: a scalar
//! statement costs its operations plus the register copies that keep its
//! operands alive, and on a general arm (rotations by constant twists, full
//! inertias) the large functions are bound by those instructions. Such arms
//! are full of statements with the same shape and other constants
//! (`k₁·s₁ + k₂·c₁` and `k₃·s₁ + k₄·c₁`, one row of a rotation and the
//! next). Two of them become one expression on
//! [`f64x2`](https://docs.rs/wide) lanes: one packed instruction per pair of
//! operations. Each lane computes exactly what its statement did, in the
//! same order, so the values are bit for bit those of the scalar code.
//!
//! A leaf pair is a constant pair (a vector constant), one local in both
//! lanes (a splat: one shuffle), or the two lanes of an earlier pair in
//! order (that pair's vector, nothing to move). Two other locals are not
//! packed into one register: with packing allowed general6's B and g ran
//! 20 % slower for 7 % fewer instructions (the two scalars' stores and the
//! vector's load do not forward on this kind of core, is the likely
//! cause), without it they run as before and τ gains twice as much. A
//! statement is paired with a later one of its shape (within `WINDOW`
//! statements, reading nothing defined after it) when its operations
//! exceed the splats the pair needs; of several, the one needing the
//! fewest, then the nearest. A body whose pairs save fewer than
//! `MIN_SAVED` operations stays scalar.

use std::collections::{BTreeMap, BTreeSet};

use crate::code::{Body, Code, Let, PLAIN_LETS};

/// How far ahead a statement looks for its partner. Wider finds more pairs
/// but keeps the first lane's operands alive longer: 80 took the most
/// instructions off general6's τ, B, C and q̈ of the widths tried (20–200,
/// with packing).
const WINDOW: usize = 80;

/// Least saving, in operations, for which a body is paired: a short
/// function (the study arm's, a 6-joint arm's potential energy) or one
/// with few pairs (the Puma 560's and the Stanford arm's, whose right-angle
/// twists leave few statements of one shape) stays scalar and readable for
/// the few instructions a pair or two would save.
const MIN_SAVED: usize = 16;

/// A two-lane expression: [`Code`]'s sums, products, quotients and
/// negations, over leaf pairs.
#[derive(Clone, Debug, PartialEq)]
pub enum Lanes {
    /// An earlier pair's vector, its lanes in order.
    Vector(String),
    /// One local in both lanes.
    Splat(String),
    /// Two constants.
    Constants(f64, f64),
    /// `±a ± b ± …` lane by lane (`true` = subtracted).
    Sum(Vec<(bool, Lanes)>),
    /// `a * b * …` lane by lane.
    Product(Vec<Lanes>),
    /// `a / b` lane by lane.
    Div(Box<Lanes>, Box<Lanes>),
    /// `-a` lane by lane.
    Neg(Box<Lanes>),
}

/// The body with statements of one shape paired ([`Let::Pair`]); bodies
/// long enough to be declared in groups (see [`Body::let_tokens`]) are
/// left as they are.
pub fn paired(body: &Body) -> Body {
    pair(body, MIN_SAVED)
}

/// [`paired`] with the threshold given.
fn pair(body: &Body, min_saved: usize) -> Body {
    if body.lets.len() > PLAIN_LETS {
        return body.clone();
    }
    let n = body.lets.len();
    // A statement's sign-normalised expression, if it has a shape to pair.
    let normal: Vec<Option<Code>> = body
        .lets
        .iter()
        .map(|l| match l {
            Let::Value(_, code) if pairable(code) && operations(code) > 0 => Some(normalise(code)),
            _ => None,
        })
        .collect();
    let shapes: Vec<Option<String>> = normal.iter().map(|c| c.as_ref().map(shape)).collect();
    let mut defined_at: BTreeMap<&str, usize> = BTreeMap::new();
    for (k, l) in body.lets.iter().enumerate() {
        for name in l.names() {
            defined_at.insert(name, k);
        }
    }
    let reads: Vec<Vec<&str>> = body.lets.iter().map(Let::reads).collect();
    // Where each local is computed once pairs move second lanes forward.
    let mut position: BTreeMap<&str, usize> = defined_at.clone();
    let mut lane: BTreeMap<&str, (usize, usize)> = BTreeMap::new();
    let mut partner: Vec<Option<usize>> = vec![None; n];
    let mut taken = vec![false; n];
    let mut pairs = 0;
    // Instructions the pairs save by the count above.
    let mut saved = 0;
    for i in 0..n {
        let (Some(a), Some(shape_i)) = (&normal[i], &shapes[i]) else {
            continue;
        };
        if taken[i] {
            continue;
        }
        let mut best: Option<(usize, usize)> = None;
        for j in i + 1..n.min(i + 1 + WINDOW) {
            let (Some(b), Some(shape_j)) = (&normal[j], &shapes[j]) else {
                continue;
            };
            if taken[j] || shape_j != shape_i {
                continue;
            }
            let ready = reads[j]
                .iter()
                .all(|r| position.get(r).is_none_or(|&p| p < i));
            if !ready {
                continue;
            }
            let Some(cost) = leaf_cost(a, b, &lane) else {
                continue;
            };
            if cost < operations(a) && best.is_none_or(|(c, _)| cost < c) {
                best = Some((cost, j));
            }
        }
        if let Some((cost, j)) = best {
            saved += operations(a) - cost;
            taken[i] = true;
            taken[j] = true;
            partner[i] = Some(j);
            let (Let::Value(name_i, _), Let::Value(name_j, _)) = (&body.lets[i], &body.lets[j])
            else {
                unreachable!("only values are paired")
            };
            position.insert(name_j.as_str(), i);
            lane.insert(name_i.as_str(), (pairs, 0));
            lane.insert(name_j.as_str(), (pairs, 1));
            pairs += 1;
        }
    }
    if pairs == 0 || saved < min_saved {
        return body.clone();
    }
    let taken_names: BTreeSet<&str> = defined_at.keys().copied().collect();
    let vectors = vector_names(pairs, &taken_names);
    let mut lets: Vec<Let> = Vec::with_capacity(n);
    for k in 0..n {
        let Some(j) = partner[k] else {
            if !taken[k] {
                lets.push(body.lets[k].clone());
            }
            continue;
        };
        let (Let::Value(name_a, a), Let::Value(name_b, b)) = (&body.lets[k], &body.lets[j]) else {
            unreachable!("only values are paired")
        };
        let (a_norm, b_norm) = (normal[k].as_ref(), normal[j].as_ref());
        let (Some(a_norm), Some(b_norm)) = (a_norm, b_norm) else {
            unreachable!("paired statements have a shape")
        };
        let pair = lane[name_a.as_str()].0;
        lets.push(Let::Pair {
            vector: Some(vectors[pair].clone()),
            names: [name_a.clone(), name_b.clone()],
            value: lanes(a_norm, b_norm, &lane, &vectors),
            lanes: [a.clone(), b.clone()],
        });
    }
    let mut out = Body {
        lets,
        outputs: body.outputs.clone(),
    };
    unbind_unread(&mut out);
    out
}

/// `p1, p2, …`, skipping names the body already has.
fn vector_names(count: usize, taken: &BTreeSet<&str>) -> Vec<String> {
    (1..)
        .map(|k| format!("p{k}"))
        .filter(|name| !taken.contains(name.as_str()))
        .take(count)
        .collect()
}

/// Scalar names of a pair's lanes that nothing reads as a scalar become
/// `_` (a later pair reads them through the vector), and a pair's vector
/// that no later pair reads whole is not bound.
fn unbind_unread(body: &mut Body) {
    let mut read: BTreeSet<String> = BTreeSet::new();
    let mut note = |name: &str| {
        read.insert(name.to_owned());
    };
    for l in &body.lets {
        match l {
            Let::Pair { value, .. } => value.for_each_leaf(&mut |leaf| match leaf {
                Lanes::Splat(x) | Lanes::Vector(x) => note(x),
                _ => {}
            }),
            other => other.reads().into_iter().for_each(&mut note),
        }
    }
    for o in &body.outputs {
        o.for_each_var(&mut note);
    }
    for l in &mut body.lets {
        if let Let::Pair { vector, names, .. } = l {
            for name in names.iter_mut().filter(|n| !read.contains(n.as_str())) {
                *name = "_".to_owned();
            }
            if vector.as_ref().is_some_and(|p| !read.contains(p)) {
                *vector = None;
            }
        }
    }
}

/// Sums, products, quotients and negations of locals and constants only.
fn pairable(code: &Code) -> bool {
    match code {
        Code::Num(x) => x.is_finite(),
        Code::Var(_) => true,
        Code::Sum(ts) => ts.iter().all(|t| pairable(&t.1)),
        Code::Product(fs) => fs.iter().all(pairable),
        Code::Div(a, b) => pairable(a) && pairable(b),
        Code::Neg(a) => pairable(a),
        _ => false,
    }
}

/// Additions, multiplications and divisions.
fn operations(code: &Code) -> usize {
    let ops = code.op_count();
    (ops.add + ops.mul + ops.div) as usize
}

/// A subtracted constant or constant-led product becomes an added one with
/// the constant negated (`a − 2·b` = `a + (−2)·b` exactly), so that
/// statements differing only there share a shape.
fn normalise(code: &Code) -> Code {
    match code {
        Code::Sum(ts) => Code::Sum(
            ts.iter()
                .map(|(negated, t)| {
                    let t = normalise(t);
                    match (negated, t) {
                        (true, Code::Num(x)) => (false, Code::Num(-x)),
                        (true, Code::Product(mut fs)) if matches!(fs[0], Code::Num(_)) => {
                            if let Code::Num(x) = fs[0] {
                                fs[0] = Code::Num(-x);
                            }
                            (false, Code::Product(fs))
                        }
                        (negated, t) => (*negated, t),
                    }
                })
                .collect(),
        ),
        Code::Product(fs) => Code::Product(fs.iter().map(normalise).collect()),
        Code::Div(a, b) => Code::Div(Box::new(normalise(a)), Box::new(normalise(b))),
        Code::Neg(a) => Code::Neg(Box::new(normalise(a))),
        other => other.clone(),
    }
}

/// The expression's tree with constants as `K` and locals as `V`.
fn shape(code: &Code) -> String {
    let mut s = String::new();
    write_shape(code, &mut s);
    s
}

fn write_shape(code: &Code, s: &mut String) {
    match code {
        Code::Num(_) => s.push('K'),
        Code::Var(_) => s.push('V'),
        Code::Sum(ts) => {
            s.push('(');
            for (negated, t) in ts {
                s.push(if *negated { '-' } else { '+' });
                write_shape(t, s);
            }
            s.push(')');
        }
        Code::Product(fs) => {
            s.push('[');
            for f in fs {
                write_shape(f, s);
            }
            s.push(']');
        }
        Code::Div(a, b) => {
            s.push('{');
            write_shape(a, s);
            s.push('/');
            write_shape(b, s);
            s.push('}');
        }
        Code::Neg(a) => {
            s.push('~');
            write_shape(a, s);
        }
        _ => s.push('?'),
    }
}

/// The shuffles two same-shaped expressions need as one: a splat per local
/// both read; `None` when they read two other locals that are not an
/// earlier pair's lanes in order (the module doc says why they are not
/// packed).
fn leaf_cost(a: &Code, b: &Code, lane: &BTreeMap<&str, (usize, usize)>) -> Option<usize> {
    let mut cost = Some(0);
    zip_leaves(a, b, &mut |x, y| {
        if let (Code::Var(x), Code::Var(y)) = (x, y) {
            if x == y {
                cost = cost.map(|c| c + 1);
            } else if !in_order(x, y, lane) {
                cost = None;
            }
        }
    });
    cost
}

/// `x` and `y` are lanes 0 and 1 of one earlier pair.
fn in_order(x: &str, y: &str, lane: &BTreeMap<&str, (usize, usize)>) -> bool {
    matches!((lane.get(x), lane.get(y)), (Some(&(p, 0)), Some(&(q, 1))) if p == q)
}

fn zip_leaves<'a>(a: &'a Code, b: &'a Code, f: &mut impl FnMut(&'a Code, &'a Code)) {
    match (a, b) {
        (Code::Sum(ts), Code::Sum(us)) => {
            for (t, u) in ts.iter().zip(us) {
                zip_leaves(&t.1, &u.1, f);
            }
        }
        (Code::Product(fs), Code::Product(gs)) => {
            for (x, y) in fs.iter().zip(gs) {
                zip_leaves(x, y, f);
            }
        }
        (Code::Div(a1, a2), Code::Div(b1, b2)) => {
            zip_leaves(a1, b1, f);
            zip_leaves(a2, b2, f);
        }
        (Code::Neg(x), Code::Neg(y)) => zip_leaves(x, y, f),
        (x, y) => f(x, y),
    }
}

/// The two-lane expression of two same-shaped (normalised) expressions.
fn lanes(a: &Code, b: &Code, lane: &BTreeMap<&str, (usize, usize)>, vectors: &[String]) -> Lanes {
    let both = |x: &Code, y: &Code| lanes(x, y, lane, vectors);
    match (a, b) {
        (Code::Num(x), Code::Num(y)) => Lanes::Constants(*x, *y),
        (Code::Var(x), Code::Var(y)) if in_order(x, y, lane) => {
            Lanes::Vector(vectors[lane[x.as_str()].0].clone())
        }
        (Code::Var(x), Code::Var(y)) if x == y => Lanes::Splat(x.clone()),
        (Code::Sum(ts), Code::Sum(us)) => Lanes::Sum(
            ts.iter()
                .zip(us)
                .map(|(t, u)| (t.0, both(&t.1, &u.1)))
                .collect(),
        ),
        (Code::Product(fs), Code::Product(gs)) => {
            Lanes::Product(fs.iter().zip(gs).map(|(x, y)| both(x, y)).collect())
        }
        (Code::Div(a1, a2), Code::Div(b1, b2)) => {
            Lanes::Div(Box::new(both(a1, b1)), Box::new(both(a2, b2)))
        }
        (Code::Neg(x), Code::Neg(y)) => Lanes::Neg(Box::new(both(x, y))),
        _ => unreachable!("paired expressions share a shape"),
    }
}

impl Lanes {
    /// Calls `f` with every leaf (vector, splat, constants).
    pub fn for_each_leaf(&self, f: &mut impl FnMut(&Lanes)) {
        match self {
            Lanes::Vector(_) | Lanes::Splat(_) | Lanes::Constants(..) => f(self),
            Lanes::Sum(ts) => ts.iter().for_each(|t| t.1.for_each_leaf(f)),
            Lanes::Product(fs) => fs.iter().for_each(|x| x.for_each_leaf(f)),
            Lanes::Div(a, b) => {
                a.for_each_leaf(f);
                b.for_each_leaf(f);
            }
            Lanes::Neg(a) => a.for_each_leaf(f),
        }
    }

    /// The expression as Rust source text on `f64x2` (which a body with
    /// pairs imports from `::symdyn`),
    /// parenthesised exactly as [`Code::write`] parenthesises the scalar
    /// expression, so that each lane groups its operations as it did.
    pub fn write(&self, out: &mut String) {
        let inner = |x: &Lanes, level: u8, out: &mut String| {
            if x.precedence() < level {
                out.push('(');
                x.write(out);
                out.push(')');
            } else {
                x.write(out);
            }
        };
        match self {
            Lanes::Vector(p) => out.push_str(p),
            Lanes::Splat(x) => out.push_str(&format!("f64x2::splat({x})")),
            Lanes::Constants(x, y) => {
                out.push_str("f64x2::new([");
                Code::Num(*x).write(out);
                out.push_str(", ");
                Code::Num(*y).write(out);
                out.push_str("])");
            }
            Lanes::Sum(ts) => {
                for (i, (negated, t)) in ts.iter().enumerate() {
                    match (i, negated) {
                        (0, false) => {}
                        (0, true) => out.push_str("- "),
                        (_, false) => out.push_str(" + "),
                        (_, true) => out.push_str(" - "),
                    }
                    inner(t, if *negated { 2 } else { 1 }, out);
                }
            }
            Lanes::Product(fs) => {
                for (i, x) in fs.iter().enumerate() {
                    if i > 0 {
                        out.push_str(" * ");
                    }
                    inner(x, 3, out);
                }
            }
            Lanes::Div(a, b) => {
                inner(a, 2, out);
                out.push_str(" / ");
                inner(b, 3, out);
            }
            Lanes::Neg(a) => {
                out.push_str("- ");
                inner(a, 3, out);
            }
        }
    }

    /// Operator precedence as printed (higher binds tighter), as
    /// `Code`'s.
    fn precedence(&self) -> u8 {
        match self {
            Lanes::Sum(ts) if ts.len() > 1 || ts.first().is_some_and(|t| t.0) => 1,
            Lanes::Product(_) | Lanes::Div(..) | Lanes::Neg(_) => 2,
            _ => 3,
        }
    }
}

#[cfg(test)]
mod tests;
