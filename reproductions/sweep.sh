#!/usr/bin/env bash
# The sweep runner of the chapter 4-6 reproductions.
# usage: reproductions/sweep.sh BIOFSI CASES PROFILE OUT
#   BIOFSI   the biofsi program
#   CASES    a case list: one line per case, "name|scene.ini|--set k=v --set k=v ..."
#            ('#' lines are comments); paths relative to the list's folder
#   PROFILE  smoke | quick | thesis: the resolution and run control of every case
#   OUT      results folder: OUT/<name>/ holds each case's run (summary.csv, series.csv, ...)
# ONLY=name1,name2 restricts the sweep to those cases. Cases run in parallel (JOBS, default: the number of cores, one OpenMP thread
# each); a case whose summary.csv exists is skipped, so a rerun continues a
# sweep; a failed case is reported, its folder moved to OUT/failed/, and the
# others go on. Besides running, it writes OUT/commands.txt (one command per
# case, for GNU parallel: parallel < commands.txt) and OUT/slurm.sh (a Slurm
# job array over the same lines) for users who outgrow one machine.
set -uo pipefail
biofsi=$(realpath "${1:?usage: sweep.sh BIOFSI CASES PROFILE OUT}")
cases=$(realpath "${2:?cases file}")
profile=${3:?profile}
out=${4:?out}
jobs=${JOBS:-$(nproc)}
here=$(dirname "$cases")
mkdir -p "$out"
out=$(realpath "$out")

# The program and each profile's settings: the cilium cases (chapters 4, 5) by default; a
# sweep.conf beside the case list overrides them (chapter 6: biofsi ctc, with seeds: every
# case then runs once per seed as <name>_s<seed> with --set run.seed=<seed>).
# run.max_periods = 30: the weakly deflected chapter 4 cases settle slowly (quick profile,
# measured by `make reproduce-chapter4 PROFILE=quick` with max_periods 30 (the cost table of
# reproductions/chapter4/REPORT.md): wo_1.5 periodic after 12 periods, re_0.10 and
# wo_1.0 after 17, re_0.05 after 18, wo_1.2 after 21, 28-284 s each on one thread; with 10 they stopped
# still drifting); the others stop as soon as two cycles agree, so the cap costs only the
# cases that need it.
program=cilium
profile_settings() {
  case $1 in
    smoke)  echo "--set resolution.cells_per_length=10 --set run.min_periods=1 --set run.max_periods=1 --set run.samples_per_period=40" ;;
    quick)  echo "--set resolution.cells_per_length=10 --set run.min_periods=3 --set run.max_periods=30 --set run.periodic_tolerance=0.02" ;;
    thesis) echo "--set resolution.cells_per_length=60 --set run.min_periods=3 --set run.max_periods=30 --set run.periodic_tolerance=0.01" ;;
    *) return 1 ;;
  esac
}
profile_seeds() { echo ""; }  # no seeds: one run per case
[[ -f $here/sweep.conf ]] && source "$here/sweep.conf"
settings=$(profile_settings "$profile") || { echo "sweep.sh: PROFILE '$profile' must be smoke, quick or thesis" >&2; exit 2; }
seeds=$(profile_seeds "$profile")

: > "$out/commands.txt"
pending=()
lines=()
while IFS= read -r line; do
  [[ -z $line || $line == \#* ]] && continue
  [[ -n ${ONLY:-} && ,$ONLY, != *,${line%%|*},* ]] && continue
  lines+=("$line")
done < "$cases"
# Seed-major order: every case's first seed before any second one, so a sweep stopped
# early has every case at least once.
for seed in ${seeds:-none}; do
  for line in "${lines[@]}"; do
    IFS='|' read -r name scene sets <<< "$line"
    run=$name seed_set=""
    [[ $seed != none ]] && run=${name}_s$seed seed_set="--set run.seed=$seed"
    # The run folder is OUT/<run>/<run>: results root OUT/<run>, run id = run.
    cmd="OMP_NUM_THREADS=1 $biofsi $program $here/$scene $sets $seed_set $settings --results $out/$run.run --run-id $run"
    echo "$cmd" >> "$out/commands.txt"
    if [[ -s $out/$run/summary.csv ]]; then echo "sweep: $run done already (skipped)"; continue; fi
    pending+=("$run")
  done
done

total=$(wc -l < "$out/commands.txt")
cat > "$out/slurm.sh" <<SLURM
#!/usr/bin/env bash
#SBATCH --job-name=biofsi-$(basename "$out")
#SBATCH --array=1-$total
#SBATCH --cpus-per-task=1
# One case per array task: line \$SLURM_ARRAY_TASK_ID of commands.txt.
eval "\$(sed -n "\${SLURM_ARRAY_TASK_ID}p" "$out/commands.txt")"
SLURM

run_case() {  # name: runs its command line, then moves the run folder to OUT/<name>
  local name=$1 line
  line=$(awk -v n="$name" '$NF == n' "$out/commands.txt" | head -1)  # the line ending in --run-id <name>
  rm -rf "$out/$name.run"
  if eval "$line" > "$out/$name.log" 2>&1; then
    rm -rf "$out/$name" && mv "$out/$name.run/"*/"$name" "$out/$name" && rm -rf "$out/$name.run"
    echo "sweep: $name finished: $(tail -1 "$out/$name.log")"
  else
    mkdir -p "$out/failed" && rm -rf "$out/failed/$name" && mv "$out/$name.run" "$out/failed/$name" 2>/dev/null
    echo "sweep: $name FAILED (see $out/$name.log): $(tail -1 "$out/$name.log")"
    return 1
  fi
}
export -f run_case
export out

echo "sweep: ${#pending[@]} of $total cases to run, $jobs at a time ($profile profile) -> $out"
failed=0
if [[ ${#pending[@]} -gt 0 ]]; then
  printf '%s\n' "${pending[@]}" | xargs -P "$jobs" -I{} bash -c 'run_case "$@"' _ {} || failed=1
fi
[[ $failed -eq 0 ]] || { echo "sweep: some cases failed (listed above); rerun to retry them"; exit 1; }
