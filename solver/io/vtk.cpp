#include "io/vtk.hpp"

#include <bit>
#include <cstdlib>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "core/format.hpp"
#include "io/atomic_file.hpp"

namespace biofsi::io {
namespace {

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
    case '&':
      out += "&amp;";
      break;
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '"':
      out += "&quot;";
      break;
    default:
      out += c;
    }
  }
  return out;
}

std::string number(double x) { return core::exact_number(x); }

template <class T>
void append_bytes(std::string& buffer, T value) {
  const auto* bytes = reinterpret_cast<const char*>(&value);
  buffer.append(bytes, sizeof value);
}

// One <DataArray>: real values through a PointArray, or 64-bit integers.
struct Column {
  std::string name;
  const PointArray* reals = nullptr;
  std::span<const std::int64_t> integers;

  int components() const { return reals ? reals->components() : 1; }
  std::size_t tuples() const { return reals ? reals->size() : integers.size(); }
};

// Collects the XML body and the appended binary blocks of one VTK XML file.
class VtkDocument {
public:
  explicit VtkDocument(const VtkOptions& options) : options_(options) {}

  std::ostringstream& xml() { return xml_; }

  void data_array(const Column& column, const std::string& indent) {
    xml_ << indent << "<DataArray type=\"" << type(column) << "\" Name=\"" << xml_escaped(column.name)
         << "\" NumberOfComponents=\"" << column.components() << "\" format=\"";
    if (options_.encoding == VtkEncoding::ascii) {
      xml_ << "ascii\">\n";
      write_ascii(column, indent + "  ");
      xml_ << indent << "</DataArray>\n";
    } else {
      xml_ << "appended\" offset=\"" << offset_ << "\"/>\n";
      offset_ += sizeof(std::uint64_t) + byte_count(column);
      appended_.push_back(column);
    }
  }

  void write(std::ostream& out, const char* dataset_type) const {
    const char* order = std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"" << dataset_type << "\" version=\"1.0\" byte_order=\"" << order
        << "\" header_type=\"UInt64\">\n"
        << xml_.str();
    if (!appended_.empty()) {
      out << "  <AppendedData encoding=\"raw\">\n   _";
      for (const auto& column : appended_) write_binary(out, column);
      out << "\n  </AppendedData>\n";
    }
    out << "</VTKFile>\n";
  }

private:
  bool float32() const { return options_.precision == VtkPrecision::float32; }
  const char* type(const Column& c) const { return c.reals ? (float32() ? "Float32" : "Float64") : "Int64"; }
  std::size_t value_size(const Column& c) const { return c.reals && float32() ? 4 : 8; }
  std::size_t byte_count(const Column& c) const { return c.tuples() * c.components() * value_size(c); }

  void write_ascii(const Column& c, const std::string& indent) {
    for (std::size_t i = 0; i < c.tuples(); ++i) {
      xml_ << indent;
      for (int k = 0; k < c.components(); ++k) {
        if (k) xml_ << ' ';
        if (!c.reals)
          xml_ << c.integers[i];
        else if (float32())
          xml_ << number(static_cast<float>(c.reals->value(i, k)));
        else
          xml_ << number(c.reals->value(i, k));
      }
      xml_ << '\n';
    }
  }

  // The byte count, then the values, in chunks so a large field is not copied whole.
  void write_binary(std::ostream& out, const Column& c) const {
    std::string buffer;
    append_bytes(buffer, static_cast<std::uint64_t>(byte_count(c)));
    constexpr std::size_t chunk = 1 << 20;
    for (std::size_t i = 0; i < c.tuples(); ++i) {
      for (int k = 0; k < c.components(); ++k) {
        if (!c.reals)
          append_bytes(buffer, c.integers[i]);
        else if (float32())
          append_bytes(buffer, static_cast<float>(c.reals->value(i, k)));
        else
          append_bytes(buffer, c.reals->value(i, k));
      }
      if (buffer.size() >= chunk) out.write(buffer.data(), buffer.size()), buffer.clear();
    }
    out.write(buffer.data(), buffer.size());
  }

  VtkOptions options_;
  std::ostringstream xml_;
  std::uint64_t offset_ = 0;
  std::vector<Column> appended_;
};

