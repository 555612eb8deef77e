//! LaTeX printing: `\sin{\left(q_{1} \right)}`, `\frac{…}{…}`, subscripts
//! from trailing digits (`q1` → `q_{1}`, `d3` → `d_{3}`), dots for joint
//! velocities and accelerations (`qd1` → `\dot{q}_{1}`, `qdd1` →
//! `\ddot{q}_{1}`), Greek letters by name (`theta2` → `\theta_{2}`).

use std::fmt::Write;

use crate::graph::{Graph, with_graph};
use crate::handle::Expr;
use crate::node::{Id, Node};
use crate::num::{Num, Written};
use crate::print::Split;

const GREEK: &[&str] = &[
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
    "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi",
    "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Phi", "Psi", "Omega",
];

/// The LaTeX form of a symbol name.
pub fn latex_name(name: &str) -> String {
    let digits = name.len() - name.trim_end_matches(|c: char| c.is_ascii_digit()).len();
    let (stem, index) = name.split_at(name.len() - digits);
    let (stem, index) = match stem.split_once('_') {
        Some((s, i)) if index.is_empty() => (s, i),
        _ => (stem, index),
    };
    let letter = |s: &str| {
        if GREEK.contains(&s) {
            format!("\\{s}")
        } else if s.chars().count() > 1 {
            format!("\\mathrm{{{s}}}")
        } else {
            s.to_owned()
        }
    };
    let base = match stem {
        s if s.len() > 2 && s.ends_with("dd") && !s.ends_with("ddd") => {
            format!("\\ddot{{{}}}", letter(&s[..s.len() - 2]))
        }
        s if s.len() > 1
            && s.ends_with('d')
            && !s.ends_with("dd")
            && GREEK.iter().all(|g| *g != s) =>
        {
            format!("\\dot{{{}}}", letter(&s[..s.len() - 1]))
        }
        s => letter(s),
    };
    if index.is_empty() {
        base
    } else {
        format!("{base}_{{{index}}}")
    }
}

fn latex_num(v: f64) -> String {
    let s = format!("{v:?}");
    match s.split_once('e') {
        Some((m, e)) => format!("{m} \\cdot 10^{{{e}}}"),
        None => s.trim_end_matches(".0").to_owned(),
    }
}

#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Prec {
    Sum,
    Product,
    Atom,
}

impl Graph {
    /// The LaTeX form of `id`.
    pub fn to_latex(&self, id: Id) -> String {
        let mut s = String::new();
        self.latex(id, Prec::Sum, &mut s);
        s
    }

    fn latex_prec(&self, id: Id) -> Prec {
        match self.node(id) {
            Node::Num(n) if n.is_negative() => Prec::Sum,
            Node::Add(..) => Prec::Sum,
            Node::Mul(c, _) if c.is_negative() => Prec::Sum,
            Node::Mul(..) => Prec::Product,
            _ => Prec::Atom,
        }
    }

    fn latex(&self, id: Id, parent: Prec, out: &mut String) {
        let paren = self.latex_prec(id) < parent;
        if paren {
            out.push_str("\\left(");
        }
        match self.node(id) {
            Node::Num(n) => self.latex_number(*n, out),
            Node::Pi => out.push_str("\\pi"),
            Node::Sym(s) => out.push_str(&latex_name(self.name(*s))),
            Node::Undefined => out.push_str("\\mathrm{undefined}"),
            Node::Add(c, ts) => {
                for (i, &(t, k)) in ts.iter().enumerate() {
                    match (i, k.is_negative()) {
                        (0, true) => out.push('-'),
                        (0, false) => {}
                        (_, true) => out.push_str(" - "),
                        (_, false) => out.push_str(" + "),
                    }
                    let k = k.abs();
                    match self.node(t) {
                        Node::Mul(m, fs) if m.is_one() => self.latex_product(k, fs, out),
                        _ => self.latex_product(k, &[(t, 1)], out),
                    }
                }
                if !c.is_zero() {
                    out.push_str(if c.is_negative() { " - " } else { " + " });
                    self.latex_number(c.abs(), out);
                }
            }
            Node::Mul(c, fs) => {
                if c.is_negative() {
                    out.push('-');
                }
                self.latex_product(c.abs(), fs, out);
            }
            Node::Sin(a) => self.latex_call("\\sin", *a, 1, out),
            Node::Cos(a) => self.latex_call("\\cos", *a, 1, out),
            Node::Sqrt(a) => {
                out.push_str("\\sqrt{");
                self.latex(*a, Prec::Sum, out);
                out.push('}');
            }
            Node::Abs(a) => {
                out.push_str("\\left|");
                self.latex(*a, Prec::Sum, out);
                out.push_str("\\right|");
            }
            Node::Atan2(y, x) => {
                out.push_str("\\operatorname{atan_{2}}{\\left(");
                self.latex(*y, Prec::Sum, out);
                out.push_str(", ");
                self.latex(*x, Prec::Sum, out);
                out.push_str(" \\right)}");
            }
        }
        if paren {
            out.push_str("\\right)");
        }
    }

