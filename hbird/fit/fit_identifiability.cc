#include "hbird/fit/fit_identifiability.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace hbird {
namespace {

// Below this fraction of the largest, a singular value is round-off.
constexpr double kRankTolerance = 1e-10;

ParameterCombination CombinationOf(const Eigen::VectorXd& direction,
                                   double singular_value,
                                   const std::vector<std::string>& names) {
  Eigen::Index largest = 0;
  direction.cwiseAbs().maxCoeff(&largest);
  const Eigen::VectorXd scaled = direction / direction(largest);
  ParameterCombination combination;
  combination.singular_value = singular_value;
  for (Eigen::Index j = 0; j < scaled.size(); ++j) {
    combination.exponents.push_back(scaled(j));
    if (std::abs(scaled(j)) < 0.01) continue;  // does not take part
    combination.text +=
        fmt::format("{}{}^{:.3g}", combination.text.empty() ? "" : " * ",
                    names[j], scaled(j));
  }
  return combination;
}

}  // namespace

Eigen::MatrixXd LogRatioCovariance(const std::vector<double>& u) {
  const Eigen::Index m = static_cast<Eigen::Index>(u.size()) - 1;
  Eigen::MatrixXd c = Eigen::MatrixXd::Constant(m, m, u[0] * u[0]);
  for (Eigen::Index k = 0; k < m; ++k) c(k, k) += u[k + 1] * u[k + 1];
  return c;
}

JointIdentifiability AnalyseJacobian(const Eigen::MatrixXd& jacobian,
                                     const std::vector<std::string>& names,
                                     const Eigen::MatrixXd& covariance,
                                     const Eigen::VectorXd& residuals,
                                     double threshold) {
  const Eigen::Index n = jacobian.cols();
  JointIdentifiability out;
  // Full V: with fewer residuals than parameters the missing singular
  // values are zero and their directions are V's last columns.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeFullV);
  Eigen::VectorXd s = Eigen::VectorXd::Zero(n);
  s.head(svd.singularValues().size()) = svd.singularValues();
  const Eigen::MatrixXd& v = svd.matrixV();
  for (Eigen::Index i = 0; i < n; ++i) out.singular_values.push_back(s(i));
  const double s_min = s(n - 1);
  out.condition_number =
      s_min > 0.0 ? s(0) / s_min : std::numeric_limits<double>::infinity();
  const double ln2 = std::log(2.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (s(i) * s(i) * ln2 * ln2 < threshold) {
      out.undetermined.push_back(CombinationOf(v.col(i), s(i), names));
    }
  }
  out.chi_square = out.reduced_chi_square = std::nan("");
  if (covariance.size() == 0) return out;
  const auto llt = covariance.llt();
  out.chi_square = residuals.dot(llt.solve(residuals));
  const Eigen::Index dof = jacobian.rows() - n;
  if (dof > 0) {
    out.reduced_chi_square = out.chi_square / static_cast<double>(dof);
    out.misfit_scale = std::sqrt(std::max(1.0, out.reduced_chi_square));
  }

  // Whitened: C = L L^T, J_w = L^-1 J; Cov(c) = V_w S_w^-2 V_w^T.
  const Eigen::MatrixXd whitened = llt.matrixL().solve(jacobian);
  const Eigen::JacobiSVD<Eigen::MatrixXd> wsvd(whitened, Eigen::ComputeFullV);
  Eigen::VectorXd ws = Eigen::VectorXd::Zero(n);
  ws.head(wsvd.singularValues().size()) = wsvd.singularValues();
  const Eigen::MatrixXd& wv = wsvd.matrixV();
  for (Eigen::Index j = 0; j < n; ++j) {
    double variance = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double weight = wv(j, i) * wv(j, i);
      if (ws(i) <= kRankTolerance * ws(0)) {
        if (weight > 1e-12) variance = std::numeric_limits<double>::infinity();
        continue;
      }
      variance += weight / (ws(i) * ws(i));
    }
    out.coordinate_sigma.push_back(out.misfit_scale * std::sqrt(variance));
  }
  return out;
}

}  // namespace hbird
