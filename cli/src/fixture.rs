//! The Robotics Toolbox fixtures (`tests/fixtures/*.json`): an independent
//! reference the report sets beside symdyn's own numbers.
//!
//! The schema is documented in `tests/fixtures/README.md`; the files are
//! embedded in the binary (see [`crate::robots`]) so the report does not
//! depend on the working directory.

use serde::Deserialize;

/// One fixture file: a robot's reference values at seeded states.
#[derive(Clone, Debug, Deserialize)]
pub struct Fixture {
    /// The spec file stem the fixture belongs to.
    pub robot: String,
    /// Toolbox version and model constructor.
    pub source: String,
    /// The states, each with the toolbox's quantities.
    pub states: Vec<FixtureState>,
}

/// The toolbox's quantities at one state (SI units, radians).
#[derive(Clone, Debug, Deserialize)]
pub struct FixtureState {
    /// Joint positions.
    pub q: Vec<f64>,
    /// Joint velocities.
    pub qd: Vec<f64>,
    /// Joint accelerations.
    pub qdd: Vec<f64>,
    /// B(q), armature included.
    pub inertia: Vec<Vec<f64>>,
    /// C(q, q̇), Christoffel form.
    pub coriolis: Vec<Vec<f64>>,
    /// g(q).
    pub gravload: Vec<f64>,
    /// τ(q, q̇, q̈) with gravity, armature and friction.
    pub rne: Vec<f64>,
}

impl Fixture {
    /// Parses the fixture of the robot `robot`.
    pub fn parse(text: &str, robot: &str) -> Result<Fixture, String> {
        let fixture: Fixture =
            serde_json::from_str(text).map_err(|e| format!("fixture of {robot}: {e}"))?;
        if fixture.robot != robot {
            return Err(format!("the fixture of {robot} is for '{}'", fixture.robot));
        }
        if fixture.states.is_empty() {
            return Err(format!("the fixture of {robot} has no states"));
        }
        Ok(fixture)
    }
}

impl FixtureState {
    /// C(q, q̇) q̇ from the toolbox's Coriolis matrix.
    pub fn coriolis_times_qd(&self) -> Vec<f64> {
        self.coriolis
            .iter()
            .map(|row| row.iter().zip(&self.qd).map(|(c, qd)| c * qd).sum())
            .collect()
    }
}
