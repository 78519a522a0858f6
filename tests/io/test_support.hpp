#pragma once
// Shared by the io tests: the schema of a small channel scene and a temporary folder.
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "io/scene.hpp"

namespace biofsi::io::testing {

inline SceneSchema channel_schema() {
  using R = Range;
  const std::vector<std::string> walls = {"bounce_back", "symmetry", "periodic"};
  SceneSchema s;
  s.text("title", "", "a line describing the scene")
      .integer("domain.nx", std::nullopt, "cells", "cells along x", R::at_least(1))
      .integer("domain.ny", std::nullopt, "cells", "cells along y", R::at_least(1))
      .integer("domain.nz", 32, "cells", "cells along z", R::at_least(1))
      .real("fluid.tau", 0.8, "", "BGK relaxation time (eq. 11)", R::greater_than(0.5))
      .real("fluid.nu", 1.2e-6, "m^2/s", "kinematic viscosity", R::positive())
      .choice("collision.model", "bgk", {"bgk", "mrt"}, "collision operator")
      .vector3("forcing.direction", std::array<double, 3>{1, 0, 0}, "", "direction of the pressure gradient")
      .real("forcing.phase", 0.0, "periods", "phase of the forcing at t = 0", R::between(0, 1))
      .choice("boundary.zmin.type", "bounce_back", walls, "wall at z = 0")
      .choice("boundary.zmax.type", "symmetry", walls, "wall at z = nz")
      .integer("output.every", 100, "steps", "probe interval", R::at_least(1))
      .flag("output.vtk", false, "write VTK fields")
      .text("output.prefix", "field", "VTK file name prefix");
  return s;
}

inline std::filesystem::path source_dir() { return std::filesystem::path(__FILE__).parent_path(); }

// A fresh folder under the system temp folder, removed with everything in it.
class TempDir {
public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "biofsi-io-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
  std::filesystem::path path_;
};

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

}  // namespace biofsi::io::testing
