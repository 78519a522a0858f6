#include "monitor.hpp"

#include <algorithm>
#include <stdexcept>

namespace biofsi::stress {

RunOutcome advance_monitored(flow::Fluid& fluid, long steps, int check_every, double max_speed) {
  if (check_every < 1) throw std::invalid_argument("check_every = " + std::to_string(check_every) + " must be >= 1");
  while (fluid.time() < steps) {
    const long chunk = std::min<long>(check_every, steps - fluid.time());
    for (long k = 0; k < chunk; ++k) fluid.step();
    const flow::Instability bad = fluid.find_instability(max_speed);
    if (bad.found) return {false, fluid.time(), bad.describe(fluid.time())};
  }
  return {};
}

}  // namespace biofsi::stress
