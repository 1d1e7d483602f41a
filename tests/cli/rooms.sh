#!/usr/bin/env bash
# Machine-specific code lives under the machine's name: no generic area of the library includes a
# machines/<name> header or names a dedicated machine's namespace (ptt3_2r::, upr_pru::), and the
# shared CLI flags (apps/pkm/machine_args.*) name no machine. The dedicated machines are reached
# only through machines/registry.hpp from the commands and the studies.
source "$(dirname "$0")/lib.bash"
cd "$SRC" || exit 1

areas="core spatial beam stiffness mechanism dynamics workspace io fe plot machining"
dirs=""
for a in $areas; do
  for d in include/pkm/$a src/$a; do [ -d "$d" ] && dirs+=" $d"; done
done
if [ -z "$dirs" ]; then
  echo "FAIL: none of the generic areas found under $SRC"; fails=$((fails + 1))
fi
pattern='#[[:space:]]*include[[:space:]]*[<"](pkm/)?machines/|\b(ptt3_2r|upr_pru)::|namespace[[:space:]]+(pkm::)?machines::(ptt3_2r|upr_pru)'
hits=$(grep -rnE "$pattern" $dirs 2>/dev/null)
if [ -n "$hits" ]; then
  echo "FAIL: a generic area uses a dedicated machine (move the code under machines/<name>/ or the study):"
  echo "$hits"; fails=$((fails + 1))
else
  passes=$((passes + 1))
fi

# the shared flags: no 2-UPR-PRU (or other machine) flag, no default machine
hits=$(grep -nE '"--(beta|gamma|z)"|upr_pru|ptt3_2r|2upr-pru|3ptt-2r' apps/pkm/machine_args.hpp apps/pkm/machine_args.cpp 2>/dev/null)
if [ -n "$hits" ]; then
  echo "FAIL: the shared machine flags name a machine:"; echo "$hits"; fails=$((fails + 1))
else
  passes=$((passes + 1))
fi

# the check can fail: a planted include in a copy of a generic header is found
mkdir -p "$TMP/include/pkm/machining"
printf '#include "pkm/machines/ptt3_2r/dynamics.hpp"\n' >"$TMP/include/pkm/machining/planted.hpp"
if grep -rqE "$pattern" "$TMP/include/pkm/machining"; then
  passes=$((passes + 1))
else
  echo "FAIL: the include pattern misses a planted machines/ include"; fails=$((fails + 1))
fi
finish
