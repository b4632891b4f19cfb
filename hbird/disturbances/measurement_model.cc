#include "hbird/disturbances/measurement_model.h"

#include <algorithm>
#include <random>

namespace hbird {

Eigen::MatrixXd Measure(const Eigen::MatrixXd& output,
                        const MeasurementSettings& settings,
                        std::uint64_t seed) {
  const int rows = static_cast<int>(output.rows());
  Eigen::MatrixXd measured(rows, output.cols());
  for (int n = 0; n < rows; ++n) {
    measured.row(n) = output.row(std::max(0, n - settings.delay_samples));
    for (int c = 0; c < std::min<int>(3, measured.cols()); ++c) {
      measured(n, c) += settings.bias_rad[c];
    }
  }
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int n = 0; n < rows; ++n) {
    for (int c = 0; c < measured.cols(); ++c) {
      const double sd = settings.noise_std_rad[c];
      if (sd > 0) measured(n, c) += sd * normal(rng);
    }
  }
  return measured;
}

}  // namespace hbird
