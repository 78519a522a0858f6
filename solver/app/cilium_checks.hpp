#pragma once
// The pre-flight of a cilium run: tau, the Mach number of the drive and the memory of both
// channels, each refused as an io::SceneError naming the key (exit 2), before anything is written.
#include "app/cilium_scene.hpp"
#include "cilium/parameters.hpp"

namespace biofsi::app {

void check_cilium_run(const io::Scene& scene, const CiliumCase& c, const cilium::LatticeSetup& s);

}  // namespace biofsi::app
