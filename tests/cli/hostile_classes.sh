#!/usr/bin/env bash
# Classes of hostile input found by a hostile user (issue 17): each ends in exit 2 with a short
# message naming the problem, never a crash (139), an internal error (1) or megabytes of stderr.
source "$(dirname "$0")/lib.bash"
demo="$SRC/tests/data/3rps-demo.yaml"
W=0,0,1,0,0,0
H="$TMP/h"
mkdir -p "$H"

short_stderr() {  # the last message is at most $1 bytes
  local n; n=$(wc -c < "$TMP/stderr")
  if [ "$n" -gt "$1" ]; then echo "FAIL: $2: stderr has $n bytes (at most $1)"; fails=$((fails + 1)); else passes=$((passes + 1)); fi
}

python3 - "$H" "$demo" <<'PY'
import sys
out, demo = sys.argv[1], open(sys.argv[2], encoding="utf-8").read()
def w(name, data):
    open(f"{out}/{name}", "wb").write(data if isinstance(data, bytes) else data.encode())
head = ("format: pkm-machine/1\nname: long limb\npose: {rotation: [[a, x], [b, y], [c, z]], task: [z]}\n"
        "home: {x: 0, y: 0, z: 100, a: 0, b: 0, c: 0}\nlimbs:\n  - name: snake\n    joints:\n")
w("r25.yaml", head + "".join(f"      - {{name: R{i}, type: R, at: [0, 0, {4*i}], axis: [1, 0, 0]}}\n" for i in range(25)))
w("s9.yaml", head + "".join(f"      - {{name: S{i}, type: S, at: [0, 0, {4*i}]}}\n" for i in range(9)))
w("latin1.yaml", demo.replace("name: leg1", "name: leg\xe91").encode("latin-1"))
w("second-doc.yaml", demo + "---\nformat: pkm-machine/1\nname: another\n")
w("big.yaml", demo + "# " + "x" * (1 << 20) + "\n")
params = "".join(f"  p{i}: {i}\n" for i in range(9000))
w("many-params.yaml", demo.replace("parameters: {rb: 200, rp: 100, h: 300, d: 30, c2: \"cos(120*deg)\", s2: \"sin(120*deg)\"}",
      "parameters:\n  rb: 200\n  rp: 100\n  h: 300\n  d: 30\n  c2: \"cos(120*deg)\"\n  s2: \"sin(120*deg)\"\n" + params))
bad = "".join(f"  q{i}: \"1 +\"\n" for i in range(9000))
w("many-bad.yaml", demo.replace("parameters: {rb: 200, rp: 100, h: 300, d: 30, c2: \"cos(120*deg)\", s2: \"sin(120*deg)\"}",
      "parameters:\n  rb: 200\n  rp: 100\n  h: 300\n  d: 30\n  c2: \"cos(120*deg)\"\n  s2: \"sin(120*deg)\"\n" + bad))
w("101-limbs.yaml", head.split("limbs:")[0] + "limbs:\n" + "".join(
    f"  - name: l{i}\n    joints:\n      - {{name: S{i}, type: S, at: [{i}, 0, 0]}}\n" for i in range(101)))
w("10001-params.yaml", "format: pkm-machine/1\nname: p\nparameters:\n" + "".join(f"  p{i}: {i}\n" for i in range(10001)))
w("long-expr.yaml", demo.replace("d: 30,", 'd: "' + "1 + " * 50000 + '",', 1))
PY

# 1. more freedoms in a limb than the fixed-size rank tests hold: a message, not a segfault
for f in r25.yaml s9.yaml; do
  expect_exit 2 "pkm supports at most 24 a limb" "$PKM" machine check "$H/$f" --no-figure
  expect_exit 2 "$f:6:5: limb snake has" "$PKM" stiffness --machine "$H/$f" --pose z=100 --wrench $W
done

# 2. bytes that are not UTF-8, in a file or a path; paths the system refuses
expect_exit 2 "latin1.yaml:10:" "$PKM" stiffness --machine "$H/latin1.yaml" --pose z=320,a=5,b=-4 --wrench $W --json
expect_exit 2 "is not UTF-8 text" "$PKM" machine check "$H/latin1.yaml" --no-figure
cp "$demo" "$H/$(printf 'caf\xe9.yaml')"
expect_exit 2 "is not UTF-8 text" "$PKM" stiffness --machine "$H/$(printf 'caf\xe9.yaml')" --pose z=320,a=5,b=-4 --wrench $W --json
ln -s "$H/loop2" "$H/loop1"; ln -s "$H/loop1" "$H/loop2"
expect_exit 2 "Too many levels of symbolic links" "$PKM" stiffness --machine "$H/loop1" --pose z=320,a=5,b=-4 --wrench $W
long=$(printf 'x%.0s' $(seq 300))
expect_exit 2 "File name too long" "$PKM" machine check "$H/$long.yaml" --no-figure
expect_exit 2 "" "$PKM" vsi-map --machine "$demo" --grid a=-5:5:3 --grid b=-5:5:3 --pose z=320 --wrench $W --out "$H/$long" --no-figures
grep -q "internal error" "$TMP/stderr" && { echo "FAIL: --out with a 300-character name is an internal error"; fails=$((fails + 1)); }

