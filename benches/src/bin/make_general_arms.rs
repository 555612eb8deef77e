//! Writes the seeded random arms `robots/general6.toml` and
//! `robots/general7.toml` (`symdyn_benches::general_arms`), and for the
//! Pinocchio harness their reference values from symdyn's numeric model,
//! `benches/pinocchio/references/<arm>.json` (the Robotics Toolbox
//! fixtures' layout; no toolbox model exists for these arms, so Pinocchio is
//! checked against the other independent implementation on hand).
//!
//! ```sh
//! cargo run -p symdyn-benches --bin make-general-arms
//! ```

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use nalgebra::{DMatrix, SVector};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde_json::{Value, json};
use symdyn_benches::general_arms::{ARMS, Arm, SEED, spec_toml};
use symdyn_model::{JointKind, NumericModel, RobotModel, toml_spec};

/// Reference states per arm.
const STATES: usize = 12;

fn rows(m: DMatrix<f64>) -> Value {
    json!(
        (0..m.nrows())
            .map(|r| m.row(r).iter().copied().collect::<Vec<_>>())
            .collect::<Vec<_>>()
    )
}

fn vector<const N: usize>(v: &SVector<f64, N>) -> Value {
    json!(v.iter().copied().collect::<Vec<_>>())
}

/// `STATES` seeded states and the numeric model's values at them.
fn references<const N: usize>(arm: &Arm, text: &str) -> Result<Value, String> {
    let spec = toml_spec::from_str(text).map_err(|e| format!("{}: {e}", arm.stem))?;
    let model = NumericModel::<N>::new(&spec).map_err(|e| format!("{}: {e}", arm.stem))?;
    let mut rng = ChaCha8Rng::seed_from_u64(SEED);
    let states: Vec<Value> = (0..STATES)
        .map(|_| {
            let q = SVector::<f64, N>::from_fn(|i, _| match spec.joints[i].kind {
                JointKind::Revolute => rng.random_range(-3.1..3.1),
                JointKind::Prismatic => rng.random_range(-0.5..0.5),
            });
            let qd = SVector::<f64, N>::from_fn(|_, _| rng.random_range(-2.0..2.0));
            let qdd = SVector::<f64, N>::from_fn(|_, _| rng.random_range(-5.0..5.0));
            let dynamic = |m: nalgebra::SMatrix<f64, N, N>| {
                rows(DMatrix::from_iterator(N, N, m.iter().copied()))
            };
            json!({
                "q": vector(&q),
                "qd": vector(&qd),
                "qdd": vector(&qdd),
                "fkine": rows(DMatrix::from_iterator(4, 4, model.fkine(&q).iter().copied())),
                "jacob0": rows(DMatrix::from_iterator(6, N, model.jacobian(&q).iter().copied())),
                "inertia": dynamic(model.mass_matrix(&q)),
                "coriolis": dynamic(model.coriolis(&q, &qd)),
                "gravload": vector(&model.gravity(&q)),
                "rne": vector(&model.inverse_dynamics(&q, &qd, &qdd)),
            })
        })
        .collect();
    Ok(json!({
        "robot": arm.stem,
        "source": format!(
            "symdyn-model's NumericModel (numeric RNE, CRBA, chain products) on robots/{}.toml, \
             written by `cargo run -p symdyn-benches --bin make-general-arms` (states: ChaCha8, seed {SEED})",
            arm.stem
        ),
        "gravity": [0.0, 0.0, -9.81],
        "conventions": "As the Robotics Toolbox fixtures (tests/fixtures/*.json): fkine 4x4 world pose of the \
            end effector (base and tool included); jacob0 6xN rows [v; w] of the end-effector origin in world \
            axes; inertia B(q); coriolis the Christoffel-symbol C(q, qd); gravload g(q); rne tau(q, qd, qdd) \
            = inertia qdd + coriolis qd + gravload (no drives, no friction). Matrices as lists of rows.",
        "states": states,
    }))
}

fn write(path: &Path, text: &str) -> Result<(), String> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    println!("wrote {}", path.display());
    Ok(())
}

fn run() -> Result<(), String> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    for arm in &ARMS {
        let text = spec_toml(arm)?;
        let reference = match arm.joints.len() {
            6 => references::<6>(arm, &text)?,
            7 => references::<7>(arm, &text)?,
            n => return Err(format!("{}: no reference writer for {n} joints", arm.stem)),
        };
        write(
            &root.join("robots").join(format!("{}.toml", arm.stem)),
            &text,
        )?;
        let json = serde_json::to_string_pretty(&reference).map_err(|e| e.to_string())?;
        write(
            &root
                .join("benches/pinocchio/references")
                .join(format!("{}.json", arm.stem)),
            &(json + "\n"),
        )?;
    }
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("make-general-arms: {e}");
            ExitCode::FAILURE
        }
    }
}
