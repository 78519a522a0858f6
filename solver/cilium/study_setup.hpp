#pragma once
// The start of a study (cilium/study.hpp): where it begins: from rest, from
// its own checkpoint (StudyControl::resume) or from another run's (StudyControl::warm_start).
#include <filesystem>

#include "cilium/study.hpp"
#include "cilium/study_channels.hpp"
#include "cilium/study_checkpoint.hpp"

namespace biofsi::cilium {

// Brings the channels to where the run begins and returns that point (zero from rest or a
// warm start). A resume loads out/checkpoint/ and cuts series.csv to its cycles' whole rows
// (the command has refused a checkpoint with nothing left to run: study_end).
StudyProgress begin_study(const PhysicalParameters& physical, const StudyControl& control, StudyChannels& channels,
                          const std::filesystem::path& out);

}  // namespace biofsi::cilium
