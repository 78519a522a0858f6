#!/usr/bin/env bash
# make reproduce-chapter4 [PROFILE=smoke|quick|thesis] [JOBS=n]: every case of
# cases.txt through the sweep runner, then the comparison table, the report and
# the figures (paper-figures/chapter4.py).
set -euo pipefail
build=${1:-build}
profile=${2:-quick}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=$root/results/chapter4/$profile
# The smoke profile (seconds to a minute) runs one case for one period.
[[ $profile == smoke ]] && export ONLY=${ONLY:-baseline}
start=$(date +%s)
rc=0
bash "$root/reproductions/sweep.sh" "$root/$build/solver/biofsi" "$here/cases.txt" "$profile" "$out" || rc=$?
echo "reproduce-chapter4: sweep took $(( $(date +%s) - start )) s"
/usr/bin/python3 "$root/paper-figures/chapter4.py" "$out" "$here/REPORT.md" || rc=1
exit $rc
