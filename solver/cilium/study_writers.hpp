#pragma once
// What a study writes (the files of cilium/study.hpp) apart from its checkpoint
// (study_checkpoint.hpp): series.csv and the VTK fields as the samples come, profiles.csv,
// osi.csv and summary.csv from the recorded cycle at the end.
#include <filesystem>
#include <map>
#include <string>

#include "cilium/field_snapshots.hpp"
#include "cilium/study_samplers.hpp"
#include "io/csv_writer.hpp"

namespace biofsi::cilium {

// series.csv (a row a sample) and fields/ (the flow and cilium at fields_per_period phases).
class SampleWriters {
public:
  // resume: series.csv keeps its rows (truncate_series has cut them to the checkpoint's cycles).
  SampleWriters(const std::filesystem::path& out, const StudyChannels& channels, int samples_per_period,
                int fields_per_period, bool resume);

  void start_cycle();
  void write(int cycle, int k, const StudySample& s);

private:
  const StudyChannels& channels_;
  int samples_per_period_;
  io::CsvWriter series_;
  FieldSnapshots fields_;
};

// profiles.csv: the cilium's shape at the recorded cycle's profile phases, relative to its base, over L.
void write_profiles(const std::filesystem::path& file, const Cycle& c, double L);
// osi.csv: OSI and the mean wall shear stress of every bottom-wall node over the recorded cycle.
void write_osi(const std::filesystem::path& file, const Cycle& c, int nx, int ny, double stress_scale);
// summary.csv: quantity,value rows in the order of the names.
void write_summary(const std::filesystem::path& file, const std::map<std::string, double>& values);

}  // namespace biofsi::cilium
