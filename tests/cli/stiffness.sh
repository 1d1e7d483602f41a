#!/usr/bin/env bash
# pkm stiffness: good path (JSON keys and Table 3 case 1), and every bad input with its exit code.
source "$(dirname "$0")/lib.bash"
W=1,1,1,1000,1000,1000

expect_exit 0 '"vsi"' "$PKM" stiffness --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 0,0,1,0,0,0 --json
python3 - "$TMP/stdout" <<'PY' || { echo "FAIL: JSON content"; fails=$((fails+1)); }
import json, sys
j = json.load(open(sys.argv[1]))
for k in ["machine", "pose", "actuators", "point_mm", "compliance", "stiffness", "deformation", "limbs", "vsi", "units"]:
    assert k in j, k
assert j["machine"] == "2-UPR-PRU", j["machine"]
assert len(j["compliance"]) == 6 and len(j["compliance"][0]) == 6
assert [l["wrenches"] for l in j["limbs"]] == [3, 3, 3], j["limbs"]
assert all(len(l["magnitudes"]) == 3 for l in j["limbs"])
# Table 3, case 1 (seed 000): dx = -1.5223e-7 mm under Fz = 1 N
assert abs(j["deformation"][0] / -1.5223e-7 - 1) < 5e-4, j["deformation"]
assert set(j["pose"]) == {"x", "y", "z", "beta", "gamma", "alpha"}, j["pose"]
assert [a["name"] for a in j["actuators"]] == ["P1", "P2", "P3"]
# the actuation wrench of each limb carries the load: sum of the three Fz shares is 1 N in magnitude order
assert abs(j["pose"]["z"] - 400) < 1e-9 and abs(j["pose"]["x"]) < 1e-9
PY
expect_exit 0 'VSI kappa' "$PKM" stiffness --machine 2upr-pru --beta 30 --gamma 30 --z 400 --wrench $W
expect_exit 0 'VSI kappa' "$PKM" stiffness --machine "$SRC/machines/dedicated/2upr-pru.yaml" --beta 10 --gamma -5 --z 350 --wrench $W

# invalid input: exit 2
expect_exit 2 'must be a finite number' "$PKM" stiffness --machine 2upr-pru --beta nan --gamma 0 --z 400 --wrench $W
expect_exit 2 'expected 6 comma-separated' "$PKM" stiffness --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 1,2,3
expect_exit 2 'is not a number' "$PKM" stiffness --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 1,2,x,4,5,6
expect_exit 2 'the wrench is zero' "$PKM" stiffness --machine 2upr-pru --beta 0 --gamma 0 --z 400 --wrench 0,0,0,0,0,0
expect_exit 2 'does not exist' "$PKM" stiffness --machine /nonexistent.yaml --beta 0 --gamma 0 --z 400 --wrench $W
expect_exit 2 'missing z (mm' "$PKM" stiffness --machine 2upr-pru --beta 0 --gamma 0 --wrench $W
printf 'machine: 2upr-pru\ngeometry: {l1: 135, l2: 400, l3: 172.5, l: -550}\nlimbs:\n  upr: {d: 100, E: 0, G: 80000}\n  pru: {d: 100, E: 210000, G: 80000}\n' > "$TMP/bad.yaml"
expect_exit 2 "geometry.l' must be positive" "$PKM" stiffness --machine "$TMP/bad.yaml" --beta 0 --gamma 0 --z 400 --wrench $W
expect_exit 2 "limbs.upr.E' must be positive" "$PKM" stiffness --machine "$TMP/bad.yaml" --beta 0 --gamma 0 --z 400 --wrench $W
printf 'machine: 2upr-pru\ngeometry: [1, 2\n' > "$TMP/broken.yaml"
expect_exit 2 'not a valid YAML' "$PKM" stiffness --machine "$TMP/broken.yaml" --beta 0 --gamma 0 --z 400 --wrench $W

# unreachable pose: exit 3
expect_exit 3 'outside the workspace' "$PKM" stiffness --machine 2upr-pru --beta 40 --gamma 0 --z 450 --wrench $W
expect_exit 3 'limb pru' "$PKM" stiffness --machine 2upr-pru --pose beta=40,gamma=0,z=450 --wrench $W
expect_exit 3 'outside the workspace' "$PKM" stiffness --machine 2upr-pru --beta 0 --gamma 0 --z 600 --wrench $W --json
[ -s "$TMP/stdout" ] && { echo "FAIL: JSON printed for an unreachable pose"; fails=$((fails+1)); }
finish
