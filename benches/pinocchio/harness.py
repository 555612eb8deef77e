"""Check Pinocchio against the references on the project's robots, then time it.

    .venv/bin/python harness.py [--repetitions N] [--check-only] [--builds native,generic] [--output results.json]

Converts robots/<robot>.toml into the chain Pinocchio builds (spec_to_model),
writes it with its reference cases (references) to build/robots/<robot>.txt,
runs each build of bench.cpp that setup.sh made (build/bench: -march=native;
build/bench-generic: generic x86-64) on them, prints a table of the checks and of
ns/call per build, and writes the JSON results (not with --check-only). Exits 1 when
any check is above its tolerance: a robot that fails is not timed.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path

import numpy as np

from references import Case, errata_case, fixture_cases
from spec_to_model import PinModel, load_spec

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
BUILD = HERE / "build"
QUANTITIES = ["rnea", "crba", "gravity", "coriolis", "nle", "fkine", "jacobian",
              "aba", "minverse", "rnea_derivatives", "aba_derivatives"]
# build name -> executable (setup.sh's BUILDS)
BUILDS = {"native": BUILD / "bench", "generic": BUILD / "bench-generic"}


@dataclass
class Robot:
    """A robot of the comparison: its spec, its references, whether it is timed."""

    id: str
    spec: str
    fixture: str  # reference values, relative to the repository root
    timed: bool
    errata: bool = False


ROBOTS = [
    Robot("rpr", "rpr.toml", "tests/fixtures/rpr.json", timed=True, errata=True),
    Robot("puma560", "puma560.toml", "tests/fixtures/puma560.json", timed=True),
    Robot("puma560_nodrive", "puma560_nodrive.toml", "tests/fixtures/puma560_nodrive.json", timed=False),
    Robot("stanford", "stanford.toml", "tests/fixtures/stanford.json", timed=True),
    Robot("panda", "panda.toml", "tests/fixtures/panda.json", timed=True),
    Robot("pendulum", "pendulum.toml", "tests/fixtures/pendulum.json", timed=False),  # exercises a rotated [base]
    # The seeded random arms: no toolbox model exists, so their references are
    # symdyn's numeric model (make-general-arms), the other independent implementation.
    Robot("general6", "general6.toml", "benches/pinocchio/references/general6.json", timed=True),
    Robot("general7", "general7.toml", "benches/pinocchio/references/general7.json", timed=True),
]


def _numbers(values) -> str:
    return " ".join(repr(float(x)) for x in np.asarray(values, dtype=float).ravel())


def _placement(t: np.ndarray) -> str:
    return _numbers(np.concatenate([t[:3, :3].ravel(), t[:3, 3]]))


def write_robot_file(path: Path, robot_id: str, model: PinModel, cases: list[Case]) -> None:
    """The plain-text format bench.cpp reads (see read_robot there)."""
    lines = [f"robot {robot_id}", f"dof {model.dof}", f"gravity {_numbers(model.gravity)}"]
    for j in model.joints:
        kind = "R" if j.kind == "revolute" else "P"
        lines.append(
            f"joint {j.name} {kind} {_placement(j.placement)} {_numbers([j.mass])} {_numbers(j.com)} "
            f"{_numbers(j.inertia)} {_placement(j.body_placement)} {_numbers([j.armature])}"
        )
    lines.append(f"ee {_placement(model.ee_placement)}")
    for c in cases:
        lines.append(f"case {c.source} {c.tolerance!r}")
        lines += [f"q {_numbers(c.q)}", f"qd {_numbers(c.qd)}", f"qdd {_numbers(c.qdd)}"]
        lines += [f"{key} {_numbers(value)}" for key, value in c.expected.items()]
        lines.append("end")
    lines.append("endrobot")
    path.write_text("\n".join(lines) + "\n")


def run_bench(build: str, files: list[Path], check_only: bool, repetitions: int) -> tuple[list[dict], list[dict], int]:
    """Runs one build of the bench, echoes its output, parses its check and time records."""
    command = [str(BUILDS[build]), "--repetitions", str(repetitions)]
    if check_only:
        command.append("--check-only")
    proc = subprocess.run(command + [str(f) for f in files], capture_output=True, text=True)
    if proc.stderr:
        sys.stderr.write(proc.stderr)
    checks, times = [], []
    for line in proc.stdout.splitlines():
        fields = line.split()
        if fields and fields[0] == "check":
            robot, source, quantity, diff, tol, cases, status = fields[1:]
            checks.append(
                dict(build=build, robot=robot, source=source, quantity=quantity, max_abs_diff=float(diff),
                     tolerance=float(tol), cases=int(cases), ok=status == "ok")
            )
        elif fields and fields[0] == "time":
            robot, quantity, median, low, high, wall, calls = fields[1:]
            times.append(
                dict(build=build, robot=robot, quantity=quantity, median_ns=float(median), min_ns=float(low),
                     max_ns=float(high), wall_median_ns=float(wall), calls_per_repetition=int(calls))
            )
        elif line.startswith("#"):
            print(line)
    return checks, times, proc.returncode


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repetitions", type=int, default=15, help="timed repetitions per function (median)")
    parser.add_argument("--check-only", action="store_true", help="check against the references, time nothing")
    parser.add_argument("--builds", default="native,generic",
                        help="comma-separated builds to run (native: build/bench, generic: build/bench-generic)")
    parser.add_argument("--output", type=Path, default=HERE / "results.json")
    args = parser.parse_args()

    builds = [b for b in args.builds.split(",") if b]
    unknown = [b for b in builds if b not in BUILDS]
    if unknown or not builds:
        print(f"error: --builds takes {', '.join(BUILDS)}; found {args.builds!r}", file=sys.stderr)
        return 2
    missing = [str(BUILDS[b]) for b in builds if not BUILDS[b].exists()]
    if missing:
        print(f"error: {', '.join(missing)} missing: run setup.sh first (BUILDS=\"{' '.join(builds)}\")",
              file=sys.stderr)
        return 2
    (BUILD / "robots").mkdir(parents=True, exist_ok=True)
    timed_files, untimed_files = [], []
    for robot in ROBOTS:
        try:
            model = load_spec(ROOT / "robots" / robot.spec)
            cases = fixture_cases(ROOT / robot.fixture, model)
        except KeyError as e:
            print(f"error: {robot.id}: {robot.fixture} has no field {e}", file=sys.stderr)
            return 2
        except (OSError, ValueError) as e:  # SpecError is a ValueError
            print(f"error: {robot.id}: {e}", file=sys.stderr)
            return 2
        if robot.errata:
            cases.append(errata_case())
        path = BUILD / "robots" / f"{robot.id}.txt"
        write_robot_file(path, robot.id, model, cases)
        (timed_files if robot.timed and not args.check_only else untimed_files).append(path)

    load_before = os.getloadavg()
    checks, times, status = [], [], 0
    for build in builds:
        for files, only in ((untimed_files, True), (timed_files, False)):
            if files:
                c, t, s = run_bench(build, files, only, args.repetitions)
                checks += c
                times += t
                status = max(status, s)

    print(f"\nPinocchio against the references (max |difference| over the cases; identities on 256 random states)")
    print(f"{'build':<8} {'robot':<16} {'source':<22} {'quantity':<18} {'max |diff|':>10} {'tol':>8} {'cases':>5}")
    for c in checks:
        flag = "" if c["ok"] else "   <-- FAIL"
        print(f"{c['build']:<8} {c['robot']:<16} {c['source']:<22} {c['quantity']:<18} {c['max_abs_diff']:>10.2e} "
              f"{c['tolerance']:>8.0e} {c['cases']:>5}{flag}")
    failed = [c for c in checks if not c["ok"]]
    if failed or status != 0:
        print(f"\nFAILED: {len(failed)} check(s) above tolerance (bench exit status {status}); "
              "failing robots were not timed", file=sys.stderr)

    for build in builds:
        mine = [t for t in times if t["build"] == build]
        if not mine:
            continue
        robots = list(dict.fromkeys(t["robot"] for t in mine))
        table = {(t["robot"], t["quantity"]): t["median_ns"] for t in mine}
        print(f"\nPinocchio, {build} build, ns/call (median of repetitions)")
        print(f"{'quantity':<17}" + "".join(f"{r:>10}" for r in robots))
        for q in QUANTITIES:
            print(f"{q:<17}" + "".join(f"{table[(r, q)]:>10.1f}" if (r, q) in table else f"{'-':>10}" for r in robots))

    if args.check_only:
        return 1 if failed or status != 0 else 0
    args.output.write_text(
        json.dumps(
            {
                "pinocchio": pinocchio_version(),
                "compiler": compiler_line(),
                "flags": {b: (BUILD / f"flags-{b}.txt").read_text().strip()
                          for b in builds if (BUILD / f"flags-{b}.txt").exists()},
                "cpu": cpu_model(),
                "date": datetime.now(timezone.utc).isoformat(timespec="seconds"),
                # 1-, 5- and 15-minute load averages before and after timing (a shared machine).
                "load_average": {"before": load_before, "after": os.getloadavg()},
                "checks": checks,
                "times": times,
            },
            indent=1,
        )
        + "\n"
    )
    print(f"\nwrote {args.output}")
    return 1 if failed or status != 0 else 0


def pinocchio_version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("pin")
    except PackageNotFoundError:
        return "unknown"


def compiler_line() -> str:
    try:
        return subprocess.run(["g++", "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    except (OSError, IndexError):
        return "unknown"


if __name__ == "__main__":
    sys.exit(main())
