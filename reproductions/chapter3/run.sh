#!/usr/bin/env bash
# make reproduce-chapter3 [PROFILE=quick|full]: the chapter-3 validations (3.1
# Poiseuille, 3.2 pendulum, 3.3 oscillating sphere, 3.4 cilium grid study and its
# equilibrium checked against the time-stepping) from
# scratch, their summary table, and Fig. 3.1, 3.2b/c, 3.3b, 3.4b.
#   quick  the reduced cases of `make test` (minutes)
#   full   the `make validate` versions (the sphere and grid series: an hour or more)
# Writes results/chapter3/<profile>/ (per-case CSVs, summary.csv, figures/).
set -uo pipefail
build=${1:-build}
profile=${2:-quick}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=$root/results/chapter3/$profile
case $profile in
  quick) flag=--quick ;;
  full | thesis) flag= ;;
  *) echo "reproduce-chapter3: PROFILE '$profile' must be quick or full" >&2; exit 2 ;;
esac
mkdir -p "$out"
cases=(poiseuille pendulum sphere cilium_grid cilium_equilibrium)
rc=0
for c in "${cases[@]}"; do
  start=$(date +%s)
  echo "== chapter 3: $c ($profile)"
  if ! "$root/$build/validation/validate_$c" $flag --out "$out" > "$out/$c.log" 2>&1; then
    rc=1
    echo "   FAILED (see $out/$c.log)"
  fi
  echo "   $(( $(date +%s) - start )) s"
done
"$root/$build/validation/summarize_validation" "$out" "${cases[@]}" || rc=1
/usr/bin/python3 "$root/paper-figures/pendulum.py" --results "$out" --out "$out/figures" || rc=1
/usr/bin/python3 "$root/paper-figures/chapter3.py" --results "$out" --out "$out/figures" || rc=1
exit $rc
