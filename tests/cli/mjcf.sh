#!/usr/bin/env bash
# pkm mjcf: writes a MuJoCo model; bad input leaves nothing behind.
source "$(dirname "$0")/lib.bash"
expect_exit 0 'wrote' "$PKM" mjcf --out "$TMP/m.xml"
grep -q '<mujoco model="3ptt-2r"' "$TMP/m.xml" || { echo "FAIL: not MJCF"; fails=$((fails+1)); }
grep -q '<connect' "$TMP/m.xml" || { echo "FAIL: no loop closures"; fails=$((fails+1)); }
expect_exit 2 'expected 5 comma-separated' "$PKM" mjcf --out "$TMP/b.xml" --reference 0,0,500
expect_absent "$TMP/b.xml"
expect_exit 3 "error" "$PKM" mjcf --out "$TMP/c.xml" --reference 800,0,500,0,0
expect_absent "$TMP/c.xml"
finish
