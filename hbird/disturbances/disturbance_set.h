// The disturbances of a scenario, built once per campaign, with the seed
// each one uses in each trial: a repeating source gets the same seed every
// trial, a non-repeating one a new seed per trial; both are derived only
// from the scenario seed, the source's index and the trial number.
#ifndef HBIRD_DISTURBANCES_DISTURBANCE_SET_H_
#define HBIRD_DISTURBANCES_DISTURBANCE_SET_H_

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "hbird/disturbances/disturbance.h"
#include "hbird/scenario/scenario.h"

namespace hbird {

// SplitMix64-mixed seed of (scenario seed, stream, trial); trial 0 for a
// stream that repeats.
std::uint64_t DeriveSeed(std::uint64_t scenario_seed, std::uint64_t stream,
                         std::uint64_t trial);

// Streams of DeriveSeed: 0 is the measurement noise's, 1.. the disturbance
// sources' (in scenario order); these two are far beyond any source index.
inline constexpr std::uint64_t kInitialStateStream = std::uint64_t{1} << 40;
inline constexpr std::uint64_t kDisturbanceVariationStream =
    (std::uint64_t{1} << 40) + 1;

class DisturbanceSet {
 public:
  DisturbanceSet() = default;
  // `rotor_positions_m`: body axes from the pivot (for rotor drag);
  // `timestep_s`: the physics step at which Evaluate is called (the ILC
  // sample period comes from the scenario).
  DisturbanceSet(const Scenario& scenario,
                 const std::array<Eigen::Vector3d, 4>& rotor_positions_m,
                 double timestep_s);

  bool empty() const { return sources_.empty(); }
  // Seeds every source for `trial` (1-based) and draws the trial's scale
  // 1 + stand.disturbance_variation * n (n ~ N(0, 1), its own stream);
  // returns the sources' seeds.
  std::vector<std::uint64_t> BeginTrial(int trial);
  Wrench Evaluate(const BodyState& state);
  // This trial's factor on every source's wrench (1 without variation).
  double trial_scale() const { return trial_scale_; }

 private:
  std::uint64_t scenario_seed_ = 0;
  std::vector<std::unique_ptr<Disturbance>> sources_;
  std::vector<bool> repeating_;
  double variation_ = 0.0;
  double trial_scale_ = 1.0;
};

}  // namespace hbird

#endif  // HBIRD_DISTURBANCES_DISTURBANCE_SET_H_
