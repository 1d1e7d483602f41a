#!/usr/bin/env bash
# Functions a reader can hold (issue 15): no function in src/ or apps/ over 100 lines unless the
# comment just above it gives a reason (`long-function: why`), checked by
# scripts/long_functions.py. The checker itself is tried on a small file first, so that a scan
# that finds nothing cannot pass.
source "$(dirname "$0")/lib.bash"
cd "$SRC" || exit 1

check=scripts/long_functions.py
{
  echo 'namespace a {'
  echo 'int short_one(int x) { return x; }'
  echo '// long-function: kept whole for this test'
  echo 'int allowed(int x) {'
  for i in $(seq 1 101); do echo "  x += $i;  // {"; done
  echo '  return x;'
  echo '}'
  echo 'struct S {'
  echo '  int over(int x) const {'
  for i in $(seq 1 101); do echo "    x += 1; const char* s = \"}\";"; done
  echo '    return x;'
  echo '  }'
  echo '};'
  echo '}  // namespace a'
} > "$TMP/sample.cpp"
out=$(python3 "$check" "$TMP/sample.cpp")
code=$?
if [ "$code" -ne 1 ] || ! grep -q 'sample.cpp:109: over is 104 lines' <<<"$out" \
   || ! grep -q 'allowed: .*allowed: 104 lines' <<<"$out" || ! grep -q '^3 functions read' <<<"$out"; then
  echo "FAIL: the checker misreads a sample (exit $code):"; echo "$out"; fails=$((fails + 1))
else
  passes=$((passes + 1))
fi

out=$(python3 "$check" src apps)
code=$?
if [ "$code" -ne 0 ]; then
  echo "FAIL: functions over 100 lines without a reason:"; echo "$out" | grep -v '^allowed:'; fails=$((fails + 1))
else
  passes=$((passes + 1))
fi
finish
