#pragma once
// VTK XML writers that ParaView opens:
//  * write_vti: ImageData (.vti) - a uniform grid with point data (the fluid fields);
//  * write_vtp: PolyData (.vtp) - points, polylines, triangles (cilium, membrane);
//  * PvdCollection: a .pvd time series naming one such file per output time.
// Binary output is VTK's "appended raw" form: every DataArray points by byte
// offset into one <AppendedData encoding="raw"> block that follows the XML,
// each array preceded by its byte count as UInt64 (header_type="UInt64"),
// in the machine's byte order (written in the file). No compression, no
// base64: the simplest binary form VTK's XML readers accept. ASCII is an
// option, for tests and for reading by eye.
// Every file is written to a temporary name and renamed (write_file_atomically),
// so a crash never leaves a half-written file.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace biofsi::io {

enum class VtkEncoding { binary, ascii };
enum class VtkPrecision { float64, float32 };  // the type the values are stored as
struct VtkOptions {
  VtkEncoding encoding = VtkEncoding::binary;
  VtkPrecision precision = VtkPrecision::float64;
};

// A view (no copy) of one point-data array with 1 or 3 components: component
// c of point i is base[c][i * stride]. The data must stay alive during the write.
class PointArray {
public:
  static PointArray scalar(std::string name, std::span<const double> values);
  // A 3-vector held as three separate arrays (structure of arrays).
  static PointArray vector(std::string name, std::span<const double> x, std::span<const double> y,
                           std::span<const double> z);
  // A 3-vector held as x0 y0 z0 x1 y1 z1 ...
  static PointArray interleaved_vector(std::string name, std::span<const double> xyz);

  const std::string& name() const { return name_; }
  int components() const { return components_; }
  std::size_t size() const { return size_; }  // number of points
  double value(std::size_t point, int component) const { return base_[component][point * stride_]; }

private:
  std::string name_;
  int components_ = 1;
  std::array<const double*, 3> base_{};
  std::size_t stride_ = 1, size_ = 0;
};

// A uniform grid of points; point (i, j, k) has index i + nx (j + ny k),
// x fastest, which is the order VTK reads.
struct ImageGrid {
  std::array<std::size_t, 3> points{1, 1, 1};  // nx, ny, nz (>= 1)
  std::array<double, 3> origin{0, 0, 0};
  std::array<double, 3> spacing{1, 1, 1};  // > 0
  std::size_t point_count() const { return points[0] * points[1] * points[2]; }
};

// Throws std::invalid_argument if an array's size differs from the number of
// points or the grid is degenerate.
void write_vti(const std::filesystem::path& file, const ImageGrid& grid, const std::vector<PointArray>& arrays,
               const VtkOptions& options = {});

// Points with optional cells; indices refer to `points` (0-based).
struct PolyData {
  std::vector<std::array<double, 3>> points;
  bool vertices = false;                             // one vertex cell per point, so that a bare point set is drawn
  std::vector<std::vector<std::int64_t>> polylines;  // each at least 2 points
  std::vector<std::array<std::int64_t, 3>> triangles;
};

// Throws std::invalid_argument for an index out of range, a polyline shorter
// than 2 points, or an array whose size is not the number of points.
void write_vtp(const std::filesystem::path& file, const PolyData& mesh, const std::vector<PointArray>& arrays,
               const VtkOptions& options = {});

// A .pvd collection; every add() rewrites the whole file (atomically), so it is
// complete after each output and a crashed run's series still opens.
class PvdCollection {
public:
  explicit PvdCollection(std::filesystem::path pvd_file);
  // The first `keep` entries of an existing .pvd, as written by add() (a resumed run continues
  // it); writes nothing. Throws std::runtime_error naming the file when it lists fewer.
  static PvdCollection reopen(std::filesystem::path pvd_file, std::size_t keep);
  // `dataset` is the path the file was written to; the .pvd stores it relative
  // to its own folder so the run directory can be moved.
  void add(double time, const std::filesystem::path& dataset);
  std::size_t size() const { return entries_.size(); }

private:
  std::filesystem::path file_;
  std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace biofsi::io
