// A scenario: everything one campaign needs, as plain values with defaults.
// Units are in the names. Every key's name, rule, unit and description is in
// the schema (scenario_schema.h); scenario_file.h reads and validates files.
#ifndef HBIRD_SCENARIO_SCENARIO_H_
#define HBIRD_SCENARIO_SCENARIO_H_

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hbird/base/channels.h"
#include "hbird/base/vec3.h"
#include "hbird/reference/reference_settings.h"
#include "hbird/reference/tracking_settings.h"

namespace hbird {

enum class Integrator { kEuler, kRk4 };
enum class ModelSource { kAnalytic, kLinearised, kIdentified };

struct IdentifiedModel;  // identified_model_file.h
enum class Discretisation { kZeroOrderHold, kEuler };

// How the stand's joint friction is modelled (README: The stand).
enum class FrictionModel {
  // tau = -F_c tanh(omega / omega_s) per axis, applied by the plant through
  // qfrc_applied: as cheap as frictionless stepping, creeps below breakaway.
  kSmooth,
  // MuJoCo's dof_frictionloss constraints: sticks below breakaway, about
  // twice the cost of a step.
  kConstraint,
};

// Physical plant: the MJCF file plus overrides of its documented parameters.
// The stand's imperfections among them (CoM offset, joint damping and
// friction) take their defaults from stand.preset (StandSettings); the
// values here are the ideal stand's.
struct PlantSettings {
  std::string model_file;  // absolute after parsing (relative to the scenario)
  double timestep_s = 0.001;
  Integrator integrator = Integrator::kEuler;
  Vec3 com_offset_m = {0.0, 0.0, 0.0};  // CoM relative to the pivot, body axes
  // -1 = keep the value in the MJCF file (which has none: 0).
  double joint_damping_nms_per_rad = 0.0;
  double joint_frictionloss_nm = 0.0;  // Coulomb (breakaway) torque per axis
  FrictionModel friction_model = FrictionModel::kSmooth;
  // omega_s of the smooth model: the rate at which tanh reaches 76% of F_c.
  double friction_smoothing_radps = 0.005;
  bool gyroscopic = true;              // rotor J_p * Omega coupling
  double motor_time_constant_s = 0.0;  // 0 = no lag
  // -1 = the MJCF's ctrlrange (sqrt of its upper end).
  double omega_max_rad_s = -1.0;
  // Total rotor thrust around which torques are mixed; negative = hover,
  // m g from the model's own mass and gravity.
  double collective_thrust_n = -1.0;
  // Beyond this tilt the trial is declared diverged.
  double tilt_limit_rad = 0.7;

  bool operator==(const PlantSettings&) const = default;
};

// The stand as built: `preset` sets every imperfection key the file does not
// give (plant.com_offset_m, plant.joint_damping_nms_per_rad,
// plant.joint_frictionloss_nm, measurement.noise_std_rad,
// measurement.bias_rad and the trial-to-trial keys below); the resolved
// scenario.yaml lists the preset and every value (stand_preset.h).
enum class StandPreset { kIdeal, kRealistic };
struct StandSettings {
  StandPreset preset = StandPreset::kIdeal;
  // Initial-state scatter: each trial starts at angles and body rates drawn
  // from N(0, std^2) per axis, seeded per trial (the paper's assumption II
  // holds when both are zero).
  Vec3 initial_angle_std_rad = {0.0, 0.0, 0.0};
  Vec3 initial_rate_std_radps = {0.0, 0.0, 0.0};
  // Non-repeating part of every disturbance: its wrench is scaled by
  // 1 + disturbance_variation * n_k, n_k ~ N(0, 1) new each trial.
  double disturbance_variation = 0.0;

  bool operator==(const StandSettings&) const = default;
};

struct TimingSettings {
  double sample_period_s = 0.01;  // ILC sample, input held (zero-order hold)
  double trial_length_s = 10.0;

