// write_centreline_csv: the file paper-figures/vessel_centreline.py reads. The test also
// leaves the curved and straight tables in the temporary folder for the figure script.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "geometry/centreline_csv.hpp"

using namespace biofsi::geometry;

namespace {

std::vector<std::vector<double>> read_rows(const std::string& path, std::string& comment, std::string& header) {
  std::ifstream in(path);
  std::getline(in, comment);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::stringstream s(line);
    for (std::string field; std::getline(s, field, ',');) row.push_back(std::stod(field));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST(CentrelineCsv, RowsAreTheCentrelineSamples) {
  const auto dir = std::filesystem::temp_directory_path() / "biofsi_vessel_centreline";
  std::filesystem::create_directories(dir);
  for (const auto& [name, vessel] : {std::pair{"curved", curved_vessel()}, std::pair{"straight", straight_vessel()}}) {
    const std::string path = (dir / (std::string(name) + ".csv")).string();
    const double spacing = 0.5;
    write_centreline_csv(vessel, path, spacing);
    std::string comment, header;
    const auto rows = read_rows(path, comment, header);
    EXPECT_EQ(comment.rfind("# source:", 0), 0u);
    EXPECT_EQ(header, "s,x,y,z,tx,ty,tz,nx,ny,nz,curvature,radius");
    ASSERT_EQ(rows.size(), static_cast<std::size_t>(std::ceil(vessel.centreline_length() / spacing)) + 1);
    for (const auto& r : rows) {
      ASSERT_EQ(r.size(), 12u);
      const Vec3 p = vessel.centreline().point(r[0]);
      EXPECT_NEAR((Vec3(r[1], r[2], r[3]) - p).norm(), 0.0, 1e-6);
      // Tangent and in-plane normal are orthonormal; the wall offset lies on the wall.
      const Vec3 t(r[4], r[5], r[6]), n(r[7], r[8], r[9]);
      EXPECT_NEAR(t.norm(), 1.0, 1e-8);
      EXPECT_NEAR(t.dot(n), 0.0, 1e-8);
      EXPECT_NEAR(vessel.signed_distance(p + r[11] * n), 0.0, 1e-6);
    }
    EXPECT_NEAR(rows.back()[0], vessel.centreline_length(), 1e-9);
  }
  EXPECT_THROW(write_centreline_csv(curved_vessel(), (dir / "x.csv").string(), 0.0), std::invalid_argument);
}
