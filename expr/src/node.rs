//! The node kinds of the expression graph.

use crate::num::Num;

/// Index of a node in the graph. Children always have smaller ids than
/// their parents, so ascending id order is a topological order.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub struct Id(pub(crate) u32);

impl Id {
    /// The position of the node in the graph.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// An interned symbol name (`q1`, `qd1`, `m3`, …).
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub struct Symbol(pub(crate) u32);

impl Symbol {
    /// The interning index (dense, in order of first use).
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// One node of the hash-consed graph, in canonical form.
///
/// Invariants kept by the constructors in `build.rs` and `trig.rs`:
/// - `Add(c, terms)`: at least one term; terms sorted by id, distinct, with
///   non-zero coefficients; no term is a constant or a product whose own
///   coefficient differs from 1 (that coefficient is the term's). A term is
///   a sum only with a coefficient other than ±1 (`±(a + b)` is flattened,
///   `c·(a + b)` is kept: one multiplication of a shared sum), and such a
///   sum has a positive leading coefficient. A sum with one term has
///   `c ≠ 0`.
/// - `Mul(c, factors)`: `c ≠ 0`; factors sorted by id, distinct, non-zero
///   exponents; no factor is a constant or a product; not a bare `1·x¹`; a
///   sum factor has a positive leading coefficient (the sign goes to `c`);
///   `c·(a + b)` with `c ≠ ±1` is `Mul(c, [(a + b, 1)])`, `−(a + b)` is the
///   negated sum.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub enum Node {
    /// A numeric constant.
    Num(Num),
    /// The constant π (kept symbolic so that angles stay exact).
    Pi,
    /// A named variable or parameter.
    Sym(Symbol),
    /// The result of dividing by an exact zero (or another operation outside
    /// its domain on constants); it absorbs every operation and evaluates to
    /// an error.
    Undefined,
    /// `c + Σ kᵢ·tᵢ`.
    Add(Num, Box<[(Id, Num)]>),
    /// `c · Π fᵢ^eᵢ`.
    Mul(Num, Box<[(Id, i32)]>),
    /// `sin(x)`.
    Sin(Id),
    /// `cos(x)`.
    Cos(Id),
    /// `√x`.
    Sqrt(Id),
    /// `atan2(y, x)`.
    Atan2(Id, Id),
    /// `|x|`.
    Abs(Id),
}

impl Node {
    /// The children of the node, in stored order.
    pub fn children(&self) -> Vec<Id> {
        match self {
            Node::Num(_) | Node::Pi | Node::Sym(_) | Node::Undefined => Vec::new(),
            Node::Add(_, ts) => ts.iter().map(|t| t.0).collect(),
            Node::Mul(_, fs) => fs.iter().map(|f| f.0).collect(),
            Node::Sin(a) | Node::Cos(a) | Node::Sqrt(a) | Node::Abs(a) => vec![*a],
            Node::Atan2(y, x) => vec![*y, *x],
        }
    }

    /// Calls `f` on each child without allocating.
    pub fn for_each_child(&self, mut f: impl FnMut(Id)) {
        match self {
            Node::Num(_) | Node::Pi | Node::Sym(_) | Node::Undefined => {}
            Node::Add(_, ts) => ts.iter().for_each(|t| f(t.0)),
            Node::Mul(_, fs) => fs.iter().for_each(|t| f(t.0)),
            Node::Sin(a) | Node::Cos(a) | Node::Sqrt(a) | Node::Abs(a) => f(*a),
            Node::Atan2(y, x) => {
                f(*y);
                f(*x)
            }
        }
    }
}
