#!/usr/bin/env bash
# Pose statuses at the CLI: ok / ill-conditioned (exit 0 with a warning naming the criterion) /
# singular (boundary, soft direction) / unreachable / limit (exit 3 naming the joint, its value and
# its limits), in maps (CSV status column, summary, no NaN), ranges (warning, --strict-ranges),
# joint limits in machine files (loader errors, machine check) and on every pose command.
source "$(dirname "$0")/lib.bash"
RRR="$SRC/tests/data/3rrr.yaml"
RADIAL="$SRC/tests/data/3rrr-radial.yaml"
W=1,1,0,0,0,100

# ok: a status line, no warning
expect_exit 0 'status: ok' "$PKM" stiffness --machine "$RRR" --pose x=10,y=5,c=2 --wrench $W
grep -q 'warning' "$TMP/stderr" && { echo "FAIL: a warning for an ok pose"; fails=$((fails+1)); }
# ill-conditioned by the eigenvalue span: next to the type-2 singularity at c ~ 28.955 deg
expect_exit 0 'pkm: warning (ill-conditioned)' "$PKM" stiffness --machine "$RRR" --pose x=0,y=0,c=28.954 --wrench 0,0,0,0,0,1e-6
grep -q 'the stiffness eigenvalues span 9\.[0-9] decades, beyond the 8 of the ill-conditioned threshold (soft direction: mostly rotation about z at o)' "$TMP/stderr" \
  || { echo "FAIL: span criterion not named: $(cat "$TMP/stderr")"; fails=$((fails+1)); }
expect_exit 0 'status: ill-conditioned' "$PKM" stiffness --machine "$RRR" --pose x=0,y=0,c=28.954 --wrench 0,0,0,0,0,1e-6
# ill-conditioned by the deformation: rotation over 0.01 rad, displacement over 1 % of the size
expect_exit 0 'rotates the platform by' "$PKM" stiffness --machine "$RRR" --pose x=0,y=0,c=0 --wrench 0,0,0,0,0,1e7
expect_exit 0 "moves o by 213 mm, beyond the small-displacement range (1 % of the machine's size 400 mm)" \
  "$PKM" stiffness --machine "$RRR" --pose x=0,y=0,c=0 --wrench 1e6,0,0,0,0,0
expect_exit 0 '"status": "ill-conditioned"' "$PKM" stiffness --machine "$RRR" --pose x=0,y=0,c=0 --wrench 1e6,0,0,0,0,0 --json
python3 - "$TMP/stdout" <<'PY' || { echo "FAIL: JSON status"; fails=$((fails+1)); }
import json, sys
j = json.load(open(sys.argv[1]))
assert j["status"] == "ill-conditioned" and "213 mm" in j["status_reason"], j
assert j["eigenvalue_span_decades"] < 8, j
PY
# singular: the stiffness matrix, naming the soft direction
expect_exit 3 'the soft direction is mostly rotation about z at o' "$PKM" stiffness --machine "$RRR" --pose x=0,y=0,c=28.955 --wrench $W
expect_exit 3 'pkm: error (singular): planar 3-RRR: pose x = 0 mm, y = 0 mm, c = 28.955 deg' "$PKM" stiffness --machine "$RRR" --pose x=0,y=0,c=28.955 --wrench $W
# singular: a limb at full stretch (the loops close), not unreachable
expect_exit 3 'limb leg1 is at full stretch or fold (a boundary singularity' "$PKM" stiffness --machine "$RRR" --pose x=0,y=-100,c=0 --wrench $W
grep -q 'pkm: error (singular)' "$TMP/stderr" || { echo "FAIL: boundary not singular"; fails=$((fails+1)); }
# unreachable just beyond
expect_exit 3 'pkm: error (unreachable)' "$PKM" stiffness --machine "$RRR" --pose x=0,y=-101,c=0 --wrench $W
# architecture singular at home: machine check says so and names the soft direction
expect_exit 0 'the home pose is singular' "$PKM" machine check "$RADIAL" --no-figure
grep -q 'mostly rotation about z at o' "$TMP/stdout" || { echo "FAIL: machine check soft direction"; fails=$((fails+1)); }
grep -q 'pkm: warning (singular): planar 3-RRR, radial distal links is singular at home, although the mobility check passes' "$TMP/stderr" \
  || { echo "FAIL: machine check warning: $(cat "$TMP/stderr")"; fails=$((fails+1)); }
expect_exit 3 'mostly rotation about z at o' "$PKM" stiffness --machine "$RADIAL" --pose x=0,y=0,c=0 --wrench $W

