#include "hbird/plant/controller_model.h"

#include <fmt/format.h>

#include "hbird/ilc/analytic_model.h"
#include "hbird/plant/plant_linearisation.h"
#include "hbird/scenario/scenario_error.h"

namespace hbird {

DiscreteLinearModel BuildControllerModel(const Scenario& scenario,
                                         const Plant& plant) {
  const double ts = scenario.timing.sample_period_s;
  if (scenario.controller_model.source == ModelSource::kIdentified) {
    // Only its lifted form exists (campaign_setup.cc builds it); a caller
    // that needs the state space says so rather than guessing one.
    throw ScenarioError(fmt::format(
        "{}: controller_model.source: identified: this needs a state-space "
        "model of the controller, and an identified model ({}) is its "
        "Markov blocks only (docs/identify.md)",
        scenario.source_file.empty() ? std::string("scenario")
                                     : scenario.source_file,
        scenario.controller_model.file));
  }
  if (scenario.controller_model.source == ModelSource::kLinearised) {
    return LinearisePlant(plant, scenario.feedback, ts);
  }
  // The paper's model: Table 2 inertia, no damping, no gyroscopic term at
  // level attitude (the rotors' net spin is zero at trim).
  AnalyticStandParameters paper;
  PdGains gains;
  if (scenario.feedback.enabled) {
    gains.kp_nm_per_rad = scenario.feedback.kp_nm_per_rad;
    gains.kd_nms_per_rad = scenario.feedback.kd_nms_per_rad;
  }
  const AnalyticDiscretisation method =
      scenario.controller_model.discretisation == Discretisation::kEuler
          ? AnalyticDiscretisation::kEuler
          : AnalyticDiscretisation::kZeroOrderHold;
  return AnalyticAttitudeModel(paper, gains, plant.model()->opt.timestep, ts,
                               method);
}

}  // namespace hbird
