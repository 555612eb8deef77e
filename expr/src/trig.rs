//! Sine and cosine with exact rational multiples of π.
//!
//! The argument is split into `rest + k·π` with `k` rational. Float
//! constants within a few ulp of a multiple of π/12 (`1.5707963267948966`
//! from a spec file) are taken as that exact multiple. Then, in order:
//! odd/even symmetry takes a leading minus sign out of `rest`
//! (sin(−x) = −sin x, cos(−x) = cos x), `k` is reduced modulo 2, whole
//! quarter turns shift to ±sin/±cos (sin(x + π/2) = cos x), and a bare
//! multiple of π/6 or π/4 folds to 0, ±1, ±1/2, ±√2/2 or ±√3/2.

use std::f64::consts::PI;
use std::ops::{Add, Neg, Sub};

use crate::graph::Graph;
use crate::node::{Id, Node};
use crate::num::Num;

/// Tolerance for snapping a float angle to a multiple of π/12, in units of
/// the angle's magnitude (a few ulp).
const SNAP_ULPS: f64 = 8.0 * f64::EPSILON;

/// The angle `rest + k·π` split out of an argument.
struct Angle {
    rest: Vec<(Id, Num)>,
    constant: Num,
    k: Num,
}

/// `m` when `v` is within [`SNAP_ULPS`] of `m·π/12`.
fn twelfths_of_pi(v: f64) -> Option<i64> {
    if v.abs() >= 1.0e6 {
        return None;
    }
    let step = PI / 12.0;
    let m = (v / step).round();
    (m.abs() < 1.0e7 && (v - m * step).abs() <= SNAP_ULPS * v.abs().max(1.0)).then_some(m as i64)
}

impl Graph {
    /// `sin(a)`.
    pub fn sin(&mut self, a: Id) -> Id {
        self.trig(a, false)
    }

    /// `cos(a)`.
    pub fn cos(&mut self, a: Id) -> Id {
        self.trig(a, true)
    }

    fn split_angle(&self, a: Id) -> Angle {
        let mut angle = Angle {
            rest: Vec::new(),
            constant: Num::ZERO,
            k: Num::ZERO,
        };
        let mut float_part = 0.0;
        let pi_term = |angle: &mut Angle, coef: Num, float_part: &mut f64| {
            if coef.is_exact() {
                angle.k = angle.k.add(coef);
            } else {
                *float_part += coef.to_f64() * PI;
            }
        };
        match self.node(a) {
            Node::Num(Num::Float(v)) => float_part = *v,
            Node::Num(n) => angle.constant = *n,
            Node::Pi => angle.k = Num::ONE,
            Node::Mul(c, fs) if fs.len() == 1 && fs[0] == (self.pi_id(), 1) => {
                pi_term(&mut angle, *c, &mut float_part)
            }
            Node::Add(c, ts) => {
                match c {
                    Num::Float(v) => float_part = *v,
                    n => angle.constant = *n,
                }
                for &(t, k) in ts.iter() {
                    if matches!(self.node(t), Node::Pi) {
                        pi_term(&mut angle, k, &mut float_part);
                    } else {
                        angle.rest.push((t, k));
                    }
                }
            }
            _ => angle.rest.push((a, Num::ONE)),
        }
        if float_part != 0.0 {
            match twelfths_of_pi(float_part) {
                Some(m) => angle.k = angle.k.add(Num::Rat(m, 12)),
                None => angle.constant = angle.constant.add(Num::Float(float_part)),
            }
        }
        // A spec's decimal rounding of a multiple of π (`4.71238898038469`)
        // is an exact short decimal, yet means that multiple.
        if angle.constant.is_exact()
            && !angle.constant.is_zero()
            && let Some(m) = twelfths_of_pi(angle.constant.to_f64())
        {
            angle.k = angle.k.add(Num::Rat(m, 12));
            angle.constant = Num::ZERO;
        }
        angle
    }

    fn pi_id(&self) -> Id {
        self.find_node(&Node::Pi).unwrap_or(Id(u32::MAX))
    }

    fn trig(&mut self, a: Id, is_cos: bool) -> Id {
        if self.info(a).undefined {
            return self.undefined();
        }
        let angle = self.split_angle(a);
        let mut rest = self.sum(angle.constant, &angle.rest);
        let mut k = angle.k;
        let mut negate = false;
        if let Some(n) = self.as_num(rest).filter(|n| !n.is_zero()) {
            let v = (k.to_f64() * PI + n.to_f64()).sin_cos();
            return self.num(Num::float(if is_cos { v.1 } else { v.0 }).unwrap_or(Num::ZERO));
        }
        if self.leading_sign_negative(rest) {
            rest = self.neg(rest);
            k = k.neg();
            negate = !is_cos;
        }
        // k mod 2 in [0, 2), then whole quarter turns j and remainder r in [0, 1/2).
        let Num::Rat(p, q) = k else {
            unreachable!("π coefficients are exact")
        };
        let two_q = 2 * q as i128;
        let p_mod = (p as i128).rem_euclid(two_q);
        let j = (2 * p_mod / q as i128) as i64;
        let r = Num::from_parts(2 * p_mod as i64 - j * q, 2 * q);
        // sin(θ + jπ/2) = [sin, cos, −sin, −cos][j]; cos(θ + jπ/2) = [cos, −sin, −cos, sin][j].
        let (use_cos, flip) = match (is_cos, j) {
            (false, 0) => (false, false),
            (false, 1) => (true, false),
            (false, 2) => (false, true),
            (false, _) => (true, true),
            (true, 0) => (true, false),
            (true, 1) => (false, true),
            (true, 2) => (true, true),
            (true, _) => (false, false),
        };
        negate ^= flip;
        let value = if self.as_num(rest) == Some(Num::ZERO) {
            self.exact_trig(r, use_cos)
        } else {
            let pi = self.pi();
            let theta = self.sum(Num::ZERO, &[(rest, Num::ONE), (pi, r)]);
            self.intern(if use_cos {
                Node::Cos(theta)
            } else {
                Node::Sin(theta)
            })
        };
        if negate { self.neg(value) } else { value }
    }

