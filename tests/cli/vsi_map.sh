#!/usr/bin/env bash
# pkm vsi-map: files, CSV header and statuses, figures; bad input leaves nothing behind.
source "$(dirname "$0")/lib.bash"
W=0,0,1,0,0,0
OUT="$TMP/maps"
expect_exit 0 'wrote' "$PKM" vsi-map --machine 2upr-pru --z 300,450 --beta -40:40:9 --gamma -40:40:5 --wrench $W --out "$OUT"
for f in vsi_z300.csv vsi_z450.csv vsi_z300.png vsi_z450.png vsi_all.png; do
  [ -s "$OUT/$f" ] || { echo "FAIL: missing $f"; fails=$((fails+1)); }
done
head -1 "$OUT/vsi_z300.csv" | grep -qx 'beta_deg,gamma_deg,vsi,status' || { echo "FAIL: header"; fails=$((fails+1)); }
[ "$(wc -l < "$OUT/vsi_z300.csv")" -eq 46 ] || { echo "FAIL: row count"; fails=$((fails+1)); }
grep -q ',,unreachable$' "$OUT/vsi_z450.csv" || { echo "FAIL: z=450 has no unreachable pose"; fails=$((fails+1)); }
grep -q ',ok$' "$OUT/vsi_z450.csv" || { echo "FAIL: z=450 has no ok pose"; fails=$((fails+1)); }
[ -z "$(ls -A "$TMP" | grep pkm-tmp)" ] || { echo "FAIL: staging folder left"; fails=$((fails+1)); }

expect_exit 0 'wrote' "$PKM" vsi-map --machine 2upr-pru --z 350 --beta -10:10:3 --gamma -10:10:3 --wrench $W --out "$TMP/nofig" --no-figures
[ -e "$TMP/nofig/vsi_z350.png" ] && { echo "FAIL: figure written with --no-figures"; fails=$((fails+1)); }

expect_exit 2 'TO must be greater' "$PKM" vsi-map --machine 2upr-pru --z 300 --beta 10:-10:5 --gamma -10:10:3 --wrench $W --out "$TMP/b1"
expect_absent "$TMP/b1"
expect_exit 2 'FROM:TO:N' "$PKM" vsi-map --machine 2upr-pru --z 300 --beta 10 --gamma -10:10:3 --wrench $W --out "$TMP/b2"
expect_absent "$TMP/b2"
expect_exit 2 'whole number' "$PKM" vsi-map --machine 2upr-pru --z 300 --beta -10:10:2.5 --gamma -10:10:3 --wrench $W --out "$TMP/b3"
expect_exit 2 'positive' "$PKM" vsi-map --machine 2upr-pru --z -300 --beta -10:10:3 --gamma -10:10:3 --wrench $W --out "$TMP/b4"
expect_exit 2 'given twice' "$PKM" vsi-map --machine 2upr-pru --z 300,300 --beta -10:10:3 --gamma -10:10:3 --wrench $W --out "$TMP/b5"
expect_exit 2 'not a finite' "$PKM" vsi-map --machine 2upr-pru --z nan --beta -10:10:3 --gamma -10:10:3 --wrench $W --out "$TMP/b6"
expect_exit 2 'inside (-90, 90)' "$PKM" vsi-map --machine 2upr-pru --z 300 --beta -100:10:3 --gamma -10:10:3 --wrench $W --out "$TMP/b7"
expect_absent "$TMP/b7"

# a grid coordinate without FROM:TO maps over the file's range (41 points, or N)
demo="$SRC/tests/data/3rps-demo.yaml"
expect_exit 0 'vsi.csv' "$PKM" vsi-map --machine "$demo" --grid a --grid b=5 --pose z=320 --wrench $W --out "$TMP/r1" --no-figures
python3 - "$TMP/r1/vsi.csv" <<'PY' || { echo "FAIL: --grid a --grid b=5 is not 41 x 5 poses over the ranges"; fails=$((fails+1)); }
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
a = sorted({float(r["a_deg"]) for r in rows}); b = sorted({float(r["b_deg"]) for r in rows})
assert len(rows) == 41 * 5 and len(a) == 41 and len(b) == 5, (len(rows), len(a), len(b))
assert a[0] == -20 and a[-1] == 20 and b[0] == -20 and b[-1] == 20 and abs(a[1] - a[0] - 1) < 1e-12, (a[:2], b)
PY
sed 's/^  ranges: .*$//' "$demo" > "$TMP/noranges.yaml"
expect_exit 2 'gives no range for a; write --grid a=FROM:TO:N' "$PKM" vsi-map --machine "$TMP/noranges.yaml" --grid a --grid b=-5:5:3 --pose z=320 --wrench $W --out "$TMP/r2"
expect_absent "$TMP/r2"
expect_exit 2 'must be a whole number from 2 to 1000000' "$PKM" vsi-map --machine "$demo" --grid a=2.5 --grid b=3 --pose z=320 --wrench $W --out "$TMP/r3"
finish
