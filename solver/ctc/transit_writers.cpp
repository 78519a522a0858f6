#include "ctc/transit_writers.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace biofsi::ctc {

namespace {

const std::filesystem::path pvd_name = "membrane.pvd";

io::PvdCollection snapshot_collection(const std::filesystem::path& directory, std::uint64_t written) {
  return written ? io::PvdCollection::reopen(directory / pvd_name, written) : io::PvdCollection(directory / pvd_name);
}

io::CsvMode mode(const std::optional<WrittenSoFar>& resumed) {
  return resumed ? io::CsvMode::append : io::CsvMode::truncate;
}

}  // namespace

void check_cut_back(const std::filesystem::path& directory, const WrittenSoFar& written) {
  for (std::size_t k = 0; k < written.tables.size(); ++k) {
    const std::filesystem::path file = directory / written.tables[k];
    std::error_code error;
    const std::uintmax_t bytes = std::filesystem::file_size(file, error);
    if (error || bytes < written.table_bytes[k])
      throw std::runtime_error(file.string() + " holds " + (error ? "nothing" : std::to_string(bytes) + " bytes") +
                               ", the checkpoint counted " + std::to_string(written.table_bytes[k]));
  }
  if (written.snapshots) snapshot_collection(directory, written.snapshots);
}

void cut_back(const std::filesystem::path& directory, const WrittenSoFar& written) {
  for (std::size_t k = 0; k < written.tables.size(); ++k)
    std::filesystem::resize_file(directory / written.tables[k], written.table_bytes[k]);
}

SnapshotWriter::SnapshotWriter(const std::filesystem::path& directory, const CtcSystem& system, std::uint64_t written)
    : directory_(directory), pvd_(snapshot_collection(directory, written)), count_(written) {
  for (const auto& t : system.membrane().mesh().triangles()) mesh_.triangles.push_back({t[0], t[1], t[2]});
}

void SnapshotWriter::write(const CtcSystem& system) {
  const Eigen::Matrix3Xd x = system.vertex_positions(), v = system.vertex_velocities();
  mesh_.points.resize(x.cols());
  for (Eigen::Index k = 0; k < x.cols(); ++k) mesh_.points[k] = {x(0, k), x(1, k), x(2, k)};
  std::vector<double> velocity(v.data(), v.data() + v.size());
  const Eigen::VectorXd d = system.vertex_wall_distances();
  const std::vector<double> wall_distance(d.data(), d.data() + d.size());
  std::vector<double> receptor(x.cols(), 0.0), bonded(x.cols(), 0.0);
  for (std::size_t r = 0; r < system.receptor_vertices().size(); ++r) {
    receptor[system.receptor_vertices()[r]] = 1.0;
    if (system.adhesion() && system.bonds().ligand_of(static_cast<int>(r)) >= 0)
      bonded[system.receptor_vertices()[r]] = 1.0;
  }
  const std::string name = fmt::format("membrane_{:04}.vtp", count_++);
  io::write_vtp(directory_ / name, mesh_,
                {io::PointArray::interleaved_vector("velocity", velocity), io::PointArray::scalar("receptor", receptor),
                 io::PointArray::scalar("bonded", bonded), io::PointArray::scalar("wall_distance", wall_distance)});
  pvd_.add(system.time(), directory_ / name);
}

TransitWriters::TransitWriters(const std::filesystem::path& directory, const CtcSystem& system,
                               const std::optional<WrittenSoFar>& resumed)
    : system_(system), series_(directory / WrittenSoFar::tables[0],
                               {"time",
                                "x",
                                "y",
                                "z",
                                "vx",
                                "vy",
                                "vz",
                                "speed",
                                "travelled",
                                "axis_offset",
                                "bonds",
                                "area",
                                "volume",
                                "area_ratio",
                                "volume_ratio",
                                "leaks",
                                "substeps",
                                "contact_area",
                                "receptors_in_reach",
                                "min_wall_distance"},
                               {}, mode(resumed)),
      events_(directory / WrittenSoFar::tables[1],
              {"time", "formed", "receptor", "ligand", "ligand_x", "ligand_y", "ligand_z", "ligand_arclength"}, {},
              mode(resumed)),
      leaks_(directory / WrittenSoFar::tables[2], {"time", "x", "y", "z", "type", "membrane_distance", "wall_distance"},
             {}, mode(resumed)),
      snapshots_(directory, system, resumed ? resumed->snapshots : 0) {}

