// The norm-optimal update without the lifted matrix (Amann, Owens & Rogers
// 1996): since e_{k+1} = e_k - G du, the step
//   du = argmin (e_k - G du)^T Q (e_k - G du) + du^T R du
//      = (R + G^T Q G)^{-1} G^T Q e_k
// is a finite-horizon LQ tracking problem for x(t+1) = A x(t) + B du(t),
// x(0) = 0, with e_k as the reference of the shifted outputs C_c x(n + r_c).
// A backward Riccati recursion (once, O(N n^3)) then a backward costate and a
// forward pass per update (O(N n^2)) give the same du as the dense solve.
//
// A time-varying weight (point-to-point ILC, task_lifted_model.h) enters as
// a scale s(n, c) = sqrt(w(n, c)) of each measured output: the model is then
// S G, the weight at time n is q_c s^2 C_c^T C_c (zero between the points,
// so the recursion stays O(N)) and the error handed in is the weighted one.
#ifndef HBIRD_LAWS_NORM_OPTIMAL_RICCATI_H_
#define HBIRD_LAWS_NORM_OPTIMAL_RICCATI_H_

#include <Eigen/Dense>
#include <vector>

#include "hbird/ilc/linear_model.h"
#include "hbird/laws/riccati_recursion.h"

namespace hbird {

class NormOptimalRiccatiSolver {
 public:
  // q: weight per output channel (1/rad^2), r: per input channel
  // (1/(N m)^2), repeated over the samples; all > 0. `output_scale`: s per
  // lifted output sample (size N p, >= 0), empty for all ones.
  NormOptimalRiccatiSolver(const DiscreteLinearModel& model, int num_samples,
                           std::vector<int> relative_degrees,
                           const Eigen::VectorXd& q, const Eigen::VectorXd& r,
                           Eigen::VectorXd output_scale = {});

  // du for the lifted error e (size N p); returns size N m.
  Eigen::VectorXd Solve(const Eigen::VectorXd& error) const;

 private:
  DiscreteLinearModel model_;
  int num_samples_;
  MeasuredOutputWeights outputs_;
  std::vector<RiccatiGains> gains_;  // per input time t < N
};

}  // namespace hbird

#endif  // HBIRD_LAWS_NORM_OPTIMAL_RICCATI_H_
