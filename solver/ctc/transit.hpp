#pragma once
// One chapter-6 case run to the end of the CTC's transit (one period, run.transit_fraction),
// writing into `directory`:
//   series.csv       every run.sample_interval: time, centre (thesis frame), velocity and its
//                    magnitude, travelled distance, height, bond count, area, volume and
//                    their ratios to the reference, plasma/cytoplasm leaks (Fig. 6.3-6.7)
//   bond_events.csv  every bond formed or broken: time, receptor, ligand, ligand position
//                    and centreline arclength (the formation sites, hotspots, Fig. 6.6/6.7)
//   leaks.csv        particles found on the wrong side of the membrane at a sample (up to 50
//                    per sample): position, type, distances from the membrane and the wall
//   bond_histogram.csv  fraction of the steps spent with each bond number (Fig. 6.4b/6.6d)
//   summary.csv      the numbers chapter 6 quotes for this case (one row, see TransitSummary)
//   membrane.pvd + membrane_NNNN.vtp   membrane snapshots for ParaView (Fig. 6.2)
//   checkpoint/ctc_state.bin  the state every run.checkpoint_every steps and when a signal
//                    stops the run, for `biofsi ctc --resume` (transit_checkpoint.hpp); at the
//                    end, a header saying the run ended
// A run begun from a checkpoint (TransitStart::resumed) continues the tables cut back to it and
// writes what the uninterrupted run would have, bit for bit (but the wall time, `seconds`).
// A progress line with the ETA goes to stderr when it is a terminal. A run that goes
// unstable (a spring beyond its maximum length, a non-finite position, a watchdog of
// transit_watchdog.hpp: a particle too fast for the step, a leak) throws
// std::runtime_error naming the time, the cause and the parameters involved; what was
// written up to then stays.
// run_transit wires its parts: transit_loop.hpp (the steps and the StepPolicy that may stop
// them), transit_samplers.hpp (what is measured), transit_writers.hpp (what is written).
#include <cstdint>
#include <filesystem>

#include "ctc/parameters.hpp"

namespace biofsi::ctc {

struct TransitSummary {
  bool finished = false;    // the transit length was reached before run.max_time
  double transit_time = 0;  // time of the transit (or run.max_time)
  double mean_speed = 0;    // transit length / transit time
  double mean_bonds = 0;    // time average of the bond number
  int max_bonds = 0;
  long bonds_formed = 0;           // formation events
  int formation_sites = 0;         // separate stretches of the centreline where bonds formed
  double hotspot_arclength = NAN;  // centreline arclength of the 2-um bin with most formations
  double max_area_expansion = 0;   // max (A - A0)/A0
  double min_volume_ratio = 1;     // min V/V0
  int max_leaks = 0;
  double max_height = 0;        // max centre height z above O
  double max_axis_offset = 0;   // max distance of the centre from the centreline
  double max_contact_area = 0;  // max membrane area within d_on of the wall
  // Fluid particles' membrane bounces, rides after max_contacts, rides when squeezed
  // against the wall (CtcSystem::membrane_contacts and the two after it).
  long membrane_contacts = 0, pinned = 0, squeezed = 0;
  double seconds = 0;        // wall time (of this invocation, when resumed)
  double mean_substeps = 0;  // membrane sub-steps per DPD step (adaptive: CellParameters)
  int max_substeps = 0;
  long steps = 0;
  std::size_t particles = 0;
};

struct TransitStart;  // transit_loop.hpp

// `fingerprint`: of the case, written into the checkpoints (transit_checkpoint.hpp).
TransitSummary run_transit(TransitStart& start, const std::filesystem::path& directory, std::uint64_t fingerprint);

}  // namespace biofsi::ctc
