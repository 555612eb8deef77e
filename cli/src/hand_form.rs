//! The closed forms written the way a hand derivation writes them.
//!
//! The engine prints a sum in the order its terms were made. A textbook (and
//! the study) writes an entry of `B` or `C` collected instead: by the
//! velocities first (`q̇_3 (…)`), then by the lengths and the sines and
//! cosines of the configuration, each with its inertial coefficient
//! (`(m_1/4 + m_2 + m_3) d_1²`), a factor common to every term in front
//! (`cos q_1 (d_1 − d_3 sin q_3)`), and with `cos² = 1 − sin²` where that
//! leaves fewer terms (the study's `B_11` has only `sin² q_3`).
//!
//! Stages: expand the entry into monomials over its atoms (symbols, sines,
//! cosines, and any other function kept whole), classify each atom,
//! arrange the monomials in groups, print. An entry that expands past
//! [`MAX_TERMS`] monomials is left to the engine's own printer.

use std::cmp::Reverse;
use std::collections::{BTreeMap, HashMap};

use symdyn_expr::{Expr, Graph, Id, Node, Num, latex_name};

use crate::closed_form::is_inertial_symbol;
use crate::latex;

/// Most monomials an entry is expanded into before the engine's printer is
/// used instead (an expansion can be exponential in a long chain).
const MAX_TERMS: usize = 2000;

/// `Π atomᵉ`, sorted by atom id, no zero exponent.
type Monomial = Vec<(Id, i32)>;

/// A polynomial in atoms (negative exponents allowed).
#[derive(Clone, Debug, Default)]
struct Poly(BTreeMap<Monomial, Num>);

impl Poly {
    fn constant(c: Num) -> Poly {
        let mut p = Poly::default();
        p.add_term(Vec::new(), c);
        p
    }

    fn atom(id: Id, e: i32) -> Poly {
        let mut p = Poly::default();
        p.add_term(vec![(id, e)], Num::ONE);
        p
    }

    fn add_term(&mut self, m: Monomial, c: Num) {
        let sum = self.0.get(&m).map_or(c, |&old| old + c);
        if sum.is_zero() {
            self.0.remove(&m);
        } else {
            self.0.insert(m, sum);
        }
    }

    fn add_scaled(&mut self, other: &Poly, k: Num) {
        for (m, &c) in &other.0 {
            self.add_term(m.clone(), c * k);
        }
    }

    fn mul(&self, other: &Poly) -> Option<Poly> {
        if self.0.len().saturating_mul(other.0.len()) > MAX_TERMS * 8 {
            return None;
        }
        let mut out = Poly::default();
        for (a, &ca) in &self.0 {
            for (b, &cb) in &other.0 {
                out.add_term(monomial_product(a, b), ca * cb);
            }
        }
        (out.0.len() <= MAX_TERMS).then_some(out)
    }

    fn is_exact(&self) -> bool {
        self.0.values().all(|c| c.is_exact())
    }
}

fn monomial_product(a: &Monomial, b: &Monomial) -> Monomial {
    let mut out: BTreeMap<Id, i32> = a.iter().copied().collect();
    for &(id, e) in b {
        *out.entry(id).or_insert(0) += e;
    }
    out.into_iter().filter(|&(_, e)| e != 0).collect()
}

/// `id` expanded into monomials; `None` past [`MAX_TERMS`].
fn expand(g: &Graph, id: Id, memo: &mut HashMap<Id, Poly>) -> Option<Poly> {
    if let Some(p) = memo.get(&id) {
        return Some(p.clone());
    }
    let p = match g.node(id) {
        Node::Num(c) => Poly::constant(*c),
        Node::Add(c, terms) => {
            let mut p = Poly::constant(*c);
            for &(t, k) in terms.iter() {
                let t = expand(g, t, memo)?;
                p.add_scaled(&t, k);
                if p.0.len() > MAX_TERMS {
                    return None;
                }
            }
            p
        }
        Node::Mul(c, factors) => {
            let mut p = Poly::constant(*c);
            for &(f, e) in factors.iter() {
                let fp = if e > 0 {
                    let base = expand(g, f, memo)?;
                    let mut power = base.clone();
                    for _ in 1..e {
                        power = power.mul(&base)?;
                    }
                    power
                } else {
                    // A denominator stays one atom (a sum under a fraction bar
                    // is not expanded).
                    Poly::atom(f, e)
                };
                p = p.mul(&fp)?;
            }
            p
        }
        _ => Poly::atom(id, 1),
    };
    memo.insert(id, p.clone());
    Some(p)
}

