// A campaign: K trials of one scenario, the learning law updating the input
// between trials. Reports each trial to an observer as it finishes.
#ifndef HBIRD_CAMPAIGN_H_
#define HBIRD_CAMPAIGN_H_

#include <Eigen/Dense>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "hbird/scenario.h"
#include "hbird/trial_record.h"

namespace hbird {

struct TrialMetrics {
  int trial = 0;
  std::array<double, 3> error_2norm = {0, 0, 0};  // rad, over the N samples
  std::array<double, 3> error_rms_rad = {0, 0, 0};
  double input_2norm = 0.0;  // N m, lifted ILC input of this trial
  int saturated_samples = 0;
  bool diverged = false;
  double law_gain = 0.0;   // gain the law used to make this trial's successor
  double elapsed_s = 0.0;  // wall time of this trial (simulation + update)
};

struct CampaignResult {
  std::vector<TrialMetrics> trials;
  std::vector<std::string> warnings;
  std::vector<int> relative_degrees;
  bool diverged = false;           // some trial diverged; the campaign stopped
  std::string divergence_message;  // one line when diverged
};

// Called after each trial with its record and metrics (for progress lines,
// CSV writers, renderers). May be empty.
using TrialObserver =
    std::function<void(const TrialRecord&, const TrialMetrics&)>;

// Runs the campaign. Throws std::runtime_error (one line) for set-up errors
// (model file, law settings); a diverging trial is reported in the result.
CampaignResult RunCampaign(const Scenario& scenario,
                           const TrialObserver& observer = {});

}  // namespace hbird

#endif  // HBIRD_CAMPAIGN_H_
