// The scenario schema: one field table per settings struct (scenario.h).
// Each Serialize(archive, settings) visits every key once, with its name,
// rule, unit and description; the archives that visit it read and validate
// a YAML document (scenario_reader), write the resolved YAML
// (scenario_emitter) and list the keys (scenario_keys). A new key is one
// line here. The order is the order of the resolved scenario.yaml.
#ifndef HBIRD_SCENARIO_SCENARIO_SCHEMA_H_
#define HBIRD_SCENARIO_SCENARIO_SCHEMA_H_

#include <array>
#include <string>
#include <vector>

#include "hbird/base/channels.h"
#include "hbird/scenario/disturbance_types.h"
#include "hbird/scenario/field_rules.h"
#include "hbird/scenario/scenario.h"
#include "hbird/scenario/shipped_files.h"

namespace hbird {
// The keys a reference term of `type` takes: the window keys and its own.
std::vector<std::string> ReferenceKeys(ReferenceType type);
}  // namespace hbird

namespace hbird {

inline constexpr int kMaxTrials = 10000;
inline constexpr int kMaxDelaySamples = 100000;
inline constexpr int kMinSidePx = 16;
inline constexpr int kMaxSidePx = 8192;  // the GL context may allow less

inline constexpr std::array<Choice<Integrator>, 2> kIntegratorChoices = {
    {{"euler", Integrator::kEuler}, {"rk4", Integrator::kRk4}}};
inline constexpr std::array<Choice<ModelSource>, 3> kModelSourceChoices = {
    {{"analytic", ModelSource::kAnalytic},
     {"linearised", ModelSource::kLinearised},
     {"identified", ModelSource::kIdentified}}};
inline constexpr std::array<Choice<Discretisation>, 2> kDiscretisationChoices =
    {{{"zoh", Discretisation::kZeroOrderHold},
      {"euler", Discretisation::kEuler}}};
inline constexpr std::array<Choice<RenderLayout>, 2> kLayoutChoices = {
    {{"single", RenderLayout::kSingle},
     {"side-by-side", RenderLayout::kSideBySide}}};
inline constexpr std::array<Choice<FrictionModel>, 2> kFrictionModelChoices = {
    {{"smooth", FrictionModel::kSmooth},
     {"constraint", FrictionModel::kConstraint}}};
inline constexpr std::array<Choice<StandPreset>, 2> kStandPresetChoices = {
    {{"ideal", StandPreset::kIdeal}, {"realistic", StandPreset::kRealistic}}};
// Foudeh et al. (2020) print their results in Table 3 (no disturbance) and
// Table 4 (the wind gust); 0 is written `none`.
inline constexpr std::array<Choice<int>, 3> kPaperTableChoices = {
    {{"none", 0}, {"3", 3}, {"4", 4}}};
inline constexpr std::array<Choice<TorqueFrame>, 2> kTorqueFrameChoices = {
    {{"body", TorqueFrame::kBody}, {"world", TorqueFrame::kWorld}}};

// From the one table of reference types (reference_settings.h).
inline constexpr std::array<Choice<ReferenceType>, kReferenceTypes.size()>
    kReferenceTypeChoices = [] {
      std::array<Choice<ReferenceType>, kReferenceTypes.size()> choices{};
      for (std::size_t i = 0; i < choices.size(); ++i) {
        choices[i] = {kReferenceTypes[i].name, kReferenceTypes[i].type};
      }
      return choices;
    }();
inline constexpr std::array<Choice<ChirpSweep>, 2> kChirpSweepChoices = {
    {{"linear", ChirpSweep::kLinear}, {"log", ChirpSweep::kLogarithmic}}};
inline constexpr std::array<Choice<EventModel>, 2> kEventModelChoices = {
    {{"fixed", EventModel::kFixed}, {"follows", EventModel::kFollows}}};
inline const std::vector<std::string>& DrydenSeverityNames() {
  static const std::vector<std::string> names = {"light", "moderate", "severe"};
  return names;
}

// Cross-field checks (scenario_checks.cc), run by the reader where listed.
void CheckScenarioName(Scenario* scenario, const Checker& checker);
void CheckTiming(Scenario* scenario, const Checker& checker);
void CheckTrackingTimes(Scenario* scenario, const Checker& checker);
void CheckLawName(LawSettings* law, const Checker& checker);
void CheckLawSettings(LawSettings* law, const Checker& checker);
void CheckRenderLayout(RenderSettings* render, const Checker& checker);
void DefaultOutputDirectory(Scenario* scenario, const Checker& checker);
void CheckModelFileExists(Scenario* scenario, const Checker& checker);
void NoteOpenStandUnderDisturbance(Scenario* scenario, const Checker& checker);
// stand.preset sets the keys it owns before they are read (stand_preset.h).
void ApplyStandPreset(StandSettings* stand, const Checker& checker);
void ApplyStandPresetElsewhere(Scenario* scenario, const Checker& checker);
void CheckUncertainty(UncertaintySettings* uncertainty, const Checker& checker);
// controller_model.source identified: its file read (relative to the
// scenario), its hash checked and its sample period and N against timing.
void ReadIdentifiedControllerModel(Scenario* scenario, const Checker& checker);

// Grid points of an uncertainty set above which `hbird robust` is refused
// (each point is one dense SVD of the 3N x 3N error map).
inline constexpr int kMaxUncertaintyGridPoints = 4096;

template <typename Archive>
void Serialize(Archive* a, PlantSettings* s) {
  a->Visit(Field("model_file", &s->model_file, ModelFileRule{kStandModelName},
                 "", "MJCF file of the stand, relative to the scenario file"));
  a->Visit(Field("timestep_s", &s->timestep_s, kPositive, "s", "physics step"));
  a->Visit(Field("integrator", &s->integrator,
                 ChoiceRule<Integrator>{kIntegratorChoices}, "",
                 "MuJoCo integrator"));
  a->Visit(Field("com_offset_m", &s->com_offset_m, kComOffset, "m",
                 "centre of mass relative to the pivot, body axes "
                 "(stand.preset)"));
  a->Visit(Field("joint_damping_nms_per_rad", &s->joint_damping_nms_per_rad,
                 kDampingOrKeep, "N m s/rad",
                 "stand joint viscous damping (stand.preset)"));
  a->Visit(Field("joint_frictionloss_nm", &s->joint_frictionloss_nm,
                 kFrictionTorqueOrKeep, "N m",
                 "stand joint dry friction, breakaway torque (stand.preset)"));
  a->Visit(Field("friction_model", &s->friction_model,
                 ChoiceRule<FrictionModel>{kFrictionModelChoices}, "",
                 "smooth (tanh torque) or constraint (MuJoCo frictionloss)"));
  a->Visit(Field("friction_smoothing_radps", &s->friction_smoothing_radps,
                 kPositive, "rad/s", "smooth friction: omega_s of tanh"));
  a->Visit(Field("gyroscopic", &s->gyroscopic, FlagRule{}, "",
                 "rotor gyroscopic coupling J_p * Omega"));
  a->Visit(Field("motor_time_constant_s", &s->motor_time_constant_s, kMotorLag,
                 "s", "first-order motor lag (0: none)"));
  a->Visit(Field("omega_max_rad_s", &s->omega_max_rad_s, kRotorSpeedOrModel,
                 "rad/s", "rotor speed limit (ctrlrange = [0, Omega_max^2])"));
  a->Visit(Field("collective_thrust_n", &s->collective_thrust_n,
                 kPositiveOrHover, "N",
                 "total thrust the torques are mixed around"));
  a->Visit(Field("tilt_limit_rad", &s->tilt_limit_rad, kTiltLimit, "rad",
                 "tilt beyond which a trial is declared diverged"));
}

template <typename Archive>
void Serialize(Archive* a, StandSettings* s) {
  a->Visit(Field("preset", &s->preset,
                 ChoiceRule<StandPreset>{kStandPresetChoices}, "",
                 "ideal or realistic: the default of every imperfection key"));
  a->Check(s, &ApplyStandPreset);
  a->Visit(Field("initial_angle_std_rad", &s->initial_angle_std_rad,
                 kInitialAngleStd, "rad",
                 "initial attitude scatter per trial (stand.preset)"));
  a->Visit(Field("initial_rate_std_radps", &s->initial_rate_std_radps,
                 kInitialRateStd, "rad/s",
                 "initial body-rate scatter per trial (stand.preset)"));
  a->Visit(Field("disturbance_variation", &s->disturbance_variation,
                 kNonNegative, "",
                 "non-repeating share of each disturbance (stand.preset)"));
}

template <typename Archive>
void Serialize(Archive* a, TimingSettings* s) {
  a->Visit(Field("sample_period_s", &s->sample_period_s, kPositive, "s",
                 "ILC sample period, a whole number of physics steps"));
  a->Visit(Field("trial_length_s", &s->trial_length_s, kPositive, "s",
                 "length of one trial"));
}

// One reference term; a term takes the window keys (type to taper_s) and
// its type's own (ReferenceTermKeys). The reader checks the term as a whole
// (CheckReferenceTerm) and reads a csv term's file.
template <typename Archive>
void Serialize(Archive* a, ReferenceTerm* s) {
  a->Visit(Field("type", &s->type,
                 ChoiceRule<ReferenceType>{kReferenceTypeChoices}, "",
                 "the shape (README: References)"));
  a->Visit(Field("start_s", &s->start_s, kNonNegative, "s",
                 "the term is zero before this time"));
  a->Visit(Field("end_s", &s->end_s, kPositiveOrInfinity, "s",
                 "the term is zero from this time on"));
  a->Visit(Field("taper_s", &s->taper_s, kNonNegative, "s",
                 "raised-cosine fade in after start_s and out before end_s"));
  a->Visit(Field("amplitude_rad", &s->amplitude_rad, kAnyNumber, "rad",
                 "size of the step, sine or chirp"));
  a->Visit(Field("rise_time_s", &s->rise_time_s, kPositive, "s",
                 "smooth step: time from 0 to the amplitude"));
  a->Visit(
      Field("rate_radps", &s->rate_radps, kAnyNumber, "rad/s", "ramp: slope"));
  a->Visit(Field("period_s", &s->period_s, kPositive, "s", "sine: period"));
  a->Visit(Field("periods", &s->periods, IntegerRule{1, 1000000}, "",
                 "sine: whole periods, then zero"));
  a->Visit(Field("amplitudes_rad", &s->amplitudes_rad, kAnyNumber, "rad",
                 "multi-sine: amplitude of each sine"));
  a->Visit(Field("frequencies_hz", &s->frequencies_hz, kNonNegative, "Hz",
                 "multi-sine: frequency of each sine"));
  a->Visit(Field("phases_rad", &s->phases_rad, kAnyNumber, "rad",
                 "multi-sine: phase of each sine (none: zero)"));
  a->Visit(Field("f0_hz", &s->f0_hz, kNonNegative, "Hz",
                 "chirp: frequency at start_s"));
  a->Visit(Field("f1_hz", &s->f1_hz, kNonNegative, "Hz",
                 "chirp: frequency after duration_s"));
  a->Visit(Field("sweep", &s->sweep, ChoiceRule<ChirpSweep>{kChirpSweepChoices},
                 "", "chirp: linear or log frequency sweep"));
  a->Visit(Field("duration_s", &s->duration_s, kPositive, "s",
                 "chirp: sweep time (then zero); minimum_jerk: move time"));
  a->Visit(Field("from_rad", &s->from_rad, kAnyNumber, "rad",
                 "minimum_jerk: start value"));
  a->Visit(Field("to_rad", &s->to_rad, kAnyNumber, "rad",
                 "minimum_jerk: end value, held after the move"));
  a->Visit(Field("times_s", &s->times_s, kNonNegative, "s",
                 "waypoints: times after start_s, increasing"));
  a->Visit(Field("values_rad", &s->values_rad, kAnyNumber, "rad",
                 "waypoints: value at each time, the last held"));
  a->Visit(Field("file", &s->file, TextRule{"a CSV file name"}, "",
                 "csv: trajectory file, relative to the scenario file"));
  a->Visit(Field("column", &s->column, TextRule{}, "",
                 "csv: column name without unit (default: the channel)"));
  a->Visit(Field("file_sha256", &s->file_sha256, TextRule{}, "",
                 "csv: SHA-256 of the file, checked when given"));
}

template <typename Archive>
void Serialize(Archive* a, ReferenceSettings* s) {
  for (std::size_t i = 0; i < kChannelNames.size(); ++i) {
    a->Visit(ChannelTerms(kChannelNames[i], &s->channels[i],
                          "r(t) of this channel: a term, or a list of terms "
                          "(their sum)"));
  }
}

// Point-to-point tracking (reference/tracking_settings.h): instants and
// windows per channel; CheckTrackingTimes checks them against the timing.
template <typename Archive>
void Serialize(Archive* a, TrackingPoint* s) {
  a->Visit(Field("t_s", &s->t_s, kNonNegative, "s",
                 "the instant (required), on the sample grid, in the trial"));
  a->Visit(Field("target_rad", &s->target_rad, TargetRule{}, "rad",
                 "the angle at t_s (reference: r(t_s))"));
  a->Visit(Field("weight", &s->weight, kNonNegative, "",
                 "how much this instant's error counts"));
}

template <typename Archive>
void Serialize(Archive* a, TrackingWindow* s) {
  a->Visit(Field("from_s", &s->from_s, kNonNegative, "s",
                 "first time the window covers (required)"));
  a->Visit(Field("to_s", &s->to_s, kNonNegative, "s",
                 "last time the window covers (required)"));
  a->Visit(Field("weight", &s->weight, kNonNegative, "",
                 "how much the error inside counts (target: the reference)"));
}

template <typename Archive>
void Serialize(Archive* a, ChannelTracking* s) {
  a->Visit(
      SectionList("points", &s->points, "instants: t_s, target_rad, weight"));
  a->Visit(
      SectionList("windows", &s->windows, "time spans: from_s, to_s, weight"));
}

template <typename Archive>
void Serialize(Archive* a, TrackingSettings* s) {
  for (std::size_t i = 0; i < kChannelNames.size(); ++i) {
    a->Visit(Section(kChannelNames[i], &s->channels[i],
                     "this channel's instants and windows"));
  }
}

template <typename Archive>
void Serialize(Archive* a, FeedbackSettings* s) {
  a->Visit(Field("enabled", &s->enabled, FlagRule{}, "",
                 "PD stabiliser about level attitude, every physics step"));
  a->Visit(Field("kp_nm_per_rad", &s->kp_nm_per_rad, kNonNegative, "N m/rad",
                 "proportional gain per axis"));
  a->Visit(Field("kd_nms_per_rad", &s->kd_nms_per_rad, kNonNegative,
                 "N m s/rad", "derivative gain per axis (body rates)"));
}

template <typename Archive>
void Serialize(Archive* a, ControllerModelSettings* s) {
  a->Visit(Field("source", &s->source,
                 ChoiceRule<ModelSource>{kModelSourceChoices}, "",
                 "the paper's analytic model, the MJCF linearised, or "
                 "identified from trial records (`hbird identify`, file)"));
  a->Visit(Field("discretisation", &s->discretisation,
                 ChoiceRule<Discretisation>{kDiscretisationChoices}, "",
                 "discretisation of the analytic model"));
  a->Visit(Field("relative_degree_tolerance", &s->relative_degree_tolerance,
                 kOpenUnitInterval, "",
                 "Markov parameters below this count as zero"));
  a->Visit(OptionalField("file", &s->file, TextRule{}, "",
                         "identified: the file `hbird identify` wrote, "
                         "relative to the scenario file"));
  a->Visit(OptionalField("file_sha256", &s->file_sha256, TextRule{}, "",
                         "identified: SHA-256 of the file, checked when "
                         "given"));
}

template <typename Archive>
void Serialize(Archive* a, LawSettings* s) {
  a->Visit(Field("name", &s->name, TextRule{}, "",
                 "learning law (see `hbird laws`)"));
  a->Check(s, &CheckLawName);
  a->Visit(Field("settings", &s->settings, LawSettingsRule{&s->choices}, "",
                 "the law's settings (see `hbird laws`), defaults filled in"));
  a->Check(s, &CheckLawSettings);
}

template <typename Archive>
void Serialize(Archive* a, PerturbationSettings* s) {
  a->Visit(Field("inertia_scale", &s->inertia_scale, kScale, "",
                 "body inertia factor per body axis"));
  a->Visit(Field("mass_scale", &s->mass_scale, kScale, "", "mass factor"));
  a->Visit(Field("com_offset_m", &s->com_offset_m, kComOffset, "m",
                 "added to plant.com_offset_m"));
  a->Visit(Field("thrust_coefficient_scale", &s->thrust_coefficient_scale,
                 kScale, "", "rotor thrust coefficient factor"));
  a->Visit(Field("drag_coefficient_scale", &s->drag_coefficient_scale, kScale,
                 "", "rotor drag coefficient factor"));
  a->Visit(Field("arm_length_scale", &s->arm_length_scale, kScale, "",
                 "rotor arm length factor"));
  a->Visit(Field("joint_damping_nms_per_rad", &s->joint_damping_nms_per_rad,
                 kDampingOrNominal, "N m s/rad", "stand joint damping"));
  a->Visit(Field("joint_frictionloss_nm", &s->joint_frictionloss_nm,
                 kFrictionTorqueOrNominal, "N m", "stand joint dry friction"));
  a->Visit(Field("motor_time_constant_s", &s->motor_time_constant_s,
                 kMotorLagOrNominal, "s", "motor lag"));
  a->Visit(Field("input_delay_samples", &s->input_delay_samples,
                 IntegerRule{0, kMaxDelaySamples}, "samples",
                 "the plant receives u(n - d)"));
}

template <typename Archive>
void Serialize(Archive* a, UncertaintySettings* s) {
  a->Visit(Field("inertia_scale_roll", &s->inertia_scale_roll, kScale, "",
                 "body x inertia factor [low, high] ([]: perturbation's)"));
  a->Visit(Field("inertia_scale_pitch", &s->inertia_scale_pitch, kScale, "",
                 "body y inertia factor [low, high] ([]: perturbation's)"));
  a->Visit(Field("inertia_scale_yaw", &s->inertia_scale_yaw, kScale, "",
                 "body z inertia factor [low, high] ([]: perturbation's)"));
  a->Visit(Field(
      "inertia_scale_roll_pitch", &s->inertia_scale_roll_pitch, kScale, "",
      "body x and y inertia, one factor [low, high] ([]: perturbation's)"));
  a->Visit(Field("mass_scale", &s->mass_scale, kScale, "",
                 "mass factor [low, high] ([]: perturbation's)"));
  a->Visit(Field("motor_time_constant_s", &s->motor_time_constant_s, kMotorLag,
                 "s", "motor lag [low, high] ([]: perturbation's)"));
  a->Visit(Field("com_offset_x_m", &s->com_offset_x_m, kComOffset, "m",
                 "CoM offset, body x [low, high] ([]: perturbation's)"));
  a->Visit(Field("com_offset_y_m", &s->com_offset_y_m, kComOffset, "m",
                 "CoM offset, body y [low, high] ([]: perturbation's)"));
  a->Visit(Field("com_offset_z_m", &s->com_offset_z_m, kComOffset, "m",
                 "CoM offset, body z [low, high] ([]: perturbation's)"));
  a->Visit(Field("points", &s->points, IntegerRule{2, 1025}, "",
                 "grid values per interval, ends included"));
  a->Visit(Field("frequency_points", &s->frequency_points,
                 IntegerRule{2, 100000}, "",
                 "gradient's frequency condition: omega values in [0, pi]"));
  a->Check(s, &CheckUncertainty);
}

template <typename Archive>
void Serialize(Archive* a, RenderSettings* s) {
  a->Visit(Field("width_px", &s->width_px,
                 IntegerRule{kMinSidePx, kMaxSidePx, true}, "px",
                 "frame width (side-by-side: two panes)"));
  a->Visit(Field("height_px", &s->height_px,
                 IntegerRule{kMinSidePx, kMaxSidePx, true}, "px",
                 "frame height"));
  a->Visit(Field("fps", &s->fps, IntegerRule{1, 240}, "1/s",
                 "frames per second of simulation time"));
  a->Visit(Field("camera", &s->camera, TextRule{"a camera name (or free)"}, "",
                 "an MJCF camera, or free"));
  a->Visit(Field("shadows", &s->shadows, FlagRule{}, "", "render shadows"));
  a->Visit(Field("reflections", &s->reflections, FlagRule{}, "",
                 "render reflections"));
  a->Visit(Field("trials", &s->trials, TrialListRule{}, "",
                 "trials to render, 1-based, or last"));
  a->Visit(Field("layout", &s->layout, ChoiceRule<RenderLayout>{kLayoutChoices},
                 "", "one trial per video, or two side by side"));
  a->Check(s, &CheckRenderLayout);
}

// Ordered so that each type's keys keep the order of disturbance_types.cc.
template <typename Archive>
void Serialize(Archive* a, DisturbanceSettings* s) {
  a->Visit(Field("type", &s->type, NameChoiceRule{&DisturbanceTypeNames}, "",
                 "the source (disturbance_types.h)"));
  a->Visit(Field("repeating", &s->repeating, FlagRule{}, "",
                 "the same realisation every trial (false: new seed each)"));
  a->Visit(Field("scale_nm", &s->scale_nm, kAnyNumber, "N m",
                 "paper gust torque scale"));
  a->Visit(Field("frame", &s->frame,
                 ChoiceRule<TorqueFrame>{kTorqueFrameChoices}, "",
                 "axes of the paper gust torque"));
  a->Visit(
      Field("force_n", &s->force_n, kAnyNumber, "N", "gust force, world axes"));
  a->Visit(Field("application_point_m", &s->application_point_m, kAnyNumber,
                 "m", "where the force acts, body axes from the pivot"));
  a->Visit(Field("peak_wind_mps", &s->peak_wind_mps, kAnyNumber, "m/s",
                 "peak gust wind, world axes"));
  a->Visit(
      Field("start_s", &s->start_s, kNonNegative, "s", "time the gust starts"));
  a->Visit(Field("duration_s", &s->duration_s, kPositive, "s",
                 "how long the force acts"));
  a->Visit(Field("ramp_s", &s->ramp_s, kPositive, "s",
                 "rise (and fall) time of the 1-cosine gust"));
  a->Visit(Field("hold_s", &s->hold_s, kNonNegative, "s",
                 "time the 1-cosine gust holds its peak"));
  a->Visit(Field("severity", &s->severity, NameChoiceRule{&DrydenSeverityNames},
                 "", "W20 of 15, 30 or 45 kt"));
  a->Visit(Field("height_m", &s->height_m, kDrydenHeight, "m",
                 "height above ground the turbulence is scaled for"));
  a->Visit(Field("airspeed_floor_mps", &s->airspeed_floor_mps, kPositive, "m/s",
                 "lowest airspeed the Dryden filters use"));
  a->Visit(Field("wind_mps", &s->wind_mps, kAnyNumber, "m/s",
                 "mean wind, world axes"));
}

template <typename Archive>
void Serialize(Archive* a, AerodynamicsSettings* s) {
  a->Visit(Field("air_density_kgpm3", &s->air_density_kgpm3, kPositive,
                 "kg/m^3", "air density"));
  a->Visit(Field("drag_area_m2", &s->drag_area_m2, kNonNegative, "m^2",
                 "body drag coefficient times area, CdA"));
  a->Visit(Field("centre_of_pressure_m", &s->centre_of_pressure_m, kAnyNumber,
                 "m", "where body drag acts, body axes from the pivot"));
  a->Visit(Field("rotor_drag_coefficient", &s->rotor_drag_coefficient,
                 kNonNegative, "N s/m per rad/s",
                 "rotor drag per rotor speed (RotorS)"));
}

template <typename Archive>
void Serialize(Archive* a, MeasurementSettings* s) {
  a->Visit(Field("noise_std_rad", &s->noise_std_rad, kNonNegative, "rad",
                 "Gaussian noise on the measured angles (stand.preset)"));
  a->Visit(Field("bias_rad", &s->bias_rad, kAnyNumber, "rad",
                 "constant bias of the measured angles (stand.preset)"));
  a->Visit(Field("delay_samples", &s->delay_samples,
                 IntegerRule{0, kMaxDelaySamples}, "samples",
                 "measurement delay in ILC samples"));
  a->Visit(Field("repeating", &s->repeating, FlagRule{}, "",
                 "the same noise every trial"));
}

template <typename Archive>
void Serialize(Archive* a, OutputSettings* s) {
  a->Visit(Field("directory", &s->directory,
                 TextRule{"a directory name", "runs/<name>"}, "",
                 "run directory"));
  a->Visit(Field("time_series", &s->time_series, FlagRule{}, "",
                 "write trial_NNN.csv"));
  a->Visit(Field("tracking_trials", &s->tracking_trials,
                 TrialListRule{/*events=*/true}, "",
                 "trials tracking.png and error.png draw, or last, events"));
}

template <typename Archive>
void Serialize(Archive* a, EventSettings* s) {
  a->Visit(Field("name", &s->name, TextRule{nullptr, "event N"}, "",
                 "a label for the trial log and the plots"));
  a->Visit(Field("from_trial", &s->from_trial, IntegerRule{1, kMaxTrials}, "",
                 "first trial the event applies to"));
  a->Visit(Field("to_trial", &s->to_trial, IntegerRule{0, kMaxTrials}, "",
                 "last trial it applies to; 0: to the end"));
  a->Visit(Field("set", &s->set, AssignmentsRule{}, "",
                 "scenario keys (as for --set) and their values"));
  a->Visit(Field("reset_law", &s->reset_law, FlagRule{}, "",
                 "at from_trial the input restarts from zero, the law anew"));
  a->Visit(Field("model", &s->model, ChoiceRule<EventModel>{kEventModelChoices},
                 "",
                 "fixed: the controller keeps its model; follows: rebuilt"));
}

template <typename Archive>
void Serialize(Archive* a, Scenario* s) {
  a->Visit(Field("name", &s->name, TextRule{nullptr, "the file's stem"}, "",
                 "scenario name, also the default run directory"));
  a->Check(s, &CheckScenarioName);
  a->Visit(Field("description", &s->description, TextRule{}, "", "free text"));
  a->Visit(Field("paper_table", &s->paper_table,
                 ChoiceRule<int>{kPaperTableChoices}, "",
                 "the paper table this reproduces: its values beside the "
                 "run's on the plots and report.html"));
  a->Visit(
      Field("seed", &s->seed, SeedRule{}, "", "seed of every random source"));
  a->Visit(Field("trials", &s->trials, IntegerRule{1, kMaxTrials}, "",
                 "trials in the campaign"));
  a->Visit(Field("plugins", &s->plugins, PluginListRule{}, "",
                 "law plugins (shared libraries), loaded before the law"));
  a->Visit(Section("stand", &s->stand,
                   "the stand's imperfections: a preset and its keys"));
  a->Check(s, &ApplyStandPresetElsewhere);
  a->Visit(Section("plant", &s->plant,
                   "the MJCF stand plus overrides of its parameters"));
  a->Visit(Section("timing", &s->timing, "ILC sampling and trial length"));
  a->Check(s, &CheckTiming);
  a->Visit(Section("reference", &s->reference, "r(t) per channel"));
  a->Visit(OptionalSection("tracking", &s->tracking,
                           "where tracking matters: instants and windows "
                           "per channel, the rest free (absent: the whole "
                           "trial)"));
  a->Check(s, &CheckTrackingTimes);
  a->Visit(Section("feedback", &s->feedback, "optional PD stabiliser"));
  a->Visit(Section("controller_model", &s->controller_model,
                   "what the controller believes the plant is"));
  a->Check(s, &ReadIdentifiedControllerModel);
  a->Visit(Section("law", &s->law, "the learning law"));
  a->Visit(Section("perturbation", &s->perturbation,
                   "the true plant relative to the nominal `plant`"));
  a->Visit(Section("uncertainty", &s->uncertainty,
                   "a box of true plants for `hbird robust`"));
  a->Visit(Section("render", &s->render, "hbird run --render, hbird render"));
  a->Visit(
      TypedList("disturbances", &s->disturbances, "wrench sources, summed"));
  a->Check(s, &NoteOpenStandUnderDisturbance);
  a->Visit(Section("aerodynamics", &s->aerodynamics,
                   "how wind becomes force and torque"));
  a->Visit(Section("measurement", &s->measurement,
                   "noise and delay on what the law learns from"));
  a->Visit(Section("output", &s->output, "what a run writes"));
  a->Check(s, &DefaultOutputDirectory);
  a->Visit(SectionList("events", &s->events,
                       "changes between trials (scenario_events.h)"));
  a->Visit(Ignored("sweep", "sweep section of sweep files (sweep_spec.h)"));
  a->Visit(Ignored("fit", "fit section of fit files (fit/fit_spec.h)"));
  a->Check(s, &CheckModelFileExists);  // last: it is about the machine
}

}  // namespace hbird

#endif  // HBIRD_SCENARIO_SCENARIO_SCHEMA_H_
