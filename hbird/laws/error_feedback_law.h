// The classical laws of paper eqs. 1-3, per channel and with the shift by the
// relative degree built into the lifted indexing (output sample n already is
// time n + r_c):  u_{k+1}(n) = u_k(n) + Kp e_k(n) + Kd (e_k(n) - e_k(n-1)),
// e_k(-1) = 0. P-, D- and PD-type are this law with Kd = 0, Kp = 0 or both.
// Input channel c is assumed to drive output channel c (m == p).
#ifndef HBIRD_LAWS_ERROR_FEEDBACK_LAW_H_
#define HBIRD_LAWS_ERROR_FEEDBACK_LAW_H_

#include <Eigen/Dense>
#include <limits>
#include <string>
#include <vector>

#include "hbird/laws/learning_law.h"

namespace hbird {

class ErrorFeedbackLaw : public LearningLaw {
 public:
  // kp, kd: one gain per channel, in N m per rad (kd per rad of error change
  // over one sample). `name` labels warnings.
  ErrorFeedbackLaw(std::string name, Eigen::VectorXd kp, Eigen::VectorXd kd);

  // Throws std::invalid_argument unless m == p == number of gains. Warns when
  // the trial-to-trial map I - L G has spectral radius >= 1 (it is block lower
  // triangular, so its eigenvalues are those of I - (Kp + Kd) g_1, g_1 the
  // first Markov block): then the error diverges whatever the horizon.
  std::vector<std::string> Reset(const LiftedModel& model) override;
  Eigen::VectorXd Update(const Eigen::VectorXd& input,
                         const Eigen::VectorXd& error) override;
  // u + L e with the fixed shifted error-feedback matrix L.
  LawForm form() const override { return LawForm::kFixedLinear; }

  // Spectral radius of I - (Kp + Kd) g_1 found by the last Reset (< 1 is
  // necessary and sufficient for convergence, not for monotone convergence).
  double asymptotic_spectral_radius() const { return spectral_radius_; }

 private:
  std::string name_;
  Eigen::VectorXd kp_;
  Eigen::VectorXd kd_;
  int num_samples_ = 0;
  double spectral_radius_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace hbird

#endif  // HBIRD_LAWS_ERROR_FEEDBACK_LAW_H_
