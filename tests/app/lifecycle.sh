# The run lifecycle of `biofsi run`, `cilium` and `ctc` under faults, driving the real program
# on the smallest scenes (sourced by bad_scenes.sh: group `lifecycle`; uses its $biofsi,
# $scenes, $work, pass and fail). Each case checks the exit code, the one-line message and
# what is on disk afterwards (README: the failure contract).

# run_life NAME CODE FRAGMENT ARGS...: biofsi ARGS exits CODE with FRAGMENT in its output.
run_life() {
  local name=$1 code=$2 fragment=$3
  shift 3
  "$biofsi" "$@" >"$work/out" 2>"$work/err"
  local rc=$?
  if [[ $rc -ne $code ]]; then fail "$name: exit $rc, expected $code ($(tail -c 300 "$work/err"))"; return 1; fi
  if ! grep -qF -- "$fragment" "$work/out" "$work/err"; then
    fail "$name: the output lacks '$fragment': $(tail -c 300 "$work/out") $(tail -c 300 "$work/err")"; return 1
  fi
}

# refused NAME FRAGMENT DIR ARGS...: exit 2, FRAGMENT in one stderr line, DIR/run.json byte
# for byte as before.
refused() {
  local name=$1 fragment=$2 dir=$3
  shift 3
  cp "$dir/run.json" "$work/run.json.before"
  run_life "$name" 2 "$fragment" "$@" || return
  if [[ $(wc -l <"$work/err") -ne 1 ]]; then fail "$name: the error is not one line: $(cat "$work/err")"; return; fi
  cmp -s "$dir/run.json" "$work/run.json.before" || { fail "$name: run.json changed"; return; }
  pass "$name"
}

# signalled DELAY SIGNALS ARGS...: starts biofsi ARGS, waits DELAY s (or, when DELAY is a
# path, until that file exists: the time loop has begun), sends each of SIGNALS 20 ms apart;
# rc = its exit code.
signalled() {
  local delay=$1 signals=$2 s k
  shift 2
  "$biofsi" "$@" >"$work/out" 2>"$work/err" &
  local pid=$!
  if [[ $delay =~ ^[0-9.]+$ ]]; then sleep "$delay"
  else for ((k = 0; k < 400; ++k)); do [[ -e $delay ]] && break; sleep 0.02; done; fi
  for s in $signals; do kill -"$s" "$pid" 2>/dev/null; sleep 0.02; done  # a late one may find it ended
  wait "$pid"
  rc=$?
}

# interrupted NAME DIR FRAGMENT: the last run exited 4, said FRAGMENT and closed DIR/run.json
# as interrupted with it.
interrupted() {
  local name=$1 dir=$2 fragment=$3
  if [[ $rc -ne 4 ]]; then fail "$name: exit $rc, expected 4 ($(tail -c 300 "$work/err"))"; return 1; fi
  grep -qF -- "$fragment" "$work/err" || { fail "$name: stderr lacks '$fragment': $(tail -c 300 "$work/err")"; return 1; }
  grep -qF "\"status\": \"interrupted: " "$dir/run.json" || { fail "$name: run.json: $(grep status "$dir/run.json")"; return 1; }
}

# ends_whole FILE: the file ends with a line break and holds no NUL byte.
ends_whole() { [[ -s $1 && $(tail -c 1 "$1" | od -An -tx1 | tr -d ' ') == 0a && $(tr -d '\000' <"$1" | wc -c) -eq $(wc -c <"$1") ]]; }

flip_bit() { python3 -c "import sys; p = sys.argv[1]; b = bytearray(open(p, 'rb').read()); b[int(sys.argv[2])] ^= 1; open(p, 'wb').write(b)" "$@"; }

