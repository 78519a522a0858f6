#!/usr/bin/env bash
# `make bench`: biofsi's LBM kernels against the memory
# roofline and against Palabos 1.5; optionally biofsi's DPD against LAMMPS.
# Usage: validation/bench/run.sh BUILD_DIR OUT_DIR [LAMMPS]
#   BUILD_DIR  the CMake build folder (configured with -DBIOFSI_WITH_PALABOS_BENCH=ON
#              for the Palabos rows)
#   OUT_DIR    receives stream.csv, lbm.csv, ratios.csv, dpd.csv, dpd_ratios.csv, ctc.csv, ctc_ratios.csv,
#              machine.txt, *.log,
#              lbm.png/.pdf and the accuracy-cost files of accuracy.sh
#   LAMMPS     optional path to an lmp binary with pair_style dpd
# Environment (optional): BENCH_ONLY (a comma list of lbm, cilium, dpd, ctc, accuracy: only
#   those parts; default all), BENCH_ACCURACY (1; 0 skips the accuracy-cost step, accuracy.sh,
#   whose own knobs it documents), BENCH_SIZE (128), BENCH_SIZE2 (100), PALABOS_RANKS ("1 2"),
#   PALABOS_ARGS, MPIRUN (mpirun), STREAM_STATISTIC (median; "best" = STREAM's own
#   convention, steadier on a busy machine). Thread binding is left to the environment
#   (OMP_PROC_BIND passes through; Open MPI binds ranks to cores by default).
# A missing piece is reported and skipped; a piece that exists but fails is
# reported, the rest still runs, and the script exits 1 at the end.
set -uo pipefail

