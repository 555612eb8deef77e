//! Plain-text printing with minimal parentheses.
//!
//! Sums list their terms in canonical (id) order with the constant last;
//! products print their numeric coefficient first and negative powers as a
//! single division (`3*x*y/(2*z)`).

use std::fmt::Write;

use crate::graph::Graph;
use crate::node::{Id, Node};
use crate::num::{Num, Written};

/// Binding strength of the printed form, loosest first.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Prec {
    Sum,
    Product,
    Power,
    Atom,
}

/// A product `c · Π fᵢ^eᵢ` as the printers write it: `c_num · Π num / (c_den
/// · Π den)`, every power in `num` and `den` positive.
pub(crate) struct Split {
    /// The coefficient's numerator (the coefficient itself unless it is
    /// written as a fraction).
    pub c_num: Num,
    /// The coefficient's denominator when it is written as a fraction, else 1.
    pub c_den: i64,
    /// The factors with positive powers.
    pub num: Vec<(Id, i32)>,
    /// The factors with negative powers, negated.
    pub den: Vec<(Id, i32)>,
}

impl Split {
    pub(crate) fn of(c: Num, fs: &[(Id, i32)]) -> Split {
        let (c_num, c_den) = match c.written() {
            Written::Fraction(p, q) => (Num::int(p), q),
            _ => (c, 1),
        };
        Split {
            c_num,
            c_den,
            num: fs.iter().copied().filter(|f| f.1 > 0).collect(),
            den: fs
                .iter()
                .map(|&(f, e)| (f, -e))
                .filter(|f| f.1 > 0)
                .collect(),
        }
    }
}

impl Graph {
    /// The plain-text form of `id`.
    pub fn to_text(&self, id: Id) -> String {
        let mut s = String::new();
        self.write_text(id, Prec::Sum, &mut s);
        s
    }

    fn prec(&self, id: Id) -> Prec {
        match self.node(id) {
            Node::Num(n) if n.is_negative() => Prec::Sum,
            Node::Num(n) if matches!(n.written(), Written::Fraction(..)) => Prec::Sum,
            Node::Add(..) => Prec::Sum,
            Node::Mul(c, _) if c.is_negative() => Prec::Sum,
            Node::Mul(c, fs) if !c.is_one() || fs.len() > 1 || fs[0].1 < 0 => Prec::Product,
            Node::Mul(..) => Prec::Power,
            _ => Prec::Atom,
        }
    }

    fn write_text(&self, id: Id, parent: Prec, out: &mut String) {
        let paren = self.prec(id) < parent;
        if paren {
            out.push('(');
        }
        match self.node(id) {
            Node::Num(n) => {
                let _ = write!(out, "{n}");
            }
            Node::Pi => out.push_str("pi"),
            Node::Sym(s) => out.push_str(self.name(*s)),
            Node::Undefined => out.push_str("undefined"),
            Node::Add(c, ts) => {
                for (i, &(t, k)) in ts.iter().enumerate() {
                    match (i, k.is_negative()) {
                        (0, true) => out.push('-'),
                        (0, false) => {}
                        (_, true) => out.push_str(" - "),
                        (_, false) => out.push_str(" + "),
                    }
                    self.write_scaled(k.abs(), t, out);
                }
                if !c.is_zero() {
                    let _ = write!(
                        out,
                        " {} {}",
                        if c.is_negative() { '-' } else { '+' },
                        c.abs()
                    );
                }
            }
            Node::Mul(c, fs) => {
                if c.is_negative() {
                    out.push('-');
                }
                self.write_product(c.abs(), fs, out);
            }
            Node::Sin(a) => self.write_call("sin", &[*a], out),
            Node::Cos(a) => self.write_call("cos", &[*a], out),
            Node::Sqrt(a) => self.write_call("sqrt", &[*a], out),
            Node::Abs(a) => self.write_call("abs", &[*a], out),
            Node::Atan2(y, x) => self.write_call("atan2", &[*y, *x], out),
        }
        if paren {
            out.push(')');
        }
    }

