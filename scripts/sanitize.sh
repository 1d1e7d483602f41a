#!/usr/bin/env bash
# Builds pkm with AddressSanitizer + UndefinedBehaviorSanitizer (PKM_SANITIZE: libstdc++ and
# Eigen assertions on) into ./build-asan and runs the whole CTest suite under them. Any
# sanitizer report stops its program with a stack trace and fails the test. Leaks are
# checked; tests/lsan.supp lists the only suppressed ones (PLplot's cairo driver libraries).
# The minutes-long solid-model FE tests (FeSolid.*) are left out: they exercise gmsh and ccx
# (not instrumented) and pkm code the beam tests already run. Built without -march=native
# (PKM_NATIVE=OFF), as a user may build it: CI runs the suite on a second, plain build too.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
generator=()
command -v ninja >/dev/null 2>&1 && generator=(-G Ninja)
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
if [ ! -f build-asan/CMakeCache.txt ]; then
  cmake -S . -B build-asan "${generator[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE=Debug -DPKM_SANITIZE=ON -DPKM_NATIVE=OFF \
    -DPKM_BUILD_BENCH=OFF
else
  cmake -S . -B build-asan >/dev/null
fi
cmake --build build-asan -j "$(nproc)"
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=0:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS=suppressions=$repo/tests/lsan.supp:print_suppressions=0
cd build-asan
ctest --output-on-failure -j "$(nproc)" --timeout 1800 -E '^FeSolid\.'
