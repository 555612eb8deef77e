//! Printing a grouped entry: signs, parentheses, coefficients with their
//! common numbers and parameters, factors in reading order.

use std::cmp::Reverse;

use symdyn_expr::{Graph, Id, Node, Num, Written, latex_name};

use super::poly::{Monomial, Poly, common_factor, divided, inverse, monomial_product};
use super::{Class, Group, Outer, class};
use crate::latex;

pub(super) fn print(g: &Graph, outers: &[Outer]) -> String {
    if outers.is_empty() {
        return "0".into();
    }
    let mut out = String::new();
    for (i, outer) in outers.iter().enumerate() {
        let (negative, body) = print_outer(g, outer);
        push_signed(&mut out, i == 0, negative, &body);
    }
    out
}

pub(super) fn push_signed(out: &mut String, first: bool, negative: bool, body: &str) {
    match (first, negative) {
        (true, true) => out.push('-'),
        (true, false) => {}
        (false, true) => out.push_str(" - "),
        (false, false) => out.push_str(" + "),
    }
    out.push_str(body);
}

/// One velocity group: its sign and its text.
pub(super) fn print_outer(g: &Graph, outer: &Outer) -> (bool, String) {
    if let [only] = &outer.groups[..] {
        let rest = monomial_product(&outer.velocity, &only.basis);
        let (negative, coefficient) =
            print_coefficient(g, &only.coefficient, false, rest.is_empty());
        let text = join_factors(&[coefficient, factors(g, &rest)]);
        return (negative, if text.is_empty() { "1".into() } else { text });
    }
    // Factors every term shares go in front: of the configuration
    // (`cos q_1 (…)`) and of the coefficients (`g_0 (…)`).
    let common = common_factor(outer.groups.iter().map(|grp| &grp.basis));
    let common_parameters =
        common_factor(outer.groups.iter().flat_map(|grp| grp.coefficient.0.keys()));
    let front = monomial_product(
        &monomial_product(&outer.velocity, &common),
        &common_parameters,
    );
    // One number every term has (`-0.0282528 (cos q_5 … + …)` of a numeric
    // robot): each coefficient a single term of that magnitude.
    let magnitude = |grp: &Group| match &grp.coefficient.0.values().collect::<Vec<_>>()[..] {
        [c] => Some(c.abs()),
        _ => None,
    };
    let shared = outer
        .groups
        .iter()
        .map(magnitude)
        .reduce(|a, b| a.filter(|&a| Some(a) == b))
        .flatten()
        .filter(|c| !c.is_one());
    let lead_negative = (!front.is_empty() || shared.is_some())
        && outer.groups[0]
            .coefficient
            .0
            .values()
            .all(|c| c.is_negative());
    let mut inner = String::new();
    for (i, grp) in outer.groups.iter().enumerate() {
        let mut coefficient = divided(&grp.coefficient, &common_parameters);
        if shared.is_some() {
            for c in coefficient.0.values_mut() {
                *c = if c.is_negative() {
                    Num::MINUS_ONE
                } else {
                    Num::ONE
                };
            }
        }
        let basis = monomial_product(&grp.basis, &inverse(&common));
        let (negative, coefficient) =
            print_coefficient(g, &coefficient, lead_negative, basis.is_empty());
        let text = join_factors(&[coefficient, factors(g, &basis)]);
        push_signed(
            &mut inner,
            i == 0,
            negative,
            if text.is_empty() { "1" } else { &text },
        );
    }
    if front.is_empty() && shared.is_none() {
        return (false, inner);
    }
    let number = shared.map_or(String::new(), |c| scaled(g, c, &Vec::new()));
    (
        lead_negative,
        format!(
            "{} \\left({inner}\\right)",
            join_factors(&[number, factors(g, &front)])
        ),
    )
}

pub(super) fn join_factors(parts: &[String]) -> String {
    parts
        .iter()
        .filter(|p| !p.is_empty())
        .cloned()
        .collect::<Vec<_>>()
        .join(" ")
}

