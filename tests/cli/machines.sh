#!/usr/bin/env bash
# Any machine from a file: pkm machine list/check, stiffness, vsi-map and fe-check on format-1
# files (the spec's example and the gallery), --set, the spec's conformance script, and every
# bad file or pose with its exit code and the place it names.
source "$(dirname "$0")/lib.bash"
DEMO="$SRC/tests/data/3rps-demo.yaml"
W=10,20,-30,1000,-500,2000

# the format's conformance script, on a copy of its examples folder
mkdir -p "$TMP/spec/examples"
cp "$SRC/tests/data/conformance.py" "$TMP/spec/"
cp "$DEMO" "$SRC/tests/data/3rps-demo.expected.json" "$TMP/spec/examples/"
expect_exit 0 '6 passed, 0 failed' python3 "$TMP/spec/conformance.py" "$PKM"

# the gallery: every built-in machine loads, passes the mobility check and draws
expect_exit 0 'tricept' "$PKM" machine list
for m in 2upr-pru 3-prs 3ptt-2r exechon stewart tricept 3-rrr hexaglide; do
  expect_exit 0 'mobility: 6 - rank' "$PKM" machine check "$m" --png "$TMP/$m.png"
  [ -s "$TMP/$m.png" ] && head -c 8 "$TMP/$m.png" | grep -q PNG || { echo "FAIL: no PNG drawing for $m"; fails=$((fails+1)); }
  expect_exit 0 'mobility' "$PKM" machine check "$SRC/machines/$m.yaml" --no-figure
done
expect_exit 0 'actuators at home: P1 (leg1) = 316.2278 mm' "$PKM" machine check "$DEMO" --no-figure

# the corners of the ranges, closed from home: a linear delta's platform does not turn; with its
# platform Hooke joints' two axes swapped (the mobility test passes alike) it does, and four
# corners do not close; the 3-PRS's parasitic motion is shown
DELTA="$SRC/tests/data/new_user_linear_delta.yaml"
expect_exit 0 'over the ranges (8 corners and the centre, each closed from home): 9 ok' "$PKM" machine check "$DELTA" --no-figure
grep -q "^  the other pose coordinates there: a 0 deg, b 0 deg, c 0 deg$" "$TMP/stdout" \
  || { echo "FAIL: the delta's platform angles over its ranges"; cat "$TMP/stdout"; fails=$((fails+1)); }
python3 - "$DELTA" "$TMP/delta_swapped.yaml" <<'PY'
import re, sys
s = open(sys.argv[1]).read()
# Up_i: axes [[n], [t]] -> [[t], [n]]
s, k = re.subn(r'(name: Up\d, type: U, at: \[[^]]*\], axes: )\[(\[[^]]*\]), (\[[^]]*\])\]', r'\1[\3, \2]', s)
assert k == 3, k
open(sys.argv[2], "w").write(s)
PY
expect_exit 0 'over the ranges (8 corners and the centre, each closed from home): 5 ok, 4 unreachable' "$PKM" machine check "$TMP/delta_swapped.yaml" --no-figure
grep -q "^  the other pose coordinates there: a \[-6.86112, 6.86112\] deg" "$TMP/stdout" \
  || { echo "FAIL: the swapped delta's platform turn"; cat "$TMP/stdout"; fails=$((fails+1)); }
expect_exit 0 'the other pose coordinates there: x [-3.57143, 0] mm, y [-24.7436, 24.7436] mm, c [-8.21321, 8.21321] deg' \
  "$PKM" machine check "$SRC/machines/3-prs.yaml" --no-figure

