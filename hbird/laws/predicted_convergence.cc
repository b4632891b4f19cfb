#include "hbird/laws/predicted_convergence.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace hbird {
namespace {

// Lifted vectors are stacked sample by sample (lifted_model.h): moving a
// signal d samples later moves it d * width elements down.
Eigen::VectorXd ShiftLater(const Eigen::VectorXd& v, int samples, int width) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(v.size());
  const Eigen::Index shift = static_cast<Eigen::Index>(samples) * width;
  if (shift < v.size()) out.tail(v.size() - shift) = v.head(v.size() - shift);
  return out;
}

Eigen::VectorXd ShiftEarlier(const Eigen::VectorXd& v, int samples, int width) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(v.size());
  const Eigen::Index shift = static_cast<Eigen::Index>(samples) * width;
  if (shift < v.size()) out.head(v.size() - shift) = v.tail(v.size() - shift);
  return out;
}

// Slack for "did not grow": round-off in a norm of ~1e3 terms.
constexpr double kMonotoneSlack = 1e-12;

// If no channel of `map` (stacked sample by sample, `channels` wide) feeds
// another, the per-channel blocks, whose eigenvalues and singular values
// together are the map's; otherwise empty. The stand's axes decouple at
// level attitude, and three N x N decompositions cost a ninth of one
// 3N x 3N decomposition.
std::vector<Eigen::MatrixXd> DecoupledChannelBlocks(const Eigen::MatrixXd& map,
                                                    int channels) {
  if (channels < 2 || map.rows() != map.cols() || map.rows() % channels != 0) {
    return {};
  }
  const double scale = map.cwiseAbs().maxCoeff();
  for (Eigen::Index j = 0; j < map.cols(); ++j) {
    for (Eigen::Index i = 0; i < map.rows(); ++i) {
      if (i % channels != j % channels && std::abs(map(i, j)) > 1e-13 * scale) {
        return {};
      }
    }
  }
  std::vector<Eigen::MatrixXd> blocks;
  const Eigen::Index n = map.rows() / channels;
  for (int c = 0; c < channels; ++c) {
    blocks.push_back(
        map(Eigen::seqN(c, n, channels), Eigen::seqN(c, n, channels)));
  }
  return blocks;
}

}  // namespace

DelayedLiftedModel::DelayedLiftedModel(const LiftedModel& model,
                                       int delay_samples)
    : model_(model), delay_samples_(delay_samples) {
  if (delay_samples < 0) {
    throw std::invalid_argument("DelayedLiftedModel: delay must be >= 0");
  }
}

Eigen::VectorXd DelayedLiftedModel::Apply(const Eigen::VectorXd& u) const {
  // Time invariance: delaying the input delays the output.
  return ShiftLater(model_.Apply(u), delay_samples_, num_outputs());
}

Eigen::VectorXd DelayedLiftedModel::Adjoint(const Eigen::VectorXd& e) const {
  return model_.Adjoint(ShiftEarlier(e, delay_samples_, num_outputs()));
}

Eigen::MatrixXd DelayedLiftedModel::ToDense() const {
  const Eigen::MatrixXd g = model_.ToDense();
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(g.rows(), g.cols());
  const Eigen::Index shift =
      static_cast<Eigen::Index>(delay_samples_) * num_outputs();
  if (shift < g.rows()) {
    out.bottomRows(g.rows() - shift) = g.topRows(g.rows() - shift);
  }
  return out;
}

Eigen::VectorXd LearningStep(LearningLaw& law, const Eigen::VectorXd& error,
                             int input_size) {
  return law.Update(Eigen::VectorXd::Zero(input_size), error);
}

Eigen::MatrixXd LearningMatrix(LearningLaw& law, int input_size,
                               int output_size) {
  Eigen::MatrixXd columns(input_size, output_size);
  for (int j = 0; j < output_size; ++j) {
    columns.col(j) =
        LearningStep(law, Eigen::VectorXd::Unit(output_size, j), input_size);
  }
  return columns;
}

Eigen::MatrixXd ErrorMap(const Eigen::MatrixXd& g_true,
                         const Eigen::MatrixXd& learning) {
  Eigen::MatrixXd e = -g_true * learning;
  e.diagonal().array() += 1.0;
  return e;
}

double SpectralRadius(const Eigen::MatrixXd& matrix) {
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(
      matrix,
      /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success) return ContractionPrediction::kNaN;
  return solver.eigenvalues().cwiseAbs().maxCoeff();
}

double SpectralNorm(const Eigen::MatrixXd& matrix) {
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(matrix);
  return svd.singularValues()(0);
}

