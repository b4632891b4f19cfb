#include "hbird/trial/campaign_setup.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "hbird/ilc/markov_identification.h"
#include "hbird/plant/controller_model.h"
#include "hbird/reference/reference.h"
#include "hbird/scenario/identified_model_file.h"
#include "hbird/scenario/key_location.h"
#include "hbird/trial/lift_rows.h"
#include "hbird/trial/preparation_checks.h"

namespace hbird {

Eigen::VectorXd CampaignSetup::Lift(const Eigen::MatrixXd& rows_3) const {
  return LiftRows(rows_3, relative_degrees, num_samples);
}

namespace {

// The reference on the ILC grid, lifted with the model's degrees.
void FinishSetup(const Scenario& scenario, CampaignSetup* setup) {
  const double ts = scenario.timing.sample_period_s;
  setup->reference = SampleReference(scenario.reference, ts, setup->rows);
  CheckSampledReference(scenario, setup->reference);
  setup->lifted_reference = setup->Lift(setup->reference);
  ApplyTrackingTargets(scenario.tracking, ts, setup->relative_degrees,
                       setup->num_samples, &setup->lifted_reference);
}

}  // namespace

CampaignSetup PrepareCampaign(const Scenario& scenario,
                              bool model_from_true_plant) {
  CampaignSetup setup(Plant::Load(scenario.plant));
  // The controller's model comes from the nominal plant; the trials fly the
  // true one, which differs from it only by scenario.perturbation.
  if (!(scenario.perturbation == PerturbationSettings{})) {
    setup.perturbed = Plant::Perturbed(setup.nominal, scenario.perturbation);
  }
  CheckFeedbackGains(scenario, setup.plant());
  const double ts = scenario.timing.sample_period_s;
  setup.num_samples =
      static_cast<int>(std::lround(scenario.timing.trial_length_s / ts));
  if (scenario.controller_model.source == ModelSource::kIdentified) {
    // Read and checked against timing with the scenario
    // (identified_model_check.cc); the true plant never enters it.
    const IdentifiedModel& identified = *scenario.controller_model.identified;
    setup.relative_degrees = identified.relative_degrees;
    const int max_degree = *std::max_element(setup.relative_degrees.begin(),
                                             setup.relative_degrees.end());
    setup.rows = setup.num_samples + std::max(0, max_degree);
    setup.lifted = std::make_unique<DenseLiftedModel>(
        ToeplitzFromBlocks(identified.blocks, setup.num_samples), 3, 3,
        setup.relative_degrees);
    CheckLiftedModel(scenario, *setup.lifted);
    FinishSetup(scenario, &setup);
    return setup;
  }
  setup.model = BuildControllerModel(
      scenario, model_from_true_plant ? setup.plant() : setup.nominal);
  try {
    setup.relative_degrees = RelativeDegrees(
        setup.model, scenario.controller_model.relative_degree_tolerance);
  } catch (const std::runtime_error& error) {
    // The model is built from several keys; the message says which.
    FailAtKey(scenario,
              scenario.feedback.enabled ? "feedback.kp_nm_per_rad"
                                        : "controller_model",
              fmt::format("expected a controller model in which every output "
                          "responds to the input, got: {} (the model comes "
                          "from the plant, feedback and controller_model "
                          "keys and timing.sample_period_s)",
                          error.what()));
  }
  const int max_degree = *std::max_element(setup.relative_degrees.begin(),
                                           setup.relative_degrees.end());
  setup.rows = setup.num_samples + std::max(0, max_degree);
  setup.lifted = std::make_unique<StateSpaceLiftedModel>(
      setup.model, setup.num_samples, setup.relative_degrees);
  CheckLiftedModel(scenario, *setup.lifted);
  FinishSetup(scenario, &setup);
  return setup;
}

Eigen::MatrixXd TorqueRows(const Eigen::VectorXd& input, int num_samples,
                           int rows, int delay_samples) {
  Eigen::MatrixXd torque = Eigen::MatrixXd::Zero(rows, 3);
  for (int n = delay_samples; n < num_samples; ++n) {
    torque.row(n) = input.segment<3>(3 * (n - delay_samples)).transpose();
  }
  return torque;
}

}  // namespace hbird
