#include "hbird/fit/fit_runner.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <nlopt.hpp>
#include <ostream>
#include <stdexcept>
#include <thread>

#include "hbird/base/progress_bar.h"
#include "hbird/base/splitmix64.h"
#include "hbird/scenario/scenario_emitter.h"

namespace hbird {
namespace {

// Step of the Jacobian's central differences, in ln(value): 2%.
constexpr double kLogStep = 0.02;
// A fitted value this close to a range end (search coordinate) is at it.
constexpr double kBoundTolerance = 1e-3;

nlopt::algorithm AlgorithmOf(const std::string& name, int dimensions) {
  // NLopt's BOBYQA needs a quadratic model of at least two variables.
  if (name == "bobyqa") {
    return dimensions >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_COBYLA;
  }
  if (name == "cobyla") return nlopt::LN_COBYLA;
  if (name == "neldermead") return nlopt::LN_NELDERMEAD;
  return nlopt::LN_SBPLX;
}

std::string StopReason(nlopt::result result) {
  switch (result) {
    case nlopt::MAXEVAL_REACHED:
      return "max_evaluations reached";
    case nlopt::FTOL_REACHED:
      return "objective tolerance reached";
    case nlopt::XTOL_REACHED:
      return "parameter tolerance reached";
    case nlopt::STOPVAL_REACHED:
      return "objective 0 reached";
    case nlopt::SUCCESS:
      return "converged";
    default:
      return fmt::format("NLopt result {}", static_cast<int>(result));
  }
}

// Runs `job(i)` for i in [0, count) on up to `workers` threads. Each job
// writes only its own slot, so the results do not depend on the order.
template <typename Job>
void ForEachInParallel(int count, int workers, const Job& job) {
  workers = std::max(1, std::min(workers, count));
  std::atomic<int> next{0};
  std::mutex error_mutex;
  std::exception_ptr first_error;
  auto loop = [&] {
    for (int i = next++; i < count; i = next++) {
      try {
        job(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!first_error) first_error = std::current_exception();
      }
    }
  };
  if (workers == 1) {
    loop();
  } else {
    std::vector<std::jthread> pool;
    for (int w = 0; w < workers; ++w) pool.emplace_back(loop);
  }  // joins
  if (first_error) std::rethrow_exception(first_error);
}

// Campaigns for candidate values: scenarios parsed one at a time (the
// registry is not for concurrent parsing), campaigns run concurrently.
class Campaigns {
 public:
  Campaigns(const FitSpec& spec, LawRegistry& registry, ProgressBar& progress)
      : spec_(spec), registry_(registry), progress_(progress) {}

  std::vector<double> Values(const std::vector<double>& t) const {
    std::vector<double> values;
    for (std::size_t i = 0; i < t.size(); ++i) {
      values.push_back(spec_.parameters[i].ValueAt(t[i]));
    }
    return values;
  }

  CurveFit Run(const std::vector<double>& values, const FitTarget& target) {
    Scenario scenario = [&] {
      const std::lock_guard<std::mutex> lock(parse_mutex_);
      return FitScenario(spec_, values, registry_);
    }();
    CurveFit fit = SimulateAndCompare(std::move(scenario), registry_, target);
    progress_.Advance(1, fit.failure.empty() ? std::string_view{}
                                             : std::string_view{fit.failure});
    return fit;
  }

 private:
  const FitSpec& spec_;
  LawRegistry& registry_;
  ProgressBar& progress_;
  std::mutex parse_mutex_;
};

// One NLopt run against `target` from `start` (search coordinates).
class Optimisation {
 public:
  Optimisation(Campaigns& campaigns, const FitTarget& target)
      : campaigns_(campaigns), target_(target) {}

