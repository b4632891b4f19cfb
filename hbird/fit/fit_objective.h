// How well a simulated convergence curve matches a measured one: the
// residuals of the log error ratios, trial by trial, and their sum of
// squares (the objective `hbird fit` minimises).
#ifndef HBIRD_FIT_FIT_OBJECTIVE_H_
#define HBIRD_FIT_FIT_OBJECTIVE_H_

#include <string>
#include <vector>

#include "hbird/fit/fit_spec.h"
#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario.h"

namespace hbird {

// A residual a diverged or failed campaign gets at each trial: ln(1000), as
// if it missed every ratio by a factor of 1000 (bounded, so the optimiser
// can move away from it).
inline constexpr double kFailedLogResidual = 6.907755278982137;

struct TrialResidual {
  int trial = 0;
  double measured_ratio = 0.0;   // m_k / m_first
  double simulated_ratio = 0.0;  // y_k / y_first (NaN if not reached)
  double log_residual = 0.0;     // ln(simulated / measured)
  bool held_out = false;         // predicted, not in the objective
};

struct CurveFit {
  std::vector<double> simulated_2norm_rad;  // at the target's trials
  std::vector<TrialResidual> residuals;     // trials after the first
  double objective = 0.0;  // sum of log_residual^2 over fitted trials
  std::string failure;     // why the campaign did not give a curve, or empty
};

// The residuals of `simulated` (error 2-norms at target.trials, NaN where
// missing) against the target.
CurveFit CompareCurves(const FitTarget& target,
                       const std::vector<double>& simulated);

// Runs the scenario for target.trials.back() trials and compares its
// curve. Never throws for a failing campaign (failure says why).
CurveFit SimulateAndCompare(Scenario scenario, const LawRegistry& registry,
                            const FitTarget& target);

}  // namespace hbird

#endif  // HBIRD_FIT_FIT_OBJECTIVE_H_
