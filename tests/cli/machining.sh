#!/usr/bin/env bash
# CLI behaviour of `pkm machining` (and `pkm reproduce seed001` when the reproduce command exists):
# outputs, header, summary keys, exit codes and no partial output on bad input.
# Usage: bash machining.sh <path-to-pkm> <source-dir>
set -u
PKM="$1"
SRC="${2:-.}"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
fail=0
check() {  # check NAME CONDITION...
  local name="$1"; shift
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; fail=1; fi
}
expect_exit() {  # expect_exit CODE NAME -- ARGS...
  local code="$1" name="$2"; shift 3
  "$PKM" "$@" >"$TMP/out.txt" 2>"$TMP/err.txt"
  local rc=$?
  if [ "$rc" -eq "$code" ] && [ -s "$TMP/err.txt" ]; then
    echo "ok   $name (exit $rc: $(head -c 160 "$TMP/err.txt" | tr '\n' ' '))"
  else
    echo "FAIL $name: exit $rc, expected $code; stderr: $(cat "$TMP/err.txt")"; fail=1
  fi
}

# --- a good run ---
"$PKM" machining --machine 3ptt-2r --case nominal --out "$TMP/nominal" >"$TMP/run.txt" 2>&1
check "nominal run exits 0" test $? -eq 0
for f in trajectory.csv summary.json surface_path.png path_plan.png z_time.png efforts.png effort_split.png coupling.png; do
  check "nominal/$f written" test -s "$TMP/nominal/$f"
done
header="$(head -n 1 "$TMP/nominal/trajectory.csv")"
check "trajectory header" bash -c "[[ '$header' == t,tcp_x,tcp_y,tcp_z,x,y,z,th1,th2,s1,s2,s3,F1,F2,F3,T_C,T_A,v1,v2,v3,* ]]"
for col in grav_F1 inert_F1 cor_F1 cut_F1 kM_s1_s2 kM_C_A Ftool_z P_residual_W; do
  check "column $col" grep -q ",$col," <<<"$header,"
done
rows=$(($(wc -l <"$TMP/nominal/trajectory.csv") - 1))
check "about 18600 samples (got $rows)" test "$rows" -gt 18000 -a "$rows" -lt 19000
for key in peak_power_W power_balance_residual_W ranges shares coupling max_normalized; do
  check "summary key $key" grep -q "\"$key\"" "$TMP/nominal/summary.json"
done
check "PNG signature" bash -c "head -c 8 '$TMP/nominal/efforts.png' | od -An -c | grep -q 'P   N   G'"
check "no staging folder left" bash -c "! ls -A '$TMP' | grep -q pkm-tmp"

# --- bad input: exit 2, nothing written ---
expect_exit 2 "unknown case" -- machining --machine 3ptt-2r --case slow --out "$TMP/bad1"
check "unknown case leaves no output" test ! -e "$TMP/bad1"
expect_exit 2 "unknown machine" -- machining --machine 9ptt --case nominal --out "$TMP/bad2"
check "unknown machine leaves no output" test ! -e "$TMP/bad2"
expect_exit 2 "missing machine file" -- machining --machine "$TMP/none.yaml" --case nominal --out "$TMP/bad3"
check "missing machine file leaves no output" test ! -e "$TMP/bad3"
expect_exit 2 "ripple out of range" -- machining --machine 3ptt-2r --case nominal --ripple 1.5 --out "$TMP/bad4"
check "bad ripple leaves no output" test ! -e "$TMP/bad4"
expect_exit 2 "missing --out" -- machining --machine 3ptt-2r --case nominal
touch "$TMP/afile"
expect_exit 2 "--out is a file" -- machining --machine 3ptt-2r --case nominal --out "$TMP/afile"
check "no staging folder left after errors" bash -c "! ls -A '$TMP' | grep -q pkm-tmp"

# --- machine files ---
"$PKM" machining --machine "$SRC/machines/dedicated/3ptt-2r.yaml" --case fast --out "$TMP/file_fast" >/dev/null 2>&1
check "machine file run exits 0" test $? -eq 0
"$PKM" machining --machine 3ptt-2r --case fast --out "$TMP/builtin_fast" >/dev/null 2>&1
check "machine file = built-in (fast summary)" bash -c \
  "diff <(grep -v '\"machine\"' '$TMP/file_fast/summary.json') <(grep -v '\"machine\"' '$TMP/builtin_fast/summary.json')"
# Saddle stroke 0..850 mm: the nominal path needs s up to 957 mm -> unreachable, exit 3.
sed 's/^  # stroke: \[0, 850\].*/  stroke: [0, 850]/' "$SRC/machines/dedicated/3ptt-2r.yaml" >"$TMP/stroke.yaml"
check "stroke line enabled" grep -q "^  stroke: \[0, 850\]" "$TMP/stroke.yaml"
expect_exit 3 "path outside the saddle stroke" -- machining --machine "$TMP/stroke.yaml" --case nominal --out "$TMP/bad5"
check "unreachable path leaves no output" test ! -e "$TMP/bad5"
sed 's/^  link_length:/  link_lenght:/' "$SRC/machines/dedicated/3ptt-2r.yaml" >"$TMP/typo.yaml"
expect_exit 2 "machine file with a typo" -- machining --machine "$TMP/typo.yaml" --case nominal --out "$TMP/bad6"
check "bad machine file leaves no output" test ! -e "$TMP/bad6"
check "no staging folder left after pose error" bash -c "! ls -A '$TMP' | grep -q pkm-tmp"

# --- pkm reproduce seed001 (if the reproduce subcommand is built) ---
if "$PKM" --help 2>/dev/null | grep -qE "^ +reproduce"; then
  "$PKM" reproduce seed001 --out "$TMP/seed001" >"$TMP/rep.txt" 2>&1
  check "reproduce seed001 exits 0" test $? -eq 0
  for f in report.md seed001.json nominal/summary.json fast/trajectory.csv 3axis/efforts.png; do
    check "seed001/$f written" test -s "$TMP/seed001/$f"
  done
  check "report links figures" grep -q "nominal/efforts.png" "$TMP/seed001/report.md"
else
  echo "skip reproduce seed001 (no reproduce subcommand in this build)"
fi

exit $fail
