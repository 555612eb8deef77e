//! Common-subexpression elimination: lowering the canonical graph of a set
//! of outputs to a [`Schedule`].
//!
//! Hash-consing already shares identical subtrees. Flattening at
//! construction, though, copies the terms of a sum into every sum built on
//! it (`p₂ = p₁ + R·d` stores all terms of `p₁` again), so lowering undoes
//! that where it pays:
//!
//! 1. **Constant parts fold**: symbol-free subtrees (`√2/2`, `π/3`) become
//!    `f64` constants, merged into the coefficient of their term.
//! 2. **Reuse**: a sum (product) whose terms (factors) include all those of
//!    another needed, smaller sum (product), up to one common scale factor,
//!    reads that one instead of recomputing it (`p₂ = p₁ + …`).
//! 3. **Equal coefficients factor out**: `2a + 2b + c` is emitted as
//!    `2·(a + b) + c` (one multiplication instead of two); the inner sum is
//!    a canonical node, so it is shared wherever it recurs.
//! 4. Nodes used more than once, powers' bases, and sin/cos pairs of one
//!    argument become temporaries; everything else is inlined.

use rustc_hash::{FxHashMap, FxHashSet};

use crate::error::EvalError;
use crate::graph::{Graph, with_graph};
use crate::handle::Expr;
use crate::node::{Id, Node};
use crate::num::Num;
use crate::schedule::{Op, Operand, Schedule, Step, Term};

/// How an id is computed, after constant folding, reuse and factoring.
#[derive(Clone, Debug)]
enum Form {
    /// A symbol or a constant: no operation.
    Leaf(Operand, bool),
    /// `c + Σ kᵢ·xᵢ`.
    Sum(f64, Vec<(Num, Id)>),
    /// `c · Π xᵢ^eᵢ`.
    Product(Num, Vec<(Id, i32)>),
    /// A function of its children (`Sin`, `Cos`, `Sqrt`, `Atan2`, `Abs`).
    Call(Node),
}

impl Form {
    fn children(&self) -> Vec<(Id, usize)> {
        match self {
            Form::Leaf(..) => Vec::new(),
            Form::Sum(_, ps) => ps.iter().map(|p| (p.1, 1)).collect(),
            Form::Product(_, fs) => fs
                .iter()
                .map(|f| (f.0, f.1.unsigned_abs() as usize))
                .collect(),
            Form::Call(n) => n.children().into_iter().map(|c| (c, 1)).collect(),
        }
    }
}

/// At most this many candidates are tried per term when looking for reuse.
const MAX_CANDIDATES: usize = 32;

/// At most this many sums (products) containing one term (factor) are
/// compared when looking for shared partial sums (products).
const MAX_POSTINGS: usize = 64;

/// Total degree of a list of factors.
fn degree(fs: &[(Id, i32)]) -> usize {
    fs.iter().map(|f| f.1.unsigned_abs() as usize).sum()
}

/// A float scale within rounding error of ±1 is ±1 (no multiplication).
fn snap_unit(k: Num) -> Num {
    if !k.is_exact() && (k.to_f64().abs() - 1.0).abs() <= 1e-14 {
        if k.is_negative() {
            Num::MINUS_ONE
        } else {
            Num::ONE
        }
    } else {
        k
    }
}

/// A scale factor rounded to about 11 significant digits, so that ratios
/// computed along different float paths compare equal.
fn ratio_key(r: f64) -> u64 {
    r.to_bits() & !0xffff
}

struct Lowering<'g> {
    g: &'g mut Graph,
    constants: FxHashMap<Id, f64>,
    split_sums: FxHashMap<Id, (f64, Vec<(Num, Id)>)>,
    split_products: FxHashMap<Id, (Num, Vec<(Id, i32)>)>,
    /// Needed sums by their first term, largest first.
    sums_by_first: FxHashMap<Id, Vec<(usize, Id)>>,
    /// Needed products by their first factor, largest first.
    products_by_first: FxHashMap<Id, Vec<(usize, Id)>>,
    forms: FxHashMap<Id, Form>,
    in_progress: FxHashSet<Id>,
}

/// Builds the schedule of `outputs` in the thread's graph.
pub(crate) fn schedule(outputs: &[Expr]) -> Result<Schedule, EvalError> {
    let roots: Vec<Id> = outputs.iter().map(|e| e.id()).collect();
    with_graph(|g| schedule_ids(g, &roots))
}

