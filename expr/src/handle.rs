//! `Expr`: the `Copy` handle into the thread's graph, with the arithmetic
//! operators that make it a nalgebra matrix element.

use std::fmt;
use std::iter::{Product, Sum};
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use crate::error::EvalError;
use crate::graph::with_graph;
use crate::node::{Id, Node};
use crate::num::Num;

/// A symbolic scalar: a handle to a node of this thread's graph.
///
/// Equal handles are equal expressions in canonical form (hash-consing), so
/// `==` is structural equality and O(1).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub struct Expr(pub(crate) Id);

fn num_or_undefined(n: Option<Num>) -> Expr {
    with_graph(|g| {
        Expr(match n {
            Some(n) => g.num(n),
            None => g.undefined(),
        })
    })
}

impl Expr {
    /// The handle of an existing node.
    pub fn from_id(id: Id) -> Expr {
        Expr(id)
    }

    /// The node id.
    pub fn id(self) -> Id {
        self.0
    }

    /// A copy of the node behind the handle.
    pub fn node(self) -> Node {
        with_graph(|g| g.node(self.0).clone())
    }

    /// The symbol `name` (interned: the same name is the same node).
    pub fn sym(name: &str) -> Expr {
        with_graph(|g| Expr(g.sym(name)))
    }

    /// The symbol `name` if some expression already uses it.
    pub fn existing_sym(name: &str) -> Result<Expr, EvalError> {
        with_graph(|g| match g.find_symbol(name) {
            Some(s) => Ok(Expr(g.intern(Node::Sym(s)))),
            None => Err(EvalError::UnknownSymbol(name.to_owned())),
        })
    }

    /// A numeric constant (exact when `v` is an integer or short binary
    /// fraction); NaN and infinities give the undefined node.
    pub fn num(v: f64) -> Expr {
        num_or_undefined(Num::float(v))
    }

    /// The exact integer `n`.
    pub fn int(n: i64) -> Expr {
        num_or_undefined(Some(Num::int(n)))
    }

    /// The exact rational `p / q` (`q = 0` gives the undefined node).
    pub fn rational(p: i64, q: i64) -> Expr {
        num_or_undefined(Num::rational(p, q))
    }

    /// The constant π.
    pub fn pi() -> Expr {
        with_graph(|g| Expr(g.pi()))
    }

    /// `sin(self)`.
    pub fn sin(self) -> Expr {
        with_graph(|g| Expr(g.sin(self.0)))
    }

    /// `cos(self)`.
    pub fn cos(self) -> Expr {
        with_graph(|g| Expr(g.cos(self.0)))
    }

    /// `(sin(self), cos(self))`.
    pub fn sin_cos(self) -> (Expr, Expr) {
        with_graph(|g| (Expr(g.sin(self.0)), Expr(g.cos(self.0))))
    }

    /// `√self`.
    pub fn sqrt(self) -> Expr {
        with_graph(|g| Expr(g.sqrt(self.0)))
    }

    /// `selfⁿ`.
    pub fn powi(self, n: i32) -> Expr {
        with_graph(|g| Expr(g.powi(self.0, n)))
    }

    /// `atan2(self, x)`.
    pub fn atan2(self, x: Expr) -> Expr {
        with_graph(|g| Expr(g.atan2(self.0, x.0)))
    }

    /// `|self|`.
    pub fn abs(self) -> Expr {
        with_graph(|g| Expr(g.abs(self.0)))
    }

    /// The value of an expression without symbols.
    pub fn as_f64(self) -> Option<f64> {
        with_graph(|g| {
            if g.is_constant(self.0) {
                g.eval_constant(self.0)
            } else {
                None
            }
        })
    }

    /// `true` for the exact zero.
    pub fn is_zero(self) -> bool {
        with_graph(|g| g.as_num(self.0) == Some(Num::ZERO))
    }

    /// `true` for the exact one.
    pub fn is_one(self) -> bool {
        with_graph(|g| g.as_num(self.0) == Some(Num::ONE))
    }

    /// `true` when the expression contains no symbol.
    pub fn is_constant(self) -> bool {
        with_graph(|g| g.is_constant(self.0))
    }

    /// `true` for an expression that divides by an exact zero somewhere.
    pub fn is_undefined(self) -> bool {
        with_graph(|g| g.info(self.0).undefined)
    }

    /// The name, if the expression is a symbol.
    pub fn symbol_name(self) -> Option<String> {
        with_graph(|g| match g.node(self.0) {
            Node::Sym(s) => Some(g.name(*s).to_owned()),
            _ => None,
        })
    }

