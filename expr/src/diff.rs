//! Symbolic differentiation, memoised per (node, symbol).

use crate::error::EvalError;
use crate::graph::{Graph, with_graph};
use crate::handle::Expr;
use crate::node::{Id, Node, Symbol};
use crate::num::Num;

impl Graph {
    /// `∂e/∂x`.
    pub fn diff(&mut self, e: Id, x: Symbol) -> Id {
        if self.info(e).undefined {
            return self.undefined();
        }
        if !self.may_contain(e, x) {
            return self.num(Num::ZERO);
        }
        if let Some(&d) = self.diff_memo.get(&(e, x)) {
            return d;
        }
        let d = match self.node(e).clone() {
            Node::Num(_) | Node::Pi | Node::Undefined => self.num(Num::ZERO),
            Node::Sym(s) => self.num(if s == x { Num::ONE } else { Num::ZERO }),
            // d(Σ kᵢ tᵢ) = Σ kᵢ dtᵢ
            Node::Add(_, ts) => {
                let parts: Vec<(Id, Num)> = ts.iter().map(|&(t, k)| (self.diff(t, x), k)).collect();
                self.sum(Num::ZERO, &parts)
            }
            // d(c Π fᵢ^eᵢ) = Σᵢ c eᵢ fᵢ^(eᵢ−1) dfᵢ Π_{j≠i} fⱼ^eⱼ
            Node::Mul(c, fs) => {
                let mut parts: Vec<(Id, Num)> = Vec::with_capacity(fs.len());
                for (i, &(f, ei)) in fs.iter().enumerate() {
                    let df = self.diff(f, x);
                    if self.as_num(df) == Some(Num::ZERO) {
                        continue;
                    }
                    let mut factors = fs.to_vec();
                    factors[i].1 = ei - 1;
                    factors.push((df, 1));
                    let term = self.product(c * Num::int(ei as i64), &factors);
                    parts.push((term, Num::ONE));
                }
                self.sum(Num::ZERO, &parts)
            }
            // d sin a = cos a · da
            Node::Sin(a) => {
                let da = self.diff(a, x);
                let ca = self.cos(a);
                self.mul(ca, da)
            }
            // d cos a = −sin a · da
            Node::Cos(a) => {
                let da = self.diff(a, x);
                let sa = self.sin(a);
                self.product(Num::MINUS_ONE, &[(sa, 1), (da, 1)])
            }
            // d √a = da / (2 √a)
            Node::Sqrt(a) => {
                let da = self.diff(a, x);
                self.product(Num::Rat(1, 2), &[(da, 1), (e, -1)])
            }
            // d atan2(y, x) = (x dy − y dx) / (x² + y²)
            Node::Atan2(y, xa) => {
                let (dy, dx) = (self.diff(y, x), self.diff(xa, x));
                let num_a = self.mul(xa, dy);
                let num_b = self.mul(y, dx);
                let num = self.sub(num_a, num_b);
                let (x2, y2) = (self.powi(xa, 2), self.powi(y, 2));
                let den = self.add(x2, y2);
                self.div(num, den)
            }
            // d|a| = (a / |a|) da
            Node::Abs(a) => {
                let da = self.diff(a, x);
                self.product(Num::ONE, &[(a, 1), (e, -1), (da, 1)])
            }
        };
        self.diff_memo.insert((e, x), d);
        d
    }

    /// The symbol behind `x`, or an error naming what `x` is.
    pub fn as_symbol(&self, x: Id) -> Result<Symbol, EvalError> {
        match self.node(x) {
            Node::Sym(s) => Ok(*s),
            _ => Err(EvalError::NotASymbol(self.to_text(x))),
        }
    }
}

impl Expr {
    /// `∂self/∂x`; an error when `x` is not a symbol.
    pub fn try_diff(self, x: Expr) -> Result<Expr, EvalError> {
        with_graph(|g| {
            let s = g.as_symbol(x.0)?;
            Ok(Expr(g.diff(self.0, s)))
        })
    }

    /// `∂self/∂x` (memoised).
    ///
    /// # Panics
    /// When `x` is not a symbol (a programming error; [`Expr::try_diff`]
    /// returns it as an error instead).
    pub fn diff(self, x: Expr) -> Expr {
        self.try_diff(x)
            .unwrap_or_else(|e| panic!("Expr::diff: {e}"))
    }

    /// The total time derivative `Σᵢ ∂self/∂qᵢ · q̇ᵢ` for the pairs
    /// `(qᵢ, q̇ᵢ)`; every other symbol is taken as constant in time.
    ///
    /// # Panics
    /// When some `qᵢ` is not a symbol.
    pub fn time_derivative(self, pairs: &[(Expr, Expr)]) -> Expr {
        let terms: Vec<Expr> = pairs.iter().map(|&(q, qd)| self.diff(q) * qd).collect();
        Expr::sum_of(&terms)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// (expression, derivative by x) pairs; each derivative is the textbook
    /// rule written out by hand.
    #[test]
    fn rules_table() {
        let x = Expr::sym("x");
        let y = Expr::sym("y");
        let table: Vec<(Expr, Expr)> = vec![
            (x * x * y, 2.0 * x * y),
            (x.powi(-2), -2.0 * x.powi(-3)),
            (x.sin(), x.cos()),
            (x.cos() * y, -(x.sin()) * y),
            ((2.0 * x).sin(), 2.0 * (2.0 * x).cos()),
            (x.sqrt(), 0.5 / x.sqrt()),
            (y.atan2(x), -y / (x * x + y * y)),
            (y / x, -y / (x * x)),
            (y.sin(), Expr::int(0)),
        ];
        for (e, d) in table {
            assert_eq!(e.diff(x), d, "d/dx {e}: got {}, expected {d}", e.diff(x));
        }
    }

    #[test]
    fn time_derivative_of_a_rotation_entry() {
        let (q1, q2, qd1, qd2) = (
            Expr::sym("q1"),
            Expr::sym("q2"),
            Expr::sym("qd1"),
            Expr::sym("qd2"),
        );
        let e = q1.cos() * q2.sin();
        let d = e.time_derivative(&[(q1, qd1), (q2, qd2)]);
        assert_eq!(d, -(q1.sin() * q2.sin() * qd1) + q1.cos() * q2.cos() * qd2);
        assert!(q1.try_diff(q1 + 1.0).is_err());
    }
}
