//! The per-thread hash-consed graph and its interning tables.

use std::cell::RefCell;

use rustc_hash::FxHashMap;

use crate::node::{Id, Node, Symbol};
use crate::num::Num;

/// Facts about a node computed once, when it is interned.
#[derive(Clone, Copy, Debug)]
pub struct Info {
    /// Bloom mask of the symbols below the node (bit `symbol % 64`); zero
    /// means the node is a constant (or undefined).
    pub symbols: u64,
    /// The node is or contains `Undefined`.
    pub undefined: bool,
}

/// The expression graph: nodes in creation order (children first), the
/// hash-consing table, interned symbols and the memo tables of the
/// algorithms that walk the graph.
#[derive(Default)]
pub struct Graph {
    nodes: Vec<Node>,
    info: Vec<Info>,
    memo: FxHashMap<Node, Id>,
    names: Vec<Box<str>>,
    symbols: FxHashMap<Box<str>, Symbol>,
    /// `∂id/∂s`, memoised across calls (Christoffel symbols differentiate
    /// the same subexpressions many times).
    pub(crate) diff_memo: FxHashMap<(Id, Symbol), Id>,
    /// Simplified forms (before collection), memoised across calls.
    pub(crate) simplify_memo: FxHashMap<Id, Id>,
    /// Number of monomials of the full expansion (saturating), memoised.
    pub(crate) monomials_memo: FxHashMap<Id, u64>,
    /// [`dag_cost`]'s visited marks: node `i` was seen by the walk numbered
    /// `visit_marks[i]` (a walk per call, no set to clear or hash).
    visit_marks: Vec<u32>,
    /// The number of the last [`dag_cost`] walk.
    visit_walk: u32,
}

thread_local! {
    static GRAPH: RefCell<Graph> = RefCell::new(Graph::new());
}

/// Runs `f` with the thread's graph.
///
/// Do not call `Expr` operators inside `f`: they borrow the same graph.
pub fn with_graph<R>(f: impl FnOnce(&mut Graph) -> R) -> R {
    GRAPH.with(|g| f(&mut g.borrow_mut()))
}

/// Starts a fresh graph on this thread. Every `Expr` made before is invalid
/// afterwards (using one is a logic error: it names an unrelated node or
/// panics on an out-of-range index).
pub fn reset() {
    GRAPH.with(|g| *g.borrow_mut() = Graph::new());
}

/// Number of nodes in this thread's graph (a measure of work done).
pub fn node_count() -> usize {
    with_graph(|g| g.len())
}

