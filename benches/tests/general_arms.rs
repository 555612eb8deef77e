//! The committed general arms are the generator's output, and general: no
//! twist near a multiple of π/2, a rotated base and tool, full inertia
//! tensors that are physical (the loader's validation, which rejects a
//! non-physical inertia unless `allow_nonphysical` is set, and our check).

use symdyn_benches::general_arms::{ARMS, physical, spec_toml};
use symdyn_benches::robots::{load_spec, spec_path};
use symdyn_model::Geometry;

#[test]
fn committed_files_are_the_generators_output() {
    for arm in &ARMS {
        let committed = std::fs::read_to_string(spec_path(arm.stem)).unwrap();
        assert_eq!(
            committed,
            spec_toml(arm).unwrap(),
            "robots/{}.toml differs from the generator: run \
             `cargo run -p symdyn-benches --bin make-general-arms`",
            arm.stem
        );
    }
}

#[test]
fn the_arms_are_general_and_physical() {
    let half_pi = std::f64::consts::FRAC_PI_2;
    for arm in &ARMS {
        let spec = load_spec(arm.stem).unwrap();
        assert!(!spec.allow_nonphysical, "{}", arm.stem);
        assert_eq!(spec.dof(), arm.joints.len());
        for (name, t) in [("base", &spec.base), ("tool", &spec.tool)] {
            let r = t.rotation;
            let off_diagonal = (0..3)
                .flat_map(|i| (0..3).filter(move |&j| j != i).map(move |j| r[i][j].abs()))
                .fold(0.0, f64::max);
            assert!(
                off_diagonal > 0.1,
                "{} {name} is not rotated: {r:?}",
                arm.stem
            );
        }
        for (i, joint) in spec.joints.iter().enumerate() {
            let Geometry::Dh { alpha, .. } = joint.geometry else {
                panic!("{} joint {}: not a DH row", arm.stem, i + 1);
            };
            let alpha = alpha.value();
            let nearest = (alpha / half_pi).round() * half_pi;
            assert!(
                (alpha - nearest).abs() >= 0.2,
                "{} joint {}: twist {alpha}",
                arm.stem,
                i + 1
            );
            let m = joint.link.inertia;
            let tensor = [m[0][0], m[1][1], m[2][2], m[0][1], m[0][2], m[1][2]];
            assert!(
                tensor[3..].iter().all(|p| p.abs() > 1e-6),
                "{} joint {}: {tensor:?}",
                arm.stem,
                i + 1
            );
            assert!(physical(tensor), "{} joint {}", arm.stem, i + 1);
        }
    }
}
