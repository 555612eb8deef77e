//! From the expression engine's [`Schedule`] of a function's outputs to a
//! [`Body`] with readable names: `s1`/`c1` for the sine and cosine of `q1`
//! (hoisted to the top, they depend on the inputs only), `s23` for
//! `q2 + q3`, each output's `let` named after its entry (`b12`), and the
//! other temporaries `t1, t2, …` in definition order.

use std::collections::BTreeMap;

use symdyn_expr::{Expr, Op, Operand, Schedule, Step, Temp};

use crate::Error;
use crate::code::{Body, Code, Let};
use crate::names::Names;

/// Schedules `outputs` and lowers them; an output that needs a `let` of its
/// own is named `output_names[i]`.
pub fn lower(outputs: &[Expr], output_names: &[String], names: &mut Names) -> Result<Body, Error> {
    let schedule = Schedule::new(outputs).map_err(|_| Error::Undefined)?;
    let body = lower_schedule(&schedule, output_names, names);
    // A spec whose numbers are finite can still overflow once multiplied
    // out (a length of 1e200 squared); there is no literal for the result.
    let constants = body
        .lets
        .iter()
        .map(|l| match l {
            Let::Value(_, c) | Let::SinCos(_, _, c) => c,
        })
        .chain(&body.outputs);
    for code in constants {
        if let Some(x) = non_finite_constant(code) {
            return Err(Error::Invalid(format!(
                "the model's arithmetic overflows f64 (a derived constant is {x}): a length, mass or inertia is too large"
            )));
        }
    }
    Ok(body)
}

/// A NaN or infinite literal in `code`, if any.
fn non_finite_constant(code: &Code) -> Option<f64> {
    match code {
        Code::Num(x) => (!x.is_finite()).then_some(*x),
        Code::Coulomb { pos, neg, .. } => [*pos, *neg].into_iter().find(|x| !x.is_finite()),
        Code::Var(_) => None,
        Code::Sum(terms) => terms.iter().find_map(|(_, t)| non_finite_constant(t)),
        Code::Product(factors) => factors.iter().find_map(non_finite_constant),
        Code::Div(a, b) | Code::Atan2(a, b) => {
            non_finite_constant(a).or_else(|| non_finite_constant(b))
        }
        Code::Neg(a) | Code::Sqrt(a) | Code::Sin(a) | Code::Cos(a) | Code::Abs(a) => {
            non_finite_constant(a)
        }
    }
}

/// Lowers an existing schedule.
pub fn lower_schedule(schedule: &Schedule, output_names: &[String], names: &mut Names) -> Body {
    let mut temp_names: BTreeMap<Temp, String> = BTreeMap::new();
    let definitions: BTreeMap<Temp, &Op> = schedule
        .steps
        .iter()
        .filter_map(|s| match s {
            Step::Let { temp, op } => Some((*temp, op)),
            Step::SinCos { .. } => None,
        })
        .collect();
    // Sines and cosines first, so that nothing else takes `s1`/`c1`.
    for step in &schedule.steps {
        if let Step::SinCos { sin, cos, arg } = step {
            let arg = match arg {
                Operand::Temp(t) => definitions.get(t).map_or(String::new(), |op| sum_label(op)),
                other => trig_label(other),
            };
            let (s, c) = names.sin_cos(&arg);
            temp_names.insert(*sin, s);
            temp_names.insert(*cos, c);
        }
    }
    // A lone sine or cosine of a joint variable is still `s1` or `c1`.
    for step in &schedule.steps {
        if let Step::Let {
            temp,
            op: Op::Sin(arg) | Op::Cos(arg),
        } = step
            && let Some(k) = joint(arg)
        {
            let prefix = if matches!(step, Step::Let { op: Op::Sin(_), .. }) {
                "s"
            } else {
                "c"
            };
            temp_names.insert(*temp, names.claim(&format!("{prefix}{k}")));
        }
    }
    // A temporary that is an output takes the output's name (the first one's).
    for (operand, name) in schedule.outputs.iter().zip(output_names) {
        if let Operand::Temp(t) = operand
            && !temp_names.contains_key(t)
        {
            temp_names.insert(*t, names.claim(name));
        }
    }
    for step in &schedule.steps {
        if let Step::Let { temp, .. } = step {
            temp_names.entry(*temp).or_insert_with(|| names.temporary());
        }
    }
    let l = Lowering { names: &temp_names };

    let mut top = Vec::new();
    let mut lets = Vec::new();
    for step in &schedule.steps {
        match step {
            Step::SinCos { sin, cos, arg } => {
                let stmt = Let::SinCos(
                    temp_names[sin].clone(),
                    temp_names[cos].clone(),
                    l.operand(arg),
                );
                if matches!(arg, Operand::Sym(_)) {
                    top.push(stmt);
                } else {
                    lets.push(stmt);
                }
            }
            Step::Let { temp, op } => {
                let stmt = Let::Value(temp_names[temp].clone(), l.op(op));
                // A lone sine or cosine of an input is joint trigonometry too.
                if matches!(op, Op::Sin(Operand::Sym(_)) | Op::Cos(Operand::Sym(_))) {
                    top.push(stmt);
                } else {
                    lets.push(stmt);
                }
            }
        }
    }
    top.extend(lets);
    let mut lets = top;
    // Inlined outputs get a `let` named after their entry.
    let mut outputs = Vec::with_capacity(schedule.outputs.len());
    for (operand, name) in schedule.outputs.iter().zip(output_names) {
        match operand {
            Operand::Op(op) => match l.op(op) {
                Code::Num(x) => outputs.push(Code::Num(x)),
                code => {
                    let name = names.claim(name);
                    lets.push(Let::Value(name.clone(), code));
                    outputs.push(Code::Var(name));
                }
            },
            other => outputs.push(l.operand(other)),
        }
    }
    Body { lets, outputs }
}

