// "norm-optimal" (NO-ILC, paper eq. 11): u_{k+1} = u_k + du with
//   du = argmin ||e_k - G du||_Q^2 + ||du||_R^2 = (R + G^T Q G)^{-1} G^T Q e_k,
// Q, R diagonal (one weight per output / input channel, repeated over the
// samples). The error map is e_{k+1} = (I + G R^{-1} G^T Q)^{-1} e_k (eq. 48);
// the paper's eqs. 15/16 write (I - G G*)^{-1}, a sign typo. The Q-norm of
// the error never grows, since du = 0 is always a candidate.
//
// Iteration-varying weight (the paper's assumption IV, Q_k): update k
// (k = 1, 2, ...) uses Q_k = Q * q_growth^min(k - 1, q_growth_trials). With a
// fixed weight the error map is one symmetric contraction and ||e_k|| is
// log-convex (the per-trial ratio never falls); a growing Q_k makes later
// trials contract faster, as Table 3's NO-ILC curve does over trials 1-6.
//
// Point-to-point (task_lifted_model.h): on a task with tracking weight w the
// law minimises ||S (e_k - G du)||_Q^2 + ||du||_R^2, Q(t) = q_c w(t), in both
// solvers; the error it is handed is the weighted S e.
#ifndef HBIRD_LAWS_NORM_OPTIMAL_LAW_H_
#define HBIRD_LAWS_NORM_OPTIMAL_LAW_H_

#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hbird/laws/law_config.h"
#include "hbird/laws/law_description.h"
#include "hbird/laws/learning_law.h"
#include "hbird/laws/norm_optimal_riccati.h"

namespace hbird {

enum class NormOptimalSolver {
  kDenseCholesky = 0,  // LLT of the (N m)^2 matrix: any model, O((N m)^3)
  kRiccati = 1,        // StateSpaceLiftedModel only, O(N n^3), exact
};

class NormOptimalLaw final : public LearningLaw {
 public:
  explicit NormOptimalLaw(const LawConfig& config);
  static LawDescription Info();

  // Factorises once. Throws std::invalid_argument if the weights do not match
  // the model's channels, or if the Riccati solver is asked for a model that
  // is not a StateSpaceLiftedModel.
  std::vector<std::string> Reset(const LiftedModel& model) override;
  Eigen::VectorXd Update(const Eigen::VectorXd& input,
                         const Eigen::VectorXd& error) override;

  NormOptimalSolver solver() const { return solver_; }

  // Q_k / Q of the last Update (NaN for a fixed weight, as for laws without
  // a gain).
  double last_gain() const override;
  // A fixed weight is one linear map; a growing Q_k is not (FrozenAtLastGain
  // gives the map of one trial).
  LawForm form() const override {
    return q_growth_ == 1.0 ? LawForm::kFixedLinear : LawForm::kVaryingGain;
  }
  // The fixed-weight law with Q = Q_k of the last Update.
  std::unique_ptr<LearningLaw> FrozenAtLastGain() const override;

 private:
  Eigen::VectorXd q_;  // per output channel
  Eigen::VectorXd r_;  // per input channel
  NormOptimalSolver solver_;
  double q_growth_ = 1.0;    // Q_{k+1} / Q_k while it grows
  int q_growth_trials_ = 0;  // updates over which Q_k grows
  // Factorises R + scale G^T Q G (dense: from the kept gramian_).
  void Factorise(double scale);

  // The operator the law learns on (a task's S G, or the plain model) and
  // the plain model the Riccati solver simulates.
  const LiftedModel* model_ = nullptr;
  const LiftedModel* riccati_model_ = nullptr;
  Eigen::VectorXd output_scale_;  // sqrt(w) of a point-to-point task, or empty
  int updates_ = 0;               // since Reset
  double factored_scale_ = 1.0;   // the Q_k / Q the factor holds
  double last_scale_ = 1.0;       // the Q_k / Q of the last Update
  Eigen::VectorXd q_lifted_;
  // G^T Q G (lower triangle), kept only when Q_k varies.
  Eigen::MatrixXd gramian_;
  // Built in place by Reset: a default-constructed LLT leaves its info enum
  // uninitialised, and copying one reads it (UBSan).
  std::optional<Eigen::LLT<Eigen::MatrixXd>> dense_factor_;
  std::unique_ptr<NormOptimalRiccatiSolver> riccati_;
};

}  // namespace hbird

#endif  // HBIRD_LAWS_NORM_OPTIMAL_LAW_H_
