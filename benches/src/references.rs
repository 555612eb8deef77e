//! Published operation counts to set the generated code's counts against.

/// A published count of multiplications and additions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Reference {
    /// Multiplications.
    pub mul: u32,
    /// Additions and subtractions.
    pub add: u32,
}

/// Featherstone's minimal recursive Newton–Euler algorithm for a general
/// `n`-link chain: `(93n − 69)` mul + `(81n − 66)` add (the figures issue 7
/// quotes from Featherstone's cost analysis).
pub fn featherstone_rnea(n: u32) -> Reference {
    Reference {
        mul: 93 * n - 69,
        add: 81 * n - 66,
    }
}

/// Featherstone's composite-rigid-body algorithm for `B(q)`:
/// `(10n² + 22n − 32)` mul + `(6n² + 37n − 43)` add (same source).
pub fn featherstone_crba(n: u32) -> Reference {
    Reference {
        mul: 10 * n * n + 22 * n - 32,
        add: 6 * n * n + 37 * n - 43,
    }
}

/// Closed-form symbolic Newton–Euler of a 6R industrial arm with symbolic
/// inertial parameters (the SerRobLib database): 388 mul + 304 add.
pub const SERROBLIB_6R_NE: Reference = Reference { mul: 388, add: 304 };

/// Pinocchio's figures the project was given for this machine, ns/call:
/// `(robot, quantity, ns)` in the benchmark ids' names (`benches/pinocchio/`
/// measures all four robots itself; these are the targets quoted to the
/// benchmark work).
pub const PINOCCHIO_TOLD: [(&str, &str, f64); 8] = [
    ("puma560", "rnea", 582.0),
    ("puma560", "crba", 261.0),
    ("puma560", "gravity", 375.0),
    ("puma560", "coriolis", 1366.0),
    ("puma560", "fkine", 153.0),
    ("puma560", "jacobian", 256.0),
    ("rpr", "rnea", 276.0),
    ("rpr", "crba", 106.0),
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_formulas_give_the_published_six_link_figures() {
        // Issue 7 quotes n = 6: 489 mul + 420 add for the RNEA.
        assert_eq!(featherstone_rnea(6), Reference { mul: 489, add: 420 });
        // 10·36 + 132 − 32 and 6·36 + 222 − 43.
        assert_eq!(featherstone_crba(6), Reference { mul: 460, add: 395 });
    }
}
