//! Numeric evaluation of expressions given symbol values.

use rustc_hash::FxHashMap;

use crate::error::EvalError;
use crate::graph::{Graph, with_graph};
use crate::handle::Expr;
use crate::node::{Id, Node, Symbol};

/// Values of symbols, by name.
#[derive(Clone, Debug, Default)]
pub struct Env {
    values: FxHashMap<String, f64>,
}

impl Env {
    /// An empty environment.
    pub fn new() -> Env {
        Env::default()
    }

    /// Sets `name` to `value` (replacing an earlier value).
    pub fn set(&mut self, name: &str, value: f64) -> &mut Env {
        self.values.insert(name.to_owned(), value);
        self
    }

    /// Builder form of [`Env::set`].
    pub fn with(mut self, name: &str, value: f64) -> Env {
        self.set(name, value);
        self
    }

    /// The value of `name`, if set.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.values.get(name).copied()
    }

    /// Names and values, in no particular order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, f64)> {
        self.values.iter().map(|(k, v)| (k.as_str(), *v))
    }

    /// Checks that every name set here is a symbol of the thread's graph
    /// (catches a misspelt `qd1`).
    pub fn check_known(&self) -> Result<(), EvalError> {
        with_graph(|g| {
            let mut names: Vec<&String> = self.values.keys().collect();
            names.sort();
            match names.into_iter().find(|n| g.find_symbol(n).is_none()) {
                Some(n) => Err(EvalError::UnknownSymbol(n.clone())),
                None => Ok(()),
            }
        })
    }

    /// The value of symbol `s` of graph `g`.
    pub(crate) fn value(&self, g: &Graph, s: Symbol) -> Result<f64, EvalError> {
        let name = g.name(s);
        let v = self
            .get(name)
            .ok_or_else(|| EvalError::MissingSymbol(name.to_owned()))?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(EvalError::Domain(format!(
                "symbol `{name}` given the non-finite value {v}"
            )))
        }
    }
}

/// `f(x)` for the elementary functions, checking their domains.
pub(crate) fn sqrt_checked(x: f64) -> Result<f64, EvalError> {
    if x < 0.0 {
        Err(EvalError::Domain(format!(
            "square root of the negative value {x}"
        )))
    } else {
        Ok(x.sqrt())
    }
}

/// `b^e` for an integer exponent, refusing a zero denominator.
pub(crate) fn powi_checked(b: f64, e: i32) -> Result<f64, EvalError> {
    if e < 0 && b == 0.0 {
        Err(EvalError::DivisionByZero)
    } else {
        Ok(b.powi(e))
    }
}

impl Graph {
    /// Ids reachable from `roots`, ascending (a topological order).
    pub fn reachable(&self, roots: &[Id]) -> Vec<Id> {
        let mut seen = vec![false; self.len()];
        let mut stack: Vec<Id> = roots.to_vec();
        let mut out = Vec::new();
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut seen[id.index()], true) {
                continue;
            }
            out.push(id);
            self.node(id).for_each_child(|c| {
                if !seen[c.index()] {
                    stack.push(c)
                }
            });
        }
        out.sort_unstable();
        out
    }

    /// Evaluates every root at once, sharing common subexpressions.
    pub fn eval_many(&self, roots: &[Id], env: &Env) -> Result<Vec<f64>, EvalError> {
        let order = self.reachable(roots);
        let mut value = vec![0.0; order.last().map_or(0, |id| id.index() + 1)];
        for id in order {
            value[id.index()] = self.eval_node(id, env, &value)?;
        }
        Ok(roots.iter().map(|r| value[r.index()]).collect())
    }

    fn eval_node(&self, id: Id, env: &Env, value: &[f64]) -> Result<f64, EvalError> {
        let v = |c: &Id| value[c.index()];
        Ok(match self.node(id) {
            Node::Num(n) => n.to_f64(),
            Node::Pi => std::f64::consts::PI,
            Node::Sym(s) => env.value(self, *s)?,
            Node::Undefined => return Err(EvalError::DivisionByZero),
            Node::Add(c, ts) => ts
                .iter()
                .fold(c.to_f64(), |acc, (t, k)| acc + k.to_f64() * v(t)),
            Node::Mul(c, fs) => {
                let mut acc = c.to_f64();
                for (f, e) in fs.iter() {
                    acc *= powi_checked(v(f), *e)?;
                }
                acc
            }
            Node::Sin(a) => v(a).sin(),
            Node::Cos(a) => v(a).cos(),
            Node::Sqrt(a) => sqrt_checked(v(a))?,
            Node::Atan2(y, x) => v(y).atan2(v(x)),
            Node::Abs(a) => v(a).abs(),
        })
    }

    /// The value of a node without symbols; `None` when it has symbols or
    /// is undefined.
    pub fn eval_constant(&self, id: Id) -> Option<f64> {
        self.eval_many(&[id], &Env::new()).ok().map(|v| v[0])
    }
}

impl Expr {
    /// The value of the expression given the symbol values in `env`.
    pub fn eval(self, env: &Env) -> Result<f64, EvalError> {
        Ok(eval_many(&[self], env)?[0])
    }
}

/// Evaluates many expressions at once (shared subexpressions once).
pub fn eval_many(exprs: &[Expr], env: &Env) -> Result<Vec<f64>, EvalError> {
    let roots: Vec<Id> = exprs.iter().map(|e| e.id()).collect();
    with_graph(|g| g.eval_many(&roots, env))
}