# same_outputs NAME A B: every file of run A equals run B's: the tables, the VTK fields, the
# checkpoint (not run.json and its times; summary.csv without its two timing rows, wall_seconds
# and ib_over_fluid_time, the only numbers that are not the physics').
same_outputs() {
  local name=$1 a=$2 b=$3 f
  for f in $(cd "$a" && find . -type f ! -name run.json ! -name .lock ! -name summary.csv | sort); do
    cmp -s "$a/$f" "$b/$f" || { fail "$name: $f differs"; return 1; }
  done
  [[ -s $a/series.csv && -s $a/checkpoint/study.ckpt && -s $a/fields/flow_0.vti ]] || { fail "$name: outputs missing"; return 1; }
  local timing='^(wall_seconds|ib_over_fluid_time),'
  cmp -s <(grep -Ev "$timing" "$a/summary.csv") <(grep -Ev "$timing" "$b/summary.csv") \
    || { fail "$name: summary.csv differs (timing rows aside)"; return 1; }
}

lifecycle_cilium_checkpoints() {
  local c="$scenes/cilium/smoke.ini" results="$work/life" never="--set run.periodic_tolerance=1e-300 --set run.min_periods=1"
  local one="$results/smoke/one"
  run_life "cilium one period" 0 "1 periods" cilium "$c" --results "$results" --run-id one $never || return
  cp "$one/run.json" "$work/run.json.before"
  run_life "resume of a finished run" 0 "nothing left to run: $one holds 1 whole cycles, run.max_periods = 1" \
    cilium --resume "$one" && cmp -s "$one/run.json" "$work/run.json.before" && pass "resume of a finished run" \
    || fail "resume of a finished run: run.json changed"
  local k
  for k in flip cut garbled foreign; do rm -rf "$results/smoke/$k" && cp -r "$one" "$results/smoke/$k"; done
  flip_bit "$results/smoke/flip/checkpoint/study.ckpt" 100000
  refused "one-bit flipped checkpoint" "checkpoint/study.ckpt: bad checksum in section 'cilium.fluid'" \
    "$results/smoke/flip" cilium --resume "$results/smoke/flip" --set run.max_periods=2
  truncate -s 50000 "$results/smoke/cut/checkpoint/study.ckpt"
  refused "truncated checkpoint" "checkpoint/study.ckpt: truncated (section 'cilium.fluid' needs" \
    "$results/smoke/cut" cilium --resume "$results/smoke/cut" --set run.max_periods=2
  printf 'garbage!' | dd of="$results/smoke/garbled/checkpoint/study.ckpt" conv=notrunc status=none
  refused "garbled checkpoint" "study.ckpt: not a biofsi checkpoint" \
    "$results/smoke/garbled" cilium --resume "$results/smoke/garbled" --set run.max_periods=2
  run_life "cilium without reference" 0 "1 periods" cilium "$c" --results "$results" --run-id noref $never \
    --set run.reference=false || return
  cp "$results/smoke/noref/checkpoint/study.ckpt" "$results/smoke/foreign/checkpoint/study.ckpt"
  refused "checkpoint of another case" \
    "written by 'cilium study 10x4x10 cells', not by this run ('cilium study 10x4x10 cells with reference')" \
    "$results/smoke/foreign" cilium --resume "$results/smoke/foreign" --set run.max_periods=2
  for k in flip cut garbled foreign; do
    cmp -s "$one/series.csv" "$results/smoke/$k/series.csv" || fail "refused resume ($k): series.csv changed"
  done
}

# series.csv cut mid-row, then resumed: the cut row (line 21, the last of cycle 0) goes, the
# rest is the straight run's bit for bit.
lifecycle_cilium_cut_series() {
  local c="$scenes/cilium/smoke.ini" results="$work/life" never="--set run.periodic_tolerance=1e-300 --set run.min_periods=1"
  rm -rf "$results/smoke/halfrow" && cp -r "$results/smoke/one" "$results/smoke/halfrow"
  truncate -s -7 "$results/smoke/halfrow/series.csv"
  run_life "straight 2 periods" 0 "2 periods" cilium "$c" --results "$results" --run-id two $never --set run.max_periods=2 \
    && run_life "resume after a cut row" 0 "2 periods" cilium --resume "$results/smoke/halfrow" --set run.max_periods=2 \
    || return
  if cmp -s <(sed 21d "$results/smoke/two/series.csv") "$results/smoke/halfrow/series.csv"; then
    pass "series.csv cut mid-row, resumed: the half row dropped, the rest bit for bit"
  else fail "series.csv cut mid-row, resumed: not the straight run's rows less line 21"; fi
}