  OptimisationOutcome Run(const FitSpec& spec, const std::vector<double>& start,
                          int budget) {
    const int n = static_cast<int>(start.size());
    nlopt::opt opt(AlgorithmOf(spec.algorithm, n), static_cast<unsigned>(n));
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_min_objective(&Optimisation::Objective, this);
    opt.set_maxeval(budget);
    opt.set_ftol_rel(spec.tolerance);
    opt.set_stopval(0.0);
    opt.set_initial_step(std::vector<double>(n, 0.2));
    OptimisationOutcome outcome;
    outcome.start_values = campaigns_.Values(start);
    std::vector<double> t = start;
    double value = 0.0;
    try {
      outcome.stop_reason = StopReason(opt.optimize(t, value));
    } catch (const nlopt::roundoff_limited&) {
      outcome.stop_reason = "round-off limited (best point kept)";
    }
    outcome.values = campaigns_.Values(best_t_);
    outcome.best = best_;
    outcome.evaluations = evaluations_;
    outcome.first_objective = first_objective_;
    return outcome;
  }

 private:
  static double Objective(const std::vector<double>& t, std::vector<double>&,
                          void* data) {
    auto& self = *static_cast<Optimisation*>(data);
    CurveFit fit = self.campaigns_.Run(self.campaigns_.Values(t), self.target_);
    const double objective = fit.objective;
    if (self.evaluations_++ == 0) self.first_objective_ = objective;
    if (self.best_t_.empty() || objective < self.best_.objective) {
      self.best_ = std::move(fit);
      self.best_t_ = t;
    }
    return objective;
  }

  Campaigns& campaigns_;
  const FitTarget& target_;
  CurveFit best_;
  std::vector<double> best_t_;
  int evaluations_ = 0;
  double first_objective_ = 0.0;
};

double StandardNormal(SplitMix64& draws) {  // Box-Muller
  const double u1 = 1.0 - draws.Uniform();  // in (0, 1]
  const double u2 = draws.Uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

// Replica b of the target: each measured norm times exp(u_k z_k).
FitTarget BootstrapTarget(const FitTarget& target, std::uint64_t seed, int b) {
  SplitMix64 draws(seed ^ (0x9E3779B97F4A7C15ull * (b + 1)));
  FitTarget replica = target;
  for (std::size_t k = 0; k < replica.error_2norm_rad.size(); ++k) {
    replica.error_2norm_rad[k] *=
        std::exp(target.relative_uncertainty[k] * StandardNormal(draws));
  }
  return replica;
}

double Quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const double at = q * (values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(at));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (at - below) * (values[above] - values[below]);
}

std::vector<double> FittedResiduals(const CurveFit& fit) {
  std::vector<double> r;
  for (const TrialResidual& residual : fit.residuals) {
    if (!residual.held_out) r.push_back(residual.log_residual);
  }
  return r;
}

// The Jacobian of the fitted residuals in c_j = ln(value_j) (the value when
// it is not positive) by central differences, one-sided at a range end.
void FillJacobian(const FitSpec& spec, Campaigns& campaigns, int workers,
                  const std::vector<double>& best_values, const CurveFit& best,
                  FitResult& result) {
  const int n = static_cast<int>(spec.parameters.size());
  struct Probe {
    int parameter;
    double value;
    double coordinate_step;  // signed
  };
  std::vector<Probe> probes;
  for (int j = 0; j < n; ++j) {
    const FitParameter& p = spec.parameters[j];
    const double v = best_values[j];
    const bool log = v > 0.0;
    result.coordinate_names.push_back(log ? "ln(" + p.key + ")" : p.key);
    for (const double sign : {+1.0, -1.0}) {
      const double step =
          log ? sign * kLogStep : sign * kLogStep * (p.high - p.low);
      const double moved = log ? v * std::exp(step) : v + step;
      if (moved < p.low || moved > p.high) continue;  // one-sided there
      probes.push_back({j, moved, step});
    }
  }
  std::vector<CurveFit> fits(probes.size());
  ForEachInParallel(static_cast<int>(probes.size()), workers, [&](int i) {
    std::vector<double> values = best_values;
    values[probes[i].parameter] = probes[i].value;
    fits[i] = campaigns.Run(values, spec.target);
  });
  result.identifiability_evaluations += static_cast<int>(probes.size());
  const std::vector<double> r0 = FittedResiduals(best);
  result.jacobian =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(r0.size()), n);
  for (int j = 0; j < n; ++j) {
    std::vector<std::size_t> mine;
    for (std::size_t i = 0; i < probes.size(); ++i) {
      if (probes[i].parameter == j) mine.push_back(i);
    }
    for (const std::size_t i : mine) {
      if (!fits[i].failure.empty() && result.jacobian_note.empty()) {
        result.jacobian_note = fmt::format(
            "the campaign at {} = {:.6g} failed ({}): its column is a "
            "penalty, not a derivative",
            spec.parameters[j].key, probes[i].value, fits[i].failure);
      }
    }
    if (mine.empty()) {  // range narrower than a step: no derivative
      if (result.jacobian_note.empty()) {
        result.jacobian_note = fmt::format(
            "{}'s range is narrower than the {}% step: its column is 0",
            spec.parameters[j].key, 100 * kLogStep);
      }
      continue;
    }
    const std::vector<double> r_a = FittedResiduals(fits[mine[0]]);
    if (mine.size() == 2) {
      const std::vector<double> r_b = FittedResiduals(fits[mine[1]]);
      for (std::size_t k = 0; k < r0.size(); ++k) {
        result.jacobian(k, j) =
            (r_a[k] - r_b[k]) /
            (probes[mine[0]].coordinate_step - probes[mine[1]].coordinate_step);
      }
    } else {
      for (std::size_t k = 0; k < r0.size(); ++k) {
        result.jacobian(k, j) =
            (r_a[k] - r0[k]) / probes[mine[0]].coordinate_step;
      }
    }
  }
}

// Start 1 at `start` (mid-range by default); the others seeded draws, all
// drawn at once (the same starts for any worker count or task split).
std::vector<std::vector<double>> StartPoints(const FitSpec& spec) {
  SplitMix64 draws(spec.seed);
  std::vector<std::vector<double>> starts;
  std::vector<double> first;
  for (const FitParameter& p : spec.parameters) {
    first.push_back(p.CoordinateOf(p.start));
  }
  starts.push_back(first);
  for (int s = 1; s < spec.starts; ++s) {
    std::vector<double> t(spec.parameters.size());
    for (double& coordinate : t) coordinate = draws.Uniform();
    starts.push_back(t);
  }
  return starts;
}

// The first start with the least objective.
int BestStart(const std::vector<OptimisationOutcome>& starts) {
  int best = 0;
  for (std::size_t s = 0; s < starts.size(); ++s) {
    if (starts[s].best.objective < starts[best].best.objective) {
      best = static_cast<int>(s);
    }
  }
  return best;
}

// The optimum in search coordinates: where the replicas start.
std::vector<double> BestCoordinates(
    const FitSpec& spec, const std::vector<OptimisationOutcome>& starts) {
  const std::vector<double>& values = starts[BestStart(starts)].values;
  std::vector<double> t;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    t.push_back(spec.parameters[i].CoordinateOf(values[i]));
  }
  return t;
}

