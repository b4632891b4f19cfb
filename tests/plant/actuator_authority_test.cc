// The actuator about hover: the default collective holds the vehicle's
// weight, and the torque authority the mixer gives about it matches the
// hand calculation from l, b, d and Omega_max.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "hbird/plant/plant.h"
#include "tests/support/hummingbird_values.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

using testing::kArm;
using testing::kGravity;
using testing::kMass;
using testing::kMomentConstant;
using testing::kOmegaMax;
using testing::kThrust;

TEST(ActuatorAuthorityTest, DefaultCollectiveIsHoverWithinOnePercent) {
  const Plant plant = Plant::Load(testing::IdealPlantSettings());
  const double weight = kMass * kGravity;  // 5.366 N
  EXPECT_NEAR(plant.collective_thrust_n(), weight, 0.01 * weight);
  // Each rotor at sqrt(m g / (4 b)) = 396 rad/s, AscTec command ~72.
  const double hover_speed = std::sqrt(weight / (4 * kThrust));
  EXPECT_NEAR(hover_speed, 396.2, 0.1);
  const Eigen::Vector4d trim = plant.TrimControl();
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(std::sqrt(trim[i]), hover_speed, 1e-6 * hover_speed);
  }
}

TEST(ActuatorAuthorityTest, AuthorityAboutHoverIsTheHandCalculation) {
  const Plant plant = Plant::Load(testing::IdealPlantSettings());
  const double w_hover = kMass * kGravity / (4 * kThrust);  // (rad/s)^2
  const double w_max = kOmegaMax * kOmegaMax;
  ASSERT_LT(w_hover, w_max - w_hover);  // a rotor reaches 0 before the top
  // Roll (pitch): rotors 2 and 4 move by -+t / (2 l b); rotor 4 reaches 0
  // at t = 2 l b W_h = l m g / 2 = 0.4507 N m.
  const double roll = 2 * kArm * kThrust * w_hover;
  EXPECT_NEAR(roll, kArm * kMass * kGravity / 2, 1e-12);
  // Yaw: the four rotors move by +-t / (4 d); the counter-rotating pair
  // reaches 0 at t = 4 d W_h = k_m m g = 0.0859 N m.
  const double yaw = 4 * kMomentConstant * kThrust * w_hover;
  const Eigen::Vector3d authority = plant.TorqueAuthority();
  EXPECT_NEAR(authority[0], roll, 1e-6 * roll);
  EXPECT_NEAR(authority[1], roll, 1e-6 * roll);
  EXPECT_NEAR(authority[2], yaw, 1e-6 * yaw);
  // At the authority the mixer puts one rotor at exactly 0 and none above
  // Omega_max^2; the torque it makes is the one asked for.
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d tau = authority[axis] * Eigen::Vector3d::Unit(axis);
    const Eigen::Vector4d w =
        plant.rotors().Mix(plant.collective_thrust_n(), tau);
    EXPECT_NEAR(w.minCoeff(), 0.0, 1e-6 * w_hover) << "axis " << axis;
    EXPECT_LE(w.maxCoeff(), w_max);
    EXPECT_NEAR((plant.rotors().Torque(w) - tau).norm(), 0.0, 1e-12);
  }
}

TEST(ActuatorAuthorityTest, OmegaMaxOverrideSetsTheCtrlrange) {
  PlantSettings settings = testing::IdealPlantSettings();
  settings.omega_max_rad_s = 900.6;  // AscTec command 200: 8600 rpm
  const Plant plant = Plant::Load(settings);
  EXPECT_DOUBLE_EQ(plant.rotors().omega_max_rad_s(), 900.6);
  for (int a : plant.actuator_ids()) {
    EXPECT_DOUBLE_EQ(plant.model()->actuator_ctrlrange[2 * a + 1],
                     900.6 * 900.6);
  }
}

TEST(ActuatorAuthorityTest, PaperLiteralOmegaMaxCannotHoverAndSaysSo) {
  // Table 2's 200 read as rad/s: 4 b 200^2 = 1.37 N, a quarter of m g.
  PlantSettings settings = testing::IdealPlantSettings();
  settings.omega_max_rad_s = 200.0;
  try {
    Plant::Load(settings);
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr("1.368 N")) << what;
    EXPECT_THAT(what, HasSubstr("plant.omega_max_rad_s")) << what;
    EXPECT_THAT(what, HasSubstr("at least 396")) << what;
    EXPECT_THAT(what, Not(HasSubstr("\n")));
  }
}

}  // namespace
}  // namespace hbird
