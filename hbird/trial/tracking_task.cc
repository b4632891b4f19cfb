#include "hbird/trial/tracking_task.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "hbird/ilc/error_metrics.h"
#include "hbird/scenario/key_location.h"

namespace hbird {
namespace {

// LiftedTrackingWeight names the key first: "tracking.roll...: message".
[[noreturn]] void FailAtTrackingKey(const Scenario& scenario,
                                    const std::invalid_argument& error) {
  const std::string text = error.what();
  const std::size_t colon = text.find(": ");
  if (colon == std::string::npos) FailAtKey(scenario, "tracking", text);
  FailAtKey(scenario, text.substr(0, colon), text.substr(colon + 2));
}

}  // namespace

std::unique_ptr<TaskLiftedModel> MakeTrackingTask(const Scenario& scenario,
                                                  const CampaignSetup& belief,
                                                  bool with_input_limits) {
  Eigen::VectorXd lower, upper;
  if (with_input_limits) {
    upper = belief.nominal.TorqueAuthority();
    lower = -upper;
  }
  if (!scenario.tracking.Active()) {
    if (!with_input_limits) return nullptr;
    return std::make_unique<TaskLiftedModel>(*belief.lifted, Eigen::VectorXd(),
                                             lower, upper);
  }
  Eigen::VectorXd weight;
  try {
    weight = LiftedTrackingWeight(
        scenario.tracking, scenario.timing.sample_period_s,
        belief.relative_degrees, belief.num_samples);
  } catch (const std::invalid_argument& error) {
    FailAtTrackingKey(scenario, error);
  }
  if (!(weight.sum() > 0)) {
    FailAtKey(scenario, "tracking",
              "expected at least one instant or window with a weight > 0 "
              "(every sample is free: there is nothing to learn)");
  }
  return std::make_unique<TaskLiftedModel>(*belief.lifted, std::move(weight),
                                           lower, upper);
}

bool LawUsesInputLimits(const LawRegistry& registry, const std::string& name) {
  const LawInfo* info = registry.Find(name);
  return info != nullptr && info->uses_input_limits;
}

Eigen::VectorXd TrackedReference(const Scenario& scenario,
                                 const CampaignSetup& belief,
                                 const Eigen::MatrixXd& reference) {
  Eigen::VectorXd lifted = belief.Lift(reference);
  ApplyTrackingTargets(scenario.tracking, scenario.timing.sample_period_s,
                       belief.relative_degrees, belief.num_samples, &lifted);
  return lifted;
}

Eigen::VectorXd LawError(const TaskLiftedModel* task,
                         const Eigen::VectorXd& error) {
  return task != nullptr ? task->Weighted(error) : error;
}

WeightedNorms WeightedErrorNorms(const TaskLiftedModel& task,
                                 const Eigen::VectorXd& error) {
  const Eigen::VectorXd weighted = task.Weighted(error);
  const Eigen::VectorXd two_norms = ChannelTwoNorms(weighted, 3);
  const Eigen::VectorXd& w = task.tracking_weight();
  WeightedNorms norms;
  for (int c = 0; c < 3; ++c) {
    double total_weight = 0.0;
    for (Eigen::Index i = c; i < w.size(); i += 3) total_weight += w[i];
    norms.two_norm[c] = two_norms[c];
    norms.rms[c] =
        total_weight > 0 ? two_norms[c] / std::sqrt(total_weight) : 0.0;
  }
  return norms;
}

}  // namespace hbird
