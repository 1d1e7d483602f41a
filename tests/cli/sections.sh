#!/usr/bin/env bash
# Sections that face a way ({b, h, y}, {b, h, t, y}, {A, Iy, Iz, J, y}): a 3-RPS with a
# rectangular, a box and a rectangular leg (tests/data/3rps-rect.yaml) through stiffness,
# vsi-map and fe-check (beam and solid models), and the loader's messages for bad sections.
source "$(dirname "$0")/lib.bash"
M="$SRC/tests/data/3rps-rect.yaml"
W=1,1,1,1000,1000,1000
P=z=320,a=5,b=-4

# stiffness: finite numbers, and the legs' facing matters (leg1 turned by 90 deg about its axis)
expect_exit 0 '"vsi"' "$PKM" stiffness --machine "$M" --pose $P --wrench $W --json
cp "$TMP/stdout" "$TMP/rect.json"
sed 's/section: {b: b, h: hh, y: \[0, 1, 0\]}/section: {b: hh, h: b, y: [0, 1, 0]}/' "$M" > "$TMP/turned.yaml"
cmp -s "$M" "$TMP/turned.yaml" && { echo "FAIL: the sed edit of leg1 did not apply"; fails=$((fails+1)); }
# b and h swapped with y kept = the same leg with y turned by 90 deg about the leg
sed 's/section: {b: b, h: hh, y: \[0, 1, 0\]}/section: {b: b, h: hh, y: [-300, 0, -100]}/' "$M" > "$TMP/turned_y.yaml"
expect_exit 0 '"vsi"' "$PKM" stiffness --machine "$TMP/turned.yaml" --pose $P --wrench $W --json
cp "$TMP/stdout" "$TMP/turned.json"
# [-300, 0, -100] is normal to leg1 ([-100, 0, 300]) at home and to [0, 1, 0]: the z of the unswapped leg
expect_exit 0 '"vsi"' "$PKM" stiffness --machine "$TMP/turned_y.yaml" --pose $P --wrench $W --json
cp "$TMP/stdout" "$TMP/turned_y.json"
python3 - "$TMP/rect.json" "$TMP/turned.json" "$TMP/turned_y.json" <<'PY' || { echo "FAIL: stiffness of oriented legs"; fails=$((fails+1)); }
import json, math, sys
a, b, c = (json.load(open(p)) for p in sys.argv[1:])
Ca, Cb, Cc = (x["compliance"] for x in (a, b, c))
assert all(math.isfinite(v) for r in Ca for v in r)
# turning a leg changes the compliance (by much more than round-off)
d = max(abs(Ca[i][j] - Cb[i][j]) / math.sqrt(abs(Ca[i][i] * Ca[j][j])) for i in range(6) for j in range(6))
assert d > 1e-3, d
# b x h facing y turned by 90 deg = h x b facing y: the same beams up to round-off
e = max(abs(Cb[i][j] - Cc[i][j]) / math.sqrt(abs(Cb[i][i] * Cb[j][j])) for i in range(6) for j in range(6))
assert e < 1e-12, e
PY

# vsi-map: every pose ok, and the map's VSI at a pose is the single pose's
expect_exit 0 'wrote' "$PKM" vsi-map --machine "$M" --grid a=-10:10:3 --grid b=-10:10:3 --pose z=320 --wrench $W --out "$TMP/map" --no-figures
expect_exit 0 '"vsi"' "$PKM" stiffness --machine "$M" --pose z=320,a=10,b=-10 --wrench $W --json
python3 - "$TMP/map/vsi.csv" "$TMP/stdout" <<'PY' || { echo "FAIL: vsi-map of oriented legs"; fails=$((fails+1)); }
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 9 and all(r["status"] == "ok" for r in rows), rows
single = json.load(open(sys.argv[2]))["vsi"]
r = [r for r in rows if float(r["a_deg"]) == 10 and float(r["b_deg"]) == -10][0]
k = r["vsi"]
assert abs(float(k) / single - 1) < 1e-9, (k, single)
PY

