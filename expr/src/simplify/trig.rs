//! Trigonometric rules: `sin² + cos² = 1` (also under common factors and
//! against a bare term), and the final collection of a sum by its
//! trigonometric monomials.

use rustc_hash::FxHashMap;

use crate::graph::Graph;
use crate::node::{Id, Node};
use crate::num::Num;

/// Coefficients that agree to this relative tolerance pair up in
/// `sin² + cos² = 1` (floats computed along different paths differ by ulps).
const COEF_TOL: f64 = 1e-12;

/// The factors of a sum term (`x` alone is `x¹`).
pub(crate) fn factors(g: &Graph, t: Id) -> Vec<(Id, i32)> {
    match g.node(t) {
        Node::Mul(c, fs) if c.is_one() => fs.to_vec(),
        _ => vec![(t, 1)],
    }
}

/// A sum node's constant, its terms, and each term's position and
/// coefficient by term (to find a partner term in one look-up).
type IndexedSum = (Num, Vec<(Id, Num)>, FxHashMap<Id, (usize, Num)>);

fn indexed_sum(g: &Graph, id: Id) -> Option<IndexedSum> {
    let Node::Add(c, ts) = g.node(id) else {
        return None;
    };
    let index = ts
        .iter()
        .enumerate()
        .map(|(i, &(t, k))| (t, (i, k)))
        .collect();
    Some((*c, ts.to_vec(), index))
}

/// In a sum: `k·R·sin²x + k·R·cos²x → k·R`, `k·R − k·R·sin²x → k·R·cos²x`
/// and `k·R − k·R·cos²x → k·R·sin²x` (R any common factor, possibly 1).
pub fn pythagoras(g: &mut Graph, id: Id) -> Option<Id> {
    let (c, ts, index) = indexed_sum(g, id)?;
    for (i, &(t, k)) in ts.iter().enumerate() {
        let fs = factors(g, t);
        for (j, &(f, e)) in fs.iter().enumerate() {
            if e < 2 {
                continue;
            }
            let other = match *g.node(f) {
                Node::Sin(x) => g.find_node(&Node::Cos(x)),
                Node::Cos(x) => g.find_node(&Node::Sin(x)),
                _ => continue,
            };
            let Some(other) = other else { continue };
            let mut rest_fs = fs.clone();
            rest_fs[j].1 -= 2;
            let rest = g.product(Num::ONE, &rest_fs);
            let mut partner_fs = rest_fs.clone();
            partner_fs.push((other, 2));
            let partner = g.product(Num::ONE, &partner_fs);
            let mut parts: Vec<(Id, Num)> = ts.iter().map(|&(u, ku)| (u, ku)).collect();
            let mut constant = c;
            // k·R·s² + k·R·c² = k·R
            if let Some(&(pi, kp)) = index.get(&partner)
                && pi != i
                && kp.approx_eq(k, COEF_TOL)
            {
                parts[i] = (rest, k);
                parts[pi].1 = Num::ZERO;
                return Some(g.sum(constant, &parts));
            }
            // k·R·s² + kp·R·c² = kp·R + (k − kp)·R·s² when kp·R merges
            // with a term already there (one term fewer).
            if matches!(g.node(f), Node::Sin(_))
                && let Some(&(pi, kp)) = index.get(&partner)
                && pi != i
            {
                let merges = g.as_num(rest).is_some() || index.contains_key(&rest);
                if merges {
                    parts[i].1 = k - kp;
                    parts[pi].1 = Num::ZERO;
                    parts.push((rest, kp));
                    return Some(g.sum(constant, &parts));
                }
            }
            // k·R − k·R·s² = k·R·c²
            if let Some(n) = g.as_num(rest) {
                if c.approx_eq(-(k * n), COEF_TOL) && !c.is_zero() {
                    constant = Num::ZERO;
                    parts[i] = (partner, -k);
                    return Some(g.sum(constant, &parts));
                }
            } else if let Some(&(ri, kr)) = index.get(&rest)
                && ri != i
                && kr.approx_eq(-k, COEF_TOL)
            {
                parts[i] = (partner, kr);
                parts[ri].1 = Num::ZERO;
                return Some(g.sum(constant, &parts));
            }
        }
    }
    None
}

