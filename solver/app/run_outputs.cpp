#include "app/run_outputs.hpp"

#include <string>
#include <vector>

#include <fmt/format.h>

#include "analysis/wall_shear.hpp"

namespace biofsi::app {
namespace {

std::vector<std::string> probe_columns(const std::vector<Cell>& probes) {
  std::vector<std::string> columns = {"step"};
  for (const Cell& p : probes) {
    std::string at;
    for (const int coordinate : p) at += '_' + std::to_string(coordinate);
    for (const char* q : {"rho", "ux", "uy", "uz"}) columns.push_back(q + at);
  }
  return columns;
}

std::string field_name(long step, long total_steps) {
  const int width = int(std::to_string(total_steps).size());
  return fmt::format("fluid_{:0{}}.vti", step, width);
}

// The fields in VTK point order (x fastest), which is not the storage order
// (ghost layers), so they are copied out.
struct FieldBuffers {
  std::vector<double> rho, ux, uy, uz, tau;

  FieldBuffers(const flow::Fluid& fluid, bool with_tau) {
    const auto& e = fluid.extent();
    const std::size_t n = std::size_t(e.cells());
    rho.resize(n), ux.resize(n), uy.resize(n), uz.resize(n);
    if (with_tau) tau.resize(n);
    std::size_t i = 0;
    for (int z = 0; z < e.nz; ++z)
      for (int y = 0; y < e.ny; ++y)
        for (int x = 0; x < e.nx; ++x, ++i) {
          const auto m = fluid.moments(x, y, z);
          rho[i] = m.rho, ux[i] = m.u[0], uy[i] = m.u[1], uz[i] = m.u[2];
          if (with_tau) tau[i] = fluid.local_tau(x, y, z);
        }
  }

  std::vector<io::PointArray> arrays() const {
    std::vector<io::PointArray> a = {io::PointArray::scalar("rho", rho),
                                     io::PointArray::vector("velocity", ux, uy, uz)};
    if (!tau.empty()) a.push_back(io::PointArray::scalar("tau", tau));
    return a;
  }
};

}  // namespace

RunOutputs::RunOutputs(const io::RunDirectory& run, const FluidCase& c)
    : root_(run.root()), case_(c), pvd_(run.path("fluid.pvd")) {
  if (!c.output.probes.empty())
    probes_ = std::make_unique<io::CsvWriter>(run.path("probes.csv"), probe_columns(c.output.probes));
  if (c.output.wall_shear)
    wall_shear_ = std::make_unique<io::CsvWriter>(
        run.path("wall_shear.csv"),
        std::vector<std::string>{"step", "zmin_shear_x", "zmin_shear_y", "zmax_shear_x", "zmax_shear_y"});
}

void RunOutputs::sample(const flow::Fluid& fluid) {
  const double step = double(fluid.time());
  if (probes_) {
    std::vector<double> row = {step};
    for (const Cell& p : case_.output.probes) {
      const auto m = fluid.moments(p[0], p[1], p[2]);
      row.insert(row.end(), {m.rho, m.u[0], m.u[1], m.u[2]});
    }
    probes_->row(row);
  }
  if (wall_shear_) {
    const auto bottom = analysis::wall_shear(fluid, boundary::Face::zmin).mean();
    const auto top = analysis::wall_shear(fluid, boundary::Face::zmax).mean();
    wall_shear_->row({step, bottom[0], bottom[1], top[0], top[1]});
  }
}

void RunOutputs::write_field(const flow::Fluid& fluid) {
  const auto& e = fluid.extent();
  const FieldBuffers fields(fluid, fluid.setup().viscosity == lbm::Viscosity::power_law);
  io::ImageGrid grid;
  grid.points = {std::size_t(e.nx), std::size_t(e.ny), std::size_t(e.nz)};
  std::filesystem::create_directories(root_ / "fields");
  const auto file = root_ / "fields" / field_name(fluid.time(), case_.run.steps);
  io::write_vti(file, grid, fields.arrays());
  pvd_.add(double(fluid.time()), file);
  last_field_step_ = fluid.time();
  last_field_file_ = file;
}

void RunOutputs::write_profile(const flow::Fluid& fluid) const {
  if (!case_.output.profile) return;
  const auto [x, y] = *case_.output.profile;
  io::CsvWriter out(root_ / "profile.csv", {"z", "ux", "uy", "uz", "rho", "tau"});
  for (int z = 0; z < fluid.extent().nz; ++z) {
    const auto m = fluid.moments(x, y, z);
    out.row({double(z), m.u[0], m.u[1], m.u[2], m.rho, fluid.local_tau(x, y, z)});
  }
}

}  // namespace biofsi::app
