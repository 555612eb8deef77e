//! Seeded random robots that no shipped file resembles — three joints
//! and six (the size at which the derivatives take their staged form and
//! the scheduler meets graphs as large as a real arm's), revolute and prismatic, standard and modified DH and URDF-style axes,
//! rotated base and tool, full inertia tensors and ones symmetric about the
//! joint axis (the `sin² + cos²` pairs of the scheduler's `fold`), drive
//! armature: every function the code generator emits, run as scheduled
//! (`Schedule::eval` of [`symdyn_codegen::compiled`]'s expressions, which
//! are what the emitted statements compute), agrees with the numeric model
//! on random states.

use nalgebra::{DMatrix, SVector};
use symdyn_codegen::table::Shape;
use symdyn_codegen::{Compiled, compiled};
use symdyn_expr::{Env, Schedule};
use symdyn_model::{
    Angle, Convention, Drive, Geometry, Joint, JointKind, Limits, Link, NumericModel, RobotModel,
    Spec, Transform,
};

/// `|generated − numeric| ≤ TOLERANCE · (1 + |numeric|)`, entry by entry.
const TOLERANCE: f64 = 1e-9;
const ROBOTS: usize = 24;
const ROBOTS_6: usize = 6;
const STATES: usize = 4;

/// xorshift64: the robots and states are the same on every run.
struct Draw(u64);

impl Draw {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    /// Uniform in `[lo, hi)`.
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn triple(&mut self, lo: f64, hi: f64) -> [f64; 3] {
        [
            self.uniform(lo, hi),
            self.uniform(lo, hi),
            self.uniform(lo, hi),
        ]
    }
    /// A twist: a right angle or zero as often as a general angle.
    fn twist(&mut self) -> Angle {
        match self.below(4) {
            0 => Angle::pi_times(1, 2),
            1 => Angle::pi_times(-1, 2),
            2 => Angle::radians(0.0),
            _ => Angle::radians(self.uniform(-3.0, 3.0)),
        }
    }
}

/// A physical link: positive mass, and principal moments (rotated by a
/// random orthonormal frame, or left on the axes) that satisfy the
/// triangle inequality; half of them symmetric about z.
fn link(d: &mut Draw) -> Link {
    let mass = d.uniform(0.2, 4.0);
    let com = d.triple(-0.3, 0.3);
    let a = d.uniform(0.01, 0.2);
    let b = if d.below(2) == 0 {
        a
    } else {
        d.uniform(0.01, 0.2)
    };
    let c = d.uniform((a - b).abs() + 0.005, a + b);
    if d.below(2) == 0 {
        return Link::new(mass, com, [a, b, c, 0.0, 0.0, 0.0]);
    }
    let r = Transform::from_rpy(d.triple(-3.0, 3.0), [0.0; 3]).rotation;
    let moments = [a, b, c];
    let entry = |i: usize, j: usize| (0..3).map(|k| r[i][k] * moments[k] * r[j][k]).sum::<f64>();
    Link::new(
        mass,
        com,
        [
            entry(0, 0),
            entry(1, 1),
            entry(2, 2),
            entry(0, 1),
            entry(0, 2),
            entry(1, 2),
        ],
    )
}

fn joint(d: &mut Draw, urdf_style: bool) -> Joint {
    let geometry = if urdf_style {
        let general = d.triple(-1.0, 1.0);
        let norm = general.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-3);
        let axis =
            [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], general.map(|x| x / norm)][d.below(3) as usize];
        Geometry::Axis {
            origin: Transform::from_rpy(d.triple(-3.0, 3.0), d.triple(-0.5, 0.5)),
            axis,
        }
    } else {
        Geometry::Dh {
            theta: Angle::radians(d.uniform(-1.0, 1.0)),
            d: d.uniform(-0.5, 0.5),
            a: d.uniform(-0.5, 0.5),
            alpha: d.twist(),
        }
    };
    Joint {
        name: None,
        kind: if d.below(4) == 0 {
            JointKind::Prismatic
        } else {
            JointKind::Revolute
        },
        geometry,
        limits: Limits::default(),
        drive: Drive {
            armature: if d.below(2) == 0 {
                0.0
            } else {
                d.uniform(0.0, 0.5)
            },
            ..Drive::default()
        },
        link: link(d),
    }
}

