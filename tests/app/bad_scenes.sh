#!/usr/bin/env bash
# Command-line tests of the biofsi program, one group per CTest test:
#   bad       every bad scene / bad command line exits 2 with its message and
#             leaves no results folder behind
#   good      a small Poiseuille channel runs, writes every expected file, and
#             its wall shear and profile match the exact solution
#   unstable  a run that blows up exits 3, says "unstable at step", keeps what
#             it wrote and records status "unstable" in run.json
#   forcing   the oscillating drive F(t) = force + amplitude sin(2 pi t/T)
#             (eq. 102) puts exactly sum F into a periodic box
#   describe  describe and keys print what they promise and write nothing
#   cilium    `biofsi cilium`: bad cilium scenes exit 2 and leave nothing; the
#             smoke case runs one period and writes its four tables
#   ctc       `biofsi ctc`: bad chapter-6 scenes exit 2 and leave nothing; a small
#             straight vessel runs, writes its tables and keeps the fluids apart
#   ctc_resume  `biofsi ctc --resume`: a run stopped by SIGTERM and one killed (SIGKILL)
#             after a checkpoint, each resumed, write what the uninterrupted run wrote,
#             byte for byte; the refusals (no, truncated, damaged checkpoint; a finished run)
#   lifecycle faults injected into run, cilium and ctc (lifecycle.sh): corrupt, cut and
#             foreign checkpoints, a resume of a finished or a running run, signals in
#             setup and twice in a row, a series cut mid-row, a file past its size limit,
#             and a killed-and-resumed cilium run byte for byte against a straight one
# usage: bad_scenes.sh BIOFSI SCENES_DIR [GROUP ...]   (no group: all)
set -uo pipefail