void check_sizes(const std::vector<PointArray>& arrays, std::size_t points, const std::filesystem::path& file) {
  for (const auto& a : arrays)
    if (a.size() != points)
      throw std::invalid_argument("vtk " + file.string() + ": point array '" + a.name() + "' has " +
                                  std::to_string(a.size()) + " points, the data set has " + std::to_string(points));
}

// <PointData> with the first scalar and vector arrays marked as the active ones.
void point_data(VtkDocument& doc, const std::vector<PointArray>& arrays, const std::string& indent) {
  auto& xml = doc.xml();
  xml << indent << "<PointData";
  for (const int components : {1, 3})
    for (const auto& a : arrays)
      if (a.components() == components) {
        xml << (components == 1 ? " Scalars=\"" : " Vectors=\"") << xml_escaped(a.name()) << "\"";
        break;
      }
  xml << ">\n";
  for (const auto& a : arrays) doc.data_array({a.name(), &a, {}}, indent + "  ");
  xml << indent << "</PointData>\n";
}

std::string extent(const ImageGrid& g) {
  return "0 " + std::to_string(g.points[0] - 1) + " 0 " + std::to_string(g.points[1] - 1) + " 0 " +
         std::to_string(g.points[2] - 1);
}

// Connectivity and offsets of one cell kind, in VTK's layout.
struct Cells {
  std::vector<std::int64_t> connectivity, offsets;
  void add(std::span<const std::int64_t> cell, std::size_t points, const char* kind) {
    for (const auto index : cell) {
      if (index < 0 || static_cast<std::size_t>(index) >= points)
        throw std::invalid_argument(std::string("vtp: ") + kind + " uses point index " + std::to_string(index) +
                                    ", allowed [0, " + std::to_string(points) + ")");
      connectivity.push_back(index);
    }
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
};

}  // namespace

PointArray PointArray::scalar(std::string name, std::span<const double> values) {
  PointArray a;
  a.name_ = std::move(name);
  a.base_ = {values.data(), nullptr, nullptr};
  a.size_ = values.size();
  return a;
}

PointArray PointArray::vector(std::string name, std::span<const double> x, std::span<const double> y,
                              std::span<const double> z) {
  if (x.size() != y.size() || x.size() != z.size())
    throw std::invalid_argument("vtk vector '" + name + "': components have " + std::to_string(x.size()) + ", " +
                                std::to_string(y.size()) + " and " + std::to_string(z.size()) + " values");
  PointArray a;
  a.name_ = std::move(name);
  a.components_ = 3;
  a.base_ = {x.data(), y.data(), z.data()};
  a.size_ = x.size();
  return a;
}

PointArray PointArray::interleaved_vector(std::string name, std::span<const double> xyz) {
  if (xyz.size() % 3 != 0)
    throw std::invalid_argument("vtk vector '" + name + "': " + std::to_string(xyz.size()) +
                                " values is not a multiple of 3");
  PointArray a;
  a.name_ = std::move(name);
  a.components_ = 3;
  a.base_ = {xyz.data(), xyz.data() + 1, xyz.data() + 2};
  a.stride_ = 3;
  a.size_ = xyz.size() / 3;
  return a;
}

void write_vti(const std::filesystem::path& file, const ImageGrid& grid, const std::vector<PointArray>& arrays,
               const VtkOptions& options) {
  for (int d = 0; d < 3; ++d)
    if (grid.points[d] < 1 || !(grid.spacing[d] > 0))
      throw std::invalid_argument("vti " + file.string() + ": axis " + std::to_string(d) + " has " +
                                  std::to_string(grid.points[d]) + " points and spacing " + number(grid.spacing[d]) +
                                  ", need >= 1 point and spacing > 0");
  check_sizes(arrays, grid.point_count(), file);
  VtkDocument doc(options);
  auto& xml = doc.xml();
  xml << "  <ImageData WholeExtent=\"" << extent(grid) << "\" Origin=\"" << number(grid.origin[0]) << ' '
      << number(grid.origin[1]) << ' ' << number(grid.origin[2]) << "\" Spacing=\"" << number(grid.spacing[0]) << ' '
      << number(grid.spacing[1]) << ' ' << number(grid.spacing[2]) << "\">\n"
      << "    <Piece Extent=\"" << extent(grid) << "\">\n";
  point_data(doc, arrays, "      ");
  xml << "      <CellData>\n      </CellData>\n    </Piece>\n  </ImageData>\n";
  write_file_atomically(file, [&](std::ostream& out) { doc.write(out, "ImageData"); });
}