ContractionPrediction PredictContraction(LearningLaw& law,
                                         const LiftedModel& g_true,
                                         const Eigen::VectorXd& first_error,
                                         int trials, bool with_spectrum) {
  ContractionPrediction prediction;
  const double first_norm = first_error.norm();
  Eigen::VectorXd e = first_error;
  double previous = first_norm;
  for (int k = 1; k < trials; ++k) {
    e -= g_true.Apply(LearningStep(law, e, g_true.input_size()));
    const double norm = e.norm();
    if (norm > previous * (1.0 + kMonotoneSlack)) prediction.monotone = false;
    previous = norm;
  }
  if (first_norm > 0 && trials > 1) {
    prediction.final_ratio = e.norm() / first_norm;
    prediction.rate = std::pow(prediction.final_ratio, 1.0 / (trials - 1));
  }
  if (with_spectrum) {
    const Eigen::MatrixXd map = ErrorMap(
        g_true.ToDense(),
        LearningMatrix(law, g_true.input_size(), g_true.output_size()));
    const std::vector<Eigen::MatrixXd> blocks =
        DecoupledChannelBlocks(map, g_true.num_outputs());
    if (blocks.empty()) {
      prediction.spectral_radius = SpectralRadius(map);
      prediction.norm_2 = SpectralNorm(map);
    } else {
      prediction.spectral_radius = 0.0;
      prediction.norm_2 = 0.0;
      for (const Eigen::MatrixXd& block : blocks) {
        prediction.spectral_radius =
            std::max(prediction.spectral_radius, SpectralRadius(block));
        prediction.norm_2 = std::max(prediction.norm_2, SpectralNorm(block));
      }
    }
  }
  return prediction;
}

LinearPrediction PlanLinearPrediction(std::unique_ptr<LearningLaw> law,
                                      const std::string& name,
                                      const LiftedModel& nominal,
                                      const Eigen::VectorXd& first_error) {
  LinearPrediction plan;
  const std::string not_linear = fmt::format(
      "law '{}' does not declare itself a fixed linear map u_(k+1) = u_k + "
      "L e_k, so it is not predicted as one",
      name);
  switch (law->form()) {
    case LawForm::kFixedLinear:
      plan.law = std::move(law);
      return plan;
    case LawForm::kVaryingGain: {
      law->Update(Eigen::VectorXd::Zero(nominal.input_size()), first_error);
      plan.first_gain = law->last_gain();
      // No gain to freeze at (0 / 0 on a zero error): freezing would build a
      // law from a NaN setting, which names a key the file does not have.
      if (!std::isfinite(plan.first_gain)) {
        plan.skipped = not_linear + " (its first gain is not finite)";
        return plan;
      }
      plan.law = law->FrozenAtLastGain();
      if (plan.law == nullptr || plan.law->form() != LawForm::kFixedLinear) {
        plan.law.reset();
        plan.skipped = not_linear + " (it has no fixed-gain form)";
        return plan;
      }
      plan.law->Reset(nominal);
      plan.frozen = true;
      return plan;
    }
    case LawForm::kOther:
      break;
  }
  // Issue 20's hook: predicting such a law by running its own Update on the
  // linear model (only when the user asks, bounded in time) goes here.
  plan.skipped = not_linear;
  return plan;
}

MeasuredContraction MeasureContraction(const Eigen::VectorXd& error_norms) {
  MeasuredContraction measured;
  const Eigen::Index trials = error_norms.size();
  if (trials == 0) return measured;
  const double first = error_norms[0];
  for (Eigen::Index k = 1; k < trials; ++k) {
    // NaN (a diverged trial) is not a decrease either.
    if (!(error_norms[k] <= error_norms[k - 1] * (1.0 + kMonotoneSlack))) {
      measured.monotone = false;
    }
  }
  for (Eigen::Index k = 0; k < trials; ++k) {
    const double ratio = error_norms[k] / first;
    if (measured.trials_to_10_percent < 0 && ratio <= 0.1) {
      measured.trials_to_10_percent = static_cast<int>(k + 1);
    }
    if (measured.trials_to_1_percent < 0 && ratio <= 0.01) {
      measured.trials_to_1_percent = static_cast<int>(k + 1);
    }
  }
  if (trials > 1 && first > 0) {
    measured.final_ratio = error_norms[trials - 1] / first;
    measured.rate = std::pow(measured.final_ratio, 1.0 / (trials - 1));
    measured.last_ratio = error_norms[trials - 1] / error_norms[trials - 2];
  }
  return measured;
}

}  // namespace hbird
