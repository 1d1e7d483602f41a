#!/usr/bin/env bash
# End-to-end speed of `pkm vsi-map` (CSV written, no figures) against the vectorised NumPy
# implementation of the same model, on the same 1001 x 1001 grid, in the same run; checks
# that both give the same numbers. usage: bench/compare_numpy.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
W=0,0,1,0,0,0
PY=/usr/bin/python3
best() { sort -n | head -1; }
run_pkm() { local s e; s=$(date +%s.%N); "$B/bin/pkm" vsi-map --machine 2upr-pru --z 400 --beta -40:40:1001 --gamma -40:40:1001 --wrench $W --out "$T/pkm" --no-figures >/dev/null; e=$(date +%s.%N); echo "$e - $s" | bc; }
run_np() { local s e; s=$(date +%s.%N); $PY bench/numpy_vsi_map.py 400 -40:40:1001 -40:40:1001 $W "$T/np.csv" >/dev/null; e=$(date +%s.%N); echo "$e - $s" | bc; }
tp=$(for i in 1 2 3; do run_pkm; done | best)
tn=$(for i in 1 2; do run_np; done | best)
$PY - "$T/pkm/vsi_z400.csv" "$T/np.csv" <<'PY'
import sys, numpy as np
a = np.genfromtxt(sys.argv[1], delimiter=",", skip_header=1, usecols=(0, 1, 2))
b = np.genfromtxt(sys.argv[2], delimiter=",", skip_header=1, usecols=(0, 1, 2))
r = np.nanmax(np.abs(a[:, 2] - b[:, 2]) / np.abs(b[:, 2]))
print(f"same map: max relative difference pkm vs numpy = {r:.2e}")
assert r < 1e-8
PY
echo "pkm vsi-map 1001x1001 end to end: $tp s; numpy: $tn s; ratio numpy/pkm = $(echo "scale=1; $tn / $tp" | bc)"
