//! Substitution of symbols by expressions.

use rustc_hash::FxHashMap;

use crate::error::EvalError;
use crate::graph::{Graph, with_graph};
use crate::handle::Expr;
use crate::node::{Id, Node, Symbol};

impl Graph {
    /// `e` with every symbol of `map` replaced, rebuilt canonically (so
    /// substituting `π/2` for `q` folds `cos q` to 0).
    pub fn subs(&mut self, e: Id, map: &FxHashMap<Symbol, Id>) -> Id {
        let mask = map.keys().fold(0u64, |m, s| m | 1u64 << (s.index() % 64));
        let mut memo: FxHashMap<Id, Id> = FxHashMap::default();
        self.subs_rec(e, map, mask, &mut memo)
    }

    fn subs_rec(
        &mut self,
        e: Id,
        map: &FxHashMap<Symbol, Id>,
        mask: u64,
        memo: &mut FxHashMap<Id, Id>,
    ) -> Id {
        if self.info(e).symbols & mask == 0 {
            return e;
        }
        if let Some(&r) = memo.get(&e) {
            return r;
        }
        let r = match self.node(e).clone() {
            Node::Sym(s) => map.get(&s).copied().unwrap_or(e),
            Node::Num(_) | Node::Pi | Node::Undefined => e,
            Node::Add(c, ts) => {
                let parts: Vec<_> = ts
                    .iter()
                    .map(|&(t, k)| (self.subs_rec(t, map, mask, memo), k))
                    .collect();
                self.sum(c, &parts)
            }
            Node::Mul(c, fs) => {
                let parts: Vec<_> = fs
                    .iter()
                    .map(|&(f, k)| (self.subs_rec(f, map, mask, memo), k))
                    .collect();
                self.product(c, &parts)
            }
            Node::Sin(a) => {
                let a = self.subs_rec(a, map, mask, memo);
                self.sin(a)
            }
            Node::Cos(a) => {
                let a = self.subs_rec(a, map, mask, memo);
                self.cos(a)
            }
            Node::Sqrt(a) => {
                let a = self.subs_rec(a, map, mask, memo);
                self.sqrt(a)
            }
            Node::Abs(a) => {
                let a = self.subs_rec(a, map, mask, memo);
                self.abs(a)
            }
            Node::Atan2(y, x) => {
                let y = self.subs_rec(y, map, mask, memo);
                let x = self.subs_rec(x, map, mask, memo);
                self.atan2(y, x)
            }
        };
        memo.insert(e, r);
        r
    }
}

impl Expr {
    /// `self` with each symbol `sᵢ` replaced by `rᵢ` simultaneously; an
    /// error when some `sᵢ` is not a symbol.
    pub fn try_subs(self, pairs: &[(Expr, Expr)]) -> Result<Expr, EvalError> {
        with_graph(|g| {
            let mut map = FxHashMap::default();
            for &(s, r) in pairs {
                map.insert(g.as_symbol(s.0)?, r.0);
            }
            Ok(Expr(g.subs(self.0, &map)))
        })
    }

    /// `self` with each symbol `sᵢ` replaced by `rᵢ` simultaneously.
    ///
    /// # Panics
    /// When some `sᵢ` is not a symbol ([`Expr::try_subs`] returns an error).
    pub fn subs(self, pairs: &[(Expr, Expr)]) -> Expr {
        self.try_subs(pairs)
            .unwrap_or_else(|e| panic!("Expr::subs: {e}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn substitution_is_simultaneous_and_canonical() {
        let (x, y, q) = (Expr::sym("x"), Expr::sym("y"), Expr::sym("q"));
        let e = x * y.powi(2) + q.cos();
        let r = e.subs(&[(x, y), (y, x), (q, Expr::pi() / 2.0)]);
        assert_eq!(r, y * x * x);
        assert_eq!((x + y).subs(&[(y, -x)]), Expr::int(0));
        assert!(e.try_subs(&[(x + y, q)]).is_err());
    }
}
