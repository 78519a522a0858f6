#pragma once
// One case of the chapter-4/5 studies: the cilium channel and, beside it, the
// same channel without the cilium (the WSS/OSI reference: one 1 x 1 x nz
// column, which carries that x-y homogeneous flow whole), run cycle by cycle
// until the flapping is periodic: the tip-deflection trajectory of a cycle
// differs from the previous one by less than `periodic_tolerance` of its
// amplitude (or `max_periods` is reached; the summary says which). The last
// cycle is the recorded one. Files written into `out`:
//   series.csv    every sample of every cycle (drive, cilium measures, WSS)
//   profiles.csv  cilium snapshots of the recorded cycle (Fig. 4.2, 4.3)
//   osi.csv       OSI (eq. 105) and mean WSS on the bottom wall over it (Fig. 4.12)
//   summary.csv   quantity,value: ranges, means, phase lags, WSS decrease, ...
//   fields/       flow (velocity, vorticity, Q) and cilium VTK snapshots of the recorded
//                 cycle at fields_per_period phases (Fig. 4.7-4.9; cilium/field_snapshots.hpp)
//   checkpoint/   the state after the last whole cycle (see StudyControl::resume)
// run_study wires its parts: study_setup.hpp (the start: rest, resume, warm start),
// study_loop.hpp (the cycles and the CyclePolicy that ends them and checkpoints),
// study_samplers.hpp (what is measured), study_writers.hpp and study_checkpoint.hpp (what is
// written), study_summary.hpp (the numbers of summary.csv).
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "cilium/parameters.hpp"

namespace biofsi::cilium {

struct StudyControl {
  int min_periods = 2, max_periods = 8;
  double periodic_tolerance = 0.01;  // of the tip-deflection amplitude
  int samples_per_period = 100;      // even (the stroke symmetry pairs t and t + T/2)
  int profiles_per_period = 10;
  int fields_per_period = 4;  // VTK flow snapshots per cycle (0: none); divides samples_per_period
  bool reference = true;      // run the no-cilium channel beside it
  bool progress = true;       // a progress line on stderr (redrawn on a terminal, a line a minute in a log)
  // Every cycle ends with a checkpoint in out/checkpoint/ (both channels, the
  // cycle count, the last cycle's tip trajectory). resume = true continues
  // from it: series.csv keeps the rows of the checkpointed cycles and the run
  // goes on bit for bit as if never interrupted (with a larger max_periods it
  // extends a finished run).
  bool resume = false;
  // A warm start (cilium/warm_start.hpp) from another run of the same case: its
  // resolution and its checkpoint folder (the state after its last whole cycle). The
  // run then starts at step 0, drive phase 0, from that state resampled onto this
  // resolution instead of from rest. Ignored on a resume (the checkpoint has the state).
  struct WarmStart {
    Resolution resolution;
    std::filesystem::path checkpoint;
  };
  std::optional<WarmStart> warm_start;
  void validate() const;
};

struct StudyResult {
  std::map<std::string, double> values;  // as in summary.csv
  int periods = 0;
  bool periodic = false;
  double seconds = 0;
};

StudyResult run_study(const PhysicalParameters& physical, const Resolution& resolution, const StudyControl& control,
                      const std::filesystem::path& out);

}  // namespace biofsi::cilium
