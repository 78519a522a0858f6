// The cell-list neighbour sets equal brute force, for periodic and bounded axes and for
// boxes with only two or three cells along an axis.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "dpd/initial_state.hpp"
#include "dpd/neighbour_list.hpp"

using namespace biofsi::dpd;

namespace {

void expect_brute_force(const Box& box, double radius, int reach = 1) {
  Particles p = random_fluid(box, 3.0, 1.0, 1.0, 21);
  p.frozen[0] = 1;
  CellList cells(box, radius, reach);
  cells.build(p);
  NeighbourList list(radius);
  list.build(box, cells, p);
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::set<std::uint32_t> expected;
    if (!p.frozen[i])
      for (std::size_t j = 0; j < p.size(); ++j)
        if (j != i && box.minimum_image(p.position(i) - p.position(j)).squaredNorm() < radius * radius)
          expected.insert(static_cast<std::uint32_t>(j));
    const std::uint32_t* nb = list.neighbours(i);
    const std::set<std::uint32_t> got(nb, nb + list.count(i));
    ASSERT_EQ(got.size(), list.count(i)) << "duplicate neighbour of " << i;
    ASSERT_EQ(got, expected) << "particle " << i;
    // Padding to a multiple of 8 with i itself.
    for (std::uint32_t k = list.count(i); k < list.padded_count(i); ++k) ASSERT_EQ(nb[k], i);
  }
}

}  // namespace

TEST(DpdNeighbourList, EqualsBruteForcePeriodic) { expect_brute_force(Box(Vec3(7, 5.3, 6)), 1.3); }

TEST(DpdNeighbourList, EqualsBruteForceWithBoundedAxes) {
  expect_brute_force(Box(Vec3(6, 5, 4.5), {true, false, false}), 1.25);
  expect_brute_force(Box(Vec3(6, 5, 4.5), {false, true, false}), 1.25);
}

TEST(DpdNeighbourList, EqualsBruteForceWithFinerCells) {
  expect_brute_force(Box(Vec3(7, 5.3, 6)), 1.3, 2);
  expect_brute_force(Box(Vec3(6, 5, 4.5), {false, true, false}), 1.25, 2);
  expect_brute_force(Box(Vec3(2.7, 3.9, 2.6)), 1.3, 3);  // fewer cells than the stencil
}

TEST(DpdNeighbourList, EqualsBruteForceWithTwoCellsPerAxis) { expect_brute_force(Box(Vec3(2.7, 3.9, 2.6)), 1.3); }

TEST(DpdNeighbourList, GrowsPastItsInitialCapacity) {
  expect_brute_force(Box(Vec3(6, 6, 6)), 2.9);  // ~300 neighbours each
}

TEST(DpdNeighbourList, RejectsAPeriodicBoxShorterThanTwoRadii) {
  EXPECT_THROW(CellList(Box(Vec3(2.5, 5, 5)), 1.3), std::invalid_argument);
}
