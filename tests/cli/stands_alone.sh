#!/usr/bin/env bash
# The repository stands alone: no tracked text cites a document outside it (the steering
# folder's spec, notes or reference tables), and every relative link in README.md and docs/
# resolves to a file of the repository.
source "$(dirname "$0")/lib.bash"
cd "$SRC" || exit 1

files=$(git ls-files 2>/dev/null || find . -path ./build -prune -o -path './build-*' -prune -o -path ./out -prune -o -type f -print)
s=shared n=notes  # spelled in pieces so that this file does not match itself
pattern="(\\.\\./$s/|$s/spec|$s/$n|$s/reference|$n/seed0)"
hits=$(printf '%s\n' $files | grep -vE '\.(png|svg|npy|h5)$' \
       | xargs grep -nE "$pattern" 2>/dev/null | head -20)
if [ -n "$hits" ]; then
  echo "FAIL: files cite documents outside the repository:"; echo "$hits"; fails=$((fails + 1))
else
  passes=$((passes + 1))
fi

# relative Markdown links [text](target) in README.md and docs/**/*.md
broken=""
for md in README.md $(printf '%s\n' $files | grep -E '^(\./)?docs/.*\.md$'); do
  dir=$(dirname "$md")
  while IFS= read -r target; do
    t=${target%%#*}
    [ -z "$t" ] && continue
    case "$t" in http://*|https://*|mailto:*) continue ;; esac
    [ -e "$dir/$t" ] || broken+="$md -> $target"$'\n'
  done < <(grep -oE '\]\([^) ]+\)' "$md" | sed -E 's/^\]\(//; s/\)$//')
done
if [ -n "$broken" ]; then
  echo "FAIL: links that do not resolve:"; printf '%s' "$broken"; fails=$((fails + 1))
else
  passes=$((passes + 1))
fi
finish
