//! Entries as polynomials in their atoms: expansion, `cos² = 1 − sin²`,
//! and the arithmetic of monomials the grouping needs.

use std::collections::{BTreeMap, HashMap};

use symdyn_expr::{Graph, Id, Node, Num};

/// Most monomials an entry is expanded into before the engine's printer is
/// used instead (an expansion can be exponential in a long chain).
pub(super) const MAX_TERMS: usize = 2000;

/// `Π atomᵉ`, sorted by atom id, no zero exponent.
pub(super) type Monomial = Vec<(Id, i32)>;

/// A polynomial in atoms (negative exponents allowed).
#[derive(Clone, Debug, Default)]
pub(super) struct Poly(pub(super) BTreeMap<Monomial, Num>);

impl Poly {
    pub(super) fn constant(c: Num) -> Poly {
        let mut p = Poly::default();
        p.add_term(Vec::new(), c);
        p
    }

    pub(super) fn atom(id: Id, e: i32) -> Poly {
        let mut p = Poly::default();
        p.add_term(vec![(id, e)], Num::ONE);
        p
    }

    pub(super) fn add_term(&mut self, m: Monomial, c: Num) {
        let sum = self.0.get(&m).map_or(c, |&old| old + c);
        if sum.is_zero() {
            self.0.remove(&m);
        } else {
            self.0.insert(m, sum);
        }
    }

    pub(super) fn add_scaled(&mut self, other: &Poly, k: Num) {
        for (m, &c) in &other.0 {
            self.add_term(m.clone(), c * k);
        }
    }

    pub(super) fn mul(&self, other: &Poly) -> Option<Poly> {
        if self.0.len().saturating_mul(other.0.len()) > MAX_TERMS * 8 {
            return None;
        }
        let mut out = Poly::default();
        for (a, &ca) in &self.0 {
            for (b, &cb) in &other.0 {
                out.add_term(monomial_product(a, b), ca * cb);
            }
        }
        (out.0.len() <= MAX_TERMS).then_some(out)
    }

    pub(super) fn is_exact(&self) -> bool {
        self.0.values().all(|c| c.is_exact())
    }
}

pub(super) fn monomial_product(a: &Monomial, b: &Monomial) -> Monomial {
    let mut out: BTreeMap<Id, i32> = a.iter().copied().collect();
    for &(id, e) in b {
        *out.entry(id).or_insert(0) += e;
    }
    out.into_iter().filter(|&(_, e)| e != 0).collect()
}

/// `id` expanded into monomials; `None` past [`MAX_TERMS`].
pub(super) fn expand(g: &Graph, id: Id, memo: &mut HashMap<Id, Poly>) -> Option<Poly> {
    if let Some(p) = memo.get(&id) {
        return Some(p.clone());
    }
    let p = match g.node(id) {
        Node::Num(c) => Poly::constant(*c),
        Node::Add(c, terms) => {
            let mut p = Poly::constant(*c);
            for &(t, k) in terms.iter() {
                let t = expand(g, t, memo)?;
                p.add_scaled(&t, k);
                if p.0.len() > MAX_TERMS {
                    return None;
                }
            }
            p
        }
        Node::Mul(c, factors) => {
            let mut p = Poly::constant(*c);
            for &(f, e) in factors.iter() {
                let fp = if e > 0 {
                    let base = expand(g, f, memo)?;
                    let mut power = base.clone();
                    for _ in 1..e {
                        power = power.mul(&base)?;
                    }
                    power
                } else {
                    // A denominator stays one atom (a sum under a fraction bar
                    // is not expanded).
                    Poly::atom(f, e)
                };
                p = p.mul(&fp)?;
            }
            p
        }
        _ => Poly::atom(id, 1),
    };
    memo.insert(id, p.clone());
    Some(p)
}

/// `cos²ᵏ x → (1 − sin² x)ᵏ` wherever `sin x` exists in the graph.
pub(super) fn pythagorean(g: &Graph, p: &Poly) -> Option<Poly> {
    let mut out = Poly::default();
    for (m, &c) in &p.0 {
        let mut term = Poly::constant(c);
        for &(id, e) in m {
            let sine = match g.node(id) {
                Node::Cos(x) if e >= 2 => g.find_node(&Node::Sin(*x)),
                _ => None,
            };
            let factor = match sine {
                Some(s) => {
                    let mut one_minus = Poly::constant(Num::ONE);
                    one_minus.add_term(vec![(s, 2)], Num::MINUS_ONE);
                    let mut f = Poly::constant(Num::ONE);
                    for _ in 0..e / 2 {
                        f = f.mul(&one_minus)?;
                    }
                    if e % 2 == 1 {
                        f = f.mul(&Poly::atom(id, 1))?;
                    }
                    f
                }
                None => Poly::atom(id, e),
            };
            term = term.mul(&factor)?;
        }
        out.add_scaled(&term, Num::ONE);
    }
    Some(out)
}

/// `p / m` for a monomial `m` dividing every term.
pub(super) fn divided(p: &Poly, m: &Monomial) -> Poly {
    let inv = inverse(m);
    let mut out = Poly::default();
    for (k, &c) in &p.0 {
        out.add_term(monomial_product(k, &inv), c);
    }
    out
}

pub(super) fn inverse(m: &Monomial) -> Monomial {
    m.iter().map(|&(id, e)| (id, -e)).collect()
}

/// The atoms every monomial has, each to its lowest positive power.
pub(super) fn common_factor<'a>(monomials: impl Iterator<Item = &'a Monomial>) -> Monomial {
    let mut common: Option<BTreeMap<Id, i32>> = None;
    for m in monomials {
        let here: BTreeMap<Id, i32> = m.iter().copied().filter(|&(_, e)| e > 0).collect();
        common = Some(match common {
            None => here,
            Some(c) => c
                .into_iter()
                .filter_map(|(id, e)| here.get(&id).map(|&h| (id, e.min(h))))
                .collect(),
        });
    }
    common.unwrap_or_default().into_iter().collect()
}
