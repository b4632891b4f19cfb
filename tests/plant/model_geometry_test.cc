// model_geometry.json against MuJoCo itself: the tree it exports, posed by
// a qpos with the same forward kinematics the report's player uses (body
// frame, then the joint about its anchor), puts every exported geom where
// mj_kinematics puts it; and what it leaves out, it counts.
#include "hbird/plant/model_geometry.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "hbird/plant/mujoco_handles.h"
#include "hbird/plant/plant.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using Json = nlohmann::json;

Eigen::Vector3d Vec(const Json& a) {
  return {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
}
// w x y z, as MuJoCo and the JSON hold them.
Eigen::Quaterniond Quat(const Json& a) {
  return Eigen::Quaterniond(a[0].get<double>(), a[1].get<double>(),
                            a[2].get<double>(), a[3].get<double>())
      .normalized();
}

TEST(ModelGeometryTest, ExportedTreePosesGeomsAsMuJoCoDoes) {
  const Plant plant = Plant::Load(testing::IdealPlantSettings());
  const mjModel* m = plant.model();
  const Json geometry = Json::parse(ModelGeometryJson(*m));
  ASSERT_EQ(geometry["format"], "hbird-model-geometry-1");
  ASSERT_EQ(geometry["nq"], m->nq);
  ASSERT_EQ(geometry["bodies"].size(), static_cast<std::size_t>(m->nbody));
  EXPECT_EQ(geometry["geoms"].size() + geometry["left_out"].get<std::size_t>(),
            static_cast<std::size_t>(m->ngeom));
  EXPECT_GE(geometry["geoms"].size(), 10u);  // floor, stand, hub, arms, ...
  EXPECT_EQ(geometry["cameras"].size(), static_cast<std::size_t>(m->ncam));

  // A tilted, yawed attitude of the stand's ball joint.
  const UniqueMjData data = MakeData(m);
  const Eigen::Quaterniond attitude =
      Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
      Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
      Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX());
  const int adr = plant.qpos_address();
  data->qpos[adr] = attitude.w();
  data->qpos[adr + 1] = attitude.x();
  data->qpos[adr + 2] = attitude.y();
  data->qpos[adr + 3] = attitude.z();
  mj_kinematics(m, data.get());

  // The player's forward kinematics, from the JSON alone.
  std::vector<Eigen::Isometry3d> world = {Eigen::Isometry3d::Identity()};
  for (std::size_t b = 1; b < geometry["bodies"].size(); ++b) {
    const Json& body = geometry["bodies"][b];
    Eigen::Isometry3d frame = world[body["parent"].get<int>()];
    frame.translate(Vec(body["pos"]));
    frame.rotate(Quat(body["quat"]));
    for (const Json& joint : body["joints"]) {
      ASSERT_EQ(joint["type"], "ball");  // the stand has one
      const int a = joint["qposadr"].get<int>();
      const Eigen::Vector3d anchor = Vec(joint["pos"]);
      frame.translate(anchor);
      frame.rotate(Eigen::Quaterniond(data->qpos[a], data->qpos[a + 1],
                                      data->qpos[a + 2], data->qpos[a + 3])
                       .normalized());
      frame.translate(-anchor);
    }
    world.push_back(frame);
  }
  // Geoms are exported in model order, skipping the left-out ones: match
  // them to MuJoCo's by body and local pose.
  int matched = 0;
  for (const Json& geom : geometry["geoms"]) {
    const int body = geom["body"].get<int>();
    const Eigen::Vector3d local = Vec(geom["pos"]);
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != body) continue;
      // Two arms share a centre: the local orientation tells them apart.
      const Eigen::Quaterniond mujoco_local(
          m->geom_quat[4 * g], m->geom_quat[4 * g + 1], m->geom_quat[4 * g + 2],
          m->geom_quat[4 * g + 3]);
      if ((Eigen::Map<const Eigen::Vector3d>(m->geom_pos + 3 * g) - local)
                  .norm() > 1e-12 ||
          mujoco_local.angularDistance(Quat(geom["quat"])) > 1e-9) {
        continue;
      }
      const Eigen::Vector3d expected(data->geom_xpos + 3 * g);
      EXPECT_LT((world[body] * local - expected).norm(), 1e-9) << "geom " << g;
      const Eigen::Matrix3d rotation =
          world[body].rotation() * Quat(geom["quat"]).toRotationMatrix();
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> xmat(
          data->geom_xmat + 9 * g);
      EXPECT_LT((rotation - xmat).norm(), 1e-9) << "geom " << g;
      ++matched;
      break;
    }
  }
  EXPECT_EQ(matched, static_cast<int>(geometry["geoms"].size()));
  // The hub is the MJCF's box, in its material's colour.
  bool hub = false;
  for (const Json& geom : geometry["geoms"]) {
    if (geom["type"] == "box" &&
        Vec(geom["size"]).isApprox(Eigen::Vector3d(0.045, 0.045, 0.012))) {
      hub = true;
      EXPECT_EQ(geom["rgba"].size(), 4u);
      EXPECT_GT(geom["rgba"][3].get<double>(), 0.0);
    }
  }
  EXPECT_TRUE(hub);
}

}  // namespace
}  // namespace hbird
