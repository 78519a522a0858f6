#pragma once
// The numbers of summary.csv (cilium/study.hpp): what chapter 4 quotes of the recorded cycle
// (ranges, means, phase lags, stroke symmetry, WSS decrease, OSI) and how the run went.
#include <map>
#include <string>
#include <vector>

#include "cilium/study.hpp"
#include "cilium/study_channels.hpp"
#include "cilium/study_samplers.hpp"

namespace biofsi::cilium {

// max |a - b| / max |b| of two cycles' tip trajectories: the periodicity test's measure.
double cycle_change(const std::vector<double>& a, const std::vector<double>& b);

// The recorded cycle's measures, by name (with_reference: the reference's WSS and the decrease).
std::map<std::string, double> cycle_values(const Cycle& c, bool with_reference);

// The run's own numbers: the discretisation, the warm start, the filament's sub-steps and
// the IB share of the time (the wall time is added when the run ends).
void add_run_values(std::map<std::string, double>& v, const StudyChannels& channels, const Resolution& resolution,
                    const StudyControl& control);

}  // namespace biofsi::cilium
