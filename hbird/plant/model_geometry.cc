#include "hbird/plant/model_geometry.h"

#include <fmt/format.h>

#include <cmath>

#include "hbird/plant/plant.h"

namespace hbird {
namespace {

// n numbers from `values` as a JSON array; shortest exact form.
std::string Array(const mjtNum* values, int n) {
  std::string text = "[";
  for (int i = 0; i < n; ++i) {
    const double v = std::isfinite(values[i]) ? values[i] : 0.0;
    text += fmt::format("{}{}", i ? "," : "", v);
  }
  return text + "]";
}

std::string Array(const float* values, int n) {
  std::string text = "[";
  for (int i = 0; i < n; ++i) {
    text += fmt::format("{}{}", i ? "," : "", values[i]);
  }
  return text + "]";
}

const char* GeomTypeName(int type) {
  switch (type) {
    case mjGEOM_PLANE:
      return "plane";
    case mjGEOM_SPHERE:
      return "sphere";
    case mjGEOM_CAPSULE:
      return "capsule";
    case mjGEOM_ELLIPSOID:
      return "ellipsoid";
    case mjGEOM_CYLINDER:
      return "cylinder";
    case mjGEOM_BOX:
      return "box";
    default:
      return nullptr;  // mesh, height field: no vertices exported
  }
}

const char* JointTypeName(int type) {
  switch (type) {
    case mjJNT_FREE:
      return "free";
    case mjJNT_BALL:
      return "ball";
    case mjJNT_SLIDE:
      return "slide";
    default:
      return "hinge";
  }
}

// MuJoCo's default visualisation shows geom groups 0, 1 and 2.
constexpr int kFirstHiddenGroup = 3;

}  // namespace

std::string ModelGeometryJson(const mjModel& m) {
  std::string bodies;
  for (int b = 0; b < m.nbody; ++b) {
    std::string joints;
    for (int j = m.body_jntadr[b];
         j >= 0 && j < m.body_jntadr[b] + m.body_jntnum[b]; ++j) {
      joints += fmt::format(
          "{}{{\"type\":\"{}\",\"qposadr\":{},\"pos\":{},\"axis\":{}}}",
          joints.empty() ? "" : ",", JointTypeName(m.jnt_type[j]),
          m.jnt_qposadr[j], Array(m.jnt_pos + 3 * j, 3),
          Array(m.jnt_axis + 3 * j, 3));
    }
    bodies += fmt::format(
        "{}\n{{\"parent\":{},\"pos\":{},\"quat\":{},\"joints\":[{}]}}",
        b ? "," : "", m.body_parentid[b], Array(m.body_pos + 3 * b, 3),
        Array(m.body_quat + 4 * b, 4), joints);
  }
  std::string geoms;
  int left_out = 0;
  for (int g = 0; g < m.ngeom; ++g) {
    const char* type = GeomTypeName(m.geom_type[g]);
    const int material = m.geom_matid[g];
    const float* rgba =
        material >= 0 ? m.mat_rgba + 4 * material : m.geom_rgba + 4 * g;
    if (type == nullptr || m.geom_group[g] >= kFirstHiddenGroup ||
        rgba[3] <= 0.0f) {
      ++left_out;
      continue;
    }
    geoms += fmt::format(
        "{}\n{{\"body\":{},\"type\":\"{}\",\"size\":{},\"pos\":{},\"quat\":{},"
        "\"rgba\":{}}}",
        geoms.empty() ? "" : ",", m.geom_bodyid[g], type,
        Array(m.geom_size + 3 * g, 3), Array(m.geom_pos + 3 * g, 3),
        Array(m.geom_quat + 4 * g, 4), Array(rgba, 4));
  }
  std::string cameras;
  for (int c = 0; c < m.ncam; ++c) {
    cameras +=
        fmt::format("{}\n{{\"body\":{},\"pos\":{},\"quat\":{}}}", c ? "," : "",
                    m.cam_bodyid[c], Array(m.cam_pos + 3 * c, 3),
                    Array(m.cam_quat + 4 * c, 4));
  }
  return fmt::format(
      "{{\"format\":\"hbird-model-geometry-1\",\"nq\":{},\"left_out\":{},"
      "\"bodies\":[{}],\n\"geoms\":[{}],\n\"cameras\":[{}]}}\n",
      m.nq, left_out, bodies, geoms, cameras);
}

std::string ModelGeometryJsonOf(const PlantSettings& plant) {
  return ModelGeometryJson(*Plant::Load(plant).model());
}

}  // namespace hbird
