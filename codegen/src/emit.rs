//! Rust tokens of one robot: the inherent impl with every function and
//! constant, and the trait impls (through the facade's `__impl_traits!`,
//! which expands to nothing without `std`).

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use crate::Error;
use crate::code::{Body, Code, Ops, float, ident};
use crate::lower::lower;
use crate::names::{Names, element, entry};
use crate::outputs::{Friction, Mat, Outputs};
use symdyn_expr::Expr;

/// Which inputs a function takes.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Inputs {
    Qd,
    Q,
    QQd,
    QQdQdd,
}

/// How the outputs of a body become the return value.
enum Shape {
    Scalar,
    Vector(usize),
    /// Column-major entries.
    Matrix(usize, usize),
    /// Upper-triangle entries `(i ≤ j)`, row by row, mirrored.
    Symmetric(usize),
    /// One 4×4 pose (bottom row `[0, 0, 0, 1]`), 12 entries (column-major, rows 0..3).
    Pose,
    /// `n` 4×4 matrices whose bottom rows are `[0, 0, 0, 1]`, 12 entries each (column-major, rows 0..3).
    Frames(usize),
    /// The rotation (9, column-major) then `J` (6N) [then `J̇` (6N)]: the analytical Jacobian (dot).
    Analytic {
        dot: bool,
    },
}

struct Function {
    name: &'static str,
    doc: String,
    inputs: Inputs,
    outputs: Vec<Expr>,
    /// Other expressions of the same outputs; the cheapest schedule is emitted.
    alternatives: Vec<Vec<Expr>>,
    names: Vec<String>,
    shape: Shape,
    /// Friction added to the outputs (inverse dynamics only).
    friction: Option<Vec<Friction>>,
}

