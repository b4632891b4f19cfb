#include "hbird/fit/fit_objective.h"

#include <cmath>
#include <exception>

#include "hbird/base/channels.h"
#include "hbird/trial/campaign.h"

namespace hbird {
namespace {

int ChannelIndex(const std::string& channel) {
  for (int c = 0; c < 3; ++c) {
    if (channel == kChannelNames[c]) return c;
  }
  return 1;
}

}  // namespace

CurveFit CompareCurves(const FitTarget& target,
                       const std::vector<double>& simulated) {
  CurveFit fit;
  fit.simulated_2norm_rad = simulated;
  const double first = simulated.empty() ? std::nan("") : simulated[0];
  for (std::size_t i = 1; i < target.trials.size(); ++i) {
    TrialResidual r;
    r.trial = target.trials[i];
    r.measured_ratio = target.error_2norm_rad[i] / target.error_2norm_rad[0];
    r.simulated_ratio =
        i < simulated.size() ? simulated[i] / first : std::nan("");
    const bool usable =
        std::isfinite(r.simulated_ratio) && r.simulated_ratio > 0.0;
    r.log_residual = usable ? std::log(r.simulated_ratio / r.measured_ratio)
                            : kFailedLogResidual;
    // A diverging curve is no better than a failed one.
    if (std::abs(r.log_residual) > kFailedLogResidual) {
      r.log_residual = std::copysign(kFailedLogResidual, r.log_residual);
    }
    r.held_out = target.IsHeldOut(r.trial);
    if (!r.held_out) fit.objective += r.log_residual * r.log_residual;
    fit.residuals.push_back(r);
  }
  return fit;
}

CurveFit SimulateAndCompare(Scenario scenario, const LawRegistry& registry,
                            const FitTarget& target) {
  scenario.trials = target.trials.back();  // later trials cannot matter
  const int channel = ChannelIndex(target.channel);
  std::vector<double> simulated(target.trials.size(), std::nan(""));
  std::string failure;
  try {
    const CampaignResult result = RunCampaign(scenario, registry);
    for (std::size_t i = 0; i < target.trials.size(); ++i) {
      const std::size_t k = static_cast<std::size_t>(target.trials[i] - 1);
      if (k < result.trials.size() && !result.trials[k].diverged) {
        simulated[i] = result.trials[k].error_2norm[channel];
      }
    }
    if (result.diverged) failure = "diverged: " + result.divergence_message;
  } catch (const std::exception& error) {
    failure = error.what();
  }
  CurveFit fit = CompareCurves(target, simulated);
  fit.failure = failure;
  return fit;
}

}  // namespace hbird