if [[ $# -lt 2 ]]; then
  echo "usage: $0 BUILD_DIR OUT_DIR [LAMMPS]" >&2
  exit 2
fi
build=$1
out=$2
lammps=${3:-}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bench=$build/validation/bench
size=${BENCH_SIZE:-128}
size2=${BENCH_SIZE2:-100}
palabos_ranks=${PALABOS_RANKS:-1 2}
mpirun_cmd=${MPIRUN:-mpirun}
# Open MPI refuses root without --allow-run-as-root; --oversubscribe lets 2 ranks
# start on a machine whose slots are counted smaller.
mpirun_flags=(--allow-run-as-root --oversubscribe)
bytes_per_update=304  # D3Q19 double, in place: 19 x 8 B read + 19 x 8 B written
design_bandwidth=24   # GB/s, an assumed 2-core-machine bandwidth: used only when stream is missing
failures=()

mkdir -p "$out"
note() { echo "bench: $*"; }
fail() { failures+=("$1"); echo "bench: FAILED: $1${2:+ (see $out/$2)}"; }

# --- the machine, and how busy it is (others may be compiling) -----------------
{
  echo "date: $(date -Is)"
  echo "cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')"
  echo "cores: $(nproc)"
  echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$out/machine.txt"
cat "$out/machine.txt"

rows=$(mktemp)
dpd_rows=$(mktemp)
trap 'rm -f "$rows" "$dpd_rows"' EXIT

# BENCH_ONLY=lbm,cilium,dpd,ctc,accuracy runs only those parts (default: all; the figure
# is drawn with the lbm part).
part() { [[ -z ${BENCH_ONLY:-} || ,$BENCH_ONLY, == *,$1,* ]]; }

# --- 1. memory bandwidth ----------------------------------------------------------
if part lbm; then
  echo "kernel,threads,gbs" > "$out/stream.csv"
  : > "$out/stream.log"
  if [[ -x $bench/biofsi_bench_stream ]]; then
    for t in 1 2; do
      OMP_NUM_THREADS=$t "$bench/biofsi_bench_stream" --threads "$t" \
        --statistic "${STREAM_STATISTIC:-median}" \
        >> "$out/stream.csv" 2>> "$out/stream.log" || fail "biofsi_bench_stream --threads $t" stream.log
    done
  else
    note "biofsi_bench_stream not built ($bench/biofsi_bench_stream): no measured roofline"
  fi
  # The roofline of an in-place (AA pattern) kernel is the in-place update bandwidth:
  # both read every line and write it back, with no write-allocate traffic. (Copy's
  # counted 16 B per element hide a third, write-allocate, 8 B: an AA kernel
  # measured against it could reach 1.5.)
  bandwidth=$(awk -F, '$1 == "update" && $2 == 2 { print $3 }' "$out/stream.csv")
  if [[ -z $bandwidth ]]; then
    bandwidth=$design_bandwidth
    note "no 2-thread in-place bandwidth measured: the roofline uses an assumed ${bandwidth} GB/s"
    bandwidth_source="assumed, not measured"
  else
    bandwidth_source="measured 2-thread in-place update c[i] = 2 c[i] - 2, ${STREAM_STATISTIC:-median} of 10"
  fi

  # --- 2. LBM kernels: biofsi and Palabos ---------------------------------------------
  lbm=$bench/biofsi_bench_lbm
  : > "$out/lbm.log"
  if [[ -x $lbm ]]; then
    for t in 1 2; do
      # No --bandwidth-gbs: biofsi's fractions pair each timed repeat with an in-place
      # update over a lattice-sized buffer in the same process (validation/bench/lbm.cpp).
      OMP_NUM_THREADS=$t "$lbm" --size "$size" --size2 "$size2" --threads "$t" \
        >> "$rows" 2>> "$out/lbm.log" \
        || fail "biofsi_bench_lbm --threads $t" lbm.log
    done
  else
    note "biofsi_bench_lbm not built yet ($lbm): no biofsi rows"
  fi

  palabos=$bench/palabos/biofsi_bench_palabos
  : > "$out/palabos.log"
  if [[ ! -x $palabos ]]; then
    note "biofsi_bench_palabos not built ($palabos; needs -DBIOFSI_WITH_PALABOS_BENCH=ON" \
         "and libplb-dev, libopenmpi-dev): no Palabos rows"
  elif ! command -v "$mpirun_cmd" > /dev/null; then
    note "$mpirun_cmd not found (Debian package openmpi-bin): no Palabos rows"
  else
    for r in $palabos_ranks; do
      # shellcheck disable=SC2086  # PALABOS_ARGS is a list of options
      OMP_NUM_THREADS=1 "$mpirun_cmd" "${mpirun_flags[@]}" -np "$r" "$palabos" \
        --size "$size" --size2 "$size2" ${PALABOS_ARGS:-} >> "$rows" 2>> "$out/palabos.log" \
        || fail "biofsi_bench_palabos on $r ranks" palabos.log
    done
  fi

  # Keep well-formed rows only; fill in the roofline fraction where a row left it empty.
  echo "code,kernel,precision,cells,threads,mlups,roofline_fraction" > "$out/lbm.csv"
  awk -F, -v OFS=, -v bw="$bandwidth" -v bytes="$bytes_per_update" '
    NF == 7 && $6 + 0 > 0 {
      if ($7 == "") $7 = sprintf("%.3f", $6 * 1e6 * bytes / (bw * 1e9))
      print; next }
    NF > 0 { print "bench: ignored malformed row: " $0 > "/dev/stderr" }' "$rows" >> "$out/lbm.csv"
  echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/machine.txt"

  echo
  echo "== LBM kernels, D3Q19 double (MLUPS = million cell updates per second)"
  column -t -s, "$out/lbm.csv" 2>/dev/null || cat "$out/lbm.csv"
  echo
  echo "Performance model: ${bytes_per_update} B per cell update (19 doubles read + 19 written, an"
  echo "in-place scheme; a two-lattice scheme with write-allocate moves 456 B). Roofline"
  echo "= in-place bandwidth / ${bytes_per_update} B = ${bandwidth} GB/s / ${bytes_per_update} B =" \
       "$(awk -v b="$bandwidth" -v n="$bytes_per_update" 'BEGIN { printf "%.1f", b * 1e3 / n }') MLUPS"
  echo "(bandwidth: $bandwidth_source; 16 B per element, read and written back in place like"
  echo " the AA pattern, so no write-allocate on either side; copy and triad in stream.csv"
  echo " follow the STREAM convention and hide their write-allocate). biofsi's rows pair every"
  echo " timed repeat with that update on a lattice-sized buffer in the same process (the median"
  echo " of the ratios: the bandwidth of this shared machine drifts by 20 % between runs; the"
  echo " paired bandwidths are in lbm.log); Palabos's rows use the bandwidth above. Every code's fraction uses the same 304 B of"
  echo " useful data; Palabos's own traffic is larger: its Cell is 168 B (19 doubles, a"
  echo " dynamics pointer, a flag), read and written once per update = 336 B."
  echo "Machine load (others may be compiling): $(tr '\n' ';' < "$out/machine.txt")"
  grep -h '^#' "$out/stream.log" "$out/lbm.log" "$out/palabos.log" 2>/dev/null

  # --- 3. speed-up over Palabos: T OpenMP threads against T MPI ranks, per box size ------
  # The targets (bgk >= 2.5, mrt >= 3) are for T = 2; the T = 1 rows are for reading.
  echo "kernel,cells,threads,biofsi_mlups,palabos_mlups,ratio,target,meets_target" > "$out/ratios.csv"
  awk -F, -v OFS=, '
    NR > 1 { mlups[$1 "," $2 "," $4 "," $5] = $6; config[$4 "," $5] = 1 }
    END {
      target["bgk"] = 2.5; target["mrt"] = 3
      for (c in config) for (k in target) {
        b = mlups["biofsi," k "," c]; p = mlups["palabos," k "," c]
        if (b == "" || p == "") continue
        r = b / p
        split(c, ct, ",")
        meets = ct[2] == 2 ? (r >= target[k] ? "yes" : "no") : "-"
        print k, c, b, p, sprintf("%.2f", r), target[k], meets
      }
    }' "$out/lbm.csv" | sort -t, -k1,1 -k3,3n -k2,2nr >> "$out/ratios.csv"
  echo
  echo "== biofsi (T threads) / Palabos (T MPI ranks); targets at T = 2: bgk >= 2.5, mrt >= 3"
  if [[ $(wc -l < "$out/ratios.csv") -gt 1 ]]; then
    column -t -s, "$out/ratios.csv" 2>/dev/null || cat "$out/ratios.csv"
  else
    note "no ratio: needs both biofsi and Palabos rows at 2 threads/ranks"
  fi
fi

# --- 3b. the coupled cilium step: fluid + IB + filament + reference column ---------------
# Targets: ib_fraction < 0.10 at N = 20, 40, 60; coupled_over_kernel >= 0.8 at N >= 40.
if part cilium; then
  step_bench=$bench/biofsi_bench_cilium_step
  if [[ -x $step_bench ]]; then
    if OMP_NUM_THREADS=1 "$step_bench" > "$out/cilium_step.csv" 2> "$out/cilium_step.log" &&
       OMP_NUM_THREADS=2 "$step_bench" 2>> "$out/cilium_step.log" | tail -n +2 >> "$out/cilium_step.csv"; then
      echo
      echo "== coupled cilium step, chapter-4 baseline, 1 and 2 threads (targets: ib_fraction < 0.10; coupled_over_kernel >= 0.8 at N >= 40)"
      column -t -s, "$out/cilium_step.csv" 2>/dev/null || cat "$out/cilium_step.csv"
    else
      fail "biofsi_bench_cilium_step" cilium_step.log
    fi
  else
    note "biofsi_bench_cilium_step not built ($step_bench): no coupled-step rows"
  fi
fi

# --- 4. DPD: biofsi and, optionally, LAMMPS ------------------------------------------
# biofsi_bench_dpd is expected to take --threads T and print rows
#   biofsi,<particles>,<threads>,<particle_steps_per_s>
if part dpd; then
  echo "code,particles,threads,particle_steps_per_s" > "$out/dpd.csv"
  : > "$out/dpd.log"
  dpd=$build/validation/bench_dpd/biofsi_bench_dpd
  if [[ -x $dpd ]]; then
    for t in 1 2; do
      OMP_NUM_THREADS=$t "$dpd" --threads "$t" > "$dpd_rows" 2>> "$out/dpd.log" \
        || fail "biofsi_bench_dpd --threads $t" dpd.log
      grep -v '^code,' "$dpd_rows" >> "$out/dpd.csv"
    done
  else
    note "biofsi_bench_dpd not built ($dpd): no biofsi DPD rows"
  fi

  # The same system as biofsi_bench_dpd: 81000 particles at density 3 in a periodic
  # 30^3 box, a = 25, gamma = 4.5, kBT = 1, r_c = 1, dt = 0.01 (Groot & Warren).
  write_lammps_input() {
    cat > "$1" <<'EOF'
units           lj
atom_style      atomic
comm_modify     vel yes
region          box block 0 30 0 30 0 30
create_box      1 box
create_atoms    1 random 81000 87287 box
mass            1 1.0
pair_style      dpd 1.0 1.0 34387
pair_coeff      * * 25.0 4.5 1.0
neighbor        0.3 bin
neigh_modify    every 1 delay 0 check yes
velocity        all create 1.0 4928459 loop geom
fix             integrate all nve
timestep        0.01
thermo          500
run             100
run             500
EOF
  }

  if [[ -z $lammps ]]; then
    note "LAMMPS was not given (make bench LAMMPS=/path/to/lmp): no LAMMPS DPD rows"
  elif [[ ! -x $lammps ]] && ! command -v "$lammps" > /dev/null; then
    note "LAMMPS binary '$lammps' not found: no LAMMPS DPD rows"
  elif ! "$lammps" -h 2>/dev/null | sed -n '/Pair styles:/,/Bond styles:/p' | grep -qw dpd; then
    note "LAMMPS '$lammps' has no pair_style dpd (package DPD-BASIC): no LAMMPS DPD rows"
  else
    input=$out/lammps_dpd.in
    write_lammps_input "$input"
    # LAMMPS_REPEATS runs per rank count (default 3), their median, as biofsi's rows are the
    # median of its repeats: two single runs on 2 ranks (`make bench LAMMPS=... LAMMPS_REPEATS=1`,
    # twice, on the 2-core machine) gave 1.83e6 and 2.35e6 particle steps/s.
    for r in 1 2; do
      log=$out/lammps_dpd_np$r.log
      : > "$log"
      for ((k = 0; k < ${LAMMPS_REPEATS:-3}; ++k)); do
        OMP_NUM_THREADS=1 "$mpirun_cmd" "${mpirun_flags[@]}" -np "$r" "$lammps" -in "$input" \
          -log none >> "$log" 2>&1 || { fail "LAMMPS DPD on $r ranks" "$(basename "$log")"; break; }
      done
      # Each run's last "Loop time of X on R procs for S steps with N atoms" = its timed run.
      awk -v OFS=, '
        /^Loop time of/ { t = $4; s = $9; n = $12 }
        /^Total wall time/ && t > 0 { print n, n * s / t; t = 0 }' "$log" | sort -t, -k2,2g |
        awk -F, -v r="$r" -v OFS=, '{ n = $1; rate[NR] = $2 }
          END {
            if (NR == 0) exit
            m = NR % 2 ? rate[(NR + 1) / 2] : (rate[NR / 2] + rate[NR / 2 + 1]) / 2
            print "lammps", n, r, sprintf("%.4g", m)
          }' >> "$out/dpd.csv"
    done
  fi
  if [[ $(wc -l < "$out/dpd.csv") -gt 1 ]]; then
    echo
    echo "== DPD, 81000 particles (particle steps per second)"
    column -t -s, "$out/dpd.csv" 2>/dev/null || cat "$out/dpd.csv"
  fi
  # biofsi on T threads against LAMMPS on T MPI ranks, from the same run. Targets: the ratio
  # >= 2.5 at T = 1 and >= 2 at T = 2, and biofsi >= 3.0e6 particle steps/s at T = 2.
  echo "threads,biofsi,lammps,ratio,ratio_target,rate_target,meets_target" > "$out/dpd_ratios.csv"
  awk -F, -v OFS=, '
    NR > 1 { rate[$1 "," $3] = $4; threads[$3] = 1 }
    END {
      for (t in threads) {
        b = rate["biofsi," t]; l = rate["lammps," t]
        if (b == "") continue
        r = l == "" ? "" : b / l
        ratio_target = t == 1 ? 2.5 : (t == 2 ? 2.0 : "")
        rate_target = t == 2 ? 3.0e6 : ""
        meets = (ratio_target == "" || (r != "" && r >= ratio_target)) && (rate_target == "" || b >= rate_target)
        print t, b, (l == "" ? "-" : l), (r == "" ? "-" : sprintf("%.2f", r)), (ratio_target == "" ? "-" : ratio_target),
              (rate_target == "" ? "-" : "3.0e6"), (r == "" && ratio_target != "" ? "no LAMMPS" : (meets ? "yes" : "no"))
      }
    }' "$out/dpd.csv" | sort -t, -k1,1n >> "$out/dpd_ratios.csv"
  if [[ $(wc -l < "$out/dpd_ratios.csv") -gt 1 ]]; then
    echo
    echo "== DPD: biofsi (T threads) / LAMMPS (T MPI ranks); targets: ratio >= 2.5 at T = 1, >= 2 at T = 2;" \
         "biofsi >= 3.0e6 at T = 2"
    column -t -s, "$out/dpd_ratios.csv" 2>/dev/null || cat "$out/dpd_ratios.csv"
  fi
fi

# --- 4b. the chapter 6 step: the whole CtcSystem step at the quick profile's size, and the
# fluid alone with as many particles (validation/bench/ctc_step.cpp: wall and CPU time per
# step, medians of 3 x 10 steps)
if part ctc; then
  echo "case,threads,particles,ms_per_step,cpu_ms_per_step,particle_steps_per_s" > "$out/ctc.csv"
  : > "$out/ctc.log"
  ctc=$bench/biofsi_bench_ctc_step
  if [[ -x $ctc ]]; then
    for t in 1 2; do
      OMP_NUM_THREADS=$t "$ctc" 10 3 2>> "$out/ctc.log" | grep -v '^case,' >> "$out/ctc.csv" \
        || fail "biofsi_bench_ctc_step (threads $t)" ctc.log
    done
    column -t -s, "$out/ctc.csv" 2>/dev/null || cat "$out/ctc.csv"
    # The whole step against the fluid alone with as many particles (target: <= 1.5), by wall
    # and by CPU time (the steadier one on a shared machine).
    echo "threads,full_ms,fluid_only_ms,ratio,cpu_ratio,target,meets_target" > "$out/ctc_ratios.csv"
    awk -F, -v OFS=, '
      NR > 1 { ms[$1 "," $2] = $4; cpu[$1 "," $2] = $5; threads[$2] = 1 }
      END {
        for (t in threads) {
          f = ms["curved_f30_quick," t]; o = ms["fluid_only_same_n," t]
          if (f == "" || o == "") continue
          r = f / o
          print t, f, o, sprintf("%.2f", r), sprintf("%.2f", cpu["curved_f30_quick," t] / cpu["fluid_only_same_n," t]),
                1.5, (r <= 1.5 ? "yes" : "no")
        }
      }' "$out/ctc.csv" | sort -t, -k1,1n >> "$out/ctc_ratios.csv"
    echo
    echo "== chapter 6 step / fluid-only step of the same particle count; target <= 1.5"
    column -t -s, "$out/ctc_ratios.csv" 2>/dev/null || cat "$out/ctc_ratios.csv"
  else
    note "biofsi_bench_ctc_step not built ($ctc): no chapter 6 step rows"
  fi
fi

# --- 5. accuracy against cost, biofsi and Palabos (accuracy.sh; BENCH_ACCURACY=0 skips it) ---
# Its ratios go to accuracy_ratios.csv: ratios.csv above is the kernel table.
if [[ ${BENCH_ACCURACY:-1} == 1 ]] && part accuracy; then
  bash "$here/accuracy.sh" "$build" "$out" || fail "accuracy.sh" accuracy.log
fi

# --- 6. figure -----------------------------------------------------------------------
if part lbm; then
  if /usr/bin/python3 "$root/paper-figures/bench.py" "$out"; then
    note "figure: $out/lbm.png, $out/lbm.pdf"
  else
    fail "paper-figures/bench.py"
  fi
fi

if [[ ${#failures[@]} -gt 0 ]]; then
  echo
  echo "bench: ${#failures[@]} piece(s) failed: ${failures[*]}"
  exit 1
fi