/// `cos²ᵏ x → (1 − sin² x)ᵏ` wherever `sin x` exists in the graph.
fn pythagorean(g: &Graph, p: &Poly) -> Option<Poly> {
    let mut out = Poly::default();
    for (m, &c) in &p.0 {
        let mut term = Poly::constant(c);
        for &(id, e) in m {
            let sine = match g.node(id) {
                Node::Cos(x) if e >= 2 => g.find_node(&Node::Sin(*x)),
                _ => None,
            };
            let factor = match sine {
                Some(s) => {
                    let mut one_minus = Poly::constant(Num::ONE);
                    one_minus.add_term(vec![(s, 2)], Num::MINUS_ONE);
                    let mut f = Poly::constant(Num::ONE);
                    for _ in 0..e / 2 {
                        f = f.mul(&one_minus)?;
                    }
                    if e % 2 == 1 {
                        f = f.mul(&Poly::atom(id, 1))?;
                    }
                    f
                }
                None => Poly::atom(id, e),
            };
            term = term.mul(&factor)?;
        }
        out.add_scaled(&term, Num::ONE);
    }
    Some(out)
}

/// What an atom is to the reader, in the order the factors of a term are
/// written.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Class {
    /// A mass, inertia, centre-of-mass offset, gravity (the coefficients).
    Parameter,
    /// A length of the chain.
    Length,
    /// A joint velocity `q̇_i`.
    Velocity,
    /// A joint variable appearing outside a function (prismatic `q_i`).
    Joint,
    /// A sine, cosine or other function.
    Function,
}

fn class(g: &Graph, id: Id) -> Class {
    match g.node(id) {
        Node::Sym(s) => {
            let name = g.name(*s);
            let joint = |prefix: &str| {
                name.strip_prefix(prefix)
                    .is_some_and(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()))
            };
            if joint("qd") || joint("qdd") {
                Class::Velocity
            } else if joint("q") {
                Class::Joint
            } else if is_inertial_symbol(name) {
                Class::Parameter
            } else {
                Class::Length
            }
        }
        Node::Pi => Class::Parameter,
        _ => Class::Function,
    }
}

/// Terms sharing a configuration part (`basis`): `coefficient · basis`.
#[derive(Debug)]
struct Group {
    basis: Monomial,
    coefficient: Poly,
}

/// Groups sharing a velocity monomial.
#[derive(Debug)]
struct Outer {
    velocity: Monomial,
    groups: Vec<Group>,
}

fn arrange(g: &Graph, p: &Poly) -> Vec<Outer> {
    let mut by_velocity: BTreeMap<Vec<(String, i32)>, (Monomial, BTreeMap<Monomial, Poly>)> =
        BTreeMap::new();
    for (m, &c) in &p.0 {
        let (mut velocity, mut basis, mut parameters) = (Vec::new(), Vec::new(), Vec::new());
        for &(id, e) in m {
            match class(g, id) {
                Class::Velocity => velocity.push((id, e)),
                Class::Parameter => parameters.push((id, e)),
                _ => basis.push((id, e)),
            }
        }
        let key = velocity.iter().map(|&(id, e)| (g.to_latex(id), -e)).collect();
        let entry = by_velocity
            .entry(key)
            .or_insert_with(|| (velocity.clone(), BTreeMap::new()));
        entry
            .1
            .entry(basis)
            .or_default()
            .add_term(parameters, c);
    }
    by_velocity
        .into_values()
        .map(|(velocity, groups)| {
            let mut groups: Vec<Group> = groups
                .into_iter()
                .filter(|(_, c)| !c.0.is_empty())
                .map(|(basis, coefficient)| Group { basis, coefficient })
                .collect();
            groups.sort_by_cached_key(|grp| basis_order(g, &grp.basis));
            Outer { velocity, groups }
        })
        .filter(|o| !o.groups.is_empty())
        .collect()
}

