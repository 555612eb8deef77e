//! Sums of products as chains of multiply–adds, for the bodies emitted
//! generic over `A: ::symdyn::simd::MulAdd` (see the facade's `simd`):
//! `k·x + y·z − w·v + c` becomes
//! `A::mul_add(-w, v, A::mul_add(y, z, A::mul_add(k, x, c)))`, one fused
//! instruction per product on a CPU with FMA.
//!
//! The terms that are not products are added first and start the chain
//! (when there are none, the first product does, as a plain product); then
//! each product `f₁·…·fₖ` joins it as `A::mul_add(f₁·…·fₖ₋₁, fₖ, chain)`,
//! negated through its constant factor when it is subtracted, or by a `-`
//! of its leading factors (exact, and folded into the instruction: FMA has
//! a negated-product form). The operation count is the sum's: one
//! multiplication and one addition per fused pair. Pairs
//! (`f64x2` lanes) are left as they are.

use crate::code::{Body, Code, Let};

/// `body` with every scalar sum of products fused (statements and outputs).
pub fn fused(body: &Body) -> Body {
    let lets = body
        .lets
        .iter()
        .map(|l| match l {
            Let::Value(name, value) => Let::Value(name.clone(), fuse(value)),
            Let::SinCos(s, c, arg) => Let::SinCos(s.clone(), c.clone(), fuse(arg)),
            Let::SinCosArray(lanes) => Let::SinCosArray(
                lanes
                    .iter()
                    .map(|(s, c, arg)| (s.clone(), c.clone(), fuse(arg)))
                    .collect(),
            ),
            Let::Pair { .. } => l.clone(),
        })
        .collect();
    Body {
        lets,
        outputs: body.outputs.iter().map(fuse).collect(),
    }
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

/// One expression fused, inside out.
fn fuse(c: &Code) -> Code {
    let boxed = |x: &Code| Box::new(fuse(x));
    match c {
        Code::Sum(ts) => {
            let terms: Vec<(bool, Code)> = ts.iter().map(|(n, t)| (*n, fuse(t))).collect();
            chain(terms)
        }
        Code::Product(fs) => Code::Product(fs.iter().map(fuse).collect()),
        Code::Div(a, b) => Code::Div(boxed(a), boxed(b)),
        Code::Atan2(y, x) => Code::Atan2(boxed(y), boxed(x)),
        Code::MulAdd(a, b, x) => Code::MulAdd(boxed(a), boxed(b), boxed(x)),
        Code::Neg(a) => Code::Neg(boxed(a)),
        Code::Sqrt(a) => Code::Sqrt(boxed(a)),
        Code::Sin(a) => Code::Sin(boxed(a)),
        Code::Cos(a) => Code::Cos(boxed(a)),
        Code::Abs(a) => Code::Abs(boxed(a)),
        Code::Num(_) | Code::Var(_) | Code::Coulomb { .. } => c.clone(),
    }
}

/// A sum's (already fused) terms as one multiply–add chain.
fn chain(terms: Vec<(bool, Code)>) -> Code {
    let (products, others): (Vec<_>, Vec<_>) = terms.into_iter().partition(|t| is_product(&t.1));
    let mut products = products.into_iter();
    let mut acc = if others.is_empty() {
        match products.next() {
            Some((true, p)) => Code::Neg(Box::new(p)),
            Some((false, p)) => p,
            None => return Code::Sum(others),
        }
    } else if others.len() == 1 && !others[0].0 {
        others
            .into_iter()
            .next()
            .map(|t| t.1)
            .unwrap_or(Code::Num(0.0))
    } else {
        Code::Sum(others)
    };
    for (negated, product) in products {
        let Code::Product(mut factors) = product else {
            unreachable!("partitioned as a product")
        };
        let last = factors.pop().unwrap_or(Code::Num(1.0));
        let constant_led = matches!(factors.first(), Some(Code::Num(_)));
        if let (true, Some(Code::Num(k))) = (negated, factors.first_mut()) {
            *k = -*k;
        }
        let head = match factors.len() {
            1 => factors.pop().unwrap_or(Code::Num(1.0)),
            _ => Code::Product(factors),
        };
        let head = if negated && !constant_led {
            Code::Neg(Box::new(head))
        } else {
            head
        };
        acc = Code::MulAdd(Box::new(head), Box::new(last), Box::new(acc));
    }
    acc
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

    fn text(c: &Code) -> String {
        let mut s = String::new();
        c.write(&mut s);
        s
    }

    /// `2·x·y + z·w − 3·u·v − q + 1`: the non-products start the chain,
    /// each product joins it with its last factor apart, the subtracted
    /// one through its constant; the operation count stays the sum's.
    #[test]
    fn a_sum_of_products_becomes_a_multiply_add_chain() {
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
            "A::mul_add((-3.0) * u, v, A::mul_add(z, w, A::mul_add(2.0 * x, y, - q + 1.0)))"
        );
        assert_eq!(f.op_count(), sum.op_count());
    }

    /// A subtracted product without a constant is negated by a `-` of its
    /// leading factors, and a sum of products only starts from its first
    /// product.
    #[test]
    fn negated_products_and_product_only_sums() {
        let sum = Code::Sum(vec![
            (true, product(vec![var("a"), var("b")])),
            (true, product(vec![var("c"), var("e"), var("d")])),
        ]);
        let f = fuse(&sum);
        assert_eq!(text(&f), "A::mul_add(- (c * e), d, - (a * b))");
        assert_eq!(f.op_count(), sum.op_count());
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
