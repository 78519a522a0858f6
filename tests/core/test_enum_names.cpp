// The table-driven names of an enumeration: both directions agree, the order is the table's,
// an unknown name is refused naming the key and every choice, and a table may carry more
// columns than the name.
#include <gtest/gtest.h>

#include <string>

#include "core/enum_names.hpp"

namespace sample {
enum class Shape { disc, square, hexagon };
constexpr std::array<biofsi::core::Named<Shape>, 3> enum_table(Shape) {
  return {{{Shape::disc, "disc"}, {Shape::square, "square"}, {Shape::hexagon, "hexagon"}}};
}
using biofsi::core::to_string;

enum class Wall { slip, no_slip };
struct WallRow {
  Wall value;
  std::string_view name;
  int reads;
};
constexpr std::array<WallRow, 2> enum_table(Wall) { return {{{Wall::slip, "slip", 0}, {Wall::no_slip, "no_slip", 3}}}; }
}  // namespace sample

using biofsi::core::from_string;
using sample::Shape;

TEST(EnumNames, EveryValueRoundTripsThroughItsName) {
  for (const Shape s : biofsi::core::values_of<Shape>())
    EXPECT_EQ(from_string<Shape>(sample::to_string(s), "shape"), s);
  EXPECT_EQ(sample::to_string(Shape::hexagon), "hexagon");
  EXPECT_EQ(biofsi::core::names_of<Shape>(), (std::vector<std::string>{"disc", "square", "hexagon"}));
}

TEST(EnumNames, AnUnknownNameNamesTheKeyAndEveryChoice) {
  try {
    from_string<Shape>("circle", "domain.shape");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "domain.shape 'circle' is not one of disc, square or hexagon");
  }
  EXPECT_THROW(from_string<Shape>("Disc", "shape"), std::invalid_argument);  // names are exact
}

TEST(EnumNames, ARowCarriesItsOtherColumns) {
  static_assert(biofsi::core::row_of(sample::Wall::no_slip).reads == 3);
  EXPECT_EQ(sample::to_string(sample::Wall::slip), "slip");
  EXPECT_EQ(biofsi::core::values_of<sample::Wall>()[1], sample::Wall::no_slip);
}
