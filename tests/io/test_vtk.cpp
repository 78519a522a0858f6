// VTK XML files: parse the header back, check extents and array sizes, the
// byte counts of the appended raw data, and the values themselves.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <regex>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/vtk.hpp"
#include "test_support.hpp"

namespace biofsi::io {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

std::string attribute(const std::string& tag, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(tag, m, std::regex(" " + name + "=\"([^\"]*)\""))) return "(none)";
  return m[1];
}

struct ParsedArray {
  std::string tag, type, name, format;
  int components = 0;
  std::vector<double> values;
};

// A small reader for the files write_vti / write_vtp produce: every
// <DataArray> with its values, from ASCII text or the appended raw block.
struct ParsedVtk {
  std::string xml;  // everything before the appended data
  std::vector<ParsedArray> arrays;
  std::string tag(const std::string& element) const {
    const auto start = xml.find("<" + element + " ");
    return start == std::string::npos ? "" : xml.substr(start, xml.find('>', start) - start);
  }
  const ParsedArray& array(const std::string& name, int nth = 0) const {
    for (const auto& a : arrays)
      if (a.name == name && nth-- == 0) return a;
    throw std::runtime_error("no array " + name);
  }
};

template <class T>
T read_at(const std::string& bytes, std::size_t position) {
  T value;
  if (position + sizeof value > bytes.size()) throw std::runtime_error("read past the end of the file");
  std::memcpy(&value, bytes.data() + position, sizeof value);
  return value;
}

ParsedVtk parse_vtk(const fs::path& file) {
  const std::string bytes = testing::read_text(file);
  ParsedVtk p;
  const std::string marker = "<AppendedData encoding=\"raw\">\n   _";
  const auto appended = bytes.find(marker);
  p.xml = bytes.substr(0, appended);
  const std::size_t data_start = appended == std::string::npos ? 0 : appended + marker.size();
  std::size_t data_end = data_start;
  const std::regex array_tag(R"(<DataArray [^>]*>)");
  for (auto it = std::sregex_iterator(p.xml.begin(), p.xml.end(), array_tag); it != std::sregex_iterator(); ++it) {
    const std::string tag = it->str();
    ParsedArray a{tag,
                  attribute(tag, "type"),
                  attribute(tag, "Name"),
                  attribute(tag, "format"),
                  std::stoi(attribute(tag, "NumberOfComponents")),
                  {}};
    const std::size_t size = a.type == "Float32" ? 4 : 8;
    if (a.format == "appended") {
      const std::size_t at = data_start + std::stoull(attribute(tag, "offset"));
      const auto count = read_at<std::uint64_t>(bytes, at);
      EXPECT_EQ(count % (size * a.components), 0u) << a.name;
      for (std::size_t i = 0; i < count / size; ++i) {
        const std::size_t pos = at + 8 + i * size;
        a.values.push_back(a.type == "Float32"   ? read_at<float>(bytes, pos)
                           : a.type == "Float64" ? read_at<double>(bytes, pos)
                                                 : static_cast<double>(read_at<std::int64_t>(bytes, pos)));
      }
      data_end = std::max(data_end, at + 8 + count);
    } else {
      const auto body_start = it->position() + it->length();
      std::istringstream body(p.xml.substr(body_start, p.xml.find("</DataArray>", body_start) - body_start));
      for (double x; body >> x;) a.values.push_back(x);
    }
    p.arrays.push_back(a);
  }
  // The appended block ends exactly where the last array ends: byte counts are right.
  if (appended != std::string::npos)
    EXPECT_EQ(bytes.substr(data_end), "\n  </AppendedData>\n</VTKFile>\n") << file;
  else
    EXPECT_EQ(bytes.substr(bytes.size() - 11), "</VTKFile>\n");
  EXPECT_EQ(bytes.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"", 0), 0u);
  return p;
}