fn robot(d: &mut Draw, index: usize, joints: usize) -> Spec {
    let mut spec = Spec::new(format!("random{index}"));
    spec.convention = if d.below(2) == 0 {
        Convention::Standard
    } else {
        Convention::Modified
    };
    let urdf_style = d.below(4) == 0;
    spec.base = Transform::from_rpy(d.triple(-3.0, 3.0), d.triple(-0.5, 0.5));
    spec.tool = Transform::from_rpy(d.triple(-3.0, 3.0), d.triple(-0.3, 0.3));
    spec.joints = (0..joints).map(|_| joint(d, urdf_style)).collect();
    spec
}

/// A function's entries as a dense matrix laid out as its Rust value.
fn dense(c: &Compiled, v: &[f64], n: usize) -> DMatrix<f64> {
    match c.shape {
        Shape::Scalar => DMatrix::from_element(1, 1, v[0]),
        Shape::Vector => DMatrix::from_column_slice(n, 1, v),
        Shape::Jacobian => DMatrix::from_column_slice(6, n, v),
        Shape::Square => DMatrix::from_column_slice(n, n, v),
        Shape::Symmetric => DMatrix::from_fn(n, n, |r, c| {
            let (i, j) = (r.min(c), r.max(c));
            v[i * n - i * (i + 1) / 2 + j]
        }),
        Shape::Pose => DMatrix::from_fn(4, 4, |r, c| match r {
            3 => f64::from(u8::from(c == 3)),
            _ => v[3 * c + r],
        }),
        Shape::Squares(k) => DMatrix::from_column_slice(n, k * n, v),
        _ => DMatrix::from_column_slice(v.len(), 1, v),
    }
}

/// The numeric model's value of the generated function `name`, laid out as
/// [`dense`] lays out the generated one; `None` for the functions the
/// trait has no counterpart of.
fn numeric<const N: usize>(
    m: &NumericModel<N>,
    name: &str,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    qdd: &SVector<f64, N>,
    tau: &SVector<f64, N>,
) -> Option<DMatrix<f64>> {
    let matrix =
        |rows: usize, values: &[f64]| DMatrix::from_column_slice(rows, values.len() / rows, values);
    Some(match name {
        "fkine" => matrix(4, m.fkine(q).as_slice()),
        "jacobian" => matrix(6, m.jacobian(q).as_slice()),
        "jacobian_dot" => matrix(6, m.jacobian_dot(q, qd).as_slice()),
        "mass_matrix" => matrix(N, m.mass_matrix(q).as_slice()),
        "coriolis" => matrix(N, m.coriolis(q, qd).as_slice()),
        "coriolis_torque" => matrix(N, m.coriolis_torque(q, qd).as_slice()),
        "gravity" => matrix(N, m.gravity(q).as_slice()),
        "inverse_dynamics" => matrix(N, m.inverse_dynamics(q, qd, qdd).as_slice()),
        "kinetic_energy" => matrix(1, &[m.kinetic_energy(q, qd)]),
        "potential_energy" => matrix(1, &[m.potential_energy(q)]),
        "forward_dynamics" => {
            let qdd = m
                .forward_dynamics(q, qd, tau)
                .expect("B is positive definite");
            matrix(N, qdd.as_slice())
        }
        "mass_matrix_inverse" => matrix(N, m.mass_matrix_inverse(q).as_slice()),
        "inverse_dynamics_derivatives" => {
            let (dq, dqd) = m.inverse_dynamics_derivatives(q, qd, qdd);
            matrix(N, &[dq.as_slice(), dqd.as_slice()].concat())
        }
        "forward_dynamics_derivatives" => {
            let (dq, dqd, inverse) = m.forward_dynamics_derivatives(q, qd, tau);
            matrix(
                N,
                &[dq.as_slice(), dqd.as_slice(), inverse.as_slice()].concat(),
            )
        }
        _ => return None,
    })
}