  bool operator==(const TimingSettings&) const = default;
};

// Optional per-physics-step PD stabiliser about level attitude:
// tau = -kp * angle - kd * body_rate, added to the ILC torque.
struct FeedbackSettings {
  bool enabled = false;
  Vec3 kp_nm_per_rad = {0.0, 0.0, 0.0};
  Vec3 kd_nms_per_rad = {0.0, 0.0, 0.0};

  bool operator==(const FeedbackSettings&) const = default;
};

// What the controller believes the plant is.
struct ControllerModelSettings {
  ModelSource source = ModelSource::kLinearised;
  Discretisation discretisation = Discretisation::kZeroOrderHold;  // analytic
  double relative_degree_tolerance = 1e-6;
  // source identified: the file `hbird identify` wrote (absolute after
  // reading) and its SHA-256, checked when given (docs/identify.md).
  std::string file;
  std::string file_sha256;
  // The file's model, read with the scenario; not a key. Equal files have
  // equal hashes, so equality compares the keys only.
  std::shared_ptr<const IdentifiedModel> identified;

  bool operator==(const ControllerModelSettings& other) const {
    return source == other.source && discretisation == other.discretisation &&
           relative_degree_tolerance == other.relative_degree_tolerance &&
           file == other.file && file_sha256 == other.file_sha256;
  }
};

// The true plant's departure from the nominal one (`plant`), which the
// controller's model is always built from. Identity by default. Applied to
// the true plant's own mjModel copy only (plant_perturbation.h).
struct PerturbationSettings {
  Vec3 inertia_scale = {1.0, 1.0, 1.0};  // body_inertia per body axis
  double mass_scale = 1.0;
  Vec3 com_offset_m = {0.0, 0.0, 0.0};    // added to plant.com_offset_m
  double thrust_coefficient_scale = 1.0;  // b in the rotors' gear
  double drag_coefficient_scale = 1.0;    // d in the rotors' gear
  double arm_length_scale = 1.0;          // rotor sites' distance from the hub
  // Negative = the nominal plant's value.
  double joint_damping_nms_per_rad = -1.0;
  double joint_frictionloss_nm = -1.0;
  double motor_time_constant_s = -1.0;
  int input_delay_samples = 0;  // the plant receives u(n - d)

  bool operator==(const PerturbationSettings&) const = default;
};

// An uncertainty set over the perturbation keys (`hbird robust`,
// docs/robustness.md): a box, one interval [low, high] per uncertain key,
// sampled on a grid of `points` values per interval (scale factors
// log-spaced, the others evenly). An empty list: the key keeps the value
// `perturbation` gives it. Empty everywhere: no set declared.
struct UncertaintySettings {
  std::vector<double> inertia_scale_roll;   // body x inertia factor
  std::vector<double> inertia_scale_pitch;  // body y
  std::vector<double> inertia_scale_yaw;    // body z
  // Roll and pitch scaled together (the frame is symmetric in x and y).
  std::vector<double> inertia_scale_roll_pitch;
  std::vector<double> mass_scale;
  std::vector<double> motor_time_constant_s;
  std::vector<double> com_offset_x_m;  // added to plant.com_offset_m
  std::vector<double> com_offset_y_m;
  std::vector<double> com_offset_z_m;
  int points = 9;              // grid values per interval, ends included
  int frequency_points = 256;  // omega in [0, pi] rad/sample, ends included

  bool operator==(const UncertaintySettings&) const = default;
  bool declared() const {
    return !inertia_scale_roll.empty() || !inertia_scale_pitch.empty() ||
           !inertia_scale_yaw.empty() || !inertia_scale_roll_pitch.empty() ||
           !mass_scale.empty() || !motor_time_constant_s.empty() ||
           !com_offset_x_m.empty() || !com_offset_y_m.empty() ||
           !com_offset_z_m.empty();
  }
};

struct LawSettings {
  std::string name = "norm-optimal";  // canonical (an alias is resolved)
  std::map<std::string, std::vector<double>> settings;
  // The words of the law's choice settings (SettingSpec::choices), filled by
  // the reader: settings holds the index, the resolved YAML the word.
  std::map<std::string, std::vector<std::string>> choices;