/// `1` for `q1`, `23` for `q2 + q3` (`2_11` when an index has two digits),
/// empty for any other angle.
fn trig_label(arg: &Operand) -> String {
    match arg {
        Operand::Op(op) => sum_label(op),
        other => joint(other).map_or(String::new(), str::to_owned),
    }
}

/// `k` for the joint variable `qk`.
fn joint(o: &Operand) -> Option<&str> {
    match o {
        Operand::Sym(s) => s
            .strip_prefix('q')
            .filter(|n| !n.is_empty() && n.chars().all(|c| c.is_ascii_digit())),
        _ => None,
    }
}

/// `23` for the sum `q2 + q3`, empty for anything else.
fn sum_label(op: &Op) -> String {
    if let Op::Sum(terms) = op
        && terms.iter().all(|t| !t.negated)
    {
        let parts: Option<Vec<&str>> = terms.iter().map(|t| joint(&t.value)).collect();
        if let Some(parts) = parts {
            let sep = if parts.iter().any(|p| p.len() > 1) {
                "_"
            } else {
                ""
            };
            return parts.join(sep);
        }
    }
    String::new()
}

struct Lowering<'a> {
    names: &'a BTreeMap<Temp, String>,
}

impl Lowering<'_> {
    fn operand(&self, o: &Operand) -> Code {
        match o {
            Operand::Temp(t) => Code::Var(self.names[t].clone()),
            Operand::Sym(s) => Code::Var(s.clone()),
            Operand::Const(c) => Code::Num(*c),
            Operand::Op(op) => self.op(op),
        }
    }

    fn op(&self, op: &Op) -> Code {
        let boxed = |o: &Operand| Box::new(self.operand(o));
        match op {
            Op::Sum(terms) => {
                let terms: Vec<(bool, Code)> = terms
                    .iter()
                    .filter(|t| t.value != Operand::Const(0.0))
                    .map(|t| (t.negated, self.operand(&t.value)))
                    .collect();
                match terms.as_slice() {
                    [] => Code::Num(0.0),
                    [(false, _)] => terms.into_iter().next().map_or(Code::Num(0.0), |t| t.1),
                    _ => Code::Sum(terms),
                }
            }
            Op::Product(fs) => {
                // Constant factors fold into one leading coefficient.
                let k: f64 = fs
                    .iter()
                    .filter_map(|f| {
                        if let Operand::Const(c) = f {
                            Some(*c)
                        } else {
                            None
                        }
                    })
                    .product();
                let mut factors: Vec<Code> = fs
                    .iter()
                    .filter(|f| !matches!(f, Operand::Const(_)))
                    .map(|f| self.operand(f))
                    .collect();
                if k == 0.0 || factors.contains(&Code::Num(0.0)) {
                    return Code::Num(0.0);
                }
                if k != 1.0 {
                    factors.insert(0, Code::Num(k));
                }
                match factors.len() {
                    0 => Code::Num(k),
                    1 => factors.remove(0),
                    _ => Code::Product(factors),
                }
            }
            Op::Div(a, b) => Code::Div(boxed(a), boxed(b)),
            Op::Neg(Operand::Const(c)) => Code::Num(-c),
            Op::Neg(a) => Code::Neg(boxed(a)),
            Op::Sin(a) => Code::Sin(boxed(a)),
            Op::Cos(a) => Code::Cos(boxed(a)),
            Op::Sqrt(a) => Code::Sqrt(boxed(a)),
            Op::Atan2(y, x) => Code::Atan2(boxed(y), boxed(x)),
            Op::Abs(a) => Code::Abs(boxed(a)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use symdyn_expr::{Env, reset};

    fn body(outputs: &[Expr]) -> Body {
        let names: Vec<String> = (0..outputs.len()).map(|i| format!("y{i}")).collect();
        lower(outputs, &names, &mut Names::default()).unwrap()
    }

    fn show(b: &Body) -> String {
        let mut s = b.let_tokens().to_string();
        for o in &b.outputs {
            s += " => ";
            s += &o.tokens().to_string();
        }
        s
    }

    /// Evaluates a body the way the emitted Rust would.
    fn run(b: &Body, env: &Env) -> Vec<f64> {
        fn eval(c: &Code, vars: &BTreeMap<String, f64>) -> f64 {
            match c {
                Code::Num(x) => *x,
                Code::Var(v) => vars[v],
                Code::Sum(ts) => ts
                    .iter()
                    .map(|(neg, t)| if *neg { -eval(t, vars) } else { eval(t, vars) })
                    .sum(),
                Code::Product(fs) => fs.iter().map(|f| eval(f, vars)).product(),
                Code::Div(a, b) => eval(a, vars) / eval(b, vars),
                Code::Neg(a) => -eval(a, vars),
                Code::Sqrt(a) => eval(a, vars).sqrt(),
                Code::Sin(a) => eval(a, vars).sin(),
                Code::Cos(a) => eval(a, vars).cos(),
                Code::Atan2(y, x) => eval(y, vars).atan2(eval(x, vars)),
                Code::Abs(a) => eval(a, vars).abs(),
                Code::Coulomb { speed, pos, neg } => {
                    let v = vars[speed];
                    if v > 0.0 {
                        *pos
                    } else if v < 0.0 {
                        *neg
                    } else {
                        0.0
                    }
                }
            }
        }
        let mut vars: BTreeMap<String, f64> = env.iter().map(|(k, v)| (k.to_owned(), v)).collect();
        for l in &b.lets {
            match l {
                Let::Value(n, c) => {
                    let v = eval(c, &vars);
                    vars.insert(n.clone(), v);
                }
                Let::SinCos(s, c, a) => {
                    let (sv, cv) = eval(a, &vars).sin_cos();
                    vars.insert(s.clone(), sv);
                    vars.insert(c.clone(), cv);
                }
            }
        }
        b.outputs.iter().map(|o| eval(o, &vars)).collect()
    }

    #[test]
    fn sines_and_cosines_of_a_joint_are_one_call_at_the_top() {
        reset();
        let (q1, q2) = (Expr::sym("q1"), Expr::sym("q2"));
        let y = q2 * 2.0 + q1.cos() * q1.sin();
        let b = body(&[y]);
        let text = show(&b);
        assert!(
            text.starts_with("let (s1 , c1) = :: symdyn :: math :: sin_cos (q1) ;"),
            "{text}"
        );
        assert_eq!(b.op_count().trig, 1);
    }

    #[test]
    fn lowering_preserves_the_value_of_every_output() {
        reset();
        let (q1, q2, qd1) = (Expr::sym("q1"), Expr::sym("q2"), Expr::sym("qd1"));
        let a = q1.cos() * 0.4 + (q1 + q2).cos() * 0.24;
        let outputs = [
            a * qd1,
            a - q2.sin() * 3.0,
            (q1 + q2).sin() / (a + 2.0),
            Expr::num(-1.5),
            q2,
        ];
        let b = body(&outputs);
        let env = Env::new().with("q1", 0.3).with("q2", -1.1).with("qd1", 2.5);
        let expected = symdyn_expr::eval_many(&outputs, &env).unwrap();
        for (got, want) in run(&b, &env).iter().zip(&expected) {
            assert!((got - want).abs() < 1e-12, "{got} vs {want}\n{}", show(&b));
        }
        assert!(
            show(&b).contains("sin_cos (q1 + q2)") || show(&b).contains("s12"),
            "{}",
            show(&b)
        );
    }

    #[test]
    fn constants_and_inputs_are_not_bound() {
        reset();
        let q = Expr::sym("q1");
        let out = body(&[Expr::num(0.0), q, Expr::num(-1.5)]);
        assert!(out.lets.is_empty(), "{}", show(&out));
        assert_eq!(out.outputs[1], Code::Var("q1".into()));
        assert_eq!(run(&out, &Env::new().with("q1", 2.0)), vec![0.0, 2.0, -1.5]);
    }
}