# A straight run of 3 periods against one killed (SIGTERM) in its second cycle and resumed:
# every table and the checkpoint byte for byte.
lifecycle_cilium_bit_exact() {
  local c="$scenes/cilium/smoke.ini" results="$work/life" never="--set run.periodic_tolerance=1e-300 --set run.min_periods=1"
  local killed="$results/smoke/killed"
  run_life "straight 3 periods" 0 "3 periods" cilium "$c" --results "$results" --run-id three $never --set run.max_periods=3 || return
  signalled "$killed/checkpoint/study.ckpt" TERM cilium "$c" --results "$results" --run-id killed $never --set run.max_periods=3
  interrupted "cilium SIGTERM mid-run" "$killed" "cilium: interrupted by SIGTERM at step" || return
  ends_whole "$killed/series.csv" || { fail "cilium SIGTERM mid-run: series.csv ends mid-row"; return; }
  pass "cilium SIGTERM mid-run: exit 4, run.json interrupted, series.csv whole rows"
  run_life "resume of the killed run" 0 "3 periods" cilium --resume "$killed" \
    && grep -q '"status": "finished"' "$killed/run.json" \
    && same_outputs "killed and resumed" "$results/smoke/three" "$killed" && pass "cilium killed and resumed: bit for bit"
}

# A resume while the run still runs is refused (the lock), and SIGINT then SIGTERM at once
# (a second Ctrl-C, or GNU timeout, which signals the whole group) end the run once, cleanly.
lifecycle_cilium_lock() {
  local c="$scenes/cilium/smoke.ini" results="$work/life" dir="$work/life/smoke/long" k
  "$biofsi" cilium "$c" --results "$results" --run-id long --set run.max_periods=40 --set run.min_periods=40 \
    >"$work/long.out" 2>"$work/long.err" &
  local pid=$!
  for ((k = 0; k < 400; ++k)); do [[ -e $dir/checkpoint/study.ckpt ]] && break; sleep 0.02; done
  refused "resume while the run runs" "run folder $dir is in use by process $pid" "$dir" cilium --resume "$dir" --set run.max_periods=41
  kill -INT "$pid" && kill -TERM "$pid"
  wait "$pid"
  rc=$?
  cp "$work/long.err" "$work/err"
  interrupted "cilium SIGINT + SIGTERM" "$dir" "cilium: interrupted by SIG" \
    && ends_whole "$dir/series.csv" && pass "cilium SIGINT + SIGTERM: exit 4, run.json interrupted, series.csv whole rows"
}

