#!/usr/bin/env bash
# pkm mjcf: writes a MuJoCo model; bad input leaves nothing behind.
source "$(dirname "$0")/lib.bash"
expect_exit 0 'wrote' "$PKM" mjcf --machine 3ptt-2r --out "$TMP/m.xml"
grep -q '<mujoco model="3ptt-2r"' "$TMP/m.xml" || { echo "FAIL: not MJCF"; fails=$((fails+1)); }
grep -q '<connect' "$TMP/m.xml" || { echo "FAIL: no loop closures"; fails=$((fails+1)); }
expect_exit 2 'expected 5 comma-separated' "$PKM" mjcf --machine 3ptt-2r --out "$TMP/b.xml" --reference 0,0,500
expect_absent "$TMP/b.xml"
expect_exit 3 "error" "$PKM" mjcf --machine 3ptt-2r --out "$TMP/c.xml" --reference 800,0,500,0,0
expect_absent "$TMP/c.xml"
# any format-1 machine with masses: a tree of its limbs, welded to a free platform, a motor per actuator
expect_exit 0 'wrote' "$PKM" mjcf --machine stewart --out "$TMP/s.xml"
[ "$(grep -c '<weld body1=' "$TMP/s.xml")" = 6 ] && [ "$(grep -c '<motor ' "$TMP/s.xml")" = 6 ] \
  && grep -q '<freejoint name="platform"/>' "$TMP/s.xml" && grep -q 'type="ball"' "$TMP/s.xml" \
  && passes=$((passes + 1)) || { echo "FAIL: stewart MJCF structure"; fails=$((fails + 1)); }
expect_exit 2 '--reference: only for the 3PTT-2R' "$PKM" mjcf --machine stewart --reference 0,0,500,0,0 --out "$TMP/s2.xml"
expect_absent "$TMP/s2.xml"
expect_exit 2 'no masses' "$PKM" mjcf --machine 2upr-pru --out "$TMP/s3.xml"
expect_absent "$TMP/s3.xml"
finish