fn check<const N: usize>(spec: &Spec, d: &mut Draw) -> Vec<String> {
    let model = NumericModel::<N>::new(spec).expect("a valid random robot");
    let functions = compiled(spec).expect("the random robot derives");
    let schedules: Vec<(&Compiled, Schedule)> = functions
        .iter()
        .map(|c| (c, Schedule::new(&c.outputs).expect("schedules")))
        .collect();
    let mut compared = Vec::new();
    for _ in 0..STATES {
        let q = SVector::<f64, N>::from_fn(|_, _| d.uniform(-3.0, 3.0));
        let qd = SVector::<f64, N>::from_fn(|_, _| d.uniform(-2.0, 2.0));
        let qdd = SVector::<f64, N>::from_fn(|_, _| d.uniform(-2.0, 2.0));
        let tau = SVector::<f64, N>::from_fn(|_, _| d.uniform(-5.0, 5.0));
        let mut env = Env::new();
        for i in 0..N {
            env.set(&format!("q{}", i + 1), q[i]);
            env.set(&format!("qd{}", i + 1), qd[i]);
            env.set(&format!("qdd{}", i + 1), qdd[i]);
            env.set(&format!("tau{}", i + 1), tau[i]);
        }
        for (c, schedule) in &schedules {
            let Some(expected) = numeric(&model, c.name, &q, &qd, &qdd, &tau) else {
                continue;
            };
            let values = schedule.eval(&env).expect("evaluates");
            let got = dense(c, &values, N);
            assert_eq!(got.shape(), expected.shape(), "{}: {}", spec.name, c.name);
            for (g, e) in got.iter().zip(expected.iter()) {
                assert!(
                    (g - e).abs() <= TOLERANCE * (1.0 + e.abs()),
                    "{}: {} generated {got:.6} numeric {expected:.6} at q = {q:?}\n{spec:?}",
                    spec.name,
                    c.name
                );
            }
            compared.push(c.name.to_owned());
        }
    }
    compared
}

/// Every function the trait can check, each of which must have been checked.
const CHECKED: [&str; 14] = [
    "fkine",
    "jacobian",
    "jacobian_dot",
    "mass_matrix",
    "coriolis",
    "coriolis_torque",
    "gravity",
    "inverse_dynamics",
    "kinetic_energy",
    "potential_energy",
    "forward_dynamics",
    "mass_matrix_inverse",
    "inverse_dynamics_derivatives",
    "forward_dynamics_derivatives",
];

/// `robots` seeded random robots of `N` joints, each checked by [`check`].
fn run<const N: usize>(seed: u64, robots: usize) {
    // The derivation needs more stack than a test thread's default.
    let worker = std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(move || {
            let mut d = Draw(seed);
            let mut compared = std::collections::BTreeSet::new();
            for index in 0..robots {
                let spec = robot(&mut d, index, N);
                compared.extend(check::<N>(&spec, &mut d));
            }
            compared
        })
        .expect("spawn");
    let compared = worker.join().expect("no disagreement");
    for name in CHECKED {
        assert!(compared.contains(name), "{name} was never compared");
    }
}

#[test]
fn random_robots_agree_with_the_numeric_model_function_by_function() {
    run::<3>(0x5EED_2026_1223_0001, ROBOTS);
}

/// Six joints: large enough that the derivatives take the staged form and
/// the scheduler's rules meet graphs of the size of a real arm's.
#[test]
fn random_six_joint_robots_agree_with_the_numeric_model_function_by_function() {
    run::<6>(0x5EED_2026_1224_0006, ROBOTS_6);
}
