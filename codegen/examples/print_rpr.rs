//! Prints the generated source of the study's arm.
fn main() {
    let spec = symdyn_model::Spec::study_rpr();
    let t = std::time::Instant::now();
    let src = symdyn_codegen::generate_source(&spec, &symdyn_codegen::Options::new("Rpr")).unwrap();
    eprintln!("generated in {:?}", t.elapsed());
    print!("{src}");
}