biofsi=${1:?usage: bad_scenes.sh BIOFSI SCENES_DIR [GROUP ...]}
scenes=${2:?usage: bad_scenes.sh BIOFSI SCENES_DIR [GROUP ...]}
shift 2
biofsi=$(realpath "$biofsi")
scenes=$(realpath "$scenes")
groups=("$@")
[[ ${#groups[@]} -gt 0 ]] || groups=(bad good unstable forcing describe cilium ctc ctc_resume lifecycle sweep)
source "$(dirname "${BASH_SOURCE[0]}")/lifecycle.sh"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok:   $*"; }

# expect_bad NAME FRAGMENT ARGS...: exit 2, FRAGMENT in stderr, no results folder.
expect_bad() {
  local name=$1 fragment=$2
  shift 2
  local results="$work/bad-$name"
  "$biofsi" "$@" --results "$results" >"$work/out" 2>"$work/err"
  local rc=$?
  if [[ $rc -ne 2 ]]; then fail "$name: exit $rc, expected 2 ($(head -c 300 "$work/err"))"; return; fi
  if ! grep -qF -- "$fragment" "$work/err"; then fail "$name: stderr lacks '$fragment': $(cat "$work/err")"; return; fi
  if [[ $(wc -l <"$work/err") -ne 1 ]]; then fail "$name: the error is not one line: $(cat "$work/err")"; return; fi
  if [[ -e "$results" ]]; then fail "$name: left $results behind"; return; fi
  pass "$name"
}

group_ctc() {
  local c="$scenes/ctc"
  expect_bad ctc_too_big_cell "key 'cell.diameter'" ctc "$c/too_big_cell.ini"
  expect_bad ctc_coarse_mesh "key 'cell.mesh_level' = '3' is too coarse" ctc "$c/coarse_mesh.ini"
  expect_bad ctc_unknown_key "unknown key 'cell.bendng' (did you mean 'cell.bending'?)" ctc "$c/small.ini" --set cell.bendng=1
  expect_bad ctc_not_a_number "key 'fluid.dt' = 'fast' is not a real number: allowed [1e-06, 0.01]" ctc "$c/small.ini" \
    --set fluid.dt=fast
  expect_bad ctc_checkpoint_every "key 'run.checkpoint_every' = '-1' is out of range: allowed [0, inf)" ctc "$c/small.ini" \
    --set run.checkpoint_every=-1
  # A vessel wider than its bends names the bend radius and the diameter, not the key 'name'.
  expect_bad ctc_huge_diameter "key 'vessel.outer_bend_radius' = '5' is not above the vessel's radius, vessel.diameter / 2" \
    ctc "$c/small.ini" --set vessel.diameter=1e9
  # The pre-flight (app/ctc_checks.cpp): memory, the flow's travel per step, the membrane's stiffness.
  expect_bad ctc_dense_fluid "key 'fluid.number_density' = '1e+05' needs" ctc "$c/small.ini" --set fluid.number_density=1e5
  expect_bad ctc_wide_vessel "bytes this machine has available (allowed: vessel.diameter at most" ctc "$c/small.ini" \
    --set vessel.diameter=1000 --set vessel.outer_bend_radius=2000 --set vessel.middle_bend_radius=2000
  expect_bad ctc_fast_flow "key 'flow.force_density' = '1e+07' drives the flow to u =" ctc "$c/small.ini" \
    --set flow.force_density=1e7
  expect_bad ctc_stiff_membrane "key 'cell.shear_modulus' = '1e+15' makes the stiffest membrane vertex's frequency" \
    ctc "$c/small.ini" --set cell.shear_modulus=1e15
  # ctc-describe warns of what the pre-flight refuses (and exits 0); a byte order mark is no key.
  if "$biofsi" ctc-describe "$c/small.ini" --set flow.force_density=1e7 >"$work/out" 2>"$work/err" \
     && grep -q "^warning: biofsi ctc refuses this scene: key 'flow.force_density'" "$work/out"; then
    pass "ctc-describe warns"
  else fail "ctc-describe warns: $(head -c 300 "$work/err") $(grep warning "$work/out")"; fi
  printf '\xEF\xBB\xBF' | cat - "$c/small.ini" >"$work/bom.ini"
  if "$biofsi" ctc-describe "$work/bom.ini" >"$work/out" 2>"$work/err" && ! grep -q warning "$work/out"; then
    pass "ctc scene with a byte order mark"
  else fail "ctc byte order mark: $(head -c 300 "$work/err")"; fi
  # ctc-describe converts Table 6.1 both ways and writes nothing: f = 30 is 1.284e5 N/m^3.
  if (cd "$work" && "$biofsi" ctc-describe "$c/small.ini" >"$work/out" 2>"$work/err") \
     && grep -q "force density f .* 128400 N/m^3" "$work/out" && grep -q "Mach number" "$work/out" \
     && [[ ! -e "$work/results" ]]; then pass "ctc-describe"
  else fail "ctc-describe: $(head -c 300 "$work/out") $(head -c 300 "$work/err")"; fi
  local results="$work/ctc"
  if ! "$biofsi" ctc "$c/small.ini" --results "$results" --run-id small >"$work/out" 2>"$work/err"; then
    fail "ctc small: exit $? ($(tail -c 300 "$work/err"))"; return
  fi
  local dir="$results/small/small" f
  for f in series.csv bond_events.csv bond_histogram.csv summary.csv membrane.pvd membrane_0000.vtp run.json; do
    [[ -s "$dir/$f" ]] || { fail "ctc small: $f missing"; return; }
  done
  [[ $(wc -l <"$dir/series.csv") -eq 12 ]] || { fail "ctc small: series.csv has $(wc -l <"$dir/series.csv") lines, expected 1 + 11"; return; }
  grep -q '"status": "finished"' "$dir/run.json" || { fail "ctc small: run.json status is not finished"; return; }
  # No plasma inside the cell, no cytoplasm outside (column 16 = leaks), and the cell moved
  # downstream (column 9 = travelled).
  awk -F, 'NR > 1 && $16 != 0 { bad = 1 } END { exit bad }' "$dir/series.csv" \
    || { fail "ctc small: particles crossed the membrane"; return; }
  awk -F, 'END { exit !($9 > 0.01) }' "$dir/series.csv" || { fail "ctc small: the cell did not move downstream"; return; }
  pass "ctc small"
  # SIGTERM during the transit: it stops after the current step, writes summary.csv (not
  # finished), closes run.json as interrupted and exits 4.
  "$biofsi" ctc "$c/small.ini" --results "$results" --run-id stopped --set run.max_time=1000 >"$work/out" 2>"$work/err" &
  local pid=$! rc
  sleep 2
  kill -TERM "$pid"
  wait "$pid"
  rc=$?
  dir="$results/small/stopped"
  if [[ $rc -eq 4 ]] && awk -F, 'NR == 2 { exit !($1 == 0) }' "$dir/summary.csv" \
     && grep -q '"status": "interrupted' "$dir/run.json" && grep -q "interrupted by a signal" "$work/err"; then
    pass "ctc interrupted by SIGTERM"
  else fail "ctc interrupted: exit $rc, $(tail -c 300 "$work/err")"; fi
}

# same_ctc_outputs NAME A B: every ctc table, snapshot and the summary of run folder B equal A's, byte
# for byte; summary.csv without its column 16, `seconds` (the wall time).
same_ctc_outputs() {
  local name=$1 a=$2 b=$3 f
  for f in series.csv bond_events.csv leaks.csv bond_histogram.csv membrane.pvd membrane_000{0,1,2,3}.vtp; do
    cmp -s "$a/$f" "$b/$f" || { fail "$name: $f differs from the uninterrupted run's"; return; }
  done
  [[ $(head -1 "$a/summary.csv" | cut -d, -f16) == seconds ]] || { fail "$name: summary column 16 is not seconds"; return; }
  cmp -s <(cut -d, -f1-15,17- "$a/summary.csv") <(cut -d, -f1-15,17- "$b/summary.csv") \
    || { fail "$name: summary.csv (but seconds) differs: $(tail -1 "$a/summary.csv") vs $(tail -1 "$b/summary.csv")"; return; }
  pass "$name: every table, snapshot and the summary bit for bit"
}

# stop_after_checkpoint SIGNAL RUN_ID LINES ARGS...: starts `biofsi ctc ARGS`, sends SIGNAL once
# its first checkpoint exists and its series.csv has LINES lines, and returns its exit code.
stop_after_checkpoint() {
  local signal=$1 id=$2 lines=$3 i
  shift 3
  local dir="$work/resume/small/$id"
  "$biofsi" ctc "$@" --run-id "$id" >"$work/out" 2>"$work/err" &
  local pid=$!
  for ((i = 0; i < 600; ++i)); do
    [[ -e "$dir/checkpoint/ctc_state.bin" && $(wc -l <"$dir/series.csv") -ge $lines ]] && break
    sleep 0.05
  done
  kill "-$signal" "$pid"
  { wait "$pid"; } 2>/dev/null  # without the shell's "Killed" line
}

# flip_byte FILE OFFSET: inverts the lowest bit of one byte in place.
flip_byte() {
  local byte
  byte=$(od -An -tu1 -j "$2" -N1 "$1" | tr -d ' ')
  printf "\\x$(printf %02x $((byte ^ 1)))" | dd of="$1" bs=1 seek="$2" conv=notrunc status=none
}

group_ctc_resume() {
  local c="$scenes/ctc/small.ini" results="$work/resume" rc
  local quick=(--results "$results" --set run.max_time=0.15)  # 150 steps: 16 samples, 4 snapshots
  "$biofsi" ctc "$c" "${quick[@]}" --run-id straight >/dev/null 2>"$work/err" \
    || { fail "ctc resume: the straight run failed ($(tail -c 300 "$work/err"))"; return; }
  local straight="$results/small/straight" part="$results/small/part" killed="$results/small/killed"
  # SIGTERM: the run checkpoints the step it stops at (exit 4), the resume runs to the end.
  stop_after_checkpoint TERM part 0 "$c" "${quick[@]}" --set run.checkpoint_every=20
  rc=$?
  [[ $rc -eq 4 ]] || { fail "ctc resume: the stopped run exited $rc, expected 4 ($(tail -c 300 "$work/err"))"; return; }
  "$biofsi" ctc --resume "$part" >"$work/out" 2>"$work/err" && grep -q "from step [1-9][0-9]* up to 150 steps" "$work/out" \
    || { fail "ctc resume: exit $? ($(cat "$work/out") $(tail -c 300 "$work/err"))"; return; }
  grep -q '"status": "finished"' "$part/run.json" && grep -q '"resumed"' "$part/run.json" \
    || { fail "ctc resume: run.json is not finished and resumed"; return; }
  same_ctc_outputs "ctc resume after SIGTERM" "$straight" "$part"
  # SIGKILL after the checkpoint of step 25, once series.csv has the row of step 30 (header
  # and steps 0, 10, 20, 30): the resume cuts the tables back to the checkpoint (that of step
  # 25, or a later one on a machine slow to send the signal).
  stop_after_checkpoint KILL killed 5 "$c" "${quick[@]}" --set run.checkpoint_every=25
  "$biofsi" ctc --resume "$killed" >"$work/out" 2>"$work/err" && grep -qE "from step (25|50|75|100|125) up to" "$work/out" \
    || { fail "ctc resume after SIGKILL: exit $? ($(cat "$work/out") $(tail -c 300 "$work/err"))"; return; }
  same_ctc_outputs "ctc resume after SIGKILL" "$straight" "$killed"
  # Nothing left to run: exit 0, run.json as it was.
  cp "$part/run.json" "$work/run.json"
  if "$biofsi" ctc --resume "$part" >"$work/out" 2>"$work/err" && grep -q "nothing left to run" "$work/out" \
     && cmp -s "$part/run.json" "$work/run.json"; then pass "ctc resume of a finished run"
  else fail "ctc resume of a finished run: $(cat "$work/out" "$work/err")"; fi
  # The refusals: exit 2, one line, the folder as it was (a stopped run's copy of run.json).
  stop_after_checkpoint TERM bad 0 "$c" "${quick[@]}" --set run.checkpoint_every=20
  local bad="$results/small/bad" state="$results/small/bad/checkpoint/ctc_state.bin"
  cp "$bad/run.json" "$work/run.json"
  cp "$state" "$work/state.bin"
  head -c $(($(stat -c %s "$state") / 2)) "$work/state.bin" >"$state"
  expect_bad ctc_resume_truncated "ctc_state.bin: truncated" ctc --resume "$bad"
  cp "$work/state.bin" "$state" && flip_byte "$state" 0
  expect_bad ctc_resume_flipped_magic "not a biofsi checkpoint" ctc --resume "$bad"
  cp "$work/state.bin" "$state" && flip_byte "$state" $(($(stat -c %s "$state") / 2))  # in the particles
  expect_bad ctc_resume_flipped_state "bad checksum in section 'system'" ctc --resume "$bad"
  rm "$state"
  expect_bad ctc_resume_no_checkpoint "no checkpoint there (checkpoint/ctc_state.bin)" ctc --resume "$bad"
  cp "$work/state.bin" "$state"
  expect_bad ctc_resume_other_key "only run.checkpoint_every may change on a ctc resume" ctc --resume "$bad" \
    --set flow.force_density=10
  expect_bad ctc_resume_no_run "no run there (scene.ini missing)" ctc --resume "$work"
  if cmp -s "$bad/run.json" "$work/run.json"; then pass "ctc resume refusals leave run.json"
  else fail "ctc resume refusals changed run.json"; fi
}

group_cilium() {
  local c="$scenes/cilium"
  expect_bad cilium_unknown_key "unknown key 'cilium.bendng' (did you mean 'cilium.bending'?)" cilium "$c/unknown_key.ini"
  expect_bad cilium_fractional_width "W_d = 9.6 cells is not a whole number" cilium "$c/fractional_width.ini"
  expect_bad cilium_fields_per_period "fields_per_period = 3 must be 0 or divide samples_per_period = 20" \
    cilium "$c/smoke.ini" --set run.fields_per_period=3
  # The pre-flight: a drive whose lattice Mach number is far above the bound, and the finest
  # allowed lattice (4e10 bytes), refused before the run folder exists on a machine with less
  # memory than that (checked only there: elsewhere it would start the run).
  expect_bad cilium_mach "Mach u0/c_s = 0.866, above 0.1 at resolution.cells_per_length = 5" \
    cilium "$c/smoke.ini" --set flow.reynolds_peak=20
  if (( $(awk '/^MemTotal/ { print int($2 / 1e6) }' /proc/meminfo) < 39 )); then
    expect_bad cilium_memory "'resolution.cells_per_length' = '400' is too fine for this machine: domain 800x320x800 cells" \
      cilium "$c/smoke.ini" --set resolution.cells_per_length=400
  fi
  local results="$work/cilium"
  if ! "$biofsi" cilium "$c/smoke.ini" --results "$results" --run-id smoke >"$work/out" 2>"$work/err"; then
    fail "cilium smoke: exit $? ($(tail -c 300 "$work/err"))"; return
  fi
  local dir="$results/smoke/smoke"
  for f in series.csv profiles.csv osi.csv summary.csv scene.ini run.json; do
    [[ -s "$dir/$f" ]] || { fail "cilium smoke: $f missing"; return; }
  done
  [[ $(wc -l <"$dir/series.csv") -eq 21 ]] || { fail "cilium smoke: series.csv has $(wc -l <"$dir/series.csv") lines, expected 1 + 20"; return; }
  grep -q '"status": "finished"' "$dir/run.json" || { fail "cilium smoke: run.json status is not finished"; return; }
  # The drive moved the cilium downstream and back (eq. 102: a sine): both signs seen.
  awk -F, 'NR > 1 { if ($4 > 1e-3) p = 1; if ($4 < -1e-3) n = 1 } END { exit !(p && n) }' "$dir/series.csv" \
    || { fail "cilium smoke: the tip did not swing both ways"; return; }
  # Flow snapshots of the recorded cycle (run.fields_per_period = 4): velocity, vorticity, Q.
  for j in 0 1 2 3; do
    grep -q 'Name="Q"' "$dir/fields/flow_$j.vti" && [[ -s "$dir/fields/cilium_$j.vtp" ]] \
      || { fail "cilium smoke: fields/flow_$j.vti (with Q) or cilium_$j.vtp missing"; return; }
  done
  [[ $(grep -c '<DataSet' "$dir/fields/flow.pvd") -eq 4 ]] || { fail "cilium smoke: fields/flow.pvd does not list 4 phases"; return; }
  pass "cilium smoke"
  # Resume: 2 cycles in one go against 1 cycle then --resume to 2: the same series, bit for bit.
  local never="--set run.periodic_tolerance=1e-300 --set run.min_periods=1"
  "$biofsi" cilium "$c/smoke.ini" --results "$results" --run-id whole $never --set run.max_periods=2 >/dev/null 2>&1 \
    && "$biofsi" cilium "$c/smoke.ini" --results "$results" --run-id part $never --set run.max_periods=1 >/dev/null 2>&1 \
    && "$biofsi" cilium --resume "$results/smoke/part" --set run.max_periods=2 >/dev/null 2>"$work/err" \
    || { fail "cilium resume: a run failed ($(tail -c 300 "$work/err"))"; return; }
  if cmp -s "$results/smoke/whole/series.csv" "$results/smoke/part/series.csv" \
     && [[ $(wc -l <"$results/smoke/part/series.csv") -eq 41 ]]; then pass "cilium resume bit for bit"
  else fail "cilium resume: series.csv differs from the uninterrupted run"; fi
  expect_bad cilium_resume_physics "only run.* keys may change on a resume" \
    cilium --resume "$results/smoke/part" --set flow.womersley=1.0
  # Warm start: another case is refused naming the key and both values; a folder without a
  # run or without a checkpoint is refused; the same case at another tau starts and ends.
  expect_bad cilium_from_other_case "--from $results/smoke/whole: flow.womersley = 0.6 there, 1 here" \
    cilium "$c/smoke.ini" --from "$results/smoke/whole" --set flow.womersley=1.0
  expect_bad cilium_from_no_run "no run there (scene.ini missing)" cilium "$c/smoke.ini" --from "$work"
  mkdir -p "$work/no_checkpoint" && cp "$results/smoke/whole/scene.ini" "$work/no_checkpoint/"
  expect_bad cilium_from_no_checkpoint "no checkpoint there" cilium "$c/smoke.ini" --from "$work/no_checkpoint"
  expect_bad cilium_from_and_resume "--resume RUN_DIR takes its scene, id and start from RUN_DIR" \
    cilium --resume "$results/smoke/part" --from "$results/smoke/whole"
  if "$biofsi" cilium "$c/smoke.ini" --results "$results" --run-id warm --set fluid.tau=1.5 \
       --from "$results/smoke/whole" >"$work/out" 2>"$work/err" &&
     grep -q '"status": "finished"' "$results/smoke/warm/run.json" &&
     grep -q '^warm_start_from_cells_per_length,[1-9][0-9]*$' "$results/smoke/warm/summary.csv"; then
    pass "cilium warm start"
  else fail "cilium warm start: $(tail -c 300 "$work/err")"; fi
  # --plan: the size and cost in one line, exit 0, no run folder.
  if "$biofsi" cilium "$c/smoke.ini" --plan --results "$work/plan" >"$work/out" 2>"$work/err" &&
     grep -q '^plan: cells_per_length=[0-9]* cells=[0-9]* steps_per_period=[0-9]* max_periods=[0-9]* cell_updates_per_period=' "$work/out" &&
     [[ ! -e "$work/plan" ]]; then pass "cilium --plan"
  else fail "cilium --plan: $(cat "$work/out" "$work/err")"; fi
}

group_bad() {
  local b="$scenes/bad" good="$scenes/good_channel.ini"
  expect_bad unknown_key "scene $b/unknown_key.ini: unknown key 'fluid.tua' (did you mean 'fluid.tau'?)" run "$b/unknown_key.ini"
  expect_bad bad_type "key 'domain.nx' = '4.5' is not an integer" run "$b/bad_type.ini"
  expect_bad tau_at_half "key 'fluid.tau' = '0.5' is out of range: allowed (0.5, inf)" run "$b/tau_at_half.ini"
  expect_bad missing_file "scene $b/no_such_scene.ini: cannot open the file" run "$b/no_such_scene.ini"
  expect_bad missing_required "missing required key 'domain.nx'" run "$b/no_domain.ini"
  expect_bad unpaired_periodic "key 'boundary.xmax.type' = 'periodic' (default) needs its opposite face periodic too" \
    run "$b/unpaired_periodic.ini"
  expect_bad probe_outside "key 'output.probes' = '0 0 0; 4 0 0' names the cell (4, 0, 0), outside the domain 4 x 4 x 8" \
    run "$b/probe_outside.ini"
  expect_bad probe_syntax "key 'output.probes' = '0 0' is not a list" run "$b/probe_syntax.ini"
  expect_bad tau_bounds "key 'fluid.tau_min' = '2' must be below fluid.tau_max = 1" run "$b/tau_bounds.ini"
  expect_bad on_node_narrow "key 'boundary.zmin.type' = 'zou_he_velocity' is an on-node condition and needs at least 3 cells" \
    run "$b/on_node_narrow.ini"
  expect_bad fast_wall "key 'boundary.zmax.velocity' = '0.2, 0, 0' has the Mach number" run "$b/fast_wall.ini"
  expect_bad unused_key "key 'fluid.power_law_n' = '0.5' has no effect because fluid.viscosity = newtonian" \
    run "$b/unused_key.ini"
  expect_bad partial_units "key 'units.length_cells' = '0' (default) must be given" run "$b/partial_units.ini"
  expect_bad wall_shear_periodic "key 'output.wall_shear' = 'true' needs walls at zmin and zmax" \
    run "$b/wall_shear_periodic.ini"
  expect_bad too_big "key 'domain.nx' = '100000' is too large" run "$b/too_big.ini"
  expect_bad set_without_value "biofsi: --set fluid.tau: expected key=value" run "$good" --set fluid.tau
  expect_bad set_unknown_key "--set fluid.tua=1: unknown key 'fluid.tua'" run "$good" --set fluid.tua=1
  expect_bad set_out_of_range "--set fluid.tau=0.4: key 'fluid.tau' = '0.4' is out of range" run "$good" --set fluid.tau=0.4
  expect_bad set_makes_probe_outside "--set output.probes=0 0 8: key 'output.probes' = '0 0 8' names the cell" \
    run "$good" --set "output.probes=0 0 8"
  expect_bad unknown_command "unknown command 'frobnicate'" frobnicate
  expect_bad no_scene "missing the scene file" run
  expect_bad unknown_option "unrecognised option '--bogus'" run "$good" --bogus
  # An existing run id is refused and the existing folder is left alone.
  local results="$work/existing"
  mkdir -p "$results/good_channel/keep"
  touch "$results/good_channel/keep/marker"
  "$biofsi" run "$good" --results "$results" --run-id keep >/dev/null 2>"$work/err"
  local rc=$?
  if [[ $rc -eq 2 && -e "$results/good_channel/keep/marker" && $(ls "$results/good_channel/keep") == marker ]] &&
    grep -q "exists already" "$work/err"; then pass "existing_run_id"; else fail "existing_run_id: exit $rc: $(cat "$work/err")"; fi
  # Every command: a run id that is not a folder name is refused before any folder exists, and
  # a results folder that cannot be made (under /proc) is bad input too, not an internal error.
  local cmd
  for cmd in "run $good" "cilium $scenes/cilium/smoke.ini" "ctc $scenes/ctc/small.ini"; do
    expect_bad "${cmd%% *}_run_id_path" "run id 'a/b' is not a plain folder name" $cmd --run-id a/b
    "$biofsi" $cmd --results /proc/biofsi-test >/dev/null 2>"$work/err"
    rc=$?
    if [[ $rc -eq 2 ]] && grep -q "the results folder /proc/biofsi-test/.* cannot be created" "$work/err"; then
      pass "${cmd%% *}_results_not_writable"
    else fail "${cmd%% *}_results_not_writable: exit $rc: $(cat "$work/err")"; fi
  done
}

# The last value of a CSV column (by name).
last_value() {
  awk -F, -v col="$2" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == col) c = i; next } { v = $c } END { print v }' "$1"
}

group_good() {
  local results="$work/good"
  if ! "$biofsi" run "$scenes/good_channel.ini" --results "$results" --run-id t >"$work/out" 2>"$work/err"; then
    fail "good: exit $?: $(cat "$work/err")"; return
  fi
  local run="$results/good_channel/t"
  local f missing=""
  for f in scene.ini run.json probes.csv wall_shear.csv profile.csv fluid.pvd \
    fields/fluid_0000.vti fields/fluid_1000.vti fields/fluid_2000.vti fields/fluid_3000.vti; do
    [[ -s "$run/$f" ]] || missing+=" $f"
  done
  [[ -z "$missing" ]] && pass "good: all files written" || fail "good: missing$missing"
  grep -q '"status": "finished"' "$run/run.json" && pass "good: run.json status finished" || fail "good: run.json: $(cat "$run/run.json")"
  grep -q "MLUPS" "$work/out" && pass "good: prints wall time and MLUPS" || fail "good: stdout: $(cat "$work/out")"
  [[ $(grep -c '<DataSet' "$run/fluid.pvd") -eq 4 ]] && pass "good: fluid.pvd lists 4 fields" || fail "good: fluid.pvd: $(cat "$run/fluid.pvd")"
  grep -q 'Name="velocity"' "$run/fields/fluid_3000.vti" && grep -q 'Name="rho"' "$run/fields/fluid_3000.vti" &&
    pass "good: vti has rho and velocity" || fail "good: vti arrays"
  # VTK's own XML reader (the one ParaView uses), where its Python module is installed.
  if /usr/bin/python3 -c "import vtk" 2>/dev/null; then
    /usr/bin/python3 - "$run/fields/fluid_3000.vti" <<'PY' && pass "good: VTK reads the vti (2x2x8, rho, velocity)" || fail "good: VTK reader"
import sys, vtk
r = vtk.vtkXMLImageDataReader(); r.SetFileName(sys.argv[1]); r.Update()
d = r.GetOutput().GetPointData()
names = sorted(d.GetArrayName(i) for i in range(d.GetNumberOfArrays()))
sys.exit(0 if r.GetErrorCode() == 0 and r.GetOutput().GetDimensions() == (2, 2, 8) and names == ["rho", "velocity"] else 1)
PY
  fi
  [[ $(wc -l <"$run/probes.csv") -eq 8 ]] && pass "good: probes.csv has 7 samples" || fail "good: probes.csv rows $(wc -l <"$run/probes.csv")"
  # Force balance of the steady channel: each wall carries F D / 2 = 4e-5.
  local wss
  wss=$(last_value "$run/wall_shear.csv" zmin_shear_x)
  awk -v w="$wss" 'BEGIN { exit !(w > 0 && (w - 4e-5 < 0 ? 4e-5 - w : w - 4e-5) < 4e-5 * 1e-3) }' &&
    pass "good: wall shear $wss = F D/2 = 4e-5 within 0.1%" || fail "good: wall shear $wss, expected 4e-5"
  # Steady profile against the parabola u = F/(2 nu) z'(D - z'), z' = z + 1/2, nu = 1/6.
  local l2
  l2=$(awk -F, 'NR > 1 { z = $1 + 0.5; u = 1e-5 * 3 * z * (8 - z); d = $2 - u; n += d * d; s += u * u } END { print sqrt(n / s) }' "$run/profile.csv")
  awk -v e="$l2" 'BEGIN { exit !(e < 1e-2) }' && pass "good: profile L2 error $l2 < 1e-2" || fail "good: profile L2 error $l2"
  # The resolved scene runs again to the same result (it is a complete scene).
  if "$biofsi" run "$run/scene.ini" --results "$work/again" --run-id t >/dev/null 2>"$work/err" &&
    cmp -s "$run/profile.csv" "$work/again/scene/t/profile.csv"; then
    pass "good: the resolved scene.ini reruns to the same profile"
  else
    fail "good: rerun of scene.ini: $(cat "$work/err")"
  fi
}

group_unstable() {
  local results="$work/unstable"
  "$biofsi" run "$scenes/unstable.ini" --results "$results" --run-id u >"$work/out" 2>"$work/err"
  local rc=$? run="$results/unstable/u"
  [[ $rc -eq 3 ]] && pass "unstable: exit 3" || fail "unstable: exit $rc: $(cat "$work/err")"
  grep -q "unstable at step" "$work/err" && pass "unstable: says 'unstable at step'" || fail "unstable: stderr: $(cat "$work/err")"
  grep -q '"status": "unstable' "$run/run.json" && pass "unstable: run.json status unstable" || fail "unstable: run.json: $(cat "$run/run.json")"
  [[ -s "$run/probes.csv" && -s "$run/fields/fluid_0000.vti" && -s "$run/fluid.pvd" ]] &&
    pass "unstable: CSV rows and earlier fields kept" || fail "unstable: files: $(ls -R "$run")"
}

group_forcing() {
  local results="$work/forcing"
  if ! "$biofsi" run "$scenes/oscillating_box.ini" --results "$results" --run-id o >/dev/null 2>"$work/err"; then
    fail "forcing: exit $?: $(cat "$work/err")"; return
  fi
  # u(t) = sum_{k<t} A sin(2 pi k/T) + A sin(2 pi t/T)/2, A = 1e-4, T = 100.
  local csv="$results/oscillating_box/o/probes.csv" t
  for t in 25 50; do
    local got expected
    got=$(awk -F, -v t="$t" '$1 == t { print $3 }' "$csv")
    expected=$(awk -v t="$t" 'BEGIN { pi = atan2(0, -1); for (k = 0; k < t; ++k) s += sin(2 * pi * k / 100); printf "%.17g", 1e-4 * (s + 0.5 * sin(2 * pi * t / 100)) }')
    awk -v a="$got" -v b="$expected" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(a != "" && d < 1e-9 * b) }' &&
      pass "forcing: u_x($t) = $got = sum of F (eq. 19, 102)" || fail "forcing: u_x($t) = $got, expected $expected"
  done
}