    /// `Σ xᵢ` in one canonical construction (cheaper than folding `+`).
    pub fn sum_of(terms: &[Expr]) -> Expr {
        let parts: Vec<(Id, Num)> = terms.iter().map(|t| (t.0, Num::ONE)).collect();
        with_graph(|g| Expr(g.sum(Num::ZERO, &parts)))
    }

    /// `Π xᵢ` in one canonical construction.
    pub fn product_of(factors: &[Expr]) -> Expr {
        let parts: Vec<(Id, i32)> = factors.iter().map(|f| (f.0, 1)).collect();
        with_graph(|g| Expr(g.product(Num::ONE, &parts)))
    }
}

impl num_traits::Zero for Expr {
    fn zero() -> Expr {
        Expr::int(0)
    }
    fn is_zero(&self) -> bool {
        Expr::is_zero(*self)
    }
}

impl num_traits::One for Expr {
    fn one() -> Expr {
        Expr::int(1)
    }
}

impl From<f64> for Expr {
    fn from(v: f64) -> Expr {
        Expr::num(v)
    }
}

impl From<i64> for Expr {
    fn from(n: i64) -> Expr {
        Expr::int(n)
    }
}

impl From<i32> for Expr {
    fn from(n: i32) -> Expr {
        Expr::int(n as i64)
    }
}

macro_rules! binary_op {
    ($Trait:ident, $method:ident, $Assign:ident, $assign:ident, $graph:ident) => {
        impl $Trait for Expr {
            type Output = Expr;
            fn $method(self, rhs: Expr) -> Expr {
                with_graph(|g| Expr(g.$graph(self.0, rhs.0)))
            }
        }
        impl $Trait<f64> for Expr {
            type Output = Expr;
            fn $method(self, rhs: f64) -> Expr {
                self.$method(Expr::num(rhs))
            }
        }
        impl $Trait<Expr> for f64 {
            type Output = Expr;
            fn $method(self, rhs: Expr) -> Expr {
                Expr::num(self).$method(rhs)
            }
        }
        impl $Trait<&Expr> for Expr {
            type Output = Expr;
            fn $method(self, rhs: &Expr) -> Expr {
                self.$method(*rhs)
            }
        }
        impl $Trait<Expr> for &Expr {
            type Output = Expr;
            fn $method(self, rhs: Expr) -> Expr {
                (*self).$method(rhs)
            }
        }
        impl $Trait<&Expr> for &Expr {
            type Output = Expr;
            fn $method(self, rhs: &Expr) -> Expr {
                (*self).$method(*rhs)
            }
        }
        impl $Assign for Expr {
            fn $assign(&mut self, rhs: Expr) {
                *self = (*self).$method(rhs);
            }
        }
        impl $Assign<f64> for Expr {
            fn $assign(&mut self, rhs: f64) {
                *self = (*self).$method(rhs);
            }
        }
        impl $Assign<&Expr> for Expr {
            fn $assign(&mut self, rhs: &Expr) {
                *self = (*self).$method(*rhs);
            }
        }
    };
}

binary_op!(Add, add, AddAssign, add_assign, add);
binary_op!(Sub, sub, SubAssign, sub_assign, sub);
binary_op!(Mul, mul, MulAssign, mul_assign, mul);
binary_op!(Div, div, DivAssign, div_assign, div);

impl Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        with_graph(|g| Expr(g.neg(self.0)))
    }
}

impl Neg for &Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        -*self
    }
}

impl Sum for Expr {
    fn sum<I: Iterator<Item = Expr>>(iter: I) -> Expr {
        Expr::sum_of(&iter.collect::<Vec<_>>())
    }
}

impl<'a> Sum<&'a Expr> for Expr {
    fn sum<I: Iterator<Item = &'a Expr>>(iter: I) -> Expr {
        Expr::sum_of(&iter.copied().collect::<Vec<_>>())
    }
}

impl Product for Expr {
    fn product<I: Iterator<Item = Expr>>(iter: I) -> Expr {
        Expr::product_of(&iter.collect::<Vec<_>>())
    }
}

impl fmt::Display for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&with_graph(|g| g.to_text(self.0)))
    }
}

/// Symbolic expressions take the generic two-lane type: the derivatives'
/// paired loops (`symdyn_core::rnea_derivatives`) build both lanes' graphs.
impl symdyn_core::pair::Lanes for Expr {
    type Pair = symdyn_core::pair::Pair<Expr>;
}
