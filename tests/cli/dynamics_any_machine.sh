#!/usr/bin/env bash
# The dynamics of any format-1 machine with masses: pkm inverse-dynamics with columns found by
# name and pkm inertia-map on the gallery machines with masses; every bad states file exits 2 or 3
# naming its line and column, with no output left behind; a machine without masses exits 2.
source "$(dirname "$0")/lib.bash"
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# ---- at rest at home the efforts carry the weight: 3-PRS (z down), the three sliders together
# hold the whole 155 kg (3 x (15 + 10) + 80) against gravity: sum = -155 * 9.81 N ----
printf 't,z,z_vel,z_acc,a,a_vel,a_acc,b,b_vel,b_acc\n0,800,0,0,0,0,0,0,0,0\n0.1,810,100,0,2,10,0,1,-5,0\n' > "$TMP/prs.csv"
"$PKM" inverse-dynamics --machine "$SRC/machines/3-prs.yaml" --states "$TMP/prs.csv" --out "$TMP/prs_out.csv" 2> "$TMP/err" \
  && passes=$((passes + 1)) || fail "3-PRS inverse dynamics: $(cat "$TMP/err")"
head -1 "$TMP/prs_out.csv" | grep -q '^t,P1,P1_effort,P2,P2_effort,P3,P3_effort,P1_gravity,P2_gravity,P3_gravity,P1_inertial' \
  && passes=$((passes + 1)) || fail "3-PRS output header: $(head -1 "$TMP/prs_out.csv")"
awk -F, 'NR == 2 { s = $3 + $5 + $7; if ((s + 155 * 9.81) ^ 2 > 1e-12 * 1520.55 ^ 2) { print "sum " s; exit 1 } }' \
  "$TMP/prs_out.csv" && passes=$((passes + 1)) || fail "3-PRS static efforts do not carry the weight"
# total = gravity + inertial + velocity + tool in every row (P1: columns 3 = 8 + 11 + 14 + 17)
awk -F, 'NR > 1 { d = $3 - ($8 + $11 + $14 + $17); if (d * d > 1e-14 * ($3 * $3 + 1)) { print NR ": " d; exit 1 } }' \
  "$TMP/prs_out.csv" && passes=$((passes + 1)) || fail "3-PRS parts do not add up to the effort"

# the other gallery machines with masses, at home at rest and moving
printf 't,x,x_vel,x_acc,y,y_vel,y_acc,z,z_vel,z_acc,a,a_vel,a_acc,b,b_vel,b_acc,c,c_vel,c_acc\n0,0,0,0,0,0,0,700,0,0,0,0,0,0,0,0,0,0,0\n0.1,10,100,1000,-5,-50,200,710,100,0,1,10,50,-1,-10,0,2,20,0\n' > "$TMP/stewart.csv"
printf 't,x,x_vel,x_acc,y,y_vel,y_acc,z,z_vel,z_acc\n0,0,0,0,0,0,0,1000,0,0\n0.1,10,100,1000,-5,-50,200,1010,100,0\n' > "$TMP/tricept.csv"
printf 't,x,x_vel,x_acc,y,y_vel,y_acc,z,z_vel,z_acc,C,C_vel,C_acc,A,A_vel,A_acc\n0,0,0,0,0,0,0,400,0,0,0,0,0,0,0,0\n0.1,10,100,1000,-5,-50,200,410,100,0,5,30,0,-2,-20,0\n' > "$TMP/3ptt-2r.csv"
for m in stewart tricept 3ptt-2r; do
  "$PKM" inverse-dynamics --machine "$m" --states "$TMP/$m.csv" --out "$TMP/${m}_out.csv" 2> "$TMP/err" \
    && passes=$((passes + 1)) || fail "$m: $(cat "$TMP/err")"
  [ "$(wc -l < "$TMP/${m}_out.csv")" = 3 ] && passes=$((passes + 1)) || fail "$m: expected 2 output rows"
done

