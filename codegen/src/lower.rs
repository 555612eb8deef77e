//! From the expression engine's [`Schedule`] of a function's outputs to a
//! [`Body`] with readable names: `s1`/`c1` for the sine and cosine of `q1`
//! (hoisted to the top, they depend on the inputs only), `s23` for
//! `q2 + q3`, each output's `let` named after its entry (`b12`), and the
//! other temporaries `t1, t2, …` in definition order.

use std::collections::BTreeMap;

use symdyn_expr::{Expr, Op, Operand, Schedule, Step, Temp, Term};

use crate::Error;
use crate::code::{Body, Code, Let};
use crate::names::Names;

/// Schedules `outputs` and lowers them; an output that needs a `let` of its
/// own is named `output_names[i]`.
pub fn lower(outputs: &[Expr], output_names: &[String], names: &mut Names) -> Result<Body, Error> {
    let schedule = Schedule::new(outputs).map_err(|_| Error::Undefined { function: None })?;
    // A constant that overflowed (a length of 1e200 squared) is reported by
    // emission, which knows the function and the local
    // (`Body::first_non_finite`).
    Ok(lower_schedule(&schedule, output_names, names))
}

/// Lowers an existing schedule.
pub fn lower_schedule(schedule: &Schedule, output_names: &[String], names: &mut Names) -> Body {
    let schedule = &bind_inline_trigonometry(schedule);
    let mut temp_names: BTreeMap<Temp, String> = BTreeMap::new();
    let definitions = definitions(schedule);
    // Sines and cosines first, so that nothing else takes `s1`/`c1`; in
    // the order of their first joint, so that the offset angles' `sa1`,
    // `sa2`, … follow the joints whatever the order of their first use.
    let mut sin_cos: Vec<(Temp, Temp, &Operand)> = schedule
        .steps
        .iter()
        .filter_map(|step| match step {
            Step::SinCos { sin, cos, arg } => Some((*sin, *cos, arg)),
            Step::Let { .. } => None,
        })
        .collect();
    sin_cos.sort_by_key(|(_, _, arg)| joint_angle(arg, &definitions).map_or(usize::MAX, |k| k.0));
    for (sin, cos, arg) in sin_cos {
        let arg = match arg {
            Operand::Temp(t) => definitions.get(t).map_or(String::new(), |op| sum_label(op)),
            other => trig_label(other),
        };
        let (s, c) = names.sin_cos(&arg);
        temp_names.insert(sin, s);
        temp_names.insert(cos, c);
    }
    // A lone sine or cosine of a joint angle is still `s1`, `c23` or `sa1`.
    for step in &schedule.steps {
        if let Step::Let {
            temp,
            op: op @ (Op::Sin(arg) | Op::Cos(arg)),
        } = step
            && joint_angle(arg, &definitions).is_some()
        {
            let name = match arg {
                Operand::Sym(_) => {
                    let prefix = if matches!(op, Op::Sin(_)) { "s" } else { "c" };
                    names.claim(&format!("{prefix}{}", trig_label(arg)))
                }
                _ => {
                    let label = match arg {
                        Operand::Temp(t) => {
                            definitions.get(t).map_or(String::new(), |d| sum_label(d))
                        }
                        other => trig_label(other),
                    };
                    let (s, c) = names.sin_cos(&label);
                    if matches!(op, Op::Sin(_)) { s } else { c }
                }
            };
            temp_names.insert(*temp, name);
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

    // Joint trigonometry: sines and cosines of an angle made of inputs and
    // constants only (`q1`, `q1 + 0.87`, `q2 + q3`) go to the top, their
    // argument written in place; a temporary that only such calls read
    // (the angle `q1 + 0.87`) is then not needed.
    let angle = |arg: &Operand| joint_angle(arg, &definitions);
    let mut trig_reads: BTreeMap<Temp, usize> = BTreeMap::new();
    let mut top: Vec<((usize, String), Let)> = Vec::new();
    let mut lets: Vec<(Option<Temp>, Let)> = Vec::new();
    for step in &schedule.steps {
        match step {
            Step::SinCos { sin, cos, arg } => {
                let (s, c) = (temp_names[sin].clone(), temp_names[cos].clone());
                if let Some(key) = angle(arg) {
                    count_temp_read(arg, &mut trig_reads);
                    top.push((key, Let::SinCos(s, c, l.angle(arg, &definitions))));
                } else {
                    lets.push((None, Let::SinCos(s, c, l.operand(arg))));
                }
            }
            Step::Let { temp, op } => {
                let name = temp_names[temp].clone();
                let trig = match op {
                    Op::Sin(arg) | Op::Cos(arg) => angle(arg).map(|key| (key, arg)),
                    _ => None,
                };
                match trig {
                    Some((key, arg)) => {
                        count_temp_read(arg, &mut trig_reads);
                        let code = Box::new(l.angle(arg, &definitions));
                        let call = if matches!(op, Op::Sin(_)) {
                            Code::Sin(code)
                        } else {
                            Code::Cos(code)
                        };
                        top.push((key, Let::Value(name, call)));
                    }
                    None => lets.push((Some(*temp), Let::Value(name, l.op(op)))),
                }
            }
        }
    }
    let reads = temp_reads(schedule);
    let lets: Vec<Let> = lets
        .into_iter()
        .filter(
            |(temp, _)| match temp.and_then(|t| trig_reads.get(&t).map(|n| (t, *n))) {
                Some((t, by_trig)) => reads.get(&t).copied().unwrap_or(0) > by_trig,
                None => true,
            },
        )
        .map(|(_, stmt)| stmt)
        .collect();
    top.sort_by(|a, b| a.0.cmp(&b.0));
    let mut top = joint_trigonometry(top.into_iter().map(|(_, stmt)| stmt).collect());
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

/// The joint angles' sines and cosines (`top`: `sin_cos`, lone `sin` or
/// `cos` of an angle made of inputs, in joint order) as one `sin_cos_array`
/// call when there are two angles or more; `_` names a result nothing uses.
fn joint_trigonometry(top: Vec<Let>) -> Vec<Let> {
    let mut lanes: Vec<(String, String, Code)> = Vec::new();
    let mut lane = |arg: &Code| -> usize {
        match lanes.iter().position(|l| l.2 == *arg) {
            Some(k) => k,
            None => {
                lanes.push(("_".to_owned(), "_".to_owned(), arg.clone()));
                lanes.len() - 1
            }
        }
    };
    let mut assign: Vec<(usize, Option<String>, Option<String>)> = Vec::new();
    for l in &top {
        match l {
            Let::SinCos(s, c, arg) => assign.push((lane(arg), Some(s.clone()), Some(c.clone()))),
            Let::Value(s, Code::Sin(arg)) => assign.push((lane(arg), Some(s.clone()), None)),
            Let::Value(c, Code::Cos(arg)) => assign.push((lane(arg), None, Some(c.clone()))),
            _ => return top,
        }
    }
    if lanes.len() < 2 {
        return top;
    }
    for (k, s, c) in assign {
        if let Some(s) = s {
            lanes[k].0 = s;
        }
        if let Some(c) = c {
            lanes[k].1 = c;
        }
    }
    vec![Let::SinCosArray {
        lanes,
        fused: false,
    }]
}

/// The sort key of an angle made of joint variables and constants only
/// (`q1`, `q1 + 0.87`, `q2 + q3`, directly or through a temporary defined
/// as such a sum): its first joint's index and its label; `None` otherwise.
fn joint_angle(arg: &Operand, definitions: &BTreeMap<Temp, &Op>) -> Option<(usize, String)> {
    let op = match arg {
        Operand::Sym(_) => {
            let k = joint(arg)?;
            return Some((k.parse().ok()?, k.to_owned()));
        }
        Operand::Temp(t) => *definitions.get(t)?,
        Operand::Op(op) => op,
        Operand::Const(_) => return None,
    };
    let Op::Sum(terms) = op else { return None };
    let inputs_only = terms
        .iter()
        .all(|t| matches!(t.value, Operand::Const(_)) || joint(&t.value).is_some());
    if !inputs_only {
        return None;
    }
    let first = terms.iter().find_map(|t| joint(&t.value))?;
    Some((first.parse().ok()?, format!("{op:?}")))
}

/// Each `let` temporary's defining operation.
fn definitions(schedule: &Schedule) -> BTreeMap<Temp, &Op> {
    schedule
        .steps
        .iter()
        .filter_map(|s| match s {
            Step::Let { temp, op } => Some((*temp, op)),
            Step::SinCos { .. } => None,
        })
        .collect()
}

/// The schedule with every inlined sine or cosine of a joint angle
/// (`s23 * cos(q3)`, used once) bound to a step of its own just before its
/// reader, so that it joins the joint trigonometry at the top.
fn bind_inline_trigonometry(schedule: &Schedule) -> Schedule {
    let definitions = definitions(schedule);
    let mut binder = TrigBinder {
        definitions: &definitions,
        next: schedule.temps,
        bound: Vec::new(),
    };
    let mut steps = Vec::with_capacity(schedule.steps.len());
    for step in &schedule.steps {
        let step = match step {
            Step::Let { temp, op } => Step::Let {
                temp: *temp,
                op: binder.op(op),
            },
            Step::SinCos { .. } => step.clone(),
        };
        steps.append(&mut binder.bound);
        steps.push(step);
    }
    let outputs = schedule.outputs.iter().map(|o| binder.operand(o)).collect();
    steps.append(&mut binder.bound);
    Schedule {
        steps,
        outputs,
        temps: binder.next,
    }
}

/// The rewriting of [`bind_inline_trigonometry`]: new temporaries from
/// `next` on, their steps collected in `bound`.
struct TrigBinder<'a> {
    definitions: &'a BTreeMap<Temp, &'a Op>,
    next: Temp,
    bound: Vec<Step>,
}

impl TrigBinder<'_> {
    fn operand(&mut self, o: &Operand) -> Operand {
        let Operand::Op(op) = o else {
            return o.clone();
        };
        match &**op {
            Op::Sin(arg) | Op::Cos(arg) if joint_angle(arg, self.definitions).is_some() => {
                let temp = self.next;
                self.next += 1;
                self.bound.push(Step::Let {
                    temp,
                    op: (**op).clone(),
                });
                Operand::Temp(temp)
            }
            other => Operand::Op(Box::new(self.op(other))),
        }
    }

    fn op(&mut self, op: &Op) -> Op {
        match op {
            Op::Sum(terms) => Op::Sum(
                terms
                    .iter()
                    .map(|t| Term {
                        negated: t.negated,
                        value: self.operand(&t.value),
                    })
                    .collect(),
            ),
            Op::Product(fs) => Op::Product(fs.iter().map(|f| self.operand(f)).collect()),
            Op::Div(a, b) => Op::Div(self.operand(a), self.operand(b)),
            Op::Atan2(a, b) => Op::Atan2(self.operand(a), self.operand(b)),
            Op::Neg(a) => Op::Neg(self.operand(a)),
            Op::Sin(a) => Op::Sin(self.operand(a)),
            Op::Cos(a) => Op::Cos(self.operand(a)),
            Op::Sqrt(a) => Op::Sqrt(self.operand(a)),
            Op::Abs(a) => Op::Abs(self.operand(a)),
        }
    }
}

/// How often each temporary is read by the steps and outputs.
fn temp_reads(schedule: &Schedule) -> BTreeMap<Temp, usize> {
    let mut reads = BTreeMap::new();
    for step in &schedule.steps {
        match step {
            Step::Let { op, .. } => count_op_reads(op, &mut reads),
            Step::SinCos { arg, .. } => count_temp_read(arg, &mut reads),
        }
    }
    for o in &schedule.outputs {
        count_temp_read(o, &mut reads);
    }
    reads
}

fn count_temp_read(o: &Operand, reads: &mut BTreeMap<Temp, usize>) {
    match o {
        Operand::Temp(t) => *reads.entry(*t).or_default() += 1,
        Operand::Op(op) => count_op_reads(op, reads),
        Operand::Sym(_) | Operand::Const(_) => {}
    }
}

fn count_op_reads(op: &Op, reads: &mut BTreeMap<Temp, usize>) {
    match op {
        Op::Sum(terms) => terms.iter().for_each(|t| count_temp_read(&t.value, reads)),
        Op::Product(fs) => fs.iter().for_each(|f| count_temp_read(f, reads)),
        Op::Div(a, b) | Op::Atan2(a, b) => {
            count_temp_read(a, reads);
            count_temp_read(b, reads);
        }
        Op::Neg(a) | Op::Sin(a) | Op::Cos(a) | Op::Sqrt(a) | Op::Abs(a) => {
            count_temp_read(a, reads)
        }
    }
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
    /// A joint angle written out: the sum a temporary names, in place.
    fn angle(&self, arg: &Operand, definitions: &BTreeMap<Temp, &Op>) -> Code {
        match arg {
            Operand::Temp(t) => definitions
                .get(t)
                .map_or_else(|| self.operand(arg), |op| self.op(op)),
            other => self.operand(other),
        }
    }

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
mod tests;
