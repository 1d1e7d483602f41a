#!/usr/bin/env bash
# --format csv|npy|hdf5 on vsi-map and inertia-map, 2-D maps and volumes: each form read back
# by an independent reader (numpy.load, h5py, h5dump) and compared with the CSV to the last digit.
source "$(dirname "$0")/lib.bash"
PY=/usr/bin/python3
CHECK="$SRC/tests/cli/check_grid_formats.py"
W=0,0,1,0,0,0
# a sanitizer build runs the dynamics about 50 times slower: fewer states (one chunk), one machining pair
SAN=0
if ldd "$PKM" 2>/dev/null | grep -q 'lib[at]san'; then SAN=1; fi
NSTATES=66000
[ $SAN -eq 1 ] && NSTATES=3000
check() {  # check FOLDER STEM FIELDS AXES CSV...
  if "$PY" "$CHECK" "$@" >"$TMP/check.out" 2>&1; then passes=$((passes + 1)); else
    echo "FAIL: formats differ in $1: $(head -c 800 "$TMP/check.out")"; fails=$((fails + 1)); fi
}

# the 2-UPR-PRU form (dedicated kernel): one CSV per height, one 3-D array z x beta x gamma
O="$TMP/upr"
expect_exit 0 'wrote' "$PKM" vsi-map --machine 2upr-pru --z 300,450 --beta -40:40:9 --gamma -40:40:7 --wrench $W \
  --out "$O" --format csv,npy,hdf5 --no-figures
check "$O" vsi vsi z,beta,gamma "$O/vsi_z300.csv" "$O/vsi_z450.csv"
"$PY" -c "import numpy as np, sys; v = np.load(sys.argv[1]); assert v.shape == (2, 9, 7), v.shape" "$O/vsi.npy" \
  && passes=$((passes + 1)) || { echo "FAIL: vsi.npy shape"; fails=$((fails + 1)); }

# the generic path, a 2-D map, npy only: no CSV
O="$TMP/gen"
expect_exit 0 'wrote' "$PKM" vsi-map --machine "$SRC/machines/3-prs.yaml" --grid a=-10:10:6 --grid b=-8:8:5 --pose z=790 \
  --wrench 100,0,0,0,0,0 --out "$O" --format npy --no-figures
[ -e "$O/vsi.csv" ] && { echo "FAIL: vsi.csv written with --format npy"; fails=$((fails + 1)); }
for f in vsi.npy status.npy a.npy b.npy; do [ -s "$O/$f" ] || { echo "FAIL: missing $f"; fails=$((fails + 1)); }; done

# the same map in all three forms agrees with itself
O="$TMP/gen3"
expect_exit 0 'wrote' "$PKM" vsi-map --machine "$SRC/machines/3-prs.yaml" --grid a=-10:10:6 --grid b=-8:8:5 --pose z=790 \
  --wrench 100,0,0,0,0,0 --out "$O" --format hdf5,csv,npy --no-figures
check "$O" vsi vsi a,b "$O/vsi.csv"
cmp -s "$O/vsi.npy" "$TMP/gen/vsi.npy" && passes=$((passes + 1)) || { echo "FAIL: npy differs between runs"; fails=$((fails + 1)); }

# a volume: three --grid, the first the slowest axis; CSV as rows with three coordinates
O="$TMP/vol"
expect_exit 0 'VSI volume' "$PKM" vsi-map --machine "$SRC/machines/3-prs.yaml" --grid z=740:820:4 --grid a=-12:12:5 \
  --grid b=-12:12:3 --wrench 0,0,1000,0,0,0 --out "$O" --format csv,npy,hdf5
check "$O" vsi vsi z,a,b "$O/vsi.csv"
head -1 "$O/vsi.csv" | grep -qx 'z_mm,a_deg,b_deg,vsi,status' && passes=$((passes + 1)) || { echo "FAIL: volume CSV header $(head -1 "$O/vsi.csv")"; fails=$((fails + 1)); }
[ -s "$O/vsi_slices.png" ] && passes=$((passes + 1)) || { echo "FAIL: no vsi_slices.png"; fails=$((fails + 1)); }
# a volume of the built-in 2-UPR-PRU (dedicated kernel per layer) equals its generic file
expect_exit 0 'VSI volume' "$PKM" vsi-map --machine 2upr-pru --grid z=300:450:3 --grid beta=-30:30:5 --grid gamma=-30:30:7 \
  --wrench $W --out "$TMP/vk" --format npy --no-figures
expect_exit 0 'VSI volume' "$PKM" vsi-map --machine "$SRC/machines/2upr-pru.yaml" --grid z=300:450:3 --grid beta=-30:30:5 \
  --grid gamma=-30:30:7 --wrench $W --out "$TMP/vg" --format npy --no-figures