    /// sin(rπ) or cos(rπ) for 0 ≤ r < 1/2: exact for multiples of π/6 and π/4.
    fn exact_trig(&mut self, r: Num, is_cos: bool) -> Id {
        // sin(rπ) = cos((1/2 − r)π).
        let s = if is_cos { Num::Rat(1, 2).sub(r) } else { r };
        let root = |g: &mut Graph, n: i64| {
            let c = g.num(Num::int(n));
            let rt = g.sqrt(c);
            g.mul_num(rt, Num::Rat(1, 2))
        };
        match s {
            Num::Rat(0, _) => self.num(Num::ZERO),
            Num::Rat(1, 6) => self.num(Num::Rat(1, 2)),
            Num::Rat(1, 4) => root(self, 2),
            Num::Rat(1, 3) => root(self, 3),
            Num::Rat(1, 2) => self.num(Num::ONE),
            _ => {
                let pi = self.pi();
                let theta = self.mul_num(pi, r);
                self.intern(if is_cos {
                    Node::Cos(theta)
                } else {
                    Node::Sin(theta)
                })
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frac_pi(g: &mut Graph, p: i64, q: i64) -> Id {
        let pi = g.pi();
        g.mul_num(pi, Num::Rat(p, q))
    }

    #[test]
    fn sixths_and_quarters_of_pi_are_exact() {
        let mut g = Graph::new();
        // (p, q, sin, cos) with sin/cos as f64 computed independently.
        for n in -24..=24 {
            for q in [6i64, 4] {
                let a = frac_pi(&mut g, n, q);
                let (s, c) = (g.sin(a), g.cos(a));
                assert!(g.is_constant(s) && g.is_constant(c));
                let angle = n as f64 * PI / q as f64;
                let (sv, cv) = (g.eval_constant(s).unwrap(), g.eval_constant(c).unwrap());
                assert!(
                    (sv - angle.sin()).abs() < 1e-14,
                    "sin({n}π/{q}) = {sv}: {}",
                    g.to_text(s)
                );
                assert!((cv - angle.cos()).abs() < 1e-14, "cos({n}π/{q})");
                if (angle.sin()).abs() < 1e-9 {
                    assert_eq!(
                        g.as_num(s),
                        Some(Num::ZERO),
                        "sin({n}π/{q}) is an exact zero"
                    );
                }
                if (angle.cos()).abs() < 1e-9 {
                    assert_eq!(
                        g.as_num(c),
                        Some(Num::ZERO),
                        "cos({n}π/{q}) is an exact zero"
                    );
                }
            }
        }
    }

    #[test]
    fn float_angles_snap_to_exact_fractions() {
        let mut g = Graph::new();
        let half_pi = g.num(Num::Float(std::f64::consts::FRAC_PI_2));
        let c = g.cos(half_pi);
        assert_eq!(g.as_num(c), Some(Num::ZERO));
        let s = g.sin(half_pi);
        assert_eq!(g.as_num(s), Some(Num::ONE));
        let sixth = g.num(Num::Float(-PI / 6.0));
        let s6 = g.sin(sixth);
        assert_eq!(g.as_num(s6), Some(Num::Rat(-1, 2)));
        let generic = g.num(Num::Float(0.3));
        let sg = g.sin(generic);
        assert_eq!(g.as_num(sg), Some(Num::Float(0.3f64.sin())));
        // 3π/2 rounded to 15 digits is an exact short decimal, still 3π/2.
        let x = g.sym("x");
        let three_halves = g.num(Num::float(4.71238898038469).unwrap());
        assert!(g.as_num(three_halves).unwrap().is_exact());
        let shifted = g.add(x, three_halves);
        let sx = g.sin(x);
        assert_eq!(g.cos(shifted), sx);
    }

    #[test]
    fn quarter_turn_shifts_and_symmetry() {
        let mut g = Graph::new();
        let x = g.sym("x");
        let (sx, cx) = (g.sin(x), g.cos(x));
        let nsx = g.neg(sx);
        let ncx = g.neg(cx);
        let half = frac_pi(&mut g, 1, 2);
        let x_half = g.add(x, half);
        assert_eq!(g.sin(x_half), cx);
        assert_eq!(g.cos(x_half), nsx);
        let pi = g.pi();
        let x_pi = g.add(x, pi);
        assert_eq!(g.sin(x_pi), nsx);
        assert_eq!(g.cos(x_pi), ncx);
        let mx = g.neg(x);
        assert_eq!(g.sin(mx), nsx);
        assert_eq!(g.cos(mx), cx);
        let float_half = g.num(Num::Float(-std::f64::consts::FRAC_PI_2));
        let x_fh = g.add(x, float_half);
        assert_eq!(g.cos(x_fh), sx);
        // sin(π/3 − x) = cos(x + π/6)
        let third = frac_pi(&mut g, 1, 3);
        let t = g.sub(third, x);
        let sixth = frac_pi(&mut g, 1, 6);
        let x6 = g.add(x, sixth);
        let c6 = g.cos(x6);
        assert_eq!(g.sin(t), c6);
    }
}
