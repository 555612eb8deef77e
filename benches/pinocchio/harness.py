"""Check Pinocchio against the references on the project's robots, then time it.

    .venv/bin/python harness.py [--repetitions N] [--check-only] [--output results.json]

Converts robots/<robot>.toml into the chain Pinocchio builds (spec_to_model),
writes it with its reference cases (references) to build/robots/<robot>.txt,
runs build/bench (bench.cpp, built by setup.sh) on them, prints a table of the
checks and of ns/call, and writes the JSON results (not with --check-only). Exits 1 when any check is
above its tolerance: a robot that fails is not timed.
"""

from __future__ import annotations

import argparse
import json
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
QUANTITIES = ["rnea", "crba", "gravity", "coriolis", "nle", "fkine", "jacobian"]


@dataclass
class Robot:
    """A robot of the comparison: its spec, its references, whether it is timed."""

    id: str
    spec: str
    fixture: str
    timed: bool
    errata: bool = False


ROBOTS = [
    Robot("rpr", "rpr.toml", "rpr.json", timed=True, errata=True),
    Robot("puma560", "puma560.toml", "puma560.json", timed=True),
    Robot("puma560_nodrive", "puma560_nodrive.toml", "puma560_nodrive.json", timed=False),
    Robot("stanford", "stanford.toml", "stanford.json", timed=True),
    Robot("panda", "panda.toml", "panda.json", timed=True),
    Robot("pendulum", "pendulum.toml", "pendulum.json", timed=False),  # exercises a rotated [base]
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


def run_bench(files: list[Path], check_only: bool, repetitions: int) -> tuple[list[dict], list[dict], int]:
    """Runs build/bench, echoes its output, parses its check and time records."""
    command = [str(BUILD / "bench"), "--repetitions", str(repetitions)]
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
                dict(robot=robot, source=source, quantity=quantity, max_abs_diff=float(diff),
                     tolerance=float(tol), cases=int(cases), ok=status == "ok")
            )
        elif fields and fields[0] == "time":
            robot, quantity, median, low, high, wall, calls = fields[1:]
            times.append(
                dict(robot=robot, quantity=quantity, median_ns=float(median), min_ns=float(low),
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
    parser.add_argument("--output", type=Path, default=HERE / "results.json")
    args = parser.parse_args()

    if not (BUILD / "bench").exists():
        print(f"error: {BUILD / 'bench'} is missing: run setup.sh first", file=sys.stderr)
        return 2
    (BUILD / "robots").mkdir(parents=True, exist_ok=True)
    timed_files, untimed_files = [], []
    for robot in ROBOTS:
        try:
            model = load_spec(ROOT / "robots" / robot.spec)
            cases = fixture_cases(ROOT / "tests" / "fixtures" / robot.fixture, model)
        except KeyError as e:
            print(f"error: {robot.id}: tests/fixtures/{robot.fixture} has no field {e}", file=sys.stderr)
            return 2
        except (OSError, ValueError) as e:  # SpecError is a ValueError
            print(f"error: {robot.id}: {e}", file=sys.stderr)
            return 2
        if robot.errata:
            cases.append(errata_case())
        path = BUILD / "robots" / f"{robot.id}.txt"
        write_robot_file(path, robot.id, model, cases)
        (timed_files if robot.timed and not args.check_only else untimed_files).append(path)

    checks, times, status = [], [], 0
    for files, only in ((untimed_files, True), (timed_files, False)):
        if files:
            c, t, s = run_bench(files, only, args.repetitions)
            checks += c
            times += t
            status = max(status, s)

    print(f"\nPinocchio against the references (max |difference| over the cases; identities on 256 random states)")
    print(f"{'robot':<16} {'source':<22} {'quantity':<18} {'max |diff|':>10} {'tol':>8} {'cases':>5}")
    for c in checks:
        flag = "" if c["ok"] else "   <-- FAIL"
        print(f"{c['robot']:<16} {c['source']:<22} {c['quantity']:<18} {c['max_abs_diff']:>10.2e} "
              f"{c['tolerance']:>8.0e} {c['cases']:>5}{flag}")
    failed = [c for c in checks if not c["ok"]]
    if failed or status != 0:
        print(f"\nFAILED: {len(failed)} check(s) above tolerance (bench exit status {status}); "
              "failing robots were not timed", file=sys.stderr)

    if times:
        robots = list(dict.fromkeys(t["robot"] for t in times))
        table = {(t["robot"], t["quantity"]): t["median_ns"] for t in times}
        print("\nPinocchio, ns/call (median of repetitions)")
        print(f"{'quantity':<10}" + "".join(f"{r:>10}" for r in robots))
        for q in QUANTITIES:
            print(f"{q:<10}" + "".join(f"{table[(r, q)]:>10.1f}" if (r, q) in table else f"{'-':>10}" for r in robots))

    if args.check_only:
        return 1 if failed or status != 0 else 0
    args.output.write_text(
        json.dumps(
            {
                "pinocchio": pinocchio_version(),
                "compiler": compiler_line(),
                "flags": (BUILD / "flags.txt").read_text().strip() if (BUILD / "flags.txt").exists() else None,
                "cpu": cpu_model(),
                "date": datetime.now(timezone.utc).isoformat(timespec="seconds"),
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