void write_vtp(const std::filesystem::path& file, const PolyData& mesh, const std::vector<PointArray>& arrays,
               const VtkOptions& options) {
  const std::size_t n = mesh.points.size();
  check_sizes(arrays, n, file);
  Cells verts, lines, strips, polys;
  if (mesh.vertices)
    for (std::size_t i = 0; i < n; ++i) verts.add(std::vector<std::int64_t>{static_cast<std::int64_t>(i)}, n, "vertex");
  for (const auto& line : mesh.polylines) {
    if (line.size() < 2)
      throw std::invalid_argument("vtp " + file.string() + ": a polyline has " + std::to_string(line.size()) +
                                  " points, need >= 2");
    lines.add(line, n, "polyline");
  }
  for (const auto& t : mesh.triangles) polys.add(t, n, "triangle");

  std::vector<double> xyz;
  xyz.reserve(3 * n);
  for (const auto& p : mesh.points) xyz.insert(xyz.end(), p.begin(), p.end());
  const PointArray points = PointArray::interleaved_vector("Points", xyz);

  VtkDocument doc(options);
  auto& xml = doc.xml();
  xml << "  <PolyData>\n    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << verts.offsets.size()
      << "\" NumberOfLines=\"" << lines.offsets.size() << "\" NumberOfStrips=\"0\" NumberOfPolys=\""
      << polys.offsets.size() << "\">\n";
  point_data(doc, arrays, "      ");
  xml << "      <CellData>\n      </CellData>\n      <Points>\n";
  doc.data_array({"Points", &points, {}}, "        ");
  xml << "      </Points>\n";
  const std::pair<const char*, const Cells*> sections[] = {
      {"Verts", &verts}, {"Lines", &lines}, {"Strips", &strips}, {"Polys", &polys}};
  for (const auto& [tag, cells] : sections) {
    xml << "      <" << tag << ">\n";
    doc.data_array({"connectivity", nullptr, cells->connectivity}, "        ");
    doc.data_array({"offsets", nullptr, cells->offsets}, "        ");
    xml << "      </" << tag << ">\n";
  }
  xml << "    </Piece>\n  </PolyData>\n";
  write_file_atomically(file, [&](std::ostream& out) { doc.write(out, "PolyData"); });
}

PvdCollection::PvdCollection(std::filesystem::path pvd_file) : file_(std::move(pvd_file)) {}

PvdCollection PvdCollection::reopen(std::filesystem::path pvd_file, std::size_t keep) {
  PvdCollection pvd(std::move(pvd_file));
  std::ifstream in(pvd.file_);
  const auto attribute = [](const std::string& line, const std::string& name) {
    const auto start = line.find(name + "=\"");
    if (start == std::string::npos) return std::string();
    const auto begin = start + name.size() + 2;
    return line.substr(begin, line.find('"', begin) - begin);
  };
  for (std::string line; pvd.entries_.size() < keep && std::getline(in, line);) {
    if (line.find("<DataSet ") == std::string::npos) continue;
    const std::string file = attribute(line, "file"), time = attribute(line, "timestep");
    char* end = nullptr;
    const double t = std::strtod(time.c_str(), &end);
    // add() writes the names escaped; the names the runs write need no escape, so one that has
    // one was not written by add().
    if (file.empty() || file.find('&') != std::string::npos || time.empty() || *end != '\0')
      throw std::runtime_error("cannot reopen " + pvd.file_.string() + ": a data set line not written by add()");
    pvd.entries_.emplace_back(t, file);
  }
  if (pvd.entries_.size() < keep)
    throw std::runtime_error("cannot reopen " + pvd.file_.string() + ": it lists " +
                             std::to_string(pvd.entries_.size()) + " data sets, not " + std::to_string(keep));
  return pvd;
}

void PvdCollection::add(double time, const std::filesystem::path& dataset) {
  const auto folder = std::filesystem::absolute(file_).parent_path();
  entries_.emplace_back(time, std::filesystem::absolute(dataset).lexically_relative(folder).generic_string());
  write_file_atomically(file_, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
    for (const auto& [t, name] : entries_)
      out << "    <DataSet timestep=\"" << number(t) << "\" group=\"\" part=\"0\" file=\"" << xml_escaped(name)
          << "\"/>\n";
    out << "  </Collection>\n</VTKFile>\n";
  });
}

}  // namespace biofsi::io