    fn latex_number(&self, n: Num, out: &mut String) {
        match n.written() {
            Written::Int(p) => {
                let _ = write!(out, "{p}");
            }
            Written::Fraction(p, q) => {
                let _ = write!(
                    out,
                    "{}\\frac{{{}}}{{{q}}}",
                    if p < 0 { "-" } else { "" },
                    p.abs()
                );
            }
            Written::Decimal(v) => out.push_str(&latex_num(v)),
        }
    }

    /// `\sin^{e}{\left(a \right)}`.
    fn latex_call(&self, name: &str, a: Id, e: i32, out: &mut String) {
        out.push_str(name);
        if e != 1 {
            let _ = write!(out, "^{{{e}}}");
        }
        out.push_str("{\\left(");
        self.latex(a, Prec::Sum, out);
        out.push_str(" \\right)}");
    }

    fn latex_power(&self, f: Id, e: i32, out: &mut String) {
        match self.node(f) {
            Node::Sin(a) => self.latex_call("\\sin", *a, e, out),
            Node::Cos(a) => self.latex_call("\\cos", *a, e, out),
            _ if e == 1 => self.latex(f, Prec::Product, out),
            _ => {
                self.latex(f, Prec::Atom, out);
                let _ = write!(out, "^{{{e}}}");
            }
        }
    }

    /// `c · Π fᵢ^eᵢ` for `c > 0`: factors by juxtaposition, negative powers
    /// (and a rational coefficient's denominator) under one `\frac`.
    fn latex_product(&self, c: Num, fs: &[(Id, i32)], out: &mut String) {
        let Split {
            c_num,
            c_den,
            num,
            den,
        } = Split::of(c, fs);
        let mut numerator = String::new();
        if !c_num.is_one() || num.is_empty() {
            self.latex_number(c_num, &mut numerator);
        }
        for &(f, e) in &num {
            if !numerator.is_empty() {
                numerator.push(' ');
            }
            self.latex_power(f, e, &mut numerator);
        }
        if den.is_empty() && c_den == 1 {
            out.push_str(&numerator);
            return;
        }
        let mut denominator = String::new();
        if c_den != 1 {
            let _ = write!(denominator, "{c_den}");
        }
        for &(f, e) in &den {
            if !denominator.is_empty() {
                denominator.push(' ');
            }
            self.latex_power(f, e, &mut denominator);
        }
        let _ = write!(out, "\\frac{{{numerator}}}{{{denominator}}}");
    }
}

/// The LaTeX form of `e` (see the module docs for the conventions).
pub fn latex(e: Expr) -> String {
    with_graph(|g| g.to_latex(e.id()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_get_subscripts_dots_and_greek_letters() {
        let table = [
            ("q1", "q_{1}"),
            ("qd1", "\\dot{q}_{1}"),
            ("qdd12", "\\ddot{q}_{12}"),
            ("d3", "d_{3}"),
            ("m", "m"),
            ("theta2", "\\theta_{2}"),
            ("I_zz", "I_{zz}"),
            ("tau", "\\tau"),
        ];
        for (name, expected) in table {
            assert_eq!(latex_name(name), expected, "{name}");
        }
    }

    #[test]
    fn functions_fractions_and_powers() {
        let (q1, q2, m) = (Expr::sym("q1"), Expr::sym("q2"), Expr::sym("m3"));
        assert_eq!(latex(q1.sin()), "\\sin{\\left(q_{1} \\right)}");
        assert_eq!(
            latex(q1.cos().powi(2) * m),
            "m_{3} \\cos^{2}{\\left(q_{1} \\right)}"
        );
        assert_eq!(latex(m / (q2 * 2.0)), "\\frac{m_{3}}{2 q_{2}}");
        assert_eq!(latex((q1 + q2) * m), "m_{3} \\left(q_{1} + q_{2}\\right)");
        assert_eq!(latex(q1 - 1.5 * q2), "q_{1} - \\frac{3 q_{2}}{2}");
        assert_eq!(latex(q1 - 0.3 * q2), "q_{1} - 0.3 q_{2}");
        assert_eq!(latex(Expr::rational(1, 3) * q1), "\\frac{q_{1}}{3}");
    }
}