lifecycle_signals() {
  local results="$work/life" dir
  dir="$results/small/setup"
  signalled 0.3 INT ctc "$scenes/ctc/small.ini" --results "$results" --run-id setup --set run.equilibration_steps=1500
  interrupted "ctc SIGINT during setup" "$dir" "interrupted by SIGINT during the ctc setup" && pass "ctc SIGINT during setup"
  dir="$results/small/twice"
  signalled "$dir/series.csv" "INT INT" ctc "$scenes/ctc/small.ini" --results "$results" --run-id twice --set run.max_time=1000
  interrupted "ctc double SIGINT" "$dir" "ctc: interrupted by a signal at t =" && [[ -s $dir/summary.csv ]] \
    && pass "ctc double SIGINT: exit 4, summary.csv written, run.json interrupted"
  dir="$results/good_channel/twice"
  signalled "$dir/probes.csv" "INT INT" run "$scenes/good_channel.ini" --results "$results" --run-id twice \
    --set run.steps=100000000
  interrupted "run double SIGINT" "$dir" "interrupted by SIGINT at step" && ends_whole "$dir/probes.csv" \
    && pass "run double SIGINT: exit 4, run.json interrupted, probes.csv whole rows"
  # GNU timeout signals the program, then its whole process group: two signals at once.
  dir="$results/good_channel/timeout"
  timeout --preserve-status -s INT 1 "$biofsi" run "$scenes/good_channel.ini" --results "$results" --run-id timeout \
    --set run.steps=100000000 >"$work/out" 2>"$work/err"
  rc=$?
  interrupted "run under GNU timeout" "$dir" "interrupted by SIGINT at step" && pass "run under GNU timeout: exit 4, run.json interrupted"
}

# A file past the size limit (ulimit -f, 1 KiB blocks) fails its write as a full disk does:
# one line naming the file, run.json failed with it, exit 1, no half row.
lifecycle_disk_full() {
  local results="$work/life" dir="$work/life/smoke/full"
  (ulimit -f 3 && exec "$biofsi" cilium "$scenes/cilium/smoke.ini" --results "$results" --run-id full \
    --set run.fields_per_period=0) >"$work/out" 2>"$work/err"
  rc=$?
  if [[ $rc -ne 1 ]]; then fail "file size limit: exit $rc, expected 1 ($(tail -c 300 "$work/err"))"; return; fi
  grep -qF "file size limit exceeded writing $dir/series.csv" "$work/err" || { fail "file size limit: $(cat "$work/err")"; return; }
  grep -qF '"status": "failed: file size limit exceeded writing' "$dir/run.json" || { fail "file size limit: $(grep status "$dir/run.json")"; return; }
  ends_whole "$dir/series.csv" || { fail "file size limit: series.csv ends mid-row"; return; }
  pass "file size limit: exit 1, run.json failed, series.csv whole rows"
}

# A disk that fills during the run (a 2 MB tmpfs in a private mount namespace, filled by dd
# once the first checkpoint is there): "no space left on device writing FILE", exit 1,
# run.json closed as failed, series.csv at a whole row. Skipped where unshare may not mount.
lifecycle_no_space() {
  local mnt="$work/tinyfs"
  mkdir -p "$mnt"
  if ! unshare -rm true 2>/dev/null; then echo "skip: no space left (unshare -rm cannot make a private tmpfs here)"; return; fi
  unshare -rm bash -c '
    mount -t tmpfs -o size=2m none "$1" || exit 99
    dir=$1/smoke/full
    "$2" cilium "$3" --results "$1" --run-id full --set run.max_periods=40 --set run.min_periods=40 >"$4/out" 2>"$4/err" &
    pid=$!
    for ((k = 0; k < 400; ++k)); do [[ -e $dir/checkpoint/study.ckpt ]] && break; sleep 0.02; done
    dd if=/dev/zero of="$1/fill" bs=4k status=none 2>/dev/null
    wait $pid
    echo $? >"$4/rc"
    cp "$dir/run.json" "$4/full.json" && cp "$dir/series.csv" "$4/full.csv"' _ "$mnt" "$biofsi" "$scenes/cilium/smoke.ini" "$work"
  rc=$(cat "$work/rc" 2>/dev/null)
  if [[ $rc != 1 ]]; then fail "no space left: exit $rc, expected 1 ($(tail -c 300 "$work/err"))"; return; fi
  grep -qF "biofsi: no space left on device writing $mnt/smoke/full/" "$work/err" || { fail "no space left: $(tail -c 300 "$work/err")"; return; }
  grep -qF '"status": "failed: no space left on device writing' "$work/full.json" || { fail "no space left: run.json $(grep status "$work/full.json")"; return; }
  ends_whole "$work/full.csv" || { fail "no space left: series.csv ends mid-row"; return; }
  pass "no space left: exit 1, run.json failed, series.csv whole rows"
}