OptimisationOutcome RunStart(const FitSpec& spec, Campaigns& campaigns,
                             const std::vector<double>& start) {
  Optimisation optimisation(campaigns, spec.target);
  return optimisation.Run(spec, start, spec.max_evaluations);
}

OptimisationOutcome RunReplica(const FitSpec& spec, Campaigns& campaigns,
                               const std::vector<double>& optimum, int b) {
  const FitTarget target = BootstrapTarget(spec.target, spec.seed, b);
  Optimisation optimisation(campaigns, target);
  return optimisation.Run(spec, optimum, spec.bootstrap_max_evaluations);
}

ProgressBar FitProgress(std::ostream& err, int campaigns, bool quiet) {
  return ProgressBar(err, campaigns, "campaigns", StderrIsTerminal(),
                     ProgressBar::OffTerminal::kLinePerStep, quiet);
}

// Everything after the starts and replicas: each parameter at its range
// ends, the Jacobian and the intervals, the fitted scenario.
FitResult Finish(const FitSpec& spec, LawRegistry& registry,
                 Campaigns& campaigns, std::vector<OptimisationOutcome> starts,
                 std::vector<OptimisationOutcome> replicas, int workers) {
  const int n = static_cast<int>(spec.parameters.size());
  FitResult result;
  result.workers = std::max(1, workers);
  result.algorithm = nlopt::algorithm_name(AlgorithmOf(spec.algorithm, n));
  result.starts = std::move(starts);
  result.replicas = std::move(replicas);
  result.best_start = BestStart(result.starts);
  for (const OptimisationOutcome& s : result.starts) {
    result.evaluations += s.evaluations;
  }
  const OptimisationOutcome& best = result.starts[result.best_start];
  result.start_objective = result.starts[0].first_objective;
  result.best = best.best;
  result.stop_reason = best.stop_reason;
  const std::vector<double>& best_values = best.values;
  const std::vector<double> best_t = BestCoordinates(spec, result.starts);
  // Each parameter alone at both ends of its range.
  std::vector<CurveFit> ends(2 * n);
  ForEachInParallel(2 * n, result.workers, [&](int i) {
    std::vector<double> values = best_values;
    values[i / 2] = spec.parameters[i / 2].ValueAt(i % 2 == 0 ? 0.0 : 1.0);
    ends[i] = campaigns.Run(values, spec.target);
  });
  result.identifiability_evaluations = 2 * n;
  for (int i = 0; i < n; ++i) {
    const FitParameter& p = spec.parameters[i];
    FittedParameter fitted;
    fitted.key = p.key;
    fitted.value = best_values[i];
    fitted.low = p.low;
    fitted.high = p.high;
    for (int end = 0; end < 2; ++end) {
      fitted.objective_spread =
          std::max(fitted.objective_spread,
                   ends[2 * i + end].objective - result.best.objective);
    }
    fitted.identifiable =
        fitted.objective_spread >= spec.identifiability_threshold;
    if (best_t[i] <= kBoundTolerance) fitted.at_bound = "low";
    if (best_t[i] >= 1.0 - kBoundTolerance) fitted.at_bound = "high";
    for (const OptimisationOutcome& s : result.starts) {
      fitted.start_spread =
          std::max(fitted.start_spread,
                   std::abs(s.values[i] - fitted.value) /
                       std::max(std::abs(fitted.value),
                                std::numeric_limits<double>::min()));
    }
    if (fitted.start_spread > kStartAgreement) result.starts_agree = false;
    result.parameters.push_back(fitted);
  }

  // Jointly: the Jacobian's singular values and the linearised intervals.
  FillJacobian(spec, campaigns, result.workers, best_values, result.best,
               result);
  Eigen::MatrixXd covariance;
  if (!spec.target.relative_uncertainty.empty()) {
    std::vector<double> u{spec.target.relative_uncertainty[0]};
    for (std::size_t k = 1; k < spec.target.trials.size(); ++k) {
      if (!spec.target.IsHeldOut(spec.target.trials[k])) {
        u.push_back(spec.target.relative_uncertainty[k]);
      }
    }
    covariance = LogRatioCovariance(u);
  }
  const std::vector<double> r0 = FittedResiduals(result.best);
  result.joint =
      AnalyseJacobian(result.jacobian, result.coordinate_names, covariance,
                      Eigen::Map<const Eigen::VectorXd>(
                          r0.data(), static_cast<Eigen::Index>(r0.size())),
                      spec.identifiability_threshold);
  for (int i = 0; i < n; ++i) {
    FittedParameter& p = result.parameters[i];
    const double nan = std::nan("");
    p.linear_low = p.linear_high = nan;
    if (result.joint.coordinate_sigma.empty()) continue;
    const double half = 1.96 * result.joint.coordinate_sigma[i];
    const bool log = p.value > 0.0;
    p.linear_low = log ? p.value * std::exp(-half) : p.value - half;
    p.linear_high = log ? p.value * std::exp(half) : p.value + half;
  }

  // Bootstrap: percentiles of the replicas' values.
  for (int i = 0; i < n; ++i) {
    FittedParameter& p = result.parameters[i];
    p.bootstrap_low = p.bootstrap_high = std::nan("");
    if (result.replicas.empty()) continue;
    std::vector<double> values;
    for (const OptimisationOutcome& r : result.replicas) {
      values.push_back(r.values[i]);
      const double t = spec.parameters[i].CoordinateOf(r.values[i]);
      if (t <= kBoundTolerance || t >= 1.0 - kBoundTolerance) {
        ++p.bootstrap_at_bound;
      }
    }
    p.bootstrap_low = Quantile(values, 0.025);
    p.bootstrap_high = Quantile(values, 0.975);
  }
  for (const OptimisationOutcome& r : result.replicas) {
    result.bootstrap_evaluations += r.evaluations;
  }

  Scenario fitted = FitScenario(spec, best_values, registry);
  fitted.name += "_fitted";
  fitted.output.directory += "_fitted";
  result.fitted_yaml = EmitResolved(fitted);
  return result;
}

}  // namespace

