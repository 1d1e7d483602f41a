#!/usr/bin/env bash
# The machine gallery: for every machines/*.yaml, `pkm machine check` (report and drawing at home)
# and the VSI map of its docs page, into out/gallery/<name>/. With --docs, the drawings and maps
# are copied into docs/machines/ (<name>.png, <name>_vsi.png) as the pages show them.
set -euo pipefail
cd "$(dirname "$0")/.."
pkm=build/bin/pkm
W=1,1,1,1000,1000,1000
declare -A grid=(
  [2upr-pru]="--grid beta=-40:40:81 --grid gamma=-40:40:81 --pose z=400"
  [3-prs]="--grid a=-30:30:61 --grid b=-30:30:61 --pose z=790"
  [3ptt-2r]="--grid x=-150:150:61 --grid y=-150:150:61 --pose z=400,C=0,A=0"
  [exechon]="--grid a=-25:25:51 --grid b=-25:25:51 --pose z=900"
  [stewart]="--grid a=-15:15:61 --grid b=-15:15:61 --pose x=0,y=0,z=700,c=0"
  [tricept]="--grid x=-300:300:61 --grid y=-300:300:61 --pose z=1000"
  [3-rrr]="--grid x=-60:60:61 --grid y=-60:60:61 --pose c=0"
  [hexaglide]="--grid a=-8:8:33 --grid b=-8:8:33 --pose x=0,y=0,z=450,c=0"
)
for f in machines/*.yaml; do
  name=$(basename "$f" .yaml)
  out="out/gallery/$name"
  mkdir -p "$out"
  "$pkm" machine check "$f" --png "$out/$name.png" > "$out/check.txt"
  # shellcheck disable=SC2086
  "$pkm" vsi-map --machine "$f" ${grid[$name]:?no map grid for $name in scripts/gallery.sh} --wrench "$W" --out "$out/map" > "$out/map.txt"
  echo "gallery: $name: $(grep -c ',ok$' "$out/map/vsi.csv") of $(($(wc -l < "$out/map/vsi.csv") - 1)) map poses ok"
  if [ "${1:-}" = "--docs" ]; then
    cp "$out/$name.png" "docs/machines/$name.png"
    cp "$out/map/vsi.png" "docs/machines/${name}_vsi.png"
  fi
done