# ranges: a warning naming the coordinate and the range; --strict-ranges: exit 3
expect_exit 0 'pkm: warning: --pose: x = 60 mm is outside the range of x in the machine file, [-50, 50] mm' \
  "$PKM" stiffness --machine "$RRR" --pose x=60,y=0,c=0 --wrench $W
expect_exit 3 'pkm: error (limit): --pose: x = 60 mm is outside the range of x in the machine file, [-50, 50] mm (--strict-ranges)' \
  "$PKM" stiffness --machine "$RRR" --pose x=60,y=0,c=0 --wrench $W --strict-ranges
expect_exit 3 'c = 25 deg is outside the range of c' "$PKM" fe-check --machine "$RRR" --pose x=0,y=0,c=25 --wrench $W --strict-ranges --out "$TMP/fe1"
expect_absent "$TMP/fe1"
expect_exit 0 'status: ok' "$PKM" stiffness --machine "$RRR" --pose x=50,y=-50,c=20 --wrench $W --strict-ranges
expect_exit 0 "wrote" "$PKM" vsi-map --machine "$RRR" --grid x=-60:0:3 --grid y=0:10:2 --pose c=0 --wrench $W --out "$TMP/m0" --no-figures
grep -q 'pkm: warning: --grid: x = -60 mm is outside the range of x' "$TMP/stderr" || { echo "FAIL: grid range warning"; fails=$((fails+1)); }
expect_exit 3 '(--strict-ranges)' "$PKM" vsi-map --machine "$RRR" --grid x=-60:0:3 --grid y=0:10:2 --pose c=0 --wrench $W --out "$TMP/m1" --no-figures --strict-ranges
expect_absent "$TMP/m1"

# joint limits: the elbow B1 of leg1 within [-10, 10] deg
sed 's/{name: B1, type: R, /{name: B1, type: R, limits: [-10, 10], /' "$RRR" > "$TMP/lim.yaml"
expect_exit 0 'status: ok' "$PKM" stiffness --machine "$TMP/lim.yaml" --pose x=0,y=0,c=0 --wrench $W
expect_exit 3 'pkm: error (limit): planar 3-RRR: pose x = 0 mm, y = 40 mm, c = 0 deg is outside the joint limits: joint B1 (R) of limb leg1 has angle' \
  "$PKM" stiffness --machine "$TMP/lim.yaml" --pose x=0,y=40,c=0 --wrench $W
grep -q 'deg, its limits \[-10, 10\] deg (.*lim.yaml:[0-9]*:[0-9]*)' "$TMP/stderr" || { echo "FAIL: limit message: $(cat "$TMP/stderr")"; fails=$((fails+1)); }
expect_exit 3 'joint B1 (R) of limb leg1' "$PKM" fe-check --machine "$TMP/lim.yaml" --pose x=0,y=40,c=0 --wrench $W --out "$TMP/fe2"
expect_absent "$TMP/fe2"
expect_exit 0 'joint limits (values at home against them)' "$PKM" machine check "$TMP/lim.yaml" --no-figure
grep -q 'leg1 *B1 *R \[-10, 10\] deg: at home 0 deg (inside)' "$TMP/stdout" || { echo "FAIL: machine check limits: $(grep -A2 'joint limits' "$TMP/stdout")"; fails=$((fails+1)); }
sed 's/{name: B1, type: R, /{name: B1, type: R, limits: [5, 10], /' "$RRR" > "$TMP/lim_home.yaml"
expect_exit 0 'at home 0 deg (OUTSIDE)' "$PKM" machine check "$TMP/lim_home.yaml" --no-figure
grep -q 'pkm: warning (limit)' "$TMP/stderr" || { echo "FAIL: no warning for a joint outside its limits at home"; fails=$((fails+1)); }
# loader errors at file:line:column, exit 2
sed 's/{name: B1, type: R, /{name: B1, type: R, limits: [10, -10], /' "$RRR" > "$TMP/bad1.yaml"
expect_exit 2 "min 10 is greater than max -10 deg" "$PKM" machine check "$TMP/bad1.yaml" --no-figure
grep -q 'bad1.yaml:[0-9]*:[0-9]*:' "$TMP/stderr" || { echo "FAIL: no place"; fails=$((fails+1)); }
sed 's/{name: B1, type: R, /{name: B1, type: R, limits: [[1, 2], [3, 4]], /' "$RRR" > "$TMP/bad2.yaml"
expect_exit 2 "must be a list [min, max] (deg)" "$PKM" machine check "$TMP/bad2.yaml" --no-figure
sed 's/{name: C1, type: R, at: \(.*\), axis: \[0, 0, 1\]}/{name: C1, type: S, at: \1, limits: {axis: [0, 0, 1], cone: 270}}/' "$RRR" > "$TMP/bad3.yaml"
expect_exit 2 "cone' must be in (0, 180] deg, got 270" "$PKM" machine check "$TMP/bad3.yaml" --no-figure