"$PY" - "$TMP/vk/vsi.npy" "$TMP/vg/vsi.npy" "$TMP/vk/status.npy" "$TMP/vg/status.npy" <<'PY' && passes=$((passes + 1)) || { echo "FAIL: kernel and generic volumes differ"; fails=$((fails + 1)); }
import sys, numpy as np
a, b, sa, sb = (np.load(p) for p in sys.argv[1:])
assert a.shape == (3, 5, 7) and (sa == sb).all(), (a.shape, sa, sb)
r = np.nanmax(np.abs(a - b) / np.abs(b))
assert r < 1e-9, r
PY

# HDF5 read by h5dump (the HDF5 tools) too: the attributes are there as text
if command -v h5dump >/dev/null; then
  h5dump -A "$O/vsi.h5" >"$TMP/h5dump.txt" 2>&1
  grep -q 'ATTRIBUTE "machine"' "$TMP/h5dump.txt" && grep -q '3-PRS\|3-prs' "$TMP/h5dump.txt" && grep -q 'ATTRIBUTE "units"' "$TMP/h5dump.txt" \
    && passes=$((passes + 1)) || { echo "FAIL: h5dump does not show the attributes: $(head -c 400 "$TMP/h5dump.txt")"; fails=$((fails + 1)); }
fi

# inertia-map: one array per column
O="$TMP/inertia"
expect_exit 0 'wrote' "$PKM" inertia-map --machine 3ptt-2r --grid x=-40:40:5 --grid y=-30:30:4 --pose z=400,C=0,A=0 --out "$O" --format csv,npy,hdf5 --no-figures
fields=$(head -1 "$O/inertia.csv" | cut -d, -f3- | sed 's/,status$//')
check "$O" inertia "$fields" x,y "$O/inertia.csv"

# inverse-dynamics tables: a structured .npy (a record array) and an HDF5 file of columns, each
# equal to the CSV to the last digit; more states than one chunk of 65536 (two appends; one in a sanitizer build)
awk -v n=$NSTATES 'BEGIN { print "t,z,z_vel,z_acc,a,a_vel,a_acc,b,b_vel,b_acc";
  for (i = 0; i < n; i++) { t = i * 1e-4; printf "%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", t,
    800 + 10 * sin(t), 10 * cos(t), -10 * sin(t), 3 * sin(2 * t), 6 * cos(2 * t), -12 * sin(2 * t), 2 * cos(t), -2 * sin(t), -2 * cos(t) } }' > "$TMP/st.csv"
for f in csv npy hdf5; do
  expect_exit 0 'wrote' "$PKM" inverse-dynamics --machine 3-prs --states "$TMP/st.csv" --out "$TMP/id.$f" --format $f
done
expect_exit 0 'wrote' "$PKM" inverse-dynamics --machine 3-prs --states "$TMP/st.csv" --out "$TMP/id_ext.npy"
"$PY" - "$TMP/id.csv" "$TMP/id.npy" "$TMP/id.hdf5" "$TMP/id_ext.npy" <<'PY' && passes=$((passes + 1)) || { echo "FAIL: inverse-dynamics tables differ between formats"; fails=$((fails + 1)); }
import csv, sys, numpy as np, h5py
rows = list(csv.reader(open(sys.argv[1])))
head, body = rows[0], np.array([[float(x) for x in r] for r in rows[1:]])
a = np.load(sys.argv[2])
assert a.shape == (len(body),) and len(body) in (3000, 66000) and list(a.dtype.names) == head, (a.shape, a.dtype.names)
for j, n in enumerate(head):
    assert np.array_equal(a[n], body[:, j]), n
with h5py.File(sys.argv[3]) as h:
    for j, n in enumerate(head):
        assert np.array_equal(h[n][...], body[:, j]) and "units" in h[n].attrs, n
    assert h.attrs["machine"] in ("3-PRS head", b"3-PRS head"), h.attrs["machine"]
assert open(sys.argv[2], "rb").read() == open(sys.argv[4], "rb").read()
PY
expect_exit 2 "names another format" "$PKM" inverse-dynamics --machine 3-prs --states "$TMP/st.csv" --out "$TMP/bad.csv" --format npy
expect_absent "$TMP/bad.csv"
expect_exit 2 "not a format" "$PKM" inverse-dynamics --machine 3-prs --states "$TMP/st.csv" --out "$TMP/bad.x" --format parquet
expect_absent "$TMP/bad.x"

# machining: the trajectory table as npy or HDF5 (the seed-001 layout and a generic machine)
if [ $SAN -eq 0 ]; then
  expect_exit 0 'trajectory.h5' "$PKM" machining --machine 3ptt-2r --case fast --out "$TMP/mc_h5" --format hdf5
  expect_exit 0 'trajectory.csv' "$PKM" machining --machine 3ptt-2r --case fast --out "$TMP/mc_csv"
