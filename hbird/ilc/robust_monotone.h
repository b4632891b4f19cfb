// Conditions for monotone convergence of ILC under model mismatch
// (docs/robustness.md). The law is built on the nominal G, the trials run on
// G_true; on a linear plant that repeats its initial state a law
// u_{k+1} = u_k + L e_k gives e_{k+1} = (I - G_true L) e_k, so
//   ||I - G_true L||_2 < 1   <=>   ||e_{k+1}|| < ||e_k|| for every e_k != 0
// (the exact condition for that plant, in the lifted 2-norm). For gradient
// ILC (L = beta G^T) Owens, Hatonen & Daley (IJRNC 2009) give the long-trial
// frequency-domain form: sigma_max(I - beta G_true(e^jw) G(e^jw)^H) < 1 at
// every w, for SISO |1 - beta |G|^2 U| < 1 with G_true = G U (a circle
// condition on the multiplicative uncertainty U). Eigen only.
#ifndef HBIRD_ILC_ROBUST_MONOTONE_H_
#define HBIRD_ILC_ROBUST_MONOTONE_H_

#include <Eigen/Dense>
#include <limits>
#include <string>

#include "hbird/ilc/linear_model.h"

namespace hbird {

// ||I - G_true L||_2 by a full SVD (values only) of the dense error map.
// g_true is (N p) x (N m), learning (N m) x (N p).
double MonotoneNorm(const Eigen::MatrixXd& g_true,
                    const Eigen::MatrixXd& learning);

// The margin below 1 a lifted norm must keep to count as certified: the
// SVD's rounding is ~1e-15 relative; 1e-9 keeps clear of it.
inline constexpr double kCertifiedNormMargin = 1e-9;
inline bool CertifiedMonotone(double norm_2) {
  return norm_2 < 1.0 - kCertifiedNormMargin;
}

// C (e^{jw} I - A)^{-1} B: the frequency response of `model` at w
// rad/sample.
Eigen::MatrixXcd FrequencyResponse(const DiscreteLinearModel& model,
                                   double omega_rad_per_sample);

struct FrequencyCondition {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  bool evaluated = false;
  std::string not_evaluated;  // why, when not evaluated
  int points = 0;             // w_i = pi i / (points - 1), i = 0..points-1
  // max over the grid of sigma_max(I - beta G_true(e^jw) G(e^jw)^H) and the
  // w where it is reached; margin = 1 - worst (> 0: the condition holds on
  // the grid).
  double worst = kNaN;
  double worst_omega_rad_per_sample = kNaN;
  double margin = kNaN;
  bool holds = false;
};

// The gradient condition for u += beta G^T e on the lifted models of
// `nominal` and `truth` (same inputs and outputs; each output channel of
// both lifted with the same relative-degree shift, which is a unitary
// factor of the symbol and drops out), the true plant seeing u(n - d).
// Both models must be Schur stable (a frequency response exists): otherwise
// not evaluated, with the reason.
FrequencyCondition GradientFrequencyCondition(
    const DiscreteLinearModel& nominal, const DiscreteLinearModel& truth,
    int delay_samples, double beta, int points);

// max |lambda_i(A)|.
double StateSpectralRadius(const Eigen::MatrixXd& a);

}  // namespace hbird

#endif  // HBIRD_ILC_ROBUST_MONOTONE_H_
