#include "hbird/trial/preparation_checks.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <string>

#include "hbird/base/channels.h"
#include "hbird/scenario/key_location.h"

namespace hbird {
namespace {

// Where G comes from, for messages about it.
constexpr const char* kModelKeys =
    "it comes from plant.model_file and the plant keys, feedback.kp_nm_per_rad "
    "and kd_nms_per_rad, timing.sample_period_s and controller_model";

}  // namespace

void CheckFeedbackGains(const Scenario& scenario, const Plant& plant) {
  const FeedbackSettings& feedback = scenario.feedback;
  if (!feedback.enabled) return;
  const mjModel* m = plant.model();
  const double dt = m->opt.timestep;
  for (int i = 0; i < kChannelCount; ++i) {
    // The joint's diagonal inertia at the initial pose (kg m^2), as
    // MuJoCo compiled it: the body about the pivot plus armature.
    const double inertia = m->dof_M0[plant.dof_address() + i];
    const double kp = feedback.kp_nm_per_rad[i];
    const double kd = feedback.kd_nms_per_rad[i];
    const double stiffness = std::sqrt(kp / inertia) * dt;
    if (!(stiffness < kMaxFeedbackStepProduct)) {
      const double most = kMaxFeedbackStepProduct * kMaxFeedbackStepProduct *
                          inertia / (dt * dt);
      FailAtKey(scenario, fmt::format("feedback.kp_nm_per_rad[{}]", i),
                fmt::format("expected a gain the physics step can fly "
                            "(sqrt(kp / I) * plant.timestep_s < {}, I = {:.4g} "
                            "kg m^2 about {} from the model, so kp < {:.4g} "
                            "N m/rad), got {} ({:.3g})",
                            kMaxFeedbackStepProduct, inertia, kChannelNames[i],
                            most, kp, stiffness));
    }
    const double damping = kd * dt / inertia;
    if (!(damping < kMaxFeedbackStepProduct)) {
      const double most = kMaxFeedbackStepProduct * inertia / dt;
      FailAtKey(scenario, fmt::format("feedback.kd_nms_per_rad[{}]", i),
                fmt::format("expected a gain the physics step can fly "
                            "(kd * plant.timestep_s / I < {}, I = {:.4g} kg "
                            "m^2 about {} from the model, so kd < {:.4g} "
                            "N m s/rad), got {} ({:.3g})",
                            kMaxFeedbackStepProduct, inertia, kChannelNames[i],
                            most, kd, damping));
    }
  }
}

void CheckSampledReference(const Scenario& scenario,
                           const Eigen::MatrixXd& reference) {
  const double ts = scenario.timing.sample_period_s;
  for (int c = 0; c < kChannelCount && c < reference.cols(); ++c) {
    const bool yaw = c == 2;
    const double limit = yaw ? std::numbers::pi : scenario.plant.tilt_limit_rad;
    Eigen::Index row = 0;
    double peak = 0.0;
    for (Eigen::Index n = 0; n < reference.rows(); ++n) {
      const double value = reference(n, c);
      if (!std::isfinite(value)) {
        row = n;
        peak = value;
        break;
      }
      if (std::abs(value) > std::abs(peak)) {
        row = n;
        peak = value;
      }
    }
    if (std::isfinite(peak) && std::abs(peak) < limit) continue;
    FailAtKey(
        scenario, fmt::format("reference.{}", kChannelNames[c]),
        fmt::format("expected a reference within +-{:.4g} rad ({}), got {} "
                    "rad at t = {:.4g} s",
                    limit,
                    yaw ? "the measured yaw wraps at pi"
                        : "plant.tilt_limit_rad: beyond it every trial is "
                          "declared diverged",
                    peak, static_cast<double>(row) * ts));
  }
}

void CheckLiftedModel(const Scenario& scenario, const LiftedModel& lifted) {
  const double sigma = LargestSingularValue(lifted);
  const double bound = 2.0 / (sigma * sigma);
  const std::string key =
      scenario.feedback.enabled ? "feedback.kp_nm_per_rad" : "controller_model";
  if (!(std::isfinite(sigma) && sigma > 0.0)) {
    FailAtKey(scenario, key,
              fmt::format("expected a controller model whose lifted G has a "
                          "finite largest singular value > 0, got {} ({})",
                          sigma, kModelKeys));
  }
  if (!(std::isfinite(bound) && bound > 0.0)) {
    FailAtKey(scenario, key,
              fmt::format("expected a controller model whose gradient gain "
                          "bound 2 / sigma_max(G)^2 is a finite number > 0, "
                          "got {} (sigma_max = {}; {})",
                          bound, sigma, kModelKeys));
  }
}

}  // namespace hbird