# 6. a second YAML document is an error, not silently ignored
expect_exit 2 "a second YAML document" "$PKM" machine check "$H/second-doc.yaml" --no-figure
# a ',' where a node should start: yaml-cpp's LoadAll looped for ever on it (found by fuzz/format1)
printf ',' > "$H/comma.yaml"
expect_exit 2 "comma.yaml:1:1: not a valid YAML file: unexpected ','" timeout 20 "$PKM" machine check "$H/comma.yaml" --no-figure
sed 's/^# (cos phi_i, sin phi_i, 0)/, (cos phi_i, sin phi_i, 0)/' "$SRC/machines/3-prs.yaml" > "$H/comma-line.yaml"
expect_exit 2 "comma-line.yaml:10:1: not a valid YAML file: unexpected ','" timeout 20 "$PKM" stiffness --machine "$H/comma-line.yaml" \
  --pose z=800,a=0,b=0 --wrench $W
# a top-level key given twice is the whole message (not also every expression over the other
# copy); a tab in the indentation is named as such
sed 's/^parameters: /parameters: {rb: 1}\nparameters: /' "$demo" > "$H/dup-key.yaml"
expect_exit 2 "dup-key.yaml:4:1: '(top level).parameters' is given twice" "$PKM" machine check "$H/dup-key.yaml" --no-figure
grep -q "(1 problem)" "$TMP/stderr" || { echo "FAIL: a duplicated top-level key is followed by other problems"; fails=$((fails + 1)); }
sed 's/^  - name: leg1/\t- name: leg1/' "$demo" > "$H/tab.yaml"
expect_exit 2 "this line is indented with a tab: YAML indents with spaces" "$PKM" machine check "$H/tab.yaml" --no-figure

# 5. bounded inputs and bounded messages
expect_exit 2 "pkm reads machine files of at most 1048576 bytes" "$PKM" machine check "$H/big.yaml" --no-figure
expect_exit 2 "is not a parameter of this file (did you mean rb? its parameters: rb, rp, h, d, c2, s2, ... (9006 in all))" "$PKM" stiffness --machine "$H/many-params.yaml" \
  --set rbb=1 --pose z=320,a=5,b=-4 --wrench $W
short_stderr 1000 "--set of an unknown name among 9006 parameters"
expect_exit 2 "... and 8980 more" "$PKM" machine check "$H/many-bad.yaml" --no-figure
short_stderr 12000 "9000 bad parameters"
expect_exit 2 "101-limbs.yaml:6:3: 101 limbs; pkm reads at most 100" "$PKM" machine check "$H/101-limbs.yaml" --no-figure
expect_exit 2 "10001 parameters; pkm reads at most 10000" "$PKM" machine check "$H/10001-params.yaml" --no-figure
short_stderr 1000 "10001 parameters"
expect_exit 2 "cannot evaluate" "$PKM" machine check "$H/long-expr.yaml" --no-figure
short_stderr 1000 "an error in a 200 kB expression"

# 3. nothing non-finite with exit 0: wrenches outside the representable range are refused
for w in 1e308,0,0,0,0,0 1e-160,0,0,0,0,0 1e-300,0,0,0,0,0 1e200,1,1,1,1,1; do
  expect_exit 2 "is outside the magnitudes pkm computes with" "$PKM" stiffness --machine "$demo" --pose z=320,a=5,b=-4 --wrench $w --json
  expect_exit 2 "is outside the magnitudes pkm computes with" "$PKM" vsi-map --machine "$demo" --grid a=-5:5:3 --grid b=-5:5:3 \
    --pose z=320 --wrench $w --out "$H/m_$w" --no-figures
  expect_absent "$H/m_$w"
done
# moduli at the edge of floating point: finite numbers, flagged ill-conditioned, never inf or NaN
sed 's/E: 210000, G: 80000/E: 1e-300, G: 4e-301/' "$demo" > "$H/tiny-E.yaml"
expect_exit 0 "ill-conditioned" "$PKM" stiffness --machine "$H/tiny-E.yaml" --pose z=320,a=5,b=-4 --wrench 1,1,1,1000,1000,1000 --json
grep -qiE "inf|nan|null" "$TMP/stdout" && { echo "FAIL: non-finite numbers printed with exit 0"; fails=$((fails + 1)); }
# a failed CalculiX solve (the tiny moduli) quotes the solver's log, and names no file it has deleted
if command -v ccx >/dev/null; then
  expect_exit 3 "the last lines of pkm_fe.log" "$PKM" fe-check --machine "$H/tiny-E.yaml" --pose z=320,a=5,b=-4 \
    --wrench 1,1,1,1000,1000,1000 --out "$H/fe_tiny"
  grep -q "pkm-tmp" "$TMP/stderr" && { echo "FAIL: the fe-check error names a deleted staging path"; fails=$((fails + 1)); }
  expect_absent "$H/fe_tiny"