fn schedule_ids(g: &mut Graph, roots: &[Id]) -> Result<Schedule, EvalError> {
    if roots.iter().any(|&r| g.info(r).undefined) {
        return Err(EvalError::DivisionByZero);
    }
    let needed = g.reachable(roots);
    let mut l = Lowering {
        g,
        constants: FxHashMap::default(),
        split_sums: FxHashMap::default(),
        split_products: FxHashMap::default(),
        sums_by_first: FxHashMap::default(),
        products_by_first: FxHashMap::default(),
        forms: FxHashMap::default(),
        in_progress: FxHashSet::default(),
    };
    l.index(&needed);
    l.extract_common_sums(&needed);
    l.extract_common_products(&needed);
    // Forms of everything the outputs reach, and how often each is read.
    let mut uses: FxHashMap<Id, usize> = FxHashMap::default();
    let mut order: Vec<Id> = Vec::new();
    let mut seen: FxHashSet<Id> = FxHashSet::default();
    for &r in roots {
        *uses.entry(r).or_default() += 1;
        l.post_order(r, &mut seen, &mut order, &mut uses);
    }
    if l.merge_single_use_sums(&order, &uses) {
        (uses, order, seen) = (FxHashMap::default(), Vec::new(), FxHashSet::default());
        for &r in roots {
            *uses.entry(r).or_default() += 1;
            l.post_order(r, &mut seen, &mut order, &mut uses);
        }
    }
    // Sines and cosines of one argument are computed together.
    let mut trig: FxHashMap<Id, (Option<Id>, Option<Id>)> = FxHashMap::default();
    for &id in &order {
        if let Form::Call(Node::Sin(a)) = l.forms[&id] {
            trig.entry(a).or_default().0 = Some(id);
        } else if let Form::Call(Node::Cos(a)) = l.forms[&id] {
            trig.entry(a).or_default().1 = Some(id);
        }
    }
    let paired = |form: &Form| match form {
        Form::Call(Node::Sin(a) | Node::Cos(a)) => matches!(trig.get(a), Some((Some(_), Some(_)))),
        _ => false,
    };
    let mut e = Emitter {
        temp_of: FxHashMap::default(),
        steps: Vec::new(),
        temps: 0,
    };
    let is_temp: FxHashSet<Id> = order
        .iter()
        .copied()
        .filter(|id| {
            let f = &l.forms[id];
            !matches!(f, Form::Leaf(..)) && (uses[id] > 1 || paired(f))
        })
        .collect();
    for &id in &order {
        if !is_temp.contains(&id) || e.temp_of.contains_key(&id) {
            continue;
        }
        match l.forms[&id].clone() {
            Form::Call(Node::Sin(a) | Node::Cos(a)) if paired(&l.forms[&id]) => {
                let (Some(s), Some(c)) = trig[&a] else {
                    unreachable!()
                };
                let arg = e.operand(&l, &is_temp, a);
                let (sin, cos) = (e.temps, e.temps + 1);
                e.temps += 2;
                e.temp_of.insert(s, (sin, false));
                e.temp_of.insert(c, (cos, false));
                e.steps.push(Step::SinCos { sin, cos, arg });
            }
            _ => {
                let (value, negated) = e.build(&l, &is_temp, id);
                let op = match value {
                    Operand::Op(op) => *op,
                    other => Op::Sum(vec![Term {
                        negated: false,
                        value: other,
                    }]),
                };
                let temp = e.temps;
                e.temps += 1;
                e.temp_of.insert(id, (temp, negated));
                e.steps.push(Step::Let { temp, op });
            }
        }
    }
    let outputs = roots
        .iter()
        .map(|&r| {
            let (value, negated) = e.operand_signed(&l, &is_temp, r);
            if negated {
                Operand::Op(Box::new(Op::Neg(value)))
            } else {
                value
            }
        })
        .collect();
    Ok(Schedule {
        steps: e.steps,
        outputs,
        temps: e.temps,
    })
}

