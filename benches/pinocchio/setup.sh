#!/usr/bin/env bash
# Creates benches/pinocchio/.venv with Pinocchio's PyPI wheel (C++ headers and
# shared libraries, Eigen and Boost as cmeel packages) and builds build/bench
# from bench.cpp with -O3 -march=native. Optional harness, not run in CI.
#
#   bash benches/pinocchio/setup.sh        # ~4 min on 2 cores, most of it g++
#
# Environment: PYTHON (default python3.11), CXX (default g++).
set -euo pipefail

PIN_VERSION=4.1.0      # pin = Pinocchio 4.1.0 (libpinocchio, coal, eigenpy, cmeel-boost 1.90)
EIGEN_VERSION=3.4.1    # cmeel-eigen: the pin wheel links Eigen but ships no Eigen headers

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$here"
python="${PYTHON:-python3.11}"
cxx="${CXX:-g++}"

if [ ! -x .venv/bin/python ]; then
    "$python" -m venv .venv
fi
nice -n 10 .venv/bin/pip install --quiet --disable-pip-version-check \
    "pin==$PIN_VERSION" "cmeel-eigen==$EIGEN_VERSION"

prefix="$(.venv/bin/python -c 'import cmeel; print(cmeel.__path__[0])')"
prefix="${prefix%/cmeel}/cmeel.prefix"
for header in "$prefix/include/pinocchio/config.hpp" "$prefix/include/eigen3/Eigen/Core"; do
    [ -f "$header" ] || { echo "error: $header not found in the venv's cmeel prefix" >&2; exit 1; }
done

# The same compile definitions as pinocchio::pinocchio_headers in the wheel's
# lib/cmake/pinocchio/pinocchioTargets.cmake. Header-only: every algorithm is
# a template compiled here with -march=native and inlined into the timing
# loops, as an application built with Pinocchio would be; the wheel's
# libpinocchio_default.so (explicit instantiations for generic x86-64) is not
# linked, and nothing else from the wheel is needed.
defines="-DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
-DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12"
flags="-std=c++17 -O3 -march=native -DNDEBUG"
mkdir -p build
echo "$cxx $flags $defines" > build/flags.txt
echo "compiling bench.cpp against Pinocchio $PIN_VERSION ($prefix)"
# -Wno-stringop-overread -Wno-maybe-uninitialized -Wno-array-bounds: GCC 12 false positives in
# Eigen's AVX-512 code (inlined from system headers, so -isystem does not hide them).
# shellcheck disable=SC2086
nice -n 10 "$cxx" $flags $defines -Wall -Wno-stringop-overread -Wno-maybe-uninitialized -Wno-array-bounds \
    -isystem "$prefix/include" -isystem "$prefix/include/eigen3" \
    bench.cpp -o build/bench
echo "built $here/build/bench; run: .venv/bin/python harness.py"
