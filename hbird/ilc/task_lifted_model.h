// The learning task a law is given, beside the controller's G: where
// tracking matters (a tracking weight w >= 0 per lifted output sample) and
// how far the learnt input may go (a box per input channel, the actuator's
// limits). Point-to-point ILC (Freeman et al., IEEE TCST 2011) weights only
// chosen instants or windows; everything with w = 0 is free.
//
// The task is itself a lifted model: G_w = S G with S = diag(sqrt(w)), and
// the error a law is handed is the weighted one, e_w = S e. Every law that
// works on a LiftedModel therefore learns the weighted problem unchanged:
// gradient u += beta G_w^T e_w = beta G^T W e, norm-optimal
// (R + G^T W Q G)^{-1} G^T W Q e, and ||e_w||^2 = sum w e^2 is the norm their
// theory is about. A law that wants the structure (the norm-optimal Riccati
// solver, the constrained law) asks for base(), tracking_weight() and the
// limits. With w all ones S = I, and G_w u equals G u to the bit.
#ifndef HBIRD_ILC_TASK_LIFTED_MODEL_H_
#define HBIRD_ILC_TASK_LIFTED_MODEL_H_

#include <Eigen/Dense>
#include <vector>

#include "hbird/ilc/lifted_model.h"

namespace hbird {

class TaskLiftedModel final : public LiftedModel {
 public:
  // `base` must outlive this model. `tracking_weight`: size N p, every
  // element finite and >= 0 (empty: all ones). `input_lower` / `input_upper`:
  // per input channel (size m, lower < upper, +-infinity allowed; empty:
  // none). Throws std::invalid_argument otherwise.
  TaskLiftedModel(const LiftedModel& base, Eigen::VectorXd tracking_weight,
                  Eigen::VectorXd input_lower = {},
                  Eigen::VectorXd input_upper = {});

  int num_samples() const override { return base_.num_samples(); }
  int num_inputs() const override { return base_.num_inputs(); }
  int num_outputs() const override { return base_.num_outputs(); }
  const std::vector<int>& relative_degrees() const override {
    return base_.relative_degrees();
  }
  // S G u and G^T S e: the weighted operator.
  Eigen::VectorXd Apply(const Eigen::VectorXd& u) const override;
  Eigen::VectorXd Adjoint(const Eigen::VectorXd& e) const override;
  Eigen::MatrixXd ToDense() const override;

  const LiftedModel& base() const { return base_; }
  const Eigen::VectorXd& tracking_weight() const { return weight_; }  // w
  const Eigen::VectorXd& output_scale() const { return scale_; }      // sqrt(w)
  // True when w is all ones (the full-trajectory problem).
  bool uniform_weight() const { return uniform_; }
  // Per input channel, N m (-inf / +inf where unlimited).
  const Eigen::VectorXd& input_lower() const { return lower_; }
  const Eigen::VectorXd& input_upper() const { return upper_; }

  // e_w = S e, the error a law is handed.
  Eigen::VectorXd Weighted(const Eigen::VectorXd& error) const;

 private:
  const LiftedModel& base_;
  Eigen::VectorXd weight_;
  Eigen::VectorXd scale_;
  bool uniform_ = true;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
};

// The task of `model`: itself when it is a TaskLiftedModel, else nullptr
// (a plain model: full-trajectory tracking, no limits).
const TaskLiftedModel* TaskOf(const LiftedModel& model);

}  // namespace hbird

#endif  // HBIRD_ILC_TASK_LIFTED_MODEL_H_
