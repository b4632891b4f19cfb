// What a renderer outside MuJoCo needs to draw the model: the kinematic
// tree (bodies, their joints and where those read qpos) and every visible
// geom (type, size, pose in its body, colour), and the model's cameras, as
// JSON. The report's 3D replay (hbird/report/replay_section.h) reads it
// from the run directory, so the report needs no MuJoCo.
#ifndef HBIRD_PLANT_MODEL_GEOMETRY_H_
#define HBIRD_PLANT_MODEL_GEOMETRY_H_

#include <mujoco/mujoco.h>

#include <string>

#include "hbird/scenario/scenario.h"

namespace hbird {

inline constexpr const char* kModelGeometryFile = "model_geometry.json";

// {"format": "hbird-model-geometry-1", "nq": .., "bodies": [{"parent",
// "pos", "quat", "joints": [{"type", "qposadr", "pos", "axis"}]}],
// "geoms": [{"body", "type", "size", "pos", "quat", "rgba"}], "cameras":
// [{"body", "pos", "quat"}]}. Quaternions w x y z, metres, as mjModel holds
// them (body frames at qpos0, relative to the parent). Geoms MuJoCo would
// not show by default (group 3 and up, alpha 0) and meshes and height
// fields (no vertices exported) are left out and counted in "left_out".
// Numbers only: no name from the MJCF reaches the text.
std::string ModelGeometryJson(const mjModel& model);

// The same, of the stand `plant` describes (loaded as Plant::Load loads
// it), for callers outside MuJoCo. Throws ModelError (plant.h).
std::string ModelGeometryJsonOf(const PlantSettings& plant);

}  // namespace hbird

#endif  // HBIRD_PLANT_MODEL_GEOMETRY_H_
