#include "hbird/laws/gradient_optimal_law.h"

#include <memory>
#include <stdexcept>

#include "hbird/laws/gradient_law.h"

namespace hbird {

GradientOptimalLaw::GradientOptimalLaw(const LawConfig& config)
    : zeta_(config.Number("zeta")) {}

LawDescription GradientOptimalLaw::Info() {
  // zeta only matters once ||G G^T e||^2 has fallen to its size: 1e-8
  // rad^6 / (N m)^4 leaves the paper's optimal step untouched until the
  // error is far below anything a simulated trial resolves, yet keeps
  // beta_k finite when e_k = 0.
  return {"gradient-optimal",
          "u += beta_k G^T e, beta_k = ||G^T e||^2 / (||G G^T e||^2 + zeta): "
          "paper eq. 35, monotone",
          {{"zeta",
            "regularisation of the optimal gain, rad^6 / (N m)^4",
            {1e-8},
            0.0,
            false}},
          {"G-ILC"}};  // the paper's name for it
}

std::unique_ptr<LearningLaw> GradientOptimalLaw::FrozenAtLastGain() const {
  const LawConfig config(GradientLaw::Info().settings, {{"beta", {beta_}}},
                         model_ != nullptr ? model_->num_inputs() : 3);
  return std::make_unique<GradientLaw>(config);
}

std::vector<std::string> GradientOptimalLaw::Reset(const LiftedModel& model) {
  model_ = &model;
  return {};
}

Eigen::VectorXd GradientOptimalLaw::Update(const Eigen::VectorXd& input,
                                           const Eigen::VectorXd& error) {
  if (model_ == nullptr) {
    throw std::logic_error("gradient-optimal: Update before Reset");
  }
  if (input.size() != model_->input_size()) {
    throw std::invalid_argument("gradient-optimal: input has size " +
                                std::to_string(input.size()) + ", expected " +
                                std::to_string(model_->input_size()));
  }
  const Eigen::VectorXd direction = model_->Adjoint(error);
  const double denominator = model_->Apply(direction).squaredNorm() + zeta_;
  beta_ = direction.squaredNorm() / denominator;
  return input + beta_ * direction;
}

}  // namespace hbird
