#!/usr/bin/env bash
# The sweep runner of the chapter 4-6 reproductions.
# usage: reproductions/sweep.sh BIOFSI CASES PROFILE OUT
#   BIOFSI   the biofsi program
#   CASES    a case list: one line per case, "name|scene.ini|--set k=v --set k=v ..."
#            ('#' lines are comments); paths relative to the list's folder
#   PROFILE  smoke | quick | thesis: the resolution and run control of every case
#   OUT      results folder: OUT/<name>/ holds each case's run (summary.csv, series.csv, ...)
# ONLY=name1,name2 restricts the sweep to those cases. Cases run in parallel (JOBS, default: the number of cores, one OpenMP thread
# each); a case whose summary.csv exists is skipped, and a case stopped part way
# (a signal, a stopped machine: its run folder holds a checkpoint) is resumed from
# its checkpoint (biofsi PROGRAM --resume), so a rerun continues a sweep. A
# checkpoint the program refuses (another format) restarts the case from its
# start. A failed case is reported, its folder moved to OUT/failed/, and the
# others go on; an interrupted one (exit 4) keeps its folder for the next rerun. Besides running, it writes OUT/commands.txt (one command per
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

# This sweep's own command list (run_case reads it): commands.txt is its copy for users, which
# another sweep into the same OUT may rewrite meanwhile.
commands=$(mktemp "$out/.commands.XXXXXX")
trap 'rm -f "$commands"' EXIT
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
    echo "$cmd" >> "$commands"
    if [[ -s $out/$run/summary.csv ]]; then echo "sweep: $run done already (skipped)"; continue; fi
    pending+=("$run")
  done
done

cp "$commands" "$out/commands.txt"
total=$(wc -l < "$commands")
cat > "$out/slurm.sh" <<SLURM
#!/usr/bin/env bash
#SBATCH --job-name=biofsi-$(basename "$out")
#SBATCH --array=1-$total
#SBATCH --cpus-per-task=1
# One case per array task: line \$SLURM_ARRAY_TASK_ID of commands.txt.
eval "\$(sed -n "\${SLURM_ARRAY_TASK_ID}p" "$out/commands.txt")"
SLURM

# Exit status of a case: 0 done, 2 refused, 3 unstable, 4 interrupted (a signal).
resume_case() {  # name dir: continues the run in dir from its checkpoint; its exit status
  local name=$1 dir=$2 rc=0
  echo "sweep: $name resumes from $dir/checkpoint"
  echo "sweep: resumed from $dir/checkpoint" >> "$out/$name.log"
  OMP_NUM_THREADS=1 "$biofsi" "$program" --resume "$dir" >> "$out/$name.log" 2>&1 || rc=$?
  return $rc
}
run_case() {  # name: runs its command line (or resumes it), then moves the run folder to OUT/<name>
  local name=$1 line dir rc=0
  line=$(awk -v n="$name" '$NF == n' "$commands" | head -1)  # the line ending in --run-id <name>
  [[ -n $line ]] || { echo "sweep: $name: no command line for it in $commands"; return 1; }
  dir=$(compgen -G "$out/$name.run/*/$name" | head -1)
  if [[ -n $dir && -n $(ls -A "$dir/checkpoint" 2>/dev/null) ]]; then
    resume_case "$name" "$dir" || rc=$?
    if [[ $rc -eq 2 ]]; then
      echo "sweep: $name: its checkpoint was refused ($(tail -1 "$out/$name.log")); restarting it"
      rc=-1
    fi
  else
    rc=-1
  fi
  if [[ $rc -eq -1 ]]; then
    rm -rf "$out/$name.run"
    rc=0
    eval "$line" > "$out/$name.log" 2>&1 || rc=$?
  fi
  if [[ $rc -eq 0 ]]; then
    rm -rf "$out/$name" && mv "$out/$name.run/"*/"$name" "$out/$name" && rm -rf "$out/$name.run"
    echo "sweep: $name finished: $(tail -1 "$out/$name.log")"
  elif [[ $rc -eq 4 ]]; then
    echo "sweep: $name interrupted (kept in $out/$name.run; rerun the sweep to resume it): $(tail -1 "$out/$name.log")"
    return 1
  else
    mkdir -p "$out/failed" && rm -rf "$out/failed/$name" && mv "$out/$name.run" "$out/failed/$name" 2>/dev/null
    echo "sweep: $name FAILED (see $out/$name.log): $(tail -1 "$out/$name.log")"
    return 1
  fi
}
export -f run_case resume_case
export out biofsi program commands

