// A scenario: everything one campaign needs, as plain values with defaults.
// Units are in the names. Parsed and validated by scenario_file.h.
#ifndef HBIRD_SCENARIO_H_
#define HBIRD_SCENARIO_H_

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace hbird {

using Vec3 = std::array<double, 3>;

enum class Integrator { kEuler, kRk4 };
enum class ModelSource { kAnalytic, kLinearised };
enum class Discretisation { kZeroOrderHold, kEuler };

// Physical plant: the MJCF file plus overrides of its documented parameters.
struct PlantSettings {
  std::string model_file;  // absolute after parsing (relative to the scenario)
  double timestep_s = 0.001;
  Integrator integrator = Integrator::kEuler;
  Vec3 com_offset_m = {0.0, 0.0, 0.0};  // CoM relative to the pivot, body axes
  // Negative = keep the value in the MJCF file.
  double joint_damping_nms_per_rad = -1.0;
  double joint_frictionloss_nm = -1.0;
  bool gyroscopic = true;            // rotor J_p * Omega coupling
  double motor_time_constant_s = 0.0;  // 0 = no lag
  // Total rotor thrust around which torques are mixed; negative = half of the
  // maximum (4 b Omega_max^2 / 2), which leaves equal up/down authority.
  double collective_thrust_n = -1.0;
  double tilt_limit_rad = 0.7;  // beyond this the trial is declared diverged (the MJCF stop is at 0.8)
};

struct TimingSettings {
  double sample_period_s = 0.01;  // ILC sample, input held (zero-order hold)
  double trial_length_s = 10.0;
};

// r(t) for one channel: zero, or one period of a sine switched on at start_s
// (value and slope jump at both ends: the paper's "non-smooth" reference).
struct ChannelReference {
  std::string type = "zero";  // "zero" | "sine"
  double amplitude_rad = 0.0;
  double start_s = 0.0;
  double period_s = 1.0;
};

struct ReferenceSettings {
  std::array<ChannelReference, 3> channels;  // roll, pitch, yaw
};

// Optional per-physics-step PD stabiliser about level attitude:
// tau = -kp * angle - kd * body_rate, added to the ILC torque.
struct FeedbackSettings {
  bool enabled = false;
  Vec3 kp_nm_per_rad = {0.0, 0.0, 0.0};
  Vec3 kd_nms_per_rad = {0.0, 0.0, 0.0};
};

// What the controller believes the plant is.
struct ControllerModelSettings {
  ModelSource source = ModelSource::kLinearised;
  Discretisation discretisation = Discretisation::kZeroOrderHold;  // analytic
  double relative_degree_tolerance = 1e-6;
};

struct LawSettings {
  std::string name = "norm-optimal";
  std::map<std::string, std::vector<double>> settings;
};

struct OutputSettings {
  std::string directory;  // default: runs/<scenario name>
  bool time_series = true;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string source_file;  // path the scenario was read from
  std::uint64_t seed = 0;
  int trials = 16;
  PlantSettings plant;
  TimingSettings timing;
  ReferenceSettings reference;
  FeedbackSettings feedback;
  ControllerModelSettings controller_model;
  LawSettings law;
  OutputSettings output;
};

inline constexpr std::array<const char*, 3> kChannelNames = {"roll", "pitch",
                                                             "yaw"};

}  // namespace hbird

#endif  // HBIRD_SCENARIO_H_
