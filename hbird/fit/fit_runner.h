// `hbird fit`: the scenario parameters that make the simulated convergence
// curve match a measured one (fit_spec.h), found by a derivative-free NLopt
// optimiser over each parameter's range (mapped to [0, 1], log or linear),
// from several seeded starts. Then what the data cannot determine:
//   - each parameter at both ends of its range with the others held (a
//     parameter whose whole range moves the objective less than the
//     threshold is "not identifiable" alone);
//   - jointly, the residual Jacobian's singular values in log-parameters
//     (fit_identifiability.h): condition number, undetermined combinations,
//     linearised intervals from the target's uncertainty;
//   - bootstrap intervals: the fit repeated against replicas of the target
//     drawn from its stated uncertainty (fit.bootstrap);
//   - every fitted value at a range end flagged (the range chose it);
//   - whether the starts agree, and the held-out trials predicted.
// Starts, replicas and the Jacobian's campaigns are independent: they run on
// `workers` threads and the result is the same for any number of workers.
//
// Output directory (default <output.directory>_fit):
//   fitted.yaml     the resolved scenario with the fitted values (hbird run)
//   fit.json        all of the above, residual per trial, evaluations
//   residuals.csv   trial, measured and fitted ratio, log residual, held out
#ifndef HBIRD_FIT_FIT_RUNNER_H_
#define HBIRD_FIT_FIT_RUNNER_H_

#include <iosfwd>
#include <string>
#include <vector>

#include "hbird/fit/fit_identifiability.h"
#include "hbird/fit/fit_objective.h"
#include "hbird/fit/fit_spec.h"
#include "hbird/laws/law_registry.h"

namespace hbird {

// Starts agree when every parameter of every start is within this fraction
// of the best start's value.
inline constexpr double kStartAgreement = 0.10;

struct FittedParameter {
  std::string key;
  double value = 0.0;
  double low = 0.0, high = 0.0;
  // max over the range ends of objective - best objective, the others held.
  double objective_spread = 0.0;
  bool identifiable = true;  // alone (the range-end check)
  std::string at_bound;      // "low", "high" or empty
  // 95% intervals (value units): linearised from the Jacobian (inf/0 when
  // unbounded; NaN when the target states no uncertainty) and bootstrap
  // percentiles (NaN without replicas).
  double linear_low = 0.0, linear_high = 0.0;
  double bootstrap_low = 0.0, bootstrap_high = 0.0;
  int bootstrap_at_bound = 0;  // replicas that ended at a range end
  double start_spread = 0.0;   // max |start value / best - 1|
};

// One optimisation: a start, or a bootstrap replica from the optimum.
struct OptimisationOutcome {
  std::vector<double> start_values;
  std::vector<double> values;  // its best point
  CurveFit best;
  int evaluations = 0;
  double first_objective = 0.0;
  std::string stop_reason;
};

struct FitResult {
  std::vector<FittedParameter> parameters;
  CurveFit best;                 // at the fitted values
  double start_objective = 0.0;  // at the first start
  int evaluations = 0;           // campaigns run by the optimiser (all starts)
  int identifiability_evaluations = 0;  // range ends and the Jacobian
  int bootstrap_evaluations = 0;
  int workers = 1;
  std::string algorithm;
  std::string stop_reason;  // NLopt's, of the best start
  std::vector<OptimisationOutcome> starts;
  int best_start = 0;
  bool starts_agree = true;
  std::vector<OptimisationOutcome> replicas;
  Eigen::MatrixXd jacobian;                   // fitted residuals x parameters
  std::vector<std::string> coordinate_names;  // "ln(key)" or "key"
  JointIdentifiability joint;
  std::string jacobian_note;  // a campaign of the Jacobian failed, or empty
  std::string fitted_yaml;    // EmitResolved of the fitted scenario
};

// Runs the fit; progress (evaluations, best objective) on `err` unless
// quiet. Throws ScenarioError for bad input (CheckFitIsPosed first),
// std::runtime_error otherwise.
FitResult RunFit(const FitSpec& spec, LawRegistry& registry, std::ostream& err,
                 bool quiet, int workers = 1);

// The same fit as independent processes (fit_tasks.h: a Slurm array): start
// `start` (0-based) from its seeded point; bootstrap replica `replica` from
// the optimum of `starts` (every start's outcome); then FinishFit, the rest
// (range ends, Jacobian, intervals) from every outcome, gives the FitResult
// RunFit gives. Throw as RunFit; std::invalid_argument for an index or a
// count the spec does not have.
OptimisationOutcome RunFitStart(const FitSpec& spec, LawRegistry& registry,
                                int start, std::ostream& err, bool quiet);
OptimisationOutcome RunFitReplica(
    const FitSpec& spec, LawRegistry& registry,
    const std::vector<OptimisationOutcome>& starts, int replica,
    std::ostream& err, bool quiet);
FitResult FinishFit(const FitSpec& spec, LawRegistry& registry,
                    std::vector<OptimisationOutcome> starts,
                    std::vector<OptimisationOutcome> replicas,
                    std::ostream& err, bool quiet, int workers = 1);

// Writes fitted.yaml, fit.json and residuals.csv into `directory` (locked;
// an earlier fit's files moved aside).
void WriteFitResults(const FitSpec& spec, const FitResult& result,
                     const std::string& directory);

// The result as the terminal shows it: values, bounds, intervals,
// identifiability, starts, residuals and held-out predictions.
std::string FitSummaryText(const FitSpec& spec, const FitResult& result);

}  // namespace hbird

#endif  // HBIRD_FIT_FIT_RUNNER_H_
