// What the learning law sees of the angles: delayed by whole ILC samples,
// offset by a constant bias, with seeded Gaussian noise. Eigen only.
#ifndef HBIRD_DISTURBANCES_MEASUREMENT_MODEL_H_
#define HBIRD_DISTURBANCES_MEASUREMENT_MODEL_H_

#include <Eigen/Dense>
#include <cstdint>

#include "hbird/scenario/scenario.h"

namespace hbird {

// `output`: S x 3 true angles, row n at time n Ts. Row n of the result is
// row n - delay of `output` (row 0 before the first sample) plus the bias
// plus noise.
Eigen::MatrixXd Measure(const Eigen::MatrixXd& output,
                        const MeasurementSettings& settings,
                        std::uint64_t seed);

inline bool IsIdeal(const MeasurementSettings& s) {
  for (int c = 0; c < 3; ++c) {
    if (s.noise_std_rad[c] != 0 || s.bias_rad[c] != 0) return false;
  }
  return s.delay_samples == 0;
}

}  // namespace hbird

#endif  // HBIRD_DISTURBANCES_MEASUREMENT_MODEL_H_