// The writers flush every row, so the files' sizes are what they wrote.
WrittenSoFar TransitWriters::written() const {
  WrittenSoFar w;
  std::size_t k = 0;
  for (const io::CsvWriter* table : {&series_, &events_, &leaks_})
    w.table_bytes[k++] = std::filesystem::file_size(table->file());
  w.snapshots = snapshots_.written();
  return w;
}

void TransitWriters::write_sample(const CellSample& s) {
  const double t = system_.time();
  for (std::size_t k = 0; k < std::min<std::size_t>(s.leaked.size(), 50); ++k) {
    const auto& l = s.leaked[k];
    leaks_.row(
        {t, l.position.x(), l.position.y(), l.position.z(), double(l.type), l.membrane_distance, l.wall_distance});
  }
  const CellState& c = s.cell;
  series_.row({t,
               c.centre.x(),
               c.centre.y(),
               c.centre.z(),
               c.velocity.x(),
               c.velocity.y(),
               c.velocity.z(),
               c.velocity.norm(),
               c.travelled,
               s.axis_offset,
               double(s.bonds),
               c.area,
               c.volume,
               s.area_ratio,
               s.volume_ratio,
               double(s.leaked.size()),
               double(s.interval_substeps),
               s.contact.area,
               double(s.contact.free_receptors),
               s.contact.min_distance});
}

void TransitWriters::write_bond_events() {
  if (!system_.adhesion()) return;
  const double t = system_.time();
  for (const auto& bond : system_.last_events().formed) {
    const Vec3 l = system_.ligand_position(bond.ligand);
    events_.row({t, 1.0, double(bond.receptor), double(bond.ligand), l.x(), l.y(), l.z(),
                 system_.ligand_arclength(bond.ligand)});
  }
  for (const auto& r : system_.last_events().ruptured) {
    const Vec3 l = system_.ligand_position(r.bond.ligand);
    events_.row({t, 0.0, double(r.bond.receptor), double(r.bond.ligand), l.x(), l.y(), l.z(),
                 system_.ligand_arclength(r.bond.ligand)});
  }
}

void write_bond_histogram(const std::filesystem::path& file, const std::map<int, long>& steps_with, long steps) {
  io::CsvWriter histogram(file, {"bonds", "fraction"});
  for (const auto& [bonds, n] : steps_with) histogram.row({double(bonds), double(n) / double(steps)});
}

void write_summary(const std::filesystem::path& file, const TransitSummary& out) {
  // Each column's name beside its value: the header and the row cannot drift apart.
  const std::pair<const char*, double> columns[] = {
      {"finished", double(out.finished)},
      {"transit_time", out.transit_time},
      {"mean_speed", out.mean_speed},
      {"mean_bonds", out.mean_bonds},
      {"max_bonds", double(out.max_bonds)},
      {"bonds_formed", double(out.bonds_formed)},
      {"formation_sites", double(out.formation_sites)},
      {"hotspot_arclength", out.hotspot_arclength},
      {"max_area_expansion", out.max_area_expansion},
      {"min_volume_ratio", out.min_volume_ratio},
      {"max_leaks", double(out.max_leaks)},
      {"max_height", out.max_height},
      {"max_axis_offset", out.max_axis_offset},
      {"steps", double(out.steps)},
      {"particles", double(out.particles)},
      {"seconds", out.seconds},
      {"mean_substeps", out.mean_substeps},
      {"max_substeps", double(out.max_substeps)},
      {"max_contact_area", out.max_contact_area},
      {"membrane_contacts", double(out.membrane_contacts)},
      {"pinned", double(out.pinned)},
      {"squeezed", double(out.squeezed)},
  };
  std::vector<std::string> names;
  std::vector<double> values;
  for (const auto& [name, value] : columns) names.emplace_back(name), values.push_back(value);
  io::CsvWriter summary(file, names);
  summary.row(values);
}

}  // namespace biofsi::ctc