# ---- bad states: exit 2 (or 3 for a pose), naming line and column, nothing written ----
good='t,z,z_vel,z_acc,a,a_vel,a_acc,b,b_vel,b_acc'
run_bad() {  # code pattern file-content
  printf '%b' "$3" > "$TMP/bad.csv"
  rm -f "$TMP/o.csv"
  expect_exit "$1" "$2" "$PKM" inverse-dynamics --machine 3-prs --states "$TMP/bad.csv" --out "$TMP/o.csv"
  expect_absent "$TMP/o.csv"
}
run_bad 2 "bad.csv:1: missing column b_acc" "t,z,z_vel,z_acc,a,a_vel,a_acc,b,b_vel\n0,800,0,0,0,0,0,0,0\n"
run_bad 2 "bad.csv:3: column 5 (a) must be finite, got 'nan'" "$good\n0,800,0,0,0,0,0,0,0,0\n1,800,0,0,nan,0,0,0,0,0\n"
run_bad 2 "bad.csv:3: column 2 (z) is not a number: 'x'" "$good\n0,800,0,0,0,0,0,0,0,0\n1,x,0,0,0,0,0,0,0,0\n"
run_bad 2 "bad.csv:3: column 1 (t): time 0 s does not increase" "$good\n0,800,0,0,0,0,0,0,0,0\n0,800,0,0,0,0,0,0,0,0\n"
run_bad 2 "bad.csv:2: expected 10 comma-separated values, got 9" "$good\n0,800,0,0,0,0,0,0,0\n"
run_bad 2 "bad.csv:1: column 'z' is given twice" "t,z,z,z_vel\n0,1,2,3\n"
run_bad 2 "no states after the header" "$good\n"
run_bad 3 "bad.csv:3: state at t = 1 s: pose z = 5000 mm" "$good\n0,800,0,0,0,0,0,0,0,0\n1,5000,0,0,0,0,0,0,0,0\n"
# a column pkm does not read: a warning, and the run goes on
printf '%s,spindle_rpm\n0,800,0,0,0,0,0,0,0,0,12000\n' "$good" > "$TMP/extra.csv"
expect_exit 0 "column spindle_rpm not used by machine 3-PRS" "$PKM" inverse-dynamics --machine 3-prs --states "$TMP/extra.csv" --out "$TMP/o.csv"
# a machine without masses
expect_exit 2 "no masses, so no dynamics" "$PKM" inverse-dynamics --machine 2upr-pru --states "$TMP/prs.csv" --out "$TMP/o2.csv"
expect_absent "$TMP/o2.csv"
expect_exit 2 "--machine is required" "$PKM" inverse-dynamics --states "$TMP/prs.csv" --out "$TMP/o2.csv"

# ---- inertia-map ----
"$PKM" inertia-map --machine stewart --grid x=-50:50:5 --grid y=-50:50:4 --pose z=700,a=0,b=0,c=0 --out "$TMP/im" \
  > "$TMP/im.txt" 2> "$TMP/err" && passes=$((passes + 1)) || fail "inertia-map stewart: $(cat "$TMP/err")"
head -1 "$TMP/im/inertia.csv" | grep -q '^x_mm,y_mm,coupling,M_min_kg,M_max_kg,P1_inertia_kg,.*,P6_inertia_kg,status$' \
  && passes=$((passes + 1)) || fail "inertia-map header: $(head -1 "$TMP/im/inertia.csv")"
[ "$(wc -l < "$TMP/im/inertia.csv")" = 21 ] && passes=$((passes + 1)) || fail "inertia-map rows"
awk -F, 'NR > 1 && !($3 >= 0 && $3 < 1 && $4 > 0 && $5 >= $4 && $NF == "ok") { print NR ": " $0; exit 1 }' "$TMP/im/inertia.csv" \
  && passes=$((passes + 1)) || fail "inertia-map values out of their bounds"
[ -s "$TMP/im/coupling.png" ] && [ -s "$TMP/im/drive_inertia.png" ] && passes=$((passes + 1)) || fail "inertia-map figures"
expect_exit 2 "no masses, so no dynamics" "$PKM" inertia-map --machine 2upr-pru --grid beta=-10:10:3 --grid gamma=-10:10:3 --pose z=400 --out "$TMP/im2"
expect_absent "$TMP/im2"
# ---- machining on a machine other than the 3PTT-2R: the generic tool-pose inverse ----
"$PKM" machining --machine tricept --case 3axis --tip-only --origin 0,0,900 --out "$TMP/mt" > "$TMP/mt.txt" 2> "$TMP/err" \
  && passes=$((passes + 1)) || fail "machining tricept: $(cat "$TMP/err")"
for f in trajectory.csv summary.json efforts.png; do
  [ -s "$TMP/mt/$f" ] && passes=$((passes + 1)) || fail "machining tricept: no $f"
done
head -1 "$TMP/mt/trajectory.csv" | grep -q '^t,tcp_x,tcp_y,tcp_z,x,y,z,P1,P1_effort,' && passes=$((passes + 1)) \
  || fail "machining trajectory header: $(head -1 "$TMP/mt/trajectory.csv")"
# the power balance closes (residual far below the peak power) and the tool tip is on the part
python3 - "$TMP/mt/summary.json" <<'PY' && passes=$((passes + 1)) || fail "machining tricept summary"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["samples"] > 1000 and s["power_balance_residual_W"] < 1e-4 * s["peak_power_W"], s
PY
awk -F, 'NR == 2 && ($4 - 1000) ^ 2 > 1e-12 { exit 1 }' "$TMP/mt/trajectory.csv" && passes=$((passes + 1)) \
  || fail "machining: the first tool tip is not the part's vertex moved by --origin"
expect_exit 2 "cannot turn its tool" "$PKM" machining --machine 3-prs --case nominal --out "$TMP/mp"
expect_absent "$TMP/mp"
expect_exit 2 "--origin" "$PKM" machining --machine tricept --case 3axis --tip-only --origin 0,nan,900 --out "$TMP/mp"
expect_exit 3 "machining case '3axis' on Tricept" "$PKM" machining --machine tricept --case 3axis --tip-only --origin 0,0,-900 --out "$TMP/mp"
expect_absent "$TMP/mp"
expect_exit 2 "no masses" "$PKM" machining --machine exechon --case 3axis --tip-only --out "$TMP/mp"
finish
