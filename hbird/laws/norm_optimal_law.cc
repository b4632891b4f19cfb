#include "hbird/laws/norm_optimal_law.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "hbird/base/error_kinds.h"
#include "hbird/ilc/task_lifted_model.h"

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

// Whole number of updates: rejects 2.5 (counts, not durations).
int ParseGrowthTrials(const LawConfig& config) {
  const double value = config.Number("q_growth_trials");
  if (value != std::floor(value) || value > 1e6) {
    std::ostringstream message;
    message << config.prefix()
            << ".q_growth_trials: expected a whole number of trials 0..1e6, "
               "got "
            << value;
    throw ConfigError(message.str());
  }
  return static_cast<int>(value);
}

}  // namespace

NormOptimalLaw::NormOptimalLaw(const LawConfig& config)
    : q_(config.PerChannel("q")),
      r_(config.PerChannel("r")),
      solver_(ParseSolver(config)),
      q_growth_(config.Number("q_growth")),
      q_growth_trials_(ParseGrowthTrials(config)) {}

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
        {"dense", "riccati"}},
       {"q_growth",
        "iteration-varying weight (paper's assumption IV): Q_k = Q * "
        "q_growth^min(k-1, q_growth_trials) at update k; 1 = fixed Q",
        {1.0},
        0.0,
        false},
       {"q_growth_trials",
        "updates over which Q_k grows, then holds (whole number)",
        {1000.0},
        -0.5,
        false}},
      {"NO-ILC"}};  // the paper's name for it
}

double NormOptimalLaw::last_gain() const {
  return q_growth_ == 1.0 ? 0.0 / 0.0 : last_scale_;
}

std::unique_ptr<LearningLaw> NormOptimalLaw::FrozenAtLastGain() const {
  std::vector<double> q(q_.data(), q_.data() + q_.size());
  for (double& weight : q) weight *= last_scale_;
  const std::vector<double> r(r_.data(), r_.data() + r_.size());
  const LawConfig config(
      Info().settings,
      {{"q", q},
       {"r", r},
       {"solver", {static_cast<double>(static_cast<int>(solver_))}}},
      static_cast<int>(q_.size()));
  return std::make_unique<NormOptimalLaw>(config);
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
  gramian_.resize(0, 0);
  updates_ = 0;
  last_scale_ = 1.0;
  // A point-to-point task: the weighted operator S G; a uniform weight is
  // the plain problem (S = I), solved on the base model as before.
  const TaskLiftedModel* task = TaskOf(model);
  const LiftedModel* law_model = &model;
  output_scale_.resize(0);
  if (task != nullptr) {
    if (task->uniform_weight()) {
      law_model = &task->base();
    } else {
      output_scale_ = task->output_scale();
    }
  }
  const LiftedModel& plain = task != nullptr ? task->base() : model;
  if (solver_ == NormOptimalSolver::kRiccati &&
      dynamic_cast<const StateSpaceLiftedModel*>(&plain) == nullptr) {
    throw std::invalid_argument(
        "norm-optimal: solver riccati needs a state-space lifted model");
  }
  model_ = law_model;
  riccati_model_ = &plain;
  try {
    Factorise(1.0);
  } catch (...) {
    model_ = nullptr;
    throw;
  }
  return {};
}

void NormOptimalLaw::Factorise(double scale) {
  const LiftedModel& model = *model_;
  const int p = model.num_outputs();
  const int m = model.num_inputs();
  const int num_samples = model.num_samples();
  factored_scale_ = scale;
  if (solver_ == NormOptimalSolver::kRiccati) {
    const auto& state_space =
        dynamic_cast<const StateSpaceLiftedModel&>(*riccati_model_);
    riccati_ = std::make_unique<NormOptimalRiccatiSolver>(
        state_space.model(), num_samples, model.relative_degrees(), q_ * scale,
        r_, output_scale_);
    return;
  }
  Eigen::MatrixXd normal;
  if (gramian_.size() == 0) {
    // (Q^1/2 G)^T (Q^1/2 G), lower triangle.
    const Eigen::MatrixXd weighted_g =
        q_lifted_.cwiseSqrt().asDiagonal() * model.ToDense();
    if (output_scale_.size() != 0) {
      // Point-to-point: only the weighted rows count (few, for instants).
      std::vector<int> rows;
      for (int i = 0; i < output_scale_.size(); ++i) {
        if (output_scale_(i) != 0.0) rows.push_back(i);
      }
      normal = Eigen::MatrixXd::Zero(weighted_g.cols(), weighted_g.cols());
      if (!rows.empty()) {
        normal.selfadjointView<Eigen::Lower>().rankUpdate(
            weighted_g(rows, Eigen::all).transpose());
      }
    } else if (IsBlockToeplitz(weighted_g, p, m)) {
      normal = ToeplitzGramian(weighted_g, p, m);
    } else {
      normal = Eigen::MatrixXd::Zero(weighted_g.cols(), weighted_g.cols());
      normal.selfadjointView<Eigen::Lower>().rankUpdate(weighted_g.transpose());
    }
    if (q_growth_ != 1.0) gramian_ = normal;  // refactorised at each Q_k
  } else {
    normal = gramian_;
  }
  if (scale != 1.0) normal *= scale;
  normal.diagonal() += Lift(r_, num_samples);
  dense_factor_.reset();
  dense_factor_.emplace(normal);  // reads the lower triangle only
  if (dense_factor_->info() != Eigen::Success) {
    dense_factor_.reset();
    throw std::runtime_error(
        "norm-optimal: R + G^T Q G is not positive definite (round-off?)");
  }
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
  const int held = std::min(updates_, q_growth_trials_);
  const double scale = q_growth_ == 1.0 ? 1.0 : std::pow(q_growth_, held);
  if (!std::isfinite(scale)) {
    throw RunError("norm-optimal: Q_k = Q * q_growth^" + std::to_string(held) +
                   " overflows; lower q_growth or q_growth_trials");
  }
  if (scale != factored_scale_) Factorise(scale);
  ++updates_;
  last_scale_ = scale;
  if (riccati_ != nullptr) return input + riccati_->Solve(error);
  return input + dense_factor_->solve(
                     model_->Adjoint((scale * q_lifted_).cwiseProduct(error)));
}

}  // namespace hbird
