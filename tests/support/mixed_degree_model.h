// A small MIMO model whose outputs have relative degrees 1, 2 and 3 (an
// x0 <- x1 <- x2 chain plus a direct input), for the tests of the
// structured norm-optimal solvers: over-estimated degrees put non-zero
// blocks above G's block diagonal.
#ifndef HBIRD_TESTS_MIXED_DEGREE_MODEL_H_
#define HBIRD_TESTS_MIXED_DEGREE_MODEL_H_

#include <Eigen/Dense>

#include "hbird/ilc/linear_model.h"

namespace hbird::testing {

inline DiscreteLinearModel MixedDegreeModel() {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(4, 4);
  a(0, 1) = 1;
  a(1, 2) = 1;
  a.diagonal() << 0.9, 0.8, 0.95, 0.7;
  a(3, 0) = 0.3;
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(4, 3);
  b(2, 0) = 1;
  b(2, 1) = -0.6;
  b(3, 2) = 1;
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(3, 4);
  c(0, 2) = 1;
  c(0, 3) = 0.5;
  c(1, 1) = 1;
  c(2, 0) = 1;
  return DiscreteLinearModel{a, b, c, 0.01};
}

}  // namespace hbird::testing

#endif  // HBIRD_TESTS_MIXED_DEGREE_MODEL_H_
