#!/usr/bin/env bash
# Every C++ file of the project keeps the one style of .clang-format: clang-format-14 would
# change nothing. A file it would change is named with the command that fixes it.
# Usage: check_format.sh [PROJECT_ROOT]
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/../.." && pwd)}
formatter=$(command -v clang-format-14 || true)
if [[ -z $formatter ]]; then
  echo "check_format: clang-format-14 not found (make deps installs it)" >&2
  exit 1
fi
cd "$root"
mapfile -t files < <(find solver tests validation -name '*.cpp' -o -name '*.hpp' | sort)
unformatted=()
for f in "${files[@]}"; do
  "$formatter" --dry-run --Werror "$f" > /dev/null 2>&1 || unformatted+=("$f")
done
echo "check_format: ${#files[@]} files, ${#unformatted[@]} not formatted"
for f in "${unformatted[@]}"; do echo "  $f (fix: clang-format-14 -i $f)"; done
[[ ${#unformatted[@]} -eq 0 ]]
