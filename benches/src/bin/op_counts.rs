//! Prints the Markdown table of every generated function's operation count
//! for the benchmarked robots (the `*_OPS` constants the derive emits,
//! counted on the emitted code), beside the published reference counts.
//!
//! ```sh
//! cargo run -p symdyn-benches --bin op_counts
//! ```

use symdyn::OpCount;
use symdyn_benches::references::{SERROBLIB_6R_NE, featherstone_crba, featherstone_rnea};
use symdyn_robots::{General6, General7, Panda, Puma560, Rpr, Stanford};

/// The functions, in the order of the generated impl, with each robot's count.
macro_rules! table {
    ($($name:literal => $konst:ident),* $(,)?) => {
        vec![$(($name, [
            Rpr::$konst,
            Puma560::$konst,
            Stanford::$konst,
            Panda::$konst,
            General6::$konst,
            General7::$konst,
        ])),*]
    };
}

fn cell(ops: &OpCount) -> String {
    let mut s = format!("{}/{}", ops.mul, ops.add);
    if ops.div > 0 {
        s += &format!(" +{}÷", ops.div);
    }
    if ops.trig > 0 {
        s += &format!(" ({} trig)", ops.trig);
    }
    s
}

fn main() {
    let rows = table!(
        "fkine" => FKINE_OPS,
        "frames" => FRAMES_OPS,
        "jacobian" => JACOBIAN_OPS,
        "jacobian_dot" => JACOBIAN_DOT_OPS,
        "analytic_jacobian" => ANALYTIC_JACOBIAN_OPS,
        "analytic_jacobian_dot" => ANALYTIC_JACOBIAN_DOT_OPS,
        "mass_matrix (B)" => MASS_MATRIX_OPS,
        "mass_matrix_dot" => MASS_MATRIX_DOT_OPS,
        "coriolis (C)" => CORIOLIS_OPS,
        "coriolis_torque (C q̇)" => CORIOLIS_TORQUE_OPS,
        "gravity (g)" => GRAVITY_OPS,
        "inverse_dynamics (τ)" => INVERSE_DYNAMICS_OPS,
        "friction" => FRICTION_OPS,
        "kinetic_energy" => KINETIC_ENERGY_OPS,
        "potential_energy" => POTENTIAL_ENERGY_OPS,
        "forward_dynamics (q̈)" => FORWARD_DYNAMICS_OPS,
        "mass_matrix_inverse (B⁻¹)" => MASS_MATRIX_INVERSE_OPS,
        "inverse_dynamics_derivatives (∂τ)" => INVERSE_DYNAMICS_DERIVATIVES_OPS,
        "forward_dynamics_derivatives (∂q̈)" => FORWARD_DYNAMICS_DERIVATIVES_OPS,
        "regressor (Y)" => REGRESSOR_OPS,
    );
    let dof = [
        Rpr::DOF,
        Puma560::DOF,
        Stanford::DOF,
        Panda::DOF,
        General6::DOF,
        General7::DOF,
    ];
    println!("mul/add (÷ divisions, trig = sin/cos/sin_cos calls), counted on the emitted code\n");
    println!(
        "| function | rpr (3) | puma560 (6) | stanford (6) | panda (7) | general6 (6) | general7 (7) |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|");
    for (name, counts) in &rows {
        let cells: Vec<String> = counts.iter().map(cell).collect();
        println!("| {name} | {} |", cells.join(" | "));
    }
    let reference = |f: fn(u32) -> symdyn_benches::references::Reference| -> Vec<String> {
        dof.iter()
            .map(|n| {
                let r = f(*n as u32);
                format!("{}/{}", r.mul, r.add)
            })
            .collect()
    };
    println!(
        "| *Featherstone RNEA, (93n − 69)/(81n − 66)* | {} |",
        reference(featherstone_rnea).join(" | ")
    );
    println!(
        "| *Featherstone CRBA, (10n² + 22n − 32)/(6n² + 37n − 43)* | {} |",
        reference(featherstone_crba).join(" | ")
    );
    println!(
        "| *SerRobLib symbolic NE, 6R arm, symbolic inertial parameters* | – | {0}/{1} | – | – | – | – |",
        SERROBLIB_6R_NE.mul, SERROBLIB_6R_NE.add
    );
}
