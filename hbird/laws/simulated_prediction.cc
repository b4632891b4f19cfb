#include "hbird/laws/simulated_prediction.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

namespace hbird {

SimulatedPrediction SimulateOwnUpdate(LearningLaw& law,
                                      const LiftedModel& model,
                                      const Eigen::VectorXd& first_error,
                                      int trials, double time_limit_s) {
  SimulatedPrediction out;
  out.trials_requested = trials;
  if (trials < 1) throw std::invalid_argument("SimulateOwnUpdate: trials < 1");
  const auto start = std::chrono::steady_clock::now();
  std::vector<double> norms = {first_error.norm()};
  Eigen::VectorXd u = Eigen::VectorXd::Zero(model.input_size());
  Eigen::VectorXd e = first_error;
  out.complete = true;
  for (int k = 1; k < trials; ++k) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count();
    if (elapsed >= time_limit_s) {
      out.complete = false;
      break;
    }
    u = law.Update(u, e);
    if (u.size() != model.input_size()) {
      throw std::runtime_error(
          "the law's update returned an input of the "
          "wrong size");
    }
    e = first_error - model.Apply(u);
    norms.push_back(e.norm());
  }
  out.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  out.error_norms = Eigen::Map<const Eigen::VectorXd>(
      norms.data(), static_cast<Eigen::Index>(norms.size()));
  for (std::size_t k = 1; k < norms.size(); ++k) {
    if (!(norms[k] <= norms[k - 1] * (1.0 + 1e-12))) out.monotone = false;
  }
  if (norms.size() > 1 && norms[0] > 0) {
    out.final_ratio = norms.back() / norms[0];
  }
  return out;
}

}  // namespace hbird
