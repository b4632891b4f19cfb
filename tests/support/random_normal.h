// Seeded N(0, 0.1^2) test data (std::mt19937, std::normal_distribution), the
// same on every machine for one seed: inputs, errors and references for the
// law, rig and prediction tests.
#ifndef HBIRD_TESTS_SUPPORT_RANDOM_NORMAL_H_
#define HBIRD_TESTS_SUPPORT_RANDOM_NORMAL_H_

#include <Eigen/Dense>
#include <random>

namespace hbird::testing {

inline Eigen::VectorXd RandomNormalVector(int size, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal(0.0, 0.1);
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i) v[i] = normal(generator);
  return v;
}

// Drawn row by row.
inline Eigen::MatrixXd RandomNormalMatrix(int rows, int cols, unsigned seed) {
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal(0.0, 0.1);
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) m(i, j) = normal(generator);
  }
  return m;
}

}  // namespace hbird::testing

#endif  // HBIRD_TESTS_SUPPORT_RANDOM_NORMAL_H_
