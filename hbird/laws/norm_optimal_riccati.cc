#include "hbird/laws/norm_optimal_riccati.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace hbird {

NormOptimalRiccatiSolver::NormOptimalRiccatiSolver(
    const DiscreteLinearModel& model, int num_samples,
    std::vector<int> relative_degrees, const Eigen::VectorXd& q,
    const Eigen::VectorXd& r, Eigen::VectorXd output_scale)
    : model_(model),
      num_samples_(num_samples),
      outputs_(model.c, num_samples, std::move(relative_degrees), q,
               std::move(output_scale)) {
  CheckDimensions(model_);
  const int n = model_.num_states();
  const int m = model_.num_inputs();
  const int p = model_.num_outputs();
  const Eigen::VectorXd& scale = outputs_.output_scale();
  if (num_samples_ < 1 ||
      static_cast<int>(outputs_.relative_degrees().size()) != p ||
      q.size() != p || r.size() != m) {
    throw std::invalid_argument(
        "norm-optimal riccati: need N >= 1 and one relative degree and q per "
        "output, one r per input");
  }
  if (!(q.minCoeff() > 0.0) || !(r.minCoeff() > 0.0)) {
    throw std::invalid_argument("norm-optimal riccati: q and r must be > 0");
  }
  if (scale.size() != 0 &&
      (scale.size() != num_samples_ * p || !(scale.array() >= 0.0).all())) {
    throw std::invalid_argument(
        "norm-optimal riccati: output scale needs N p elements >= 0");
  }
  gains_.resize(num_samples_);
  // Cost-to-go x^T P(t) x - 2 x^T g(t) + const of the outputs at times >= t.
  Eigen::MatrixXd cost = Eigen::MatrixXd::Zero(n, n);
  outputs_.AddWeight(outputs_.last_time(), &cost);
  for (int t = outputs_.last_time() - 1; t >= 0; --t) {
    cost = t < num_samples_
               ? RiccatiInputStep(model_.a, model_.b, r, cost,
                                  "norm-optimal riccati", &gains_[t])
               : RiccatiStepWithoutInput(model_.a, cost);
    outputs_.AddWeight(t, &cost);
  }
}

Eigen::VectorXd NormOptimalRiccatiSolver::Solve(
    const Eigen::VectorXd& error) const {
  const int p = model_.num_outputs();
  if (error.size() != num_samples_ * p) {
    throw std::invalid_argument("norm-optimal riccati: error has size " +
                                std::to_string(error.size()) + ", expected " +
                                std::to_string(num_samples_ * p));
  }
  return SolveThroughGains(model_.a, model_.b, outputs_, gains_, error);
}

}  // namespace hbird