/// A coefficient polynomial (numbers and parameters), negated first when
/// `negate`: its sign, and its text with the sign taken out (empty for
/// exactly 1). A sum is parenthesised unless it is `bare` (multiplied by
/// nothing) and positive.
pub(super) fn print_coefficient(g: &Graph, p: &Poly, negate: bool, bare: bool) -> (bool, String) {
    let sign = |c: Num| if negate { -c } else { c };
    let mut terms: Vec<(&Monomial, Num)> = p.0.iter().map(|(m, &c)| (m, sign(c))).collect();
    // A positive term leads when there is one (`I_yy − I_xx`), then by name.
    terms.sort_by_cached_key(|(m, c)| (c.is_negative(), parameter_order(g, m)));
    let negative = terms.iter().all(|(_, c)| c.is_negative());
    let flip = |c: Num| if negative { -c } else { c };
    if let [(m, c)] = &terms[..] {
        return (negative, scaled(g, flip(*c), m));
    }
    let common = common_factor(terms.iter().map(|(m, _)| *m));
    // A number every coefficient shares: an integer (`2 (I_xx − I_yy)`) or
    // one magnitude (`\frac{1}{2} (I_1 + I_2)`).
    let content = rational_content(terms.iter().map(|(_, c)| *c));
    let mut sum = String::new();
    for (i, (m, c)) in terms.iter().enumerate() {
        let mut c = flip(*c);
        if let Some(k) = content {
            c = c * k.recip().unwrap_or(Num::ONE);
        }
        let rest = monomial_product(m, &inverse(&common));
        let text = scaled(g, c.abs(), &rest);
        push_signed(
            &mut sum,
            i == 0,
            c.is_negative(),
            if text.is_empty() { "1" } else { &text },
        );
    }
    // Written as the engine writes constants: a spec's decimal stays a
    // decimal (0.0282528, not 8829/312500).
    let number = match content.map(Num::written) {
        Some(Written::Int(p)) => p.to_string(),
        Some(Written::Fraction(p, q)) => format!("\\frac{{{p}}}{{{q}}}"),
        Some(Written::Decimal(v)) => number(v),
        None => String::new(),
    };
    let grouped = if bare && !negative && common.is_empty() && number.is_empty() {
        sum
    } else {
        format!("\\left({sum}\\right)")
    };
    (
        negative,
        join_factors(&[number, grouped, factors(g, &common)]),
    )
}

/// The positive number other than 1 that every coefficient of `cs` is an
/// integer multiple of (all exact), when it is an integer or when every
/// coefficient has that magnitude.
pub(super) fn rational_content(cs: impl Iterator<Item = Num>) -> Option<Num> {
    let cs: Vec<Num> = cs.collect();
    let rationals: Option<Vec<(i64, i64)>> = cs
        .iter()
        .map(|c| match c {
            Num::Rat(p, q) => Some((p.abs(), *q)),
            Num::Float(_) => None,
        })
        .collect();
    let rationals = rationals?;
    let gcd = |mut a: i64, mut b: i64| {
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    };
    let first = *rationals.first()?;
    if rationals.iter().all(|&r| r == first) {
        return (first != (1, 1))
            .then(|| Num::rational(first.0, first.1))
            .flatten();
    }
    let integers = rationals.iter().all(|&(_, q)| q == 1);
    let k = rationals.iter().fold(0, |k, &(p, _)| gcd(k, p));
    (integers && k > 1).then(|| Num::int(k))
}

/// Sort key of a parameter monomial: masses, then centre-of-mass offsets,
/// inertias and gravity, each by name.
pub(super) fn parameter_order(g: &Graph, m: &Monomial) -> Vec<(u8, String, Reverse<i32>)> {
    let mut key: Vec<(u8, String, Reverse<i32>)> = m
        .iter()
        .map(|&(id, e)| {
            let name = g.to_latex(id);
            (parameter_rank(&name), name, Reverse(e))
        })
        .collect();
    key.sort();
    key
}

