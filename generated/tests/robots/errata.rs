//! The study's arm at the study's state equals the ERRATA reference values
//! (an independent symbolic Lagrange derivation, printed to six decimals).

use nalgebra::{Matrix3, Vector3};
use symdyn_robots::Rpr;

#[test]
fn rpr_at_the_study_state_equals_the_errata_values() {
    let pi = std::f64::consts::PI;
    let q = Vector3::new(pi / 6.0, -0.15, -pi / 3.0);
    let qd = Vector3::new(9.0, 14.0, -7.0);
    let qdd = Vector3::new(-4.0, 2.5, 5.0);
    let b = Matrix3::new(
        1.156187, 0.0, 0.0, 0.0, 4.57, 0.250455, 0.0, 0.250455, 0.046774,
    );
    let c_qd = Vector3::new(9.785028, -7.085400, 6.290375);
    let g = Vector3::new(0.0, 44.8317, 2.456959);
    let tau = Vector3::new(5.160281, 50.423573, 9.607341);
    // Half a unit of the last printed digit (g2 is printed to four decimals).
    let digits = 5e-7;
    assert!(
        (Rpr::mass_matrix(&q) - b).amax() < digits,
        "B = {}",
        Rpr::mass_matrix(&q)
    );
    assert!(
        (Rpr::coriolis(&q, &qd) * qd - c_qd).amax() < digits,
        "C q̇ = {}",
        Rpr::coriolis(&q, &qd) * qd
    );
    let gq = Rpr::gravity(&q);
    assert!(
        (gq[0] - g[0]).abs() < digits
            && (gq[1] - g[1]).abs() < 5e-5
            && (gq[2] - g[2]).abs() < digits,
        "g = {gq}"
    );
    let t = Rpr::inverse_dynamics(&q, &qd, &qdd);
    assert!((t - tau).amax() < digits, "τ = {t}");
}
