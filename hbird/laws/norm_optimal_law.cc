#include "hbird/laws/norm_optimal_law.h"

#include <sstream>
#include <stdexcept>
#include <vector>

namespace hbird {
namespace {

// The solver setting is a choice (LawConfig checked it is 0 or 1): the
// index of its word in Info()'s list.
NormOptimalSolver ParseSolver(const LawConfig& config) {
  return config.Number("solver") == 1.0 ? NormOptimalSolver::kRiccati
                                        : NormOptimalSolver::kDenseCholesky;
}

// Each channel's weight repeated over the samples (stacked sample by sample).
Eigen::VectorXd Lift(const Eigen::VectorXd& per_channel, int num_samples) {
  return per_channel.replicate(num_samples, 1);
}

// Whether every block (n, j) of g equals block (n - 1, j - 1): true for G
// built from a time-invariant model, false for a wrapped arbitrary matrix.
bool IsBlockToeplitz(const Eigen::MatrixXd& g, int p, int m) {
  const int samples = static_cast<int>(g.rows() / p);
  for (int n = 1; n < samples; ++n) {
    for (int j = 1; j < samples; ++j) {
      if (g.block(n * p, j * m, p, m) !=
          g.block((n - 1) * p, (j - 1) * m, p, m)) {
        return false;
      }
    }
  }
  return true;
}

// Lower triangle of G^T Q G for a block-Toeplitz G with blocks h(n - j), by
// M(i, j) = M(i+1, j+1) + h(N-1-i)^T Q h(N-1-j) - h(-1-i)^T Q h(-1-j):
// O(N^2 m^2 p) instead of the O(N^3 m^2 p) product (3.4 s at N = 1000 x 3).
Eigen::MatrixXd ToeplitzGramian(const Eigen::MatrixXd& weighted_g, int p,
                                int m) {
  const int samples = static_cast<int>(weighted_g.rows() / p);
  // Q^1/2 h(k) for k = -(N-1)..N-1, at index k + N - 1.
  std::vector<Eigen::MatrixXd> h(2 * samples - 1);
  for (int k = 0; k < samples; ++k) {
    h[k + samples - 1] = weighted_g.block(k * p, 0, p, m);
    h[samples - 1 - k] = weighted_g.block(0, k * m, p, m);
  }
  auto block = [&](int k) -> const Eigen::MatrixXd& {
    return h[k + samples - 1];
  };
  Eigen::MatrixXd gramian(samples * m, samples * m);
  const int last = samples - 1;
  for (int j = 0; j < samples; ++j) {  // last block row: sum over samples n
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(m, m);
    for (int n = 0; n < samples; ++n) {
      sum.noalias() += block(n - last).transpose() * block(n - j);
    }
    gramian.block(last * m, j * m, m, m) = sum;
  }
  for (int i = last - 1; i >= 0; --i) {
    for (int j = 0; j <= i; ++j) {
      Eigen::MatrixXd next = gramian.block((i + 1) * m, (j + 1) * m, m, m);
      next.noalias() += block(last - i).transpose() * block(last - j);
      next.noalias() -= block(-1 - i).transpose() * block(-1 - j);
      gramian.block(i * m, j * m, m, m) = next;
    }
  }
  return gramian;
}

}  // namespace

NormOptimalLaw::NormOptimalLaw(const LawConfig& config)
    : q_(config.PerChannel("q")),
      r_(config.PerChannel("r")),
      solver_(ParseSolver(config)) {}

LawDescription NormOptimalLaw::Info() {
  // Default r: a mode of G with gain sigma contracts by r / (r + q sigma^2)
  // per trial; 1e-4 contracts modes above ~0.03 rad / (N m) by >= 90%.
  return {
      "norm-optimal",
      "u += (R + G^T Q G)^{-1} G^T Q e: norm-optimal ILC, paper eq. 11",
      {{"q", "error weight per output channel, 1 / rad^2", {1.0}, 0.0, true},
       {"r",
        "input-change weight per input channel, 1 / (N m)^2",
        {1e-4},
        0.0,
        true},
       {"solver",
        "dense: Cholesky of the 3N x 3N system (any model); riccati: LQ "
        "tracking, O(N), needs a state-space lifted model",
        {0.0},
        -1.0,
        false,
        {"dense", "riccati"}}},
      {"NO-ILC"}};  // the paper's name for it
}

std::vector<std::string> NormOptimalLaw::Reset(const LiftedModel& model) {
  const int p = model.num_outputs();
  const int m = model.num_inputs();
  if (q_.size() != p || r_.size() != m) {
    throw std::invalid_argument(
        "norm-optimal: " + std::to_string(q_.size()) + " q and " +
        std::to_string(r_.size()) + " r weights for a model with " +
        std::to_string(p) + " outputs and " + std::to_string(m) + " inputs");
  }
  model_ = nullptr;  // until factorised: Update before a good Reset throws
  const int num_samples = model.num_samples();
  q_lifted_ = Lift(q_, num_samples);
  riccati_.reset();
  dense_factor_.reset();
  if (solver_ == NormOptimalSolver::kRiccati) {
    const auto* state_space =
        dynamic_cast<const StateSpaceLiftedModel*>(&model);
    if (state_space == nullptr) {
      throw std::invalid_argument(
          "norm-optimal: solver riccati needs a state-space lifted model");
    }
    riccati_ = std::make_unique<NormOptimalRiccatiSolver>(
        state_space->model(), num_samples, model.relative_degrees(), q_, r_);
    model_ = &model;
    return {};
  }
  // R + (Q^1/2 G)^T (Q^1/2 G), lower triangle.
  const Eigen::MatrixXd weighted_g =
      q_lifted_.cwiseSqrt().asDiagonal() * model.ToDense();
  Eigen::MatrixXd normal;
  if (IsBlockToeplitz(weighted_g, p, m)) {
    normal = ToeplitzGramian(weighted_g, p, m);
  } else {
    normal = Eigen::MatrixXd::Zero(weighted_g.cols(), weighted_g.cols());
    normal.selfadjointView<Eigen::Lower>().rankUpdate(weighted_g.transpose());
  }
  normal.diagonal() += Lift(r_, num_samples);
  dense_factor_.emplace(normal);  // reads the lower triangle only
  if (dense_factor_->info() != Eigen::Success) {
    dense_factor_.reset();
    throw std::runtime_error(
        "norm-optimal: R + G^T Q G is not positive definite (round-off?)");
  }
  model_ = &model;
  return {};
}

Eigen::VectorXd NormOptimalLaw::Update(const Eigen::VectorXd& input,
                                       const Eigen::VectorXd& error) {
  if (model_ == nullptr) {
    throw std::logic_error("norm-optimal: Update before Reset");
  }
  if (input.size() != model_->input_size() ||
      error.size() != model_->output_size()) {
    throw std::invalid_argument(
        "norm-optimal: input and error must have sizes " +
        std::to_string(model_->input_size()) + " and " +
        std::to_string(model_->output_size()));
  }
  if (riccati_ != nullptr) return input + riccati_->Solve(error);
  return input +
         dense_factor_->solve(model_->Adjoint(q_lifted_.cwiseProduct(error)));
}

}  // namespace hbird
