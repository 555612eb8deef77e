//! Arithmetic rules: expansion of products of sums, so that like terms meet.

use crate::graph::Graph;
use crate::node::{Id, Node};
use crate::num::Num;

/// An expansion that would produce more terms than this is not done.
pub const MAX_EXPANDED_TERMS: usize = 256;

/// A product whose full expansion has more monomials than this stays
/// factored (a long kinematic chain is exponential when expanded).
pub const MAX_MONOMIALS: u64 = 32;

/// The number of monomials of the full expansion of `id`, saturating.
pub fn monomials(g: &mut Graph, id: Id) -> u64 {
    if let Some(&n) = g.monomials_memo.get(&id) {
        return n;
    }
    let n = match g.node(id).clone() {
        Node::Add(c, ts) => ts.iter().fold(u64::from(!c.is_zero()), |acc, &(t, _)| {
            acc.saturating_add(monomials(g, t))
        }),
        Node::Mul(_, fs) => fs.iter().fold(1u64, |acc, &(f, e)| {
            let m = if e > 0 {
                monomials(g, f).saturating_pow(e as u32)
            } else {
                1
            };
            acc.saturating_mul(m)
        }),
        _ => 1,
    };
    g.monomials_memo.insert(id, n);
    n
}

/// `c·(a + b) + x → c·a + c·b + x`: a scaled sum term is flattened.
pub fn expand_scaled_sum(g: &mut Graph, id: Id) -> Option<Id> {
    let Node::Add(c, ts) = g.node(id).clone() else {
        return None;
    };
    if !ts.iter().any(|&(t, _)| matches!(g.node(t), Node::Add(..))) {
        return None;
    }
    let mut constant = c;
    let mut parts: Vec<(Id, Num)> = Vec::with_capacity(ts.len() * 2);
    for &(t, k) in ts.iter() {
        match g.node(t).clone() {
            Node::Add(ci, inner) => {
                constant = constant + ci * k;
                parts.extend(inner.iter().map(|&(u, ku)| (u, ku * k)));
            }
            _ => parts.push((t, k)),
        }
    }
    if parts.len() > MAX_EXPANDED_TERMS {
        return None;
    }
    // Terms of an inner sum are never sums with unit coefficient, so the
    // canonical sum keeps this flat unless an inner term is itself scaled.
    Some(g.sum(constant, &parts))
}

/// `x·(a + b)ⁿ → x·a·(a + b)ⁿ⁻¹ + x·b·(a + b)ⁿ⁻¹` (also `c·(a + b)`, kept as a
/// product at construction): distributes over the first sum factor.
pub fn expand_product(g: &mut Graph, id: Id) -> Option<Id> {
    let Node::Mul(c, fs) = g.node(id).clone() else {
        return None;
    };
    if monomials(g, id) > MAX_MONOMIALS {
        return None;
    }
    let (i, s) = fs
        .iter()
        .enumerate()
        .find(|(_, f)| f.1 >= 1 && f.1 <= 8 && matches!(g.node(f.0), Node::Add(..)))
        .map(|(i, f)| (i, f.0))?;
    let Node::Add(cs, ts) = g.node(s).clone() else {
        return None;
    };
    let sum_factors = fs
        .iter()
        .filter(|f| matches!(g.node(f.0), Node::Add(..)))
        .count();
    if ts.len() + usize::from(!cs.is_zero()) > MAX_EXPANDED_TERMS || sum_factors > 8 {
        return None;
    }
    let mut rest = fs.to_vec();
    rest[i].1 -= 1;
    let mut parts: Vec<(Id, Num)> = Vec::with_capacity(ts.len() + 1);
    if !cs.is_zero() {
        let p = g.product(Num::ONE, &rest);
        parts.push((p, cs * c));
    }
    for &(t, k) in ts.iter() {
        let mut factors = rest.clone();
        factors.push((t, 1));
        let p = g.product(Num::ONE, &factors);
        parts.push((p, k * c));
    }
    Some(g.sum(Num::ZERO, &parts))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::handle::Expr;
    use crate::simplify::testing::apply;

    #[test]
    fn expansion_table() {
        let (a, b, x) = (Expr::sym("a"), Expr::sym("b"), Expr::sym("x"));
        // (input, result of one application); None: the rule does not apply.
        let table: Vec<(Expr, Option<Expr>)> = vec![
            (x * (a + b), Some(Expr::sum_of(&[x * a, x * b]))),
            ((a + b) * 3.0, Some(Expr::sum_of(&[a * 3.0, b * 3.0]))),
            (x * a, None),
            (
                (a + 1.0).powi(2),
                Some(Expr::sum_of(&[(a + 1.0) * a, a + 1.0])),
            ),
            ((a + b).powi(-1), None),
        ];
        for (e, expected) in table {
            assert_eq!(apply(expand_product, e), expected, "expand_product({e})");
        }
        let scaled = (a + b) * 2.0 + x;
        let Some(flat) = apply(expand_scaled_sum, scaled) else {
            panic!("applies")
        };
        let Node::Add(_, ts) = flat.node() else {
            panic!("a sum")
        };
        assert_eq!(ts.len(), 3);
        assert_eq!(apply(expand_scaled_sum, a + b), None);
    }
}
