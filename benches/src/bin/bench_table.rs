//! Prints the Markdown tables of the benchmark results: the generated code
//! and the numeric model per quantity and robot in both builds (the release
//! profile as it is, and `-C target-cpu=native`), each with its op-count
//! limit; then every row Pinocchio was timed on by `benches/pinocchio/`
//! (both of its builds), with the speed-up and the target of issues 11/12.
//!
//! ```sh
//! cargo bench -p symdyn-benches -- --warm-up-time 1 --measurement-time 3
//! RUSTFLAGS="-C target-cpu=native" CRITERION_HOME="$PWD/target/native/criterion" \
//!     cargo bench -p symdyn-benches --target x86_64-unknown-linux-gnu -- --warm-up-time 1 --measurement-time 3
//! cargo run --release -p symdyn-benches --bin core_throughput
//! cargo run --release -p symdyn-core --example sin_cos_timing
//! cargo run -p symdyn-benches --bin bench_table -- --ns-per-op 0.14 --ns-per-sincos 10.8 \
//!     --ns-per-sincos-array 2=12.0,3=16.6,4=18.0,5=20.9,6=21.7,7=32.1
//! ```
//!
//! Options: `--release DIR` (default `$CARGO_TARGET_DIR/criterion` or
//! `target/criterion`), `--native DIR` (default `target/native/criterion`;
//! for both, `DIR,DIR,…` takes each benchmark's least median over several
//! runs' result directories: on a shared machine disturbances only add
//! time),
//! `--pinocchio FILE` (default `benches/pinocchio/results.json`; `FILE,FILE,…`
//! takes each cell's least median over several harness runs, as for ours),
//! `--ns-per-op X --ns-per-sincos Y` (this core's scalar throughput, from
//! `core_throughput`: the limit columns are `(mul + add + div) · X`, a
//! bound for scalar code, and that `+ trig · Y`, an estimate that assumes
//! no overlap of `sin_cos` with arithmetic; omitted without them),
//! `--ns-per-sincos-array N=ns,…` (one `sin_cos_array` call of N angles,
//! from `symdyn-core`'s `sin_cos_timing` example: the generated code
//! computes all of a function's joint angles in one such call, so with it
//! the estimate adds that call's cost instead of N · Y).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use serde_json::Value;
use symdyn::OpCount;
use symdyn_benches::criterion_results::{default_dir, medians};
use symdyn_benches::references::PINOCCHIO_TARGETS;
use symdyn_benches::robots::ROBOTS;
use symdyn_robots::{General6, General7, Panda, Puma560, Rpr, Stanford};

/// Benchmark quantity ids, their labels, and Pinocchio's name for the same
/// quantity where the harness times it.
const QUANTITIES: [(&str, &str, Option<&str>); 14] = [
    ("rnea", "τ(q, q̇, q̈)", Some("rnea")),
    ("crba", "B(q)", Some("crba")),
    ("gravity", "g(q)", Some("gravity")),
    ("coriolis", "C(q, q̇)", Some("coriolis")),
    ("coriolis_torque", "C(q, q̇) q̇", None),
    ("nle", "C q̇ + g (+ τ_f)", Some("nle")),
    ("fkine", "fkine", Some("fkine")),
    ("jacobian", "J(q)", Some("jacobian")),
    ("jacobian_dot", "J̇(q, q̇)", None),
    ("forward_dynamics", "q̈(q, q̇, τ)", Some("aba")),
    ("minverse", "B⁻¹(q)", Some("minverse")),
    ("rnea_derivatives", "∂τ/∂q, ∂τ/∂q̇", Some("rnea_derivatives")),
    (
        "aba_derivatives",
        "∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ",
        Some("aba_derivatives"),
    ),
    ("regressor", "Y(q, q̇, q̈)", None),
];

/// The operation count of the generated function each timed quantity calls
/// (its `*_OPS` constant; `jacobian_dot` and the rest one function each).
macro_rules! op_counts {
    ($($robot:ty => $id:literal),* $(,)?) => {
        vec![$(($id, [
            ("rnea", <$robot>::INVERSE_DYNAMICS_OPS),
            ("crba", <$robot>::MASS_MATRIX_OPS),
            ("gravity", <$robot>::GRAVITY_OPS),
            ("coriolis", <$robot>::CORIOLIS_OPS),
            ("coriolis_torque", <$robot>::CORIOLIS_TORQUE_OPS),
            // n = inverse_dynamics(q, q̇, 0): the same code as τ.
            ("nle", <$robot>::INVERSE_DYNAMICS_OPS),
            ("fkine", <$robot>::FKINE_OPS),
            ("jacobian", <$robot>::JACOBIAN_OPS),
            ("jacobian_dot", <$robot>::JACOBIAN_DOT_OPS),
            ("forward_dynamics", <$robot>::FORWARD_DYNAMICS_OPS),
            ("minverse", <$robot>::MASS_MATRIX_INVERSE_OPS),
            ("rnea_derivatives", <$robot>::INVERSE_DYNAMICS_DERIVATIVES_OPS),
            ("aba_derivatives", <$robot>::FORWARD_DYNAMICS_DERIVATIVES_OPS),
            ("regressor", <$robot>::REGRESSOR_OPS),
        ])),*]
    };
}

