"""One table: symdyn generated, symdyn numeric, Pinocchio, and the ratios, from one run.

    benches/pinocchio/.venv/bin/python benches/pinocchio/compare.py [--skip-harness] [--skip-cargo]

1. runs harness.py (checks Pinocchio against the references, times it,
   writes results.json); --skip-harness reuses the existing results.json;
2. runs `cargo bench -p symdyn-benches [-- REGEX]` (--skip-cargo reuses the
   criterion results already on disk, --filter REGEX selects benchmarks);
3. reads criterion's results by benchmark id (README.md, "Benchmark ids"):
   every `<criterion dir>/**/new/benchmark.json` gives the id (`full_id`) of
   the `estimates.json` beside it, whose median point estimate is used (ns).

Criterion writes under `$CARGO_TARGET_DIR/criterion` (default `target/`).
Without criterion results only the Pinocchio column is printed, and it says so.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
ROBOTS = ["rpr", "puma560", "stanford", "panda", "general6", "general7"]
# symdyn's benchmark id -> Pinocchio's quantity (the same where not listed)
PINOCCHIO_NAME = {"forward_dynamics": "aba"}
QUANTITIES = ["rnea", "crba", "gravity", "coriolis", "nle", "fkine", "jacobian", "forward_dynamics",
              "minverse", "rnea_derivatives", "aba_derivatives"]
VARIANTS = ["generated", "numeric"]


def criterion_dir() -> Path:
    target = os.environ.get("CARGO_TARGET_DIR")
    return (Path(target) if target else ROOT / "target") / "criterion"


def read_criterion(directory: Path) -> dict[str, float]:
    """full benchmark id -> median ns, for every benchmark criterion has results of."""
    medians = {}
    for meta in directory.glob("**/new/benchmark.json"):
        estimates = meta.with_name("estimates.json")
        if not estimates.exists():
            continue
        full_id = json.loads(meta.read_text())["full_id"]
        medians[full_id] = json.loads(estimates.read_text())["median"]["point_estimate"]
    return medians


def ratio(a: float | None, b: float | None) -> str:
    return f"{a / b:.2f}" if a is not None and b else "-"


def ns(x: float | None) -> str:
    return f"{x:.1f}" if x is not None else "-"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--skip-harness", action="store_true", help="reuse benches/pinocchio/results.json")
    parser.add_argument("--skip-cargo", action="store_true", help="reuse the criterion results on disk")
    parser.add_argument("--filter", metavar="REGEX",
                        help="only criterion benchmarks matching REGEX (passed as `cargo bench ... -- REGEX`)")
    parser.add_argument("--build", default="native", choices=["native", "generic"],
                        help="which of Pinocchio's builds to compare with (default native)")
    parser.add_argument("--wall", action="store_true",
                        help="Pinocchio's wall-clock medians instead of its thread-CPU-time medians")
    args = parser.parse_args()

    results_path = HERE / "results.json"
    if not args.skip_harness:
        venv_python = HERE / ".venv" / "bin" / "python"
        python = str(venv_python) if venv_python.exists() else sys.executable
        status = subprocess.run([python, str(HERE / "harness.py")], cwd=HERE).returncode
        if status != 0:
            print("compare: the Pinocchio harness failed (see above); no table", file=sys.stderr)
            return status
    if not results_path.exists():
        print(f"compare: {results_path} is missing: run harness.py (or drop --skip-harness)", file=sys.stderr)
        return 2
    results = json.loads(results_path.read_text())
    build = args.build
    clock = "wall_median_ns" if args.wall else "median_ns"
    pinocchio = {(t["robot"], t["quantity"]): t[clock] for t in results["times"]
                 if t.get("build", "native") == build}

    if not args.skip_cargo:
        print("\nrunning cargo bench -p symdyn-benches ...", flush=True)
        command = ["cargo", "bench", "-p", "symdyn-benches"] + (["--", args.filter] if args.filter else [])
        status = subprocess.run(command, cwd=ROOT).returncode
        if status != 0:
            print(f"compare: cargo bench failed with status {status}; using whatever criterion results exist",
                  file=sys.stderr)
    symdyn = read_criterion(criterion_dir())
    ours = {key: value for key, value in symdyn.items() if key.count("/") == 2}
    have_symdyn = any(f"{r}/{q}/{v}" in ours for r in ROBOTS for q in QUANTITIES for v in VARIANTS)

    flags = results["flags"]
    flags = flags.get(build, "?") if isinstance(flags, dict) else flags
    print(f"\nns/call on {results['cpu']}; Pinocchio {results['pinocchio']}, {build} build ({flags})")
    print(f"Pinocchio: median {'wall-clock' if args.wall else 'thread CPU'} time of its repetitions; "
          "symdyn: criterion's median (thread CPU time unless SYMDYN_BENCH_CLOCK=wall); "
          "for both symdyn builds and the op-count limits: cargo run -p symdyn-benches --bin bench_table")
    if not have_symdyn:
        print(f"no criterion results with ids <robot>/<quantity>/<generated|numeric> under {criterion_dir()}: "
              "Pinocchio only")
        print(f"{'robot':<10} {'quantity':<17} {'Pinocchio':>10}")
        for r in ROBOTS:
            for q in QUANTITIES:
                if (r, PINOCCHIO_NAME.get(q, q)) in pinocchio:
                    print(f"{r:<10} {q:<17} {ns(pinocchio[(r, PINOCCHIO_NAME.get(q, q))]):>10}")
        return 0

    print(f"{'robot':<10} {'quantity':<17} {'generated':>10} {'numeric':>10} {'Pinocchio':>10} "
          f"{'gen/num':>8} {'gen/pin':>8} {'num/pin':>8}")
    for r in ROBOTS:
        for q in QUANTITIES:
            gen, num = ours.get(f"{r}/{q}/generated"), ours.get(f"{r}/{q}/numeric")
            pin = pinocchio.get((r, PINOCCHIO_NAME.get(q, q)))
            if gen is None and num is None and pin is None:
                continue
            print(f"{r:<10} {q:<17} {ns(gen):>10} {ns(num):>10} {ns(pin):>10} "
                  f"{ratio(gen, num):>8} {ratio(gen, pin):>8} {ratio(num, pin):>8}")
    missing = [f"{r}/{q}/{v}" for r in ROBOTS for q in QUANTITIES for v in VARIANTS
               if f"{r}/{q}/{v}" not in ours and (r, PINOCCHIO_NAME.get(q, q)) in pinocchio]
    if missing:
        print(f"\nno criterion result for: {', '.join(missing)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
