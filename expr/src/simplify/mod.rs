//! Simplification for printing: small pure rules, grouped by domain, run
//! bottom-up to a fixed point, then a final collection of each sum as a
//! polynomial in sines and cosines.
//!
//! Code generation does not use this: it keeps the factored canonical DAG,
//! which is cheaper to evaluate. Simplification expands products of sums
//! (so that like terms meet and `s² + c²` can cancel), which suits the few
//! terms of a printed inertia matrix, and is bounded by
//! [`arith::MAX_MONOMIALS`] so that it never explodes on a large graph (a
//! long chain stays factored where its expansion would be exponential).

pub mod arith;
pub mod pow;
pub mod trig;

use rustc_hash::FxHashMap;

use crate::graph::{Graph, with_graph};
use crate::handle::Expr;
use crate::node::{Id, Node};
use crate::num::Num;

/// A rewrite rule: the rewritten node, or `None` when the rule does not
/// apply. Rules receive a node whose children are already simplified.
pub type Rule = fn(&mut Graph, Id) -> Option<Id>;

/// The rules of the fixed point, tried in order.
pub const RULES: &[(&str, Rule)] = &[
    ("arith::expand_scaled_sum", arith::expand_scaled_sum),
    ("arith::expand_product", arith::expand_product),
    ("pow::sqrt_of_square", pow::sqrt_of_square),
    ("pow::even_power_of_abs", pow::even_power_of_abs),
    ("trig::pythagoras", trig::pythagoras),
    ("trig::angle_sum", trig::angle_sum),
];

/// Bound on nested rule applications from one node (a safety net: every
/// rule makes the expression smaller in some measure).
const MAX_DEPTH: usize = 64;

impl Graph {
    /// `id` simplified: rules to a fixed point, then sums collected by their
    /// trigonometric monomials.
    pub fn simplify(&mut self, id: Id) -> Id {
        let mut memo = std::mem::take(&mut self.simplify_memo);
        let r = self.simplify_rec(id, &mut memo, 0);
        self.simplify_memo = memo;
        let mut collected = FxHashMap::default();
        self.collect_rec(r, &mut collected)
    }

    fn simplify_rec(&mut self, id: Id, memo: &mut FxHashMap<Id, Id>, depth: usize) -> Id {
        if let Some(&r) = memo.get(&id) {
            return r;
        }
        let rebuilt = self.map_children(id, |g, c| g.simplify_rec(c, memo, depth));
        let mut r = rebuilt;
        if depth < MAX_DEPTH
            && let Some(next) = RULES.iter().find_map(|(_, rule)| rule(self, rebuilt))
        {
            r = self.simplify_rec(next, memo, depth + 1);
        }
        memo.insert(id, r);
        memo.insert(rebuilt, r);
        r
    }

    /// `id` rebuilt canonically from `f` applied to each child.
    pub(crate) fn map_children(&mut self, id: Id, mut f: impl FnMut(&mut Graph, Id) -> Id) -> Id {
        match self.node(id).clone() {
            Node::Num(_) | Node::Pi | Node::Sym(_) | Node::Undefined => id,
            Node::Add(c, ts) => {
                let parts: Vec<(Id, Num)> = ts.iter().map(|&(t, k)| (f(self, t), k)).collect();
                self.sum(c, &parts)
            }
            Node::Mul(c, fs) => {
                let parts: Vec<(Id, i32)> = fs.iter().map(|&(x, e)| (f(self, x), e)).collect();
                self.product(c, &parts)
            }
            Node::Sin(a) => {
                let a = f(self, a);
                self.sin(a)
            }
            Node::Cos(a) => {
                let a = f(self, a);
                self.cos(a)
            }
            Node::Sqrt(a) => {
                let a = f(self, a);
                self.sqrt(a)
            }
            Node::Abs(a) => {
                let a = f(self, a);
                self.abs(a)
            }
            Node::Atan2(y, x) => {
                let y = f(self, y);
                let x = f(self, x);
                self.atan2(y, x)
            }
        }
    }

    fn collect_rec(&mut self, id: Id, memo: &mut FxHashMap<Id, Id>) -> Id {
        if let Some(&r) = memo.get(&id) {
            return r;
        }
        let rebuilt = self.map_children(id, |g, c| g.collect_rec(c, memo));
        let r = trig::collect(self, rebuilt).unwrap_or(rebuilt);
        memo.insert(id, r);
        r
    }
}

impl Expr {
    /// The simplified form, for printing (see the module docs of
    /// `simplify`): equal in value, usually much shorter when printed.
    pub fn simplify(self) -> Expr {
        with_graph(|g| Expr(g.simplify(self.0)))
    }
}

#[cfg(test)]
pub(crate) mod testing {
    use crate::graph::with_graph;
    use crate::handle::Expr;
    use crate::simplify::Rule;

    /// Applies `rule` once at the root of `e`.
    pub fn apply(rule: Rule, e: Expr) -> Option<Expr> {
        with_graph(|g| rule(g, e.id()).map(Expr::from_id))
    }
}
