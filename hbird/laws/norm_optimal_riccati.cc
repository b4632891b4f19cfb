#include "hbird/laws/norm_optimal_riccati.h"

#include <algorithm>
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
      relative_degrees_(std::move(relative_degrees)),
      q_(q),
      output_scale_(std::move(output_scale)) {
  CheckDimensions(model_);
  const int n = model_.num_states();
  const int m = model_.num_inputs();
  const int p = model_.num_outputs();
  if (num_samples_ < 1 || static_cast<int>(relative_degrees_.size()) != p ||
      q_.size() != p || r.size() != m) {
    throw std::invalid_argument(
        "norm-optimal riccati: need N >= 1 and one relative degree and q per "
        "output, one r per input");
  }
  if (!(q_.minCoeff() > 0.0) || !(r.minCoeff() > 0.0)) {
    throw std::invalid_argument("norm-optimal riccati: q and r must be > 0");
  }
  if (output_scale_.size() != 0 && (output_scale_.size() != num_samples_ * p ||
                                    !(output_scale_.array() >= 0.0).all())) {
    throw std::invalid_argument(
        "norm-optimal riccati: output scale needs N p elements >= 0");
  }
  last_time_ =
      num_samples_ - 1 +
      *std::max_element(relative_degrees_.begin(), relative_degrees_.end());
  const Eigen::MatrixXd& a = model_.a;
  const Eigen::MatrixXd& b = model_.b;
  feedback_.resize(num_samples_);
  feedforward_.resize(num_samples_);
  closed_loop_transposed_.resize(num_samples_);

  // Cost-to-go x^T P(t) x - 2 x^T g(t) + const of the outputs at times >= t.
  auto add_measured_weight = [&](int time, Eigen::MatrixXd* weight) {
    for (int c = 0; c < p; ++c) {
      const int sample = time - relative_degrees_[c];
      if (sample >= 0 && sample < num_samples_) {
        if (output_scale_.size() == 0) {
          *weight += q_(c) * model_.c.row(c).transpose() * model_.c.row(c);
        } else {
          const double scale = output_scale_(sample * p + c);
          if (scale == 0.0) continue;  // a free sample adds nothing
          *weight += (q_(c) * scale * scale) * model_.c.row(c).transpose() *
                     model_.c.row(c);
        }
      }
    }
  };
  Eigen::MatrixXd cost = Eigen::MatrixXd::Zero(n, n);
  add_measured_weight(last_time_, &cost);
  for (int t = last_time_ - 1; t >= 0; --t) {
    Eigen::MatrixXd propagated;
    if (t < num_samples_) {
      Eigen::MatrixXd s = b.transpose() * cost * b;
      s.diagonal() += r;
      const Eigen::LLT<Eigen::MatrixXd> s_factor(s);
      if (s_factor.info() != Eigen::Success) {
        throw std::runtime_error(
            "norm-optimal riccati: R + B^T P B is not positive definite");
      }
      feedback_[t] = s_factor.solve(b.transpose() * cost * a);
      feedforward_[t] = s_factor.solve(b.transpose());
      const Eigen::MatrixXd closed_loop = a - b * feedback_[t];
      closed_loop_transposed_[t] = closed_loop.transpose();
      propagated = a.transpose() * cost * closed_loop;
    } else {
      propagated = a.transpose() * cost * a;  // no input after sample N - 1
    }
    cost = 0.5 * (propagated + propagated.transpose());  // keep P symmetric
    add_measured_weight(t, &cost);
  }
}

void NormOptimalRiccatiSolver::AddMeasuredTerm(int time,
                                               const Eigen::VectorXd& error,
                                               Eigen::VectorXd* costate) const {
  const int p = model_.num_outputs();
  for (int c = 0; c < p; ++c) {
    const int sample = time - relative_degrees_[c];
    if (sample >= 0 && sample < num_samples_) {
      const double weighted =
          output_scale_.size() == 0
              ? q_(c) * error(sample * p + c)
              : q_(c) * output_scale_(sample * p + c) * error(sample * p + c);
      *costate += weighted * model_.c.row(c).transpose();
    }
  }
}

Eigen::VectorXd NormOptimalRiccatiSolver::Solve(
    const Eigen::VectorXd& error) const {
  const int m = model_.num_inputs();
  const int p = model_.num_outputs();
  if (error.size() != num_samples_ * p) {
    throw std::invalid_argument("norm-optimal riccati: error has size " +
                                std::to_string(error.size()) + ", expected " +
                                std::to_string(num_samples_ * p));
  }
  // Backward: g(t) = (A - B K_t)^T g(t+1) + measured term at t; keep the
  // feedforward S_t^{-1} B^T g(t+1) of every input time.
  Eigen::MatrixXd feedforward_terms(m, num_samples_);
  Eigen::VectorXd costate = Eigen::VectorXd::Zero(model_.num_states());
  AddMeasuredTerm(last_time_, error, &costate);
  for (int t = last_time_ - 1; t >= 0; --t) {
    if (t < num_samples_) {
      feedforward_terms.col(t) = feedforward_[t] * costate;
      costate = closed_loop_transposed_[t] * costate;
    } else {
      costate = model_.a.transpose() * costate;
    }
    AddMeasuredTerm(t, error, &costate);
  }
  // Forward: the optimal input from x(0) = 0.
  Eigen::VectorXd step(num_samples_ * m);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(model_.num_states());
  for (int t = 0; t < num_samples_; ++t) {
    const Eigen::VectorXd du = feedforward_terms.col(t) - feedback_[t] * x;
    step.segment(t * m, m) = du;
    x = model_.a * x + model_.b * du;
  }
  return step;
}

}  // namespace hbird
