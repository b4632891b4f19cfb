// The LQ problem inside the rate-limited norm-optimal update
// (rate_limited_admm.h): for the lifted error e and targets a, b,
//   min_du ||e - G du||_Q^2 + ||du||_R^2
//          + sigma ||du - a||^2 + sigma ||D du - b||^2,
// where (D du)(t) = du(t) - du(t-1) per input channel, du(-1) = 0 (the
// learnt input is zero before the trial). The difference couples
// neighbouring samples, so the state carries the last input:
// z(t) = [x(t); du(t-1)], z(t+1) = [A x + B du; du]. The problem is then a
// finite-horizon LQ problem with state-input cross terms: one backward
// Riccati recursion per sigma (O(N (n+m)^3)), then per solve one backward
// costate and one forward pass (O(N (n+m)^2)). No lifted matrix.
//
// Point-to-point weights enter as in norm_optimal_riccati.h: an output
// scale s = sqrt(w) per lifted output sample, and the weighted error.
#ifndef HBIRD_LAWS_DIFFERENCE_PENALTY_RICCATI_H_
#define HBIRD_LAWS_DIFFERENCE_PENALTY_RICCATI_H_

#include <Eigen/Dense>
#include <vector>

#include "hbird/ilc/linear_model.h"

namespace hbird {

class DifferencePenaltyRiccati {
 public:
  // q per output, r per input (> 0), sigma > 0 (1 / (N m)^2), output_scale
  // per lifted output sample (empty: ones). Throws std::invalid_argument.
  DifferencePenaltyRiccati(const DiscreteLinearModel& model, int num_samples,
                           std::vector<int> relative_degrees,
                           const Eigen::VectorXd& q, const Eigen::VectorXd& r,
                           double sigma, Eigen::VectorXd output_scale = {});

  // The minimiser for error (size N p), a and b (size N m each).
  Eigen::VectorXd Solve(const Eigen::VectorXd& error, const Eigen::VectorXd& a,
                        const Eigen::VectorXd& b) const;

  double sigma() const { return sigma_; }

 private:
  void AddMeasuredWeight(int time, Eigen::MatrixXd* weight) const;
  void AddMeasuredTerm(int time, const Eigen::VectorXd& error,
                       Eigen::VectorXd* costate) const;
  double Scale(int sample, int channel) const;

  DiscreteLinearModel model_;
  int num_samples_;
  int last_time_;
  std::vector<int> relative_degrees_;
  Eigen::VectorXd q_;
  double sigma_;
  Eigen::VectorXd output_scale_;
  // Per input time t: du(t) = -feedback[t] z(t) + gain[t] l(t), with
  // l(t) = sigma (a(t) + b(t)) + B_z^T g(t+1); the costate moves by
  // g(t) = A_z^T g(t+1) - E^T sigma b(t) - coupling[t] gain[t] l(t).
  std::vector<Eigen::MatrixXd> feedback_;  // K_t, m x (n+m)
  std::vector<Eigen::MatrixXd> gain_;      // S_t^{-1}, m x m
  std::vector<Eigen::MatrixXd> coupling_;  // L_t^T, (n+m) x m
};

}  // namespace hbird

#endif  // HBIRD_LAWS_DIFFERENCE_PENALTY_RICCATI_H_
