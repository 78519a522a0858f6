#!/usr/bin/env bash
# The power-law channel of thesis 5.2 (Fig. 5.1) with the biofsi program (the
# power-law demo; `make demo` runs the cilium, reproductions/demo.sh). Three runs
# (n = 0.5, 1.0, 1.5) of reproductions/demo/power_law_channel.ini at Re_PL = u0^(2-n) D^n / m = 0.3
# (eq. 114), u0 = 1e-3, D = 32 cells, then the figure of the profiles against
# eq. 115. About half a minute on a 2-core machine.
#   usage: bash reproductions/demo_power_law.sh BUILD_DIR [RESULTS_DIR]
set -euo pipefail

build=${1:?usage: demo_power_law.sh BUILD_DIR [RESULTS_DIR]}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
results=${2:-$root/results/demo}
biofsi="$build/solver/biofsi"
scene="$here/demo/power_law_channel.ini"
[[ -x "$biofsi" ]] || { echo "demo: $biofsi not found: build first (make build)" >&2; exit 1; }

D=32 u0=1e-3 re=0.3
# The consistency m from Re_PL, and the force (an acceleration, rho = 1) that
# makes eq. 115 peak at u0: u0 = (f/m)^(1/n) n/(n+1) (D/2)^((n+1)/n).
consistency() { awk -v n="$1" -v u="$u0" -v D="$D" -v re="$re" 'BEGIN { printf "%.17g", u^(2-n) * D^n / re }'; }
force() {
  awk -v n="$1" -v m="$2" -v u="$u0" -v D="$D" \
    'BEGIN { printf "%.17g", m * (u * (n+1)/n / (D/2)^((n+1)/n))^n }'
}

# The demo's own runs only: rerunning replaces them.
rm -rf "$results/power_law_channel"
mkdir -p "$results"
for n in 0.5 1.0 1.5; do
  m=$(consistency "$n")
  f=$(force "$n" "$m")
  echo "== n = $n: m = $m, force = $f"
  "$biofsi" run "$scene" --results "$results" --run-id "n$n" \
    --set "fluid.power_law_n=$n" --set "fluid.power_law_m=$m" --set "forcing.force=$f 0 0"
done

/usr/bin/python3 "$root/paper-figures/demo_power_law.py" "$results"
