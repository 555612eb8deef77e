//! The generated functions as a table: name, documentation, inputs, the
//! shape of the return value and where its expressions come from. Emission
//! (`emit.rs`) and the fallback stub (`fallback.rs`) both read it, so the
//! stub's signatures are the emitted ones.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};
use symdyn_expr::Expr;

use crate::names::{element, entry};
use crate::outputs::{Algorithm, Mat, Outputs};

/// One argument of a generated function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Input {
    /// Joint positions `q`.
    Q,
    /// Joint velocities `qd`.
    Qd,
    /// Joint accelerations `qdd`.
    Qdd,
    /// Joint torques `tau`.
    Tau,
}

impl Input {
    /// The parameter's name, also the prefix of its entries' locals (`q1`).
    pub fn name(self) -> &'static str {
        match self {
            Input::Q => "q",
            Input::Qd => "qd",
            Input::Qdd => "qdd",
            Input::Tau => "tau",
        }
    }
}

/// How the outputs of a body become the return value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// One `f64`.
    Scalar,
    /// `SVector<f64, N>`.
    Vector,
    /// `SMatrix<f64, 6, N>`, column-major entries.
    Jacobian,
    /// `SMatrix<f64, N, N>`, column-major entries.
    Square,
    /// `SMatrix<f64, N, N>` from its upper-triangle entries `(i ≤ j)`, row by row, mirrored.
    Symmetric,
    /// One 4×4 pose (bottom row `[0, 0, 0, 1]`), 12 entries (column-major, rows 0..3).
    Pose,
    /// `N` poses, 12 entries each.
    Frames,
    /// The rotation (9, column-major) then `J` (6N) [then `J̇` (6N)]: the
    /// analytical Jacobian (dot), `Result<SMatrix<f64, 6, N>, Singularity>`.
    Analytic {
        /// `J̇_A` rather than `J_A`.
        dot: bool,
    },
    /// `SMatrix<f64, N, 10N>`, column-major entries.
    Regressor,
    /// `k` square matrices `(SMatrix<f64, N, N>, …)`, column-major one after another.
    Squares(usize),
}

/// Which option keeps a function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    /// Always emitted.
    Always,
    /// With the regressor.
    Regressor,
    /// With the derivatives of the dynamics.
    Derivatives,
}

/// What a function's body is made of.
#[derive(Clone, Copy)]
pub enum Content {
    /// Expressions of the derivation.
    Exprs(fn(&Outputs) -> Source),
    /// The derivatives of the dynamics: expressions of the derivation, and
    /// the staged form a large arm's function takes instead.
    Derivatives(fn(&Outputs) -> Source, fn(&Outputs) -> Staged),
    /// The drive friction, straight from the spec's numbers.
    Friction,
}

/// The expressions of one function: equal forms (each named by its
/// derivation when there is a choice), and the names of the outputs.
pub struct Source {
    /// Forms of the same outputs; the cheapest schedule, entry by entry, is emitted.
    pub forms: Vec<(Option<Algorithm>, Vec<Expr>)>,
    /// One name per output (for the `let` that computes it).
    pub names: Vec<String>,
    /// Add the drive friction to the outputs (inverse dynamics).
    pub add_friction: bool,
}

/// The derivatives' staged form: the analytical recursion's per-joint
/// vectors as straight-line code, the rest at run time
/// (`symdyn_core::rnea_derivatives`).
pub struct Staged {
    /// The `symdyn_core::rnea_derivatives::Stage` entries, in `Stage::entries` order.
    pub stage: Vec<Expr>,
    /// What the run time makes of them.
    pub kind: StagedKind,
}

/// The run-time half of a staged function.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StagedKind {
    /// `(∂τ/∂q, ∂τ/∂q̇)` by `assemble`, from the stage at the given `q̈`.
    Tau,
    /// `(∂q̈/∂q, ∂q̈/∂q̇, B⁻¹)` by `forward_dynamics_derivatives`, from the stage at `q̈ = 0`.
    ForwardDynamics,
}

/// One generated function.
pub struct Descriptor {
    /// Its name.
    pub name: &'static str,
    /// Its documentation (the emitted form's derivation is appended).
    pub doc: &'static str,
    /// Its parameters, in order (an analytic Jacobian also takes `euler`).
    pub inputs: &'static [Input],
    /// Its return value.
    pub shape: Shape,
    /// When it is emitted.
    pub group: Group,
    /// Its body.
    pub content: Content,
}

