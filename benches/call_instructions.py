#!/usr/bin/env python3
"""Instructions per call of every generated function, counted by callgrind.

    python3 benches/call_instructions.py [--binary PATH] [--callgrind-out FILE] [--separate]

Builds `call_instructions` (release, the benchmark's profile) unless --binary
names one, runs it under `valgrind --tool=callgrind`, and prints a Markdown
table: for each robot and function, the instructions of one call of the
`RobotModel` method (inclusive: sin_cos_array and the staged derivatives'
run-time half count), averaged over the calls. Deterministic, unlike the
timings on a shared machine; it sees register copies and spills, not latency.
Needs valgrind (Debian: `apt-get install valgrind`). On a CPU with AVX2 and FMA
the functions take their fused x86-64-v3 path, as they do when timed;
--separate counts the baseline path instead (symdyn::simd::set_fused(false)),
which is also the way out when valgrind cannot decode an instruction of the
fused code (the script then says which function holds it).
"""

import argparse
import collections
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
METHOD = re.compile(
    r"<symdyn_robots::\w+::(\w+) as symdyn_model::robot_model::RobotModel<\d+_usize>>::(\w+)$"
)
ROBOTS = ["Rpr", "Puma560", "Stanford", "Panda", "General6", "General7"]
FUNCTIONS = [
    "inverse_dynamics", "mass_matrix", "gravity", "coriolis", "coriolis_torque", "fkine",
    "jacobian", "jacobian_dot", "forward_dynamics", "mass_matrix_inverse",
    "inverse_dynamics_derivatives", "forward_dynamics_derivatives",
]


def build() -> str:
    subprocess.run(
        ["cargo", "build", "--release", "-p", "symdyn-benches", "--bin", "call_instructions"],
        cwd=ROOT, check=True)
    target = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
    return os.path.join(target, "release", "call_instructions")


def per_call(path: str) -> dict:
    """Inclusive cost and call count per function name, from a callgrind file
    (name compression: `(id) name` defines an id, `(id)` reuses it)."""
    names = {}

    def name(field: str) -> str:
        m = re.match(r"\((\d+)\)(?: (.*))?$", field)
        if not m:
            return field
        if m.group(2) is not None:
            names[m.group(1)] = m.group(2)
        return names.get(m.group(1), m.group(1))

    cost = collections.Counter()
    calls = collections.Counter()
    current, callee = None, None
    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            key, _, value = line.partition("=")
            if key == "fn":
                current = name(value)
            elif key == "cfn":
                callee = name(value)
            elif key in ("fl", "fi", "fe", "cfi", "cfl", "ob", "cob"):
                name(value)
            elif key == "calls":
                calls[callee] += int(value.split()[0])
            elif line and (line[0].isdigit() or line[0] in "+-*"):
                fields = line.split()
                # Self cost, or (the line after `calls=`) the callee's
                # inclusive cost: both are the caller's inclusive total.
                if len(fields) >= 2:
                    cost[current] += int(fields[1])
    return {f: (cost[f], calls[f]) for f in cost if calls[f]}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--binary", help="a built call_instructions (default: build it)")
    parser.add_argument("--callgrind-out", default=os.path.join(ROOT, "target", "call_instructions.callgrind"))
    parser.add_argument("--separate", action="store_true",
                        help="count the separate baseline path, not the fused x86-64-v3 one")
    args = parser.parse_args()
    binary = args.binary or build()
    command = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={args.callgrind_out}", binary]
    run = subprocess.run(command + (["--separate"] if args.separate else []),
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if run.returncode != 0:
        undecoded = [l for l in run.stderr.splitlines()
                     if "unhandled instruction bytes" in l or "Unrecognised instruction" in l
                     or re.search(r"==\d+==\s+at 0x", l)]
        print(f"error: callgrind stopped (exit status {run.returncode})", file=sys.stderr)
        for line in undecoded[:4]:
            print(f"  {line}", file=sys.stderr)
        if undecoded and not args.separate:
            print("valgrind cannot run an instruction of the fused x86-64-v3 code; "
                  "--separate counts the baseline path", file=sys.stderr)
        return 1
    table = {}
    for function, (cost, count) in per_call(args.callgrind_out).items():
        m = METHOD.search(function)
        if m:
            table[(m.group(1), m.group(2))] = cost / count
    print("instructions per call (callgrind, inclusive)\n")
    print("| function | " + " | ".join(ROBOTS) + " |")
    print("|---|" + "---:|" * len(ROBOTS))
    for f in FUNCTIONS:
        cells = [f"{table[(r, f)]:.0f}" if (r, f) in table else "–" for r in ROBOTS]
        print(f"| {f} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
