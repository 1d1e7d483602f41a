#!/usr/bin/env bash
# The areas depend one way: every #include "pkm/<area>/..." (and every private header of a
# folder) in src/<area> and include/pkm/<area> names an area at or above its own row of the
# README's architecture table, read from the README itself, so the table cannot drift from the
# code. io is two rows: the machine-file loader and the output writers; each io file says which
# in an "io layer: machine files" or "io layer: outputs" comment, and the loader takes from
# mechanism only the Machine it builds (mechanism/model.hpp).
source "$(dirname "$0")/lib.bash"
cd "$SRC" || exit 1

# the table's first column, in order: `core` -> core; `io` (machine files) -> io:files;
# `io` (outputs ...) -> io:outputs; `machines/upr_pru`, ... -> machines; `apps/pkm` -> apps
order=()
while IFS= read -r cell; do
  area=$(printf '%s' "$cell" | grep -oE '`[a-z_0-9]+' | head -1 | tr -d '`')
  if [ "$area" = io ]; then
    case "$cell" in *"machine files"*) area=io:files ;; *) area=io:outputs ;; esac
  fi
  order+=("$area")
done < <(sed -n '/^| folder (`include\/pkm\/`, `src\/`) | holds |$/,/^$/p' README.md | tail -n +3 \
         | grep '^|' | cut -d'|' -f2)
declare -A rank_of
for i in "${!order[@]}"; do rank_of[${order[$i]}]=$i; done
if [ ${#order[@]} -lt 10 ] || [ -z "${rank_of[io:files]:-}" ] || [ -z "${rank_of[io:outputs]:-}" ]; then
  echo "FAIL: cannot read the architecture table of README.md (got: ${order[*]})"
  fails=$((fails + 1))
  finish; exit
fi

# the layer of one source file (area, or io:files / io:outputs from its comment)
layer_of() {
  local f="$1" area
  area=$(printf '%s' "$f" | sed -E 's#^(src|include/pkm)/([a-z_0-9]+)/.*#\2#')
  if [ "$area" = io ]; then
    if grep -q 'io layer: machine files' "$f"; then echo io:files
    elif grep -q 'io layer: outputs' "$f"; then echo io:outputs
    else echo io:untagged; fi
  else
    echo "$area"
  fi
}

files=$(find src include/pkm -type f \( -name '*.cpp' -o -name '*.hpp' \) | sort)
declare -A layer
for f in $files; do layer[$f]=$(layer_of "$f"); done
bad=""
for f in $files; do
  me=${layer[$f]}
  if [ "$me" = io:untagged ]; then bad+="$f: no 'io layer:' comment"$'\n'; continue; fi
  mine=${rank_of[$me]:-}
  [ -n "$mine" ] || { bad+="$f: area $me is not in the README table"$'\n'; continue; }
  while IFS= read -r inc; do
    [ -n "$inc" ] || continue
    case "$inc" in
      pkm/*) target="include/$inc" ;;
      *) target="$(dirname "$f")/$inc" ;;                 # a private header of the folder
    esac
    [ -f "$target" ] || continue                          # generated or outside the tree
    target=$(realpath -m --relative-to=. "$target")
    them=${layer[$target]:-$(layer_of "$target")}
    theirs=${rank_of[$them]:-}
    if [ -z "$theirs" ] || [ "$theirs" -gt "$mine" ]; then
      bad+="$f ($me) includes $inc ($them, listed below it)"$'\n'
    fi
    if [ "$me" = io:files ] && [ "$them" = mechanism ] && [ "$inc" != pkm/mechanism/model.hpp ]; then
      bad+="$f (the machine-file loader) includes $inc: it may take only mechanism/model.hpp"$'\n'
    fi
  done < <(grep -hoE '^#include "[^"]+"' "$f" | sed -E 's/^#include "//; s/"$//')
done
if [ -n "$bad" ]; then
  echo "FAIL: includes against the README's layer table (${order[*]}):"; printf '%s' "$bad"
  fails=$((fails + 1))
else
  passes=$((passes + 1))
fi
finish
