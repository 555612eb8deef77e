//! Sums of products as trees of multiply–adds, for the bodies emitted
//! generic over `A: ::symdyn::simd::MulAdd` (see the facade's `simd`):
//! `k·x + y·z − w·v + c` becomes
//! `A::mul_add(-w, v, A::mul_add(y, z, A::mul_add(k, x, c)))`, one fused
//! instruction per product on a CPU with FMA.
//!
//! A sum is one or more accumulators. Its terms that are not products
//! start the first (added in their order); its products, taken in the
//! order their operands are ready, each join the accumulator ready first
//! as `A::mul_add(f₁·…·fₖ₋₁, fₖ, acc)` (negated through its constant
//! factor when it is subtracted, or by a `-` of its leading factors: exact,
//! and folded into the instruction), unless that accumulator would keep
//! the product waiting longer than [`LONGEST_WAIT`]: then the product
//! starts an accumulator of its own. The accumulators are added pairwise,
//! the two ready first before the others. "Ready" is an estimate of when a
//! value exists, in cycles from the function's start (the latencies below,
//! every operand's own estimate, unlimited issue width): twelve products
//! ready together are 48 cycles as one chain of multiply–adds, 24 as three.
//! The operation count is the sum's whatever the tree: one multiplication
//! and one addition per fused pair, one addition per accumulator beyond
//! the first. Pairs (`f64x2` lanes) are left as they are.

use std::collections::HashMap;

use crate::code::{Body, Code, Let};

/// Cycles from operands to result (Zen 3; Intel's cores since Skylake are
/// within a cycle): what the sums' trees are balanced on.
const ADD: u32 = 3;
const MUL: u32 = 3;
const FMA: u32 = 4;
const DIV: u32 = 13;
const SQRT: u32 = 20;
/// A sign flip or `abs`: one bitwise operation.
const BITWISE: u32 = 1;
/// `sin_cos_array` of a register of angles, `sin`, `cos`, `atan2`: about
/// 15 ns at 3.1 GHz.
const TRIG: u32 = 45;
/// A Coulomb friction term's two compares and selects.
const SELECT: u32 = 4;
/// Most accumulators one sum is split into: each is a live register.
const MAX_ACCUMULATORS: usize = 4;
/// Cycles a product may wait for the accumulator it joins (about three
/// multiply–adds). Each accumulator beyond the first costs an instruction
/// and a register: with only latency counted (a wait of 2 cycles, where a
/// product of its own and its addition are as soon), the shipped robots'
/// dispatched functions took 5.6 % more instructions (callgrind) and read
/// from 0.3 % faster to 1.2 % slower (geometric means over their rows,
/// `fused_paths` against the single chains, two rounds); with 14, 1.7 %
/// more instructions and 2.4 % faster in both rounds.
const LONGEST_WAIT: u32 = 14;

/// `body` with every scalar sum of products fused (statements and outputs).
pub fn fused(body: &Body) -> Body {
    fuse_body(body).0
}

/// [`fused`], and when its last output is ready.
fn fuse_body(body: &Body) -> (Body, u32) {
    let mut ready = Ready::default();
    let lets = body
        .lets
        .iter()
        .map(|l| {
            let fused = match l {
                Let::Value(name, value) => {
                    let (code, at) = ready.fuse(value);
                    ready.set(name, at);
                    return Let::Value(name.clone(), code);
                }
                Let::SinCos(s, c, arg) => Let::SinCos(s.clone(), c.clone(), ready.fuse(arg).0),
                // The polynomials' multiply–adds are the body's too.
                Let::SinCosArray { lanes, .. } => Let::SinCosArray {
                    lanes: lanes
                        .iter()
                        .map(|(s, c, arg)| (s.clone(), c.clone(), ready.fuse(arg).0))
                        .collect(),
                    fused: true,
                },
                Let::Pair { .. } => l.clone(),
            };
            let at = l.values().iter().map(|v| ready.of(v)).max().unwrap_or(0)
                + match l {
                    Let::SinCos(..) | Let::SinCosArray { .. } => TRIG,
                    _ => 0,
                };
            for name in l.names() {
                ready.set(name, at);
            }
            fused
        })
        .collect();
    let (outputs, at): (Vec<Code>, Vec<u32>) = body.outputs.iter().map(|o| ready.fuse(o)).unzip();
    let last = at.into_iter().max().unwrap_or(0);
    (Body { lets, outputs }, last)
}