# fe-check, beam model: FE and analytic agree (the deck's beams face as the analytic ones)
expect_exit 0 '"max_relative_error"' "$PKM" fe-check --machine "$M" --pose $P --wrench $W --out "$TMP/feb" --json
python3 - "$TMP/stdout" <<'PY' || { echo "FAIL: fe-check beam of oriented legs"; fails=$((fails+1)); }
import json, sys
e = json.load(open(sys.argv[1]))["max_relative_error"]
assert e["compliance"] < 1e-5 and e["deformation"] < 1e-5, e
PY
# the solid model meshes the rectangles and the box (coarse: a few seconds)
if command -v gmsh >/dev/null 2>&1; then
  expect_exit 0 '"max_relative_error"' "$PKM" fe-check --machine "$M" --pose $P --wrench $W --model solid --mesh coarse --out "$TMP/fes" --json
  python3 - "$TMP/stdout" <<'PY' || { echo "FAIL: fe-check solid of oriented legs"; fails=$((fails+1)); }
import json, sys
e = json.load(open(sys.argv[1]))["max_relative_error"]
# solid against beam theory (shear factor, end faces, coarse mesh): measured 3.1 % (dz)
assert e["deformation"] < 0.05, e
PY
  grep -q "Box(2)" "$TMP"/fes/*rod*.geo || { echo "FAIL: no box meshed"; fails=$((fails+1)); }
  # a section given by its properties only stays beam-only, with a message
  sed 's/section: {b: b, h: hh, y: \[0, 1, 0\]}/section: {A: 1000, Iy: 52083, Iz: 133333, J: 120000, y: [0, 1, 0]}/' "$M" > "$TMP/general.yaml"
  expect_exit 2 'use --model beam' "$PKM" fe-check --machine "$TMP/general.yaml" --pose $P --wrench $W --model solid --out "$TMP/feg"
  expect_absent "$TMP/feg"
fi

# bad sections: exit 2 naming file:line:column
sed 's/section: {b: b, h: hh, y: \[0, 1, 0\]}/section: {b: b, h: hh}/' "$M" > "$TMP/no_y.yaml"
expect_exit 2 'no_y.yaml:19:' "$PKM" stiffness --machine "$TMP/no_y.yaml" --pose $P --wrench $W
expect_exit 2 'needs y: [x, y, z]' "$PKM" machine check "$TMP/no_y.yaml" --no-figure
sed 's/section: {b: b, h: hh, y: \[0, 1, 0\]}/section: {b: b, h: hh, y: ["rp - rb", 0, h]}/' "$M" > "$TMP/y_along.yaml"
expect_exit 2 'is along the segment' "$PKM" stiffness --machine "$TMP/y_along.yaml" --pose $P --wrench $W
expect_exit 2 'y_along.yaml:19:' "$PKM" stiffness --machine "$TMP/y_along.yaml" --pose $P --wrench $W
sed 's/section: {b: b, h: hh, t: t,/section: {b: b, h: hh, t: 13,/' "$M" > "$TMP/thick.yaml"
expect_exit 2 'less than min(b, h)/2 = 12.5 mm' "$PKM" vsi-map --machine "$TMP/thick.yaml" --grid a=-10:10:3 --grid b=-10:10:3 --pose z=320 --wrench $W --out "$TMP/thickmap" --no-figures
expect_absent "$TMP/thickmap"
sed 's/section: {b: b, h: hh, y: \[0, 1, 0\]}/section: {b: 0, h: hh, y: [0, 1, 0]}/' "$M" > "$TMP/zero_b.yaml"
expect_exit 2 "section.b' must be positive" "$PKM" fe-check --machine "$TMP/zero_b.yaml" --pose $P --wrench $W --out "$TMP/fez"
expect_absent "$TMP/fez"
finish
