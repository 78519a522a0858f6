#pragma once
// A fluid scene turned into what a run needs: the Fluid set-up, the initial
// state, the force schedule, the run control and the outputs. Building it
// does every cross-key check, so a FluidCase that exists can be run; each
// problem is an io::SceneError (Scene::fail: one line naming key, value and
// what is allowed). Nothing is written to disk here.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/enum_names.hpp"
#include "flow/fluid.hpp"
#include "io/scene.hpp"
#include "units/lattice_units.hpp"

namespace biofsi::app {

using Cell = std::array<int, 3>;

enum class ForcingType { none, uniform, oscillating };
constexpr std::array<core::Named<ForcingType>, 3> enum_table(ForcingType) {
  return {{{ForcingType::none, "none"}, {ForcingType::uniform, "uniform"}, {ForcingType::oscillating, "oscillating"}}};
}

// F(t) = force + amplitude sin(2 pi t / period) (eq. 102 drive); uniform has
// amplitude 0, none has no force at all.
struct ForcingSchedule {
  ForcingType type = ForcingType::none;
  flow::Vec3 force{0, 0, 0};
  flow::Vec3 amplitude{0, 0, 0};
  double period = 1;
  flow::Vec3 at(long step) const;
  double peak_magnitude() const;  // |force| + |amplitude|
};

struct RunControl {
  long steps = 0;
  long check_every = 100;
  double max_speed = 0.3;
};

struct OutputPlan {
  long every = 100;    // CSV samples
  long vtk_every = 0;  // 0: only the final field
  std::vector<Cell> probes;
  std::optional<std::array<int, 2>> profile;  // (x, y) of the final z-profile
  bool wall_shear = false;
};

// The scales of the dimensionless numbers (see `biofsi describe`).
struct Reference {
  double length = 0;            // cells
  double velocity = 0;          // lattice units
  std::string velocity_source;  // how `velocity` was found, for describe
};

struct FluidCase {
  flow::FluidSetup setup;
  double initial_density = 1;
  flow::Vec3 initial_velocity{0, 0, 0};
  double reference_density = 1;
  ForcingSchedule forcing;
  RunControl run;
  OutputPlan output;
  Reference reference;
  std::optional<units::LatticeUnits> units;  // when [units] is given
  double bytes_per_cell = 0;                 // memory model, see fluid_case.cpp

  long cells() const { return setup.extent.cells(); }
};

FluidCase build_fluid_case(const io::Scene& scene);

// Memory of a fluid of this extent: populations (one AA-pattern lattice with
// ghost layers) plus the output buffers. In bytes.
double fluid_memory_bytes(const lbm::Extent& extent);

}  // namespace biofsi::app
