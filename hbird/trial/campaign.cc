#include "hbird/trial/campaign.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <optional>

#include "hbird/base/channels.h"
#include "hbird/disturbances/disturbance_set.h"
#include "hbird/disturbances/measurement_model.h"
#include "hbird/ilc/error_metrics.h"
#include "hbird/ilc/lifted_model.h"
#include "hbird/laws/law_registry.h"
#include "hbird/plant/controller_model.h"
#include "hbird/plant/plant.h"
#include "hbird/reference/reference.h"
#include "hbird/trial/campaign_setup.h"
#include "hbird/trial/lift_rows.h"
#include "hbird/trial/trial_runner.h"

namespace hbird {
namespace {

TrialMetrics TrialMetricsOf(const TrialRecord& record,
                            const Eigen::VectorXd& error,
                            const Eigen::VectorXd& input) {
  TrialMetrics metrics;
  metrics.trial = record.trial;
  const Eigen::VectorXd two_norms = ChannelTwoNorms(error, kChannelCount);
  const Eigen::VectorXd rms = ChannelRms(error, kChannelCount);
  for (int c = 0; c < kChannelCount; ++c) {
    metrics.error_2norm[c] = two_norms[c];
    metrics.error_rms_rad[c] = rms[c];
  }
  metrics.input_2norm = TotalTwoNorm(input);
  metrics.saturated_samples = record.saturated_samples;
  metrics.diverged = record.diverged;
  return metrics;
}

}  // namespace

CampaignResult RunCampaign(const Scenario& scenario,
                           const LawRegistry& registry,
                           const TrialObserver& observer) {
  using Clock = std::chrono::steady_clock;
  const CampaignSetup setup = PrepareCampaign(scenario);
  const Plant& plant = setup.plant();
  const int delay = scenario.perturbation.input_delay_samples;
  const int num_samples = setup.num_samples;
  const int rows = setup.rows;
  CampaignResult result;
  result.relative_degrees = setup.relative_degrees;

  std::unique_ptr<LearningLaw> law =
      registry.Create(scenario.law.name, scenario.law.settings, 3);
  result.warnings = law->Reset(*setup.lifted);

  TrialRunner runner(plant, TrialSettingsOf(scenario, rows));
  DisturbanceSet disturbances(scenario, plant.rotor_positions_m(),
                              plant.model()->opt.timestep);
  runner.set_disturbances(&disturbances);
  const Eigen::MatrixXd& reference = setup.reference;
  const Eigen::VectorXd& lifted_reference = setup.lifted_reference;

  Eigen::VectorXd input = Eigen::VectorXd::Zero(num_samples * 3);
  for (int k = 1; k <= scenario.trials; ++k) {
    const auto start = Clock::now();
    const Eigen::MatrixXd torque = TorqueRows(input, num_samples, rows, delay);
    const std::vector<std::uint64_t> seeds = disturbances.BeginTrial(k);
    TrialRecord record = runner.Run(k, torque, reference);
    record.disturbance_seeds = seeds;
    // Stream 0 of the scenario seed is the measurement noise's.
    record.measurement_seed =
        DeriveSeed(scenario.seed, 0, scenario.measurement.repeating ? 0 : k);
    record.measured_rad = IsIdeal(scenario.measurement)
                              ? record.output_rad
                              : Measure(record.output_rad, scenario.measurement,
                                        record.measurement_seed);
    // The metrics are of the true tracking error; the law learns from what
    // it measured.
    Eigen::VectorXd error =
        Eigen::VectorXd::Constant(num_samples * 3, std::nan(""));
    Eigen::VectorXd measured_error = error;
    if (!record.diverged) {
      error = lifted_reference -
              LiftRows(record.output_rad, result.relative_degrees, num_samples);
      measured_error =
          lifted_reference -
          LiftRows(record.measured_rad, result.relative_degrees, num_samples);
    }
    TrialMetrics metrics = TrialMetricsOf(record, error, input);
    metrics.law_gain = std::nan("");  // the last trial has no successor
    if (!record.diverged && k < scenario.trials) {
      try {
        input = law->Update(input, measured_error);
      } catch (...) {
        // The trial was flown: report it before the law's failure.
        metrics.elapsed_s =
            std::chrono::duration<double>(Clock::now() - start).count();
        result.trials.push_back(metrics);
        if (observer) observer(record, metrics);
        throw;
      }
      metrics.law_gain = law->last_gain();
    }
    metrics.elapsed_s =
        std::chrono::duration<double>(Clock::now() - start).count();
    result.trials.push_back(metrics);
    if (observer) observer(record, metrics);
    if (record.diverged) {
      result.diverged = true;
      result.divergence_message =
          fmt::format("trial {} diverged: {}", k, record.divergence_reason);
      break;
    }
    // A law whose update blew up would otherwise show only as an unstable
    // simulation in the next trial.
    // A finite input can still overflow its norm (|u| ~ 1e308).
    if (!input.allFinite() || !std::isfinite(input.norm())) {
      result.diverged = true;
      result.divergence_message = fmt::format(
          "the {} update after trial {} produced a non-finite input "
          "(law.settings out of range?)",
          scenario.law.name, k);
      break;
    }
  }
  return result;
}

std::vector<std::string> CheckCampaign(const Scenario& scenario,
                                       const LawRegistry& registry) {
  const Plant nominal = Plant::Load(scenario.plant);
  if (!(scenario.perturbation == PerturbationSettings{})) {
    Plant::Perturbed(nominal, scenario.perturbation);
  }
  const int num_samples = static_cast<int>(std::lround(
      scenario.timing.trial_length_s / scenario.timing.sample_period_s));
  const DiscreteLinearModel model = BuildControllerModel(scenario, nominal);
  const std::vector<int> degrees = RelativeDegrees(
      model, scenario.controller_model.relative_degree_tolerance);
  const StateSpaceLiftedModel lifted(model, num_samples, degrees);
  std::unique_ptr<LearningLaw> law =
      registry.Create(scenario.law.name, scenario.law.settings, 3);
  return law->Reset(lifted);
}

}  // namespace hbird
