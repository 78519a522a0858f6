#pragma once
// What a transit writes (the files of ctc/transit.hpp): series.csv, leaks.csv and the
// membrane snapshots as the samples come, bond_events.csv after every step with events, and
// bond_histogram.csv and summary.csv at the end.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>

#include "ctc/system.hpp"
#include "ctc/transit.hpp"
#include "ctc/transit_samplers.hpp"
#include "io/csv_writer.hpp"
#include "io/vtk.hpp"

namespace biofsi::ctc {

// How far the writers have got: the bytes of each table as the samples come (a checkpoint
// records them; a resume cuts the tables back to them, dropping the rows written after the
// checkpoint and any partial last line) and the membrane snapshots written.
struct WrittenSoFar {
  static constexpr std::array<const char*, 3> tables{"series.csv", "bond_events.csv", "leaks.csv"};
  std::array<std::uint64_t, tables.size()> table_bytes{};
  std::uint64_t snapshots = 0;
};

// Throws std::runtime_error naming the file when a table of `directory` is shorter than
// `written` counts or membrane.pvd lists fewer snapshots: those outputs are not the checkpoint's.
void check_cut_back(const std::filesystem::path& directory, const WrittenSoFar& written);
// Cuts the tables of `directory` back to `written` (after check_cut_back).
void cut_back(const std::filesystem::path& directory, const WrittenSoFar& written);

// membrane.pvd and membrane_NNNN.vtp: the vertices with their velocity, receptors, bonds and
// wall distance.
class SnapshotWriter {
public:
  // `written` snapshots of a resumed run are kept (membrane.pvd lists them); the next is numbered after them.
  SnapshotWriter(const std::filesystem::path& directory, const CtcSystem& system, std::uint64_t written = 0);
  void write(const CtcSystem& system);
  std::uint64_t written() const { return count_; }

private:
  std::filesystem::path directory_;
  io::PvdCollection pvd_;
  io::PolyData mesh_;
  std::uint64_t count_ = 0;
};

class TransitWriters {
public:
  // `resumed`: the tables, cut back to it (cut_back), are continued, and its snapshots kept.
  TransitWriters(const std::filesystem::path& directory, const CtcSystem& system,
                 const std::optional<WrittenSoFar>& resumed = std::nullopt);

  // A sample: up to 50 of its leaks (where and how, for diagnosis), then its series row.
  void write_sample(const CellSample& s);
  // The bonds formed and broken in the last step.
  void write_bond_events();
  void write_snapshot() { snapshots_.write(system_); }
  WrittenSoFar written() const;

private:
  const CtcSystem& system_;
  io::CsvWriter series_, events_, leaks_;
  SnapshotWriter snapshots_;
};

void write_bond_histogram(const std::filesystem::path& file, const std::map<int, long>& steps_with, long steps);
void write_summary(const std::filesystem::path& file, const TransitSummary& out);

}  // namespace biofsi::ctc
