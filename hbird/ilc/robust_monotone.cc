#include "hbird/ilc/robust_monotone.h"

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace hbird {

double MonotoneNorm(const Eigen::MatrixXd& g_true,
                    const Eigen::MatrixXd& learning) {
  if (g_true.cols() != learning.rows() || g_true.rows() != learning.cols()) {
    throw std::invalid_argument("MonotoneNorm: G_true and L do not compose");
  }
  Eigen::MatrixXd error_map = -g_true * learning;
  error_map.diagonal().array() += 1.0;
  Eigen::BDCSVD<Eigen::MatrixXd> svd(error_map);
  return svd.singularValues()(0);
}

Eigen::MatrixXcd FrequencyResponse(const DiscreteLinearModel& model,
                                   double omega) {
  const int n = model.num_states();
  const std::complex<double> z = std::polar(1.0, omega);
  Eigen::MatrixXcd resolvent = z * Eigen::MatrixXcd::Identity(n, n) -
                               model.a.cast<std::complex<double>>();
  const Eigen::MatrixXcd x =
      resolvent.partialPivLu().solve(model.b.cast<std::complex<double>>());
  return model.c.cast<std::complex<double>>() * x;
}

double StateSpectralRadius(const Eigen::MatrixXd& a) {
  if (a.size() == 0) return 0.0;
  return Eigen::EigenSolver<Eigen::MatrixXd>(a, false)
      .eigenvalues()
      .cwiseAbs()
      .maxCoeff();
}

FrequencyCondition GradientFrequencyCondition(
    const DiscreteLinearModel& nominal, const DiscreteLinearModel& truth,
    int delay_samples, double beta, int points) {
  FrequencyCondition result;
  result.points = points;
  if (nominal.num_inputs() != truth.num_inputs() ||
      nominal.num_outputs() != truth.num_outputs()) {
    throw std::invalid_argument(
        "GradientFrequencyCondition: the models' inputs or outputs differ");
  }
  if (points < 2) {
    throw std::invalid_argument("GradientFrequencyCondition: points < 2");
  }
  const double rho_nominal = StateSpectralRadius(nominal.a);
  const double rho_truth = StateSpectralRadius(truth.a);
  if (!(rho_nominal < 1.0) || !(rho_truth < 1.0)) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "the %s model is not Schur stable (spectral radius of A "
                  "%.6g): no frequency response",
                  rho_nominal < 1.0 ? "true" : "nominal",
                  rho_nominal < 1.0 ? rho_truth : rho_nominal);
    result.not_evaluated = text;
    return result;
  }
  const int p = nominal.num_outputs();
  result.worst = 0.0;
  for (int i = 0; i < points; ++i) {
    const double omega = std::numbers::pi * i / (points - 1);
    const Eigen::MatrixXcd g = FrequencyResponse(nominal, omega);
    const std::complex<double> delay =
        std::polar(1.0, -omega * static_cast<double>(delay_samples));
    const Eigen::MatrixXcd g_true = delay * FrequencyResponse(truth, omega);
    const Eigen::MatrixXcd symbol =
        Eigen::MatrixXcd::Identity(p, p) - beta * g_true * g.adjoint();
    const double sigma =
        Eigen::JacobiSVD<Eigen::MatrixXcd>(symbol).singularValues()(0);
    if (sigma > result.worst) {
      result.worst = sigma;
      result.worst_omega_rad_per_sample = omega;
    }
  }
  result.evaluated = true;
  result.margin = 1.0 - result.worst;
  result.holds = result.worst < 1.0;
  return result;
}

}  // namespace hbird