impl Lowering<'_> {
    /// The value of a constant node.
    fn constant(&mut self, id: Id) -> f64 {
        if let Some(&v) = self.constants.get(&id) {
            return v;
        }
        let v = match self.g.node(id).clone() {
            Node::Num(n) => n.to_f64(),
            Node::Pi => std::f64::consts::PI,
            Node::Add(c, ts) => ts.iter().fold(c.to_f64(), |acc, &(t, k)| {
                acc + k.to_f64() * self.constant(t)
            }),
            Node::Mul(c, fs) => fs
                .iter()
                .fold(c.to_f64(), |acc, &(f, e)| acc * self.constant(f).powi(e)),
            Node::Sin(a) => self.constant(a).sin(),
            Node::Cos(a) => self.constant(a).cos(),
            Node::Sqrt(a) => self.constant(a).sqrt(),
            Node::Atan2(y, x) => self.constant(y).atan2(self.constant(x)),
            Node::Abs(a) => self.constant(a).abs(),
            Node::Sym(_) | Node::Undefined => unreachable!("only symbol-free nodes are constants"),
        };
        self.constants.insert(id, v);
        v
    }

    fn num(v: f64) -> Num {
        Num::float(v).unwrap_or(Num::Float(v))
    }

    /// The terms of a sum with constant parts folded.
    fn split_sum(&mut self, id: Id) -> (f64, Vec<(Num, Id)>) {
        if let Some(s) = self.split_sums.get(&id) {
            return s.clone();
        }
        let Node::Add(c, ts) = self.g.node(id).clone() else {
            unreachable!()
        };
        let mut constant = c.to_f64();
        let mut parts: Vec<(Num, Id)> = Vec::with_capacity(ts.len());
        for &(t, k) in ts.iter() {
            if self.g.is_constant(t) {
                constant += k.to_f64() * self.constant(t);
                continue;
            }
            match self.g.node(t).clone() {
                Node::Mul(m, fs) if fs.iter().any(|f| self.g.is_constant(f.0)) => {
                    let (scale, rest) = self.split_factors(&fs);
                    let rest = self.g.product(Num::ONE, &rest);
                    parts.push((k * m * Self::num(scale), rest));
                }
                _ => parts.push((k, t)),
            }
        }
        parts.sort_by_key(|p| p.1);
        let mut merged: Vec<(Num, Id)> = Vec::with_capacity(parts.len());
        for (k, t) in parts {
            match merged.last_mut() {
                Some(last) if last.1 == t => last.0 = last.0 + k,
                _ => merged.push((k, t)),
            }
        }
        merged.retain(|p| !p.0.is_zero());
        self.split_sums.insert(id, (constant, merged.clone()));
        (constant, merged)
    }

    /// `(Π constant factors, other factors)`.
    fn split_factors(&mut self, fs: &[(Id, i32)]) -> (f64, Vec<(Id, i32)>) {
        let mut scale = 1.0;
        let mut rest = Vec::with_capacity(fs.len());
        for &(f, e) in fs {
            if self.g.is_constant(f) {
                scale *= self.constant(f).powi(e);
            } else {
                rest.push((f, e));
            }
        }
        (scale, rest)
    }

    fn split_product(&mut self, id: Id) -> (Num, Vec<(Id, i32)>) {
        if let Some(s) = self.split_products.get(&id) {
            return s.clone();
        }
        let Node::Mul(c, fs) = self.g.node(id).clone() else {
            unreachable!()
        };
        let (scale, rest) = self.split_factors(&fs);
        let s = (c * Self::num(scale), rest);
        self.split_products.insert(id, s.clone());
        s
    }

    /// Indexes the needed sums and products by their first term/factor.
    fn index(&mut self, needed: &[Id]) {
        for &id in needed {
            if self.g.is_constant(id) {
                continue;
            }
            match self.g.node(id) {
                Node::Add(..) => {
                    let (_, parts) = self.split_sum(id);
                    if parts.len() >= 2 {
                        self.sums_by_first
                            .entry(parts[0].1)
                            .or_default()
                            .push((parts.len(), id));
                    }
                }
                Node::Mul(..) => {
                    let (_, fs) = self.split_product(id);
                    if degree(&fs) >= 2 && fs.iter().all(|f| f.1 > 0) {
                        self.products_by_first
                            .entry(fs[0].0)
                            .or_default()
                            .push((degree(&fs), id));
                    }
                }
                _ => {}
            }
        }
        for v in self
            .sums_by_first
            .values_mut()
            .chain(self.products_by_first.values_mut())
        {
            v.sort_by(|a, b| b.0.cmp(&a.0).then(a.1.cmp(&b.1)));
        }
    }

    /// For each needed sum, the largest set of terms it shares (up to one
    /// scale factor) with another needed sum becomes a sum node of its own,
    /// offered to the reuse pass: flattening `n₃ + …` into `n₂` copied
    /// those terms, and this recovers the shared partial sum.
    fn extract_common_sums(&mut self, needed: &[Id]) {
        let sums: Vec<Id> = needed
            .iter()
            .copied()
            .filter(|&id| !self.g.is_constant(id) && matches!(self.g.node(id), Node::Add(..)))
            .collect();
        let mut postings: FxHashMap<Id, Vec<(Id, Num)>> = FxHashMap::default();
        for &s in &sums {
            for (k, t) in self.split_sum(s).1 {
                postings.entry(t).or_default().push((s, k));
            }
        }
        for &s in &sums {
            let (_, parts) = self.split_sum(s);
            if parts.len() < 3 {
                continue;
            }
            let mut overlap: FxHashMap<(Id, u64), usize> = FxHashMap::default();
            for &(k, t) in &parts {
                let Some(list) = postings.get(&t) else {
                    continue;
                };
                for &(other, ko) in list.iter().take(MAX_POSTINGS) {
                    if other != s {
                        *overlap
                            .entry((other, ratio_key(ko.to_f64() / k.to_f64())))
                            .or_default() += 1;
                    }
                }
            }
            let best = overlap
                .into_iter()
                .filter(|&(_, n)| n >= 2 && n < parts.len())
                .max_by(|a, b| {
                    a.1.cmp(&b.1)
                        .then(b.0.0.cmp(&a.0.0))
                        .then(b.0.1.cmp(&a.0.1))
                });
            let Some(((other, _), _)) = best else {
                continue;
            };
            let (_, other_parts) = self.split_sum(other);
            let theirs: FxHashMap<Id, Num> = other_parts.iter().map(|p| (p.1, p.0)).collect();
            let first = parts
                .iter()
                .find_map(|&(k, t)| theirs.get(&t).map(|&ko| ko.to_f64() / k.to_f64()));
            let Some(lambda) = first else { continue };
            let common: Vec<(Id, Num)> = parts
                .iter()
                .filter(|&&(k, t)| {
                    theirs.get(&t).is_some_and(|&ko| {
                        (ko.to_f64() - lambda * k.to_f64()).abs() <= 1e-12 * ko.to_f64().abs()
                    })
                })
                .map(|&(k, t)| (t, k))
                .collect();
            if common.len() < 2 || common.len() >= other_parts.len() {
                continue;
            }
            let mut i = self.g.sum(Num::ZERO, &common);
            if self.g.leading_sign_negative(i) {
                i = self.g.neg(i);
            }
            if matches!(self.g.node(i), Node::Add(..)) {
                self.offer_sum(i);
            }
        }
    }

    /// Makes `i` a candidate for reuse.
    fn offer_sum(&mut self, i: Id) {
        let (_, parts) = self.split_sum(i);
        if parts.len() < 2 {
            return;
        }
        let list = self.sums_by_first.entry(parts[0].1).or_default();
        if !list.iter().any(|e| e.1 == i) {
            list.push((parts.len(), i));
            list.sort_by(|a, b| b.0.cmp(&a.0).then(a.1.cmp(&b.1)));
        }
    }

    /// The products' counterpart of [`Lowering::extract_common_sums`]:
    /// shared sets of factors (same exponents) become a product node.
    fn extract_common_products(&mut self, needed: &[Id]) {
        let products: Vec<Id> = needed
            .iter()
            .copied()
            .filter(|&id| !self.g.is_constant(id) && matches!(self.g.node(id), Node::Mul(..)))
            .collect();
        let mut postings: FxHashMap<(Id, i32), Vec<Id>> = FxHashMap::default();
        for &p in &products {
            for f in self.split_product(p).1 {
                postings.entry(f).or_default().push(p);
            }
        }
        for &p in &products {
            let (_, fs) = self.split_product(p);
            if fs.len() < 3 {
                continue;
            }
            let mut overlap: FxHashMap<Id, usize> = FxHashMap::default();
            for f in &fs {
                for &other in postings.get(f).into_iter().flatten().take(MAX_POSTINGS) {
                    if other != p {
                        *overlap.entry(other).or_default() += 1;
                    }
                }
            }
            let best = overlap
                .into_iter()
                .filter(|&(_, n)| n >= 2 && n < fs.len())
                .max_by(|a, b| a.1.cmp(&b.1).then(b.0.cmp(&a.0)));
            let Some((other, _)) = best else { continue };
            let (_, other_fs) = self.split_product(other);
            let common: Vec<(Id, i32)> = fs
                .iter()
                .copied()
                .filter(|f| other_fs.contains(f))
                .collect();
            if common.len() < 2 || common.len() >= other_fs.len() {
                continue;
            }
            let i = self.g.product(Num::ONE, &common);
            if matches!(self.g.node(i), Node::Mul(..)) {
                let (_, ifs) = self.split_product(i);
                let list = self.products_by_first.entry(ifs[0].0).or_default();
                if !list.iter().any(|e| e.1 == i) {
                    list.push((degree(&ifs), i));
                    list.sort_by(|a, b| b.0.cmp(&a.0).then(a.1.cmp(&b.1)));
                }
            }
        }
    }

    /// `0.34·x + 0.09·(x − 0.032·y)` → `0.43·x − 0.00288·y`: a scaled sum read
    /// only once is merged into its parent sum when that costs fewer
    /// operations (its terms meet like terms of the parent). Returns whether
    /// any form changed.
    fn merge_single_use_sums(&mut self, order: &[Id], uses: &FxHashMap<Id, usize>) -> bool {
        let nonunit = |k: Num| isize::from(!k.abs().is_one() && !k.is_zero());
        let mut changed = false;
        for &id in order {
            let Form::Sum(mut c, mut parts) = self.forms[&id].clone() else {
                continue;
            };
            let mut rewritten = false;
            let mut i = 0;
            while i < parts.len() {
                let (k, t) = parts[i];
                let inner = match self.forms.get(&t) {
                    Some(Form::Sum(ct, tparts))
                        if !k.abs().is_one() && uses.get(&t) == Some(&1) =>
                    {
                        (*ct, tparts.clone())
                    }
                    _ => {
                        i += 1;
                        continue;
                    }
                };
                let (ct, tparts) = inner;
                // Nested: k·(…) is one multiplication and one addition in the
                // parent, plus the inner sum's own operations.
                let nested = 1
                    + tparts.len() as isize
                    + isize::from(ct != 0.0)
                    + tparts.iter().map(|p| nonunit(p.0)).sum::<isize>();
                let position: FxHashMap<Id, usize> = parts
                    .iter()
                    .enumerate()
                    .filter(|(j, _)| *j != i)
                    .map(|(j, p)| (p.1, j))
                    .collect();
                let mut merged = isize::from(ct != 0.0 && c == 0.0);
                for &(ki, u) in &tparts {
                    let new = k * ki;
                    match position.get(&u) {
                        Some(&j) => {
                            let combined = parts[j].0 + new;
                            // A cancelled term also saves its addition.
                            merged += nonunit(combined)
                                - nonunit(parts[j].0)
                                - isize::from(combined.is_zero());
                        }
                        None => merged += 1 + nonunit(new),
                    }
                }
                if merged >= nested {
                    i += 1;
                    continue;
                }
                c += k.to_f64() * ct;
                parts.remove(i);
                for (ki, u) in tparts {
                    let new = k * ki;
                    match parts.iter_mut().find(|p| p.1 == u) {
                        Some(p) => p.0 = p.0 + new,
                        None => parts.push((new, u)),
                    }
                }
                parts.retain(|p| !p.0.is_zero());
                rewritten = true;
            }
            if rewritten {
                self.forms.insert(id, Form::Sum(c, parts));
                changed = true;
            }
        }
        changed
    }

    /// Post-order walk over forms, counting reads.
    fn post_order(
        &mut self,
        root: Id,
        seen: &mut FxHashSet<Id>,
        order: &mut Vec<Id>,
        uses: &mut FxHashMap<Id, usize>,
    ) {
        let mut stack: Vec<(Id, bool)> = vec![(root, false)];
        while let Some((id, expanded)) = stack.pop() {
            if expanded {
                order.push(id);
                continue;
            }
            if !seen.insert(id) {
                continue;
            }
            let form = self.form(id);
            stack.push((id, true));
            let children = form.children();
            for &(c, n) in children.iter().rev() {
                *uses.entry(c).or_default() += n;
                if !seen.contains(&c) {
                    stack.push((c, false));
                }
            }
        }
    }

    fn form(&mut self, id: Id) -> Form {
        if let Some(f) = self.forms.get(&id) {
            return f.clone();
        }
        let first_visit = self.in_progress.insert(id);
        let form = self.compute_form(id, first_visit);
        self.in_progress.remove(&id);
        self.forms.insert(id, form.clone());
        form
    }

    fn compute_form(&mut self, id: Id, rewrite: bool) -> Form {
        if self.g.is_constant(id) {
            let v = self.constant(id);
            return Form::Leaf(Operand::Const(v.abs()), v < 0.0);
        }
        match self.g.node(id).clone() {
            Node::Sym(s) => Form::Leaf(Operand::Sym(self.g.name(s).to_owned()), false),
            // S and −S are one temporary: the sum with a positive leading
            // term is computed, its negation is free.
            Node::Add(..) if self.g.leading_sign_negative(id) => {
                let n = self.g.neg(id);
                Form::Sum(0.0, vec![(Num::MINUS_ONE, n)])
            }
            Node::Add(..) => {
                let (c, parts) = self.split_sum(id);
                if !rewrite {
                    return Form::Sum(c, parts);
                }
                let (c, parts) = self.reuse_sums(id, c, parts);
                let factored = self.factor_coefficients(parts.clone());
                // A sum that is one coefficient times itself gains nothing.
                if factored.iter().any(|p| p.1 == id) {
                    return Form::Sum(c, parts);
                }
                Form::Sum(c, factored)
            }
            Node::Mul(..) => {
                let (c, fs) = self.split_product(id);
                if !rewrite {
                    return Form::Product(c, fs);
                }
                let (c, fs) = self.reuse_products(id, c, fs);
                Form::Product(c, fs)
            }
            node => Form::Call(node),
        }
    }

    /// Replaces groups of terms that form another needed sum by that sum.
    fn reuse_sums(&mut self, id: Id, mut c: f64, parts: Vec<(Num, Id)>) -> (f64, Vec<(Num, Id)>) {
        let mut left: FxHashMap<Id, Num> = parts.iter().map(|p| (p.1, p.0)).collect();
        let mut out = Vec::with_capacity(parts.len());
        for &(k, t) in &parts {
            if !left.contains_key(&t) {
                continue;
            }
            let candidates = self.sums_by_first.get(&t).cloned().unwrap_or_default();
            let mut matched = None;
            for &(size, d) in candidates
                .iter()
                .filter(|c| c.0 <= left.len() && c.0 < parts.len() && c.1 != id)
                .take(MAX_CANDIDATES)
            {
                let (cd, dparts) = self.split_sum(d);
                let Some(lambda) = dparts[0].0.recip().map(|r| snap_unit(k * r)) else {
                    continue;
                };
                let fits = dparts.iter().all(|&(kd, u)| {
                    left.get(&u)
                        .is_some_and(|&ku| ku.approx_eq(kd * lambda, 1e-15))
                });
                let const_fits = cd == 0.0 || (c - lambda.to_f64() * cd).abs() <= 1e-15 * c.abs();
                if fits && const_fits && size >= 2 {
                    matched = Some((d, lambda, cd, dparts));
                    break;
                }
            }
            match matched {
                Some((d, lambda, cd, dparts)) => {
                    for (_, u) in dparts {
                        left.remove(&u);
                    }
                    if cd != 0.0 {
                        c = 0.0;
                    }
                    out.push((lambda, d));
                }
                None => {
                    left.remove(&t);
                    out.push((k, t));
                }
            }
        }
        (c, out)
    }

    /// Replaces factors that form (a power of) another needed, smaller
    /// product by it: `x²y²` reads `(xy)²`, `x²·y·z` reads `(xy)·(xz)`.
    fn reuse_products(&mut self, id: Id, mut c: Num, fs: Vec<(Id, i32)>) -> (Num, Vec<(Id, i32)>) {
        let mut left: FxHashMap<Id, i32> = fs.iter().copied().collect();
        let mut out = Vec::with_capacity(fs.len());
        for &(f, _) in &fs {
            while let Some(&e) = left.get(&f) {
                let left_degree: usize = left.values().map(|e| e.unsigned_abs() as usize).sum();
                let candidates = self.products_by_first.get(&f).cloned().unwrap_or_default();
                let mut matched = None;
                for &(_, d) in candidates
                    .iter()
                    .filter(|c| c.0 <= left_degree && c.1 != id)
                    .take(MAX_CANDIDATES)
                {
                    let (cd, dfs) = self.split_product(d);
                    let power = dfs
                        .iter()
                        .map(|(u, eu)| {
                            left.get(u)
                                .filter(|el| el.signum() == eu.signum())
                                .map_or(0, |el| el / eu)
                        })
                        .min()
                        .unwrap_or(0);
                    if power >= 1 && degree(&dfs) < degree(&fs) {
                        matched = Some((d, cd, dfs, power));
                        break;
                    }
                }
                let Some((d, cd, dfs, power)) = matched else {
                    left.remove(&f);
                    out.push((f, e));
                    break;
                };
                for (u, eu) in dfs {
                    let el = left.get_mut(&u).map_or(0, |el| {
                        *el -= eu * power;
                        *el
                    });
                    if el == 0 {
                        left.remove(&u);
                    }
                }
                c = c * cd.recip().and_then(|r| r.powi(power)).unwrap_or(Num::ONE);
                out.push((d, power));
            }
        }
        (c, out)
    }

    /// `2a + 2b + c` → `2·(a + b) + c`, the inner sum a canonical node.
    fn factor_coefficients(&mut self, parts: Vec<(Num, Id)>) -> Vec<(Num, Id)> {
        let mut groups: Vec<(Num, Vec<usize>)> = Vec::new();
        for (i, &(k, _)) in parts.iter().enumerate() {
            let a = k.abs();
            if a.is_one() {
                continue;
            }
            match groups.iter_mut().find(|g| g.0 == a) {
                Some(g) => g.1.push(i),
                None => groups.push((a, vec![i])),
            }
        }
        let mut replaced: FxHashMap<usize, Option<(Num, Id)>> = FxHashMap::default();
        for (a, members) in groups.into_iter().filter(|g| g.1.len() >= 2) {
            let sign = |k: Num| {
                if k.is_negative() {
                    Num::MINUS_ONE
                } else {
                    Num::ONE
                }
            };
            let inner: Vec<(Id, Num)> = members
                .iter()
                .map(|&i| (parts[i].1, sign(parts[i].0)))
                .collect();
            let mut g_id = self.g.sum(Num::ZERO, &inner);
            let mut coef = a;
            if self.g.leading_sign_negative(g_id) {
                g_id = self.g.neg(g_id);
                coef = -a;
            }
            replaced.insert(
                members[0],
                (!self.g.as_num(g_id).is_some_and(|n| n.is_zero())).then_some((coef, g_id)),
            );
            for &i in &members[1..] {
                replaced.insert(i, None);
            }
        }
        if replaced.is_empty() {
            return parts;
        }
        let mut out = Vec::with_capacity(parts.len());
        for (i, p) in parts.into_iter().enumerate() {
            match replaced.get(&i) {
                Some(Some(r)) => out.push(*r),
                Some(None) => {}
                None => out.push(p),
            }
        }
        out
    }
}

