#pragma once
// The cilium scene (`biofsi cilium SCENE.ini`): one case of the chapter-4/5
// studies in SI units and dimensionless groups (thesis eq. 100-101, Table
// 4.1), its resolution and the periodic-state control (`biofsi cilium-keys`
// lists every key).
#include "cilium/study.hpp"
#include "io/scene.hpp"

namespace biofsi::app {

const io::SceneSchema& cilium_scene_schema();

struct CiliumCase {
  cilium::PhysicalParameters physical;
  cilium::Resolution resolution;
  cilium::StudyControl control;
};

// Every cross-key problem is an io::SceneError naming the key (Scene::fail).
CiliumCase build_cilium_case(const io::Scene& scene);

}  // namespace biofsi::app
