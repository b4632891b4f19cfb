// What a fit's data can and cannot determine, from the residual Jacobian at
// the optimum: J_kj = d r_k / d c_j with r_k the log-ratio residuals and c_j
// = ln(value_j) (the parameter's own value when it is not positive). Its
// singular values say how strongly each combination of the parameters moves
// the residuals; a combination that a factor of 2 changes the objective by
// less than the threshold, (s ln 2)^2 < threshold, is not determined. With
// the target's uncertainty, the linearised (Gauss-Newton) covariance
// (J^T C^-1 J)^-1 gives first-order intervals; a singular direction makes
// them unbounded. When the residuals at the optimum are larger than the
// stated uncertainty explains (reduced chi-square above 1: the model, not
// the measurement, limits the fit), the intervals are widened by
// sqrt(reduced chi-square), the usual correction. Eigen only (the campaigns
// that fill J are fit_runner's).
#ifndef HBIRD_FIT_FIT_IDENTIFIABILITY_H_
#define HBIRD_FIT_FIT_IDENTIFIABILITY_H_

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace hbird {

// A direction in log-parameter space: prod_j value_j^exponents_j.
struct ParameterCombination {
  double singular_value = 0.0;
  std::vector<double> exponents;  // largest magnitude scaled to 1
  std::string text;               // "kp^1 * kd^-0.98"
};

struct JointIdentifiability {
  std::vector<double> singular_values;  // descending, one per parameter
  double condition_number = 0.0;        // s_max / s_min (inf if s_min = 0)
  std::vector<ParameterCombination> undetermined;
  // Linearised 1-sigma of c_j (inf: along an undetermined direction); empty
  // when the target states no uncertainty.
  std::vector<double> coordinate_sigma;
  // r^T C^-1 r at the optimum, / (residuals - parameters); NaN without an
  // uncertainty or without degrees of freedom.
  double chi_square = 0.0;
  double reduced_chi_square = 0.0;
  double misfit_scale = 1.0;  // applied to coordinate_sigma (>= 1)
};

// The covariance of the log-ratio residuals r_k = ln(y_k/y_1) - ln(m_k/m_1)
// for relative 1-sigma uncertainties u of the measured norms (u[0] that of
// the reference trial, u[1..] those of the residuals' trials, in order):
// C_kl = u_k^2 delta_kl + u_0^2 (the shared reference).
Eigen::MatrixXd LogRatioCovariance(const std::vector<double>& u);

// `jacobian` rows: fitted residuals (`residuals`, their values at the
// optimum); columns: parameters (names for the text). `covariance` may be
// empty (no uncertainty stated).
JointIdentifiability AnalyseJacobian(const Eigen::MatrixXd& jacobian,
                                     const std::vector<std::string>& names,
                                     const Eigen::MatrixXd& covariance,
                                     const Eigen::VectorXd& residuals,
                                     double threshold);

}  // namespace hbird

#endif  // HBIRD_FIT_FIT_IDENTIFIABILITY_H_
