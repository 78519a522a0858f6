// The membrane parameters' relations and range checks (their Table 6.1 values in DPD units
// are tested where the membrane meets the DPD units, tests/ctc/test_membrane_units.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "membrane/dihedral_bending.hpp"
#include "membrane/parameters.hpp"

using namespace biofsi::membrane;

TEST(MembraneParameters, BendingStiffnessFromHelfrichModulus) {
  // F10: k_c = sqrt3 k_b / 2.
  EXPECT_NEAR(std::sqrt(3.0) / 2.0 * dihedral_stiffness_from_bending_modulus(56.07), 56.07, 1e-12);
}

TEST(MembraneParameters, RejectsOutOfRangeValues) {
  for (auto bad :
       {+[](MembraneParameters& p) { p.bending_stiffness = -1; },
        +[](MembraneParameters& p) { p.global_area_modulus = NAN; }, +[](MembraneParameters& p) { p.wlc.x0 = 0.0; },
        +[](MembraneParameters& p) { p.wlc.exponent_m = 1.0; }, +[](MembraneParameters& p) { p.wlc.kBT = 0.0; },
        +[](MembraneParameters& p) { p.wlc.shear_modulus = -5.0; },
        +[](MembraneParameters& p) { p.spontaneous_angle = 4.0; }}) {
    MembraneParameters p;
    bad(p);
    EXPECT_THROW(p.validate(), std::invalid_argument);
  }
}