# stiffness on the spec's example: the numbers the spec prints (parasitic motion, actuators)
expect_exit 0 '"point_mm"' "$PKM" stiffness --machine "$DEMO" --pose z=320,a=5,b=-4 --wrench $W --json
python3 - "$TMP/stdout" <<'PY' || { echo "FAIL: 3-RPS JSON"; fails=$((fails+1)); }
import json, sys
j = json.load(open(sys.argv[1]))
p = j["pose"]
assert abs(p["x"] - 0.068) < 5e-4 and abs(p["y"] - 0.304) < 5e-4 and abs(p["c"] - 0.175) < 5e-4, p
assert [round(a["value"], 3) for a in j["actuators"]] == [341.977, 339.077, 325.042], j["actuators"]
assert j["machine"] == "3-RPS demo" and len(j["limbs"]) == 3 and [l["wrenches"] for l in j["limbs"]] == [2, 2, 2]
C = j["compliance"]
assert all(abs(C[i][k] - C[k][i]) <= 1e-9 * (abs(C[i][i] * C[k][k])) ** 0.5 for i in range(6) for k in range(6))
PY
expect_exit 0 'VSI kappa' "$PKM" stiffness --machine "$DEMO" --set rp=120,d=40 --pose z=320,a=5,b=-4 --wrench $W
expect_exit 2 "'nosuch'" "$PKM" stiffness --machine "$DEMO" --set nosuch=1 --pose z=320,a=5,b=-4 --wrench $W
expect_exit 2 'missing b (deg' "$PKM" stiffness --machine "$DEMO" --pose z=320,a=5 --wrench $W
expect_exit 2 'follows from the limbs' "$PKM" stiffness --machine "$DEMO" --pose z=320,a=5,b=0,x=1 --wrench $W
expect_exit 2 "'q' is not a task coordinate" "$PKM" stiffness --machine "$DEMO" --pose z=320,a=5,b=0,q=1 --wrench $W
expect_exit 2 'is given twice' "$PKM" stiffness --machine "$DEMO" --pose z=320,z=321,a=5,b=0 --wrench $W
expect_exit 2 'not a finite number' "$PKM" stiffness --machine "$DEMO" --pose z=nan,a=5,b=0 --wrench $W
expect_exit 2 '--beta: 3-RPS demo has no task coordinate' "$PKM" stiffness --machine "$DEMO" --beta 3 --pose z=320,a=5,b=0 --wrench $W
# a pose the limbs cannot reach: exit 3, nothing on stdout
expect_exit 3 'outside the workspace' "$PKM" stiffness --machine 2upr-pru --pose beta=0,gamma=0,z=600 --wrench $W --json
[ -s "$TMP/stdout" ] && { echo "FAIL: JSON printed for an unreachable pose"; fails=$((fails+1)); }

# a map over two task coordinates of a format-1 file
expect_exit 0 'wrote' "$PKM" vsi-map --machine "$DEMO" --grid a=-10:10:5 --grid b=-10:10:4 --pose z=320 --wrench 0,0,1,0,0,0 --out "$TMP/map"
head -1 "$TMP/map/vsi.csv" | grep -qx 'a_deg,b_deg,vsi,status' || { echo "FAIL: map CSV header: $(head -1 "$TMP/map/vsi.csv")"; fails=$((fails+1)); }
[ "$(wc -l < "$TMP/map/vsi.csv")" -eq 21 ] || { echo "FAIL: map CSV rows"; fails=$((fails+1)); }
[ -s "$TMP/map/vsi.png" ] || { echo "FAIL: no map PNG"; fails=$((fails+1)); }
expect_exit 0 'wrote' "$PKM" vsi-map --machine "$DEMO" --grid z=260:380:3 --grid a=-10:10:3 --pose b=2 --wrench 0,0,1,0,0,0 --out "$TMP/map2" --no-figures
head -1 "$TMP/map2/vsi.csv" | grep -qx 'z_mm,a_deg,vsi,status' || { echo "FAIL: mm/deg map header"; fails=$((fails+1)); }
[ -e "$TMP/map2/vsi.png" ] && { echo "FAIL: --no-figures wrote a PNG"; fails=$((fails+1)); }
expect_exit 2 "'q' is not a task coordinate" "$PKM" vsi-map --machine "$DEMO" --grid q=0:1:3 --grid a=-1:1:3 --pose z=320 --wrench 0,0,1,0,0,0 --out "$TMP/m3"
expect_exit 2 "did you mean --grid a=-1:1:3?" "$PKM" vsi-map --machine "$DEMO" --grid a:-1:1:3 --grid b=-1:1:3 --pose z=320 --wrench 0,0,1,0,0,0 --out "$TMP/m3"
expect_absent "$TMP/m3"
expect_exit 2 'give two (a map) or three (a volume)' "$PKM" vsi-map --machine "$DEMO" --grid a=-1:1:3 --pose z=320,b=0 --wrench 0,0,1,0,0,0 --out "$TMP/m4"
expect_absent "$TMP/m4"
# the older 2-UPR-PRU flags on the format-1 2-UPR-PRU file (generic path) and the built-in name (kernel)
expect_exit 0 'vsi_z400.csv' "$PKM" vsi-map --machine "$SRC/machines/2upr-pru.yaml" --z 400 --beta -10:10:3 --gamma -10:10:3 --wrench 0,0,1,0,0,0 --out "$TMP/m5" --no-figures
expect_exit 0 'dedicated kernel' "$PKM" vsi-map --machine 2upr-pru --z 400 --beta -10:10:3 --gamma -10:10:3 --wrench 0,0,1,0,0,0 --out "$TMP/m6" --no-figures
cmp -s <(cut -d, -f1,2,4 "$TMP/m5/vsi_z400.csv") <(cut -d, -f1,2,4 "$TMP/m6/vsi_z400.csv") || { echo "FAIL: generic and kernel maps differ in poses or statuses"; fails=$((fails+1)); }

