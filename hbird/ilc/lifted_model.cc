#include "hbird/ilc/lifted_model.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

namespace hbird {
namespace {

void CheckRelativeDegrees(const std::vector<int>& degrees, int num_outputs) {
  if (static_cast<int>(degrees.size()) != num_outputs) {
    throw std::invalid_argument(
        "lifted model: " + std::to_string(degrees.size()) +
        " relative degrees given for " + std::to_string(num_outputs) +
        " output channels");
  }
  for (int r : degrees) {
    if (r < 1) {
      throw std::invalid_argument(
          "lifted model: relative degrees must be >= 1, got " +
          std::to_string(r));
    }
  }
}

void CheckSamples(int num_samples) {
  if (num_samples < 1) {
    throw std::invalid_argument("lifted model: need >= 1 sample, got " +
                                std::to_string(num_samples));
  }
}

int MaxDegree(const std::vector<int>& degrees) {
  return *std::max_element(degrees.begin(), degrees.end());
}

void CheckSize(const Eigen::VectorXd& v, int expected, const char* what) {
  if (v.size() != expected) {
    throw std::invalid_argument(std::string("lifted model: ") + what +
                                " has size " + std::to_string(v.size()) +
                                ", expected " + std::to_string(expected));
  }
}

// Block row n, block column j, row c: row c of C A^(n-j+r_c-1) B, zero when
// the power is negative (input after the output time).
Eigen::MatrixXd BuildLiftedMatrix(const DiscreteLinearModel& model,
                                  int num_samples,
                                  const std::vector<int>& degrees) {
  const int m = model.num_inputs();
  const int p = model.num_outputs();
  const int max_power = num_samples - 1 + MaxDegree(degrees) - 1;
  std::vector<Eigen::MatrixXd> markov;
  markov.reserve(max_power + 1);
  Eigen::MatrixXd a_power_b = model.b;
  for (int k = 0; k <= max_power; ++k) {
    markov.push_back(model.c * a_power_b);
    a_power_b = model.a * a_power_b;
  }
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(num_samples * p, num_samples * m);
  for (int n = 0; n < num_samples; ++n) {
    for (int c = 0; c < p; ++c) {
      const int last_column = std::min(num_samples - 1, n + degrees[c] - 1);
      for (int j = 0; j <= last_column; ++j) {
        g.block(n * p + c, j * m, 1, m) = markov[n - j + degrees[c] - 1].row(c);
      }
    }
  }
  return g;
}

}  // namespace

DenseLiftedModel::DenseLiftedModel(const DiscreteLinearModel& model,
                                   int num_samples,
                                   std::vector<int> relative_degrees)
    : num_samples_(num_samples),
      num_inputs_(model.num_inputs()),
      num_outputs_(model.num_outputs()),
      relative_degrees_(std::move(relative_degrees)) {
  CheckDimensions(model);
  CheckSamples(num_samples_);
  CheckRelativeDegrees(relative_degrees_, num_outputs_);
  g_ = BuildLiftedMatrix(model, num_samples_, relative_degrees_);
}

DenseLiftedModel::DenseLiftedModel(Eigen::MatrixXd g, int num_inputs,
                                   int num_outputs,
                                   std::vector<int> relative_degrees)
    : g_(std::move(g)),
      num_inputs_(num_inputs),
      num_outputs_(num_outputs),
      relative_degrees_(std::move(relative_degrees)) {
  if (num_inputs_ < 1 || num_outputs_ < 1 || g_.cols() % num_inputs_ != 0 ||
      g_.rows() % num_outputs_ != 0 ||
      g_.rows() / num_outputs_ != g_.cols() / num_inputs_) {
    throw std::invalid_argument(
        "DenseLiftedModel: a " + std::to_string(g_.rows()) + "x" +
        std::to_string(g_.cols()) + " matrix is not N samples of " +
        std::to_string(num_outputs_) + " outputs by N samples of " +
        std::to_string(num_inputs_) + " inputs");
  }
  num_samples_ = static_cast<int>(g_.cols() / num_inputs_);
  CheckSamples(num_samples_);
  CheckRelativeDegrees(relative_degrees_, num_outputs_);
}

Eigen::VectorXd DenseLiftedModel::Apply(const Eigen::VectorXd& u) const {
  CheckSize(u, input_size(), "input");
  return g_ * u;
}

Eigen::VectorXd DenseLiftedModel::Adjoint(const Eigen::VectorXd& e) const {
  CheckSize(e, output_size(), "error");
  return g_.transpose() * e;
}

StateSpaceLiftedModel::StateSpaceLiftedModel(DiscreteLinearModel model,
                                             int num_samples,
                                             std::vector<int> relative_degrees)
    : model_(std::move(model)),
      num_samples_(num_samples),
      relative_degrees_(std::move(relative_degrees)) {
  CheckDimensions(model_);
  CheckSamples(num_samples_);
  CheckRelativeDegrees(relative_degrees_, model_.num_outputs());
}

Eigen::VectorXd StateSpaceLiftedModel::Apply(const Eigen::VectorXd& u) const {
  CheckSize(u, input_size(), "input");
  const int m = num_inputs();
  const int p = num_outputs();
  const int last_time = num_samples_ - 1 + MaxDegree(relative_degrees_);
  Eigen::VectorXd y(output_size());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(model_.num_states());
  // Step t -> t+1, then read every channel whose shifted sample is time t+1.
  for (int t = 0; t < last_time; ++t) {
    x = model_.a * x;
    if (t < num_samples_) x.noalias() += model_.b * u.segment(t * m, m);
    const int time = t + 1;
    for (int c = 0; c < p; ++c) {
      const int n = time - relative_degrees_[c];
      if (n >= 0 && n < num_samples_) y(n * p + c) = model_.c.row(c).dot(x);
    }
  }
  return y;
}

Eigen::VectorXd StateSpaceLiftedModel::Adjoint(const Eigen::VectorXd& e) const {
  CheckSize(e, output_size(), "error");
  const int m = num_inputs();
  const int p = num_outputs();
  const int last_time = num_samples_ - 1 + MaxDegree(relative_degrees_);
  Eigen::VectorXd v(input_size());
  // Costate lambda(s) = A^T lambda(s+1) + sum_c C_c^T e_c(s - r_c), and
  // (G^T e)(t) = B^T lambda(t+1): the transpose of Apply's recursion.
  Eigen::VectorXd costate = Eigen::VectorXd::Zero(model_.num_states());
  for (int time = last_time; time >= 1; --time) {
    costate = model_.a.transpose() * costate;
    for (int c = 0; c < p; ++c) {
      const int n = time - relative_degrees_[c];
      if (n >= 0 && n < num_samples_) {
        costate += model_.c.row(c).transpose() * e(n * p + c);
      }
    }
    const int t = time - 1;
    if (t < num_samples_)
      v.segment(t * m, m).noalias() = model_.b.transpose() * costate;
  }
  return v;
}

Eigen::MatrixXd StateSpaceLiftedModel::ToDense() const {
  return BuildLiftedMatrix(model_, num_samples_, relative_degrees_);
}

double LargestSingularValue(const LiftedModel& g, int max_iterations,
                            double relative_tolerance) {
  // Restarted Lanczos on G^T G: the top singular values of a lifted
  // Toeplitz G cluster, where plain power iteration stalls short of sigma_max.
  constexpr int kKrylovDimension = 40;
  const int size = g.input_size();
  const int dimension = std::min(kKrylovDimension, size);
  // Fixed seed: the same model always gives the same bound and warnings.
  std::mt19937 generator(12345);
  std::uniform_real_distribution<double> uniform(0.5, 1.5);
  Eigen::VectorXd start(size);
  for (int i = 0; i < size; ++i) start(i) = uniform(generator);
  start.normalize();

  double sigma_squared = 0.0;
  int products = 0;  // applications of G^T G
  Eigen::MatrixXd basis(size, dimension + 1);
  while (products < std::max(1, max_iterations)) {
    basis.col(0) = start;
    Eigen::VectorXd alpha = Eigen::VectorXd::Zero(dimension);
    Eigen::VectorXd beta = Eigen::VectorXd::Zero(dimension);
    int steps = 0;
    double scale = 0.0;  // largest |alpha|: the size of G^T G seen so far
    for (; steps < dimension; ++steps) {
      Eigen::VectorXd w = g.Adjoint(g.Apply(basis.col(steps)));
      ++products;
      alpha(steps) = basis.col(steps).dot(w);
      scale = std::max(scale, std::abs(alpha(steps)));
      // Full re-orthogonalisation, twice: cheap at this dimension.
      for (int pass = 0; pass < 2; ++pass) {
        const auto previous = basis.leftCols(steps + 1);
        w -= previous * (previous.transpose() * w);
      }
      beta(steps) = w.norm();
      // Relative to the operator, not to this step's alpha: a rank-deficient
      // G (point-to-point, task_lifted_model.h) reaches its null space, where
      // alpha is round-off too and w / beta would be noise, not Krylov.
      if (beta(steps) <= 1e-12 * scale) {
        ++steps;  // invariant subspace: the Ritz values are exact
        beta(steps - 1) = 0.0;
        break;
      }
      basis.col(steps + 1) = w / beta(steps);
    }
    Eigen::MatrixXd tridiagonal = Eigen::MatrixXd::Zero(steps, steps);
    tridiagonal.diagonal() = alpha.head(steps);
    for (int i = 0; i + 1 < steps; ++i) {
      tridiagonal(i, i + 1) = tridiagonal(i + 1, i) = beta(i);
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ritz(tridiagonal);
    sigma_squared = ritz.eigenvalues()(steps - 1);  // ascending order
    const Eigen::VectorXd top = ritz.eigenvectors().col(steps - 1);
    if (!(sigma_squared > 0.0)) return 0.0;
    // ||G^T G y - theta y|| for the Ritz vector y bounds the error in theta.
    const double residual = beta(steps - 1) * std::abs(top(steps - 1));
    if (residual <= relative_tolerance * sigma_squared) break;
    start = (basis.leftCols(steps) * top).normalized();
  }
  return std::sqrt(sigma_squared);
}

}  // namespace hbird