/// Sums of two products of sines and cosines with a common factor `R`:
/// `sin a sin b + cos a cos b → cos(a − b)`, `cos a cos b − sin a sin b →
/// cos(a + b)`, `sin a cos b + cos a sin b → sin(a + b)`,
/// `sin a cos b − cos a sin b → sin(a − b)` (the serial-arm `cos q₂` out of
/// `q₁` and `q₁ + q₂`).
pub fn angle_sum(g: &mut Graph, id: Id) -> Option<Id> {
    let (c, ts, index) = indexed_sum(g, id)?;
    for (i, &(t, k)) in ts.iter().enumerate() {
        let fs = factors(g, t);
        for (ju, &(u, _)) in fs.iter().enumerate() {
            let Node::Sin(a) = *g.node(u) else { continue };
            for (jv, &(v, _)) in fs.iter().enumerate() {
                if jv == ju {
                    continue;
                }
                let (b, v_is_sin) = match *g.node(v) {
                    Node::Sin(b) => (b, true),
                    Node::Cos(b) => (b, false),
                    _ => continue,
                };
                // The partner term swaps sin ↔ cos in both factors.
                let (Some(cos_a), other_b) = (
                    g.find_node(&Node::Cos(a)),
                    g.find_node(&if v_is_sin { Node::Cos(b) } else { Node::Sin(b) }),
                ) else {
                    continue;
                };
                let Some(other_b) = other_b else { continue };
                let mut rest_fs = fs.clone();
                rest_fs[ju].1 -= 1;
                rest_fs[jv].1 -= 1;
                let rest = g.product(Num::ONE, &rest_fs);
                let mut partner_fs = rest_fs.clone();
                partner_fs.push((cos_a, 1));
                partner_fs.push((other_b, 1));
                let partner = g.product(Num::ONE, &partner_fs);
                let Some(&(pi, kp)) = index.get(&partner) else {
                    continue;
                };
                if pi == i {
                    continue;
                }
                let same = kp.approx_eq(k, COEF_TOL);
                let opposite = kp.approx_eq(-k, COEF_TOL);
                if !same && !opposite {
                    continue;
                }
                let (angle, value, coef) = match (v_is_sin, same) {
                    // k (sin a sin b + cos a cos b) = k cos(a − b)
                    (true, true) => (g.sub(a, b), false, k),
                    // kp (cos a cos b − sin a sin b) = kp cos(a + b)
                    (true, false) => (g.add(a, b), false, kp),
                    // k (sin a cos b + cos a sin b) = k sin(a + b)
                    (false, true) => (g.add(a, b), true, k),
                    // k (sin a cos b − cos a sin b) = k sin(a − b)
                    (false, false) => (g.sub(a, b), true, k),
                };
                let f = if value { g.sin(angle) } else { g.cos(angle) };
                let term = g.mul(rest, f);
                let mut parts: Vec<(Id, Num)> = ts.to_vec();
                parts[i] = (term, coef);
                parts[pi].1 = Num::ZERO;
                return Some(g.sum(c, &parts));
            }
        }
    }
    None
}

/// Factors with their exponents.
type Factors = Vec<(Id, i32)>;

/// `true` for the factors a trigonometric monomial is made of.
fn is_trig(g: &Graph, f: Id) -> bool {
    matches!(g.node(f), Node::Sin(_) | Node::Cos(_))
}