# bad files: exit 2 naming file:line:column
printf 'format: pkm-machine/1\nname: x\npose: {rotation: [[a, x], [b, y], [c, z]], task: [z]}\nhome: {x: 0, y: 0, z: 100, a: 0, b: 0, c: 0}\nlimbs:\n  - name: l1\n    joints:\n      - {name: P1, type: P, axis: [0, 0, 0], actuated: true}\n' > "$TMP/zero_axis.yaml"
expect_exit 2 'zero_axis.yaml:8:' "$PKM" machine check "$TMP/zero_axis.yaml" --no-figure
sed 's/E: 210000/E: 0/' "$DEMO" > "$TMP/zero_E.yaml"
expect_exit 2 'zero_E.yaml:1' "$PKM" stiffness --machine "$TMP/zero_E.yaml" --pose z=320,a=5,b=-4 --wrench $W
sed -e "s/task: \[z, a, b\]/task: [z, a]/" -e "s/, b: \[-20, 20\]//" "$DEMO" > "$TMP/mobility.yaml"
expect_exit 2 'the mobility check fails' "$PKM" machine check "$TMP/mobility.yaml" --no-figure
printf 'format: pkm-machine/2\nname: x\n' > "$TMP/format2.yaml"
expect_exit 2 'pkm-machine/2' "$PKM" machine check "$TMP/format2.yaml" --no-figure
printf 'name: x\n' > "$TMP/none.yaml"
expect_exit 2 'not a machine file' "$PKM" machine check "$TMP/none.yaml" --no-figure
expect_exit 2 'does not exist' "$PKM" machine check "$TMP/nosuch.yaml" --no-figure
expect_exit 2 'not a built-in' "$PKM" machine check nosuch --no-figure

# files a new user wrote from the docs alone (tests/data/new_user_*.yaml): they load and compute
U3="$SRC/tests/data/new_user_3upu.yaml"
U5="$SRC/tests/data/new_user_5ups_upu.yaml"
expect_exit 0 'mobility: 6 - rank of the constraint wrenches at home (3) = 3' "$PKM" machine check "$U3" --no-figure
expect_exit 0 'mobility: 6 - rank of the constraint wrenches at home (1) = 5' "$PKM" machine check "$U5" --no-figure
expect_exit 0 '"vsi"' "$PKM" stiffness --machine "$U3" --pose x=50,y=-30,z=550 --wrench $W --json
python3 - "$TMP/stdout" <<'PY' || { echo "FAIL: 3-UPU translates only"; fails=$((fails+1)); }
import json, sys
p = json.load(open(sys.argv[1]))["pose"]
assert max(abs(p[k]) for k in "abc") < 1e-9, p
PY
# all legs in the base plane: K has a collapsed direction (K_zz ~ 1e-22 N/mm), a singular pose (exit 3)
expect_exit 3 'singular' "$PKM" stiffness --machine "$U3" --pose x=0,y=0,z=0 --wrench $W
# a task coordinate the limbs fix: the counts agree (5 = 5 = 5) but c cannot be set
sed -e 's/task: \[x, y, z, a, b\]/task: [x, y, z, a, c]/' -e 's/, b: \[-15, 15\]//' "$U5" > "$TMP/u5_task_c.yaml"
expect_exit 2 'cannot all be set' "$PKM" machine check "$TMP/u5_task_c.yaml" --no-figure
# a map and single poses agree: every pose a map calls unreachable is unreachable alone too
expect_exit 0 'wrote' "$PKM" vsi-map --machine "$U3" --grid x=-900:900:13 --grid y=-900:900:13 --pose z=500 --wrench $W --out "$TMP/u3map" --no-figures
python3 - "$PKM" "$U3" "$TMP/u3map/vsi.csv" "$W" <<'PY' || { echo "FAIL: map and single poses disagree"; fails=$((fails+1)); }
import csv, subprocess, sys
pkm, machine, path, wrench = sys.argv[1:]
rows = [r for r in csv.DictReader(open(path)) if r["status"] != "ok"]
assert rows, "the map has no pose that is not ok"
for r in rows[:6]:
    p = subprocess.run([pkm, "stiffness", "--machine", machine, "--pose", f"x={r['x_mm']},y={r['y_mm']},z=500",
                        "--wrench", wrench], capture_output=True, text=True)
    # ill-conditioned: evaluated (exit 0) with a warning; the others are refused (exit 3)
    want = 0 if r["status"] == "ill-conditioned" else 3
    assert p.returncode == want, (r, p.returncode, p.stderr)
    assert r["status"] in p.stderr, (r, p.stderr)
PY

# the dynamics commands need a machine with masses
expect_exit 2 'no masses' "$PKM" mjcf --machine exechon --out "$TMP/x.xml"
expect_absent "$TMP/x.xml"
finish