use Input::{Q, Qd, Qdd, Tau};

/// Every generated function, in emission order.
pub const FUNCTIONS: &[Descriptor] = &[
    Descriptor {
        name: "fkine",
        doc: "Forward kinematics `T_E^W(q)`: the end-effector pose in the world frame (tool transform included). Frames: world (the base transform applied) to the frame in question; homogeneous 4×4, rotation then translation.",
        inputs: &[Q],
        shape: Shape::Pose,
        group: Group::Always,
        content: Content::Exprs(|o| forms(&o.fkine_forms, pose, pose_names("t"))),
    },
    Descriptor {
        name: "frames",
        doc: "Every link frame `T_i^W(q)`, `i = 1..N` (element `i - 1`), in the world frame; the tool transform is not applied. Frames: world (the base transform applied) to the frame in question; homogeneous 4×4, rotation then translation.",
        inputs: &[Q],
        shape: Shape::Frames,
        group: Group::Always,
        content: Content::Exprs(|o| {
            single(
                o.frames.iter().flat_map(pose).collect(),
                (0..o.dof)
                    .flat_map(|i| pose_names(&format!("f{}_", i + 1)))
                    .collect(),
            )
        }),
    },
    Descriptor {
        name: "jacobian",
        doc: "Geometric Jacobian `J(q)` of the end effector in the world frame, rows `[v; ω]` (linear velocity of the end-effector origin, then angular velocity): `[v; ω] = J q̇`.",
        inputs: &[Q],
        shape: Shape::Jacobian,
        group: Group::Always,
        content: Content::Exprs(|o| single(o.jacobian.data.clone(), mat_names("j", &o.jacobian))),
    },
    Descriptor {
        name: "jacobian_dot",
        doc: "Time derivative `J̇(q, q̇)` of the geometric Jacobian (world frame, rows `[v; ω]`): the end-effector acceleration is `J q̈ + J̇ q̇`.",
        inputs: &[Q, Qd],
        shape: Shape::Jacobian,
        group: Group::Always,
        content: Content::Exprs(|o| {
            forms(
                &o.jacobian_dot,
                |m| m.data.clone(),
                mat_names("jd", &o.jacobian_dot[0].1),
            )
        }),
    },
    Descriptor {
        name: "analytic_jacobian",
        doc: "Analytical Jacobian `J_A(q) = diag(I, T(φ)⁻¹) J(q)` for the Euler angles `φ` of the end-effector rotation (world frame, rows `[ṗ; φ̇]`), or the representation singularity. `T(φ)⁻¹` is applied by `symdyn::analytic` from the rotation's entries (no trigonometry; one square root, two divisions), which `ANALYTIC_JACOBIAN_OPS` does not count.",
        inputs: &[Q],
        shape: Shape::Analytic { dot: false },
        group: Group::Always,
        content: Content::Exprs(|o| {
            single(
                rotation(&o.fkine)
                    .into_iter()
                    .chain(o.jacobian.data.iter().copied())
                    .collect(),
                rotation_names()
                    .into_iter()
                    .chain(mat_names("j", &o.jacobian))
                    .collect(),
            )
        }),
    },
    Descriptor {
        name: "analytic_jacobian_dot",
        doc: "Time derivative `J̇_A(q, q̇)` of the analytical Jacobian (operational-space inverse dynamics needs `J̇_A q̇`), or the representation singularity. The `T(φ)⁻¹` terms are applied by `symdyn::analytic` (not counted in `ANALYTIC_JACOBIAN_DOT_OPS`).",
        inputs: &[Q, Qd],
        shape: Shape::Analytic { dot: true },
        group: Group::Always,
        content: Content::Exprs(|o| {
            let entries = |jd: &Mat| -> Vec<Expr> {
                rotation(&o.fkine)
                    .into_iter()
                    .chain(o.jacobian.data.iter().copied())
                    .chain(jd.data.iter().copied())
                    .collect()
            };
            let names = rotation_names()
                .into_iter()
                .chain(mat_names("j", &o.jacobian))
                .chain(mat_names("jd", &o.jacobian))
                .collect();
            forms(&o.jacobian_dot, entries, names)
        }),
    },
    Descriptor {
        name: "mass_matrix",
        doc: "Joint-space inertia matrix `B(q)` (symmetric positive definite; drive armature on the diagonal): `T = ½ q̇ᵀ B q̇`. Each symmetric pair is computed once.",
        inputs: &[Q],
        shape: Shape::Symmetric,
        group: Group::Always,
        content: Content::Exprs(|o| {
            forms(&o.mass_matrix, |m| upper(o.dof, m), upper_names("b", o.dof))
        }),
    },
    Descriptor {
        name: "mass_matrix_dot",
        doc: "Time derivative `Ḃ(q, q̇)` of the inertia matrix (symmetric; `Ḃ − 2C` is skew-symmetric).",
        inputs: &[Q, Qd],
        shape: Shape::Symmetric,
        group: Group::Always,
        content: Content::Exprs(|o| {
            forms(
                &o.mass_matrix_dot,
                |m| upper(o.dof, m),
                upper_names("bd", o.dof),
            )
        }),
    },
    Descriptor {
        name: "coriolis",
        doc: "Coriolis and centrifugal matrix `C(q, q̇)` of the Christoffel symbols `c_ijk = ½(∂b_ij/∂q_k + ∂b_ik/∂q_j − ∂b_jk/∂q_i)`, `C_ij = Σ_k c_ijk q̇_k`, so `Ḃ − 2C` is skew-symmetric.",
        inputs: &[Q, Qd],
        shape: Shape::Square,
        group: Group::Always,
        content: Content::Exprs(|o| {
            forms(
                &o.coriolis,
                |m| m.data.clone(),
                mat_names("c", &o.coriolis[0].1),
            )
        }),
    },
    Descriptor {
        name: "coriolis_torque",
        doc: "Coriolis and centrifugal torques `C(q, q̇) q̇` from the Newton–Euler recursion `RNE(q, q̇, 0)` without gravity or friction (cheaper than forming `C`).",
        inputs: &[Q, Qd],
        shape: Shape::Vector,
        group: Group::Always,
        content: Content::Exprs(|o| single(o.coriolis_torque.clone(), vec_names("h", o.dof))),
    },
    Descriptor {
        name: "gravity",
        doc: "Gravity torques `g(q) = ∂U/∂q` (the robot's gravity vector in the world frame), from the mass and first moment of each joint's subtree: `g_i = uᵢᵀ (h^C_i × a_i)`, `a_i = −g` in joint `i`'s axes.",
        inputs: &[Q],
        shape: Shape::Vector,
        group: Group::Always,
        content: Content::Exprs(|o| single(o.gravity.clone(), vec_names("g", o.dof))),
    },
    Descriptor {
        name: "friction",
        doc: "Drive friction `τ_f(q̇) = F_v q̇ + τ_c(sign q̇)` (viscous, then Coulomb `τ_c⁺` for `q̇ > 0`, `τ_c⁻` for `q̇ < 0`, 0 at rest), included in [`Self::inverse_dynamics`]; zero for joints without drive parameters.",
        inputs: &[Qd],
        shape: Shape::Vector,
        group: Group::Always,
        content: Content::Friction,
    },
    Descriptor {
        name: "inverse_dynamics",
        doc: "Inverse dynamics `τ = B(q) q̈ + C(q, q̇) q̇ + g(q) (+ friction)` from the symbolic recursive Newton–Euler algorithm (linear in the number of joints; drive armature and friction included).",
        inputs: &[Q, Qd, Qdd],
        shape: Shape::Vector,
        group: Group::Always,
        content: Content::Exprs(|o| Source {
            add_friction: true,
            ..single(o.inverse_dynamics.clone(), vec_names("tau", o.dof))
        }),
    },
    Descriptor {
        name: "kinetic_energy",
        doc: "Kinetic energy `T(q, q̇) = ½ q̇ᵀ B(q) q̇`.",
        inputs: &[Q, Qd],
        shape: Shape::Scalar,
        group: Group::Always,
        content: Content::Exprs(|o| Source {
            forms: o
                .kinetic_energy
                .iter()
                .map(|(a, t)| (Some(*a), vec![*t]))
                .collect(),
            names: vec!["kinetic".into()],
            add_friction: false,
        }),
    },
    Descriptor {
        name: "potential_energy",
        doc: "Gravitational potential energy `U(q) = −Σ m_i g₀ᵀ p_Ci` (zero at the world origin).",
        inputs: &[Q],
        shape: Shape::Scalar,
        group: Group::Always,
        content: Content::Exprs(|o| single(vec![o.potential_energy], vec!["potential".into()])),
    },
    Descriptor {
        name: "forward_dynamics",
        doc: "Forward dynamics: the `q̈` with `inverse_dynamics(q, q̇, q̈) = τ` (friction included exactly as there), `q̈ = B⁻¹ (τ − τ_f − C q̇ − g)` by an unrolled LDLᵀ factorisation of `B`, tip joint first (no pivoting: `B` is positive definite), with `C q̇ + g` from one Newton–Euler pass; straight-line and allocation-free.",
        inputs: &[Q, Qd, Tau],
        shape: Shape::Vector,
        group: Group::Always,
        content: Content::Exprs(|o| single(o.forward_dynamics.clone(), vec_names("qdd", o.dof))),
    },
    Descriptor {
        name: "mass_matrix_inverse",
        doc: "Inverse inertia matrix `B⁻¹(q) = L⁻ᵀ D⁻¹ L⁻¹` from the unrolled LDLᵀ factorisation of `B`, tip joint first (symmetric; each pair computed once).",
        inputs: &[Q],
        shape: Shape::Symmetric,
        group: Group::Always,
        content: Content::Exprs(|o| {
            single(
                upper(o.dof, &o.mass_matrix_inverse),
                upper_names("bi", o.dof),
            )
        }),
    },
    Descriptor {
        name: "inverse_dynamics_derivatives",
        doc: "Partial derivatives `(∂τ/∂q, ∂τ/∂q̇)` of [`Self::inverse_dynamics`] (`∂τ/∂q̈ = B`), both scheduled together so shared terms are computed once; viscous friction on the diagonal of `∂τ/∂q̇` (Coulomb friction is constant in `q̇` away from rest).",
        inputs: &[Q, Qd, Qdd],
        shape: Shape::Squares(2),
        group: Group::Derivatives,
        content: Content::Derivatives(
            |o| {
                let d = derivatives(o);
                let [dq, dqd] = &d.tau[0].1;
                Source {
                    forms: d
                        .tau
                        .iter()
                        .map(|(a, pair)| (Some(*a), concat(&pair.iter().collect::<Vec<_>>())))
                        .collect(),
                    names: [mat_names("dq", dq), mat_names("dqd", dqd)].concat(),
                    add_friction: false,
                }
            },
            |o| Staged {
                stage: derivatives(o).tau_stage.clone(),
                kind: StagedKind::Tau,
            },
        ),
    },
    Descriptor {
        name: "forward_dynamics_derivatives",
        doc: "Partial derivatives `(∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ = B⁻¹)` of [`Self::forward_dynamics`]: `∂q̈/∂x = −B⁻¹ ∂τ/∂x` at `q̈ = FD(q, q̇, τ)` (differentiating `B q̈ + C q̇ + g + τ_f = τ`), the forward dynamics, `B⁻¹` and `∂τ` in one schedule.",
        inputs: &[Q, Qd, Tau],
        shape: Shape::Squares(3),
        group: Group::Derivatives,
        content: Content::Derivatives(
            |o| {
                let d = derivatives(o);
                let inverse = &o.mass_matrix_inverse;
                let [dq, dqd] = &d.qdd[0].1;
                Source {
                    forms: d
                        .qdd
                        .iter()
                        .map(|(a, [dq, dqd])| (Some(*a), concat(&[dq, dqd, inverse])))
                        .collect(),
                    names: [
                        mat_names("dq", dq),
                        mat_names("dqd", dqd),
                        mat_names("bi", inverse),
                    ]
                    .concat(),
                    add_friction: false,
                }
            },
            |o| Staged {
                stage: derivatives(o).qdd_stage.clone(),
                kind: StagedKind::ForwardDynamics,
            },
        ),
    },
    Descriptor {
        name: "regressor",
        doc: "Dynamic regressor `Y(q, q̇, q̈)`: `τ = Y π` with [`Self::PARAMETERS`] (friction excluded), N × 10N.",
        inputs: &[Q, Qd, Qdd],
        shape: Shape::Regressor,
        group: Group::Regressor,
        content: Content::Exprs(|o| {
            let y = o
                .regressor
                .as_ref()
                .expect("the regressor group is emitted with the regressor");
            single(y.data.clone(), mat_names("y", y))
        }),
    },
];