/// Collects a sum as a polynomial in sines and cosines:
/// `a·c₂ + b·c₂ + d → (a + b)·c₂ + d`, terms grouped by their trigonometric
/// monomial (in order of first appearance), the other factors summed.
pub fn collect(g: &mut Graph, id: Id) -> Option<Id> {
    let Node::Add(c, ts) = g.node(id).clone() else {
        return None;
    };
    let mut groups: Vec<(Id, Vec<(Id, Num)>)> = Vec::new();
    for &(t, k) in ts.iter() {
        let fs = factors(g, t);
        let (trig, rest): (Factors, Factors) = fs.into_iter().partition(|f| is_trig(g, f.0));
        let monomial = g.product(Num::ONE, &trig);
        let rest = g.product(Num::ONE, &rest);
        match groups.iter_mut().find(|grp| grp.0 == monomial) {
            Some(grp) => grp.1.push((rest, k)),
            None => groups.push((monomial, vec![(rest, k)])),
        }
    }
    let one = g.num(Num::ONE);
    if groups.iter().all(|grp| grp.1.len() < 2 || grp.0 == one) {
        return None;
    }
    let mut parts: Vec<(Id, Num)> = Vec::with_capacity(groups.len());
    for (monomial, members) in groups {
        if members.len() == 1 || monomial == one {
            for (rest, k) in members {
                let term = g.mul(monomial, rest);
                parts.push((term, k));
            }
        } else {
            let inner = g.sum(Num::ZERO, &members);
            let term = g.mul(monomial, inner);
            parts.push((term, Num::ONE));
        }
    }
    Some(g.sum(c, &parts))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::handle::Expr;
    use crate::simplify::testing::apply;

    #[test]
    fn pythagoras_table() {
        let (a, b, x) = (Expr::sym("a"), Expr::sym("b"), Expr::sym("x"));
        let (s, c) = x.sin_cos();
        let table: Vec<(Expr, Option<Expr>)> = vec![
            (s * s + c * c, Some(Expr::int(1))),
            (a * s * s * b + a * c * c * b, Some(a * b)),
            (3.0 * a * s * s + 3.0 * a * c * c + b, Some(3.0 * a + b)),
            (1.0 - s * s, Some(c * c)),
            (a - a * c * c, Some(a * s * s)),
            (
                0.7 * a * s * s + 0.7 * (1.0 + 1e-15) * a * c * c,
                Some(0.7 * a),
            ),
            (2.0 * s * s + c * c, Some(s * s + 1.0)),
            (
                a * c * c + 2.0 * a * s * s + 4.0 * a,
                Some(5.0 * a + a * s * s),
            ),
            (2.0 * a * s * s + a * c * c, None),
            (s * s + b * c * c, None),
        ];
        for (e, expected) in table {
            assert_eq!(apply(pythagoras, e), expected, "pythagoras({e})");
        }
    }

    #[test]
    fn angle_sum_table() {
        let (r, x, y) = (Expr::sym("r"), Expr::sym("x"), Expr::sym("y"));
        let (sx, cx) = x.sin_cos();
        let (sy, cy) = y.sin_cos();
        let table: Vec<(Expr, Option<Expr>)> = vec![
            (sx * sy + cx * cy, Some((x - y).cos())),
            (
                2.0 * r * cx * cy - 2.0 * r * sx * sy,
                Some(2.0 * r * (x + y).cos()),
            ),
            (sx * cy + cx * sy, Some((x + y).sin())),
            (sx * cy - cx * sy, Some((x - y).sin())),
            (sx * cy + 2.0 * cx * sy, None),
        ];
        for (e, expected) in table {
            assert_eq!(apply(angle_sum, e), expected, "angle_sum({e})");
        }
    }

    #[test]
    fn collect_table() {
        let (a, b, x, y) = (
            Expr::sym("a"),
            Expr::sym("b"),
            Expr::sym("x"),
            Expr::sym("y"),
        );
        let (s, c) = x.sin_cos();
        let cy = y.cos();
        let table: Vec<(Expr, Option<Expr>)> = vec![
            (a * c + b * c + a, Some(c * (a + b) + a)),
            (2.0 * a * c * cy + b * cy * c, Some(c * cy * (2.0 * a + b))),
            (a * c + b * s, None),
            (a + b, None),
        ];
        for (e, expected) in table {
            assert_eq!(apply(collect, e), expected, "collect({e})");
        }
    }
}
