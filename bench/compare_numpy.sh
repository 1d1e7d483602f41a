#!/usr/bin/env bash
# End-to-end speed of `pkm vsi-map` on the 1001 x 1001 (beta, gamma) map of the 2-UPR-PRU at
# z = 400 mm (no figures) against the vectorised NumPy implementation of the same model
# (bench/numpy_vsi_map.py, CSV), all in one run, interleaved, best of R:
#   the built-in name (dedicated kernel) writing CSV, npy and HDF5;
#   the format-1 file machines/2upr-pru.yaml (the generic path) writing CSV.
# Checks that every pkm output holds the numbers NumPy computes.
#   usage: bash bench/compare_numpy.sh [build-dir] [R (default 3)]
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build}
R=${2:-3}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
W=0,0,1,0,0,0
PY=/usr/bin/python3
grid=(--z 400 --beta -40:40:1001 --gamma -40:40:1001)
elapsed() { local s e; s=$(date +%s.%N); "$@" >/dev/null; e=$(date +%s.%N); echo "$e - $s" | bc; }
best() { sort -g | head -1; }
declare -A t
for r in $(seq "$R"); do
  t[csv]+="$(elapsed "$B/bin/pkm" vsi-map --machine 2upr-pru "${grid[@]}" --wrench $W --out "$T/csv" --no-figures) "
  t[npy]+="$(elapsed "$B/bin/pkm" vsi-map --machine 2upr-pru "${grid[@]}" --wrench $W --out "$T/npy" --no-figures --format npy) "
  t[hdf5]+="$(elapsed "$B/bin/pkm" vsi-map --machine 2upr-pru "${grid[@]}" --wrench $W --out "$T/h5" --no-figures --format hdf5) "
  t[generic]+="$(elapsed "$B/bin/pkm" vsi-map --machine machines/2upr-pru.yaml "${grid[@]}" --wrench $W --out "$T/gen" --no-figures) "
  [ "$r" -le 2 ] && t[numpy]+="$(elapsed $PY bench/numpy_vsi_map.py 400 -40:40:1001 -40:40:1001 $W "$T/np.csv") "
done
for k in csv npy hdf5 generic numpy; do eval "b_$k=$(echo ${t[$k]} | tr ' ' '\n' | best)"; done
$PY - "$T" <<'PY'
import sys, numpy as np, h5py
T = sys.argv[1]
ref = np.genfromtxt(f"{T}/np.csv", delimiter=",", skip_header=1, usecols=(2,)).reshape(1001, 1001)
def rel(v):
    return np.nanmax(np.abs(v - ref) / np.abs(ref))
csv = np.genfromtxt(f"{T}/csv/vsi_z400.csv", delimiter=",", skip_header=1, usecols=(2,)).reshape(1001, 1001)
gen = np.genfromtxt(f"{T}/gen/vsi_z400.csv", delimiter=",", skip_header=1, usecols=(2,)).reshape(1001, 1001)
npy = np.load(f"{T}/npy/vsi.npy")[0]
with h5py.File(f"{T}/h5/vsi.h5") as h:
    h5 = h["vsi"][0]
r = max(rel(csv), rel(gen), rel(npy), rel(h5))
assert np.array_equal(csv, npy, equal_nan=True) and np.array_equal(npy, h5, equal_nan=True), "formats differ"
print(f"same map: max relative difference pkm vs numpy = {r:.2e}; CSV, npy and HDF5 equal to the last digit")
assert r < 1e-8
PY
ratio() { echo "scale=1; $1 / $2" | bc; }
echo "pkm vsi-map 1001 x 1001 end to end, best of $R (numpy best of 2), s:"
echo "  numpy (CSV)              $b_numpy"
echo "  built-in, CSV            $b_csv   numpy/pkm = $(ratio $b_numpy $b_csv)   (goal >= 50)"
echo "  built-in, npy            $b_npy   numpy/pkm = $(ratio $b_numpy $b_npy)   (goal >= 100)"
echo "  built-in, HDF5           $b_hdf5   numpy/pkm = $(ratio $b_numpy $b_hdf5)   (goal >= 100)"
echo "  generic file, CSV        $b_generic   numpy/pkm = $(ratio $b_numpy $b_generic)   (goal >= 15); generic/built-in = $(ratio $b_generic $b_csv)   (goal <= 3)"
