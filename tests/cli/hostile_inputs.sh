#!/usr/bin/env bash
# Hostile machine files (issue 8 item 3): `pkm stiffness --machine FILE` and `pkm machine check
# FILE` end in exit 2 with a message naming the file, never a crash or a hang (timeout 20 s:
# exit 124). The same inputs, and those found by fuzzing, are run through the loaders
# themselves by CTest fuzz.corpus.format1 / fuzz.corpus.dedicated (fuzz/corpus/).
source "$(dirname "$0")/lib.bash"
H="$TMP/hostile"
mkdir -p "$H"
demo="$SRC/tests/data/3rps-demo.yaml"
python3 - "$H" "$demo" <<'PY'
import random, sys
out, demo = sys.argv[1], open(sys.argv[2]).read()
deep = 1_000_000
rng = random.Random(8)
def w(name, data):
    open(f"{out}/{name}", "wb").write(data if isinstance(data, bytes) else data.encode())
w("nested.yaml", "[" * 100_000 + "]" * 100_000)
w("nested-map.yaml", "{a: " * 100_000 + "1" + "}" * 100_000)
w("expression.yaml", demo.replace("d: 30,", 'd: "' + "(" * deep + "30" + ")" * deep + '",', 1))
w("minus.yaml", demo.replace("d: 30,", 'd: "' + "-" * deep + "30" + '",', 1))
w("1e309.yaml", demo.replace("d: 30,", "d: 1e309,", 1))
w("nan.yaml", demo.replace("d: 30,", "d: .nan,", 1))
w("empty.yaml", "")
w("junk.yaml", bytes(rng.randrange(256) for _ in range(4096)))
w("key.yaml", "machine: 2upr-pru\n[a]: 1\n")  # was an internal error (exit 1) before the fix
PY
# what each must say (stderr), besides naming the file
declare -A why=(
  [nested.yaml]="not a valid YAML file"
  [nested-map.yaml]="not a valid YAML file"
  [expression.yaml]="pkm reads machine files of at most 1048576 bytes"
  [minus.yaml]="nested deeper than"
  [1e309.yaml]="out of the range of a double"
  [nan.yaml]="must be a finite number"
  [empty.yaml]="not a machine file"
  [junk.yaml]="is not UTF-8 text"
  [key.yaml]="keys must be plain names"
)
for f in nested.yaml nested-map.yaml expression.yaml minus.yaml 1e309.yaml nan.yaml empty.yaml junk.yaml key.yaml; do
  expect_exit 2 "${why[$f]}" timeout 20 "$PKM" stiffness --machine "$H/$f" --pose z=300,a=0,b=0 --wrench 0,0,1,0,0,0
  grep -qF "$f" "$TMP/stderr" || { echo "FAIL: stiffness on $f: the message does not name the file"; fails=$((fails + 1)); }
  expect_exit 2 "${why[$f]}" timeout 20 "$PKM" machine check "$H/$f" --no-figure
  grep -qF "$f" "$TMP/stderr" || { echo "FAIL: machine check on $f: the message does not name the file"; fails=$((fails + 1)); }
done
finish