fi
# right exit code, right message: huge and tiny axes are axes, far points are named as such
sed 's/axis: \[0, 1, 0\]}/axis: [0, 1e300, 0]}/' "$demo" > "$H/axis-big.yaml"
sed 's/axis: \[0, 1, 0\]}/axis: [0, 1e-200, 0]}/' "$demo" > "$H/axis-tiny.yaml"
for f in axis-big.yaml axis-tiny.yaml; do
  expect_exit 0 "actuators at home: P1 (leg1) = 316.2278 mm" "$PKM" machine check "$H/$f" --no-figure
done
sed 's/^home: {x: 0/point: [1e200, 0, 0]\nhome: {x: 0/' "$demo" > "$H/far-point.yaml"
expect_exit 2 "far-point.yaml:8:8: the reference point o lies 1e+200 mm from the platform origin, more than 1e+06 times" \
  "$PKM" machine check "$H/far-point.yaml" --no-figure
expect_exit 2 "its point is beyond 1e+12 mm from the base origin" "$PKM" machine check "$demo" --set h=1e300 --no-figure
grep -q "zero length" "$TMP/stderr" && { echo "FAIL: segments between joints beyond the coordinates' limit are also called zero-length"; fails=$((fails + 1)); }

# 4. scale: the 3-PRS with every length (geometry, sections, ranges, slide limits) times s is the
# same machine: the mobility check passes, a pose closes with status ok, the VSI under the
# corresponding wrench (forces times s^2, moments times s^3) is the one at s = 1 times s^-3, and a
# map has every pose ok (before: s = 1e3 singular poses, 1e6 a failed mobility check, 1e-6
# ill-conditioned, 1e-12 zero-length segments)
scales="1e-12 1e-6 1e-3 1e3 1e6 1e9"
python3 - "$H" "$SRC/machines/3-prs.yaml" $scales <<'PY'
import re, sys
out, src = sys.argv[1], open(sys.argv[2], encoding="utf-8").read()
for name in sys.argv[3:]:
    s = float(name)
    t = src
    for p in ("rb", "rp", "L", "s0", "leg_d", "leg_t"):
        t, n = re.subn(rf"^(  {p}: )([0-9.e+-]+)", lambda m: m.group(1) + repr(float(m.group(2)) * s), t, flags=re.M)
        assert n == 1, p
    t = t.replace("z: [700, 880]", f"z: [{700 * s!r}, {880 * s!r}]").replace("limits: [50, 600]", f"limits: [{50 * s!r}, {600 * s!r}]")
    open(f"{out}/3prs-x{name}.yaml", "w", encoding="utf-8").write(t)
PY
kappa1=$("$PKM" stiffness --machine "$SRC/machines/3-prs.yaml" --pose z=800,a=5,b=-4 --wrench 0.3,-0.5,1,40,-60,25 --json |
         python3 -c 'import json, sys; print(json.load(sys.stdin)["vsi"])')
for s in $scales; do
  f="$H/3prs-x$s.yaml"
  z=$(python3 -c "print(repr(800 * $s))")
  w=$(python3 -c "s = $s; print(','.join(repr(v) for v in (0.3*s*s, -0.5*s*s, s*s, 40*s**3, -60*s**3, 25*s**3)))")
  expect_exit 0 "mobility: 6 - rank of the constraint wrenches at home (3) = 3" "$PKM" machine check "$f" --no-figure
  expect_exit 0 '"status": "ok"' "$PKM" stiffness --machine "$f" --pose "z=$z,a=5,b=-4" --wrench "$w" --json
  python3 -c "import json, sys; k = json.load(open(sys.argv[1]))['vsi']; d = abs(k * $s**3 - $kappa1) / $kappa1
sys.exit(0 if d < 1e-11 else 'VSI of the 3-PRS scaled by $s: %r, times s^3 off by %.2g relative' % (k, d))" "$TMP/stdout" ||
    fails=$((fails + 1))
  expect_exit 0 "vsi.csv" "$PKM" vsi-map --machine "$f" --grid a=-25:25:3 --grid b=-25:25:3 --pose "z=$z" --wrench "$w" \
    --out "$H/map-x$s" --no-figures
  grep -qE "vsi.csv +[^ ]+ +[^ ]+ +[^ ]+ +100.0 " "$TMP/stdout" || { echo "FAIL: a map of the 3-PRS scaled by $s has poses not ok"; cat "$TMP/stdout"; fails=$((fails + 1)); }
done
finish