/// Sort key of a configuration monomial: highest total length degree
/// first (`d_1²` before `d_1 d_3` before `d_3²`), then by joint variables
/// and functions of rising degree, the constant last.
type BasisKey = (bool, Reverse<i32>, Vec<(String, Reverse<i32>)>, i32, String);

fn basis_order(g: &Graph, basis: &Monomial) -> BasisKey {
    let mut lengths = Vec::new();
    let (mut length_degree, mut other_degree, mut other) = (0, 0, String::new());
    for &(id, e) in basis {
        if class(g, id) == Class::Length {
            length_degree += e;
            lengths.push((g.to_latex(id), Reverse(e)));
        } else {
            other_degree += e;
            other.push_str(&g.to_latex(id));
        }
    }
    lengths.sort();
    (
        basis.is_empty(),
        Reverse(length_degree),
        lengths,
        other_degree,
        other,
    )
}

/// The entry `e` written like a hand derivation, or `None` when it is too
/// large to expand (the caller prints it as the engine does).
pub fn latex(e: Expr) -> Option<String> {
    symdyn_expr::with_graph(|g| Some(print(g, &arranged(g, e)?)))
}

/// One term of an entry as [`latex`] writes it: what multiplies the
/// coefficient (velocities, lengths, sines and cosines), the coefficient,
/// and the coefficient's value with the parameters of `env`.
#[derive(Clone, Debug, PartialEq)]
pub struct Term {
    /// The velocity and configuration part, LaTeX (empty for a constant).
    pub basis: String,
    /// The coefficient with its sign, LaTeX.
    pub coefficient: String,
    /// The coefficient's value; `None` if a parameter is missing from `env`.
    pub value: Option<f64>,
}

/// The terms of `e` in [`latex`]'s grouping, or `None` when it is too large.
pub fn terms(e: Expr, env: &symdyn_expr::Env) -> Option<Vec<Term>> {
    symdyn_expr::with_graph(|g| {
        let outers = arranged(g, e)?;
        let mut out = Vec::new();
        for outer in &outers {
            for grp in &outer.groups {
                let basis = monomial_product(&outer.velocity, &grp.basis);
                let (negative, text) = print_coefficient(g, &grp.coefficient, false, true);
                let text = if text.is_empty() { "1".into() } else { text };
                let value = grp.coefficient.0.iter().try_fold(0.0, |sum, (m, c)| {
                    let product = m.iter().try_fold(c.to_f64(), |p, &(id, e)| {
                        let v = match g.node(id) {
                            Node::Sym(s) => env.get(g.name(*s))?,
                            Node::Pi => std::f64::consts::PI,
                            _ => return None,
                        };
                        Some(p * v.powi(e))
                    })?;
                    Some(sum + product)
                });
                out.push(Term {
                    basis: factors(g, &basis),
                    coefficient: if negative { format!("-{text}") } else { text },
                    value,
                });
            }
        }
        Some(out)
    })
}

/// `e` expanded and grouped; `cos² = 1 − sin²` where it leaves no more
/// terms, on exact coefficients only (on floats it would trade two terms
/// for a rounding residue).
fn arranged(g: &Graph, e: Expr) -> Option<Vec<Outer>> {
    let expanded = expand(g, e.id(), &mut HashMap::new())?;
    let outers = arrange(g, &expanded);
    if expanded.is_exact()
        && let Some(rewritten) = pythagorean(g, &expanded)
    {
        let alternative = arrange(g, &rewritten);
        if group_count(&alternative) <= group_count(&outers) {
            return Some(alternative);
        }
    }
    Some(outers)
}

fn group_count(outers: &[Outer]) -> usize {
    outers.iter().map(|o| o.groups.len()).sum()
}

