#include "hbird/disturbances/disturbance_set.h"

#include <random>
#include <stdexcept>

#include "hbird/base/splitmix64.h"
#include "hbird/disturbances/aerodynamic_model.h"
#include "hbird/disturbances/dryden_turbulence.h"
#include "hbird/disturbances/paper_gust.h"
#include "hbird/disturbances/rectangular_gust.h"
#include "hbird/disturbances/wind_disturbance.h"
#include "hbird/scenario/disturbance_types.h"

namespace hbird {
namespace {

Eigen::Vector3d ToVector(const Vec3& v) { return {v[0], v[1], v[2]}; }

std::unique_ptr<Disturbance> MakeSource(const DisturbanceSettings& s,
                                        const AerodynamicModel& aerodynamics,
                                        double timestep_s,
                                        double sample_period_s) {
  const DisturbanceType* type = FindDisturbanceType(s.type);
  if (type == nullptr) {
    throw std::invalid_argument("unknown disturbance type '" + s.type + "'");
  }
  std::unique_ptr<WindField> field;
  switch (type->kind) {
    case DisturbanceKind::kPaperGust:
      return std::make_unique<PaperGust>(s.scale_nm, s.frame);
    case DisturbanceKind::kRectangularGust:
      return std::make_unique<RectangularGust>(ToVector(s.force_n),
                                               ToVector(s.application_point_m),
                                               s.start_s, s.duration_s);
    case DisturbanceKind::kConstantWind:
      field = std::make_unique<ConstantWind>(ToVector(s.wind_mps));
      break;
    case DisturbanceKind::kOneMinusCosine:
      field = std::make_unique<OneMinusCosineGust>(
          ToVector(s.peak_wind_mps), s.start_s, s.ramp_s, s.hold_s);
      break;
    case DisturbanceKind::kDryden: {
      const DrydenIntensity intensity =
          LowAltitudeDryden(s.height_m, W20ForSeverity(s.severity));
      const double update_period_s = DrydenTurbulence::UpdatePeriod(
          intensity, s.airspeed_floor_mps, sample_period_s, timestep_s);
      field = std::make_unique<DrydenTurbulence>(
          intensity, s.airspeed_floor_mps, update_period_s,
          ToVector(s.wind_mps));
      break;
    }
  }
  // Wind fields act through the aerodynamic model.
  return std::make_unique<WindDisturbance>(std::move(field), aerodynamics);
}

}  // namespace

std::uint64_t DeriveSeed(std::uint64_t scenario_seed, std::uint64_t stream,
                         std::uint64_t trial) {
  return SplitMix64Mix(SplitMix64Mix(SplitMix64Mix(scenario_seed) ^ stream) ^
                       trial);
}

DisturbanceSet::DisturbanceSet(
    const Scenario& scenario,
    const std::array<Eigen::Vector3d, 4>& rotor_positions_m, double timestep_s)
    : scenario_seed_(scenario.seed),
      variation_(scenario.stand.disturbance_variation) {
  const AerodynamicModel aerodynamics(scenario.aerodynamics, rotor_positions_m);
  for (const DisturbanceSettings& settings : scenario.disturbances) {
    sources_.push_back(MakeSource(settings, aerodynamics, timestep_s,
                                  scenario.timing.sample_period_s));
    repeating_.push_back(settings.repeating);
  }
}

std::vector<std::uint64_t> DisturbanceSet::BeginTrial(int trial) {
  std::vector<std::uint64_t> seeds;
  for (std::size_t i = 0; i < sources_.size(); ++i) {
    // Stream 0 is the measurement noise's.
    const std::uint64_t seed =
        DeriveSeed(scenario_seed_, i + 1, repeating_[i] ? 0 : trial);
    sources_[i]->BeginTrial(seed);
    seeds.push_back(seed);
  }
  trial_scale_ = 1.0;
  if (variation_ > 0) {
    std::mt19937_64 rng(
        DeriveSeed(scenario_seed_, kDisturbanceVariationStream, trial));
    trial_scale_ += variation_ * std::normal_distribution<double>(0, 1)(rng);
  }
  return seeds;
}

Wrench DisturbanceSet::Evaluate(const BodyState& state) {
  Wrench total;
  for (const auto& source : sources_) total += source->Evaluate(state);
  if (trial_scale_ != 1.0) {
    total.force_n *= trial_scale_;
    total.torque_nm *= trial_scale_;
  }
  return total;
}

}  // namespace hbird
