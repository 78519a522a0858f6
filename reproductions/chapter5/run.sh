#!/usr/bin/env bash
# make reproduce-chapter5 [PROFILE=smoke|quick|thesis] [JOBS=n]: every case of
# cases.txt through the sweep runner, then the comparison table, the report and
# the figures (paper-figures/chapter5.py).
set -euo pipefail
build=${1:-build}
profile=${2:-quick}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=$root/results/chapter5/$profile
# The smoke profile (seconds to a minute) runs one case for one period.
[[ $profile == smoke ]] && export ONLY=${ONLY:-n_1.0}
start=$(date +%s)
rc=0
bash "$root/reproductions/sweep.sh" "$root/$build/solver/biofsi" "$here/cases.txt" "$profile" "$out" || rc=$?
echo "reproduce-chapter5: sweep took $(( $(date +%s) - start )) s"
/usr/bin/python3 "$root/paper-figures/chapter5.py" "$out" "$here/REPORT.md" || rc=1
exit $rc