fn print(g: &Graph, outers: &[Outer]) -> String {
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

fn push_signed(out: &mut String, first: bool, negative: bool, body: &str) {
    match (first, negative) {
        (true, true) => out.push('-'),
        (true, false) => {}
        (false, true) => out.push_str(" - "),
        (false, false) => out.push_str(" + "),
    }
    out.push_str(body);
}

/// One velocity group: its sign and its text.
fn print_outer(g: &Graph, outer: &Outer) -> (bool, String) {
    if let [only] = &outer.groups[..] {
        let rest = monomial_product(&outer.velocity, &only.basis);
        let (negative, coefficient) = print_coefficient(g, &only.coefficient, false, rest.is_empty());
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
    let lead_negative = !front.is_empty()
        && outer.groups[0]
            .coefficient
            .0
            .values()
            .all(|c| c.is_negative());
    let mut inner = String::new();
    for (i, grp) in outer.groups.iter().enumerate() {
        let coefficient = divided(&grp.coefficient, &common_parameters);
        let basis = monomial_product(&grp.basis, &inverse(&common));
        let (negative, coefficient) = print_coefficient(g, &coefficient, lead_negative, basis.is_empty());
        let text = join_factors(&[coefficient, factors(g, &basis)]);
        push_signed(
            &mut inner,
            i == 0,
            negative,
            if text.is_empty() { "1" } else { &text },
        );
    }
    if front.is_empty() {
        return (false, inner);
    }
    (
        lead_negative,
        format!("{} \\left({inner}\\right)", factors(g, &front)),
    )
}

/// `p / m` for a monomial `m` dividing every term.
fn divided(p: &Poly, m: &Monomial) -> Poly {
    let inv = inverse(m);
    let mut out = Poly::default();
    for (k, &c) in &p.0 {
        out.add_term(monomial_product(k, &inv), c);
    }
    out
}

fn inverse(m: &Monomial) -> Monomial {
    m.iter().map(|&(id, e)| (id, -e)).collect()
}

/// The atoms every monomial has, each to its lowest positive power.
fn common_factor<'a>(monomials: impl Iterator<Item = &'a Monomial>) -> Monomial {
    let mut common: Option<BTreeMap<Id, i32>> = None;
    for m in monomials {
        let here: BTreeMap<Id, i32> = m.iter().copied().filter(|&(_, e)| e > 0).collect();
        common = Some(match common {
            None => here,
            Some(c) => c
                .into_iter()
                .filter_map(|(id, e)| here.get(&id).map(|&h| (id, e.min(h))))
                .collect(),
        });
    }
    common.unwrap_or_default().into_iter().collect()
}

fn join_factors(parts: &[String]) -> String {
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
fn print_coefficient(g: &Graph, p: &Poly, negate: bool, bare: bool) -> (bool, String) {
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
    let number = match content {
        Some(Num::Rat(p, 1)) => p.to_string(),
        Some(Num::Rat(p, q)) => format!("\\frac{{{p}}}{{{q}}}"),
        _ => String::new(),
    };
    let grouped = if bare && !negative && common.is_empty() && number.is_empty() {
        sum
    } else {
        format!("\\left({sum}\\right)")
    };
    (negative, join_factors(&[number, grouped, factors(g, &common)]))
}

/// The positive number other than 1 that every coefficient of `cs` is an
/// integer multiple of (all exact), when it is an integer or when every
/// coefficient has that magnitude.
fn rational_content(cs: impl Iterator<Item = Num>) -> Option<Num> {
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
        return (first != (1, 1)).then(|| Num::rational(first.0, first.1)).flatten();
    }
    let integers = rationals.iter().all(|&(_, q)| q == 1);
    let k = rationals.iter().fold(0, |k, &(p, _)| gcd(k, p));
    (integers && k > 1).then(|| Num::int(k))
}

/// Sort key of a parameter monomial: masses, then centre-of-mass offsets,
/// inertias and gravity, each by name.
fn parameter_order(g: &Graph, m: &Monomial) -> Vec<(u8, String, Reverse<i32>)> {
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

fn parameter_rank(latex: &str) -> u8 {
    match latex.as_bytes().first() {
        Some(b'm') => 0,
        Some(b'c') => 1,
        Some(b'I') => 2,
        _ => 3,
    }
}

/// `c · m` for `c ≥ 0` with the number's denominator under the parameters
/// (`\frac{m_3}{2}`); empty for `1 · 1`.
fn scaled(g: &Graph, c: Num, m: &Monomial) -> String {
    let c = c.abs();
    let body = factors(g, m);
    match c {
        Num::Rat(p, 1) if p == 1 => body,
        Num::Rat(p, 1) => join_factors(&[p.to_string(), body]),
        Num::Rat(p, q) => {
            let numerator = match (p, body.is_empty()) {
                (1, false) => body,
                (_, _) => join_factors(&[p.to_string(), body]),
            };
            format!("\\frac{{{numerator}}}{{{q}}}")
        }
        Num::Float(v) => join_factors(&[number(v), body]),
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
fn factors(g: &Graph, m: &Monomial) -> String {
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
fn atom(g: &Graph, id: Id, e: i32) -> String {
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

#[cfg(test)]
mod tests {
    use super::*;

    fn s(name: &str) -> Expr {
        Expr::sym(name)
    }

    #[test]
    fn the_studys_inertia_entry_is_collected_by_lengths_with_sin_squared_only() {
        symdyn_expr::reset();
        let (m1, m2, m3) = (s("m1"), s("m2"), s("m3"));
        let (d1, d3, q3) = (s("d1"), s("d3"), s("q3"));
        let (i3xx, i3yy) = (s("I_3xx"), s("I_3yy"));
        let (sn, cs) = q3.sin_cos();
        // B_11 of the study arm as the derivation builds it.
        let b11 = m1 * d1 * d1 * Expr::rational(1, 4)
            + (m2 + m3) * d1 * d1
            + i3xx * cs * cs
            + i3yy * sn * sn
            + m3 * d3 * d3 * sn * sn * Expr::rational(1, 4)
            - m3 * d1 * d3 * sn;
        assert_eq!(
            latex(b11).expect("small"),
            "\\left(\\frac{m_{1}}{4} + m_{2} + m_{3}\\right) d_{1}^{2} - m_{3} d_{1} d_{3} \\sin q_{3} + \\frac{m_{3}}{4} d_{3}^{2} \\sin^{2} q_{3} + \\left(I_{3yy} - I_{3xx}\\right) \\sin^{2} q_{3} + I_{3xx}"
        );
    }

    #[test]
    fn common_factors_and_velocities_are_taken_out() {
        symdyn_expr::reset();
        let (d1, d3, q1, q3, qd3, m3) = (s("d1"), s("d3"), s("q1"), s("q3"), s("qd3"), s("m3"));
        // p_E,x = cos q1 (d1 − d3 sin q3), as the study factors it.
        let x = d1 * q1.cos() - d3 * q1.cos() * q3.sin();
        assert_eq!(
            latex(x).expect("small"),
            "\\cos q_{1} \\left(d_{1} - d_{3} \\sin q_{3}\\right)"
        );
        // J_11 = −sin q1 (d1 − d3 sin q3): the lead sign goes in front.
        let j = d3 * q1.sin() * q3.sin() - d1 * q1.sin();
        assert_eq!(
            latex(j).expect("small"),
            "-\\sin q_{1} \\left(d_{1} - d_{3} \\sin q_{3}\\right)"
        );
        // (m2 + m3) g0 and a velocity in front of a single term.
        let g2 = s("m2") * s("g0") + m3 * s("g0");
        assert_eq!(latex(g2).expect("small"), "\\left(m_{2} + m_{3}\\right) g_{0}");
        let c23 = -(m3 * d3 * qd3 * q3.cos()) * Expr::rational(1, 2);
        assert_eq!(
            latex(c23).expect("small"),
            "-\\frac{m_{3}}{2} d_{3} \\dot{q}_{3} \\cos q_{3}"
        );
        assert_eq!(latex(Expr::int(0)).expect("small"), "0");
        assert_eq!(latex(Expr::int(1)).expect("small"), "1");
    }

    #[test]
    fn decimals_are_rounded_before_they_are_normalised() {
        assert_eq!(number(9.999999999e-5), "10^{-4}");
        assert_eq!(number(5.8464e-5), "5.8464 \\cdot 10^{-5}");
        assert_eq!(number(0.00020216), "0.00020216");
        assert_eq!(number(-2.5e7), "-2.5 \\cdot 10^{7}");
    }
}