struct Emitter {
    temp_of: FxHashMap<Id, (usize, bool)>,
    steps: Vec<Step>,
    temps: usize,
}

impl Emitter {
    fn operand(&mut self, l: &Lowering<'_>, is_temp: &FxHashSet<Id>, id: Id) -> Operand {
        let (v, negated) = self.operand_signed(l, is_temp, id);
        if negated {
            Operand::Op(Box::new(Op::Neg(v)))
        } else {
            v
        }
    }

    /// The magnitude of `id` as an operand, and whether it is negated.
    fn operand_signed(
        &mut self,
        l: &Lowering<'_>,
        is_temp: &FxHashSet<Id>,
        id: Id,
    ) -> (Operand, bool) {
        if let Some(&(t, negated)) = self.temp_of.get(&id) {
            return (Operand::Temp(t), negated);
        }
        debug_assert!(
            !is_temp.contains(&id) || matches!(l.forms[&id], Form::Leaf(..)),
            "temporary {id:?} used before defined: {:?}",
            l.forms[&id]
        );
        self.build(l, is_temp, id)
    }

    fn build(&mut self, l: &Lowering<'_>, is_temp: &FxHashSet<Id>, id: Id) -> (Operand, bool) {
        match l.forms[&id].clone() {
            Form::Leaf(op, negated) => (op, negated),
            Form::Sum(c, parts) => {
                let mut terms: Vec<Term> = Vec::with_capacity(parts.len() + 1);
                for (k, t) in parts {
                    let (v, s) = self.operand_signed(l, is_temp, t);
                    let negated = k.is_negative() != s;
                    let a = k.abs();
                    match v {
                        Operand::Op(op) if a.is_one() && matches!(*op, Op::Sum(_)) => {
                            let Op::Sum(inner) = *op else { unreachable!() };
                            terms.extend(inner.into_iter().map(|t| Term {
                                negated: t.negated != negated,
                                value: t.value,
                            }));
                        }
                        v if a.is_one() => terms.push(Term { negated, value: v }),
                        v => terms.push(Term {
                            negated,
                            value: scaled(a.to_f64(), v),
                        }),
                    }
                }
                if c != 0.0 {
                    terms.push(Term {
                        negated: c < 0.0,
                        value: Operand::Const(c.abs()),
                    });
                }
                let negated = match terms.iter().position(|t| !t.negated) {
                    Some(i) => {
                        let first = terms.remove(i);
                        terms.insert(0, first);
                        false
                    }
                    None => {
                        terms.iter_mut().for_each(|t| t.negated = false);
                        true
                    }
                };
                if terms.len() == 1 {
                    return (
                        terms.pop().map(|t| t.value).unwrap_or(Operand::Const(0.0)),
                        negated,
                    );
                }
                (Operand::Op(Box::new(Op::Sum(terms))), negated)
            }
            Form::Product(c, fs) => {
                let mut negated = c.is_negative();
                let mut num: Vec<Operand> = Vec::new();
                let mut den: Vec<Operand> = Vec::new();
                if !c.abs().is_one() {
                    num.push(Operand::Const(c.abs().to_f64()));
                }
                for (f, e) in fs {
                    let (v, s) = self.operand_signed(l, is_temp, f);
                    negated ^= s && e % 2 != 0;
                    let list = if e > 0 { &mut num } else { &mut den };
                    for _ in 0..e.unsigned_abs() {
                        match v.clone() {
                            Operand::Op(op) if matches!(*op, Op::Product(_)) => {
                                let Op::Product(inner) = *op else {
                                    unreachable!()
                                };
                                list.extend(inner);
                            }
                            v => list.push(v),
                        }
                    }
                }
                let product = |mut v: Vec<Operand>| match v.len() {
                    0 => Operand::Const(1.0),
                    1 => v.pop().unwrap_or(Operand::Const(1.0)),
                    _ => Operand::Op(Box::new(Op::Product(v))),
                };
                let n = product(num);
                if den.is_empty() {
                    (n, negated)
                } else {
                    (Operand::Op(Box::new(Op::Div(n, product(den)))), negated)
                }
            }
            Form::Call(node) => {
                let arg = |e: &mut Emitter, a: Id| e.operand(l, is_temp, a);
                let op = match node {
                    Node::Sin(a) => Op::Sin(arg(self, a)),
                    Node::Cos(a) => Op::Cos(arg(self, a)),
                    Node::Sqrt(a) => Op::Sqrt(arg(self, a)),
                    Node::Abs(a) => Op::Abs(arg(self, a)),
                    Node::Atan2(y, x) => {
                        let y = arg(self, y);
                        Op::Atan2(y, arg(self, x))
                    }
                    other => unreachable!("not a call node: {other:?}"),
                };
                (Operand::Op(Box::new(op)), false)
            }
        }
    }
}

/// `a · v` for a positive constant `a`, merged into `v` if it is a product.
fn scaled(a: f64, v: Operand) -> Operand {
    match v {
        Operand::Op(op) if matches!(*op, Op::Product(_)) => {
            let Op::Product(mut fs) = *op else {
                unreachable!()
            };
            fs.insert(0, Operand::Const(a));
            Operand::Op(Box::new(Op::Product(fs)))
        }
        v => Operand::Op(Box::new(Op::Product(vec![Operand::Const(a), v]))),
    }
}
