#include "geometry/centreline_csv.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "core/format.hpp"

namespace biofsi::geometry {

void write_centreline_csv(const Vessel& vessel, const std::string& path, double spacing) {
  if (!(spacing > 0.0 && std::isfinite(spacing)))
    throw std::invalid_argument("geometry: centreline CSV spacing = " + std::to_string(spacing) +
                                " is outside the allowed range (0, inf)");
  std::ofstream out(path);
  if (!out) throw std::runtime_error("geometry: cannot write centreline CSV '" + path + "'");
  out << "# source: biofsi geometry::write_centreline_csv, the closed-form centreline of "
         "solver/geometry/vessel.hpp (thesis Fig. 6.1 as chosen there)\n";
  out << "s,x,y,z,tx,ty,tz,nx,ny,nz,curvature,radius\n";
  const double length = vessel.centreline_length();
  const long samples = static_cast<long>(std::ceil(length / spacing));
  const PiecewiseCurve& c = vessel.centreline();
  for (long k = 0; k <= samples; ++k) {
    // The last sample is taken just before the end so it belongs to this period.
    const double s = k < samples ? k * spacing : std::nextafter(length, 0.0);
    const Vec3 p = c.point(s), t = c.tangent(s), n = vessel.in_plane_normal(s);
    const double row[] = {s,     p.x(), p.y(), p.z(), t.x(),          t.y(),
                          t.z(), n.x(), n.y(), n.z(), c.curvature(s), vessel.radius()};
    for (std::size_t i = 0; i < std::size(row); ++i) out << (i ? "," : "") << core::significant(row[i], 15);
    out << '\n';
  }
  if (!out) throw std::runtime_error("geometry: error while writing '" + path + "'");
}

}  // namespace biofsi::geometry
