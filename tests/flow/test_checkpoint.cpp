// A run resumed from a checkpoint is bit for bit the uninterrupted run.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "flow/checkpoint.hpp"
#include "io/checkpoint_file.hpp"

using namespace biofsi;

namespace {
flow::FluidSetup setup() {
  flow::FluidSetup s;
  s.extent = {6, 5, 7};
  s.collision = lbm::Collision::mrt;
  s.forcing = lbm::Forcing::field;
  s.faces[0].type = boundary::Type::zou_he_velocity;
  s.faces[0].velocity = {0.01, 0, 0};
  s.faces[1].type = boundary::Type::outflow_convective;
  s.faces[4].type = boundary::Type::bounce_back;
  s.faces[5].type = boundary::Type::symmetry;
  return s;
}
void drive(flow::Fluid& f, int steps) {
  for (int k = 0; k < steps; ++k) {
    const auto n = std::size_t(f.storage().index(2, 2, 3));
    f.force_field(2)[n] = 1e-5 * std::sin(0.1 * double(f.time()));
    f.step();
  }
}
}  // namespace

TEST(Checkpoint, ResumedRunIsBitForBitTheUninterruptedRun) {
  const auto file = std::filesystem::temp_directory_path() / "biofsi_test_checkpoint.bin";
  flow::Fluid a(setup());
  a.initialize_uniform(1.0, {0.005, 0, 0});
  drive(a, 13);  // odd: the checkpoint lands on an odd-parity state
  flow::save_checkpoint(a, file);
  drive(a, 20);

  flow::Fluid b(setup());
  flow::load_checkpoint(b, file);
  EXPECT_EQ(b.time(), 13);
  drive(b, 20);
  for (int z = 0; z < 7; ++z)
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 6; ++x) {
        const auto fa = a.populations(x, y, z), fb = b.populations(x, y, z);
        for (int i = 0; i < lattice::Q; ++i) ASSERT_EQ(fa[i], fb[i]) << x << y << z << i;
      }
  std::filesystem::remove(file);
}

TEST(Checkpoint, RefusesAFileOfAnotherSetup) {
  const auto file = std::filesystem::temp_directory_path() / "biofsi_test_checkpoint2.bin";
  flow::Fluid a(setup());
  a.initialize_uniform(1.0, {0, 0, 0});
  flow::save_checkpoint(a, file);
  auto other = setup();
  other.extent.nx = 8;
  flow::Fluid b(other);
  EXPECT_THROW(flow::load_checkpoint(b, file), io::CheckpointError);
  std::filesystem::remove(file);
}