  bool operator==(const LawSettings&) const = default;
};

// One disturbance source (disturbance.h). Which fields apply depends on
// `type`; the scenario parser rejects the others.
enum class TorqueFrame { kBody, kWorld };
struct DisturbanceSettings {
  std::string type;  // a name in DisturbanceTypes() (disturbance_types.h)
  // true: the same realisation every trial (ILC can learn it); false: a new
  // seed each trial. Only random sources (dryden) differ between the two.
  bool repeating = true;
  // paper_gust: scale_nm * exp(-0.1 t) (sin t, cos t, 0) for 2 < t < 6 s.
  double scale_nm = 0.005;
  TorqueFrame frame = TorqueFrame::kBody;
  // rectangular_gust (RotorS): force_n (world axes) at application_point_m
  // (body axes, from the pivot) for start_s <= t < start_s + duration_s.
  Vec3 force_n = {0.0, 0.0, 0.0};
  Vec3 application_point_m = {0.0, 0.0, 0.0};
  double start_s = 2.0;
  double duration_s = 1.0;
  // one_minus_cosine: wind (world, m/s) ramping 0 -> peak over ramp_s as
  // (1 - cos(pi t / ramp_s)) / 2, holding for hold_s, ramping back down.
  Vec3 peak_wind_mps = {0.0, 0.0, 0.0};
  double ramp_s = 1.0;
  double hold_s = 1.0;
  // dryden (MIL-F-8785C low altitude): W20 from the severity (light 15 kt,
  // moderate 30 kt, severe 45 kt), at height_m, with the airspeed that sets
  // the filters' time constants floored at airspeed_floor_mps (a stand does
  // not move; the standard's filters need V > 0).
  std::string severity = "moderate";
  double height_m = 6.096;  // 20 ft, where W20 is defined
  double airspeed_floor_mps = 1.0;
  // constant_wind: wind (world, m/s); dryden adds its gusts to it too.
  Vec3 wind_mps = {0.0, 0.0, 0.0};

  bool operator==(const DisturbanceSettings&) const = default;
};

// How wind becomes force and torque on the vehicle.
struct AerodynamicsSettings {
  double air_density_kgpm3 = 1.225;  // ISA sea level
  // Body drag: 0.5 rho CdA |v| v at the centre of pressure. CdA is an
  // estimate for the Hummingbird's hub, battery and arms (about 0.1 x 0.06 m
  // frontal, Cd ~ 1.2, plus arms): order of magnitude, not measured.
  double drag_area_m2 = 0.01;
  Vec3 centre_of_pressure_m = {0.0, 0.0, 0.02};  // body axes, from the pivot
  // Rotor drag -|Omega| lambda v_perp per rotor (RotorS hummingbird.xacro,
  // rotor_drag_coefficient), in N per (m/s) per (rad/s).
  double rotor_drag_coefficient = 8.06428e-5;

  bool operator==(const AerodynamicsSettings&) const = default;
};

// What the ILC measures: the angles plus a constant bias and seeded Gaussian
// noise, delayed by whole ILC samples (the paper's stand has all three).
struct MeasurementSettings {
  Vec3 noise_std_rad = {0.0, 0.0, 0.0};
  Vec3 bias_rad = {0.0, 0.0, 0.0};  // constant offset of the estimate
  int delay_samples = 0;
  bool repeating = false;  // true: the same noise every trial

