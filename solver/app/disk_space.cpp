#include "app/disk_space.hpp"

#include <cmath>

#include <fmt/format.h>

namespace biofsi::app {
namespace {

// Upper bounds per item: a field stores up to 8 doubles a cell (velocity, vorticity, density,
// Q), a CSV row up to 16 numbers of 16 characters.
constexpr double field_bytes_per_cell = 8 * sizeof(double);
constexpr double csv_row_bytes = 16 * 16;

std::filesystem::path existing_parent(std::filesystem::path folder) {
  folder = std::filesystem::absolute(folder);
  while (!std::filesystem::exists(folder) && folder.has_parent_path() && folder != folder.parent_path())
    folder = folder.parent_path();
  return folder;
}

std::string bytes_text(double bytes) {
  constexpr const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int k = 0;
  for (; bytes >= 1000 && k < 6; ++k) bytes /= 1000;
  return fmt::format("{:.3g} {}", bytes, units[k]);
}

}  // namespace

double fluid_output_bytes(const FluidCase& c) {
  const double fields = c.output.vtk_every > 0 ? double(c.run.steps / c.output.vtk_every) + 2 : 1;
  const double rows = c.output.every > 0 ? double(c.run.steps / c.output.every) + 1 : 1;
  return fields * double(c.cells()) * field_bytes_per_cell + rows * csv_row_bytes * double(1 + c.output.probes.size());
}

double cilium_output_bytes(const CiliumCase& c, const cilium::LatticeSetup& s) {
  const auto& k = c.control;
  const double cells = double(s.extent.cells()), column = c.control.reference ? double(s.extent.nz) : 0;
  const double series = double(k.max_periods) * k.samples_per_period * csv_row_bytes;
  const double fields = double(k.fields_per_period) * cells * field_bytes_per_cell;
  const double checkpoint = fluid_memory_bytes(s.extent) * (1 + column / cells);
  return series + fields + 2 * checkpoint;
}

double ctc_output_bytes(const ctc::CtcParameters& p) {
  const double rows = p.run.max_time / p.run.sample_interval + 1;
  const double snapshots = p.run.snapshot_interval > 0 ? p.run.max_time / p.run.snapshot_interval + 1 : 0;
  const double vertices = 10 * std::pow(4.0, p.cell.mesh_level) + 2;  // the icosphere's
  // A series row and a few bond events per sample; a snapshot's vertex with its triangles.
  return rows * 2 * csv_row_bytes + snapshots * vertices * 4 * csv_row_bytes;
}

void check_disk_space(const io::Scene& scene, const std::string& key, const std::filesystem::path& folder,
                      double bytes) {
  const auto where = existing_parent(folder);
  std::error_code error;
  const auto space = std::filesystem::space(where, error);
  // A file system that does not say (an error, or no capacity: /proc) has nothing to check
  // against; creating the run folder then says what is wrong with it.
  if (error || space.capacity == 0) return;
  if (bytes > double(space.available))
    scene.fail(key, "plans about " + bytes_text(bytes) + " of output, more than the " +
                        bytes_text(double(space.available)) + " free in " + where.string() +
                        " (lower it, write fewer fields, or use --results on a larger disk)");
}

}  // namespace biofsi::app
