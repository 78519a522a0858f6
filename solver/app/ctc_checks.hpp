#pragma once
// The pre-flight of `biofsi ctc`: what the scene's numbers make of the DPD run, checked before
// the run folder exists, as cilium_checks.hpp does for a cilium scene. Each refusal names the
// key to change, its value, the allowed range and the scene (an io::SceneError: exit 2);
// `biofsi ctc-describe` prints the same estimates and each refusal as a warning.
#include <string>
#include <vector>

#include "ctc/parameters.hpp"
#include "io/scene.hpp"

namespace biofsi::app {

// The numbers behind the checks, in DPD units (r_c = 1, m = 1).
struct CtcEstimate {
  double viscosity = 0;         // eta by Fan's formula (s = 1/2)
  double sound_speed = 0;       // c_s of the Groot-Warren equation of state
  double steady_velocity = 0;   // centreline velocity of the steady Poiseuille flow, f R^2/(4 eta)
  double transit_velocity = 0;  // the most the flow reaches in this run (ctc_checks.cpp)
  double step_travel = 0;       // transit_velocity dt / r_c
  ctc::RestFrequencies fast;    // the sub-cycled forces' frequencies at rest
  double fast_phase = 0;        // fast.total dt / cell.max_substeps: the finest sub-step's omega h
  double particles = 0;         // fluid, wall and membrane particles
  double bytes = 0;             // particles x bytes per particle
  double memory = 0;            // what this machine has available
};
CtcEstimate estimate_ctc(const ctc::CtcParameters& p);

// What the pre-flight refuses: each the key to blame and the rest of its message.
struct CtcRefusal {
  std::string key, why;
};
std::vector<CtcRefusal> ctc_refusals(const ctc::CtcParameters& p, const CtcEstimate& e);

// Throws the first refusal as an io::SceneError naming the key.
void check_ctc_run(const io::Scene& scene, const ctc::CtcParameters& p);

}  // namespace biofsi::app