group_describe() {
  local here="$work/describe"
  mkdir -p "$here"
  if (cd "$here" && "$biofsi" describe "$scenes/good_channel.ini" --set fluid.tau=0.8 >"$work/out" 2>"$work/err"); then
    local ok=1 want
    for want in "tau = 0.8  # --set" "max_speed = 0.3  # default" "Re = u0 D / nu" "Ma = u0 / c_s" "cell updates" "memory" \
                "cell updates/s measured now: this kernel on 2 x 2 x 8 cells"; do
      grep -qF -- "$want" "$work/out" || { ok=0; fail "describe: output lacks '$want'"; }
    done
    # u0 = F D^2 / (8 nu) with nu = 0.1: 8e-4.
    grep -q "velocity u0 *0.0008 " "$work/out" || { ok=0; fail "describe: reference velocity: $(grep 'velocity u0' "$work/out")"; }
    [[ -z $(ls -A "$here") ]] || { ok=0; fail "describe wrote files: $(ls -A "$here")"; }
    [[ $ok -eq 1 ]] && pass "describe: resolved keys, numbers, cost; nothing written"
  else
    fail "describe: exit $?: $(cat "$work/err")"
  fi
  # describe takes every scene kind: a cilium scene gets its plan, a ctc scene ctc-describe,
  # each writing nothing.
  if (cd "$here" && "$biofsi" describe "$scenes/cilium/smoke.ini" >"$work/out" 2>"$work/err") &&
     grep -q "^plan: cells_per_length=5 " "$work/out" && grep -q "^wall time: per period about .* steps/s measured now" "$work/out" \
     && [[ -z $(ls -A "$here") ]]; then pass "describe: a cilium scene, with its measured wall time"
  else fail "describe cilium: $(cat "$work/out" "$work/err" | head -c 300)"; fi
  # What the cilium pre-flight refuses, describe prints as a warning, with the numbers (exit 0).
  if (cd "$here" && "$biofsi" describe "$scenes/cilium/smoke.ini" --set flow.reynolds_peak=20 >"$work/out" 2>"$work/err") &&
     grep -q "^Re_peak 20, Wo .*, Mach u0/c_s .*, memory about" "$work/out" &&
     grep -q "^warning: biofsi cilium refuses this scene: .*key 'flow.reynolds_peak' = '20'" "$work/out" &&
     [[ -z $(ls -A "$here") ]]; then pass "describe: a cilium scene the pre-flight refuses, as a warning"
  else fail "describe refused cilium: $(cat "$work/out" "$work/err" | head -c 400)"; fi
  if (cd "$here" && "$biofsi" describe "$scenes/ctc/small.ini" >"$work/out" 2>"$work/err") &&
     grep -q "force density f .* 128400 N/m^3" "$work/out" \
     && grep -q "wall time up to run.max_time .* particle-steps/s measured now" "$work/out" \
     && [[ -z $(ls -A "$here") ]]; then pass "describe: a ctc scene, with its measured wall time"
  else fail "describe ctc: $(cat "$work/out" "$work/err" | head -c 300)"; fi
  if "$biofsi" keys >"$work/out" 2>"$work/err" && grep -q "^boundary.zmax.convective_velocity  *real" "$work/out" &&
    grep -q "^fluid.tau  *real  *1  *dt  *(0.5, inf)" "$work/out"; then
    pass "keys: the schema table"
  else
    fail "keys: $(head -5 "$work/out") $(cat "$work/err")"
  fi
}

for g in "${groups[@]}"; do "group_$g"; done
if [[ $failures -gt 0 ]]; then echo "$failures check(s) failed"; exit 1; fi
echo "all checks passed"
