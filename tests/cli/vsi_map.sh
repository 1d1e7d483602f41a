#!/usr/bin/env bash
# pkm vsi-map: files, CSV header and statuses, figures; bad input leaves nothing behind.
source "$(dirname "$0")/lib.bash"
W=0,0,1,0,0,0
OUT="$TMP/maps"
expect_exit 0 'wrote' "$PKM" vsi-map --z 300,450 --beta -40:40:9 --gamma -40:40:5 --wrench $W --out "$OUT"
for f in vsi_z300.csv vsi_z450.csv vsi_z300.png vsi_z450.png vsi_all.png; do
  [ -s "$OUT/$f" ] || { echo "FAIL: missing $f"; fails=$((fails+1)); }
done
head -1 "$OUT/vsi_z300.csv" | grep -qx 'beta_deg,gamma_deg,vsi,status' || { echo "FAIL: header"; fails=$((fails+1)); }
[ "$(wc -l < "$OUT/vsi_z300.csv")" -eq 46 ] || { echo "FAIL: row count"; fails=$((fails+1)); }
grep -q ',,unreachable$' "$OUT/vsi_z450.csv" || { echo "FAIL: z=450 has no unreachable pose"; fails=$((fails+1)); }
grep -q ',ok$' "$OUT/vsi_z450.csv" || { echo "FAIL: z=450 has no ok pose"; fails=$((fails+1)); }
[ -z "$(ls -A "$TMP" | grep pkm-tmp)" ] || { echo "FAIL: staging folder left"; fails=$((fails+1)); }

expect_exit 0 'wrote' "$PKM" vsi-map --z 350 --beta -10:10:3 --gamma -10:10:3 --wrench $W --out "$TMP/nofig" --no-figures
[ -e "$TMP/nofig/vsi_z350.png" ] && { echo "FAIL: figure written with --no-figures"; fails=$((fails+1)); }

expect_exit 2 'TO must be greater' "$PKM" vsi-map --z 300 --beta 10:-10:5 --gamma -10:10:3 --wrench $W --out "$TMP/b1"
expect_absent "$TMP/b1"
expect_exit 2 'FROM:TO:N' "$PKM" vsi-map --z 300 --beta 10 --gamma -10:10:3 --wrench $W --out "$TMP/b2"
expect_absent "$TMP/b2"
expect_exit 2 'whole number' "$PKM" vsi-map --z 300 --beta -10:10:2.5 --gamma -10:10:3 --wrench $W --out "$TMP/b3"
expect_exit 2 'positive' "$PKM" vsi-map --z -300 --beta -10:10:3 --gamma -10:10:3 --wrench $W --out "$TMP/b4"
expect_exit 2 'given twice' "$PKM" vsi-map --z 300,300 --beta -10:10:3 --gamma -10:10:3 --wrench $W --out "$TMP/b5"
expect_exit 2 'not a finite' "$PKM" vsi-map --z nan --beta -10:10:3 --gamma -10:10:3 --wrench $W --out "$TMP/b6"
expect_exit 2 'inside (-90, 90)' "$PKM" vsi-map --z 300 --beta -100:10:3 --gamma -10:10:3 --wrench $W --out "$TMP/b7"
expect_absent "$TMP/b7"
finish