bool has_temporary_files(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

struct Field {
  ImageGrid grid{{3, 4, 5}, {0.5, -1, 2}, {0.25, 0.25, 0.5}};
  std::vector<double> rho, ux, uy, uz;
  Field() {
    for (std::size_t k = 0; k < 5; ++k)
      for (std::size_t j = 0; j < 4; ++j)
        for (std::size_t i = 0; i < 3; ++i) {
          rho.push_back(1 + 0.01 * i + 0.1 * j + 1.0 * k);  // tells the index order apart
          ux.push_back(i / 3.0), uy.push_back(-double(j)), uz.push_back(1e-7 * k);
        }
  }
};

void expect_field(const ParsedVtk& p, const Field& f, double tolerance) {
  EXPECT_EQ(attribute(p.tag("ImageData"), "WholeExtent"), "0 2 0 3 0 4");
  EXPECT_EQ(attribute(p.tag("Piece"), "Extent"), "0 2 0 3 0 4");
  EXPECT_EQ(attribute(p.tag("ImageData"), "Origin"), "0.5 -1 2");
  EXPECT_EQ(attribute(p.tag("ImageData"), "Spacing"), "0.25 0.25 0.5");
  EXPECT_EQ(attribute(p.tag("PointData"), "Scalars"), "rho");
  EXPECT_EQ(attribute(p.tag("PointData"), "Vectors"), "u");
  const auto& rho = p.array("rho");
  const auto& u = p.array("u");
  ASSERT_EQ(rho.components, 1);
  ASSERT_EQ(u.components, 3);
  ASSERT_EQ(rho.values.size(), 60u);
  ASSERT_EQ(u.values.size(), 180u);
  for (std::size_t n = 0; n < 60; ++n) {
    EXPECT_NEAR(rho.values[n], f.rho[n], tolerance * f.rho[n]);
    EXPECT_NEAR(u.values[3 * n + 0], f.ux[n], tolerance);
    EXPECT_NEAR(u.values[3 * n + 1], f.uy[n], tolerance * 4);
    EXPECT_NEAR(u.values[3 * n + 2], f.uz[n], tolerance * 1e-6);
  }
}

TEST(VtkImageData, AppendedRawFloat64) {
  TempDir dir;
  const Field f;
  write_vti(dir / "f.vti", f.grid, {PointArray::scalar("rho", f.rho), PointArray::vector("u", f.ux, f.uy, f.uz)});
  const ParsedVtk p = parse_vtk(dir / "f.vti");
  EXPECT_EQ(attribute(p.tag("VTKFile"), "header_type"), "UInt64");
  EXPECT_EQ(attribute(p.tag("VTKFile"), "byte_order"), "LittleEndian");
  EXPECT_EQ(p.array("rho").type, "Float64");
  EXPECT_EQ(p.array("rho").format, "appended");
  EXPECT_EQ(attribute(p.array("rho").tag, "offset"), "0");
  EXPECT_EQ(attribute(p.array("u").tag, "offset"), std::to_string(8 + 60 * 8));
  expect_field(p, f, 0.0);  // bit-exact
  EXPECT_FALSE(has_temporary_files(dir.path()));
}

TEST(VtkImageData, AppendedRawFloat32) {
  TempDir dir;
  const Field f;
  write_vti(dir / "f.vti", f.grid, {PointArray::scalar("rho", f.rho), PointArray::vector("u", f.ux, f.uy, f.uz)},
            {VtkEncoding::binary, VtkPrecision::float32});
  const ParsedVtk p = parse_vtk(dir / "f.vti");
  EXPECT_EQ(p.array("u").type, "Float32");
  expect_field(p, f, 1e-7);
  EXPECT_EQ(fs::file_size(dir / "f.vti"), p.xml.size() + 34 + (8 + 60 * 4) + (8 + 180 * 4) + 30);
}

TEST(VtkImageData, AsciiAndInterleavedVectors) {
  TempDir dir;
  const Field f;
  std::vector<double> xyz;
  for (std::size_t n = 0; n < 60; ++n) xyz.insert(xyz.end(), {f.ux[n], f.uy[n], f.uz[n]});
  write_vti(dir / "f.vti", f.grid, {PointArray::scalar("rho", f.rho), PointArray::interleaved_vector("u", xyz)},
            {VtkEncoding::ascii, VtkPrecision::float64});
  const ParsedVtk p = parse_vtk(dir / "f.vti");
  EXPECT_EQ(p.array("rho").format, "ascii");
  EXPECT_EQ(p.xml.find("AppendedData"), std::string::npos);
  expect_field(p, f, 0.0);  // %.17g reads back exactly
}

TEST(VtkImageData, WrongSizesAreRejectedAndLeaveTheOldFile) {
  TempDir dir;
  const Field f;
  write_vti(dir / "f.vti", f.grid, {PointArray::scalar("rho", f.rho)});
  const std::string before = testing::read_text(dir / "f.vti");
  const std::vector<double> short_array(59, 0.0);
  EXPECT_THROW(write_vti(dir / "f.vti", f.grid, {PointArray::scalar("p", short_array)}), std::invalid_argument);
  EXPECT_THROW(write_vti(dir / "g.vti", ImageGrid{{0, 1, 1}}, {}), std::invalid_argument);
  EXPECT_THROW(PointArray::vector("u", f.ux, f.uy, short_array), std::invalid_argument);
  EXPECT_THROW(PointArray::interleaved_vector("u", short_array), std::invalid_argument);  // 59 % 3 != 0
  EXPECT_EQ(testing::read_text(dir / "f.vti"), before);
  EXPECT_FALSE(fs::exists(dir / "g.vti"));
}

TEST(AtomicFile, AFailedWriteLeavesTheOldContentAndNoTemporary) {
  TempDir dir;
  testing::write_text(dir / "a.txt", "old");
  EXPECT_THROW(write_file_atomically(dir / "a.txt",
                                     [](std::ostream& out) {
                                       out << "half";
                                       throw std::runtime_error("crash");
                                     }),
               std::runtime_error);
  EXPECT_EQ(testing::read_text(dir / "a.txt"), "old");
  EXPECT_FALSE(has_temporary_files(dir.path()));
  write_file_atomically(dir / "a.txt", [](std::ostream& out) { out << "new"; });
  EXPECT_EQ(testing::read_text(dir / "a.txt"), "new");
}

PolyData tetrahedron_with_a_tail() {
  PolyData m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 2}, {0, 0, 3}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  m.polylines = {{3, 4, 5}};
  m.vertices = true;
  return m;
}

