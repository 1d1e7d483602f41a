#!/usr/bin/env bash
# pkm inverse-dynamics streams its states file in chunks (64k rows): the peak memory does not
# grow with the file's length, the output is complete and in order, and errors past the first
# chunk still exit 2 (a bad line, reported before any pose error) or 3 (a pose, naming its line
# and time) with no output file or temporary left behind. Needs /usr/bin/time (Debian: time).
source "$(dirname "$0")/lib.bash"
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
N=1000000
# a sanitizer build runs the generic dynamics about 50 times slower: 10^5 rows (still two chunks)
if ldd "$PKM" 2>/dev/null | grep -q 'lib[at]san'; then N=100000; fi
# Peak RSS bound, kB. Measured 2026-12-15 (docs/bounded-resources.md): 46.5 MB for 10^5 rows,
# 46.8 MB for 10^6 and 10^7 (8.4 MB of it for 3 rows: the chunk costs ~38 MB); before streaming
# 10^6 rows took 491 MB. With HDF5 output (2026-12-21, libhdf5 linked statically): 9.8 MB for 3
# rows, 50.2 MB for 10^6 (the output rows now kept as doubles per chunk). The bound is 20 % above
# the 10^6 figure: 16 B kept per row would already exceed it.
# Not checked in a sanitizer build (its shadow memory is not pkm's).
BOUND_KB=60000
[ -x /usr/bin/time ] || { echo "FAIL: /usr/bin/time is needed (Debian package 'time')"; exit 1; }

awk -v n=$N -f "$SRC/tests/cli/gen_states.awk" > "$TMP/s.csv"
/usr/bin/time -v "$PKM" inverse-dynamics --machine 3ptt-2r --states "$TMP/s.csv" --out "$TMP/e.csv" \
  2> "$TMP/time.txt" > /dev/null || fail "the $N-row run failed: $(tail -5 "$TMP/time.txt")"
rss=$(awk -F: '/Maximum resident set size/ { gsub(/ /, "", $2); print $2 }' "$TMP/time.txt")
echo "peak RSS for $N rows: $rss kB (bound $BOUND_KB kB)"
if ldd "$PKM" 2>/dev/null | grep -q 'lib[at]san'; then
  echo "sanitizer build: peak RSS not checked"
else
  [ -n "$rss" ] && [ "$rss" -lt "$BOUND_KB" ] && passes=$((passes + 1)) || fail "peak RSS $rss kB >= $BOUND_KB kB"
fi
[ "$(wc -l < "$TMP/e.csv")" -eq $((N + 1)) ] && passes=$((passes + 1)) || fail "expected $((N + 1)) output lines"
# every output row belongs to the input row of the same number (t column), none empty
paste -d, <(cut -d, -f1 "$TMP/s.csv") <(cut -d, -f1,9 "$TMP/e.csv") | awk -F, '
  NR > 1 && (($1 - $2) ^ 2 > 1e-12 || $3 == "") { print "row " NR ": t " $1 " vs " $2 ", T_A \"" $3 "\""; bad = 1; exit }
  END { exit bad }' && passes=$((passes + 1)) || fail "output rows out of order or incomplete"
[ -z "$(ls -A "$TMP" | grep pkm-tmp)" ] && passes=$((passes + 1)) || fail "temporary file left after a good run"

# errors past the first chunk (line 70001 is in the second)
head -70000 "$TMP/s.csv" > "$TMP/head.csv"
bad_row="70,700,0,500,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0"  # out of reach, after the last time of head.csv
bad_row3="0.001,700,0,500,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0"  # out of reach, at line 3
{ cat "$TMP/head.csv"; echo "70,0,0,abc,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0"; } > "$TMP/n.csv"
expect_exit 2 'n.csv:70001: column 4 (z) is not a number' "$PKM" inverse-dynamics --machine 3ptt-2r --states "$TMP/n.csv" --out "$TMP/out.csv"
expect_absent "$TMP/out.csv"
{ head -2 "$TMP/head.csv"; echo "$bad_row3"; tail -n +4 "$TMP/head.csv"; echo "70,0,0,500,0,0,0,0"; } > "$TMP/pn.csv"
expect_exit 2 'pn.csv:70001: expected 19' "$PKM" inverse-dynamics --machine 3ptt-2r --states "$TMP/pn.csv" --out "$TMP/out.csv"
expect_absent "$TMP/out.csv"
{ cat "$TMP/head.csv"; echo "$bad_row"; } > "$TMP/u.csv"
expect_exit 3 'u.csv:70001: state at t = 70 s: pose x = 700 mm' "$PKM" inverse-dynamics --machine 3ptt-2r --states "$TMP/u.csv" --out "$TMP/out.csv"
expect_absent "$TMP/out.csv"
[ -z "$(ls -A "$TMP" | grep pkm-tmp)" ] && passes=$((passes + 1)) || fail "temporary file left after an error"
finish
