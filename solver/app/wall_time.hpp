#pragma once
// The wall time a run would take, from a rate measured when it is asked for: a short timed run
// of the scene's own step on this machine, with this thread count (`describe`, `cilium --plan`,
// `ctc-describe`; nothing is written). A fixed rate from another machine or another day's load
// would say less: the machines differ (Xeon or EPYC) and are shared.
#include <functional>
#include <string>

namespace biofsi::app {

// Calls `step` once untimed (first-touch allocation, caches), then until `budget` seconds have
// passed and at least 3 more times; the steps per second of those calls.
double measure_steps_per_second(const std::function<void()>& step, double budget = 0.3);

// "45 s", "12 min", "3.4 h", "2.1 days".
std::string duration_text(double seconds);

// "about D (R UNIT/s measured now: WHAT, T threads)": `work` units at `rate` units per second.
std::string wall_time_estimate(double work, double rate, const std::string& unit, const std::string& what);

}  // namespace biofsi::app
