#pragma once
// The chapter-6 scene (`biofsi ctc SCENE.ini`): one CTC transit in the curved or straight
// vessel, in the DPD units of Table 6.1 (`biofsi ctc-keys` lists every key).
#include "ctc/parameters.hpp"
#include "io/scene.hpp"

namespace biofsi::app {

const io::SceneSchema& ctc_scene_schema();

// Cross-key problems are io::SceneErrors naming the key.
ctc::CtcParameters build_ctc_case(const io::Scene& scene);

}  // namespace biofsi::app
