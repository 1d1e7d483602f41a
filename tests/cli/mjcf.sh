#!/usr/bin/env bash
# pkm mjcf: writes a MuJoCo model; bad input leaves nothing behind.
source "$(dirname "$0")/lib.bash"
expect_exit 0 'wrote' "$PKM" mjcf --machine 3ptt-2r --out "$TMP/m.xml"
grep -q '<mujoco model="3PTT-2R"' "$TMP/m.xml" || { echo "FAIL: not MJCF"; fails=$((fails+1)); }
grep -q '<weld' "$TMP/m.xml" || { echo "FAIL: no loop closures"; fails=$((fails+1)); }
# a keyframe at a pose: the 3PTT-2R's --reference (mm, rad) or --pose (mm, deg), the same qpos
expect_exit 0 'keyframe' "$PKM" mjcf --machine 3ptt-2r --out "$TMP/k1.xml" --reference 10,-20,450,0.5,0.2
expect_exit 0 'keyframe' "$PKM" mjcf --machine 3ptt-2r --out "$TMP/k2.xml" --pose x=10,y=-20,z=450,C=28.64788975654116,A=11.459155902616464
[ "$(grep -c '<key name="reference"' "$TMP/k1.xml")" = 1 ] && passes=$((passes + 1)) || { echo "FAIL: no keyframe"; fails=$((fails + 1)); }
python3 - "$TMP/k1.xml" "$TMP/k2.xml" <<'PY' && passes=$((passes + 1)) || { echo "FAIL: --reference and --pose differ"; fails=$((fails + 1)); }
import re, sys
q = [list(map(float, re.search(r'<key name="reference" qpos="([^"]*)"', open(f).read()).group(1).split())) for f in sys.argv[1:]]
assert len(q[0]) == len(q[1]) and max(abs(a - b) for a, b in zip(*q)) < 1e-9, q
PY
expect_exit 2 'expected 5 comma-separated' "$PKM" mjcf --machine 3ptt-2r --out "$TMP/b.xml" --reference 0,0,500
expect_absent "$TMP/b.xml"
expect_exit 3 "unreachable" "$PKM" mjcf --machine 3ptt-2r --out "$TMP/c.xml" --reference 800,0,500,0,0
expect_absent "$TMP/c.xml"
# any format-1 machine with masses: a tree of its limbs, welded to a free platform, a motor per actuator
expect_exit 0 'wrote' "$PKM" mjcf --machine stewart --out "$TMP/s.xml"
[ "$(grep -c '<weld body1=' "$TMP/s.xml")" = 6 ] && [ "$(grep -c '<motor ' "$TMP/s.xml")" = 6 ] \
  && grep -q '<freejoint name="platform"/>' "$TMP/s.xml" && grep -q 'type="ball"' "$TMP/s.xml" \
  && passes=$((passes + 1)) || { echo "FAIL: stewart MJCF structure"; fails=$((fails + 1)); }
expect_exit 2 "the 3PTT-2R's form" "$PKM" mjcf --machine stewart --reference 0,0,500,0,0 --out "$TMP/s2.xml"
expect_absent "$TMP/s2.xml"
expect_exit 2 'no masses' "$PKM" mjcf --machine 2upr-pru --out "$TMP/s3.xml"
expect_absent "$TMP/s3.xml"
finish
