#include "hbird/laws/constrained_norm_optimal_law.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "hbird/ilc/task_lifted_model.h"

namespace hbird {

ConstrainedNormOptimalLaw::ConstrainedNormOptimalLaw(const LawConfig& config)
    : q_(config.PerChannel("q")), r_(config.PerChannel("r")) {
  if (config.Has("limit_nm")) configured_limit_ = config.PerChannel("limit_nm");
  if (config.Has("rate_limit_nm_per_s")) {
    configured_rate_nm_per_s_ = config.PerChannel("rate_limit_nm_per_s");
  }
}

LawDescription ConstrainedNormOptimalLaw::Info() {
  return {
      "constrained-norm-optimal",
      "norm-optimal ILC inside the actuator limits: the box-constrained QP "
      "min ||e||_Q^2 + ||du||_R^2, O(N) active set on the Riccati form (ADMM "
      "with a rate limit)",
      {{"q", "error weight per output channel, 1 / rad^2", {1.0}, 0.0, true},
       {"r",
        "input-change weight per input channel, 1 / (N m)^2",
        {1e-4},
        0.0,
        true},
       {"limit_nm",
        "|learnt torque| limit per input channel, N m; default: the plant's "
        "torque authority about hover",
        {},
        0.0,
        true},
       {"rate_limit_nm_per_s",
        "|change of the learnt torque| limit per input channel, N m / s "
        "(per sample: this times the sample period; the learnt torque is 0 "
        "before the trial); default: none",
        {},
        0.0,
        true}},
      {},
      /*uses_input_limits=*/true};
}

std::vector<std::string> ConstrainedNormOptimalLaw::Reset(
    const LiftedModel& model) {
  rate_limited_.reset();
  constrained_.reset();
  unconstrained_.reset();
  const int p = model.num_outputs();
  const int m = model.num_inputs();
  if (q_.size() != p || r_.size() != m) {
    throw std::invalid_argument(
        "constrained-norm-optimal: weights do not match the model's channels");
  }
  const TaskLiftedModel* task = TaskOf(model);
  const LiftedModel& plain = task != nullptr ? task->base() : model;
  const auto* state_space = dynamic_cast<const StateSpaceLiftedModel*>(&plain);
  if (state_space == nullptr) {
    throw std::invalid_argument(
        "constrained-norm-optimal: needs a state-space lifted model");
  }
  if (configured_limit_) {
    if (configured_limit_->size() != m) {
      throw std::invalid_argument(
          "constrained-norm-optimal: one limit_nm per input");
    }
    upper_ = *configured_limit_;
    lower_ = -upper_;
  } else if (task != nullptr) {
    lower_ = task->input_lower();
    upper_ = task->input_upper();
  } else {
    lower_.resize(0);
  }
  if (lower_.size() != m || !lower_.allFinite() || !upper_.allFinite()) {
    throw std::invalid_argument(
        "constrained-norm-optimal: no finite input limits (set "
        "law.settings.limit_nm, or run it in a campaign, which gives the "
        "plant's torque authority)");
  }
  rate_.resize(0);
  if (configured_rate_nm_per_s_) {
    const double period_s = state_space->model().sample_period_s;
    if (configured_rate_nm_per_s_->size() != m || !(period_s > 0.0)) {
      throw std::invalid_argument(
          "constrained-norm-optimal: one rate_limit_nm_per_s per input, and a "
          "model with its sample period");
    }
    rate_ = *configured_rate_nm_per_s_ * period_s;
  }
  Eigen::VectorXd scale;
  if (task != nullptr && !task->uniform_weight()) scale = task->output_scale();
  num_samples_ = model.num_samples();
  output_size_ = model.output_size();
  unconstrained_ = std::make_unique<NormOptimalRiccatiSolver>(
      state_space->model(), num_samples_, model.relative_degrees(), q_, r_,
      scale);
  constrained_ = std::make_unique<BoxConstrainedRiccatiSolver>(
      state_space->model(), num_samples_, model.relative_degrees(), q_, r_,
      scale);
  if (rate_.size() != 0) {
    rate_limited_ = std::make_unique<RateLimitedAdmm>(
        state_space->model(), num_samples_, model.relative_degrees(), q_, r_,
        scale, constrained_.get());
  }
  return {};
}

namespace {

// (D u)(t) = u(t) - u(t-1) per channel, u(-1) = 0.
Eigen::VectorXd Differences(const Eigen::VectorXd& u, int m) {
  Eigen::VectorXd d = u;
  d.tail(u.size() - m) -= u.head(u.size() - m);
  return d;
}

bool Within(const Eigen::VectorXd& v, const Eigen::VectorXd& lower,
            const Eigen::VectorXd& upper) {
  return ((v - lower).array() >= 0.0).all() &&
         ((upper - v).array() >= 0.0).all();
}

// The largest alpha in [0, 1] keeping v0 + alpha v1 within [lower, upper]
// where v0 already is (elements v0 violates already are skipped: the
// segment cannot mend them).
double LargestFeasibleStep(const Eigen::VectorXd& v0, const Eigen::VectorXd& v1,
                           const Eigen::VectorXd& lower,
                           const Eigen::VectorXd& upper) {
  double alpha = 1.0;
  for (int i = 0; i < v0.size(); ++i) {
    if (v0(i) > upper(i) || v0(i) < lower(i)) continue;
    const double end = v0(i) + v1(i);
    if (end > upper(i)) alpha = std::min(alpha, (upper(i) - v0(i)) / v1(i));
    if (end < lower(i)) alpha = std::min(alpha, (lower(i) - v0(i)) / v1(i));
  }
  return std::max(alpha, 0.0);
}

}  // namespace

Eigen::VectorXd ConstrainedNormOptimalLaw::Update(
    const Eigen::VectorXd& input, const Eigen::VectorXd& error) {
  if (constrained_ == nullptr) {
    throw std::logic_error("constrained-norm-optimal: Update before Reset");
  }
  const Eigen::VectorXd lower = lower_.replicate(num_samples_, 1);
  const Eigen::VectorXd upper = upper_.replicate(num_samples_, 1);
  if (input.size() != lower.size() || error.size() != output_size_) {
    throw std::invalid_argument(
        "constrained-norm-optimal: input and error sizes do not match the "
        "model");
  }
  const int m = static_cast<int>(lower_.size());
  Eigen::VectorXd rate_upper;
  if (rate_.size() != 0) rate_upper = rate_.replicate(num_samples_, 1);
  auto meets_rate = [&](const Eigen::VectorXd& u) {
    return rate_.size() == 0 ||
           Within(Differences(u, m), -rate_upper, rate_upper);
  };
  const Eigen::VectorXd step = unconstrained_->Solve(error);
  Eigen::VectorXd next = input + step;
  last_iterations_ = 0;
  last_rate_iterations_ = 0;
  last_active_ = 0;
  const bool in_box = Within(next, lower, upper);
  if (in_box && meets_rate(next)) {
    return next;  // inside the limits: the unconstrained law, to the bit
  }
  Eigen::VectorXd du = step;
  if (!in_box) {
    du = constrained_->Solve(error, lower - input, upper - input, step);
    last_iterations_ = constrained_->last_iterations();
    next = (input + du).cwiseMax(lower).cwiseMin(upper);  // round-off only
  }
  if (!meets_rate(next)) {
    const Eigen::VectorXd input_rate = Differences(input, m);
    du = rate_limited_->Solve(error, lower - input, upper - input,
                              -rate_upper - input_rate, rate_upper - input_rate,
                              du);
    last_rate_iterations_ = rate_limited_->last_iterations();
    // ADMM meets the limits to its tolerance: back along the segment from
    // the feasible u_k until every limit holds exactly, and no further than
    // the minimum of f on that segment (f convex, f(0) = 0: never a rise).
    const double feasible =
        std::min(LargestFeasibleStep(input, du, lower, upper),
                 LargestFeasibleStep(input_rate, Differences(du, m),
                                     -rate_upper, rate_upper));
    const Eigen::VectorXd linear =
        -constrained_->Gradient(error, Eigen::VectorXd::Zero(du.size()));
    const double curvature = du.dot(constrained_->Gradient(error, du) + linear);
    const double descent = du.dot(linear);
    const double best = curvature > 0.0 ? descent / curvature : 0.0;
    // A u_k outside the limits (an event tightened them; round-off of the
    // last update aside) has no feasible segment to pull back along:
    // ADMM's answer stands, within its tolerance.
    const Eigen::VectorXd slack = rate_upper * (1.0 + 1e-9);
    const bool start_feasible =
        Within(input, lower, upper) && Within(input_rate, -slack, slack);
    const double alpha =
        start_feasible ? std::clamp(std::min(best, feasible), 0.0, 1.0) : 1.0;
    next = (input + alpha * du).cwiseMax(lower).cwiseMin(upper);
  }
  for (int i = 0; i < next.size(); ++i) {
    if (next(i) == lower(i) || next(i) == upper(i)) ++last_active_;
  }
  return next;
}

}  // namespace hbird
