#!/usr/bin/env bash
# Creates benches/pinocchio/.venv with Pinocchio's PyPI wheel (C++ headers and
# shared libraries, Eigen and Boost as cmeel packages) and builds bench.cpp
# twice with -O3: build/bench (-march=native) and build/bench-generic
# (-march=x86-64). Optional harness, not run in CI.
#
#   bash benches/pinocchio/setup.sh                  # ~4 min per build on 2 cores, most of it g++
#   BUILDS=native bash benches/pinocchio/setup.sh    # one build
#
# Environment: PYTHON (default python3.11), CXX (default g++), BUILDS (default "native generic").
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
mkdir -p build
# Two builds of the same source: for this CPU (-march=native, as an
# application tuned for its machine) and for generic x86-64 (the baseline
# rustc targets without `-C target-cpu`), so that each of symdyn's two
# builds is compared with its like. BUILDS="native" builds one.
for build in ${BUILDS:-native generic}; do
    case "$build" in
        native) march="-march=native"; out=build/bench ;;
        generic) march="-march=x86-64 -mtune=generic"; out=build/bench-generic ;;
        *) echo "error: unknown build '$build' (native or generic)" >&2; exit 2 ;;
    esac
    flags="-std=c++17 -O3 $march -DNDEBUG"
    echo "$cxx $flags $defines" > "build/flags-$build.txt"
    echo "compiling bench.cpp against Pinocchio $PIN_VERSION ($prefix), $build: $flags"
    # -Wno-stringop-overread -Wno-maybe-uninitialized -Wno-array-bounds: GCC 12 false positives in
    # Eigen's AVX-512 code (inlined from system headers, so -isystem does not hide them).
    # shellcheck disable=SC2086
    nice -n 10 "$cxx" $flags $defines -Wall -Wno-stringop-overread -Wno-maybe-uninitialized -Wno-array-bounds \
        -isystem "$prefix/include" -isystem "$prefix/include/eigen3" \
        bench.cpp -o "$out"
    echo "built $here/$out"
done
echo "run: .venv/bin/python harness.py"
