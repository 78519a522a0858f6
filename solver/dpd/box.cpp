#include "dpd/box.hpp"

#include <sstream>
#include <stdexcept>

namespace biofsi::dpd {

Box::Box(const Vec3& length_, std::array<bool, 3> periodic_) : length(length_), periodic(periodic_) {
  for (int a = 0; a < 3; ++a) {
    if (!(length[a] > 0.0) || !std::isfinite(length[a])) {
      std::ostringstream s;
      s << "dpd: box length along axis " << a << " = " << length[a] << " is outside the allowed range (0, inf)";
      throw std::invalid_argument(s.str());
    }
  }
}

}  // namespace biofsi::dpd
