#!/usr/bin/env bash
# pkm vsi-map refuses up front (exit 2, nothing written) a grid whose memory (> 2 GB) or time
# (> 1 h, unless --force) would be unreasonable, with the estimate in the message. One thread
# (OMP_NUM_THREADS=1) makes the time estimates independent of the machine running the test.
source "$(dirname "$0")/lib.bash"
export OMP_NUM_THREADS=1
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
W=0,0,1000,0,0,0

# memory: 1e10 poses x 102 B = 1.02 TB (dedicated kernel), and 25e6 x 102 B = 2.55 GB (generic)
expect_exit 2 'would need about 1.02 TB of memory (limit 2 GB' "$PKM" vsi-map --machine 2upr-pru --z 400 --beta -40:40:100000 \
  --gamma -40:40:100000 --wrench $W --out "$TMP/m1" --no-figures
expect_absent "$TMP/m1"
expect_exit 2 'would need about 2.55 GB of memory' "$PKM" vsi-map --machine stewart --grid x=-50:50:5000 \
  --grid y=-50:50:5000 --pose z=700,a=0,b=0,c=0 --wrench $W --out "$TMP/m2" --no-figures
expect_absent "$TMP/m2"
# figures add 17 B per pose: 19e6 poses fit without (1.94 GB), not with (2.26 GB); --force does not lift it
expect_exit 2 'B more per pose for the figures' "$PKM" vsi-map --machine stewart --grid x=-50:50:1000 \
  --grid y=-50:50:19000 --pose z=700,a=0,b=0,c=0 --wrench $W --out "$TMP/m3" --force
expect_absent "$TMP/m3"

# time: 400 maps of 4000 x 4000 poses at 0.6 us on one core = 3840 s = 1.07 h
Z=$(seq -s, 300 699)
expect_exit 2 'would take about 1.07 h on 1 core (dedicated kernel at 0.6 us per pose and core; limit 1 h)' \
  "$PKM" vsi-map --machine 2upr-pru --z "$Z" --beta -40:40:4000 --gamma -40:40:4000 --wrench $W --out "$TMP/t1" --no-figures
expect_absent "$TMP/t1"
grep -q -- '--force' "$TMP/stderr" && passes=$((passes + 1)) || fail "the time refusal does not name --force"

# the generic path's estimate is linear in the limbs (issue 17): the Stewart with 94 passive UPS
# limbs more (100 limbs) at 2 us per limb and pose; a 40 x 40 map runs (measured 90 us per
# pose, 0.15 s), 4400 x 4400 poses (19.4e6 x 200 us = 1.08 h on one core) are refused; an
# inertia map at 6 us per limb and pose: 2600 x 2600 poses (6.76e6 x 600 us = 1.13 h)
python3 - "$SRC/machines/stewart.yaml" "$TMP/stewart100.yaml" <<'PY'
import re, sys
src = open(sys.argv[1], encoding="utf-8").read().split("\n")
start = next(i for i, l in enumerate(src) if l.startswith("limbs:")) + 1
end = next(i for i, l in enumerate(src) if l.startswith("platform:"))
legs = src[start:end]
blocks = ["\n".join(legs[i * 11:(i + 1) * 11]) for i in range(6)]
extra = []
for k in range(94):
    b = re.sub(r"(name: )(leg|U|P|S)(\d)\b", lambda m: f"{m.group(1)}{m.group(2)}{m.group(3)}_p{k}", blocks[k % 6])
    b = re.sub(r"from: U(\d), to: S(\d)", lambda m: f"from: U{m.group(1)}_p{k}, to: S{m.group(2)}_p{k}", b)
    b = b.replace("limits: [450, 1100], ", "")
    b = re.sub(r"actuated: true, offset: len\d, drive: \{inertia: drive_m\},", "", b)
    extra.append(b)
open(sys.argv[2], "w", encoding="utf-8").write("\n".join(src[:end] + extra + src[end:]))
PY
expect_exit 0 "wrote" "$PKM" vsi-map --machine "$TMP/stewart100.yaml" --grid x=-50:50:40 --grid y=-50:50:40 \
  --pose z=700,a=0,b=0,c=0 --wrench $W --out "$TMP/g1" --no-figures
expect_exit 2 "would take about 1.08 h on 1 core (generic path at 200 us per pose and core" \
  "$PKM" vsi-map --machine "$TMP/stewart100.yaml" --grid x=-50:50:4400 --grid y=-50:50:4400 \
  --pose z=700,a=0,b=0,c=0 --wrench $W --out "$TMP/g2" --no-figures
expect_absent "$TMP/g2"
expect_exit 2 "would take about 1.13 h on 1 core (generic path at 600 us per pose and core" \
  "$PKM" inertia-map --machine "$TMP/stewart100.yaml" --grid x=-50:50:2600 --grid y=-50:50:2600 \
  --pose z=700,a=0,b=0,c=0 --out "$TMP/g3" --no-figures
expect_absent "$TMP/g3"

# --force lifts the time limit: the same run starts (then is interrupted: exit 130, nothing written)
"$PKM" vsi-map --machine 2upr-pru --z "$Z" --beta -40:40:4000 --gamma -40:40:4000 --wrench $W --out "$TMP/t2" --no-figures --force \
  > /dev/null 2> "$TMP/force.err" &
pid=$!
for i in $(seq 1 200); do ls -A "$TMP" | grep -q '^\.t2\.pkm-tmp-' && break; sleep 0.05; done
ls -A "$TMP" | grep -q '^\.t2\.pkm-tmp-' && passes=$((passes + 1)) || fail "--force: the run did not start ($(cat "$TMP/force.err"))"
kill -INT $pid 2>/dev/null
wait $pid
rc=$?
[ $rc = 130 ] && passes=$((passes + 1)) || fail "--force run: exit $rc after SIGINT, expected 130 ($(cat "$TMP/force.err"))"
expect_absent "$TMP/t2"
finish