fn derivatives(o: &Outputs) -> &crate::outputs::Derivatives {
    o.derivatives
        .as_ref()
        .expect("the derivatives group is emitted with the derivatives")
}

fn single(outputs: Vec<Expr>, names: Vec<String>) -> Source {
    Source {
        forms: vec![(None, outputs)],
        names,
        add_friction: false,
    }
}

fn forms(
    all: &[(Algorithm, Mat)],
    entries: impl Fn(&Mat) -> Vec<Expr>,
    names: Vec<String>,
) -> Source {
    Source {
        forms: all.iter().map(|(a, m)| (Some(*a), entries(m))).collect(),
        names,
        add_friction: false,
    }
}

/// The entries of several matrices, each column-major, one after another.
fn concat(matrices: &[&Mat]) -> Vec<Expr> {
    matrices
        .iter()
        .flat_map(|m| m.data.iter().copied())
        .collect()
}

fn mat_names(prefix: &str, m: &Mat) -> Vec<String> {
    (0..m.cols)
        .flat_map(|c| (0..m.rows).map(move |r| (r, c)))
        .map(|(r, c)| entry(prefix, r, c))
        .collect()
}

fn upper(n: usize, m: &Mat) -> Vec<Expr> {
    (0..n)
        .flat_map(|i| (i..n).map(move |j| (i, j)))
        .map(|(i, j)| m.get(i, j))
        .collect()
}

