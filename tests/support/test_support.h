// Shared helpers for tests that load the shipped model.
#ifndef HBIRD_TESTS_TEST_SUPPORT_H_
#define HBIRD_TESTS_TEST_SUPPORT_H_

#include <string>

#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario.h"

namespace hbird::testing {

inline std::string ShippedModelPath() {
  return std::string(HBIRD_SOURCE_DIR) + "/models/hummingbird_stand.xml";
}

// scenarios/NAME.yaml in the source tree.
inline std::string ShippedScenarioPath(const std::string& name) {
  return std::string(HBIRD_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

// The head of a tiny campaign on the shipped model, for tests that sweep or
// fit: `trials` trials of 2 s at 20 ms (N = 100 per channel), sines on roll
// and pitch, the paper scenarios' PD loop, the analytic controller model.
// Callers append their law:, sweep: or fit: section.
inline std::string TinyCampaignYaml(const std::string& name, int trials) {
  return "name: " + name + "\ntrials: " + std::to_string(trials) +
         "\nplant: {model_file: " + ShippedModelPath() + "}\n" +
         R"(timing: {sample_period_s: 0.02, trial_length_s: 2.0}
reference:
  roll: {type: sine, amplitude_rad: 0.05, start_s: 0.2, period_s: 1.6}
  pitch: {type: sine, amplitude_rad: 0.05, start_s: 0.2, period_s: 1.6}
feedback: {enabled: true, kp_nm_per_rad: [0.2, 0.2, 0.2], kd_nms_per_rad: [0.065, 0.065, 0.085]}
controller_model: {source: analytic}
)";
}

// The shipped model with every effect the paper's analytic model lacks
// switched off (joint damping and friction, rotor gyroscopic torque).
inline PlantSettings IdealPlantSettings(
    Integrator integrator = Integrator::kEuler) {
  PlantSettings settings;
  settings.model_file = ShippedModelPath();
  settings.integrator = integrator;
  settings.joint_damping_nms_per_rad = 0.0;
  settings.joint_frictionloss_nm = 0.0;
  settings.gyroscopic = false;
  return settings;
}

// The built-in laws, for tests that read scenarios or run campaigns (one
// registry per test binary; tests that load plugins make their own).
inline LawRegistry& BuiltinLaws() {
  static LawRegistry registry = LawRegistry::Builtin();
  return registry;
}

}  // namespace hbird::testing

#endif  // HBIRD_TESTS_TEST_SUPPORT_H_
