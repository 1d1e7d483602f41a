#!/bin/bash
# pkm fe-check: exit codes and outputs. Usage: fe_check.sh <pkm> <source-dir>
set -u
PKM="$1"
SRC="${2:-$(cd "$(dirname "$0")/../.." && pwd)}"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
expect() {  # expect CODE ARGS...
  local want=$1; shift
  "$PKM" "$@" > "$T/out" 2> "$T/err"
  local got=$?
  [ "$got" = "$want" ] || { cat "$T/err"; fail "pkm $* exited $got, expected $want"; }
}

# a beam check of seed-000 case 3: deck, ccx output and JSON
expect 0 fe-check --machine 2upr-pru --beta 30 --gamma 30 --z 400 --wrench 1,1,1,1000,1000,1000 --out "$T/case3" --json
for f in pkm_fe.inp pkm_fe.dat pkm_fe.log; do [ -s "$T/case3/$f" ] || fail "missing $f"; done
for k in '"fe"' '"analytic"' '"compliance"' '"deformation"' '"model"' '"nodes"' '"elements"' '"solver_seconds"' '"constraint_residual"'; do
  grep -q "$k" "$T/out" || fail "JSON lacks $k"
done
grep -q '"model": "beam"' "$T/out" || fail "model is not beam"
# the text form names both models and the errors
expect 0 fe-check --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 0,0,1,0,0,0 --out "$T/case1"
grep -q "analytic" "$T/out" || fail "no analytic column"
grep -q "worst relative error" "$T/out" || fail "no relative errors"

# the verdict: the beam model agrees with the analytic model to ccx's digits (exit 0, "agree"); a
# tolerance it cannot meet is exit 4 naming the worst entry, with the results still printed and
# written (the check ran)
grep -q "^verdict: agree (worst compliance entry C\[" "$T/out" || fail "no verdict line"
expect 4 fe-check --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 0,0,1,0,0,0 --tolerance 1e-12 --out "$T/strict"
grep -q "^verdict: DISAGREE" "$T/out" || fail "no DISAGREE verdict on stdout"
grep -q "worst relative error" "$T/out" || fail "results not printed with exit 4"
grep -q "compliances disagree: C\[[a-z]*,[FM][xyz]\] is .* (FE) against .* (analytic).*beyond the tolerance 1e-12" "$T/err" \
  || { cat "$T/err"; fail "exit 4 message does not name the worst entry, both values and the tolerance"; }
[ -s "$T/strict/pkm_fe.dat" ] || fail "results not written with exit 4"
expect 4 fe-check --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 0,0,1,0,0,0 --tolerance 1e-12 --out "$T/strict_json" --json
python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); assert j["agrees"] is False and j["tolerance"] == 1e-12 and j["worst_entry"]["name"].startswith("C[")' "$T/out" \
  || fail "JSON with exit 4 lacks agrees/tolerance/worst_entry"
expect 0 fe-check --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 0,0,1,0,0,0 --tolerance 1e-4 --out "$T/loose" --json
python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); assert j["agrees"] is True and j["worst_entry"]["scaled_error"] < 1e-4' "$T/out" \
  || fail "JSON of an agreeing check"
# the analytic side's conditioning: an ok pose says so; a wrench far beyond the small-displacement
# range is warned of on stderr as by `pkm stiffness` (exit 0: the check ran) and in the JSON
grep -q '"status": "ok"' "$T/out" || fail "JSON of an ok pose lacks its status"
expect 0 fe-check --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 0,0,1e9,0,0,0 --out "$T/ill" --json
grep -q "^pkm: warning (ill-conditioned): beta = 0 deg, gamma = 0 deg, z = 400 mm: .*small-displacement range" "$T/err" \
  || { cat "$T/err"; fail "no ill-conditioned warning from fe-check"; }
python3 -c 'import json, sys; j = json.load(open(sys.argv[1])); assert j["status"] == "ill-conditioned" and "small-displacement" in j["status_reason"]' "$T/out" \
  || fail "JSON of an ill-conditioned pose lacks status / status_reason"
expect 0 fe-check --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 0,0,1e9,0,0,0 --out "$T/ill_text"
grep -q "^status: ill-conditioned (" "$T/out" || fail "no status line in fe-check's text output"
# bad tolerances: exit 2 before anything is written
for tol in 0 -1e-3 nan inf abc 1e-3,2; do
  expect 2 fe-check --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 0,0,1,0,0,0 --tolerance "$tol" --out "$T/badtol"
  grep -q -- "--tolerance" "$T/err" || fail "message for --tolerance $tol does not name the flag"
  [ ! -e "$T/badtol" ] || fail "output written for --tolerance $tol"
done

# a planar 3-RRR with passive elbows between two elastic links, and a spring-only 6-PUS (P
# actuated with a spring, U, S, no segment): both accepted and agreeing to 1e-5
expect 0 fe-check --machine "$SRC/tests/data/planar_3rrr.yaml" --pose x=10,y=-5,c=3 --wrench 10,20,30,1000,2000,3000 \
  --tolerance 1e-5 --out "$T/rrr"