/// Cycles from the inputs to the last output of `body` fused (the
/// latencies above, unlimited issue width): its dependent chain.
pub fn critical_path(body: &Body) -> u32 {
    fuse_body(body).1
}

/// Whether a body has a sum of products to fuse.
pub fn has_products_in_sums(body: &Body) -> bool {
    let mut found = false;
    for l in &body.lets {
        for v in l.values() {
            found |= sums_products(v);
        }
    }
    found || body.outputs.iter().any(sums_products)
}

fn sums_products(c: &Code) -> bool {
    match c {
        Code::Sum(ts) => ts.iter().any(|t| is_product(&t.1) || sums_products(&t.1)),
        Code::Product(fs) => fs.iter().any(sums_products),
        Code::Div(a, b) | Code::Atan2(a, b) => sums_products(a) || sums_products(b),
        Code::Neg(a) | Code::Sqrt(a) | Code::Sin(a) | Code::Cos(a) | Code::Abs(a) => {
            sums_products(a)
        }
        Code::MulAdd(..) => true,
        Code::Num(_) | Code::Var(_) | Code::Coulomb { .. } => false,
    }
}

fn is_product(c: &Code) -> bool {
    matches!(c, Code::Product(fs) if fs.len() >= 2)
}

/// When each local is ready, in cycles (inputs and unknown names at 0).
#[derive(Default)]
struct Ready(HashMap<String, u32>);

/// A partial sum: `code`, or `−code` when `negated`.
struct Accumulator {
    code: Code,
    ready: u32,
    negated: bool,
}

impl Ready {
    fn set(&mut self, name: &str, at: u32) {
        self.0.insert(name.to_owned(), at);
    }

    fn var(&self, name: &str) -> u32 {
        self.0.get(name).copied().unwrap_or(0)
    }

    /// When `c` is ready, evaluated as written.
    fn of(&self, c: &Code) -> u32 {
        let max = |a: &Code, b: &Code| self.of(a).max(self.of(b));
        match c {
            Code::Num(_) => 0,
            Code::Var(v) => self.var(v),
            Code::Coulomb { speed, .. } => self.var(speed) + SELECT,
            // Left to right, as Rust evaluates `a + b + c` and `a * b * c`.
            Code::Sum(ts) => ts
                .iter()
                .map(|t| self.of(&t.1))
                .reduce(|acc, r| acc.max(r) + ADD)
                .unwrap_or(0),
            Code::Product(fs) => fs
                .iter()
                .map(|f| self.of(f))
                .reduce(|acc, r| acc.max(r) + MUL)
                .unwrap_or(0),
            Code::Div(a, b) => max(a, b) + DIV,
            Code::Atan2(a, b) => max(a, b) + TRIG,
            Code::MulAdd(a, b, x) => max(a, b).max(self.of(x)) + FMA,
            Code::Neg(a) | Code::Abs(a) => self.of(a) + BITWISE,
            Code::Sqrt(a) => self.of(a) + SQRT,
            Code::Sin(a) | Code::Cos(a) => self.of(a) + TRIG,
        }
    }

    /// One expression fused, inside out, and when it is ready.
    fn fuse(&self, c: &Code) -> (Code, u32) {
        let boxed = |x: &Code| Box::new(self.fuse(x).0);
        let fused = match c {
            Code::Sum(ts) => return self.sum(ts),
            Code::Product(fs) => Code::Product(fs.iter().map(|f| self.fuse(f).0).collect()),
            Code::Div(a, b) => Code::Div(boxed(a), boxed(b)),
            Code::Atan2(y, x) => Code::Atan2(boxed(y), boxed(x)),
            Code::MulAdd(a, b, x) => Code::MulAdd(boxed(a), boxed(b), boxed(x)),
            Code::Neg(a) => Code::Neg(boxed(a)),
            Code::Sqrt(a) => Code::Sqrt(boxed(a)),
            Code::Sin(a) => Code::Sin(boxed(a)),
            Code::Cos(a) => Code::Cos(boxed(a)),
            Code::Abs(a) => Code::Abs(boxed(a)),
            Code::Num(_) | Code::Var(_) | Code::Coulomb { .. } => c.clone(),
        };
        let at = self.of(&fused);
        (fused, at)
    }

