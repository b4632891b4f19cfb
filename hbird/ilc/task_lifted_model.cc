#include "hbird/ilc/task_lifted_model.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace hbird {

TaskLiftedModel::TaskLiftedModel(const LiftedModel& base,
                                 Eigen::VectorXd tracking_weight,
                                 Eigen::VectorXd input_lower,
                                 Eigen::VectorXd input_upper)
    : base_(base),
      weight_(std::move(tracking_weight)),
      lower_(std::move(input_lower)),
      upper_(std::move(input_upper)) {
  const int p_size = base_.output_size();
  const int m = base_.num_inputs();
  if (weight_.size() == 0) weight_ = Eigen::VectorXd::Ones(p_size);
  if (weight_.size() != p_size) {
    throw std::invalid_argument("task model: tracking weight has size " +
                                std::to_string(weight_.size()) + ", expected " +
                                std::to_string(p_size));
  }
  for (int i = 0; i < p_size; ++i) {
    if (!std::isfinite(weight_(i)) || weight_(i) < 0.0) {
      throw std::invalid_argument(
          "task model: tracking weights must be finite and >= 0");
    }
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (lower_.size() == 0) lower_ = Eigen::VectorXd::Constant(m, -kInf);
  if (upper_.size() == 0) upper_ = Eigen::VectorXd::Constant(m, kInf);
  if (lower_.size() != m || upper_.size() != m) {
    throw std::invalid_argument("task model: one input limit per input");
  }
  for (int i = 0; i < m; ++i) {
    if (std::isnan(lower_(i)) || std::isnan(upper_(i)) ||
        !(lower_(i) < upper_(i))) {
      throw std::invalid_argument(
          "task model: input limits need lower < upper");
    }
  }
  uniform_ = (weight_.array() == 1.0).all();
  scale_ = weight_.cwiseSqrt();
}

Eigen::VectorXd TaskLiftedModel::Apply(const Eigen::VectorXd& u) const {
  return scale_.cwiseProduct(base_.Apply(u));
}

Eigen::VectorXd TaskLiftedModel::Adjoint(const Eigen::VectorXd& e) const {
  if (e.size() != scale_.size()) {
    throw std::invalid_argument("task model: error has size " +
                                std::to_string(e.size()) + ", expected " +
                                std::to_string(scale_.size()));
  }
  return base_.Adjoint(scale_.cwiseProduct(e));
}

Eigen::MatrixXd TaskLiftedModel::ToDense() const {
  return scale_.asDiagonal() * base_.ToDense();
}

Eigen::VectorXd TaskLiftedModel::Weighted(const Eigen::VectorXd& error) const {
  if (error.size() != scale_.size()) {
    throw std::invalid_argument("task model: error has size " +
                                std::to_string(error.size()) + ", expected " +
                                std::to_string(scale_.size()));
  }
  return scale_.cwiseProduct(error);
}

const TaskLiftedModel* TaskOf(const LiftedModel& model) {
  return dynamic_cast<const TaskLiftedModel*>(&model);
}

}  // namespace hbird