fi
expect_exit 0 'trajectory.npy' "$PKM" machining --machine tricept --case 3axis --tip-only --origin 0,0,900 --out "$TMP/mt_npy" --format npy
expect_exit 0 'trajectory.csv' "$PKM" machining --machine tricept --case 3axis --tip-only --origin 0,0,900 --out "$TMP/mt_csv"
"$PY" - "$TMP" <<'PY' && passes=$((passes + 1)) || { echo "FAIL: machining trajectories differ between formats"; fails=$((fails + 1)); }
import csv, sys, numpy as np, h5py
T = sys.argv[1]
def table(path):
    rows = list(csv.reader(open(path)))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])
import os
if os.path.exists(f"{T}/mc_csv/trajectory.csv"):  # not in a sanitizer build
    head, body = table(f"{T}/mc_csv/trajectory.csv")
    with h5py.File(f"{T}/mc_h5/trajectory.h5") as h:
        for j, n in enumerate(head):
            assert np.array_equal(h[n][...], body[:, j]), n
        assert h["T_C"].attrs["units"] == "N*m" and h["s1"].attrs["units"] == "mm"
head, body = table(f"{T}/mt_csv/trajectory.csv")
a = np.load(f"{T}/mt_npy/trajectory.npy")
assert list(a.dtype.names) == head and len(a) == len(body) > 100
for j, n in enumerate(head):
    assert np.array_equal(a[n], body[:, j]), n
PY
expect_exit 2 "not a format" "$PKM" machining --machine 3ptt-2r --case fast --out "$TMP/bad_m" --format json
expect_absent "$TMP/bad_m"

# a rerun into the same folder leaves one run's results: the old CSV goes, other files stay
O="$TMP/rerun"
expect_exit 0 'wrote' "$PKM" vsi-map --machine 2upr-pru --grid beta=-10:10:3 --grid gamma=-10:10:3 --pose z=400 --wrench $W --out "$O" --no-figures
echo mine > "$O/notes.txt"
expect_exit 0 'removed 1 file of an earlier run' "$PKM" vsi-map --machine 2upr-pru --grid beta=-10:10:5 --grid gamma=-10:10:7 \
  --pose z=400 --wrench $W --out "$O" --no-figures --format npy
[ ! -e "$O/vsi.csv" ] && [ -e "$O/notes.txt" ] && [ -e "$O/vsi.npy" ] && passes=$((passes + 1)) \
  || { echo "FAIL: rerun: $(ls "$O")"; fails=$((fails + 1)); }
expect_exit 2 'give a folder' "$PKM" vsi-map --machine 2upr-pru --grid beta --grid gamma --pose z=400 --wrench $W --out "$TMP/x.csv"
expect_absent "$TMP/x.csv"
# an HDF5 table lists its columns in order (root attribute: readers list datasets by name), its attributes are str
"$PY" - "$TMP/id.hdf5" "$TMP/id.csv" "$TMP/mt_csv/trajectory.csv" <<'PY' && passes=$((passes + 1)) || { echo "FAIL: HDF5 table order/attributes"; fails=$((fails + 1)); }
import csv, sys, h5py
head = next(csv.reader(open(sys.argv[2])))
with h5py.File(sys.argv[1]) as h:
    assert sorted(h.keys()) == sorted(head), (list(h.keys())[:5], head[:5])
    assert h.attrs["columns"] == ",".join(head)
    assert isinstance(h.attrs["machine"], str) and isinstance(h["t"].attrs["units"], str)
PY

# bad --format: exit 2 before anything is computed, nothing left behind
expect_exit 2 "'xls' is not a format" "$PKM" vsi-map --machine 2upr-pru --z 300 --beta -10:10:3 --gamma -10:10:3 --wrench $W --out "$TMP/bad1" --format xls
expect_absent "$TMP/bad1"
expect_exit 2 "given twice" "$PKM" vsi-map --machine 2upr-pru --z 300 --beta -10:10:3 --gamma -10:10:3 --wrench $W --out "$TMP/bad2" --format npy,npy
expect_absent "$TMP/bad2"
expect_exit 2 "not a format" "$PKM" inertia-map --machine 3ptt-2r --grid x=3 --grid y=3 --pose z=400,C=0,A=0 --out "$TMP/bad3" --format ""
expect_absent "$TMP/bad3"
expect_exit 2 "three (a volume)" "$PKM" vsi-map --machine 2upr-pru --grid z --grid beta --grid gamma --grid z --wrench $W --out "$TMP/bad4"
expect_absent "$TMP/bad4"
expect_exit 2 "given twice" "$PKM" vsi-map --machine 2upr-pru --grid z --grid beta --grid z --wrench $W --out "$TMP/bad5"
# a volume's memory estimate refuses what would not fit
expect_exit 2 "of memory" "$PKM" vsi-map --machine 2upr-pru --grid z=300:400:2000 --grid beta=-40:40:2000 --grid gamma=-40:40:2000 --wrench $W --out "$TMP/bad6" --format npy
expect_absent "$TMP/bad6"
finish
