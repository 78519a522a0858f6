// The channel without the cilium (the WSS/OSI reference of chapters 4-5) runs as
// one 1 x 1 x nz column: the flow is homogeneous in x and y, so the column must
// give the full box's velocity profile and wall shear stress to round-off, for
// every collision and viscosity model the studies use.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analysis/wall_shear.hpp"
#include "cilium/channel.hpp"

using namespace biofsi;
using cilium::CiliumChannel;
using cilium::Footprint;

namespace {

struct Variant {
  lbm::Collision collision;
  bool magic;
  double power_law_index;
};

class ReferenceColumn : public ::testing::TestWithParam<Variant> {};

TEST_P(ReferenceColumn, EqualsTheFullBoxToRoundOff) {
  cilium::PhysicalParameters p;
  p.with_cilium = false;
  p.power_law_index = GetParam().power_law_index;
  cilium::Resolution r;
  r.cells_per_length = 5;  // a 10 x 4 x 10 box: packed rows and a scalar tail
  r.tau = 2.0;
  r.collision = GetParam().collision;
  r.mrt_magic = GetParam().magic;
  CiliumChannel column(p, r), box(p, r, Footprint::full_box);
  ASSERT_EQ(column.setup().extent.nx, 1);
  ASSERT_EQ(column.setup().extent.ny, 1);
  const auto& e = box.setup().extent;
  ASSERT_GT(e.nx * e.ny, 1);
  ASSERT_EQ(column.setup().extent.nz, e.nz);
  // A quarter period, sampled four times: the flow rises from rest to its peak.
  const long quarter = std::lround(box.setup().period / 4);
  double max_u = 0, max_du = 0, max_wss = 0, max_dwss = 0;
  for (int sample = 0; sample < 4; ++sample) {
    column.steps(quarter / 4);
    box.steps(quarter / 4);
    for (int z = 0; z < e.nz; ++z) {
      const double uc = column.fluid().moments(0, 0, z).u[0];
      max_u = std::max(max_u, std::abs(uc));
      for (int y = 0; y < e.ny; ++y)
        for (int x = 0; x < e.nx; ++x) max_du = std::max(max_du, std::abs(box.fluid().moments(x, y, z).u[0] - uc));
    }
    const auto wc = analysis::wall_shear(column.fluid(), boundary::Face::zmin);
    const auto wb = analysis::wall_shear(box.fluid(), boundary::Face::zmin);
    max_wss = std::max(max_wss, std::abs(wc.tx[0]));
    for (double t : wb.tx) max_dwss = std::max(max_dwss, std::abs(t - wc.tx[0]));
    max_dwss = std::max(max_dwss, std::abs(wb.mean_magnitude() - wc.mean_magnitude()));
  }
  EXPECT_GT(max_u, 0) << "the drive moved the fluid";
  EXPECT_GT(max_wss, 0);
  EXPECT_LE(max_du, 1e-12 * max_u);
  EXPECT_LE(max_dwss, 1e-12 * max_wss);
}

INSTANTIATE_TEST_SUITE_P(Models, ReferenceColumn,
                         ::testing::Values(Variant{lbm::Collision::mrt, true, 1.0},
                                           Variant{lbm::Collision::mrt, false, 1.0},
                                           Variant{lbm::Collision::bgk, false, 1.0},
                                           Variant{lbm::Collision::mrt, true, 0.5}));

TEST(CiliumChannel, KeepsItsBoxWithTheCilium) {
  cilium::PhysicalParameters p;
  cilium::Resolution r;
  r.cells_per_length = 5;
  const CiliumChannel with_cilium(p, r);
  EXPECT_EQ(with_cilium.setup().extent.nx, 10);
  EXPECT_EQ(with_cilium.setup().extent.ny, 4);
}

}  // namespace