FitResult RunFit(const FitSpec& spec, LawRegistry& registry, std::ostream& err,
                 bool quiet, int workers) {
  CheckFitIsPosed(spec);
  const int n = static_cast<int>(spec.parameters.size());
  const int replicas = spec.bootstrap_replicas;
  ProgressBar progress =
      FitProgress(err,
                  spec.starts * spec.max_evaluations + 4 * n +
                      replicas * spec.bootstrap_max_evaluations,
                  quiet);
  Campaigns campaigns(spec, registry, progress);
  workers = std::max(1, workers);
  nlopt::srand(spec.seed);  // for NLopt's own draws, if any
  const std::vector<std::vector<double>> points = StartPoints(spec);
  std::vector<OptimisationOutcome> starts(points.size());
  ForEachInParallel(static_cast<int>(points.size()), workers, [&](int s) {
    starts[s] = RunStart(spec, campaigns, points[s]);
  });
  const std::vector<double> optimum = BestCoordinates(spec, starts);
  std::vector<OptimisationOutcome> outcomes(replicas);
  ForEachInParallel(replicas, workers, [&](int b) {
    outcomes[b] = RunReplica(spec, campaigns, optimum, b);
  });
  return Finish(spec, registry, campaigns, std::move(starts),
                std::move(outcomes), workers);
}

