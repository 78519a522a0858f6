// The membrane's default constants are Table 6.1's physical values converted with the thesis's
// unit scales (dpd::DpdUnits::table_6_1: C_l = 1 um, C_e = 4.28e-21 J), and F10's mu0 = 6.3 uN/m.
#include <gtest/gtest.h>

#include "dpd/units.hpp"
#include "membrane/parameters.hpp"

using namespace biofsi::membrane;
namespace dim = biofsi::dpd::dimension;

TEST(MembraneParameters, DefaultsAreTable61InDpdUnits) {
  const auto units = biofsi::dpd::DpdUnits::table_6_1();
  const MembraneParameters p;
  EXPECT_NEAR(p.bending_stiffness / units.to_dpd(3.6e-18, dim::energy), 1.0, 1e-4);
  EXPECT_NEAR(p.global_area_modulus / units.to_dpd(3.35e-3, dim::tension), 1.0, 1e-3);
  EXPECT_NEAR(p.local_area_modulus / units.to_dpd(5.2e-6, dim::tension), 1.0, 1e-2);
  EXPECT_NEAR(p.volume_modulus / units.to_dpd(3.35e-3, dim::tension), 1.0, 1e-3);
  EXPECT_NEAR(p.wlc.shear_modulus / units.to_dpd(6.3e-6, dim::tension), 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(p.wlc.kBT, 1.0);
  EXPECT_DOUBLE_EQ(1.0 / p.wlc.x0, 2.2);  // l_max = 2.2 l0 (section 2.7)
  EXPECT_DOUBLE_EQ(p.wlc.exponent_m, 2.0);
  EXPECT_NO_THROW(p.validate());
}
