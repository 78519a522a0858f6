#pragma once
// Flow-field snapshots of a study's recorded cycle for ParaView (thesis Fig. 4.7-4.9:
// streamlines and recirculation around the cilium, and the Q-criterion): `per_period`
// phases of every cycle, t/T = j / per_period, written to
//   fields/flow_<j>.vti    velocity, vorticity and Q (analysis/vortex.hpp), lattice units,
//                          node (x, y, z) at the point (x, y, z)
//   fields/cilium_<j>.vtp  the filament as a polyline in the same coordinates
//   fields/flow.pvd, fields/cilium.pvd   the phases as a time series (time = t/T)
// Each cycle overwrites the previous one's files, so when the study stops they hold its
// last cycle: the recorded one. Every file is written atomically.
#include <filesystem>
#include <memory>

#include <Eigen/Core>

#include "flow/fluid.hpp"
#include "io/vtk.hpp"

namespace biofsi::cilium {

class FieldSnapshots {
public:
  // per_period = 0 writes nothing; otherwise it divides samples_per_period (StudyControl::validate).
  FieldSnapshots(std::filesystem::path directory, int per_period, int samples_per_period);

  void start_cycle();
  // Writes the snapshot of sample k (0-based within its cycle) if one is due there.
  void sample(int k, double t_over_T, const flow::Fluid& fluid, const Eigen::Matrix3Xd& cilium);

private:
  std::filesystem::path directory_;
  int per_period_, stride_;
  std::unique_ptr<io::PvdCollection> flow_pvd_, cilium_pvd_;
};

}  // namespace biofsi::cilium
