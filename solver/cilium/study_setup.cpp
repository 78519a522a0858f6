#include "cilium/study_setup.hpp"

#include <stdexcept>
#include <string>

#include "cilium/warm_start.hpp"
#include "io/checkpoint_file.hpp"

namespace biofsi::cilium {

namespace {

// The warm start of both channels from `from` (StudyControl::warm_start): the source run's
// checkpoint, verified whole before either channel reads it.
void start_warm(const PhysicalParameters& physical, const StudyControl::WarmStart& from, StudyChannels& channels) {
  const io::CheckpointReader reader(checkpoint_file(from.checkpoint));
  reader.require_kind(checkpoint_kind(lattice_setup(physical, from.resolution), reader.has("reference.fluid")));
  {
    CiliumChannel source(physical, from.resolution);
    source.load(reader, "cilium");
    warm_start(source, channels.channel);
  }
  if (!channels.reference || !reader.has("reference.fluid")) return;
  CiliumChannel source(StudyChannels::without_cilium(physical), from.resolution, Footprint::column);
  source.load(reader, "reference");
  warm_start(source, *channels.reference);
}

}  // namespace

StudyProgress begin_study(const PhysicalParameters& physical, const StudyControl& control, StudyChannels& channels,
                          const std::filesystem::path& out) {
  std::filesystem::create_directories(out / "checkpoint");
  if (control.resume) {
    StudyProgress resumed = load_checkpoint(out / "checkpoint", channels);
    if (resumed.periods >= control.max_periods)  // the command says "nothing left to run" before
      throw std::logic_error("resume: the checkpoint is already at run.max_periods = " +
                             std::to_string(control.max_periods) + "; nothing left to run");
    truncate_series(out / "series.csv", resumed.periods);
    return resumed;
  }
  if (control.warm_start) start_warm(physical, *control.warm_start, channels);
  return {};
}

}  // namespace biofsi::cilium