class VtkPolyData : public ::testing::TestWithParam<VtkEncoding> {};

TEST_P(VtkPolyData, PointsCellsAndPointDataReadBack) {
  TempDir dir;
  const PolyData m = tetrahedron_with_a_tail();
  const std::vector<double> tension = {0, 1, 2, 3, 4, 5};
  write_vtp(dir / "m.vtp", m, {PointArray::scalar("tension", tension)}, {GetParam(), VtkPrecision::float64});
  const ParsedVtk p = parse_vtk(dir / "m.vtp");
  const std::string piece = p.tag("Piece");
  EXPECT_EQ(attribute(piece, "NumberOfPoints"), "6");
  EXPECT_EQ(attribute(piece, "NumberOfVerts"), "6");
  EXPECT_EQ(attribute(piece, "NumberOfLines"), "1");
  EXPECT_EQ(attribute(piece, "NumberOfStrips"), "0");
  EXPECT_EQ(attribute(piece, "NumberOfPolys"), "4");
  const auto& points = p.array("Points");
  ASSERT_EQ(points.values.size(), 18u);
  for (std::size_t i = 0; i < 6; ++i)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(points.values[3 * i + c], m.points[i][c]);
  EXPECT_EQ(p.array("tension").values, tension);
  // Sections in the order Verts, Lines, Strips, Polys; connectivity then offsets.
  EXPECT_EQ(p.array("connectivity", 0).values, (std::vector<double>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(p.array("offsets", 0).values, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(p.array("connectivity", 1).values, (std::vector<double>{3, 4, 5}));
  EXPECT_EQ(p.array("offsets", 1).values, (std::vector<double>{3}));
  EXPECT_TRUE(p.array("connectivity", 2).values.empty());
  EXPECT_EQ(p.array("connectivity", 3).values, (std::vector<double>{0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2}));
  EXPECT_EQ(p.array("offsets", 3).values, (std::vector<double>{3, 6, 9, 12}));
  EXPECT_EQ(p.array("offsets", 3).type, "Int64");
}

INSTANTIATE_TEST_SUITE_P(Encodings, VtkPolyData, ::testing::Values(VtkEncoding::binary, VtkEncoding::ascii),
                         [](const auto& info) { return info.param == VtkEncoding::binary ? "binary" : "ascii"; });

TEST(VtkPolyDataChecks, BadIndicesAndShortPolylines) {
  TempDir dir;
  PolyData m = tetrahedron_with_a_tail();
  m.triangles.push_back({0, 1, 6});
  EXPECT_THROW(write_vtp(dir / "m.vtp", m, {}), std::invalid_argument);
  m = tetrahedron_with_a_tail();
  m.polylines.push_back({2});
  EXPECT_THROW(write_vtp(dir / "m.vtp", m, {}), std::invalid_argument);
  const std::vector<double> wrong(5, 0.0);
  EXPECT_THROW(write_vtp(dir / "m.vtp", tetrahedron_with_a_tail(), {PointArray::scalar("t", wrong)}),
               std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir / "m.vtp"));
}

TEST(PvdCollection, ListsEveryDatasetRelativeToItsFolder) {
  TempDir dir;
  fs::create_directory(dir / "fields");
  PvdCollection pvd(dir / "fields.pvd");
  const Field f;
  for (int n = 0; n < 3; ++n) {
    const auto file = dir / "fields" / ("u_" + std::to_string(n) + ".vti");
    write_vti(file, f.grid, {PointArray::scalar("rho", f.rho)});
    pvd.add(0.5 * n, file);
  }
  EXPECT_EQ(pvd.size(), 3u);
  const std::string text = testing::read_text(dir / "fields.pvd");
  EXPECT_NE(text.find("<VTKFile type=\"Collection\""), std::string::npos);
  EXPECT_NE(text.find("<DataSet timestep=\"1\" group=\"\" part=\"0\" file=\"fields/u_2.vti\"/>"), std::string::npos)
      << text;
  std::size_t count = 0;
  for (auto p = text.find("<DataSet"); p != std::string::npos; p = text.find("<DataSet", p + 1)) ++count;
  EXPECT_EQ(count, 3u);
  EXPECT_NE(text.find("</Collection>\n</VTKFile>\n"), std::string::npos);
}

// ParaView's readers are VTK's: where VTK's Python module is installed
// (Debian python3-vtk9), they read back what this writer wrote.
TEST(VtkWithVtksOwnReaders, ImageDataAndPolyDataOpen) {
  TempDir dir;
  const Field f;
  const std::vector<PointArray> arrays = {PointArray::scalar("rho", f.rho), PointArray::vector("u", f.ux, f.uy, f.uz)};
  write_vti(dir / "f64.vti", f.grid, arrays);
  write_vti(dir / "f32.vti", f.grid, arrays, {VtkEncoding::binary, VtkPrecision::float32});
  write_vti(dir / "ascii.vti", f.grid, arrays, {VtkEncoding::ascii, VtkPrecision::float64});
  const PolyData m = tetrahedron_with_a_tail();
  write_vtp(dir / "mesh.vtp", m, {});
  write_vtp(dir / "mesh_ascii.vtp", m, {}, {VtkEncoding::ascii, VtkPrecision::float32});
  const std::string command = "/usr/bin/python3 " + (testing::source_dir() / "vtk_reader_check.py").string() + " " +
                              dir.path().string() + " > " + (dir / "log.txt").string() + " 2>&1";
  const int status = std::system(command.c_str());
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  ASSERT_NE(code, 77) << "VTK's Python module is not installed (make deps installs python3-vtk9)";
  EXPECT_EQ(code, 0) << testing::read_text(dir / "log.txt");
}

}  // namespace
}  // namespace biofsi::io
