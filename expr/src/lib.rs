//! symdyn's symbolic engine: a hash-consed expression DAG with canonical
//! construction, exact trigonometry of rational multiples of π,
//! differentiation, evaluation, simplification, CSE schedules with op
//! counts, and text/LaTeX printing.
//!
//! # Why a thread-local graph
//!
//! [`Expr`] is a `Copy` handle (`Expr(Id)`) into a graph owned by the
//! current thread, not a reference into an explicit `&Graph`. The model
//! algorithms are written once, generic over a scalar, and run on `f64` and
//! on `Expr`; for that `Expr` must be a nalgebra matrix element
//! (`'static + Clone + PartialEq + Debug`, `Zero`, `One`, the operators), so
//! that `SMatrix<Expr, 4, 4>` products just work. A lifetime-carrying
//! `&Graph` handle cannot be `'static` and operators cannot take the graph
//! as an argument. The price: a handle means something only on the thread,
//! and in the graph, that made it; [`reset`] starts a fresh graph (the
//! derive macro calls it once per robot) and invalidates every handle.
//!
//! # Canonical construction
//!
//! Every constructor returns the canonical form, so equal constructions are
//! the same [`Id`] and `==` on `Expr` is structural: constants fold (exact
//! rationals, falling back to `f64` on overflow), sums and products flatten,
//! like terms combine (`2x + 3x = 5x`, `x·x = x²`), negation and numeric
//! factors become coefficients, `x·0 = 0`, `x·1 = x`, and commutative
//! operands are sorted by id. Products of sums are never expanded (that is
//! [`Expr::simplify`]'s business, for printing): code generation keeps the
//! factored, shared form, which is what keeps the emitted op count low.
//!
//! # Map
//!
//! `num` (exact rationals), `node` and `graph` (the DAG and its interning),
//! `build` and `trig` (canonical constructors), `handle` (`Expr` and its
//! operators), `eval`, `diff`, `subs`, [`simplify`] (rules by domain),
//! `schedule` (the plain-data straight-line program and its op counts, and
//! the passes that lower a set of outputs to it: `fold`, `extract`,
//! `reuse`, `factor`, `merge`, `emit`), `print` and `latex`.
//!
//! # Determinism
//!
//! Ids are handed out in creation order and every table iterated for output
//! is sorted by id, so the same construction order gives the same graph, the
//! same schedule and the same printed code.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod build;
mod diff;
mod error;
mod eval;
mod graph;
mod handle;
mod latex;
mod node;
mod num;
mod print;
mod schedule;
pub mod simplify;
mod subs;
mod trig;

pub use error::EvalError;
pub use eval::{Env, eval_many};
pub use graph::{Graph, Info, dag_cost, node_count, reset, with_graph};
pub use handle::Expr;
pub use latex::{latex, latex_name};
pub use node::{Id, Node, Symbol};
pub use num::{Num, Written};
pub use schedule::{Op, OpCount, Operand, Schedule, Step, Temp, Term};
