#include "hbird/laws/constrained_norm_optimal_law.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "hbird/ilc/task_lifted_model.h"

namespace hbird {

ConstrainedNormOptimalLaw::ConstrainedNormOptimalLaw(const LawConfig& config)
    : q_(config.PerChannel("q")), r_(config.PerChannel("r")) {
  if (config.Has("limit_nm")) configured_limit_ = config.PerChannel("limit_nm");
}

LawDescription ConstrainedNormOptimalLaw::Info() {
  return {
      "constrained-norm-optimal",
      "norm-optimal ILC inside the actuator limits: the box-constrained QP "
      "min ||e||_Q^2 + ||du||_R^2, O(N) projected Newton on the Riccati form",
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
        true}},
      {},
      /*uses_input_limits=*/true};
}

std::vector<std::string> ConstrainedNormOptimalLaw::Reset(
    const LiftedModel& model) {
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
  return {};
}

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
  const Eigen::VectorXd step = unconstrained_->Solve(error);
  Eigen::VectorXd next = input + step;
  last_iterations_ = 0;
  if (((next - lower).array() >= 0.0).all() &&
      ((upper - next).array() >= 0.0).all()) {
    last_active_ = 0;
    return next;  // inside the box: the unconstrained law, to the bit
  }
  const Eigen::VectorXd du =
      constrained_->Solve(error, lower - input, upper - input, step);
  last_iterations_ = constrained_->last_iterations();
  next = (input + du).cwiseMax(lower).cwiseMin(upper);  // round-off only
  last_active_ = 0;
  for (int i = 0; i < next.size(); ++i) {
    if (next(i) == lower(i) || next(i) == upper(i)) ++last_active_;
  }
  return next;
}

}  // namespace hbird
