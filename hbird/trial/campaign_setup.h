// What every trial of a scenario shares, built once: the nominal plant (the
// controller's belief) and the true one, the controller's lifted model, the
// sample counts and the reference on the ILC grid. The campaign, `hbird
// learn` (the rig's learning step) and `hbird replay` start from it, so the
// three agree to the bit.
#ifndef HBIRD_TRIAL_CAMPAIGN_SETUP_H_
#define HBIRD_TRIAL_CAMPAIGN_SETUP_H_

#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "hbird/ilc/lifted_model.h"
#include "hbird/ilc/linear_model.h"
#include "hbird/plant/plant.h"
#include "hbird/scenario/scenario.h"

namespace hbird {

struct CampaignSetup {
  explicit CampaignSetup(Plant nominal_plant)
      : nominal(std::move(nominal_plant)) {}

  Plant nominal;
  std::optional<Plant>
      perturbed;              // set when scenario.perturbation is not identity
  // The controller's, from the nominal plant; empty (no state) for a model
  // identified from records, which has its lifted form only.
  DiscreteLinearModel model;
  std::vector<int> relative_degrees;
  int num_samples = 0;  // N, ILC samples per trial
  int rows = 0;         // recorded rows per trial: N + the largest degree
  // A StateSpaceLiftedModel of `model`, or the identified Markov blocks'
  // DenseLiftedModel (controller_model.source identified).
  std::unique_ptr<LiftedModel> lifted;
  Eigen::MatrixXd reference;         // rows x 3, r(n Ts)
  // 3N, shifted by the relative degrees; tracking instants' targets in
  // place (trial/tracking_task.h).
  Eigen::VectorXd lifted_reference;

  // The plant the trials fly.
  const Plant& plant() const { return perturbed ? *perturbed : nominal; }
  // The recorded rows of a trial, lifted (sample n of channel c is row
  // n + r_c).
  Eigen::VectorXd Lift(const Eigen::MatrixXd& rows_3) const;
};

// Throws std::runtime_error (one line) if the model cannot be loaded. The
// controller's model comes from the nominal plant, or with
// model_from_true_plant from the plant the trials fly (an event whose model
// follows the plant: the controller is told the truth).
CampaignSetup PrepareCampaign(const Scenario& scenario,
                              bool model_from_true_plant = false);

// The rows x 3 torque the plant receives for the lifted input u: u(n - d)
// for an input delay of d samples, zero before and after.
Eigen::MatrixXd TorqueRows(const Eigen::VectorXd& input, int num_samples,
                           int rows, int delay_samples);

}  // namespace hbird

#endif  // HBIRD_TRIAL_CAMPAIGN_SETUP_H_
