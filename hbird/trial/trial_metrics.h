// What one trial measured: the numbers every output (summary.json,
// trials.csv, progress lines, sweeps) reports per trial.
#ifndef HBIRD_TRIAL_TRIAL_METRICS_H_
#define HBIRD_TRIAL_TRIAL_METRICS_H_

#include <array>
#include <string>
#include <vector>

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
  std::vector<std::string> events;  // names of the events covering it
};

}  // namespace hbird

#endif  // HBIRD_TRIAL_TRIAL_METRICS_H_
