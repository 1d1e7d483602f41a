# Shared helpers for the CLI tests: expect_exit CODE "substring of stderr" -- command...
set -u
PKM="$1"
SRC="$2"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fails=0
passes=0
expect_exit() {
  local want="$1" needle="$2"
  shift 2
  local out err code
  out="$TMP/stdout" err="$TMP/stderr"
  "$@" >"$out" 2>"$err"
  code=$?
  if [ "$code" -ne "$want" ] || ! grep -qF -- "$needle" "$err" "$out"; then
    echo "FAIL: expected exit $want and '$needle' from: $*"
    echo "  got exit $code; stderr: $(head -c 600 "$err")"
    fails=$((fails + 1))
  else
    passes=$((passes + 1))
  fi
}
expect_absent() {
  if [ -e "$1" ]; then
    echo "FAIL: $1 exists but the command failed (partial output)"
    fails=$((fails + 1))
  else
    passes=$((passes + 1))
  fi
}
finish() {
  echo "$passes passed, $fails failed"
  [ "$fails" -eq 0 ]
}
