#include "cilium/field_snapshots.hpp"

#include <string>
#include <vector>

#include "analysis/vortex.hpp"

namespace biofsi::cilium {

FieldSnapshots::FieldSnapshots(std::filesystem::path directory, int per_period, int samples_per_period)
    : directory_(std::move(directory)), per_period_(per_period),
      stride_(per_period > 0 ? samples_per_period / per_period : 1) {}

void FieldSnapshots::start_cycle() {
  if (per_period_ == 0) return;
  std::filesystem::create_directories(directory_);
  flow_pvd_ = std::make_unique<io::PvdCollection>(directory_ / "flow.pvd");
  cilium_pvd_ = std::make_unique<io::PvdCollection>(directory_ / "cilium.pvd");
}

void FieldSnapshots::sample(int k, double t_over_T, const flow::Fluid& fluid, const Eigen::Matrix3Xd& cilium) {
  if (per_period_ == 0 || k % stride_ != 0) return;
  const std::string phase = std::to_string(k / stride_);
  const analysis::GridVelocity v = analysis::grid_velocity(fluid);
  const analysis::VortexFields vortex = analysis::vortex_fields(v);
  io::ImageGrid grid;
  for (int a = 0; a < 3; ++a) grid.points[a] = std::size_t(v.nodes[a]);
  const auto flow_file = directory_ / ("flow_" + phase + ".vti");
  io::write_vti(flow_file, grid,
                {io::PointArray::vector("velocity", v.u[0], v.u[1], v.u[2]),
                 io::PointArray::vector("vorticity", vortex.vorticity[0], vortex.vorticity[1], vortex.vorticity[2]),
                 io::PointArray::scalar("Q", vortex.q)});
  flow_pvd_->add(t_over_T, flow_file);

  io::PolyData line;
  std::vector<std::int64_t> chain;
  for (Eigen::Index i = 0; i < cilium.cols(); ++i) {
    line.points.push_back({cilium(0, i), cilium(1, i), cilium(2, i)});
    chain.push_back(i);
  }
  line.polylines.push_back(chain);
  const auto cilium_file = directory_ / ("cilium_" + phase + ".vtp");
  io::write_vtp(cilium_file, line, {});
  cilium_pvd_->add(t_over_T, cilium_file);
}

}  // namespace biofsi::cilium