fn upper_names(prefix: &str, n: usize) -> Vec<String> {
    (0..n)
        .flat_map(|i| (i..n).map(move |j| (i, j)))
        .map(|(i, j)| entry(prefix, i, j))
        .collect()
}

fn vec_names(prefix: &str, k: usize) -> Vec<String> {
    (0..k).map(|i| element(prefix, i)).collect()
}

fn pose(m: &Mat) -> Vec<Expr> {
    (0..4)
        .flat_map(|c| (0..3).map(move |r| (r, c)))
        .map(|(r, c)| m.get(r, c))
        .collect()
}

fn pose_names(prefix: &str) -> Vec<String> {
    (0..4)
        .flat_map(|c| (0..3).map(move |r| (r, c)))
        .map(|(r, c)| entry(prefix, r, c))
        .collect()
}

fn rotation(m: &Mat) -> Vec<Expr> {
    (0..3)
        .flat_map(|c| (0..3).map(move |r| (r, c)))
        .map(|(r, c)| m.get(r, c))
        .collect()
}

fn rotation_names() -> Vec<String> {
    (0..3)
        .flat_map(|c| (0..3).map(move |r| (r, c)))
        .map(|(r, c)| entry("r", r, c))
        .collect()
}

/// The return type of a function of shape `shape` for `n` joints.
pub fn return_type(shape: Shape, n: usize) -> TokenStream {
    let lit = Literal::usize_unsuffixed;
    let smatrix = |r: usize, c: usize| {
        let (r, c) = (lit(r), lit(c));
        quote!(::symdyn::nalgebra::SMatrix<f64, #r, #c>)
    };
    match shape {
        Shape::Scalar => quote!(f64),
        Shape::Vector => {
            let n = lit(n);
            quote!(::symdyn::nalgebra::SVector<f64, #n>)
        }
        Shape::Jacobian => smatrix(6, n),
        Shape::Square | Shape::Symmetric => smatrix(n, n),
        Shape::Pose => quote!(::symdyn::nalgebra::Matrix4<f64>),
        Shape::Frames => {
            let n = lit(n);
            quote!([::symdyn::nalgebra::Matrix4<f64>; #n])
        }
        Shape::Analytic { .. } => {
            let j = smatrix(6, n);
            quote!(::core::result::Result<#j, ::symdyn::Singularity>)
        }
        Shape::Regressor => smatrix(n, 10 * n),
        Shape::Squares(k) => {
            let m = (0..k).map(|_| smatrix(n, n));
            quote!((#(#m),*))
        }
    }
}

/// The parameter list: each input `&SVector<f64, N>` (named `_x` when
/// `used(x)` is false), then `euler` for an analytic Jacobian.
pub fn parameters(d: &Descriptor, n: usize, used: impl Fn(Input) -> bool) -> TokenStream {
    let nn = Literal::usize_unsuffixed(n);
    let params = d.inputs.iter().map(|&input| {
        let name = if used(input) {
            format_ident!("{}", input.name())
        } else {
            format_ident!("_{}", input.name())
        };
        quote! { #name: &::symdyn::nalgebra::SVector<f64, #nn> }
    });
    let euler =
        matches!(d.shape, Shape::Analytic { .. }).then(|| quote! { euler: ::symdyn::Euler });
    let all = params.chain(euler);
    quote! { #(#all),* }
}
