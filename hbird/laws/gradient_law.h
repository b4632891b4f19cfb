// "gradient": u_{k+1} = u_k + beta G^T e_k (paper eqs. 7/28). For a fixed
// beta the error norm falls every trial iff 0 < beta < 2 / sigma_max(G)^2
// (eq. 10; the paper's text after eq. 27 drops the square).
//
// beta has units (input / output)^2, (N m / rad)^2 here, and the paper never
// states its own, so its beta = 0.1 is no number for hbird's G (at kp = 0.2
// N m/rad, sigma_max(G) is the loop's DC gain, about 5 rad/(N m), and the
// bound is 0.08). `beta_relative` reads a step in units where G is
// normalised to sigma_max(G) = 1: beta = beta_relative / sigma_max(G)^2,
// dimensionless, monotone for 0 < beta_relative < 2.
#ifndef HBIRD_LAWS_GRADIENT_LAW_H_
#define HBIRD_LAWS_GRADIENT_LAW_H_

#include <Eigen/Dense>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "hbird/laws/law_config.h"
#include "hbird/laws/law_description.h"
#include "hbird/laws/learning_law.h"

namespace hbird {

class GradientLaw final : public LearningLaw {
 public:
  explicit GradientLaw(const LawConfig& config);
  static LawDescription Info();

  // Finds sigma_max(G) (power iteration). Without a `beta` setting, uses
  // beta = 1 / sigma_max^2: half the bound, where the slowest-decaying
  // direction with gain sigma_max is removed in one trial. Warns when beta is
  // at or above the bound.
  std::vector<std::string> Reset(const LiftedModel& model) override;
  Eigen::VectorXd Update(const Eigen::VectorXd& input,
                         const Eigen::VectorXd& error) override;
  double last_gain() const override { return beta_; }
  // u + beta G^T e with one beta for the campaign.
  LawForm form() const override { return LawForm::kFixedLinear; }

  double beta() const { return beta_; }
  // 2 / sigma_max(G)^2 from the last Reset.
  double convergence_bound() const { return bound_; }

 private:
  std::optional<double> configured_beta_;
  std::optional<double> beta_relative_;
  double beta_ = std::numeric_limits<double>::quiet_NaN();
  double bound_ = std::numeric_limits<double>::quiet_NaN();
  const LiftedModel* model_ = nullptr;
};

}  // namespace hbird

#endif  // HBIRD_LAWS_GRADIENT_LAW_H_