# The disk-space pre-flight: planned output beyond the free space is refused before any folder.
lifecycle_disk_space() {
  expect_bad "disk space: cilium" "key 'run.max_periods' = '2000000000' plans about 10.2 TB of output, more than the" \
    cilium "$scenes/cilium/smoke.ini" --set run.max_periods=2000000000
  expect_bad "disk space: run" "key 'run.steps' = '1000000000000' plans about" \
    run "$scenes/good_channel.ini" --set run.steps=1000000000000 --set output.vtk_every=1
  expect_bad "disk space: ctc" "key 'run.max_time' = '1e+12' plans about" \
    ctc "$scenes/ctc/small.ini" --set run.max_time=1e12
}

group_lifecycle() {
  lifecycle_disk_space
  lifecycle_cilium_checkpoints
  lifecycle_cilium_cut_series
  lifecycle_cilium_bit_exact
  lifecycle_cilium_lock
  lifecycle_signals
  lifecycle_disk_full
  lifecycle_no_space
}

# The sweep runner (reproductions/sweep.sh) continues a stopped sweep: a case killed with the
# whole sweep (as a stopped machine does) after its first checkpoint is resumed from that
# checkpoint on the rerun, and ends with the tables of an uninterrupted sweep bit for bit; a
# checkpoint the program refuses (here flipped) restarts the case, with the same result.
group_sweep() {
  local sweep dir="$work/sweep" i
  sweep="$(dirname "${BASH_SOURCE[0]}")/../../reproductions/sweep.sh"
  mkdir -p "$dir"
  cp "$scenes/ctc/small.ini" "$dir/small.ini"
  echo 'small|small.ini|--set run.max_time=0.15 --set run.checkpoint_every=20' >"$dir/cases.txt"
  cat >"$dir/sweep.conf" <<'CONF'
program=ctc
profile_settings() { [[ $1 == quick ]] && echo "--set run.sample_interval=0.01"; }
profile_seeds() { echo 1; }
CONF
  JOBS=1 bash "$sweep" "$biofsi" "$dir/cases.txt" quick "$dir/straight" >"$work/out" 2>&1 \
    || { fail "sweep: the uninterrupted sweep failed ($(tail -c 300 "$work/out"))"; return; }
  local stopped="$dir/stopped" run="$dir/stopped/small_s1.run/small/small_s1"
  for attempt in killed refused; do
    rm -rf "$stopped"
    setsid bash "$sweep" "$biofsi" "$dir/cases.txt" quick "$stopped" >"$work/out" 2>&1 &
    local pid=$!
    for ((i = 0; i < 600; ++i)); do
      [[ -e $run/checkpoint/ctc_state.bin && $(wc -l <"$run/series.csv" 2>/dev/null || echo 0) -ge 5 ]] && break
      sleep 0.05
    done
    kill -KILL -- "-$pid"
    { wait "$pid"; } 2>/dev/null
    [[ -e $run/checkpoint/ctc_state.bin ]] || { fail "sweep ($attempt): no checkpoint before the kill"; return; }
    local expected="resumes from"
    if [[ $attempt == refused ]]; then
      flip_bit "$run/checkpoint/ctc_state.bin" 100
      expected="its checkpoint was refused"
    fi
    JOBS=1 bash "$sweep" "$biofsi" "$dir/cases.txt" quick "$stopped" >"$work/out" 2>&1 \
      || { fail "sweep ($attempt): the rerun failed ($(tail -c 300 "$work/out"))"; continue; }
    grep -q "$expected" "$work/out" || { fail "sweep ($attempt): the rerun did not say '$expected'"; continue; }
    same_ctc_outputs "sweep rerun after a $attempt checkpoint" "$dir/straight/small_s1" "$stopped/small_s1"
  done
}