OptimisationOutcome RunFitStart(const FitSpec& spec, LawRegistry& registry,
                                int start, std::ostream& err, bool quiet) {
  CheckFitIsPosed(spec);
  if (start < 0 || start >= spec.starts) {
    throw std::invalid_argument(fmt::format(
        "fit: start {} of {} does not exist", start + 1, spec.starts));
  }
  ProgressBar progress = FitProgress(err, spec.max_evaluations, quiet);
  Campaigns campaigns(spec, registry, progress);
  nlopt::srand(spec.seed);
  return RunStart(spec, campaigns, StartPoints(spec)[start]);
}

OptimisationOutcome RunFitReplica(
    const FitSpec& spec, LawRegistry& registry,
    const std::vector<OptimisationOutcome>& starts, int replica,
    std::ostream& err, bool quiet) {
  CheckFitIsPosed(spec);
  if (replica < 0 || replica >= spec.bootstrap_replicas ||
      static_cast<int>(starts.size()) != spec.starts) {
    throw std::invalid_argument(fmt::format(
        "fit: replica {} of {} after {} of {} starts does not exist",
        replica + 1, spec.bootstrap_replicas, starts.size(), spec.starts));
  }
  ProgressBar progress =
      FitProgress(err, spec.bootstrap_max_evaluations, quiet);
  Campaigns campaigns(spec, registry, progress);
  nlopt::srand(spec.seed);
  return RunReplica(spec, campaigns, BestCoordinates(spec, starts), replica);
}

FitResult FinishFit(const FitSpec& spec, LawRegistry& registry,
                    std::vector<OptimisationOutcome> starts,
                    std::vector<OptimisationOutcome> replicas,
                    std::ostream& err, bool quiet, int workers) {
  CheckFitIsPosed(spec);
  if (static_cast<int>(starts.size()) != spec.starts ||
      static_cast<int>(replicas.size()) != spec.bootstrap_replicas) {
    throw std::invalid_argument(fmt::format(
        "fit: {} starts and {} replicas given, the fit has {} and {}",
        starts.size(), replicas.size(), spec.starts, spec.bootstrap_replicas));
  }
  ProgressBar progress =
      FitProgress(err, 4 * static_cast<int>(spec.parameters.size()), quiet);
  Campaigns campaigns(spec, registry, progress);
  return Finish(spec, registry, campaigns, std::move(starts),
                std::move(replicas), workers);
}

}  // namespace hbird
