#!/usr/bin/env bash
# summarize_validation on hand-written case tables: INFO rows count neither as
# pass nor fail, a FAIL row, an unknown status word or a missing case file make
# the exit code non-zero. Usage: test_summarize.sh SUMMARIZE_VALIDATION
set -u
exe=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
header="case,quantity,value,reference,error,tolerance,order,wall_seconds,status"
table() { printf '%s\n' "$header" "$@"; }

table "a,err,1,1,0,1e-9,,,PASS" "a,time,2,,,,,0.5,INFO" > "$dir/a.csv"
table "i,only info,3,,,,,,INFO" > "$dir/i.csv"
table "f,err,1,0,1,1e-9,,,FAIL" > "$dir/f.csv"
table "u,err,1,0,1,1e-9,,,pass" > "$dir/u.csv"

# expect NAME EXIT_CODE COUNTS CASE...: the exit code and the "N pass, N fail, N info" line.
expect() {
  local name=$1 rc_want=$2 counts=$3
  shift 3
  local text rc
  text=$("$exe" "$dir" "$@" 2>&1)
  rc=$?
  [ "$rc" = "$rc_want" ] || fail "$name: exit $rc, expected $rc_want"
  grep -q "$counts" <<<"$text" || fail "$name: no '$counts' in: $(tail -1 <<<"$text")"
  grep -q "^case,quantity" "$dir/summary.csv" || fail "$name: summary.csv has no header"
}
expect "pass and info" 0 "2 rows: 1 pass, 0 fail, 1 info" a
expect "info only" 0 "1 rows: 0 pass, 0 fail, 1 info" i
expect "a failed row" 1 "3 rows: 1 pass, 1 fail, 1 info" a f
expect "unknown status word" 1 "1 rows: 0 pass, 1 fail, 0 info" u
expect "missing case file" 1 "2 rows: 1 pass, 1 fail, 1 info" a missing
[ "$(grep -c INFO "$dir/summary.csv")" = 1 ] || fail "summary.csv lost the INFO status word"

[ "$failures" = 0 ] && echo "summarize_validation: all cases as expected"
exit "$failures"