pub(super) fn parameter_rank(latex: &str) -> u8 {
    match latex.as_bytes().first() {
        Some(b'm') => 0,
        Some(b'c') => 1,
        Some(b'I') => 2,
        _ => 3,
    }
}

/// `c · m` for `c ≥ 0` with the number's denominator under the parameters
/// (`\frac{m_3}{2}`); empty for `1 · 1`.
pub(super) fn scaled(g: &Graph, c: Num, m: &Monomial) -> String {
    let c = c.abs();
    let body = factors(g, m);
    match c.written() {
        Written::Int(1) => body,
        Written::Int(p) => join_factors(&[p.to_string(), body]),
        Written::Fraction(p, q) => {
            let numerator = match (p, body.is_empty()) {
                (1, false) => body,
                (_, _) => join_factors(&[p.to_string(), body]),
            };
            format!("\\frac{{{numerator}}}{{{q}}}")
        }
        Written::Decimal(v) => join_factors(&[number(v), body]),
    }
}

/// A decimal constant: six significant digits, `a \cdot 10^{b}` outside
/// 1e-4 ≤ |x| < 1e6 with the mantissa rounded before it is normalised (no
/// `10 \cdot 10^{-5}`).
pub fn number(x: f64) -> String {
    let text = if x != 0.0 && x.is_finite() && !(1e-4..1e6).contains(&x.abs()) {
        latex::scientific(x, 6)
    } else {
        latex::number(x)
    };
    match text.split_once('e') {
        Some((mantissa, exponent)) => {
            let exponent = exponent.trim_start_matches('+');
            if mantissa == "1" {
                format!("10^{{{exponent}}}")
            } else {
                format!("{mantissa} \\cdot 10^{{{exponent}}}")
            }
        }
        None => text,
    }
}

/// The product of `m`'s atoms in reading order (parameters, lengths,
/// velocities, joint variables, functions), negative powers under a
/// fraction bar.
pub(super) fn factors(g: &Graph, m: &Monomial) -> String {
    let mut sorted: Vec<(Class, u8, String, Id, i32)> = m
        .iter()
        .map(|&(id, e)| {
            let name = g.to_latex(id);
            (class(g, id), parameter_rank(&name), name, id, e)
        })
        .collect();
    sorted.sort();
    let power = |id: Id, e: i32| atom(g, id, e);
    let numerator: Vec<String> = sorted
        .iter()
        .filter(|f| f.4 > 0)
        .map(|f| power(f.3, f.4))
        .collect();
    let denominator: Vec<String> = sorted
        .iter()
        .filter(|f| f.4 < 0)
        .map(|f| power(f.3, -f.4))
        .collect();
    if denominator.is_empty() {
        numerator.join(" ")
    } else {
        let top = if numerator.is_empty() {
            "1".to_string()
        } else {
            numerator.join(" ")
        };
        format!("\\frac{{{top}}}{{{}}}", denominator.join(" "))
    }
}

/// `atomᵉ`: `\sin^{2} q_{3}` for a function of one symbol, `\cos(q_{2} +
/// q_{3})` otherwise, `d_{1}^{2}`, a sum in parentheses.
pub(super) fn atom(g: &Graph, id: Id, e: i32) -> String {
    let exponent = if e == 1 {
        String::new()
    } else {
        format!("^{{{e}}}")
    };
    let call = |name: &str, x: Id| {
        let argument = g.to_latex(x);
        match g.node(x) {
            Node::Sym(_) => format!("\\{name}{exponent} {argument}"),
            _ => format!("\\{name}{exponent}({argument})"),
        }
    };
    match g.node(id) {
        Node::Sin(x) => call("sin", *x),
        Node::Cos(x) => call("cos", *x),
        Node::Sym(s) => format!("{}{exponent}", latex_name(g.name(*s))),
        Node::Add(..) => format!("\\left({}\\right){exponent}", g.to_latex(id)),
        _ if e == 1 => g.to_latex(id),
        _ => format!("{{{}}}{exponent}", g.to_latex(id)),
    }
}
