#!/usr/bin/env bash
# `make format-check`: the C sources and headers git tracks against
# .clang-format, with Debian's clang-format 14 (or the clang-format on
# PATH). Prints, per file that clang-format would change, the number of
# its lines that would change, then the total; exit status 1 when any
# would, 0 when none. Changes nothing (`clang-format -i FILE` does).
#   scripts/format-check.sh [FILE...]   (default: every tracked *.c and *.h)
set -euo pipefail
cd "$(dirname "$0")/.."
cf=$(command -v clang-format-14 || command -v clang-format || true)
[ -n "$cf" ] || { echo "format-check: no clang-format (apt-get install clang-format)" >&2; exit 2; }
if [ $# -eq 0 ]; then
  mapfile -t files < <(git ls-files '*.c' '*.h')
else
  files=("$@")
fi
total=0
bad=0
lines=0
for f in "${files[@]}"; do
  n=$("$cf" --style=file "$f" | diff "$f" - | grep -c '^<' || true)
  lines=$((lines + $(wc -l <"$f")))
  if [ "$n" -gt 0 ]; then
    printf '%6d  %s\n' "$n" "$f"
    total=$((total + n))
    bad=$((bad + 1))
  fi
done
echo "format-check: $("$cf" --version | sed 's/ version / /'): $total of $lines lines in $bad of ${#files[@]} files would change"
[ "$total" -eq 0 ]