struct Options {
    release: PathBuf,
    native: PathBuf,
    pinocchio: PathBuf,
    ns_per_op: Option<f64>,
    ns_per_sincos: Option<f64>,
    ns_per_sincos_array: BTreeMap<u32, f64>,
}

fn options() -> Result<Options, String> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut o = Options {
        release: default_dir(),
        native: root.join("target/native/criterion"),
        pinocchio: root.join("benches/pinocchio/results.json"),
        ns_per_op: None,
        ns_per_sincos: None,
        ns_per_sincos_array: BTreeMap::new(),
    };
    let mut args = std::env::args().skip(1);
    while let Some(flag) = args.next() {
        let value = args.next().ok_or_else(|| format!("{flag} needs a value"))?;
        let number = || {
            value
                .parse::<f64>()
                .map_err(|_| format!("{flag}: not a number: {value}"))
        };
        match flag.as_str() {
            "--release" => o.release = PathBuf::from(&value),
            "--native" => o.native = PathBuf::from(&value),
            "--pinocchio" => o.pinocchio = PathBuf::from(&value),
            "--ns-per-op" => o.ns_per_op = Some(number()?),
            "--ns-per-sincos" => o.ns_per_sincos = Some(number()?),
            "--ns-per-sincos-array" => o.ns_per_sincos_array = sincos_array_costs(&value)?,
            _ => return Err(format!("unknown option {flag}")),
        }
    }
    Ok(o)
}

/// `2=12.0,6=21.7`: the cost of one `sin_cos_array` call per number of angles.
fn sincos_array_costs(value: &str) -> Result<BTreeMap<u32, f64>, String> {
    value
        .split(',')
        .map(|pair| {
            let bad = || format!("--ns-per-sincos-array: expected N=ns, found {pair:?}");
            let (n, t) = pair.split_once('=').ok_or_else(bad)?;
            Ok((
                n.trim().parse().map_err(|_| bad())?,
                t.trim().parse().map_err(|_| bad())?,
            ))
        })
        .collect()
}

/// Criterion medians under `dirs` (comma-separated), each benchmark's least
/// over them; a directory that does not exist contributes nothing.
fn results(dirs: &Path) -> Result<BTreeMap<String, f64>, String> {
    let mut runs = Vec::new();
    for dir in dirs.to_string_lossy().split(',').map(Path::new) {
        if dir.is_dir() {
            runs.extend(medians(dir)?);
        }
    }
    Ok(least(runs))
}

/// Pinocchio's thread-CPU medians from the harness's `results.json` files
/// (comma-separated), each cell's least over them: `(robot, quantity, build)
/// → ns` (a record without `build` is `native`, the only build of older
/// harness runs). A file that does not exist contributes nothing.
fn pinocchio(paths: &Path) -> Result<BTreeMap<Cell, f64>, String> {
    let mut runs = Vec::new();
    for path in paths.to_string_lossy().split(',').map(Path::new) {
        if path.is_file() {
            runs.extend(pinocchio_run(path)?);
        }
    }
    Ok(least(runs))
}

/// Each key's least time over several runs (disturbances only add time).
fn least<K: Ord>(times: impl IntoIterator<Item = (K, f64)>) -> BTreeMap<K, f64> {
    let mut least = BTreeMap::new();
    for (key, ns) in times {
        least
            .entry(key)
            .and_modify(|m: &mut f64| *m = m.min(ns))
            .or_insert(ns);
    }
    least
}

/// A Pinocchio cell: `(robot, quantity, build)`.
type Cell = (String, String, String);

/// The cells of one harness run's `results.json`.
fn pinocchio_run(path: &Path) -> Result<Vec<(Cell, f64)>, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let json: Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let times = json
        .get("times")
        .and_then(Value::as_array)
        .ok_or_else(|| format!("{}: no `times` list", path.display()))?;
    let mut out = Vec::new();
    for t in times {
        let field = |k: &str| t.get(k).and_then(Value::as_str).map(str::to_owned);
        let (Some(robot), Some(quantity), Some(ns)) = (
            field("robot"),
            field("quantity"),
            t.get("median_ns").and_then(Value::as_f64),
        ) else {
            return Err(format!("{}: malformed time record {t}", path.display()));
        };
        let build = field("build").unwrap_or_else(|| "native".into());
        out.push(((robot, quantity, build), ns));
    }
    Ok(out)
}

