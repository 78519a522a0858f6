#pragma once
// The disk-space pre-flight of `biofsi run`, `biofsi cilium` and `biofsi ctc`: a conservative estimate of
// what the run will write, against the free space where it writes, checked before the run
// folder exists or changes (a run that fills the disk at its last field loses hours).
#include <filesystem>
#include <string>

#include "app/cilium_scene.hpp"
#include "app/fluid_case.hpp"
#include "cilium/parameters.hpp"
#include "ctc/parameters.hpp"
#include "io/scene.hpp"

namespace biofsi::app {

// Bytes a fluid run writes at most: its fields (a binary .vti of the moments per field time)
// and its CSV rows.
double fluid_output_bytes(const FluidCase& c);
// Bytes a cilium run writes at most: series.csv over max_periods cycles, the recorded cycle's
// fields and the checkpoint twice (the new file beside the old one until the rename).
double cilium_output_bytes(const CiliumCase& c, const cilium::LatticeSetup& s);

// Bytes a ctc transit writes at most: its series and bond-event rows up to run.max_time and
// a membrane snapshot per snapshot interval.
double ctc_output_bytes(const ctc::CtcParameters& p);

// Refuses (io::SceneError naming `key`, exit 2) output of `bytes` that does not fit in the
// free space of `folder` (its nearest existing parent when it does not exist yet).
void check_disk_space(const io::Scene& scene, const std::string& key, const std::filesystem::path& folder,
                      double bytes);

}  // namespace biofsi::app
