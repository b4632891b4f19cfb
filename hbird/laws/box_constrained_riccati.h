// The norm-optimal step inside a box (Chu & Owens, IJC 2010): with
//   f(du) = ||e - G du||_Q^2 + ||du||_R^2,  lower <= du <= upper,
// solved by a primal-dual active-set method (Hintermueller, Ito & Kunisch,
// SIAM J. Optim. 2002), warm-started from the last solve's sides, with a
// projected Newton method (Bertsekas, SIAM J. Control Optim. 1982) as its
// fallback. Every step of either is the LQ problem of
// norm_optimal_riccati.h with the inputs on the active bounds held fixed:
// a Riccati recursion in which a held input is no longer a decision
// variable but a known forcing term. So each iteration costs O(N n^3), like
// the unconstrained factorisation, never the O((N m)^3) of a dense QP.
//
// Why this method: the problem is a strictly convex QP with simple bounds.
// Active-set steps change the whole held set at once and stop exactly when
// the KKT conditions hold (projected Newton changes it only where the
// projection arc cuts and zigzags on many isolated saturated samples); the
// steps are the structured LQ solves hbird already trusts, and the
// factorisation of the last held set is kept, so a campaign whose saturated
// samples do not move pays one held solve and one gradient per trial
// (docs/constrained.md: 4.4x the unconstrained update at N = 1000 x 3).
// Successive projection (alternating the unconstrained step and the box)
// converges only linearly, and a projected gradient on an ill-conditioned
// R + G^T Q G (small R) needs thousands of iterations.
//
// The model may carry a per-sample output scale s = sqrt(w) (point-to-point
// tracking); the error handed in is then the weighted one.
#ifndef HBIRD_LAWS_BOX_CONSTRAINED_RICCATI_H_
#define HBIRD_LAWS_BOX_CONSTRAINED_RICCATI_H_

#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "hbird/ilc/linear_model.h"
#include "hbird/laws/riccati_recursion.h"

namespace hbird {

class BoxConstrainedRiccatiSolver {
 public:
  // As NormOptimalRiccatiSolver: q per output, r per input (> 0),
  // output_scale per lifted output sample (empty: ones).
  BoxConstrainedRiccatiSolver(const DiscreteLinearModel& model, int num_samples,
                              std::vector<int> relative_degrees,
                              const Eigen::VectorXd& q,
                              const Eigen::VectorXd& r,
                              Eigen::VectorXd output_scale = {});

  // argmin f(du) s.t. lower <= du <= upper (each of size N m, lower <=
  // upper), starting from `start` (projected onto the box). Iterates until
  // the projected gradient is below `tolerance` relative to ||G^T Q e||.
  Eigen::VectorXd Solve(const Eigen::VectorXd& error,
                        const Eigen::VectorXd& lower,
                        const Eigen::VectorXd& upper,
                        const Eigen::VectorXd& start, double tolerance = 1e-12);

  // Newton iterations and refactorisations of the last Solve.
  int last_iterations() const { return last_iterations_; }
  int last_factorisations() const { return last_factorisations_; }
  // f(du) (without the constant e^T Q e): du^T R du + ||G du||_Q^2 -
  // 2 du^T G^T Q e.
  double Cost(const Eigen::VectorXd& error, const Eigen::VectorXd& du) const;
  // G^T Q (G du) + R du - G^T Q e, half the gradient of f (O(N n^2)).
  Eigen::VectorXd Gradient(const Eigen::VectorXd& error,
                           const Eigen::VectorXd& du) const;

 private:
  // Primal-dual active-set method (Hintermueller, Ito & Kunisch, SIAM J.
  // Optim. 2002): solve with the held set at its bounds, then move every
  // held input whose multiplier has the wrong sign to the free set and
  // every free input outside the box onto its bound, all at once; done
  // when nothing moves (the KKT conditions then hold exactly). Warm-started
  // from the last solve's sides. nullopt if it has not settled within its
  // iteration budget (Solve then runs projected Newton).
  std::optional<Eigen::VectorXd> SolveActiveSet(const Eigen::VectorXd& error,
                                                const Eigen::VectorXd& lower,
                                                const Eigen::VectorXd& upper,
                                                const Eigen::VectorXd& start);
  // Refactorises for `held` (1 = input element held at its value), from the
  // latest time whose pattern changed down to 0.
  void Factorise(const std::vector<char>& held);
  // The minimiser with the held elements of `values` fixed.
  Eigen::VectorXd SolveHeld(const Eigen::VectorXd& error,
                            const Eigen::VectorXd& values) const;
  Eigen::VectorXd ApplyModel(const Eigen::VectorXd& du) const;      // S G du
  Eigen::VectorXd AdjointQ(const Eigen::VectorXd& weighted) const;  // G^T S Q

  DiscreteLinearModel model_;
  int num_samples_;
  MeasuredOutputWeights outputs_;
  Eigen::VectorXd r_;
  // Of the last factorisation: the held pattern and, per input time t,
  // P(t+1) and the gains (of B_F: B with the held inputs' columns zero).
  std::vector<char> held_;
  bool factorised_ = false;
  std::vector<signed char> side_;  // the last active-set solve's sides
  std::vector<Eigen::MatrixXd> cost_next_;
  std::vector<RiccatiGains> gains_;
  int last_iterations_ = 0;
  int last_factorisations_ = 0;
};

}  // namespace hbird

#endif  // HBIRD_LAWS_BOX_CONSTRAINED_RICCATI_H_
