#include "hbird/laws/difference_penalty_riccati.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace hbird {

DifferencePenaltyRiccati::DifferencePenaltyRiccati(
    const DiscreteLinearModel& model, int num_samples,
    std::vector<int> relative_degrees, const Eigen::VectorXd& q,
    const Eigen::VectorXd& r, double sigma, Eigen::VectorXd output_scale)
    : model_(model),
      num_samples_(num_samples),
      relative_degrees_(std::move(relative_degrees)),
      q_(q),
      sigma_(sigma),
      output_scale_(std::move(output_scale)) {
  CheckDimensions(model_);
  const int n = model_.num_states();
  const int m = model_.num_inputs();
  const int p = model_.num_outputs();
  if (num_samples_ < 1 || static_cast<int>(relative_degrees_.size()) != p ||
      q_.size() != p || r.size() != m || !(sigma_ > 0.0) ||
      !(q_.minCoeff() > 0.0) || !(r.minCoeff() > 0.0) ||
      (output_scale_.size() != 0 && output_scale_.size() != num_samples_ * p)) {
    throw std::invalid_argument(
        "rate-limited norm-optimal: need N >= 1, q, r and sigma > 0 and one "
        "relative degree per output");
  }
  last_time_ =
      num_samples_ - 1 +
      *std::max_element(relative_degrees_.begin(), relative_degrees_.end());
  const int nz = n + m;
  Eigen::MatrixXd az = Eigen::MatrixXd::Zero(nz, nz);
  az.topLeftCorner(n, n) = model_.a;
  Eigen::MatrixXd bz(nz, m);
  bz.topRows(n) = model_.b;
  bz.bottomRows(m).setIdentity();
  Eigen::MatrixXd cost = Eigen::MatrixXd::Zero(nz, nz);
  AddMeasuredWeight(last_time_, &cost);
  for (int t = last_time_ - 1; t >= num_samples_; --t) {
    const Eigen::MatrixXd propagated = az.transpose() * cost * az;
    cost = 0.5 * (propagated + propagated.transpose());
    AddMeasuredWeight(t, &cost);
  }
  feedback_.resize(num_samples_);
  gain_.resize(num_samples_);
  coupling_.resize(num_samples_);
  for (int t = num_samples_ - 1; t >= 0; --t) {
    // Stage: u^T (R + 2 sigma) u - 2 sigma u^T p + sigma p^T p (+ linear).
    Eigen::MatrixXd coupling = bz.transpose() * cost * az;  // L_t
    coupling.rightCols(m).diagonal().array() -= sigma_;
    Eigen::MatrixXd s = bz.transpose() * cost * bz;
    s.diagonal() += r;
    s.diagonal().array() += 2.0 * sigma_;
    const Eigen::LLT<Eigen::MatrixXd> factor(s);
    if (factor.info() != Eigen::Success) {
      throw std::runtime_error(
          "rate-limited norm-optimal: the Riccati recursion lost definiteness");
    }
    gain_[t] = factor.solve(Eigen::MatrixXd::Identity(m, m));
    feedback_[t] = gain_[t] * coupling;
    coupling_[t] = coupling.transpose();
    Eigen::MatrixXd next =
        az.transpose() * cost * az - coupling_[t] * feedback_[t];
    next.bottomRightCorner(m, m).diagonal().array() += sigma_;
    cost = 0.5 * (next + next.transpose());
    AddMeasuredWeight(t, &cost);
  }
}

double DifferencePenaltyRiccati::Scale(int sample, int channel) const {
  return output_scale_.size() == 0
             ? 1.0
             : output_scale_(sample * model_.num_outputs() + channel);
}

void DifferencePenaltyRiccati::AddMeasuredWeight(
    int time, Eigen::MatrixXd* weight) const {
  const int n = model_.num_states();
  for (int c = 0; c < model_.num_outputs(); ++c) {
    const int sample = time - relative_degrees_[c];
    if (sample < 0 || sample >= num_samples_) continue;
    const double s = Scale(sample, c);
    if (s == 0.0) continue;
    weight->topLeftCorner(n, n) +=
        (q_(c) * s * s) * model_.c.row(c).transpose() * model_.c.row(c);
  }
}

void DifferencePenaltyRiccati::AddMeasuredTerm(int time,
                                               const Eigen::VectorXd& error,
                                               Eigen::VectorXd* costate) const {
  const int n = model_.num_states();
  const int p = model_.num_outputs();
  for (int c = 0; c < p; ++c) {
    const int sample = time - relative_degrees_[c];
    if (sample < 0 || sample >= num_samples_) continue;
    costate->head(n) += (q_(c) * Scale(sample, c) * error(sample * p + c)) *
                        model_.c.row(c).transpose();
  }
}

Eigen::VectorXd DifferencePenaltyRiccati::Solve(
    const Eigen::VectorXd& error, const Eigen::VectorXd& a,
    const Eigen::VectorXd& b) const {
  const int n = model_.num_states();
  const int m = model_.num_inputs();
  if (error.size() != num_samples_ * model_.num_outputs() ||
      a.size() != num_samples_ * m || b.size() != num_samples_ * m) {
    throw std::invalid_argument("rate-limited norm-optimal: size mismatch");
  }
  // Backward costate g (value -2 g^T z); A_z^T g keeps only the x part.
  Eigen::MatrixXd feedforward(m, num_samples_);
  Eigen::VectorXd costate = Eigen::VectorXd::Zero(n + m);
  AddMeasuredTerm(last_time_, error, &costate);
  for (int t = last_time_ - 1; t >= 0; --t) {
    Eigen::VectorXd next = Eigen::VectorXd::Zero(n + m);
    next.head(n) = model_.a.transpose() * costate.head(n);
    if (t < num_samples_) {
      const Eigen::VectorXd linear =
          sigma_ * (a.segment(t * m, m) + b.segment(t * m, m)) +
          model_.b.transpose() * costate.head(n) + costate.tail(m);
      const Eigen::VectorXd k = gain_[t] * linear;
      feedforward.col(t) = k;
      next -= coupling_[t] * k;
      next.tail(m) -= sigma_ * b.segment(t * m, m);
    }
    costate = next;
    AddMeasuredTerm(t, error, &costate);
  }
  Eigen::VectorXd step(num_samples_ * m);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(n + m);
  for (int t = 0; t < num_samples_; ++t) {
    const Eigen::VectorXd du = feedforward.col(t) - feedback_[t] * z;
    step.segment(t * m, m) = du;
    z.head(n) = model_.a * z.head(n) + model_.b * du;
    z.tail(m) = du;
  }
  return step;
}

}  // namespace hbird
