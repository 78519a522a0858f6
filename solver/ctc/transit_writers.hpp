#pragma once
// What a transit writes (the files of ctc/transit.hpp): series.csv, leaks.csv and the
// membrane snapshots as the samples come, bond_events.csv after every step with events, and
// bond_histogram.csv and summary.csv at the end.
#include <filesystem>
#include <map>

#include "ctc/system.hpp"
#include "ctc/transit.hpp"
#include "ctc/transit_samplers.hpp"
#include "io/csv_writer.hpp"
#include "io/vtk.hpp"

namespace biofsi::ctc {

// membrane.pvd and membrane_NNNN.vtp: the vertices with their velocity, receptors, bonds and
// wall distance.
class SnapshotWriter {
public:
  SnapshotWriter(const std::filesystem::path& directory, const CtcSystem& system);
  void write(const CtcSystem& system);

private:
  std::filesystem::path directory_;
  io::PvdCollection pvd_;
  io::PolyData mesh_;
  int count_ = 0;
};

class TransitWriters {
public:
  TransitWriters(const std::filesystem::path& directory, const CtcSystem& system);

  // A sample: up to 50 of its leaks (where and how, for diagnosis), then its series row.
  void write_sample(const CellSample& s);
  // The bonds formed and broken in the last step.
  void write_bond_events();
  void write_snapshot() { snapshots_.write(system_); }

private:
  const CtcSystem& system_;
  io::CsvWriter series_, events_, leaks_;
  SnapshotWriter snapshots_;
};

void write_bond_histogram(const std::filesystem::path& file, const std::map<int, long>& steps_with, long steps);
void write_summary(const std::filesystem::path& file, const TransitSummary& out);

}  // namespace biofsi::ctc