    fn write_call(&self, name: &str, args: &[Id], out: &mut String) {
        out.push_str(name);
        out.push('(');
        for (i, a) in args.iter().enumerate() {
            if i > 0 {
                out.push_str(", ");
            }
            self.write_text(*a, Prec::Sum, out);
        }
        out.push(')');
    }

    /// `k·t` for a positive `k` and a sum term `t`.
    fn write_scaled(&self, k: Num, t: Id, out: &mut String) {
        if k.is_one() {
            self.write_text(t, Prec::Product, out);
            return;
        }
        match self.node(t) {
            Node::Mul(c, fs) if c.is_one() => self.write_product(k, fs, out),
            _ => self.write_product(k, &[(t, 1)], out),
        }
    }

    /// `c · Π fᵢ^eᵢ` for a positive `c`, negative powers after one `/`.
    fn write_product(&self, c: Num, fs: &[(Id, i32)], out: &mut String) {
        let Split {
            c_num,
            c_den,
            num,
            den,
        } = Split::of(c, fs);
        let mut items = 0;
        if !c_num.is_one() || num.is_empty() {
            let _ = write!(out, "{c_num}");
            items += 1;
        }
        for &(f, e) in &num {
            if items > 0 {
                out.push('*');
            }
            self.write_power(f, e, out);
            items += 1;
        }
        let den_items = den.len() + usize::from(c_den != 1);
        if den_items == 0 {
            return;
        }
        out.push('/');
        let single =
            den_items == 1 && (den.is_empty() || den[0].1 == 1 || c_den == 1 && den.len() == 1);
        if !single {
            out.push('(');
        }
        let mut first = true;
        if c_den != 1 {
            let _ = write!(out, "{c_den}");
            first = false;
        }
        for &(f, e) in &den {
            if !first {
                out.push('*');
            }
            first = false;
            if single && e == 1 {
                self.write_text(f, Prec::Atom, out);
            } else {
                self.write_power(f, e, out);
            }
        }
        if !single {
            out.push(')');
        }
    }

    fn write_power(&self, f: Id, e: i32, out: &mut String) {
        if e == 1 {
            self.write_text(f, Prec::Power, out);
        } else {
            self.write_text(f, Prec::Atom, out);
            let _ = write!(out, "^{e}");
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn minimal_parentheses() {
        let mut g = Graph::new();
        let x = g.sym("x");
        let y = g.sym("y");
        let z = g.sym("z");
        let s = g.add(x, y);
        let p = g.mul(s, z);
        assert_eq!(g.to_text(p), "z*(x + y)");
        let d = g.div(x, s);
        assert_eq!(g.to_text(d), "x/(x + y)");
        let half = g.mul_num(x, Num::Rat(1, 2));
        assert_eq!(g.to_text(half), "x/2");
        let m = g.sub(z, x);
        assert_eq!(g.to_text(m), "-x + z");
        let sx = g.sin(x);
        let sq = g.powi(sx, 2);
        let yz = g.mul(y, z);
        let q = g.div(sq, yz);
        assert_eq!(g.to_text(q), "sin(x)^2/(y*z)");
        let sp = g.powi(s, 2);
        assert_eq!(g.to_text(sp), "(x + y)^2");
        let one = g.num(Num::ONE);
        let c = g.add(sx, one);
        assert_eq!(g.to_text(c), "sin(x) + 1");
        // Spec decimals stay decimals: 0.15 + 0.30 is the exact 0.45.
        let base = g.num(Num::float(0.15).unwrap());
        let offset = g.num(Num::float(0.30).unwrap());
        let d = g.add(base, offset);
        let d = g.add(x, d);
        assert_eq!(g.to_text(d), "x + 0.45");
        let scaled = g.mul_num(x, Num::float(0.45).unwrap());
        assert_eq!(g.to_text(scaled), "0.45*x");
    }
}
