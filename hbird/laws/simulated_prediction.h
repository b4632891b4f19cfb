// The prediction of a law that is no fixed linear map (LawForm::kOther:
// plugins, Python laws, anything that does not say): its own Update run on
// the controller's linear model, trial after trial, e_k = e_1 - G u_k (the
// free response and any repeating disturbance are in e_1 and cancel). Made
// only when the user asks (`--predict-by-update SECONDS` on validate and
// run) and bounded in wall time: the limit is checked between updates, so
// one update that never returns is not stopped. Eigen only.
#ifndef HBIRD_LAWS_SIMULATED_PREDICTION_H_
#define HBIRD_LAWS_SIMULATED_PREDICTION_H_

#include <Eigen/Dense>
#include <limits>
#include <string>

#include "hbird/ilc/lifted_model.h"
#include "hbird/laws/learning_law.h"

namespace hbird {

struct SimulatedPrediction {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd error_norms;  // ||e_1||, ..., one per trial computed
  int trials_requested = 0;
  bool complete = false;      // every requested trial before the time limit
  double final_ratio = kNaN;  // ||e_last|| / ||e_1|| of the trials computed
  bool monotone = true;
  double seconds = 0.0;  // wall time spent in the law's updates
};

// `law` must be Reset on `model`. Runs trials - 1 updates from u_1 = 0 and
// the trial-1 error `first_error`, stopping early (complete = false) once
// `time_limit_s` of wall time have passed. Exceptions from the law
// propagate.
SimulatedPrediction SimulateOwnUpdate(LearningLaw& law,
                                      const LiftedModel& model,
                                      const Eigen::VectorXd& first_error,
                                      int trials, double time_limit_s);

}  // namespace hbird

#endif  // HBIRD_LAWS_SIMULATED_PREDICTION_H_