impl Graph {
    /// An empty graph.
    pub fn new() -> Graph {
        Graph::default()
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// `true` when no node exists yet.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The node behind `id`.
    pub fn node(&self, id: Id) -> &Node {
        &self.nodes[id.index()]
    }

    /// The facts recorded for `id`.
    pub fn info(&self, id: Id) -> Info {
        self.info[id.index()]
    }

    /// `true` when `id` contains no symbol (and is not undefined).
    pub fn is_constant(&self, id: Id) -> bool {
        let i = self.info(id);
        i.symbols == 0 && !i.undefined
    }

    /// `true` when `id` may depend on `s` (exact when the graph has at most
    /// 64 symbols, conservative otherwise).
    pub fn may_contain(&self, id: Id, s: Symbol) -> bool {
        self.info(id).symbols & (1u64 << (s.0 % 64)) != 0
    }

    /// The interned symbol for `name`, created on first use.
    pub fn symbol(&mut self, name: &str) -> Symbol {
        if let Some(&s) = self.symbols.get(name) {
            return s;
        }
        let s = Symbol(self.names.len() as u32);
        self.names.push(name.into());
        self.symbols.insert(name.into(), s);
        s
    }

    /// The symbol called `name`, if it was ever created.
    pub fn find_symbol(&self, name: &str) -> Option<Symbol> {
        self.symbols.get(name).copied()
    }

    /// The name of a symbol.
    pub fn name(&self, s: Symbol) -> &str {
        &self.names[s.index()]
    }

    /// Interns a node that is already in canonical form.
    pub(crate) fn intern(&mut self, node: Node) -> Id {
        if let Some(&id) = self.memo.get(&node) {
            return id;
        }
        let mut info = match &node {
            Node::Sym(s) => Info {
                symbols: 1u64 << (s.0 % 64),
                undefined: false,
            },
            Node::Undefined => Info {
                symbols: 0,
                undefined: true,
            },
            _ => Info {
                symbols: 0,
                undefined: false,
            },
        };
        node.for_each_child(|c| {
            let ci = self.info[c.index()];
            info.symbols |= ci.symbols;
            info.undefined |= ci.undefined;
        });
        let id =
            Id(u32::try_from(self.nodes.len()).expect("expression graph exceeds u32::MAX nodes"));
        self.nodes.push(node.clone());
        self.info.push(info);
        self.memo.insert(node, id);
        id
    }

    /// The id of `node` if it already exists.
    pub fn find_node(&self, node: &Node) -> Option<Id> {
        self.memo.get(node).copied()
    }

    /// The node of a numeric constant.
    pub fn num(&mut self, n: Num) -> Id {
        self.intern(Node::Num(n))
    }

    /// The node of a symbol.
    pub fn sym(&mut self, name: &str) -> Id {
        let s = self.symbol(name);
        self.intern(Node::Sym(s))
    }

    /// The constant π.
    pub fn pi(&mut self) -> Id {
        self.intern(Node::Pi)
    }

    /// The undefined value.
    pub fn undefined(&mut self) -> Id {
        self.intern(Node::Undefined)
    }

    /// The exact constant of `id`, if `id` is a `Num` node.
    pub fn as_num(&self, id: Id) -> Option<Num> {
        match self.node(id) {
            Node::Num(n) => Some(*n),
            _ => None,
        }
    }
}

/// A quick estimate of what computing `outputs` costs, in
/// [`OpCount::cost`](crate::OpCount::cost) units: the operations of their
/// expression DAG as stored (each distinct node once), without the
/// scheduler's passes. It orders alternative derivations of one value much
/// as a full [`Schedule`](crate::Schedule) would, at a small fraction of
/// its price, for choices made many times over (codegen's per-entry choice).
pub fn dag_cost(outputs: &[crate::Expr]) -> u32 {
    with_graph(|g| {
        let mut marks = std::mem::take(&mut g.visit_marks);
        marks.resize(g.len(), 0);
        g.visit_walk = g.visit_walk.wrapping_add(1);
        if g.visit_walk == 0 {
            marks.fill(0);
            g.visit_walk = 1;
        }
        let walk = g.visit_walk;
        let mut pending: Vec<Id> = outputs.iter().map(|e| e.0).collect();
        let mut cost = 0u32;
        let unit = |n: Num| n == Num::ONE || n == -Num::ONE;
        while let Some(id) = pending.pop() {
            if marks[id.index()] == walk {
                continue;
            }
            marks[id.index()] = walk;
            let node = g.node(id);
            cost += match node {
                Node::Num(_) | Node::Pi | Node::Sym(_) | Node::Undefined => 0,
                Node::Add(c, ts) => {
                    let scaled = ts.iter().filter(|t| !unit(t.1)).count();
                    (ts.len() - 1 + usize::from(!c.is_zero()) + scaled) as u32
                }
                Node::Mul(c, fs) => {
                    let powers: usize = fs.iter().map(|f| f.1.unsigned_abs() as usize).sum();
                    let divides = fs.iter().any(|f| f.1 < 0);
                    (powers - 1 + usize::from(!unit(*c)) + 3 * usize::from(divides)) as u32
                }
                Node::Sin(_) | Node::Cos(_) | Node::Atan2(..) => 20,
                Node::Sqrt(_) => 4,
                Node::Abs(_) => 1,
            };
            node.for_each_child(|c| pending.push(c));
        }
        g.visit_marks = marks;
        cost
    })
}
