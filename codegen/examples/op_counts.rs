//! Prints the op counts and derive time of the generated functions of a spec file:
//! `cargo run --release -p symdyn-codegen --example op_counts -- robots/puma560.toml`.
fn main() {
    for path in std::env::args().skip(1) {
        let text = std::fs::read_to_string(&path).unwrap();
        let spec = symdyn_model::toml_spec::from_str(&text).unwrap();
        let t = std::time::Instant::now();
        let counts = symdyn_codegen::op_counts(&spec, &symdyn_codegen::Options::new("R")).unwrap();
        println!("{path}: derived and emitted in {:?}", t.elapsed());
        for (name, ops) in counts {
            println!(
                "  {name:24} {:5} mul {:5} add {:3} div {:2} trig",
                ops.mul, ops.add, ops.div, ops.trig
            );
        }
    }
}
