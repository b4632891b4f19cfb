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
  CheckRiccatiProblem("norm-optimal riccati", model_, outputs_, r);
  const int n = model_.num_states();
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
