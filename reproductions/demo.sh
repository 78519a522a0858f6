#!/usr/bin/env bash
# make demo: the chapter-4 baseline cilium (thesis 4.2: Re_peak = 0.2, Wo = 0.6,
# L* = 1/4, L_d* = 2, W_d* = 0.8) at 10 cells per cilium length, with its
# no-cilium reference, until the flapping is periodic (at most 8 cycles; a few
# minutes on 2 cores), then the flapping-cycle superposition (Fig. 4.2) and the
# tip deflection against the pressure-gradient signal (Fig. 4.5a).
#   usage: bash reproductions/demo.sh BUILD_DIR [RESULTS_DIR]
set -euo pipefail
build=${1:?usage: demo.sh BUILD_DIR [RESULTS_DIR]}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
results=${2:-$root/results/demo}
biofsi="$build/solver/biofsi"
[[ -x "$biofsi" ]] || { echo "demo: $biofsi not found: build first (make build)" >&2; exit 1; }
rm -rf "$results/baseline/demo"  # the demo's own run only: rerunning replaces it
"$biofsi" cilium "$here/chapter4/scenes/baseline.ini" --results "$results" --run-id demo \
  --set resolution.cells_per_length=10 --set run.min_periods=3 --set run.max_periods=8 \
  --set run.periodic_tolerance=0.02
/usr/bin/python3 "$root/paper-figures/demo_cilium.py" "$results/baseline/demo"
