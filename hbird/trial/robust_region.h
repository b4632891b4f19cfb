// The certified robustness region of a scenario's law (`hbird robust`,
// `hbird validate`; docs/robustness.md): over the scenario's uncertainty
// set (UncertaintySettings, a box sampled on a grid) the true plants for
// which monotone convergence of ||e_k||_2 is guaranteed, each plant
// linearised where MuJoCo defines it (plant_linearisation.h) and the
// conditions evaluated in ilc/robust_monotone.h:
//   - a law that declares itself u + L e with one L (LawForm::kFixedLinear):
//     certified where ||I - G_true L||_2 < 1 on the lifted operators, exact
//     for the linearised true plant (every e_1, every trial);
//   - gradient ILC (L = beta G^T, detected from L itself): also the
//     frequency-domain condition of Owens, Hatonen & Daley with its margin;
//   - any other law (a gain that varies per trial, plugins, constrained):
//     nothing certified, and the region says why.
#ifndef HBIRD_TRIAL_ROBUST_REGION_H_
#define HBIRD_TRIAL_ROBUST_REGION_H_

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "hbird/ilc/robust_monotone.h"
#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario.h"

namespace hbird {

// Lifted sizes 3N above which the dense SVD is refused (each point is
// O((3N)^3)).
inline constexpr int kRobustDenseLimit = 1800;

struct UncertainAxis {
  std::string key;  // "uncertainty.<key>"
  double low = 0.0;
  double high = 0.0;
  bool log_spaced = false;     // scale factors
  std::vector<double> values;  // the grid, low and high included
};

// The uncertain keys of `u` with their grids (a degenerate interval is one
// value).
std::vector<UncertainAxis> UncertainAxes(const UncertaintySettings& u);

// `base` with each axis's key set to the coordinate (the interval replaces
// the perturbation key's value).
PerturbationSettings PerturbationAt(const PerturbationSettings& base,
                                    const std::vector<UncertainAxis>& axes,
                                    const std::vector<double>& coordinates);

struct RobustPoint {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> coordinates;  // one per axis
  double norm_2 = kNaN;             // ||I - G_true L||_2
  bool certified = false;           // CertifiedMonotone(norm_2)
  FrequencyCondition frequency;     // gradient laws only
  // The law flown for the scenario's trials on this linearised true plant
  // from e_1 = r (what a sweep of the same plant would measure, without
  // the nonlinearity): ||e_K|| / ||e_1|| and whether it fell every trial.
  double flown_final_ratio = kNaN;
  bool flown_monotone = false;
};

struct RobustRegion {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::string law;
  std::string form;           // "fixed linear", "varying gain", "other"
  bool certifiable = false;   // the law is one fixed linear map
  std::string not_certified;  // what is and is not certified, if not
  bool gradient = false;      // L = beta G^T
  double beta = kNaN;
  int trials = 0;       // K, of the scenario
  int num_samples = 0;  // N
  int lifted_size = 0;  // 3N
  int delay_samples = 0;
  int frequency_points = 0;
  double nominal_norm_2 = kNaN;  // ||I - G L|| on the controller's own model
  std::vector<UncertainAxis> axes;
  std::vector<RobustPoint> points;  // the grid, the last axis fastest
  int certified_points = 0;
};

// Throws std::runtime_error (one line naming the scenario file and key) if
// no uncertainty set is declared or 3N is above `dense_limit`.
RobustRegion ComputeRobustRegion(const Scenario& scenario,
                                 const LawRegistry& registry,
                                 int dense_limit = kRobustDenseLimit);

// For one axis: the runs of consecutive certified grid values as
// [first, last] intervals.
std::vector<std::pair<double, double>> CertifiedIntervals(
    const RobustRegion& region);
// The same for the values where the flown error fell every trial.
std::vector<std::pair<double, double>> FlownMonotoneIntervals(
    const RobustRegion& region);

}  // namespace hbird

#endif  // HBIRD_TRIAL_ROBUST_REGION_H_
