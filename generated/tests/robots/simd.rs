//! The two paths of every dispatched generated function (`symdyn::simd`):
//! the fused x86-64-v3 one, taken on a CPU with AVX2 and FMA, and the
//! separate baseline one, which `set_fused(false)` forces. They compute one
//! body, differing only in where `a·b + c` is rounded: they agree to
//! relative 1e-12, and where FMA exists they do differ somewhere (the
//! fused path is really taken).
//!
//! This is the only test that switches the path; the others run on
//! whichever is active, and both are within their tolerances.

use symdyn::Euler;
use symdyn::simd::{fused_active, fused_supported, set_fused};
use symdyn_robots::{General6, General7, Panda, Pendulum, Puma560, Puma560Rigid, Rpr, Stanford};

use crate::common::{States, spec};

/// Relative agreement of the two paths.
const TOL: f64 = 1e-12;
const STATES: usize = 50;

/// Every generated function's outputs at one state, flattened, by name.
type Outputs = Vec<(&'static str, Vec<f64>)>;

macro_rules! all_outputs {
    ($robot:ty, $n:literal, $q:expr, $qd:expr, $qdd:expr) => {{
        let (q, qd, qdd) = ($q, $qd, $qdd);
        let analytic = |r: Result<symdyn::nalgebra::SMatrix<f64, 6, $n>, symdyn::Singularity>| {
            r.map(|m| m.iter().copied().collect()).unwrap_or_default()
        };
        let (dq, dqd) = <$robot>::inverse_dynamics_derivatives(q, qd, qdd);
        let (fq, fqd, ft) = <$robot>::forward_dynamics_derivatives(q, qd, qdd);
        let outputs: Outputs = vec![
            ("fkine", <$robot>::fkine(q).iter().copied().collect()),
            (
                "frames",
                <$robot>::frames(q)
                    .iter()
                    .flat_map(|m| m.iter().copied())
                    .collect(),
            ),
            ("jacobian", <$robot>::jacobian(q).iter().copied().collect()),
            (
                "jacobian_dot",
                <$robot>::jacobian_dot(q, qd).iter().copied().collect(),
            ),
            (
                "analytic_jacobian",
                analytic(<$robot>::analytic_jacobian(q, Euler::Rpy)),
            ),
            (
                "analytic_jacobian_dot",
                analytic(<$robot>::analytic_jacobian_dot(q, qd, Euler::Rpy)),
            ),
            (
                "mass_matrix",
                <$robot>::mass_matrix(q).iter().copied().collect(),
            ),
            (
                "mass_matrix_dot",
                <$robot>::mass_matrix_dot(q, qd).iter().copied().collect(),
            ),
            (
                "coriolis",
                <$robot>::coriolis(q, qd).iter().copied().collect(),
            ),
            (
                "coriolis_torque",
                <$robot>::coriolis_torque(q, qd).iter().copied().collect(),
            ),
            ("gravity", <$robot>::gravity(q).iter().copied().collect()),
            (
                "inverse_dynamics",
                <$robot>::inverse_dynamics(q, qd, qdd)
                    .iter()
                    .copied()
                    .collect(),
            ),
            ("kinetic_energy", vec![<$robot>::kinetic_energy(q, qd)]),
            ("potential_energy", vec![<$robot>::potential_energy(q)]),
            (
                "forward_dynamics",
                <$robot>::forward_dynamics(q, qd, qdd)
                    .iter()
                    .copied()
                    .collect(),
            ),
            (
                "mass_matrix_inverse",
                <$robot>::mass_matrix_inverse(q).iter().copied().collect(),
            ),
            (
                "inverse_dynamics_derivatives",
                dq.iter().chain(dqd.iter()).copied().collect(),
            ),
            (
                "forward_dynamics_derivatives",
                fq.iter()
                    .chain(fqd.iter())
                    .chain(ft.iter())
                    .copied()
                    .collect(),
            ),
            (
                "regressor",
                <$robot>::regressor(q, qd, qdd).iter().copied().collect(),
            ),
        ];
        outputs
    }};
}

/// Both paths of every function of one robot on seeded states: how many
/// outputs differed in any bit.
macro_rules! both_paths {
    ($robot:ty, $n:literal, $stem:literal) => {{
        let spec = spec($stem);
        let mut states = States::<$n>::new(&spec);
        let mut differing = 0usize;
        for k in 0..STATES {
            let (q, qd, qdd) = states.next();
            set_fused(false);
            assert!(!fused_active());
            let separate = all_outputs!($robot, $n, &q, &qd, &qdd);
            set_fused(true);
            let fused = all_outputs!($robot, $n, &q, &qd, &qdd);
            for ((name, a), (_, b)) in separate.iter().zip(&fused) {
                let scale = a.iter().fold(1.0f64, |m, x| m.max(x.abs()));
                for (x, y) in a.iter().zip(b) {
                    assert!(
                        (x - y).abs() <= TOL * scale,
                        "{} {name}, state {k}: separate {x} vs fused {y}",
                        $stem
                    );
                    differing += usize::from(x.to_bits() != y.to_bits());
                }
            }
        }
        differing
    }};
}

#[test]
fn the_fused_and_separate_paths_agree_on_every_robot() {
    let differing = [
        ("rpr", both_paths!(Rpr, 3, "rpr")),
        ("pendulum", both_paths!(Pendulum, 1, "pendulum")),
        ("puma560", both_paths!(Puma560, 6, "puma560")),
        (
            "puma560_nodrive",
            both_paths!(Puma560Rigid, 6, "puma560_nodrive"),
        ),
        ("stanford", both_paths!(Stanford, 6, "stanford")),
        ("panda", both_paths!(Panda, 7, "panda")),
        ("general6", both_paths!(General6, 6, "general6")),
        ("general7", both_paths!(General7, 7, "general7")),
    ];
    set_fused(true);
    if !fused_supported() {
        eprintln!("this CPU has no AVX2 + FMA: only the separate path ran");
        return;
    }
    // The six- and seven-joint arms' large functions are dispatched: on a
    // CPU with FMA their fused sums round differently somewhere.
    for (stem, count) in differing {
        if !["rpr", "pendulum"].contains(&stem) {
            assert!(count > 0, "{stem}: no output differed between the paths");
        }
    }
}
