//! The pairing the benchmarks time is right: each generated robot agrees
//! with the numeric model built from the spec file the benchmark loads, on
//! the benchmark's own states, for every row (what `benches/dynamics.rs`
//! checks before timing, here run in CI).

use symdyn_benches::agreement::{self, differences, regressor_difference};
use symdyn_benches::robots::numeric;
use symdyn_benches::states::{SEED, states};
use symdyn_model::{NumericModel, RegressorModel, RobotModel};
use symdyn_robots::{General6, General7, Panda, Puma560, Rpr, Stanford};

fn agree<G, const N: usize, const P: usize>(file: &str, generated: &G)
where
    G: RobotModel<N> + RegressorModel<N, P>,
    NumericModel<N>: RegressorModel<N, P>,
{
    let model: NumericModel<N> = numeric(file).unwrap();
    let kinds: Vec<_> = model.spec().joints.iter().map(|j| j.kind).collect();
    let states = states::<N>(&kinds, SEED);
    let mut d = differences(generated, &model, &states[..32]);
    d.push((
        "regressor",
        regressor_difference::<_, N, P>(generated, &model, &states[..32]),
    ));
    d.extend(agreement::derivative_differences(
        generated,
        &model,
        &states[..32],
    ));
    assert_eq!(d.len(), 14);
    agreement::check(file, &d).unwrap();
}

#[test]
fn every_generated_robot_agrees_with_its_numeric_model_on_the_benchmark_states() {
    agree::<_, 3, 30>("rpr", &Rpr);
    agree::<_, 6, 60>("puma560", &Puma560);
    agree::<_, 6, 60>("stanford", &Stanford);
    agree::<_, 7, 70>("panda", &Panda);
    agree::<_, 6, 60>("general6", &General6);
    agree::<_, 7, 70>("general7", &General7);
}