    /// A sum's terms as accumulators of multiply–adds, added pairwise.
    fn sum(&self, terms: &[(bool, Code)]) -> (Code, u32) {
        let mut accumulators = Vec::new();
        let mut products = Vec::new();
        for (negated, term) in terms {
            match self.fuse(term) {
                (Code::Product(factors), _) if factors.len() >= 2 => {
                    products.push((*negated, factors));
                }
                // A subtracted constant is a negative one: no sign to carry.
                (Code::Num(k), ready) if *negated => accumulators.push(Accumulator {
                    code: Code::Num(-k),
                    ready,
                    negated: false,
                }),
                (code, ready) => accumulators.push(Accumulator {
                    code,
                    ready,
                    negated: *negated,
                }),
            }
        }
        // The non-products, in their order, are the first accumulator.
        if accumulators.len() > 1 {
            let sum = Code::Sum(
                accumulators
                    .drain(..)
                    .map(|a| (a.negated, a.code))
                    .collect(),
            );
            let ready = self.of(&sum);
            accumulators.push(Accumulator {
                code: sum,
                ready,
                negated: false,
            });
        }
        // A product's operands: its leading factors' product (multiplied left
        // to right, as `of` times a product) and its last factor.
        let operands_ready = |factors: &[Code]| {
            let (last, head) = factors.split_last().expect("a product of two or more");
            let head = head
                .iter()
                .map(|f| self.of(f))
                .reduce(|acc, r| acc.max(r) + MUL)
                .unwrap_or(0);
            head.max(self.of(last))
        };
        let mut products: Vec<_> = products
            .into_iter()
            .map(|(negated, factors)| (operands_ready(&factors), negated, factors))
            .collect();
        products.sort_by_key(|p| p.0);
        for (operands, negated, mut factors) in products {
            let soonest = accumulators
                .iter()
                .enumerate()
                .min_by_key(|(_, a)| a.ready)
                .map(|(i, a)| (i, a.ready));
            let joins = soonest.and_then(|(i, ready)| {
                (ready <= operands + LONGEST_WAIT || accumulators.len() >= MAX_ACCUMULATORS)
                    .then_some(i)
            });
            let Some(i) = joins else {
                // A subtracted product through its constant carries no sign.
                let negated = match factors.first_mut() {
                    Some(Code::Num(k)) if negated => {
                        *k = -*k;
                        false
                    }
                    _ => negated,
                };
                accumulators.push(Accumulator {
                    code: Code::Product(factors),
                    ready: operands + MUL,
                    negated,
                });
                continue;
            };
            let acc = &mut accumulators[i];
            let subtracted = negated != acc.negated;
            let last = factors.pop().expect("a product of two or more");
            let constant_led = matches!(factors.first(), Some(Code::Num(_)));
            if let (true, Some(Code::Num(k))) = (subtracted, factors.first_mut()) {
                *k = -*k;
            }
            let head = match factors.len() {
                1 => factors.pop().expect("one factor"),
                _ => Code::Product(factors),
            };
            let head = if subtracted && !constant_led {
                Code::Neg(Box::new(head))
            } else {
                head
            };
            let code = std::mem::replace(&mut acc.code, Code::Num(0.0));
            acc.code = Code::MulAdd(Box::new(head), Box::new(last), Box::new(code));
            acc.ready = acc.ready.max(operands) + FMA;
        }
        // Pairwise, the two soonest first (Huffman's order on readiness).
        while accumulators.len() > 1 {
            accumulators.sort_by_key(|a| std::cmp::Reverse(a.ready));
            let (Some(b), Some(a)) = (accumulators.pop(), accumulators.pop()) else {
                unreachable!("two or more")
            };
            let ready = a.ready.max(b.ready) + ADD;
            let (code, negated) = match (a.negated, b.negated) {
                (false, true) => (Code::Sum(vec![(false, a.code), (true, b.code)]), false),
                (true, false) => (Code::Sum(vec![(false, b.code), (true, a.code)]), false),
                (n, _) => (Code::Sum(vec![(false, a.code), (false, b.code)]), n),
            };
            accumulators.push(Accumulator {
                code,
                ready,
                negated,
            });
        }
        match accumulators.pop() {
            Some(Accumulator {
                code,
                ready,
                negated: false,
            }) => (code, ready),
            Some(Accumulator { code, ready, .. }) => (Code::Neg(Box::new(code)), ready + BITWISE),
            None => (Code::Sum(Vec::new()), 0),
        }
    }
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use super::*;

