// A fit: the scenario keys `hbird fit` may change, the ranges they may take,
// and the measured convergence curve the simulation should match. The file
// is a scenario with a `fit:` section:
//
// clang-format off
//   fit:
//     parameters:            # dotted scenario paths (as for --set)
//       law.settings.r: {range: [1.0e-3, 10], log: true}
//       feedback.kp_nm_per_rad: {range: [0.05, 0.5], log: true, format: "[{}, {}, 0.2]"}
//       law.settings.q_growth: {range: [1, 3], start: 1.5}
//     target:
//       table: table4-noilc  # the paper's values built in (table3-gilc,
//                            # table3-noilc, table4-gilc, table4-noilc), or
//       # csv: rig_trials.csv  columns trial, error_2norm_<channel> (rad)
//       channel: pitch       # roll, pitch or yaw
//       trials: [1, 3, 7, 10]  # optional subset; the first is the reference
//       holdout_trials: [10]   # left out of the objective, then predicted
//       relative_uncertainty: 0.05  # 1-sigma of each measured norm
//                            # (default: the table's printed rounding; a
//                            # CSV states none unless given)
//     optimiser:
//       algorithm: bobyqa    # bobyqa, cobyla, neldermead, sbplx
//       max_evaluations: 60
//       seed: 1              # draws the starts after the first
//       starts: 1            # the first start is `start` or mid-range
//       tolerance: 1.0e-6    # relative change of the objective that stops
//     identifiability_threshold: 0.01
//     bootstrap: {replicas: 20, max_evaluations: 30}  # intervals; 0: off
//     allow_underdetermined: false  # true: fit >= as many parameters as
//                                   # fitted ratios (refused otherwise)
// clang-format on
//
// The objective is sum_k (ln(y_k / y_1) - ln(m_k / m_1))^2 over the target's
// trials k after its first (y: simulated, m: measured error 2-norm of the
// channel): ratios, so the reference amplitude and sample count drop out.
// `max_evaluations` is per start: every start (and every bootstrap replica)
// is an independent optimisation, so they can run in parallel and give the
// same result in any order.
#ifndef HBIRD_FIT_FIT_SPEC_H_
#define HBIRD_FIT_FIT_SPEC_H_

#include <cstdint>
#include <string>
#include <vector>

#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario.h"

namespace hbird {

struct FitParameter {
  std::string key;   // dotted scenario path
  double low = 0.0;  // range, in the key's unit
  double high = 1.0;
  bool log = false;    // searched in log(value)
  double start = 0.0;  // first start (mid-range unless given)
  std::string format;  // "{}" marks the number; empty: the number alone

  // Search coordinate t in [0, 1] <-> value.
  double ValueAt(double t) const;
  double CoordinateOf(double value) const;
  // "key=text" for the value.
  std::string Override(double value) const;
};

// A measured convergence curve: one channel's error 2-norm per trial.
struct FitTarget {
  std::string description;  // "paper Table 4, NO-ILC, e_theta" or the CSV
  std::string channel;      // roll, pitch or yaw
  std::vector<int> trials;  // ascending; trials[0] is the reference
  std::vector<double> error_2norm_rad;
  // Trials left out of the objective (never trials[0]); predicted only.
  std::vector<int> holdout_trials;
  // 1-sigma relative uncertainty of each measured norm (as error_2norm_rad);
  // empty when the target states none.
  std::vector<double> relative_uncertainty;
  std::string uncertainty_source;  // how it was stated

  bool IsHeldOut(int trial) const;
  // The ratios the objective fits: trials after the first, not held out.
  int FittedRatios() const;
};

struct FitSpec {
  std::string file;
  std::string text;                    // the file as read
  std::vector<std::string> overrides;  // --set, before every candidate's
  std::vector<FitParameter> parameters;
  FitTarget target;
  std::string algorithm = "bobyqa";
  int max_evaluations = 60;
  std::uint64_t seed = 1;
  int starts = 1;
  double tolerance = 1e-6;
  double identifiability_threshold = 0.01;
  int bootstrap_replicas = 0;  // 0: no bootstrap intervals
  int bootstrap_max_evaluations = 30;
  bool allow_underdetermined = false;
  int scenario_trials = 0;  // the base scenario's trials
};

// Leaves `trials` out of spec's objective (`--holdout-trials`, added to any
// fit.target.holdout_trials). Throws ScenarioError naming the file for a
// trial not in the target or the target's first (reference) trial.
void HoldOutTrials(FitSpec& spec, const std::vector<int>& trials);

// Refuses (ScenarioError, one line naming fit.parameters) a fit with at
// least as many parameters as fitted ratios unless allow_underdetermined.
void CheckFitIsPosed(const FitSpec& spec);

// Reads the fit section of `path`; the base scenario, and the scenario at
// every parameter's range ends, are parsed and validated. Throws
// ScenarioError (one line, FILE:LINE:COL: fit.KEY: what was expected).
FitSpec LoadFitSpec(const std::string& path,
                    const std::vector<std::string>& overrides,
                    LawRegistry& registry);

// The scenario for parameter values `values` (one per parameter).
Scenario FitScenario(const FitSpec& spec, const std::vector<double>& values,
                     LawRegistry& registry);

// Whether the file has a `fit:` section.
bool IsFitFile(const std::string& path);

}  // namespace hbird

#endif  // HBIRD_FIT_FIT_SPEC_H_
