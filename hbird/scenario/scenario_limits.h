// Size bounds of a scenario, checked once it is read and before anything is
// allocated: sample and step counts that would overflow an int or exhaust
// memory are refused with the estimate and a way out, naming the key.
#ifndef HBIRD_SCENARIO_SCENARIO_LIMITS_H_
#define HBIRD_SCENARIO_SCENARIO_LIMITS_H_

#include <cstdint>

#include "hbird/scenario/scenario.h"

namespace hbird {

// ILC samples per trial, N = trial_length_s / sample_period_s: a trial's
// record is ~30 doubles per sample and its CSV ~600 bytes per sample.
inline constexpr std::int64_t kMaxSamplesPerTrial = 1'000'000;
// Physics steps per ILC sample, sample_period_s / plant.timestep_s.
inline constexpr std::int64_t kMaxStepsPerSample = 1'000'000;
// Physics steps per trial and per campaign (hours of MuJoCo time at ~1 us
// per step).
inline constexpr std::int64_t kMaxStepsPerTrial = 100'000'000;
inline constexpr std::int64_t kMaxStepsPerCampaign = 10'000'000'000;
// Memory of the dense norm-optimal solver (solver: dense): about four 3N x 3N
// matrices of doubles (G, Q^1/2 G, R + G^T Q G, its Cholesky factor).
inline constexpr std::int64_t kMaxDenseBytes = std::int64_t{4} << 30;
inline constexpr int kDenseMatrices = 4;

// Throws ScenarioError "FILE: KEY: what was expected, got what" for the
// first bound `scenario` exceeds.
void CheckScenarioLimits(const Scenario& scenario);

// Bytes the dense norm-optimal solver would allocate for N samples of the
// three channels.
double DenseSolverBytes(double num_samples);

}  // namespace hbird

#endif  // HBIRD_SCENARIO_SCENARIO_LIMITS_H_
