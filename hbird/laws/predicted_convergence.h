// Predicted trial-to-trial convergence of a learning law under model
// mismatch (ilc-notes.md, "Robust convergence"): the law is built on the
// nominal G, the trials run on the true G_true, and a linear law with
// learning matrix L (u_{k+1} = u_k + L e_k) gives the error map
//   e_{k+1} = E e_k,  E = I - G_true L.
// Gradient, fixed beta: L = beta G^T; norm-optimal: L = (R + G^T Q G)^-1 G^T Q;
// P/D/PD-type: the shifted error-feedback matrices. Only a law that declares
// itself such a map (LearningLaw::form() == kFixedLinear) is predicted so. A
// law whose gain varies per trial (kVaryingGain: gradient-optimal's beta_k,
// norm-optimal's growing Q_k) is predicted with its first gain held fixed,
// and says so; any other law (kOther: every law that does not say, plugins
// and Python laws by default) is not predicted, with a note. Eigen only.
#ifndef HBIRD_LAWS_PREDICTED_CONVERGENCE_H_
#define HBIRD_LAWS_PREDICTED_CONVERGENCE_H_

#include <Eigen/Dense>
#include <limits>
#include <memory>
#include <string>

#include "hbird/ilc/lifted_model.h"
#include "hbird/laws/learning_law.h"

namespace hbird {

// G_true with the plant receiving u(n - d): the lifted output is shifted by
// d samples (the first d samples of every channel see no input).
class DelayedLiftedModel final : public LiftedModel {
 public:
  // `model` must outlive this.
  DelayedLiftedModel(const LiftedModel& model, int delay_samples);

  int num_samples() const override { return model_.num_samples(); }
  int num_inputs() const override { return model_.num_inputs(); }
  int num_outputs() const override { return model_.num_outputs(); }
  const std::vector<int>& relative_degrees() const override {
    return model_.relative_degrees();
  }
  Eigen::VectorXd Apply(const Eigen::VectorXd& u) const override;
  Eigen::VectorXd Adjoint(const Eigen::VectorXd& e) const override;
  Eigen::MatrixXd ToDense() const override;

 private:
  const LiftedModel& model_;
  int delay_samples_;
};

struct ContractionPrediction {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  // Of E: rho(E) < 1 is convergence as k -> infinity; ||E||_2 < 1 is
  // monotone convergence of ||e_k|| from any e_1. NaN when not computed
  // (lifted size above the dense limit).
  double spectral_radius = kNaN;
  double norm_2 = kNaN;
  // For this campaign's first error e_1 over its K trials:
  // ||E^(K-1) e_1|| / ||e_1|| and its per-trial rate (.)^(1/(K-1)).
  double final_ratio = kNaN;
  double rate = kNaN;
  // ||e_{k+1}|| <= ||e_k|| for every predicted trial.
  bool monotone = true;
};

// L e = law.Update(0, e) for a linear law (every shipped law adds its step
// to u). The law must be Reset (on the nominal model) and linear in e (so
// not gradient-optimal).
Eigen::VectorXd LearningStep(LearningLaw& law, const Eigen::VectorXd& error,
                             int input_size);

// The explicit L (input_size x output_size), one LearningStep per column.
Eigen::MatrixXd LearningMatrix(LearningLaw& law, int input_size,
                               int output_size);

// E = I - G_true L, dense.
Eigen::MatrixXd ErrorMap(const Eigen::MatrixXd& g_true,
                         const Eigen::MatrixXd& learning);

// max |lambda_i(E)| (all eigenvalues, Hessenberg QR: O(n^3)).
double SpectralRadius(const Eigen::MatrixXd& matrix);
// sigma_max(E) (bidiagonal divide-and-conquer SVD, values only).
double SpectralNorm(const Eigen::MatrixXd& matrix);

// Predicts `trials` trials from `first_error` by iterating e <- e - G_true L e
// in operator form (no dense matrix), so it works at any size. With
// `with_spectrum` also forms E densely for rho(E) and ||E||_2.
ContractionPrediction PredictContraction(LearningLaw& law,
                                         const LiftedModel& g_true,
                                         const Eigen::VectorXd& first_error,
                                         int trials, bool with_spectrum);

// How a law is predicted: the fixed linear map to iterate, or why none.
struct LinearPrediction {
  // kFixedLinear, Reset on the nominal model; nullptr: no prediction.
  std::unique_ptr<LearningLaw> law;
  bool frozen = false;  // the law's gain frozen at its first update
  double first_gain = ContractionPrediction::kNaN;  // when frozen
  std::string skipped;  // why there is no prediction (law == nullptr)
};

// `law` (Reset on `nominal`, named `name` in messages) as a fixed linear
// map: itself when it declares kFixedLinear; for kVaryingGain the law frozen
// at the gain of its first update from `first_error`, as the law defines it;
// for kOther nothing, with the reason in `skipped`. Never calls Update of a
// kOther law.
LinearPrediction PlanLinearPrediction(std::unique_ptr<LearningLaw> law,
                                      const std::string& name,
                                      const LiftedModel& nominal,
                                      const Eigen::VectorXd& first_error);

// Measured counterparts from the error norms ||e_1||..||e_K||.
struct MeasuredContraction {
  double final_ratio = ContractionPrediction::kNaN;  // ||e_K|| / ||e_1||
  double rate = ContractionPrediction::kNaN;         // (.)^(1/(K-1))
  double last_ratio = ContractionPrediction::kNaN;   // ||e_K|| / ||e_{K-1}||
  bool monotone = true;
  int trials_to_10_percent =
      -1;  // first k with ||e_k|| <= 0.1 ||e_1||; -1: never
  int trials_to_1_percent = -1;
};
MeasuredContraction MeasureContraction(const Eigen::VectorXd& error_norms);

}  // namespace hbird

#endif  // HBIRD_LAWS_PREDICTED_CONVERGENCE_H_