fn ns(x: Option<f64>) -> String {
    x.map_or("–".into(), |v| {
        if v >= 100.0 {
            format!("{v:.0}")
        } else {
            format!("{v:.1}")
        }
    })
}

fn times(a: Option<f64>, b: Option<f64>) -> String {
    match (a, b) {
        (Some(a), Some(b)) if b > 0.0 => format!("{:.1}×", a / b),
        _ => "–".into(),
    }
}

/// The op-count limits of one call, formatted `flops / flops + trig`: every
/// counted operation at this core's scalar throughput (a bound: scalar code
/// cannot be faster), then plus every `sin_cos` at its measured cost (an
/// estimate: out-of-order execution overlaps some of it with arithmetic,
/// and a call whose sine or cosine is unused costs less). Two angles or
/// more are one `sin_cos_array` call in the generated code: its measured
/// cost for that many angles when given.
fn limit(ops: Option<OpCount>, o: &Options) -> String {
    let (Some(ops), Some(per_op), Some(per_trig)) = (ops, o.ns_per_op, o.ns_per_sincos) else {
        return "–".into();
    };
    let flops = f64::from(ops.mul + ops.add + ops.div) * per_op;
    let trig = match o.ns_per_sincos_array.get(&ops.trig) {
        Some(array) if ops.trig >= 2 => *array,
        _ => f64::from(ops.trig) * per_trig,
    };
    format!("{} / {}", ns(Some(flops)), ns(Some(flops + trig)))
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bench_table: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<(), String> {
    let o = options()?;
    let (release, native) = (results(&o.release)?, results(&o.native)?);
    if release.is_empty() && native.is_empty() {
        return Err(format!(
            "no criterion results under {} or {}",
            o.release.display(),
            o.native.display()
        ));
    }
    let pin = pinocchio(&o.pinocchio)?;
    let counts = op_counts!(
        Rpr => "rpr", Puma560 => "puma560", Stanford => "stanford", Panda => "panda",
        General6 => "general6", General7 => "general7",
    );
    let ops = |robot: &str, quantity: &str| {
        counts
            .iter()
            .find(|(r, _)| *r == robot)
            .and_then(|(_, c)| c.iter().find(|(q, _)| *q == quantity))
            .map(|(_, ops)| *ops)
    };
    let get = |set: &BTreeMap<String, f64>, robot: &str, quantity: &str, variant: &str| {
        set.get(&format!("{robot}/{quantity}/{variant}")).copied()
    };

    println!(
        "median thread CPU time per call [ns]: generated and numeric, release / native build; \
         op-count limit, flops / flops + sin_cos\n"
    );
    for (robot, _) in ROBOTS {
        println!("**{robot}**\n");
        println!("| quantity | generated | numeric | limit: flops / + sin_cos |");
        println!("|---|---:|---:|---:|");
        for (quantity, label, _) in QUANTITIES {
            let cell = |variant| {
                format!(
                    "{} / {}",
                    ns(get(&release, robot, quantity, variant)),
                    ns(get(&native, robot, quantity, variant))
                )
            };
            println!(
                "| {label} | {} | {} | {} |",
                cell("generated"),
                cell("numeric"),
                limit(ops(robot, quantity), &o)
            );
        }
        println!();
    }

    if pin.is_empty() {
        println!("(no Pinocchio results at {})", o.pinocchio.display());
        return Ok(());
    }
    println!(
        "against Pinocchio (its `-march=native` and generic x86-64 builds, same machine) [ns]; \
         speed-up = Pinocchio native ÷ generated\n"
    );
    println!(
        "| robot | quantity | generated release | generated native | limit: flops / + sin_cos | Pinocchio native | Pinocchio generic | speed-up release | speed-up native | target |"
    );
    println!("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    let rows: Vec<_> = QUANTITIES
        .iter()
        .filter_map(|(q, label, p)| p.map(|p| (*q, *label, p)))
        .collect();
    for (robot, _) in ROBOTS {
        for (quantity, label, pin_name) in &rows {
            let pin_of = |build: &str| {
                pin.get(&(robot.to_string(), pin_name.to_string(), build.to_string()))
                    .copied()
            };
            let (pn, pg) = (pin_of("native"), pin_of("generic"));
            if pn.is_none() && pg.is_none() {
                continue;
            }
            let (gr, gn) = (
                get(&release, robot, quantity, "generated"),
                get(&native, robot, quantity, "generated"),
            );
            let target = PINOCCHIO_TARGETS
                .iter()
                .find(|(r, q, _)| *r == robot && q == quantity)
                .map_or("–".into(), |(_, _, t)| format!("≥ {t}×"));
            println!(
                "| {robot} | {label} | {} | {} | {} | {} | {} | {} | {} | {target} |",
                ns(gr),
                ns(gn),
                limit(ops(robot, quantity), &o),
                ns(pn),
                ns(pg),
                times(pn, gr),
                times(pn, gn),
            );
        }
    }
    Ok(())
}
