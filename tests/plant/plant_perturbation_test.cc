// The true plant of a mismatch study is its own edited copy of the nominal
// mjModel; the nominal model (and so the controller's model) never changes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hbird/plant/plant.h"
#include "hbird/scenario/scenario_file.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

TEST(PlantPerturbation, EditsItsOwnCopyAndLeavesTheNominalModelAlone) {
  const Plant nominal = Plant::Load(testing::IdealPlantSettings());
  const mjModel* n = nominal.model();
  const int body = nominal.body_id();
  const double ixx = n->body_inertia[3 * body];
  const double izz = n->body_inertia[3 * body + 2];
  const double mass = n->body_mass[body];
  const int rotor = nominal.actuator_ids()[0];
  const double thrust = n->actuator_gear[6 * rotor + 2];
  const double drag = n->actuator_gear[6 * rotor + 5];
  const int site = n->actuator_trnid[2 * rotor];
  const double arm_x = n->site_pos[3 * site];
  const double arm_z = n->site_pos[3 * site + 2];

  PerturbationSettings p;
  p.inertia_scale = {2.0, 3.0, 1.0};
  p.mass_scale = 1.5;
  p.com_offset_m = {0.0, 0.0, 0.001};
  p.thrust_coefficient_scale = 0.8;
  p.drag_coefficient_scale = 1.25;
  p.arm_length_scale = 1.1;
  p.joint_damping_nms_per_rad = 0.003;
  p.motor_time_constant_s = 0.0125;
  const Plant truth = Plant::Perturbed(nominal, p);
  const mjModel* t = truth.model();
  ASSERT_NE(t, n);
  EXPECT_DOUBLE_EQ(t->body_inertia[3 * body], 2.0 * ixx);
  EXPECT_DOUBLE_EQ(t->body_inertia[3 * body + 1], 3.0 * ixx);
  EXPECT_DOUBLE_EQ(t->body_inertia[3 * body + 2], izz);
  EXPECT_DOUBLE_EQ(t->body_mass[body], 1.5 * mass);
  EXPECT_DOUBLE_EQ(t->body_ipos[3 * body + 2], 0.001);
  EXPECT_DOUBLE_EQ(t->actuator_gear[6 * rotor + 2], 0.8 * thrust);
  EXPECT_DOUBLE_EQ(t->actuator_gear[6 * rotor + 5], 1.25 * drag);
  EXPECT_DOUBLE_EQ(t->site_pos[3 * site], 1.1 * arm_x);
  EXPECT_DOUBLE_EQ(t->site_pos[3 * site + 2], arm_z);  // rotor height kept
  EXPECT_DOUBLE_EQ(t->dof_damping[truth.dof_address()], 0.003);
  EXPECT_DOUBLE_EQ(truth.settings().motor_time_constant_s, 0.0125);
  // mj_setConst followed the edit.
  EXPECT_DOUBLE_EQ(t->body_subtreemass[body], 1.5 * mass);

  // The nominal model is untouched.
  EXPECT_DOUBLE_EQ(n->body_inertia[3 * body], ixx);
  EXPECT_DOUBLE_EQ(n->body_mass[body], mass);
  EXPECT_DOUBLE_EQ(n->actuator_gear[6 * rotor + 2], thrust);
  EXPECT_DOUBLE_EQ(n->site_pos[3 * site], arm_x);
  EXPECT_DOUBLE_EQ(nominal.settings().motor_time_constant_s, 0.0);
  // The mixer is the controller's (nominal) belief.
  EXPECT_EQ(truth.rotors().mixer(), nominal.rotors().mixer());
}

TEST(PlantPerturbation, ScenarioSectionParsesValidatesAndRoundTrips) {
  const std::string text =
      "plant: {model_file: " + testing::ShippedModelPath() +
      "}\nperturbation:\n  inertia_scale: [2, 2, 1]\n"
      "  input_delay_samples: 2\n  mass_scale: 1.2\n";
  const Scenario s = ParseScenario(text, "/tmp/p.yaml", testing::BuiltinLaws());
  EXPECT_EQ(s.perturbation.inertia_scale, (Vec3{2, 2, 1}));
  EXPECT_EQ(s.perturbation.input_delay_samples, 2);
  const Scenario again =
      ParseScenario(EmitResolved(s), "/tmp/p.yaml", testing::BuiltinLaws());
  EXPECT_EQ(again.perturbation, s.perturbation);
  EXPECT_EQ(EmitResolved(again), EmitResolved(s));
  try {
    ParseScenario(text, "/tmp/p.yaml", testing::BuiltinLaws(),
                  {"perturbation.inertia_scale=[1, 0, 1]"});
    FAIL() << "a zero inertia scale must be rejected";
  } catch (const ScenarioError& error) {
    EXPECT_THAT(std::string(error.what()),
                HasSubstr("perturbation.inertia_scale[1]"))
        << error.what();
  }
  EXPECT_THROW(ParseScenario(text, "/tmp/p.yaml", testing::BuiltinLaws(),
                             {"perturbation.input_delay_samples=-1"}),
               ScenarioError);
}

}  // namespace
}  // namespace hbird