expect 0 fe-check --machine "$SRC/tests/data/hexaglide_6pus.yaml" --pose x=10,y=-20,z=360,a=2,b=-1,c=3 \
  --wrench 10,20,30,1000,2000,3000 --tolerance 1e-5 --out "$T/pus"

# every gallery machine agrees with its beam model to 1e-5 through the command, at home and at a
# pose 40 % of the way from home to the ends of its ranges (alternating ends)
for f in "$SRC"/machines/*.yaml; do
  "$PKM" machine check "$f" --no-figure > "$T/check.txt" 2>/dev/null || fail "machine check $f"
  for frac in 0 0.4; do
    pose=$(python3 - "$T/check.txt" "$frac" <<'PY'
import re, sys
text, f = open(sys.argv[1]).read(), float(sys.argv[2])
home = dict(re.findall(r"(\w+) = (-?[\d.e+-]+) (?:mm|deg)", re.search(r"^home: (.*)$", text, re.M).group(1)))
task = re.findall(r"(\w+) \[(-?[\d.e+-]+), (-?[\d.e+-]+)\] (?:mm|deg)", re.search(r"^task coordinates: (.*)$", text, re.M).group(1))
out = []
for i, (name, lo, hi) in enumerate(task):
    h = float(home.get(name, 0))
    end = float(lo) if i % 2 else float(hi)
    out.append(f"{name}={h + f * (end - h):.6g}")
print(",".join(out))
PY
)
    expect 0 fe-check --machine "$f" --pose "$pose" --wrench 10,20,-30,1000,-500,2000 --tolerance 1e-5 --out "$T/gallery_fe"
    grep -q "^verdict: agree" "$T/out" || fail "fe-check $f at $pose: no 'verdict: agree'"
    rm -rf "$T/gallery_fe"
  done
done

# invalid input: exit 2, nothing written
expect 2 fe-check --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 0,0,1 --out "$T/bad1"
[ ! -e "$T/bad1" ] || fail "output written on invalid wrench"
expect 2 fe-check --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 0,0,1,0,0,0 --model plate --out "$T/bad2"
expect 2 fe-check --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 0,0,1,0,0,0 --mesh huge --out "$T/bad3"
expect 2 fe-check --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 0,0,1,0,0,0 --coupling glue --out "$T/bad4"
expect 2 fe-check --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 0,0,1,0,0,0
# ccx missing: exit 2, a message naming it, nothing written
expect 2 fe-check --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 0,0,1,0,0,0 --ccx /nonexistent/ccx --out "$T/noccx"
grep -q "/nonexistent/ccx" "$T/err" || fail "message does not name the missing ccx"
[ ! -e "$T/noccx" ] || fail "output written without ccx"
PKM_CCX=/nonexistent/ccx2 "$PKM" fe-check --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 0,0,1,0,0,0 --out "$T/noccx2" 2> "$T/err" > /dev/null
[ $? = 2 ] || fail "PKM_CCX pointing nowhere is not exit 2"
# unreachable pose: exit 3
expect 3 fe-check --machine 2upr-pru --beta 40 --gamma 0 --z 450 --wrench 0,0,1,0,0,0 --out "$T/unreach"
[ ! -e "$T/unreach" ] || fail "output written for an unreachable pose"
# a failing solver: exit 3, nothing left behind
cat > "$T/crash_ccx" <<'EOS'
#!/bin/sh
echo " *ERROR in something: the solver gave up"
exit 201
EOS
chmod +x "$T/crash_ccx"
expect 3 fe-check --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 0,0,1,0,0,0 --ccx "$T/crash_ccx" --out "$T/crash"
grep -q "gave up" "$T/err" || fail "message does not quote ccx's error"
[ ! -e "$T/crash" ] || fail "partial output left after a failed solve"
# a relative --out: ccx's own output goes to its log file, not to the terminal
PKM_ABS="$(cd "$(dirname "$PKM")" && pwd)/$(basename "$PKM")"
(cd "$T" && "$PKM_ABS" fe-check --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 0,0,1,0,0,0 --out rel > rel.out 2>&1) || fail "relative --out failed"
grep -q "Total CalculiX Time" "$T/rel.out" && fail "ccx output leaked to the terminal with a relative --out"
grep -q "Total CalculiX Time" "$T/rel/pkm_fe.log" || fail "ccx log missing with a relative --out"
# the solid model with a relative --out: gmsh's log goes to its file too, stdout is only the
# JSON (coarse case 1, about 8 s; skipped without gmsh)
if command -v gmsh >/dev/null 2>&1; then
  (cd "$T" && "$PKM_ABS" fe-check --machine 2upr-pru --model solid --mesh coarse --beta 0 --gamma 0 --z 400 --wrench 0,0,1,0,0,0 --out rels --json \
     > rels.out 2> rels.err) || { cat "$T/rels.err"; fail "solid fe-check with a relative --out failed"; }
  python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$T/rels.out" \
    || { head -c 600 "$T/rels.out"; fail "solid fe-check --machine 2upr-pru --json: stdout is not JSON alone"; }
  ls "$T"/rels/*.log > /dev/null 2>&1 || fail "no gmsh/ccx logs under the relative --out"
else
  echo "gmsh not found: solid relative --out check skipped"
fi
echo "ok"
