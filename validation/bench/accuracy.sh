#!/usr/bin/env bash
# The accuracy-cost benchmark (`make bench` step 5, or alone: `make bench-accuracy`):
# planar Poiseuille, the square duct and the Womersley channel's WSS, each with biofsi
# (BGK, MRT thesis rates, MRT magic rates; validation/bench/accuracy.cpp) and Palabos 1.5
# (BGK, MRT; validation/bench/palabos/accuracy.cpp) over tau and resolution, from rest to the
# same stop criterion, on 1 and 2 threads (biofsi: OpenMP threads; Palabos: MPI ranks).
# Usage: validation/bench/accuracy.sh BUILD_DIR OUT_DIR
#   OUT_DIR receives accuracy_cost.csv (code, problem, model, tau, N, error, wall_seconds,
#   cell_updates, threads), accuracy_machine.txt, accuracy.log, womersley_lattice.csv and,
#   from paper-figures/accuracy_cost.py, accuracy_<problem>.png/.pdf, accuracy_ratios.csv and
#   accuracy_orders.csv.
# Environment (optional):
#   ACCURACY_FULL=1            the full sweep (poiseuille H = 8..128, duct 8..64, Womersley
#                              N = 5..40: hours on 2 cores); the default (45 min on 2 busy
#                              cores) stops at H = 64, 24 and N = 10 (N: multiples of 5)
#   ACCURACY_SIZES_POISEUILLE, ACCURACY_SIZES_DUCT, ACCURACY_SIZES_WOMERSLEY  comma lists
#   ACCURACY_TAUS (0.6,0.9,1.5,3), ACCURACY_THREADS ("1 2"), ACCURACY_TOLERANCE (1e-9),
#   MPIRUN (mpirun)
# A missing program is reported and skipped; a failing one is reported, the rest still runs,
# and the script exits 1 at the end.
set -uo pipefail

if [[ $# -lt 2 ]]; then
  echo "usage: $0 BUILD_DIR OUT_DIR" >&2
  exit 2
fi
build=$1
out=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
biofsi=$build/validation/bench/biofsi_bench_accuracy
palabos=$build/validation/bench/palabos/biofsi_bench_palabos_accuracy
mpirun_cmd=${MPIRUN:-mpirun}
taus=${ACCURACY_TAUS:-0.6,0.9,1.5,3}
threads=${ACCURACY_THREADS:-1 2}
tolerance=${ACCURACY_TOLERANCE:-1e-9}
if [[ ${ACCURACY_FULL:-0} == 1 ]]; then
  defaults=(8,16,32,64,128 8,16,32,64 5,10,20,40)
else
  defaults=(8,16,32,64 8,12,16,24 5,10)
fi
declare -A sizes=([poiseuille]=${ACCURACY_SIZES_POISEUILLE:-${defaults[0]}}
                  [duct]=${ACCURACY_SIZES_DUCT:-${defaults[1]}}
                  [womersley]=${ACCURACY_SIZES_WOMERSLEY:-${defaults[2]}})
failures=()
fail() { failures+=("$1"); echo "accuracy: FAILED: $1 (see $out/accuracy.log)"; }

mkdir -p "$out"
csv=$out/accuracy_cost.csv
log=$out/accuracy.log
: > "$log"
{
  echo "date: $(date -Is)"
  echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')"
  echo "cores: $(nproc)"
  echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "taus: $taus; threads: $threads; tolerance: $tolerance"
  for p in poiseuille duct womersley; do echo "sizes $p: ${sizes[$p]}"; done
} > "$out/accuracy_machine.txt"
cat "$out/accuracy_machine.txt"
if [[ ! -x $biofsi ]]; then
  echo "accuracy: $biofsi not built: no accuracy-cost rows"
  exit 1
fi
have_palabos=1
if [[ ! -x $palabos ]]; then
  echo "accuracy: $palabos not built (-DBIOFSI_WITH_PALABOS_BENCH=ON): no Palabos rows"
  have_palabos=0
elif ! command -v "$mpirun_cmd" > /dev/null; then
  echo "accuracy: $mpirun_cmd not found (openmpi-bin): no Palabos rows"
  have_palabos=0
fi

echo "code,problem,model,tau,N,error,wall_seconds,cell_updates,threads" > "$csv"
for problem in poiseuille duct womersley; do
  args=(--problem "$problem" --taus "$taus" --sizes "${sizes[$problem]}" --tolerance "$tolerance")
  extra=()
  if [[ $problem == womersley ]]; then
    # Palabos rebuilds biofsi's lattice (height, period, drive, exact WSS) from this table.
    "$biofsi" --problem womersley --describe --taus "$taus" --sizes "${sizes[$problem]}" \
      > "$out/womersley_lattice.csv" 2>> "$log" || fail "biofsi_bench_accuracy --describe"
    extra=(--lattice "$out/womersley_lattice.csv")
  fi
  for t in $threads; do
    echo "accuracy: $problem, $t thread(s)"
    OMP_NUM_THREADS=$t "$biofsi" "${args[@]}" --threads "$t" >> "$csv" 2>> "$log" ||
      fail "biofsi_bench_accuracy --problem $problem --threads $t"
    [[ $have_palabos == 1 ]] || continue
    OMP_NUM_THREADS=1 "$mpirun_cmd" --allow-run-as-root --oversubscribe -np "$t" "$palabos" "${args[@]}" \
      "${extra[@]}" >> "$csv" 2>> "$log" || fail "biofsi_bench_palabos_accuracy --problem $problem -np $t"
  done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/accuracy_machine.txt"

if ! /usr/bin/python3 "$root/paper-figures/accuracy_cost.py" "$out"; then
  fail "paper-figures/accuracy_cost.py"
fi
if [[ ${#failures[@]} -gt 0 ]]; then
  echo "accuracy: ${#failures[@]} piece(s) failed: ${failures[*]}"
  exit 1
fi