    fn var(s: &str) -> Code {
        Code::Var(s.into())
    }

    fn product(fs: Vec<Code>) -> Code {
        Code::Product(fs)
    }

    fn fuse(c: &Code) -> Code {
        Ready::default().fuse(c).0
    }

    fn text(c: &Code) -> String {
        let mut s = String::new();
        c.write(&mut s);
        s
    }

    /// `2·x·y + z·w − 3·u·v − q + 1`: the non-products start the chain, the
    /// products join it in the order their operands are ready (`z·w` before
    /// the products that need `2·x` and `3·u` first), each with its last
    /// factor apart, the subtracted one through its constant; the operation
    /// count stays the sum's.
    #[test]
    fn a_sum_of_products_becomes_multiply_add_chains() {
        let sum = Code::Sum(vec![
            (false, product(vec![Code::Num(2.0), var("x"), var("y")])),
            (false, product(vec![var("z"), var("w")])),
            (true, product(vec![Code::Num(3.0), var("u"), var("v")])),
            (true, var("q")),
            (false, Code::Num(1.0)),
        ]);
        let f = fuse(&sum);
        assert_eq!(
            text(&f),
            "A::mul_add((-3.0) * u, v, A::mul_add(2.0 * x, y, A::mul_add(z, w, - q + 1.0)))"
        );
        assert_eq!(f.op_count(), sum.op_count());
    }

    /// A sum of subtracted products is negated once, at the end.
    #[test]
    fn negated_products_and_product_only_sums() {
        let sum = Code::Sum(vec![
            (true, product(vec![var("a"), var("b")])),
            (true, product(vec![var("c"), var("e"), var("d")])),
        ]);
        let f = fuse(&sum);
        assert_eq!(text(&f), "- A::mul_add(c * e, d, a * b)");
        assert_eq!(f.op_count(), sum.op_count());
    }

    /// Operations on the longest dependent path of `c` (a multiply–add is
    /// one), counted on the tree itself.
    fn depth(c: &Code) -> usize {
        match c {
            Code::Num(_) | Code::Var(_) | Code::Coulomb { .. } => 0,
            Code::Sum(ts) => ts
                .iter()
                .enumerate()
                .map(|(i, t)| depth(&t.1) + ts.len() - i.max(1))
                .max()
                .unwrap_or(0),
            Code::Product(fs) => fs
                .iter()
                .enumerate()
                .map(|(i, f)| depth(f) + fs.len() - i.max(1))
                .max()
                .unwrap_or(0),
            Code::MulAdd(a, b, x) => 1 + depth(a).max(depth(b)).max(depth(x)),
            Code::Div(a, b) | Code::Atan2(a, b) => 1 + depth(a).max(depth(b)),
            Code::Neg(a) | Code::Sqrt(a) | Code::Sin(a) | Code::Cos(a) | Code::Abs(a) => {
                1 + depth(a)
            }
        }
    }

    /// Three products of four inputs: as a chain `((x0 x1) x2) x3` three
    /// multiplications deep, as a tree `(x0 x1)(x2 x3)` two; the same
    /// operations either way.
    #[test]
    fn the_critical_path_is_the_dependent_chain_not_the_operations() {
        let chained = Body {
            lets: vec![
                Let::Value("a".into(), product(vec![var("x0"), var("x1")])),
                Let::Value("b".into(), product(vec![var("a"), var("x2")])),
            ],
            outputs: vec![product(vec![var("b"), var("x3")])],
        };
        let tree = Body {
            lets: vec![
                Let::Value("a".into(), product(vec![var("x0"), var("x1")])),
                Let::Value("b".into(), product(vec![var("x2"), var("x3")])),
            ],
            outputs: vec![product(vec![var("a"), var("b")])],
        };
        assert_eq!(chained.op_count(), tree.op_count());
        assert_eq!(critical_path(&chained), 3 * MUL);
        assert_eq!(critical_path(&tree), 2 * MUL);
    }

