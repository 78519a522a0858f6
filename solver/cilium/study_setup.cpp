#include "cilium/study_setup.hpp"

#include <stdexcept>
#include <string>

#include "cilium/warm_start.hpp"

namespace biofsi::cilium {

namespace {

// The warm start of both channels from `from` (StudyControl::warm_start). A source run
// made before the reference became a column holds a full-box reference: either is read.
void start_warm(const PhysicalParameters& physical, const StudyControl::WarmStart& from, StudyChannels& channels) {
  {
    CiliumChannel source(physical, from.resolution);
    source.load(from.checkpoint / "cilium");
    warm_start(source, channels.channel);
  }
  if (!channels.reference || !std::filesystem::exists(from.checkpoint / "reference.fluid")) return;
  for (const Footprint footprint : {Footprint::column, Footprint::full_box}) {
    CiliumChannel source(StudyChannels::without_cilium(physical), from.resolution, footprint);
    try {
      source.load(from.checkpoint / "reference");
    } catch (const std::runtime_error&) {
      continue;  // the other footprint
    }
    warm_start(source, *channels.reference);
    return;
  }
  throw std::runtime_error("warm start: " + (from.checkpoint / "reference.fluid").string() +
                           " is neither a reference column nor a full box of that run");
}

}  // namespace

StudyProgress begin_study(const PhysicalParameters& physical, const StudyControl& control, StudyChannels& channels,
                          const std::filesystem::path& out) {
  std::filesystem::create_directories(out / "checkpoint");
  if (control.resume) {
    StudyProgress resumed = load_checkpoint(out / "checkpoint", channels);
    if (resumed.periods >= control.max_periods)
      throw std::runtime_error("resume: the checkpoint is already at run.max_periods = " +
                               std::to_string(control.max_periods) + "; nothing left to run");
    truncate_series(out / "series.csv", resumed.periods);
    return resumed;
  }
  if (control.warm_start) start_warm(physical, *control.warm_start, channels);
  return {};
}

}  // namespace biofsi::cilium
