//! Power rules: square roots of squares, even powers of absolute values.

use crate::graph::Graph;
use crate::node::{Id, Node};
use crate::num::Num;

/// `√(x²ᵏ·y) → |x|ᵏ·√y` for the even powers of a product under a root.
pub fn sqrt_of_square(g: &mut Graph, id: Id) -> Option<Id> {
    let Node::Sqrt(a) = *g.node(id) else {
        return None;
    };
    let Node::Mul(c, fs) = g.node(a).clone() else {
        return None;
    };
    if c.is_negative() || !fs.iter().any(|f| f.1 >= 2) {
        return None;
    }
    let mut outside: Vec<(Id, i32)> = Vec::new();
    let mut inside: Vec<(Id, i32)> = Vec::new();
    for &(f, e) in fs.iter() {
        if e >= 2 {
            let abs = g.abs(f);
            outside.push((abs, e / 2));
            if e % 2 != 0 {
                inside.push((f, 1));
            }
        } else {
            inside.push((f, e));
        }
    }
    let under = g.product(c, &inside);
    let root = g.sqrt(under);
    outside.push((root, 1));
    Some(g.product(Num::ONE, &outside))
}

/// `|x|²ᵏ → x²ᵏ` inside a product.
pub fn even_power_of_abs(g: &mut Graph, id: Id) -> Option<Id> {
    let Node::Mul(c, fs) = g.node(id).clone() else {
        return None;
    };
    let mut changed = false;
    let factors: Vec<(Id, i32)> = fs
        .iter()
        .map(|&(f, e)| match *g.node(f) {
            Node::Abs(x) if e % 2 == 0 => {
                changed = true;
                (x, e)
            }
            _ => (f, e),
        })
        .collect();
    changed.then(|| g.product(c, &factors))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::handle::Expr;
    use crate::simplify::testing::apply;

    #[test]
    fn power_table() {
        let (x, y) = (Expr::sym("x"), Expr::sym("y"));
        let table: Vec<(crate::simplify::Rule, Expr, Option<Expr>)> = vec![
            (sqrt_of_square, (x * x).sqrt(), Some(x.abs())),
            (
                sqrt_of_square,
                (x.powi(4) * y * 9.0).sqrt(),
                Some(x.abs().powi(2) * (y * 9.0).sqrt()),
            ),
            (sqrt_of_square, (x * y).sqrt(), None),
            (even_power_of_abs, x.abs().powi(2) * y, Some(x * x * y)),
            (even_power_of_abs, x.abs() * y, None),
        ];
        for (rule, e, expected) in table {
            assert_eq!(apply(rule, e), expected, "{e}");
        }
    }
}
