//! Rust tokens of one robot: the inherent impl with every function of the
//! [table](crate::table) and its constants, and the trait impls (through the
//! facade's `__impl_traits!`, which expands to nothing without `std`).

use std::collections::{BTreeSet, HashMap};

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};
use symdyn_expr::Expr;

use crate::Error;
use crate::code::{Body, Code, Let, Ops, float, ident, op_count_tokens};
use crate::lower::lower;
use crate::names::Names;
use crate::outputs::{Friction, Outputs};
use crate::table::{
    Content, Descriptor, FUNCTIONS, Group, Input, Shape, Staged, StagedKind, parameters,
    return_type,
};
use symdyn_core::rnea_derivatives::{self, Stage};

/// A generated function's name and operation count.
pub type FunctionOps = (&'static str, Ops);

/// Function bodies kept as source text, each standing in the tokens as a
/// placeholder identifier until [`Bodies::fill`] puts the text back: the
/// derive then hands the compiler one string to lex (see
/// [`crate::generate_text`]).
#[derive(Debug, Default)]
pub struct Bodies(Vec<String>);

/// The prefix of [`Bodies`]' placeholders.
const PLACEHOLDER: &str = "__symdyn_body_";

impl Bodies {
    /// A placeholder for `text` (fixed width, so none is a prefix of another).
    fn placeholder(&mut self, text: String) -> proc_macro2::Ident {
        self.0.push(text);
        format_ident!("{PLACEHOLDER}{:05}", self.0.len() - 1)
    }

    /// `source` (printed tokens) with every placeholder replaced by its
    /// text; `None` when the placeholders' prefix occurs in `source` other
    /// than as the placeholders (a user's joint or robot name holding it).
    pub fn fill(&self, source: &str) -> Option<String> {
        if source.matches(PLACEHOLDER).count() != self.0.len() {
            return None;
        }
        let mut out =
            String::with_capacity(source.len() + self.0.iter().map(String::len).sum::<usize>());
        let mut rest = source;
        for (k, text) in self.0.iter().enumerate() {
            let placeholder = format!("{PLACEHOLDER}{k:05}");
            let at = rest.find(&placeholder)?;
            out.push_str(&rest[..at]);
            out.push_str(text);
            rest = &rest[at + placeholder.len()..];
        }
        out.push_str(rest);
        Some(out)
    }
}

/// The generated items of one robot (`type_name` is the type the impls are
/// for); with `bodies`, the function bodies are left in it as text.
pub fn robot(
    type_name: &str,
    out: &Outputs,
    mut bodies: Option<&mut Bodies>,
) -> Result<(TokenStream, Vec<FunctionOps>), Error> {
    let n = out.dof;
    let ty = format_ident!("{}", type_name);
    let mut items = Vec::new();
    let mut op_consts = Vec::new();
    let mut counts = Vec::new();
    for d in FUNCTIONS.iter().filter(|d| emitted(d, out)) {
        let (tokens, ops) =
            function(d, out, &ty, bodies.as_deref_mut()).map_err(|e| e.in_function(d.name))?;
        items.push(tokens);
        counts.push((d.name, ops));
        let name = format_ident!("{}_OPS", d.name.to_uppercase());
        let doc = format!(
            " Operations of [`Self::{}`], counted on the emitted code: {}.",
            d.name,
            display(ops)
        );
        let value = op_count_tokens(&ops);
        op_consts.push(quote! {
            #[doc = #doc]
            pub const #name: ::symdyn::OpCount = #value;
        });
    }
    let names = out.joint_names.iter().map(|s| Literal::string(s));
    let kinds = out.prismatic.iter().map(|p| {
        if *p {
            quote!(::symdyn::JointKind::Prismatic)
        } else {
            quote!(::symdyn::JointKind::Revolute)
        }
    });
    let nn = Literal::usize_unsuffixed(n);
    let option = |value: Option<TokenStream>| match value {
        Some(v) => quote!(::core::option::Option::Some(#v)),
        None => quote!(::core::option::Option::None),
    };
    let position_limits = out.limits.iter().map(|l| {
        option(l.position.map(|[lo, hi]| {
            let (lo, hi) = (float(lo), float(hi));
            quote!([#lo, #hi])
        }))
    });
    let velocity_limits = out.limits.iter().map(|l| option(l.velocity.map(float)));
    let effort_limits = out.limits.iter().map(|l| option(l.effort.map(float)));
    let header = quote! {
        /// Number of joints (degrees of freedom).
        pub const DOF: usize = #nn;
        /// Joint names, base to tip.
        pub const JOINT_NAMES: [&'static str; #nn] = [#(#names),*];
        /// Joint kinds, base to tip.
        pub const JOINT_KINDS: [::symdyn::JointKind; #nn] = [#(#kinds),*];
        /// Position limits `[lower, upper]` (rad or m), base to tip; `None`: unlimited.
        pub const POSITION_LIMITS: [::core::option::Option<[f64; 2]>; #nn] = [#(#position_limits),*];
        /// Speed limits (rad/s or m/s), base to tip; `None`: unlimited.
        pub const VELOCITY_LIMITS: [::core::option::Option<f64>; #nn] = [#(#velocity_limits),*];
        /// Torque or force limits (N m or N), base to tip; `None`: unlimited.
        pub const EFFORT_LIMITS: [::core::option::Option<f64>; #nn] = [#(#effort_limits),*];
    };
    let (regressor_consts, p) = match &out.regressor {
        Some(_) => {
            let p = out.parameters.len();
            let pp = Literal::usize_unsuffixed(p);
            if let Some(k) = out.parameters.iter().position(|v| !v.is_finite()) {
                return Err(Error::NonFinite {
                    function: "PARAMETERS".into(),
                    entry: format!("π[{k}]"),
                });
            }
            let values = out.parameters.iter().map(|v| float(*v));
            let doc = " The inertial parameters `π` of `τ = Y(q, q̇, q̈) π`, 10 per link in the link's frame: `m, m·cx, m·cy, m·cz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz` (inertia about the link frame's origin).";
            (
                quote! {
                    #[doc = #doc]
                    pub const PARAMETERS: ::symdyn::nalgebra::SVector<f64, #pp> = ::symdyn::vector([#(#values),*]);
                },
                Some(pp),
            )
        }
        None => (TokenStream::new(), None),
    };
    let regressor = p.map(|p| quote! { , #p });
    let no_derivatives = out
        .derivatives
        .is_none()
        .then(|| quote! { ; no_derivatives });
    let traits = quote! { ::symdyn::__impl_traits!(#ty, #nn #regressor #no_derivatives); };
    // A folded constant may equal a named one (cos π/4 from a URDF's rpy is
    // `FRAC_1_SQRT_2`): the literal is the value the derivation computed.
    let tokens = quote! {
        #[automatically_derived]
        #[allow(clippy::approx_constant, clippy::needless_late_init)]
        impl #ty {
            #header
            #regressor_consts
            #(#op_consts)*
            #(#items)*
        }
        #traits
    };
    Ok((tokens, counts))
}

fn emitted(d: &Descriptor, out: &Outputs) -> bool {
    match d.group {
        Group::Always => true,
        Group::Regressor => out.regressor.is_some(),
        Group::Derivatives => out.derivatives.is_some(),
    }
}

fn display(ops: Ops) -> String {
    let mut s = format!("{} mul, {} add", ops.mul, ops.add);
    for (k, what) in [
        (ops.div, "div"),
        (ops.trig, "sin/cos"),
        (ops.sqrt, "sqrt"),
        (ops.atan2, "atan2"),
    ] {
        if k > 0 {
            s += &format!(", {k} {what}");
        }
    }
    s
}

fn input_names(input: Input, n: usize) -> Vec<String> {
    (0..n)
        .map(|i| format!("{}{}", input.name(), i + 1))
        .collect()
}

fn fresh_names(d: &Descriptor, n: usize) -> Names {
    Names::with_inputs(d.inputs.iter().flat_map(|&k| input_names(k, n)))
}

/// Largest robot whose outputs are also tried simplified.
const SIMPLIFY_MAX_DOF: usize = 3;

/// Largest straight-line derivative function, in [`Ops::cost`]: above it
/// the derivatives are emitted staged ([`staged`]). At about 13 bytes of
/// x86-64 code per operation, a 4000-operation function is 52 KB, which
/// still fits this kind of core's instruction cache; general6's 5587-op
/// `∂τ` (72 KB) ran 2.9× slower per operation than the same code cut to
/// 59 KB (README, "Performance").
const STRAIGHT_LINE_LIMIT: u32 = 4000;

/// Above this [DAG estimate](symdyn_expr::dag_cost) in every form, a
/// derivative function is emitted staged without scheduling its forms
/// first: on the shipped robots scheduling removed at most 43 % of a
/// form's estimate (the analytical recursion's `∂τ` of general7, 10 411 →
/// 5 999), so such a function could not come in under
/// [`STRAIGHT_LINE_LIMIT`], and scheduling the forms only to find that out
/// was half of a 7-DoF derive.
const STAGED_ESTIMATE: u32 = 2 * STRAIGHT_LINE_LIMIT;

/// One function and its op count.
fn function(
    d: &Descriptor,
    out: &Outputs,
    ty: &proc_macro2::Ident,
    bodies: Option<&mut Bodies>,
) -> Result<(TokenStream, Ops), Error> {
    let n = out.dof;
    let (body, note, tail) = match d.content {
        Content::Friction => {
            let mut body = Body {
                lets: Vec::new(),
                outputs: vec![Code::Num(0.0); n],
            };
            add_friction(&mut body, &out.friction);
            (body, None, None)
        }
        Content::Exprs(source) => {
            let source = source(out);
            let (mut body, note, _) = choose(d, &source, n)?;
            if source.add_friction {
                add_friction(&mut body, &out.friction);
            }
            (body, note, None)
        }
        Content::Derivatives(source, stage) => {
            let source = source(out);
            let estimate = source
                .forms
                .iter()
                .map(|(_, form)| symdyn_expr::dag_cost(form))
                .min()
                .unwrap_or(0);
            let straight = if estimate > STAGED_ESTIMATE {
                None
            } else {
                let (body, note, _) = choose(d, &source, n)?;
                let ops = body.op_count();
                Some((body, note, ops))
            };
            match straight {
                Some((body, note, ops)) if ops.cost() <= STRAIGHT_LINE_LIMIT => (body, note, None),
                straight => {
                    let staged_form = stage(out);
                    let run_time = match staged_form.kind {
                        StagedKind::Tau => {
                            "whose backward products and dot products (eq. 13) `symdyn::rnea_derivatives::assemble` takes at run time"
                        }
                        StagedKind::ForwardDynamics => {
                            "at q̈ = 0, from which `symdyn::rnea_derivatives::forward_dynamics_derivatives` finds `B`, `q̈`, `B⁻¹` (Cholesky), the vectors at `q̈` and `−B⁻¹ ∂τ` at run time"
                        }
                    };
                    let (body, tail) = staged(d, &staged_form, out)?;
                    let note = format!(
                        "Emitted staged: the analytical recursion (Carpentier & Mansard 2018) as straight-line code up to its per-joint vectors, {run_time} (the whole function straight-line would be {}, more than fits the instruction cache).",
                        match straight {
                            Some((_, _, ops)) => format!("{} operations", ops.mul + ops.add),
                            None => format!("~{estimate} operations (DAG estimate)"),
                        }
                    );
                    (body, Some(note), Some(tail))
                }
            }
        }
    };
    if let Some(entry) = body.first_non_finite() {
        return Err(Error::NonFinite {
            function: d.name.into(),
            entry,
        });
    }
    let doc = match note {
        Some(note) => format!(" {} {note}", d.doc),
        None => format!(" {}", d.doc),
    };
    Ok(finish(d, &doc, &body, out, ty, tail, bodies))
}

/// The end of a staged function: its return value, the operations it
/// adds to the body's, and the inputs it reads whole.
struct Tail {
    tokens: TokenStream,
    ops: Ops,
    whole: &'static [Input],
}

/// The staged body of a derivative function: the per-joint vectors as
/// straight-line code, then the run time's `assemble` (with the viscous
/// friction on `∂τ/∂q̇`'s diagonal) or `forward_dynamics_derivatives`.
fn staged(d: &Descriptor, s: &Staged, out: &Outputs) -> Result<(Body, Tail), Error> {
    let n = out.dof;
    let fields = Stage::<f64, 1>::FIELDS;
    let names: Vec<String> = fields
        .iter()
        .flat_map(|&(f, width)| {
            (1..=n).flat_map(move |j| (1..=width).map(move |k| format!("{f}{j}_{k}")))
        })
        .collect();
    let body = lower(&s.stage, &names, &mut fresh_names(d, n))?;
    let mut start = 0;
    let stage_fields: Vec<TokenStream> = fields
        .iter()
        .map(|&(name, width)| {
            let field = format_ident!("{name}");
            let entries = &body.outputs[start..start + width * n];
            start += width * n;
            let joints = entries.chunks(width).map(column);
            quote! { #field: [#(#joints),*] }
        })
        .collect();
    let stage = quote! { let stage = ::symdyn::rnea_derivatives::Stage { #(#stage_fields),* }; };
    let nn = u32::try_from(n).expect("at most MAX_DOF joints");
    let tail = match s.kind {
        StagedKind::Tau => {
            let viscous: Vec<TokenStream> = out
                .friction
                .iter()
                .enumerate()
                .filter(|(_, f)| f.viscous != 0.0)
                .map(|(i, f)| {
                    let (i, v) = (Literal::usize_unsuffixed(i), float(f.viscous));
                    quote! { dqd[(#i, #i)] += #v; }
                })
                .collect();
            let dqd = if viscous.is_empty() {
                quote!(dqd)
            } else {
                quote!(mut dqd)
            };
            let mut ops = rnea_derivatives::assemble_ops(nn);
            ops.add += u32::try_from(viscous.len()).expect("at most MAX_DOF joints");
            Tail {
                tokens: quote! {
                    #stage
                    let (dq, #dqd) = ::symdyn::rnea_derivatives::assemble(&stage);
                    #(#viscous)*
                    (dq, dqd)
                },
                ops,
                whole: &[],
            }
        }
        StagedKind::ForwardDynamics => {
            let armature = out.armature.iter().map(|a| float(*a));
            let viscous = out.friction.iter().map(|f| float(f.viscous));
            Tail {
                tokens: quote! {
                    #stage
                    ::symdyn::rnea_derivatives::forward_dynamics_derivatives(
                        &stage,
                        tau,
                        &[#(#armature),*],
                        &[#(#viscous),*],
                    )
                },
                ops: rnea_derivatives::assemble_ops(nn)
                    + rnea_derivatives::forward_dynamics_ops(nn),
                whole: &[Input::Tau],
            }
        }
    };
    Ok((body, tail))
}

/// The cheapest body of a function's source, the note naming its
/// derivation, and the expressions it computes.
fn choose(
    d: &Descriptor,
    source: &crate::table::Source,
    n: usize,
) -> Result<(Body, Option<String>, Vec<Expr>), Error> {
    let mut forms = source.forms.clone();
    // Small robots: the simplifier's expanded, trig-collected form
    // (s² + c² = 1) is often cheaper; it expands products of sums, so it is
    // not tried on large graphs.
    if n <= SIMPLIFY_MAX_DOF {
        let simplified = forms[0].1.iter().map(|e| e.simplify()).collect();
        forms.push((None, simplified));
    }
    cheapest(d, &forms, &source.names, n)
}

/// The expressions one generated function computes (friction excluded),
/// entry by entry as the emitted code computes them.
#[derive(Clone, Debug)]
pub struct Compiled {
    /// The function.
    pub name: &'static str,
    /// How its entries make its return value.
    pub shape: Shape,
    /// Its entries, in the order of [`Shape`].
    pub outputs: Vec<Expr>,
}

/// The [`Compiled`] expressions of the generated functions named in
/// `names`, in emission order: what `symdyn eval` evaluates.
pub fn compiled(out: &Outputs, names: &[&str]) -> Result<Vec<Compiled>, Error> {
    let mut all = Vec::new();
    for d in FUNCTIONS
        .iter()
        .filter(|d| emitted(d, out) && names.contains(&d.name))
    {
        if let Content::Exprs(source) | Content::Derivatives(source, _) = d.content {
            let (_, _, outputs) =
                choose(d, &source(out), out.dof).map_err(|e| e.in_function(d.name))?;
            all.push(Compiled {
                name: d.name,
                shape: d.shape,
                outputs,
            });
        }
    }
    Ok(all)
}

/// Cycles of the dependent chain [`estimate`] counts as one operation:
/// a body waiting on its chain runs no faster for fewer operations. Fitted
/// on the end-effector pose, the one output whose forms trade operations
/// for the chain's length (`fused_paths` side by side): the balanced runs
/// read 0.90× general6's recursion and 0.89× general7's for 6 % and −1 %
/// operations and 17 and 32 cycles less chain, and 1.01–1.11× on the
/// Stanford arm, the Panda and the Puma 560 for 14–48 % more operations
/// and 1–6 cycles less; any weight between 1 and 4.5 ranks all five so.
/// On the shipped robots no other function's choice moves at 2, but the
/// Stanford arm's `J̇_A` (241 against 235 operations, 69 against 73
/// cycles: a tie).
const CHAIN_WEIGHT: u32 = 2;

/// What the choice between schedules minimises: the operations
/// ([`Ops::cost`]) and [`CHAIN_WEIGHT`] per cycle of the dependent chain
/// ([`crate::fuse::critical_path`]).
fn estimate(body: &Body) -> u32 {
    body.op_count().cost() + CHAIN_WEIGHT * crate::fuse::critical_path(body)
}

/// The cheapest schedule of equal `forms`: each form whole, and each entry
/// from the form in which it alone is cheapest; with the note naming the
/// derivation that won (when there was a choice of derivations).
fn cheapest(
    d: &Descriptor,
    forms: &[(Option<symdyn_model::symbolic::Algorithm>, Vec<Expr>)],
    names: &[String],
    n: usize,
) -> Result<(Body, Option<String>, Vec<Expr>), Error> {
    let label = |k: usize| match forms[k].0 {
        Some(a) => a.describe().to_owned(),
        None if k == 0 => "the derivation".to_owned(),
        None => match forms[0].0 {
            Some(a) => format!(
                "the expanded, trigonometry-collected (s² + c² = 1) form of {}",
                a.describe()
            ),
            None => "the expanded, trigonometry-collected (s² + c² = 1) derivation".to_owned(),
        },
    };
    // One form has nothing to be compared with: its estimate (a fusing
    // pass over the body) is not computed.
    let score = |body: &Body| if forms.len() > 1 { estimate(body) } else { 0 };
    let mut best: Option<(u32, Body, Vec<usize>)> = None;
    for (k, (_, outputs)) in forms.iter().enumerate() {
        let body = lower(outputs, names, &mut fresh_names(d, n))?;
        let c = score(&body);
        if best.as_ref().is_none_or(|b| c < b.0) {
            best = Some((c, body, vec![k; outputs.len()]));
        }
    }
    let entries = forms[0].1.len();
    // The derivatives' entries all read one large graph (B⁻¹, q̈, the
    // recursion): scheduling each alone in every form costs the derive
    // seconds, and their forms differ as wholes, so they are compared whole.
    let per_entry = !matches!(d.shape, Shape::Squares(_));
    if per_entry && forms.len() > 1 && entries > 1 {
        // An entry every form derives alike (hash-consing: the same handle)
        // needs no choice. The others are compared by their DAG's estimated
        // cost: scheduling every entry alone in every form was half of a
        // 7-DoF derive, and the mixed body below is kept only if its real
        // schedule beats every whole form.
        let mut costs: HashMap<Expr, u32> = HashMap::new();
        let mut alone = |e: Expr| {
            *costs
                .entry(e)
                .or_insert_with(|| symdyn_expr::dag_cost(&[e]))
        };
        let pick: Vec<usize> = (0..entries)
            .map(|e| {
                if forms.iter().all(|f| f.1[e] == forms[0].1[e]) {
                    return 0;
                }
                (0..forms.len())
                    .min_by_key(|&k| (alone(forms[k].1[e]), k))
                    .unwrap_or(0)
            })
            .collect();
        let mixed: Vec<Expr> = pick
            .iter()
            .enumerate()
            .map(|(e, &k)| forms[k].1[e])
            .collect();
        // Mixing forms loses what their entries shared; the shared DAG's
        // estimate sees that, so a mixture no cheaper by it than every
        // whole form is not scheduled (on the shipped robots the mixtures
        // that won were all cheaper by it too).
        let promising = || {
            let estimate = symdyn_expr::dag_cost(&mixed);
            forms
                .iter()
                .all(|(_, whole)| estimate < symdyn_expr::dag_cost(whole))
        };
        if pick.iter().any(|&k| k != pick[0]) && promising() {
            let body = lower(&mixed, names, &mut fresh_names(d, n))?;
            let c = score(&body);
            if best.as_ref().is_none_or(|b| c < b.0) {
                best = Some((c, body, pick));
            }
        }
    }
    let (_, body, pick) = best.ok_or(Error::Undefined { function: None })?;
    let exprs: Vec<Expr> = pick
        .iter()
        .enumerate()
        .map(|(e, &k)| forms[k].1[e])
        .collect();
    let named = forms.iter().filter(|f| f.0.is_some()).count();
    let simplified_won = pick.iter().any(|&k| forms[k].0.is_none() && k > 0);
    if named < 2 && !simplified_won {
        return Ok((body, None, exprs));
    }
    let used: BTreeSet<usize> = pick.iter().copied().collect();
    let note = if used.len() == 1 {
        format!("Emitted form: {}.", label(pick[0]))
    } else {
        let parts: Vec<String> = used
            .iter()
            .map(|&k| {
                format!(
                    "{} from {}",
                    pick.iter().filter(|&&p| p == k).count(),
                    label(k)
                )
            })
            .collect();
        format!(
            "Emitted entry by entry, each from its cheaper derivation: {} (of {}).",
            parts.join(", "),
            pick.len()
        )
    };
    Ok((body, Some(note), exprs))
}

/// Fewest operations (mul + add) of a function emitted on both paths of
/// the facade's `simd` (the separate one and the fused x86-64-v3 one):
/// below it the choice and the call cost more than fusing saves (the study
/// arm's C, 10 operations, ran 7 % slower dispatched; the Puma 560's τ,
/// 417, 12–37 % faster) — unless the function's trigonometry is several angles in one
/// `sin_cos_array` ([`DISPATCH_ANGLES`], [`DISPATCH_TRIG_OPS`]).
pub const DISPATCH_OPS: u32 = 150;

/// Fewest angles of one `sin_cos_array`, in a function of at least
/// [`DISPATCH_TRIG_OPS`] operations, that have it emitted on both paths:
/// on x86-64-v3 the array's lanes run four to a register (side by side on
/// this project's Zen 3, inlined in the benchmark loop: the Puma's FK
/// 59.6 → 44.2 ns, its J 57.2 → 49.6, the Panda's FK 69.5 → 55.0).
pub const DISPATCH_ANGLES: usize = 4;

/// Fewest operations of a function dispatched for its trigonometry: a
/// dispatched call is a call (the fused body cannot be inlined into a
/// caller compiled for baseline x86-64), which the study arm's 13-operation
/// FK paid with twice its time (19 → 38 ns), the Stanford arm's
/// 39-operation J with 15 %.
pub const DISPATCH_TRIG_OPS: u32 = 60;

/// The function item of a body (ending in `tail` when it is staged): a
/// large one as a private body generic over the facade's `MulAdd`, its sums
/// of products fused ([`crate::fuse`]), and the public function choosing
/// the path at run time (`::symdyn::__dispatch!`).
fn finish(
    d: &Descriptor,
    doc: &str,
    body: &Body,
    out: &Outputs,
    ty: &proc_macro2::Ident,
    tail: Option<Tail>,
    bodies: Option<&mut Bodies>,
) -> (TokenStream, Ops) {
    let n = out.dof;
    let ops = body.op_count() + tail.as_ref().map_or(Ops::default(), |t| t.ops);
    let used = used_locals(body);
    // `tau` enters less the friction, which needs `qd`.
    let tau_less_friction = d.inputs.contains(&Input::Tau) && out.has_friction();
    let read_whole = tail.as_ref().map_or(&[][..], |t| t.whole);
    let whole = |input: Input| match input {
        // `analytic_jacobian_dot` hands the whole `q̇` to the facade.
        Input::Qd => matches!(d.shape, Shape::Analytic { dot: true }) || tau_less_friction,
        _ => read_whole.contains(&input),
    };
    let uses = |input: Input| {
        input_names(input, n)
            .iter()
            .any(|l| used.contains(l.as_str()))
    };
    let params = parameters(d, n, |input| whole(input) || uses(input));
    let prelude = (tau_less_friction && (uses(Input::Tau) || whole(Input::Tau)))
        .then(|| quote! { let tau = &(tau - Self::friction(qd)); });
    let mut unpack = Vec::new();
    for &input in d.inputs {
        if uses(input) {
            let param = format_ident!("{}", input.name());
            let pats = input_names(input, n).into_iter().map(|l| {
                if used.contains(l.as_str()) {
                    ident(&l)
                } else {
                    ident("_")
                }
            });
            unpack.push(quote! { let [#(#pats),*] = #param.data.0[0]; });
        }
    }
    let body = &crate::pairs::paired(body);
    let angles = body
        .lets
        .iter()
        .map(|l| match l {
            Let::SinCosArray { lanes, .. } => lanes.len(),
            _ => 0,
        })
        .max()
        .unwrap_or(0);
    let size = ops.mul + ops.add;
    let dispatched = (size >= DISPATCH_OPS
        || (size >= DISPATCH_TRIG_OPS && angles >= DISPATCH_ANGLES))
        && crate::fuse::has_products_in_sums(body);
    let body = &if dispatched {
        crate::fuse::fused(body)
    } else {
        body.clone()
    };
    let lets = match bodies {
        Some(bodies) => {
            let placeholder = bodies.placeholder(body.let_source());
            quote! { #placeholder }
        }
        None => body.let_tokens(),
    };
    let ret = return_type(d.shape, n);
    let value = match tail {
        Some(tail) => tail.tokens,
        None => assemble(d.shape, &body.outputs, n),
    };
    let name = format_ident!("{}", d.name);
    let statements = quote! {
        #prelude
        #(#unpack)*
        #lets
        #value
    };
    if !dispatched {
        let tokens = quote! {
            #[doc = #doc]
            #[inline]
            #[must_use]
            pub fn #name(#params) -> #ret {
                #statements
            }
        };
        return (tokens, ops);
    }
    let with = format_ident!("{}_with", d.name);
    let all_params = parameters(d, n, |_| true);
    let inputs = d
        .inputs
        .iter()
        .map(|input| format_ident!("{}", input.name()));
    let euler = matches!(d.shape, Shape::Analytic { .. }).then(|| quote! { ; euler });
    let nn = Literal::usize_unsuffixed(n);
    let tokens = quote! {
        #[doc = #doc]
        #[inline]
        #[must_use]
        pub fn #name(#all_params) -> #ret {
            ::symdyn::__dispatch!(#nn, #ty::#with(#(#inputs),* #euler) -> #ret)
        }
        #[inline(always)]
        fn #with<A: ::symdyn::simd::MulAdd>(#params) -> #ret {
            #statements
        }
    };
    (tokens, ops)
}

/// `τ_i += viscous_i · q̇_i + coulomb_i(sign q̇_i)` (the Robotics Toolbox's drive model).
fn add_friction(body: &mut Body, friction: &[Friction]) {
    for (i, (f, out)) in friction.iter().zip(body.outputs.iter_mut()).enumerate() {
        let qd = Code::Var(format!("qd{}", i + 1));
        let rigid = std::mem::replace(out, Code::Num(0.0));
        let mut terms = Vec::new();
        if rigid != Code::Num(0.0) {
            terms.push((false, rigid));
        }
        if f.viscous != 0.0 {
            terms.push((false, Code::Product(vec![Code::Num(f.viscous), qd.clone()])));
        }
        if f.coulomb != [0.0, 0.0] {
            terms.push((
                false,
                Code::Coulomb {
                    speed: format!("qd{}", i + 1),
                    pos: f.coulomb[0],
                    neg: f.coulomb[1],
                },
            ));
        }
        *out = match terms.len() {
            0 => Code::Num(0.0),
            1 => terms.remove(0).1,
            _ => Code::Sum(terms),
        };
    }
}

fn used_locals(body: &Body) -> BTreeSet<&str> {
    let mut used: BTreeSet<&str> = body.lets.iter().flat_map(Let::reads).collect();
    for o in &body.outputs {
        o.for_each_var(&mut |v| {
            used.insert(v);
        });
    }
    used
}

fn from_columns(columns: Vec<TokenStream>) -> TokenStream {
    quote! { ::symdyn::from_columns([#(#columns),*]) }
}

fn column(entries: &[Code]) -> TokenStream {
    let e = entries.iter().map(Code::tokens);
    quote! { [#(#e),*] }
}

fn matrix(entries: &[Code], rows: usize) -> TokenStream {
    from_columns(entries.chunks(rows).map(column).collect())
}

fn pose(entries: &[Code]) -> TokenStream {
    let cols: Vec<TokenStream> = (0..4)
        .map(|c| {
            let e = entries[3 * c..3 * c + 3].iter().map(Code::tokens);
            let last = if c == 3 { quote!(1.0) } else { quote!(0.0) };
            quote! { [#(#e,)* #last] }
        })
        .collect();
    from_columns(cols)
}

/// The final expression of a body.
fn assemble(shape: Shape, outputs: &[Code], n: usize) -> TokenStream {
    match shape {
        Shape::Scalar => outputs[0].tokens(),
        Shape::Vector => {
            let entries = column(outputs);
            quote! { ::symdyn::vector(#entries) }
        }
        Shape::Jacobian => matrix(outputs, 6),
        Shape::Square | Shape::Regressor => matrix(outputs, n),
        Shape::Squares(k) => {
            let ms = (0..k).map(|i| matrix(&outputs[i * n * n..(i + 1) * n * n], n));
            quote! { (#(#ms),*) }
        }
        Shape::Symmetric => {
            // Upper triangle row by row: index of (i, j), i ≤ j.
            let index = |i: usize, j: usize| i * n - i * (i + 1) / 2 + j;
            let cols = (0..n)
                .map(|j| {
                    let e: Vec<Code> = (0..n)
                        .map(|i| outputs[index(i.min(j), i.max(j))].clone())
                        .collect();
                    column(&e)
                })
                .collect();
            from_columns(cols)
        }
        Shape::Pose => pose(outputs),
        Shape::Frames => {
            let frames = (0..n).map(|i| pose(&outputs[12 * i..12 * (i + 1)]));
            quote! { [#(#frames),*] }
        }
        Shape::Analytic { dot } => {
            let r = matrix(&outputs[..9], 3);
            let j = matrix(&outputs[9..9 + 6 * n], 6);
            if dot {
                let jd = matrix(&outputs[9 + 6 * n..], 6);
                quote! {
                    let r = #r;
                    ::symdyn::analytic::analytic_jacobian_dot(&r, &#j, &#jd, qd, euler)
                }
            } else {
                quote! {
                    let r = #r;
                    ::symdyn::analytic::analytic_jacobian(&r, &#j, euler)
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use symdyn_model::symbolic::Algorithm;

    /// Two equal forms, each cheaper in a different entry: the emitted body
    /// takes each entry from its cheaper form, costs less than either form
    /// whole, and its note names both derivations.
    #[test]
    fn each_entry_comes_from_its_cheaper_form() {
        symdyn_expr::reset();
        let (q1, q2) = (Expr::sym("q1"), Expr::sym("q2"));
        let (a, b) = (q1 * q2 + q1, q2.cos() * q1);
        // The same values written the long way, one per form.
        let (cheap_a, cheap_b) = (a, b);
        let dear_a = q1 * (q2 * 3.0 + 1.0) - q1 * q2 * 2.0;
        let dear_b = (q1 + 1.0) * q2.cos() - q2.cos();
        assert!(dear_a != cheap_a && dear_b != cheap_b);
        let forms = vec![
            (Some(Algorithm::RneColumns), vec![cheap_a, dear_b]),
            (Some(Algorithm::Crba), vec![dear_a, cheap_b]),
        ];
        let gravity = FUNCTIONS.iter().find(|d| d.name == "gravity").unwrap();
        let names = vec!["g1".to_owned(), "g2".to_owned()];
        let (body, note, exprs) = cheapest(gravity, &forms, &names, 2).unwrap();
        assert_eq!(exprs, vec![cheap_a, cheap_b]);
        let whole = |k: usize| {
            lower(&forms[k].1, &names, &mut fresh_names(gravity, 2))
                .unwrap()
                .op_count()
                .cost()
        };
        assert!(body.op_count().cost() <= whole(0).min(whole(1)));
        let note = note.unwrap();
        assert!(
            note.contains(Algorithm::RneColumns.describe())
                && note.contains(Algorithm::Crba.describe()),
            "{note}"
        );
    }

    /// The staged shortcut (`STAGED_ESTIMATE`) assumes that scheduling a
    /// derivative form removes less than half of its DAG estimate: checked
    /// on every form of a straight-line arm (the Puma 560) and of a staged
    /// one (general6).
    #[test]
    fn scheduling_a_derivative_form_keeps_over_half_its_estimate() {
        for stem in ["puma560", "general6"] {
            let path = format!("{}/../robots/{stem}.toml", env!("CARGO_MANIFEST_DIR"));
            let text = std::fs::read_to_string(&path).unwrap();
            let spec = symdyn_model::toml_spec::from_str(&text).unwrap();
            let out = crate::derive::outputs(&spec, false, true).unwrap();
            for d in FUNCTIONS {
                let Content::Derivatives(source, _) = d.content else {
                    continue;
                };
                let source = source(&out);
                for (algorithm, form) in &source.forms {
                    let estimate = symdyn_expr::dag_cost(form);
                    let scheduled = lower(form, &source.names, &mut fresh_names(d, out.dof))
                        .unwrap()
                        .op_count()
                        .cost();
                    assert!(
                        2 * scheduled > estimate,
                        "{stem} {} {algorithm:?}: {estimate} estimated, {scheduled} scheduled",
                        d.name
                    );
                }
            }
        }
    }
}
