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
  // rad, over the N samples; with `tracking:` the weighted norm
  // sqrt(sum w e^2) (and RMS sqrt(sum w e^2 / sum w)), the one the law
  // learns (trial/tracking_task.h).
  std::array<double, 3> error_2norm = {0, 0, 0};
  std::array<double, 3> error_rms_rad = {0, 0, 0};
  // With `tracking:` only: the unweighted 2-norm over the whole trial.
  bool weighted = false;
  std::array<double, 3> full_error_2norm = {0, 0, 0};
  double input_2norm = 0.0;  // N m, lifted ILC input of this trial
  int saturated_samples = 0;
  bool diverged = false;
  double law_gain = 0.0;   // gain the law used to make this trial's successor
  double elapsed_s = 0.0;  // wall time of this trial (simulation + update)
  std::vector<std::string> events;  // names of the events covering it
};

}  // namespace hbird

#endif  // HBIRD_TRIAL_TRIAL_METRICS_H_