# What the pending cilium cases cost, before they start: each case's cell updates per period
# (biofsi cilium --plan) at the one-thread rate make bench measured for the coupled step at
# the nearest resolution (results/bench/cilium_step.csv, or BENCH_CSV), up to run.max_periods.
plan_cost() {
  local bench_csv=${BENCH_CSV:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/results/bench/cilium_step.csv}
  [[ -s $bench_csv ]] || bench_csv=""
  local total_hours=0 name line plan n per_period max_p rate
  for name in "${pending[@]}"; do
    line=$(awk -v n="$name" '$NF == n' "$commands" | head -1)
    plan=$(eval "${line% --results *} --plan" 2>&1 | grep '^plan:') || { echo "sweep: plan: $name: $plan"; continue; }
    n=$(sed 's/.*cells_per_length=\([0-9]*\).*/\1/' <<< "$plan")
    per_period=$(sed 's/.*cell_updates_per_period=\([^ ]*\).*/\1/' <<< "$plan")
    max_p=$(sed 's/.*max_periods=\([0-9]*\).*/\1/' <<< "$plan")
    if [[ -n $bench_csv ]]; then
      # The one-thread row of the nearest N: "N rate" (case baseline_N<N>_..., columns by header).
      rate=$(awk -F, -v n="$n" 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
        $col["threads"] == 1 { split($1, a, "_"); m = substr(a[2], 2) + 0; d = (m > n ? m - n : n - m);
          if (best == "" || d < best) { best = d; r = m " " $col["cell_mlups"] } } END { print r }' "$bench_csv")
    fi
    if [[ -n ${rate:-} ]]; then
      read -r bench_n mlups <<< "$rate"
      hours=$(awk -v c="$per_period" -v p="$max_p" -v r="$mlups" 'BEGIN { printf "%.3g", c * p / (r * 1e6) / 3600 }')
      total_hours=$(awk -v a="$total_hours" -v b="$hours" 'BEGIN { print a + b }')
      echo "sweep: plan: $name: N = $n, $per_period cell updates per period, up to $max_p periods:" \
           "at most $hours core-hours at $mlups MLUPS (make bench, N = $bench_n, 1 thread)"
    else
      echo "sweep: plan: $name: N = $n, $per_period cell updates per period, up to $max_p periods" \
           "(no results/bench/cilium_step.csv: make bench measures the rate)"
    fi
  done
  [[ -n ${rate:-} ]] && echo "sweep: plan: at most $total_hours core-hours in all, about" \
    "$(awk -v h="$total_hours" -v j="$jobs" 'BEGIN { printf "%.3g", h / j }') h at $jobs jobs"
  return 0
}
[[ $program == cilium && ${#pending[@]} -gt 0 ]] && plan_cost

echo "sweep: ${#pending[@]} of $total cases to run, $jobs at a time ($profile profile) -> $out"
failed=0
if [[ ${#pending[@]} -gt 0 ]]; then
  printf '%s\n' "${pending[@]}" | xargs -P "$jobs" -I{} bash -c 'run_case "$@"' _ {} || failed=1
fi
[[ $failed -eq 0 ]] || { echo "sweep: some cases failed (listed above); rerun to retry them"; exit 1; }
