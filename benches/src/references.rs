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

/// The speed-ups over Pinocchio 4.1 (`-O3 -march=native`, same run) that
/// issues 11 and 12 set for the generated code in the workspace's release
/// build: `(robot, quantity, Pinocchio ns ÷ generated ns)`, in the
/// benchmark ids' names. Rows not listed have no target.
pub const PINOCCHIO_TARGETS: [(&str, &str, f64); 28] = [
    // Issue 11: the study's arm, every ratio ≥ 8×.
    ("rpr", "rnea", 8.0),
    ("rpr", "crba", 8.0),
    ("rpr", "gravity", 8.0),
    ("rpr", "coriolis", 8.0),
    ("rpr", "nle", 8.0),
    ("rpr", "fkine", 8.0),
    ("rpr", "jacobian", 8.0),
    // Puma 560: τ ≥ 10×, B ≥ 5×, FK ≥ 6×, every other quantity ≥ 8×.
    ("puma560", "rnea", 10.0),
    ("puma560", "crba", 5.0),
    ("puma560", "gravity", 8.0),
    ("puma560", "coriolis", 8.0),
    ("puma560", "nle", 8.0),
    ("puma560", "fkine", 6.0),
    ("puma560", "jacobian", 8.0),
    // A general 6-DoF arm: τ ≥ 8×, B ≥ 4×, g ≥ 8×, C ≥ 8×, FK ≥ 5×, J ≥ 6×.
    ("general6", "rnea", 8.0),
    ("general6", "crba", 4.0),
    ("general6", "gravity", 8.0),
    ("general6", "coriolis", 8.0),
    ("general6", "fkine", 5.0),
    ("general6", "jacobian", 6.0),
    // Issue 12, Puma 560 and a general 6-DoF arm: forward dynamics (our
    // `forward_dynamics` row against `aba`) and M⁻¹ ≥ 5×, RNEA and ABA
    // derivatives ≥ 4×.
    ("puma560", "forward_dynamics", 5.0),
    ("puma560", "minverse", 5.0),
    ("puma560", "rnea_derivatives", 4.0),
    ("puma560", "aba_derivatives", 4.0),
    ("general6", "forward_dynamics", 5.0),
    ("general6", "minverse", 5.0),
    ("general6", "rnea_derivatives", 4.0),
    ("general6", "aba_derivatives", 4.0),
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
