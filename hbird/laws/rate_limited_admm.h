// The norm-optimal step inside the box AND a rate limit per sample:
//   min f(du) = ||e - G du||_Q^2 + ||du||_R^2
//   s.t. lower <= du <= upper,  rate_lower <= D du <= rate_upper,
// (D du)(t) = du(t) - du(t-1) per input channel, du(-1) = 0. The rate
// constraint couples neighbouring samples, so it is not a box and the
// active-set solver of box_constrained_riccati.h does not take it.
//
// Method: ADMM (Boyd et al., Found. Trends ML 2011; the splitting of OSQP,
// Stellato et al., Math. Prog. Comp. 2020) on T du = [du; D du] = z, z in
// the product of the two boxes. Each iteration is one solve of the LQ
// problem of difference_penalty_riccati.h (the difference penalty carried
// by an augmented state, O(N (n+m)^2) per solve, refactorised O(N (n+m)^3)
// only when the penalty sigma adapts), then a projection onto the boxes.
// So the O(N) structure is kept and no lifted matrix is formed. ADMM
// converges linearly, so the answer meets the constraints to its tolerance
// only: the caller (constrained_norm_optimal_law.h) pulls it back along the
// segment from the last (feasible) input, which makes it feasible exactly
// and keeps the cost from growing.
#ifndef HBIRD_LAWS_RATE_LIMITED_ADMM_H_
#define HBIRD_LAWS_RATE_LIMITED_ADMM_H_

#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "hbird/ilc/linear_model.h"
#include "hbird/laws/box_constrained_riccati.h"
#include "hbird/laws/difference_penalty_riccati.h"

namespace hbird {

class RateLimitedAdmm {
 public:
  // As BoxConstrainedRiccatiSolver; `cost` evaluates f's gradient and must
  // outlive this solver.
  RateLimitedAdmm(const DiscreteLinearModel& model, int num_samples,
                  std::vector<int> relative_degrees, const Eigen::VectorXd& q,
                  const Eigen::VectorXd& r, Eigen::VectorXd output_scale,
                  const BoxConstrainedRiccatiSolver* cost);

  // The minimiser, to relative tolerance `tolerance` on the primal and dual
  // residuals. `start`: a first guess for du (e.g. the box-only solution).
  // Warm-started from the last call's multipliers and penalty.
  Eigen::VectorXd Solve(const Eigen::VectorXd& error,
                        const Eigen::VectorXd& lower,
                        const Eigen::VectorXd& upper,
                        const Eigen::VectorXd& rate_lower,
                        const Eigen::VectorXd& rate_upper,
                        const Eigen::VectorXd& start, double tolerance = 1e-10);

  int last_iterations() const { return last_iterations_; }
  int last_factorisations() const { return last_factorisations_; }
  bool last_converged() const { return last_converged_; }

 private:
  void Factorise(double sigma);
  Eigen::VectorXd Difference(const Eigen::VectorXd& du) const;        // D
  Eigen::VectorXd DifferenceAdjoint(const Eigen::VectorXd& v) const;  // D^T

  DiscreteLinearModel model_;
  int num_samples_;
  std::vector<int> relative_degrees_;
  Eigen::VectorXd q_;
  Eigen::VectorXd r_;
  Eigen::VectorXd output_scale_;
  const BoxConstrainedRiccatiSolver* cost_;
  std::unique_ptr<DifferencePenaltyRiccati> inner_;
  double sigma_ = 0.0;
  Eigen::VectorXd box_multiplier_;  // the last solve's, for the warm start
  Eigen::VectorXd rate_multiplier_;
  int last_iterations_ = 0;
  int last_factorisations_ = 0;
  bool last_converged_ = false;
};

}  // namespace hbird

#endif  // HBIRD_LAWS_RATE_LIMITED_ADMM_H_
