#include "hbird/campaign.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "hbird/controller_model.h"
#include "hbird/law_registry.h"
#include "hbird/lifted_model.h"
#include "hbird/plant.h"
#include "hbird/reference.h"
#include "hbird/trial_runner.h"

namespace hbird {
namespace {

// Lifted sample n of channel c is the recorded row n + r_c (lifted_model.h).
Eigen::VectorXd Lift(const Eigen::MatrixXd& rows, const std::vector<int>& degrees,
                     int num_samples) {
  Eigen::VectorXd lifted(num_samples * 3);
  for (int n = 0; n < num_samples; ++n) {
    for (int c = 0; c < 3; ++c) lifted[3 * n + c] = rows(n + degrees[c], c);
  }
  return lifted;
}

TrialMetrics Measure(const TrialRecord& record, const Eigen::VectorXd& error,
                     const Eigen::VectorXd& input, int num_samples) {
  TrialMetrics metrics;
  metrics.trial = record.trial;
  for (int c = 0; c < 3; ++c) {
    double sum_sq = 0.0;
    for (int n = 0; n < num_samples; ++n) sum_sq += error[3 * n + c] * error[3 * n + c];
    metrics.error_2norm[c] = std::sqrt(sum_sq);
    metrics.error_rms_rad[c] = std::sqrt(sum_sq / num_samples);
  }
  metrics.input_2norm = input.norm();
  metrics.saturated_samples = record.saturated_samples;
  metrics.diverged = record.diverged;
  return metrics;
}

}  // namespace

CampaignResult RunCampaign(const Scenario& scenario,
                           const TrialObserver& observer) {
  using Clock = std::chrono::steady_clock;
  const Plant plant = Plant::Load(scenario.plant);
  const double ts = scenario.timing.sample_period_s;
  const int num_samples =
      static_cast<int>(std::lround(scenario.timing.trial_length_s / ts));

  const DiscreteLinearModel model = BuildControllerModel(scenario, plant);
  CampaignResult result;
  result.relative_degrees =
      RelativeDegrees(model, scenario.controller_model.relative_degree_tolerance);
  int max_degree = 0;
  for (int r : result.relative_degrees) max_degree = std::max(max_degree, r);
  const StateSpaceLiftedModel lifted(model, num_samples, result.relative_degrees);

  std::unique_ptr<LearningLaw> law = LawRegistry::Builtin().Create(
      scenario.law.name, scenario.law.settings, 3);
  result.warnings = law->Reset(lifted);

  const int rows = num_samples + max_degree;
  TrialRunner runner(plant, {ts, rows, scenario.feedback});
  const Eigen::MatrixXd reference = SampleReference(scenario.reference, ts, rows);
  const Eigen::VectorXd lifted_reference =
      Lift(reference, result.relative_degrees, num_samples);

  Eigen::VectorXd input = Eigen::VectorXd::Zero(num_samples * 3);
  Eigen::MatrixXd torque = Eigen::MatrixXd::Zero(rows, 3);
  for (int k = 1; k <= scenario.trials; ++k) {
    const auto start = Clock::now();
    for (int n = 0; n < num_samples; ++n) {
      torque.row(n) = input.segment<3>(3 * n).transpose();
    }
    const TrialRecord record = runner.Run(k, torque, reference);
    Eigen::VectorXd error = Eigen::VectorXd::Constant(num_samples * 3, std::nan(""));
    if (!record.diverged) {
      error = lifted_reference - Lift(record.output_rad, result.relative_degrees,
                                      num_samples);
    }
    TrialMetrics metrics = Measure(record, error, input, num_samples);
    metrics.law_gain = std::nan("");  // the last trial has no successor
    if (!record.diverged && k < scenario.trials) {
      input = law->Update(input, error);
      metrics.law_gain = law->last_gain();
    }
    metrics.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
    result.trials.push_back(metrics);
    if (observer) observer(record, metrics);
    if (record.diverged) {
      result.diverged = true;
      result.divergence_message =
          fmt::format("trial {} diverged: {}", k, record.divergence_reason);
      break;
    }
  }
  return result;
}

}  // namespace hbird
