// "constrained-norm-optimal": norm-optimal ILC that learns within the
// actuator's limits (Chu & Owens, IJC 2010). Each update solves
//   min ||e_{k+1}||_Q^2 + ||u_{k+1} - u_k||_R^2
//   s.t. lower <= u_{k+1}(n) <= upper for every sample and input channel,
// with e_{k+1} = e_k - G (u_{k+1} - u_k) on the controller's model, by the
// primal-dual active-set method of box_constrained_riccati.h (O(N) per
// iteration). Clipping the unconstrained update afterwards is not this
// solution in general, and clipping inside the plant breaks the law's
// monotone convergence; this law keeps it: u_k is feasible, so du = 0 is a
// candidate and ||e||_Q never grows on the model.
//
// Limits: `limit_nm` per input channel (|u| <= limit), or, when not given,
// those of the task (task_lifted_model.h): the campaign gives the plant's
// torque authority about hover. When the unconstrained step already lies
// inside the box it is returned as it is (the norm-optimal Riccati law's
// update to the bit).
//
// Rate limit (optional): `rate_limit_nm_per_s` per input channel bounds
// |u(t) - u(t-1)| <= rate * sample period for every sample of the learnt
// input, with u(-1) = 0 (the learnt input is zero before the trial). When
// the box solution already meets it, it is returned as it is (the law
// without a rate limit, to the bit); else the box-and-rate QP is solved by
// ADMM (rate_limited_admm.h) and pulled back along the segment from u_k to
// be feasible exactly.
//
// Not a fixed linear map of the error (the active set depends on e_k and
// u_k): its form() is kOther (the default), so nothing predicts it as
// u + L e.
#ifndef HBIRD_LAWS_CONSTRAINED_NORM_OPTIMAL_LAW_H_
#define HBIRD_LAWS_CONSTRAINED_NORM_OPTIMAL_LAW_H_

#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hbird/laws/box_constrained_riccati.h"
#include "hbird/laws/law_config.h"
#include "hbird/laws/law_description.h"
#include "hbird/laws/learning_law.h"
#include "hbird/laws/norm_optimal_riccati.h"
#include "hbird/laws/rate_limited_admm.h"

namespace hbird {

class ConstrainedNormOptimalLaw final : public LearningLaw {
 public:
  explicit ConstrainedNormOptimalLaw(const LawConfig& config);
  static LawDescription Info();

  // Needs a state-space model (or a task on one). Throws
  // std::invalid_argument when no finite limits are known.
  std::vector<std::string> Reset(const LiftedModel& model) override;
  Eigen::VectorXd Update(const Eigen::VectorXd& input,
                         const Eigen::VectorXd& error) override;

  // Input samples on a limit after the last Update, and its Newton steps.
  int last_active_samples() const { return last_active_; }
  int last_iterations() const { return last_iterations_; }
  const Eigen::VectorXd& lower_nm() const { return lower_; }
  const Eigen::VectorXd& upper_nm() const { return upper_; }
  // Per input channel, N m per sample (empty: no rate limit).
  const Eigen::VectorXd& rate_limit_nm_per_sample() const { return rate_; }
  // ADMM iterations of the last Update (0: the rate limit did not bind).
  int last_rate_iterations() const { return last_rate_iterations_; }

 private:
  Eigen::VectorXd q_;
  Eigen::VectorXd r_;
  std::optional<Eigen::VectorXd> configured_limit_;
  std::optional<Eigen::VectorXd> configured_rate_nm_per_s_;
  Eigen::VectorXd rate_;  // per input channel, N m per sample
  int last_rate_iterations_ = 0;
  Eigen::VectorXd lower_;  // per input channel
  Eigen::VectorXd upper_;
  int num_samples_ = 0;
  int output_size_ = 0;
  int last_active_ = 0;
  int last_iterations_ = 0;
  std::unique_ptr<NormOptimalRiccatiSolver> unconstrained_;
  std::unique_ptr<BoxConstrainedRiccatiSolver> constrained_;
  std::unique_ptr<RateLimitedAdmm> rate_limited_;
};

}  // namespace hbird

#endif  // HBIRD_LAWS_CONSTRAINED_NORM_OPTIMAL_LAW_H_