    /// Twelve products of inputs, all ready at once: a chain would be 12
    /// operations deep (as the sum written out is); three accumulators of
    /// four added pairwise are 6 (a product, three multiply–adds, two
    /// additions).
    #[test]
    fn a_long_sum_of_ready_products_becomes_a_shallow_tree() {
        let sum = Code::Sum(
            (0..12)
                .map(|i| {
                    (
                        i % 3 == 1,
                        product(vec![var(&format!("x{i}")), var(&format!("y{i}"))]),
                    )
                })
                .collect(),
        );
        assert_eq!(depth(&sum), 12);
        let f = fuse(&sum);
        assert_eq!(f.op_count(), sum.op_count());
        assert!(depth(&f) <= 6, "{} deep: {}", depth(&f), text(&f));
        let values: BTreeMap<String, f64> = (0..12)
            .flat_map(|i| {
                [
                    (format!("x{i}"), 0.3 + f64::from(i) * 0.7),
                    (format!("y{i}"), 1.1 - f64::from(i) * 0.2),
                ]
            })
            .collect();
        let body = |c: &Code| Body {
            lets: Vec::new(),
            outputs: vec![c.clone()],
        };
        let (plain, tree) = (
            crate::eval::run(&body(&sum), &values)[0],
            crate::eval::run(&body(&f), &values)[0],
        );
        assert!(
            (plain - tree).abs() <= 1e-13 * plain.abs(),
            "{plain} vs {tree}"
        );
    }

    /// A product joins the accumulator ready first unless it would wait
    /// for it: the products of a late value join the chain of an early one,
    /// which waits for them; of six products ready together, the fifth
    /// would wait for four multiply–adds and starts a second chain.
    #[test]
    fn a_product_starts_an_accumulator_rather_than_wait_long() {
        let mut ready = Ready::default();
        ready.set("late", 100);
        let terms = vec![
            (false, product(vec![var("a"), var("b")])),
            (false, product(vec![var("late"), var("c")])),
            (false, product(vec![var("late"), var("d")])),
        ];
        let (f, at) = ready.sum(&terms);
        assert_eq!(text(&f), "A::mul_add(late, d, A::mul_add(late, c, a * b))");
        assert_eq!(at, 100 + 2 * FMA);

        let terms: Vec<_> = (0..6)
            .map(|i| {
                let (x, y) = (format!("x{i}"), format!("y{i}"));
                (false, product(vec![var(&x), var(&y)]))
            })
            .collect();
        let (f, at) = ready.sum(&terms);
        assert_eq!(
            text(&f),
            "A::mul_add(x3, y3, A::mul_add(x2, y2, A::mul_add(x1, y1, x0 * y0))) \
             + A::mul_add(x5, y5, x4 * y4)"
        );
        assert_eq!(at, MUL + 3 * FMA + ADD);
        assert_eq!(f.op_count(), Code::Sum(terms).op_count());
    }

    /// Fused, a body computes what it computed (the separate path's
    /// `a * b + c`, in another order: to rounding), on random inputs.
    #[test]
    fn fused_bodies_compute_the_same_values() {
        let inputs = ["x", "y", "z", "w"];
        let terms = |k: f64| {
            Code::Sum(vec![
                (false, product(vec![Code::Num(k), var("x"), var("y")])),
                (true, product(vec![var("z"), var("w")])),
                (false, var("x")),
                (
                    true,
                    product(vec![
                        Code::Sum(vec![
                            (false, product(vec![var("y"), var("w")])),
                            (false, Code::Num(0.5)),
                        ]),
                        var("z"),
                    ]),
                ),
            ])
        };
        let body = Body {
            lets: vec![Let::Value("t1".into(), terms(0.3))],
            outputs: vec![
                Code::Sum(vec![(false, var("t1")), (false, terms(-1.7))]),
                Code::Div(Box::new(terms(2.0)), Box::new(Code::Num(3.0))),
            ],
        };
        let fused = fused(&body);
        assert!(has_products_in_sums(&body) && fused != body);
        assert_eq!(fused.op_count(), body.op_count());
        let mut seed = 7u64;
        for _ in 0..100 {
            let values: BTreeMap<String, f64> = inputs
                .iter()
                .map(|n| {
                    seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1);
                    (
                        n.to_string(),
                        (seed >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0,
                    )
                })
                .collect();
            let (plain, fused) = (
                crate::eval::run(&body, &values),
                crate::eval::run(&fused, &values),
            );
            for (a, b) in plain.iter().zip(&fused) {
                assert!((a - b).abs() <= 1e-14 * (1.0 + a.abs()), "{a} vs {b}");
            }
        }
    }
}
