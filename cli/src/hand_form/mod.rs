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
//! `poly::MAX_TERMS` monomials is left to the engine's own printer.

mod poly;
mod print;

use std::cmp::Reverse;
use std::collections::{BTreeMap, HashMap};

use symdyn_expr::{Expr, Graph, Id, Node};

use crate::closed_form::is_inertial_symbol;
use poly::{Monomial, Poly, expand, monomial_product, pythagorean};
pub use print::number;
use print::{factors, print, print_coefficient};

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

/// A velocity monomial with its configuration groups, while arranging.
type VelocityGroup = (Monomial, BTreeMap<Monomial, Poly>);

fn arrange(g: &Graph, p: &Poly) -> Vec<Outer> {
    let mut by_velocity: BTreeMap<Vec<(String, i32)>, VelocityGroup> = BTreeMap::new();
    for (m, &c) in &p.0 {
        let (mut velocity, mut basis, mut parameters) = (Vec::new(), Vec::new(), Vec::new());
        for &(id, e) in m {
            match class(g, id) {
                Class::Velocity => velocity.push((id, e)),
                Class::Parameter => parameters.push((id, e)),
                _ => basis.push((id, e)),
            }
        }
        let key = velocity
            .iter()
            .map(|&(id, e)| (g.to_latex(id), -e))
            .collect();
        let entry = by_velocity
            .entry(key)
            .or_insert_with(|| (velocity.clone(), BTreeMap::new()));
        entry.1.entry(basis).or_default().add_term(parameters, c);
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
        assert_eq!(
            latex(g2).expect("small"),
            "\\left(m_{2} + m_{3}\\right) g_{0}"
        );
        let c23 = -(m3 * d3 * qd3 * q3.cos()) * Expr::rational(1, 2);
        assert_eq!(
            latex(c23).expect("small"),
            "-\\frac{m_{3}}{2} d_{3} \\dot{q}_{3} \\cos q_{3}"
        );
        // A number every term shares goes in front, like a factor.
        let g5 = (q1.cos() * q3.sin() + q1.sin()) * -0.0282528;
        assert_eq!(
            latex(g5).expect("small"),
            "-0.0282528 \\left(\\sin q_{1} + \\cos q_{1} \\sin q_{3}\\right)"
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
