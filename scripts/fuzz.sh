#!/usr/bin/env bash
# Runs the libFuzzer harnesses of fuzz/ (docs/fuzzing.md).
#   scripts/fuzz.sh [SECONDS] [harness...]     (default 600 s each; all harnesses)
# Configures a separate clang build in build-fuzz/ (PKM_FUZZ=ON: ASan + UBSan + libFuzzer),
# builds the harnesses, then runs them ONE AT A TIME for SECONDS each (PKM_FUZZ_RUNS=N stops
# after N executions instead, if sooner), starting from the seeds fuzz/seeds/<harness>/ and the
# regression corpus fuzz/corpus/<harness>/. New coverage goes to build-fuzz/corpus/<harness>/,
# crashes, leaks and slow inputs to fuzz/crashes/<harness>-*, logs to build-fuzz/logs/.
# A crash found: minimise it (build-fuzz/bin/fuzz_<h> -minimize_crash=1 -runs=10000 FILE),
# fix the parser, and add the input to fuzz/corpus/<harness>/ (CTest fuzz.corpus.<harness>).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
all=(format1 expression dedicated states_csv table_csv cli_args)
harnesses=("$@")
[ ${#harnesses[@]} -eq 0 ] && harnesses=("${all[@]}")
if ! [[ "$seconds" =~ ^[1-9][0-9]*$ ]]; then
  echo "fuzz.sh: SECONDS must be a positive whole number, got '$seconds'" >&2
  exit 2
fi
for h in "${harnesses[@]}"; do
  if [[ " ${all[*]} " != *" $h "* ]]; then
    echo "fuzz.sh: no harness '$h' (harnesses: ${all[*]})" >&2
    exit 2
  fi
done

# inputs longer than this are truncated while fuzzing (bytes): machine files are 0.5-9 kB
max_len() {
  case "$1" in
    format1 | dedicated) echo 16384 ;;
    states_csv) echo 4096 ;;
    table_csv) echo 4096 ;;
    *) echo 1024 ;;
  esac
}

launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
if [ ! -f build-fuzz/CMakeCache.txt ]; then
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DPKM_FUZZ=ON \
    -DPKM_BUILD_TESTS=OFF -DPKM_BUILD_BENCH=OFF -DPKM_WITH_MUJOCO=OFF "${launcher[@]}"
fi
cmake --build build-fuzz -j "${PKM_FUZZ_JOBS:-2}" --target "${harnesses[@]/#/fuzz_}"

mkdir -p fuzz/crashes build-fuzz/logs
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for h in "${harnesses[@]}"; do
  mkdir -p "build-fuzz/corpus/$h" "fuzz/seeds/$h" "fuzz/corpus/$h"
  runs=()
  [ -n "${PKM_FUZZ_RUNS:-}" ] && runs=(-runs="$PKM_FUZZ_RUNS")
  dict=()
  [ -f "fuzz/dicts/$h.dict" ] && dict=(-dict="fuzz/dicts/$h.dict")
  echo "== fuzz_$h: ${seconds} s, log build-fuzz/logs/$h.log"
  if ! "build-fuzz/bin/fuzz_$h" -max_total_time="$seconds" "${runs[@]}" -max_len="$(max_len "$h")" \
    -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "${dict[@]}" \
    -artifact_prefix="fuzz/crashes/$h-" "build-fuzz/corpus/$h" "fuzz/seeds/$h" "fuzz/corpus/$h" \
    >"build-fuzz/logs/$h.log" 2>&1; then
    echo "   fuzz_$h FOUND A PROBLEM: see build-fuzz/logs/$h.log and fuzz/crashes/" >&2
    status=1
  fi
  grep -E "^(stat::number_of_executed_units|stat::average_exec_per_sec|stat::peak_rss_mb)" "build-fuzz/logs/$h.log" || true
  grep -E "^#[0-9]+ +DONE" "build-fuzz/logs/$h.log" | tail -1 || true
done
exit $status