# maps: every status in the CSV; the summary counts them; no NaN anywhere
expect_exit 0 'wrote' "$PKM" vsi-map --machine "$TMP/lim.yaml" --grid x=0:0.001:2 --grid y=-101:40:6 --pose c=0 --wrench $W --out "$TMP/map" --no-figures
python3 - "$TMP/map/vsi.csv" <<'PY' || { echo "FAIL: map statuses"; fails=$((fails+1)); }
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
st = {float(r["y_mm"]): r["status"] for r in rows if float(r["x_mm"]) == 0}
assert st[-101.0] == "unreachable", st
assert st[40.0] == "limit", st
for r in rows:
    assert (r["vsi"] == "") == (r["status"] not in ("ok", "ill-conditioned")), r
PY
grep -q 'limit' "$TMP/stdout" || { echo "FAIL: summary"; fails=$((fails+1)); }
grep -qi 'nan' "$TMP/stdout" && { echo "FAIL: NaN in the summary"; fails=$((fails+1)); }
# a map whose every pose is unreachable says so instead of NaN
expect_exit 0 'no ok pose: 4 unreachable, 0 singular, 0 ill-conditioned, 0 limit (of 4)' \
  "$PKM" vsi-map --machine "$RRR" --grid x=300:310:2 --grid y=300:310:2 --pose c=0 --wrench $W --out "$TMP/none" --no-figures
grep -qi 'nan' "$TMP/stdout" && { echo "FAIL: NaN in the summary of an empty map"; fails=$((fails+1)); }
# figures: the new statuses drawn (a PNG is written)
expect_exit 0 'wrote' "$PKM" vsi-map --machine "$TMP/lim.yaml" --grid x=-20:20:5 --grid y=-101:40:8 --pose c=0 --wrench $W --out "$TMP/fig"
[ -s "$TMP/fig/vsi.png" ] || { echo "FAIL: no PNG"; fails=$((fails+1)); }

# the gallery: the 3-PRS cannot reach z = 1200 mm within its slider strokes
expect_exit 3 'has actuator value' "$PKM" stiffness --machine 3-prs --pose z=1200,a=0,b=0 --wrench $W
grep -q 'its limits \[50, 600\] mm' "$TMP/stderr" || { echo "FAIL: 3-PRS stroke: $(cat "$TMP/stderr")"; fails=$((fails+1)); }
expect_exit 0 'joint limits (values at home against them)' "$PKM" machine check 3ptt-2r --no-figure
grep -q 'S1 *P \[200, 1050\] mm: at home 852.797 mm (inside)' "$TMP/stdout" || { echo "FAIL: 3ptt-2r stroke: $(grep S1 "$TMP/stdout")"; fails=$((fails+1)); }
# inverse dynamics refuses a state outside the joint limits of machines/3ptt-2r.yaml the same way:
# at z = 600 mm the saddles stand at 1052.8 mm, above the stroke [200, 1050] mm
printf 't,x,y,z,th1,th2,vx,vy,vz,w1,w2,ax,ay,az,al1,al2,Fx,Fy,Fz\n0,0,0,500,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n0.1,0,0,600,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n' > "$TMP/states.csv"
expect_exit 3 'states.csv:3: state at t = 0.1 s: pose x = 0 mm, y = 0 mm, z = 600 mm, C = 0 deg, A = 0 deg is outside the joint limits: joint S1 (P) of limb leg1 has actuator value 1052.8 mm, its limits [200, 1050] mm' \
  "$PKM" inverse-dynamics --machine 3ptt-2r --states "$TMP/states.csv" --out "$TMP/eff.csv"
expect_absent "$TMP/eff.csv"
grep -q 'pkm: error (limit)' "$TMP/stderr" || { echo "FAIL: inverse-dynamics status"; fails=$((fails+1)); }
head -2 "$TMP/states.csv" > "$TMP/states_ok.csv"
"$PKM" inverse-dynamics --machine 3ptt-2r --states "$TMP/states_ok.csv" --out "$TMP/eff_ok.csv" 2> "$TMP/stderr" \
  && [ "$(wc -l < "$TMP/eff_ok.csv")" -eq 2 ] && passes=$((passes + 1)) \
  || { echo "FAIL: inverse-dynamics inside the limits: $(cat "$TMP/stderr")"; fails=$((fails+1)); }
finish