/// A generated function's name and operation count.
pub type FunctionOps = (&'static str, Ops);

/// The generated items of one robot (`type_name` is the type the impls are for).
pub fn robot(type_name: &str, out: &Outputs) -> Result<(TokenStream, Vec<FunctionOps>), Error> {
    let n = out.dof;
    let ty = format_ident!("{}", type_name);
    let mut items = Vec::new();
    let mut op_consts = Vec::new();
    let mut emitted = Vec::new();
    for f in functions(out) {
        let (tokens, ops) = function(&f, n)?;
        emitted.push((f.name, tokens, ops));
    }
    let (tokens, ops) = friction_function(&out.friction);
    emitted.insert(10, ("friction", tokens, ops));
    let counts = emitted.iter().map(|(name, _, ops)| (*name, *ops)).collect();
    for (fname, tokens, ops) in emitted {
        items.push(tokens);
        let name = format_ident!("{}_OPS", fname.to_uppercase());
        let doc = format!(
            " Operations of [`Self::{fname}`], counted on the emitted code: {}.",
            display(ops)
        );
        let value = ops.tokens();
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
    let header = quote! {
        /// Number of joints (degrees of freedom).
        pub const DOF: usize = #nn;
        /// Joint names, base to tip.
        pub const JOINT_NAMES: [&'static str; #nn] = [#(#names),*];
        /// Joint kinds, base to tip.
        pub const JOINT_KINDS: [::symdyn::JointKind; #nn] = [#(#kinds),*];
    };
    let (regressor_consts, p) = match &out.regressor {
        Some(_) => {
            let p = out.parameters.len();
            let pp = Literal::usize_unsuffixed(p);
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
    let traits = match p {
        Some(p) => quote! { ::symdyn::__impl_traits!(#ty, #nn, #p); },
        None => quote! { ::symdyn::__impl_traits!(#ty, #nn); },
    };
    let tokens = quote! {
        #[automatically_derived]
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

const FRAME_NOTE: &str = "Frames: world (the base transform applied) to the frame in question; \
    homogeneous 4×4, rotation then translation.";

fn functions(out: &Outputs) -> Vec<Function> {
    let n = out.dof;
    let mat_names = |prefix: &str, m: &Mat| -> Vec<String> {
        (0..m.cols)
            .flat_map(|c| (0..m.rows).map(move |r| (r, c)))
            .map(|(r, c)| entry(prefix, r, c))
            .collect()
    };
    let upper = |m: &Mat| -> Vec<Expr> {
        (0..n)
            .flat_map(|i| (i..n).map(move |j| (i, j)))
            .map(|(i, j)| m.get(i, j))
            .collect()
    };
    let upper_names = |prefix: &str| -> Vec<String> {
        (0..n)
            .flat_map(|i| (i..n).map(move |j| (i, j)))
            .map(|(i, j)| entry(prefix, i, j))
            .collect()
    };
    let vec_names =
        |prefix: &str, k: usize| -> Vec<String> { (0..k).map(|i| element(prefix, i)).collect() };
    let pose = |m: &Mat| -> Vec<Expr> {
        (0..4)
            .flat_map(|c| (0..3).map(move |r| (r, c)))
            .map(|(r, c)| m.get(r, c))
            .collect()
    };
    let pose_names = |prefix: &str| -> Vec<String> {
        (0..4)
            .flat_map(|c| (0..3).map(move |r| (r, c)))
            .map(|(r, c)| entry(prefix, r, c))
            .collect()
    };
    let rotation = |m: &Mat| -> Vec<Expr> {
        (0..3)
            .flat_map(|c| (0..3).map(move |r| (r, c)))
            .map(|(r, c)| m.get(r, c))
            .collect()
    };
    let rotation_names: Vec<String> = (0..3)
        .flat_map(|c| (0..3).map(move |r| (r, c)))
        .map(|(r, c)| entry("r", r, c))
        .collect();

    let analytic_dot = |jd: &Mat| -> Vec<Expr> {
        rotation(&out.fkine)
            .into_iter()
            .chain(out.jacobian.data.iter().copied())
            .chain(jd.data.iter().copied())
            .collect()
    };
    let mut fs = vec![
        Function {
            name: "fkine",
            doc: format!("Forward kinematics `T_E^W(q)`: the end-effector pose in the world frame (tool transform included). {FRAME_NOTE}"),
            inputs: Inputs::Q,
            outputs: pose(&out.fkine),
            names: pose_names("t"),
            shape: Shape::Pose,
            friction: None,
            alternatives: Vec::new(),
        },
        Function {
            name: "frames",
            doc: format!("Every link frame `T_i^W(q)`, `i = 1..N` (element `i - 1`), in the world frame; the tool transform is not applied. {FRAME_NOTE}"),
            inputs: Inputs::Q,
            outputs: out.frames.iter().flat_map(pose).collect(),
            names: (0..n).flat_map(|i| pose_names(&format!("f{}_", i + 1))).collect(),
            shape: Shape::Frames(n),
            friction: None,
            alternatives: Vec::new(),
        },
        Function {
            name: "jacobian",
            doc: "Geometric Jacobian `J(q)` of the end effector in the world frame, rows `[v; ω]` (linear velocity of the end-effector origin, then angular velocity): `[v; ω] = J q̇`.".into(),
            inputs: Inputs::Q,
            outputs: out.jacobian.data.clone(),
            names: mat_names("j", &out.jacobian),
            shape: Shape::Matrix(6, n),
            friction: None,
            alternatives: Vec::new(),
        },
        Function {
            name: "jacobian_dot",
            doc: "Time derivative `J̇(q, q̇)` of the geometric Jacobian (world frame, rows `[v; ω]`): the end-effector acceleration is `J q̈ + J̇ q̇`.".into(),
            inputs: Inputs::QQd,
            outputs: out.jacobian_dot[0].data.clone(),
            alternatives: out.jacobian_dot[1..].iter().map(|m| m.data.clone()).collect(),
            names: mat_names("jd", &out.jacobian_dot[0]),
            shape: Shape::Matrix(6, n),
            friction: None,
        },
        Function {
            name: "analytic_jacobian",
            doc: "Analytical Jacobian `J_A(q) = diag(I, T(φ)⁻¹) J(q)` for the Euler angles `φ` of the end-effector rotation (world frame, rows `[ṗ; φ̇]`), or the representation singularity. `T(φ)⁻¹` is applied by `symdyn::analytic` from the rotation's entries (no trigonometry; one square root, two divisions), which `ANALYTIC_JACOBIAN_OPS` does not count.".into(),
            inputs: Inputs::Q,
            outputs: rotation(&out.fkine).into_iter().chain(out.jacobian.data.iter().copied()).collect(),
            names: rotation_names.iter().cloned().chain(mat_names("j", &out.jacobian)).collect(),
            shape: Shape::Analytic { dot: false },
            friction: None,
            alternatives: Vec::new(),
        },
        Function {
            name: "analytic_jacobian_dot",
            doc: "Time derivative `J̇_A(q, q̇)` of the analytical Jacobian (operational-space inverse dynamics needs `J̇_A q̇`), or the representation singularity. The `T(φ)⁻¹` terms are applied by `symdyn::analytic` (not counted in `ANALYTIC_JACOBIAN_DOT_OPS`).".into(),
            inputs: Inputs::QQd,
            outputs: analytic_dot(&out.jacobian_dot[0]),
            alternatives: out.jacobian_dot[1..].iter().map(analytic_dot).collect(),
            names: rotation_names
                .iter()
                .cloned()
                .chain(mat_names("j", &out.jacobian))
                .chain(mat_names("jd", &out.jacobian_dot[0]))
                .collect(),
            shape: Shape::Analytic { dot: true },
            friction: None,
        },
        Function {
            name: "mass_matrix",
            doc: "Joint-space inertia matrix `B(q)` (symmetric positive definite; drive armature on the diagonal): `T = ½ q̇ᵀ B q̇`. Each symmetric pair is computed once.".into(),
            inputs: Inputs::Q,
            outputs: upper(&out.mass_matrix[0]),
            alternatives: out.mass_matrix[1..].iter().map(upper).collect(),
            names: upper_names("b"),
            shape: Shape::Symmetric(n),
            friction: None,
        },
        Function {
            name: "mass_matrix_dot",
            doc: "Time derivative `Ḃ(q, q̇)` of the inertia matrix (symmetric; `Ḃ − 2C` is skew-symmetric).".into(),
            inputs: Inputs::QQd,
            outputs: upper(&out.mass_matrix_dot[0]),
            alternatives: out.mass_matrix_dot[1..].iter().map(upper).collect(),
            names: upper_names("bd"),
            shape: Shape::Symmetric(n),
            friction: None,
        },
        Function {
            name: "coriolis",
            doc: "Coriolis and centrifugal matrix `C(q, q̇)` from the Christoffel symbols `c_ijk = ½(∂b_ij/∂q_k + ∂b_ik/∂q_j − ∂b_jk/∂q_i)`, `C_ij = Σ_k c_ijk q̇_k`, so `Ḃ − 2C` is skew-symmetric.".into(),
            inputs: Inputs::QQd,
            outputs: out.coriolis[0].data.clone(),
            alternatives: out.coriolis[1..].iter().map(|m| m.data.clone()).collect(),
            names: mat_names("c", &out.coriolis[0]),
            shape: Shape::Matrix(n, n),
            friction: None,
        },
        Function {
            name: "gravity",
            doc: "Gravity torques `g(q) = ∂U/∂q` (the robot's gravity vector in the world frame).".into(),
            inputs: Inputs::Q,
            outputs: out.gravity.clone(),
            names: vec_names("g", n),
            shape: Shape::Vector(n),
            friction: None,
            alternatives: Vec::new(),
        },
        Function {
            name: "inverse_dynamics",
            doc: "Inverse dynamics `τ = B(q) q̈ + C(q, q̇) q̇ + g(q) (+ friction)` from the symbolic recursive Newton–Euler algorithm (linear in the number of joints; drive armature and friction included).".into(),
            inputs: Inputs::QQdQdd,
            outputs: out.inverse_dynamics.clone(),
            names: vec_names("tau", n),
            shape: Shape::Vector(n),
            friction: Some(out.friction.clone()),
            alternatives: Vec::new(),
        },
        Function {
            name: "kinetic_energy",
            doc: "Kinetic energy `T(q, q̇) = ½ q̇ᵀ B(q) q̇`.".into(),
            inputs: Inputs::QQd,
            outputs: vec![out.kinetic_energy],
            names: vec!["kinetic".into()],
            shape: Shape::Scalar,
            friction: None,
            alternatives: Vec::new(),
        },
        Function {
            name: "potential_energy",
            doc: "Gravitational potential energy `U(q) = −Σ m_i g₀ᵀ p_Ci` (zero at the world origin).".into(),
            inputs: Inputs::Q,
            outputs: vec![out.potential_energy],
            names: vec!["potential".into()],
            shape: Shape::Scalar,
            friction: None,
            alternatives: Vec::new(),
        },
    ];
    if let Some(y) = &out.regressor {
        fs.push(Function {
            name: "regressor",
            doc: "Dynamic regressor `Y(q, q̇, q̈)`: `τ = Y π` with [`Self::PARAMETERS`] (friction excluded), N × 10N.".into(),
            inputs: Inputs::QQdQdd,
            outputs: y.data.clone(),
            names: mat_names("y", y),
            shape: Shape::Matrix(n, 10 * n),
            friction: None,
            alternatives: Vec::new(),
        });
    }
    fs
}

fn input_names(kind: &str, n: usize) -> Vec<String> {
    (0..n).map(|i| format!("{kind}{}", i + 1)).collect()
}

/// Largest robot whose outputs are also tried simplified.
const SIMPLIFY_MAX_DOF: usize = 3;

/// One function and its op count.
fn function(f: &Function, n: usize) -> Result<(TokenStream, Ops), Error> {
    let mut names =
        Names::with_inputs(input_kinds(f.inputs).iter().flat_map(|k| input_names(k, n)));
    let mut body = lower(&f.outputs, &f.names, &mut names)?;
    // Small robots: the simplifier's expanded, trig-collected form (s² + c² = 1)
    // is often cheaper; it expands products of sums, so it is not tried on
    // large graphs.
    let simplified: Vec<Vec<Expr>> = if n <= SIMPLIFY_MAX_DOF {
        vec![f.outputs.iter().map(|e| e.simplify()).collect()]
    } else {
        Vec::new()
    };
    for alternative in f.alternatives.iter().chain(&simplified) {
        let mut alt_names =
            Names::with_inputs(input_kinds(f.inputs).iter().flat_map(|k| input_names(k, n)));
        let candidate = lower(alternative, &f.names, &mut alt_names)?;
        let cost = |b: &Body| {
            let o = b.op_count();
            o.mul + o.add + o.div
        };
        if cost(&candidate) < cost(&body) {
            body = candidate;
        }
    }
    if let Some(friction) = &f.friction {
        add_friction(&mut body, friction);
    }
    Ok(finish(f.name, &f.doc, f.inputs, &body, &f.shape, n))
}

fn input_kinds(inputs: Inputs) -> &'static [&'static str] {
    match inputs {
        Inputs::Qd => &["qd"],
        Inputs::Q => &["q"],
        Inputs::QQd => &["q", "qd"],
        Inputs::QQdQdd => &["q", "qd", "qdd"],
    }
}

/// The drive friction `τ_f(q̇)`, straight from the spec's numbers.
fn friction_function(friction: &[Friction]) -> (TokenStream, Ops) {
    let n = friction.len();
    let mut body = Body {
        lets: Vec::new(),
        outputs: vec![Code::Num(0.0); n],
    };
    add_friction(&mut body, friction);
    let doc = "Drive friction `τ_f(q̇) = F_v q̇ + τ_c(sign q̇)` (viscous, then Coulomb `τ_c⁺` for `q̇ > 0`, `τ_c⁻` for `q̇ < 0`, 0 at rest), included in [`Self::inverse_dynamics`]; zero for joints without drive parameters.";
    finish("friction", doc, Inputs::Qd, &body, &Shape::Vector(n), n)
}

/// The function item of a body.
fn finish(
    name: &str,
    doc: &str,
    inputs: Inputs,
    body: &Body,
    shape: &Shape,
    n: usize,
) -> (TokenStream, Ops) {
    let doc = format!(" {doc}");
    let ops = body.op_count();
    let nn = Literal::usize_unsuffixed(n);
    let vector = quote!(::symdyn::nalgebra::SVector<f64, #nn>);
    // Parameters, and the destructuring of the inputs the body uses.
    let used = used_locals(body);
    let mut params = Vec::new();
    let mut unpack = Vec::new();
    for kind in input_kinds(inputs) {
        let locals = input_names(kind, n);
        // `analytic_jacobian_dot` hands the whole `q̇` to the facade.
        let whole = *kind == "qd" && matches!(shape, Shape::Analytic { dot: true });
        let any = whole || locals.iter().any(|l| used.contains(l));
        let param = if any {
            format_ident!("{kind}")
        } else {
            format_ident!("_{kind}")
        };
        params.push(quote! { #param: &#vector });
        if locals.iter().any(|l| used.contains(l)) {
            let pats = locals.iter().map(|l| {
                if used.contains(l) {
                    ident(l)
                } else {
                    ident("_")
                }
            });
            unpack.push(quote! { let [#(#pats),*] = #param.data.0[0]; });
        }
    }
    let lets = body.let_tokens();
    let (ret, value) = assemble(shape, &body.outputs, n);
    let euler =
        matches!(shape, Shape::Analytic { .. }).then(|| quote! { , euler: ::symdyn::Euler });
    let name = format_ident!("{}", name);
    let tokens = quote! {
        #[doc = #doc]
        #[inline]
        #[must_use]
        pub fn #name(#(#params),* #euler) -> #ret {
            #(#unpack)*
            #lets
            #value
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

fn used_locals(body: &Body) -> std::collections::BTreeSet<String> {
    let mut used = std::collections::BTreeSet::new();
    fn walk(c: &Code, used: &mut std::collections::BTreeSet<String>) {
        match c {
            Code::Num(_) => {}
            Code::Coulomb { speed: v, .. } | Code::Var(v) => {
                used.insert(v.clone());
            }
            Code::Sum(ts) => ts.iter().for_each(|t| walk(&t.1, used)),
            Code::Product(fs) => fs.iter().for_each(|f| walk(f, used)),
            Code::Div(a, b) | Code::Atan2(a, b) => {
                walk(a, used);
                walk(b, used);
            }
            Code::Neg(a) | Code::Sqrt(a) | Code::Sin(a) | Code::Cos(a) | Code::Abs(a) => {
                walk(a, used)
            }
        }
    }
    for l in &body.lets {
        match l {
            crate::code::Let::Value(_, c) | crate::code::Let::SinCos(_, _, c) => walk(c, &mut used),
        }
    }
    for o in &body.outputs {
        walk(o, &mut used);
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

/// The return type and the final expression of a body.
fn assemble(shape: &Shape, outputs: &[Code], n: usize) -> (TokenStream, TokenStream) {
    let lit = |k: usize| Literal::usize_unsuffixed(k);
    let smatrix = |r: usize, c: usize| {
        let (r, c) = (lit(r), lit(c));
        quote!(::symdyn::nalgebra::SMatrix<f64, #r, #c>)
    };
    let from = |_: usize, _: usize, cols: Vec<TokenStream>| from_columns(cols);
    match shape {
        Shape::Scalar => (quote!(f64), outputs[0].tokens()),
        Shape::Vector(k) => {
            let kl = lit(*k);
            let entries = column(outputs);
            (
                quote!(::symdyn::nalgebra::SVector<f64, #kl>),
                quote! { ::symdyn::vector(#entries) },
            )
        }
        Shape::Matrix(r, c) => {
            let cols = (0..*c)
                .map(|j| column(&outputs[j * r..(j + 1) * r]))
                .collect();
            (smatrix(*r, *c), from(*r, *c, cols))
        }
        Shape::Symmetric(k) => {
            // Upper triangle row by row: index of (i, j), i ≤ j.
            let index = |i: usize, j: usize| i * k - i * (i + 1) / 2 + j;
            let cols = (0..*k)
                .map(|j| {
                    let e: Vec<Code> = (0..*k)
                        .map(|i| outputs[index(i.min(j), i.max(j))].clone())
                        .collect();
                    column(&e)
                })
                .collect();
            (smatrix(*k, *k), from(*k, *k, cols))
        }
        Shape::Pose => (quote!(::symdyn::nalgebra::Matrix4<f64>), pose(outputs)),
        Shape::Frames(k) => {
            let frames = (0..*k).map(|i| pose(&outputs[12 * i..12 * (i + 1)]));
            let kl = lit(*k);
            (
                quote!([::symdyn::nalgebra::Matrix4<f64>; #kl]),
                quote! { [#(#frames),*] },
            )
        }
        Shape::Analytic { dot } => {
            let r = {
                let cols = (0..3).map(|j| column(&outputs[3 * j..3 * j + 3])).collect();
                from_columns(cols)
            };
            let jac = |offset: usize| {
                let cols = (0..n)
                    .map(|j| column(&outputs[offset + 6 * j..offset + 6 * (j + 1)]))
                    .collect();
                from(6, n, cols)
            };
            let j = jac(9);
            let ret = smatrix(6, n);
            let ret = quote!(::core::result::Result<#ret, ::symdyn::Singularity>);
            if *dot {
                let jd = jac(9 + 6 * n);
                (
                    ret,
                    quote! {
                        let r = #r;
                        ::symdyn::analytic::analytic_jacobian_dot(&r, &#j, &#jd, qd, euler)
                    },
                )
            } else {
                (
                    ret,
                    quote! {
                        let r = #r;
                        ::symdyn::analytic::analytic_jacobian(&r, &#j, euler)
                    },
                )
            }
        }
    }
}