  bool operator==(const MeasurementSettings&) const = default;
};

// Videos of chosen trials (hbird run --render, hbird render): what a frame
// shows and how it is encoded. Frames are sampled on simulation time.
enum class RenderLayout { kSingle, kSideBySide };
inline constexpr int kLastTrial = -1;  // "last" in render.trials
// "events" in output.tracking_trials: every event's first trial.
inline constexpr int kEventTrials = -2;
struct RenderSettings {
  int width_px = 640;  // whole frame (side-by-side: two panes of half width)
  int height_px = 480;
  int fps = 30;
  std::string camera = "stand";  // an MJCF camera, or "free"
  bool shadows = true;
  bool reflections = true;
  std::vector<int> trials = {1, kLastTrial};        // 1-based, or kLastTrial
  RenderLayout layout = RenderLayout::kSideBySide;  // side-by-side: 2 trials

  bool operator==(const RenderSettings&) const = default;
};

struct OutputSettings {
  std::string directory;  // default: runs/<scenario name>
  bool time_series = true;
  // Trials tracking.png and error.png draw: 1-based, kLastTrial, kEventTrials.
  std::vector<int> tracking_trials = {1, kEventTrials, kLastTrial};

  bool operator==(const OutputSettings&) const = default;
};

// One entry of `events:`: trials from_trial..to_trial (0: to the last) fly
// the scenario with `set` applied (scenario_events.h). The campaign applies
// events between trials.
enum class EventModel {
  kFixed,    // the controller keeps the model it had (what a rig would do)
  kFollows,  // its model is rebuilt from the plant the event makes
};
struct EventAssignment {
  std::string key;         // a scenario key path, as for --set
  std::string value_yaml;  // its value, YAML (flow style)
  std::string location;    // "FILE:LINE:COL" of the key, for messages

  // Where it was written is not part of what it does.
  bool operator==(const EventAssignment& other) const {
    return key == other.key && value_yaml == other.value_yaml;
  }
};
struct EventSettings {
  std::string name;  // default: "event N" (1-based)
  int from_trial = 1;
  int to_trial = 0;  // last trial it applies to; 0 = to the end
  std::vector<EventAssignment> set;
  // At from_trial the input starts again from zero and the law is created
  // anew: learning starts over.
  bool reset_law = false;
  EventModel model = EventModel::kFixed;

  bool Covers(int trial) const {
    return trial >= from_trial && (to_trial == 0 || trial <= to_trial);
  }
  bool operator==(const EventSettings&) const = default;
};

// What reading the scenario had to tell the user without failing (a law
// changed by --set dropping the old law's settings, an old spelling). Not a
// setting: two scenarios compare equal whatever their notes say.
struct ReadNotes {
  std::vector<std::string> lines;
  // Where each key the file or an override set was written: path
  // ("feedback.kp_nm_per_rad", "...[0]") -> "FILE:LINE:COL" or "--set A"
  // (key_location.h), for messages about values found wrong after reading.
  std::map<std::string, std::string> where;

  bool operator==(const ReadNotes&) const { return true; }
};

struct Scenario {
  std::string name;
  std::string description;
  // The table of Foudeh et al. (2020) this scenario reproduces (3 or 4), or
  // 0: none. Decides the paper markers on the plots and report.html.
  int paper_table = 0;
  std::string source_file;  // path the scenario was read from
  std::uint64_t seed = 0;
  int trials = 16;
  // Law plugins (absolute paths) loaded when the scenario was read.
  std::vector<std::string> plugins;
  StandSettings stand;
  PlantSettings plant;
  TimingSettings timing;
  ReferenceSettings reference;
  TrackingSettings tracking;  // where tracking matters (default: everywhere)
  FeedbackSettings feedback;
  ControllerModelSettings controller_model;
  LawSettings law;
  PerturbationSettings perturbation;
  UncertaintySettings uncertainty;
  std::vector<DisturbanceSettings> disturbances;
  AerodynamicsSettings aerodynamics;
  MeasurementSettings measurement;
  RenderSettings render;
  OutputSettings output;
  ReadNotes notes;  // for the command to print as "hbird: note: ..."
  std::vector<EventSettings> events;

  bool operator==(const Scenario&) const = default;
};

}  // namespace hbird

#endif  // HBIRD_SCENARIO_SCENARIO_H_
