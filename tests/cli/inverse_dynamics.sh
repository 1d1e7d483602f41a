#!/usr/bin/env bash
# pkm inverse-dynamics: good path (built-in and machine file agree, static weight balance),
# and each bad input with its exit code, message and no output file left behind.
# usage: bash inverse_dynamics.sh <path-to-pkm> <source-dir>
set -u
pkm="$1"; src="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
header="t,x,y,z,th1,th2,vx,vy,vz,w1,w2,ax,ay,az,al1,al2,Fx,Fy,Fz"

# expect CODE PATTERN -- args...: exit code, stderr pattern, and no --out file
expect() {
  local code="$1" pattern="$2"; shift 3
  rm -f "$tmp/out.csv"
  "$pkm" "$@" 2> "$tmp/err" > /dev/null; local rc=$?
  [ "$rc" = "$code" ] || fail "expected exit $code, got $rc for: $* ($(cat "$tmp/err"))"
  grep -q -- "$pattern" "$tmp/err" || fail "stderr lacks '$pattern' for: $* ($(cat "$tmp/err"))"
  [ ! -e "$tmp/out.csv" ] || fail "output left behind for: $*"
}

# ---- good path ----
{
  echo "$header"
  echo "0,0,0,500,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0"
  echo "0.01,100,-50,450,0.5,0.3,200,100,-50,1,0.5,1000,-500,300,2,1,12,-5,27.5"
  echo "0.02,-120,80,520,-1,-0.4,-100,50,80,-0.5,0.2,-800,600,-200,-1,0.5,-10,3,27.5"
} > "$tmp/states.csv"
"$pkm" inverse-dynamics --machine 3ptt-2r --states "$tmp/states.csv" --out "$tmp/a.csv" || fail "good run failed"
[ "$(head -1 "$tmp/a.csv")" = "t,s1,s2,s3,F1,F2,F3,T_C,T_A" ] || fail "wrong output header: $(head -1 "$tmp/a.csv")"
[ "$(wc -l < "$tmp/a.csv")" = 4 ] || fail "expected 3 data rows"
"$pkm" inverse-dynamics --machine "$src/machines/dedicated/3ptt-2r.yaml" --states "$tmp/states.csv" --out "$tmp/b.csv" || fail "machine-file run failed"
cmp -s "$tmp/a.csv" "$tmp/b.csv" || fail "machine file and built-in machine differ"
# at rest at home: s_i = 500 + sqrt(495^2 - 200^2) = 952.797 mm, sum of screw forces = total weight
# (3*15 + 6*1.5 + 20 + 12 + 10 kg) * 9.81 = 941.76 N, head torques 0
awk -F, 'NR == 2 {
  if (($2 - 952.796864) ^ 2 > 1e-6) { print "s1 " $2; exit 1 }
  if (($5 + $6 + $7 - 941.76) ^ 2 > 1e-6) { print "sum F " $5 + $6 + $7; exit 1 }
  if ($8 ^ 2 > 1e-12 || $9 ^ 2 > 1e-12) { print "T " $8 " " $9; exit 1 } }' "$tmp/a.csv" || fail "static home row wrong"

# ---- bad inputs: exit 2 naming the line ----
good_row="0,0,0,500,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0"
printf 't,x,y,z,th1,th2,vx,vy,vz,w1,w2,ax,ay,az,al1,al2,Fx,Fy\n%s\n' "$good_row" > "$tmp/h.csv"
expect 2 "wrong header" -- inverse-dynamics --machine 3ptt-2r --states "$tmp/h.csv" --out "$tmp/out.csv"
printf '%s\n%s\n0.01,0,0,abc,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n' "$header" "$good_row" > "$tmp/n.csv"
expect 2 "n.csv:3: column 4 (z) is not a number" -- inverse-dynamics --machine 3ptt-2r --states "$tmp/n.csv" --out "$tmp/out.csv"
printf '%s\n%s\n0.01,0,0,500,0,nan,0,0,0,0,0,0,0,0,0,0,0,0,0\n' "$header" "$good_row" > "$tmp/nan.csv"
expect 2 "nan.csv:3: column 6 (th2) must be finite" -- inverse-dynamics --machine 3ptt-2r --states "$tmp/nan.csv" --out "$tmp/out.csv"
printf '%s\n%s\n0.01,0,0,500,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n' "$header" "$good_row" > "$tmp/c.csv"
expect 2 "c.csv:3: expected 19" -- inverse-dynamics --machine 3ptt-2r --states "$tmp/c.csv" --out "$tmp/out.csv"
printf '%s\n%s,7\n' "$header" "$good_row" > "$tmp/c2.csv"
expect 2 "c2.csv:2: expected 19" -- inverse-dynamics --machine 3ptt-2r --states "$tmp/c2.csv" --out "$tmp/out.csv"
expect 2 "cannot open" -- inverse-dynamics --machine 3ptt-2r --states "$tmp/missing.csv" --out "$tmp/out.csv"
sed 's/link_length: 495/link_length: -495/' "$src/machines/dedicated/3ptt-2r.yaml" > "$tmp/bad.yaml"
expect 2 "geometry.link_length" -- inverse-dynamics --machine "$tmp/bad.yaml" --states "$tmp/states.csv" --out "$tmp/out.csv"
expect 2 "does not exist" -- inverse-dynamics --machine nosuch.yaml --states "$tmp/states.csv" --out "$tmp/out.csv"

# ---- unreachable pose / joint limit: exit 3 naming the line and the time ----
printf '%s\n%s\n0.25,700,0,500,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n' "$header" "$good_row" > "$tmp/u.csv"
expect 3 "u.csv:3: state at t = 0.25 s: pose x = 700 mm, y = 0 mm, z = 500 mm, C = 0 deg, A = 0 deg is unreachable" -- inverse-dynamics --machine 3ptt-2r --states "$tmp/u.csv" --out "$tmp/out.csv"
# the Hooke joints' limits of machines/3ptt-2r.yaml (each angle +-hooke deg from home)
printf '%s\n0.5,240,0,500,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\n' "$header" > "$tmp/l.csv"
expect 3 "l.csv:2: state at t = 0.5 s: .* outside the joint limits: joint U" -- inverse-dynamics --machine 3ptt-2r --set hooke=10 --states "$tmp/l.csv" --out "$tmp/out.csv"
echo "ok"
