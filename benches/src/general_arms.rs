//! The seeded random 6- and 7-DoF arms `robots/general6.toml` and
//! `robots/general7.toml`: general kinematics and dynamics with nothing that
//! flatters a closed form (no twist a multiple of π/2, non-zero offsets, a
//! rotated base and tool, full inertia tensors), and still physical.
//!
//! Every number is drawn from a ChaCha8 stream seeded with [`SEED`] and
//! rounded to a short decimal, so the file is what the loader reads, bit for
//! bit. Inertias are solid boxes of random size turned by a random rotation
//! (`I = R diag(I₁, I₂, I₃) Rᵀ`): positive definite, and their principal
//! moments obey the triangle inequalities with a margin of `m z²/6` that the
//! rounding cannot eat; [`physical`] checks both on the rounded tensor.
//!
//! The `make-general-arms` binary writes the two files; the
//! `general_arms` test checks that the committed files are this module's
//! output.

use std::fmt::Write;

use nalgebra::{Matrix3, Quaternion, SymmetricEigen, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The seed of both arms (the 7-DoF arm's stream is seeded with `SEED + 7`,
/// the 6-DoF arm's with `SEED + 6`).
pub const SEED: u64 = 20_261_215;

/// One generated arm: its file stem, the DH convention and the joint types.
#[derive(Clone, Copy, Debug)]
pub struct Arm {
    /// `robots/<stem>.toml`.
    pub stem: &'static str,
    /// `"standard"` or `"modified"`.
    pub convention: &'static str,
    /// `'R'` (revolute) or `'P'` (prismatic), one per joint.
    pub joints: &'static str,
}

/// The two arms: six revolute joints in standard DH; seven joints, the
/// third prismatic, in modified DH (both conventions and both joint kinds).
pub const ARMS: [Arm; 2] = [
    Arm {
        stem: "general6",
        convention: "standard",
        joints: "RRRRRR",
    },
    Arm {
        stem: "general7",
        convention: "modified",
        joints: "RRPRRRR",
    },
];

/// `x` rounded to `digits` decimals.
fn round(x: f64, digits: i32) -> f64 {
    let scale = 10f64.powi(digits);
    (x * scale).round() / scale
}

/// `x` rounded to six significant digits (an inertia entry).
fn significant(x: f64) -> f64 {
    format!("{x:.5e}").parse().unwrap_or(x)
}

/// A twist of magnitude in [0.25, 1.35] rad with a random sign: at least
/// 0.25 rad from an aligned axis (0) and 0.22 rad from a perpendicular one
/// (π/2), either of which would zero whole terms.
fn twist(rng: &mut ChaCha8Rng) -> f64 {
    let sign = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
    round(sign * rng.random_range(0.25..1.35), 4)
}

/// A uniformly random rotation (a normalised quaternion drawn in the unit ball).
fn rotation(rng: &mut ChaCha8Rng) -> Matrix3<f64> {
    loop {
        let q = Quaternion::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        let norm = q.norm();
        if (0.1..=1.0).contains(&norm) {
            return UnitQuaternion::from_quaternion(q)
                .to_rotation_matrix()
                .into_inner();
        }
    }
}

/// The rotational inertia about the centre of mass of a solid box of mass
/// `mass` and random size (4–40 cm a side), turned by a random rotation, as
/// `[ixx, iyy, izz, ixy, ixz, iyz]` (tensor entries) rounded to six digits.
fn inertia(rng: &mut ChaCha8Rng, mass: f64) -> [f64; 6] {
    let [x, y, z]: [f64; 3] = std::array::from_fn(|_| rng.random_range(0.04..0.4));
    let principal = Vector3::new(y * y + z * z, x * x + z * z, x * x + y * y) * (mass / 12.0);
    let r = rotation(rng);
    let i = r * Matrix3::from_diagonal(&principal) * r.transpose();
    [
        i[(0, 0)],
        i[(1, 1)],
        i[(2, 2)],
        i[(0, 1)],
        i[(0, 2)],
        i[(1, 2)],
    ]
    .map(significant)
}

/// Whether `[ixx, iyy, izz, ixy, ixz, iyz]` is a physical rotational inertia:
/// positive definite, principal moments obeying `I₁ + I₂ ≥ I₃` in every order.
pub fn physical(inertia: [f64; 6]) -> bool {
    let [xx, yy, zz, xy, xz, yz] = inertia;
    let tensor = Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz);
    let moments = SymmetricEigen::new(tensor).eigenvalues;
    let [a, b, c] = [moments[0], moments[1], moments[2]];
    moments.iter().all(|m| *m > 0.0) && a + b >= c && a + c >= b && b + c >= a
}

fn list(values: &[f64]) -> String {
    let cells: Vec<String> = values.iter().map(|v| format!("{v:?}")).collect();
    format!("[{}]", cells.join(", "))
}

/// A `[base]` or `[tool]` table: a random translation (up to 0.2 m a
/// coordinate) and a random roll–pitch–yaw (up to 1.2 rad each).
fn placement(rng: &mut ChaCha8Rng, table: &str, out: &mut String) {
    let translation: [f64; 3] = std::array::from_fn(|_| round(rng.random_range(-0.2..0.2), 3));
    let rpy: [f64; 3] = std::array::from_fn(|_| round(rng.random_range(-1.2..1.2), 4));
    let _ = writeln!(out, "\n[{table}]");
    let _ = writeln!(out, "translation = {}", list(&translation));
    let _ = writeln!(out, "rpy = {}", list(&rpy));
}

/// The spec file of `arm`, as committed in `robots/`.
///
/// # Errors
/// If a drawn inertia is not physical after rounding (never for the
/// committed seed; the check keeps a changed generator honest).
pub fn spec_toml(arm: &Arm) -> Result<String, String> {
    let dof = arm.joints.len();
    let mut rng = ChaCha8Rng::seed_from_u64(SEED + dof as u64);
    let mut out = String::new();
    let _ = writeln!(
        out,
        "# A seeded random {dof}-DoF arm ({} DH, joints {}), a benchmark and test robot\n\
         # with nothing that flatters a closed form: no twist within 0.2 rad of a\n\
         # multiple of pi/2, non-zero offsets, a rotated base and tool, full inertia\n\
         # tensors (solid boxes of random size, randomly rotated: positive definite and\n\
         # obeying the triangle inequalities).\n\
         #\n\
         # Source of every number: benches/src/general_arms.rs, ChaCha8 seeded with\n\
         # {} (SEED + DoF), rounded to short decimals. Regenerate with\n\
         #   cargo run -p symdyn-benches --bin make-general-arms\n\
         # (the test benches/tests/general_arms.rs checks this file is its output).",
        arm.convention,
        arm.joints,
        SEED + dof as u64
    );
    let _ = writeln!(out, "\nname = \"{}\"", arm.stem);
    let _ = writeln!(out, "convention = \"{}\"", arm.convention);
    let _ = writeln!(out, "gravity = [0.0, 0.0, -9.81]");
    placement(&mut rng, "base", &mut out);
    placement(&mut rng, "tool", &mut out);
    for (i, kind) in arm.joints.chars().enumerate() {
        let theta = round(rng.random_range(-3.1..3.1), 4);
        let d = round(rng.random_range(-0.3..0.4), 3);
        let a = round(rng.random_range(0.05..0.45), 3);
        let alpha = twist(&mut rng);
        let mass = round(rng.random_range(0.5..6.0), 3);
        let com: [f64; 3] = std::array::from_fn(|_| round(rng.random_range(-0.15..0.15), 4));
        let inertia = inertia(&mut rng, mass);
        if !physical(inertia) {
            return Err(format!(
                "{} joint {}: drawn inertia {inertia:?} is not physical",
                arm.stem,
                i + 1
            ));
        }
        let _ = writeln!(out, "\n[[joint]]");
        let _ = writeln!(out, "name = \"j{}\"", i + 1);
        let kind = if kind == 'P' { "prismatic" } else { "revolute" };
        let _ = writeln!(out, "type = \"{kind}\"");
        let _ = writeln!(out, "theta = {theta:?}");
        let _ = writeln!(out, "d = {d:?}");
        let _ = writeln!(out, "a = {a:?}");
        let _ = writeln!(out, "alpha = {alpha:?}");
        let _ = writeln!(out, "mass = {mass:?}");
        let _ = writeln!(out, "com = {}", list(&com));
        let _ = writeln!(out, "inertia = {}", list(&inertia));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_box_is_physical_and_a_rod_beyond_the_triangle_is_not() {
        assert!(physical([2.0, 2.0, 1.0, 0.0, 0.0, 0.0]));
        // Principal moments 1, 1, 3: 1 + 1 < 3.
        assert!(!physical([1.0, 1.0, 3.0, 0.0, 0.0, 0.0]));
        // Positive diagonal, indefinite tensor.
        assert!(!physical([1.0, 1.0, 1.0, 1.5, 0.0, 0.0]));
    }
}
