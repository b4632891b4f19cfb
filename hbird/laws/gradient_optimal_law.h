// "gradient-optimal": gradient ILC with the iteration-varying gain of paper
// eq. 35, beta_k = ||G^T e_k||^2 / (||G G^T e_k||^2 + zeta). It minimises
// ||e_{k+1}||^2 + zeta beta^2 over beta, so the error never grows:
// ||e_{k+1}||^2 - ||e_k||^2 = -beta_k^2 (2 zeta + ||G G^T e_k||^2) (eq. 43).
//
// The paper's assumption IV: "beta_old(k) is heuristically selected for the
// first step" and beta_new(k) of eq. 35 is used after it. With
// `first_beta_relative` set, the first `first_trials` updates use the fixed
// beta = first_beta_relative / sigma_max(G)^2 (gradient_law.h's normalised
// step) and eq. 35 the rest: a cautious start, then the optimal steps.
#ifndef HBIRD_LAWS_GRADIENT_OPTIMAL_LAW_H_
#define HBIRD_LAWS_GRADIENT_OPTIMAL_LAW_H_

#include <Eigen/Dense>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hbird/laws/law_config.h"
#include "hbird/laws/law_description.h"
#include "hbird/laws/learning_law.h"

namespace hbird {

class GradientOptimalLaw final : public LearningLaw {
 public:
  explicit GradientOptimalLaw(const LawConfig& config);
  static LawDescription Info();

  std::vector<std::string> Reset(const LiftedModel& model) override;
  Eigen::VectorXd Update(const Eigen::VectorXd& input,
                         const Eigen::VectorXd& error) override;
  // beta_k of the last Update.
  double last_gain() const override { return beta_; }
  // beta_k depends on e_k: not one linear map; FrozenAtLastGain holds it.
  LawForm form() const override { return LawForm::kVaryingGain; }
  // The fixed-beta gradient law with beta = beta_k of the last Update.
  std::unique_ptr<LearningLaw> FrozenAtLastGain() const override;

 private:
  double zeta_;
  std::optional<double> first_beta_relative_;
  int first_trials_ = 0;
  double first_beta_ = 0.0;  // first_beta_relative / sigma_max^2, by Reset
  int updates_ = 0;          // since Reset
  double beta_ = std::numeric_limits<double>::quiet_NaN();
  const LiftedModel* model_ = nullptr;
};

}  // namespace hbird

#endif  // HBIRD_LAWS_GRADIENT_OPTIMAL_LAW_H_
