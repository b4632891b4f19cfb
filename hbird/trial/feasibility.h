// Feasibility before trial 1 (`hbird validate`, `hbird run`): from the model
// alone, whether the reference fits in the rotors' authority and whether
// the law contracts on the nominal lifted model.
//   - peak torque: inverse dynamics of the reference on the true plant
//     (MuJoCo mj_inverse at each ILC sample, plus the joint's dry friction),
//     the body torque the rotors must make once the error is learnt, against
//     Plant::TorqueAuthority() about the collective thrust;
//   - contraction: the law's error map E = I - G L on the nominal G
//     (laws/predicted_convergence.h): the predicted ||e_K|| / ||e_1|| from
//     e_1 = r, and rho(E), ||E||_2 when 3N is at most kFeasibilityDenseLimit;
//     only for a law that declares the form u + L e (or a varying gain it
//     can freeze), otherwise skipped with a note (the law is never called);
//   - the monotone-convergence gain bound 2 / sigma_max(G)^2 of a gradient
//     step L = beta G^T, compared with the law's gain when L is of that form.
// Disturbances, noise and the stand's scatter are not part of it.
#ifndef HBIRD_TRIAL_FEASIBILITY_H_
#define HBIRD_TRIAL_FEASIBILITY_H_

#include <Eigen/Dense>
#include <limits>
#include <string>
#include <vector>

#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario.h"
#include "hbird/trial/campaign_setup.h"

namespace hbird {

// Lifted sizes 3N above which rho(E) and ||E||_2 are not formed (dense
// O((3N)^3); `hbird sweep` has its own limit, max_dense_size).
inline constexpr int kFeasibilityDenseLimit = 1200;
// Peak torque above this share of the authority is reported as close.
inline constexpr double kAuthorityMargin = 0.8;

struct Feasibility {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d peak_torque_nm = Eigen::Vector3d::Zero();
  Eigen::Vector3d authority_nm = Eigen::Vector3d::Zero();
  double predicted_final_ratio = kNaN;  // ||e_K|| / ||e_1||, e_1 = r
  // Why predicted_final_ratio is NaN although a prediction was made (one
  // trial, or a zero first error); empty otherwise.
  std::string ratio_undefined;
  bool predicted_monotone = true;
  double spectral_radius = kNaN;  // of E; NaN above the dense limit
  double norm_2 = kNaN;
  bool fixed_map = true;  // false: gain frozen at beta_1 (eq. 35)
  // Why the contraction was not predicted (the law does not declare itself
  // a fixed linear map, LearningLaw::form); empty when it was.
  std::string prediction_skipped;
  // For a law of form other, predicted by running its own update on the
  // nominal model (FeasibilityOptions::predict_by_update_s > 0): the
  // trials computed of those asked for, and the wall time it took.
  bool by_own_update = false;
  int own_update_trials = 0;
  int own_update_requested = 0;
  bool own_update_complete = false;
  double own_update_seconds = kNaN;
  double gain_bound = kNaN;           // 2 / sigma_max(G)^2
  double gradient_gain = kNaN;        // beta when L = beta G^T, else NaN
  std::vector<std::string> warnings;  // what will go wrong, what to change
};

struct FeasibilityOptions {
  // > 0: a law that is no fixed linear map (form other) is predicted by
  // running its own update on the nominal lifted model for the scenario's
  // trials, stopping after this much wall time (laws/simulated_prediction.h);
  // 0: not predicted, with a note.
  double predict_by_update_s = 0.0;
};

// `setup` must be PrepareCampaign(scenario). A prediction that fails (the
// law throws while predicted) is no error: `prediction_skipped` says why,
// so validate and run print the same line.
Feasibility CheckFeasibility(const Scenario& scenario,
                             const CampaignSetup& setup,
                             const LawRegistry& registry,
                             const FeasibilityOptions& options = {});

// The body torque (rows x 3, N m) the true plant needs to follow
// `reference_rad` (rows x 3 ZYX angles at sample period ts).
Eigen::MatrixXd ReferenceTorque(const Plant& plant,
                                const Eigen::MatrixXd& reference_rad,
                                double sample_period_s);

// Report lines ("peak torque ...", "predicted ...") without the warnings.
std::vector<std::string> FeasibilityLines(const Feasibility& feasibility);

}  // namespace hbird

#endif  // HBIRD_TRIAL_FEASIBILITY_H_
