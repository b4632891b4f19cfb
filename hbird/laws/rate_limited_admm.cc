#include "hbird/laws/rate_limited_admm.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace hbird {
namespace {

constexpr int kMaxIterations = 20000;
constexpr int kCheckEvery = 5;       // residuals cost one gradient
constexpr double kRelaxation = 1.6;  // over-relaxation (OSQP's default)
// Adapt sigma when the primal and dual residuals are this far apart.
constexpr double kAdaptRatio = 5.0;
constexpr int kAdaptEvery = 25;  // each adaptation refactorises
// The first penalty's scale: a tenth took 690 iterations on the cold first
// update of tests/laws/rate_limit_test.cc where 1 took 6065 (and the rate-
// limited authority_120 campaign 2.6 s of CPU against 6.1 s); 0.03 was no
// better there.
constexpr double kFirstPenaltyScale = 0.1;

double InfNorm(const Eigen::VectorXd& v) {
  return v.size() == 0 ? 0.0 : v.cwiseAbs().maxCoeff();
}

}  // namespace

RateLimitedAdmm::RateLimitedAdmm(const DiscreteLinearModel& model,
                                 int num_samples,
                                 std::vector<int> relative_degrees,
                                 const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& r,
                                 Eigen::VectorXd output_scale,
                                 const BoxConstrainedRiccatiSolver* cost)
    : model_(model),
      num_samples_(num_samples),
      relative_degrees_(std::move(relative_degrees)),
      q_(q),
      r_(r),
      output_scale_(std::move(output_scale)),
      cost_(cost) {
  if (cost_ == nullptr) {
    throw std::invalid_argument("rate-limited norm-optimal: no cost");
  }
}

void RateLimitedAdmm::Factorise(double sigma) {
  inner_ = std::make_unique<DifferencePenaltyRiccati>(
      model_, num_samples_, relative_degrees_, q_, r_, sigma, output_scale_);
  sigma_ = sigma;
  ++last_factorisations_;
}

Eigen::VectorXd RateLimitedAdmm::Difference(const Eigen::VectorXd& du) const {
  const int m = model_.num_inputs();
  Eigen::VectorXd d = du;
  d.tail(du.size() - m) -= du.head(du.size() - m);
  return d;
}

Eigen::VectorXd RateLimitedAdmm::DifferenceAdjoint(
    const Eigen::VectorXd& v) const {
  const int m = model_.num_inputs();
  Eigen::VectorXd out = v;
  out.head(v.size() - m) -= v.tail(v.size() - m);
  return out;
}

Eigen::VectorXd RateLimitedAdmm::Solve(const Eigen::VectorXd& error,
                                       const Eigen::VectorXd& lower,
                                       const Eigen::VectorXd& upper,
                                       const Eigen::VectorXd& rate_lower,
                                       const Eigen::VectorXd& rate_upper,
                                       const Eigen::VectorXd& start,
                                       double tolerance) {
  const int size = num_samples_ * model_.num_inputs();
  if (lower.size() != size || upper.size() != size ||
      rate_lower.size() != size || rate_upper.size() != size ||
      start.size() != size) {
    throw std::invalid_argument("rate-limited norm-optimal: size mismatch");
  }
  last_iterations_ = 0;
  last_factorisations_ = 0;
  last_converged_ = false;
  // First penalty: a tenth of the geometric mean of the smallest and the
  // mean curvature of f (r, and the Rayleigh quotient of a ones input by
  // one gradient), adapted below.
  if (inner_ == nullptr) {
    const Eigen::VectorXd probe = Eigen::VectorXd::Ones(size);
    const double curvature =
        (cost_->Gradient(Eigen::VectorXd::Zero(error.size()), probe))
            .dot(probe) /
        size;
    Factorise(kFirstPenaltyScale *
              std::sqrt(r_.minCoeff() * std::max(curvature, r_.minCoeff())));
  }
  if (box_multiplier_.size() != size) {
    box_multiplier_ = Eigen::VectorXd::Zero(size);
    rate_multiplier_ = Eigen::VectorXd::Zero(size);
  }
  const Eigen::VectorXd linear =
      -cost_->Gradient(error, Eigen::VectorXd::Zero(size));  // c
  Eigen::VectorXd box_z = start.cwiseMax(lower).cwiseMin(upper);
  Eigen::VectorXd rate_z =
      Difference(start).cwiseMax(rate_lower).cwiseMin(rate_upper);
  Eigen::VectorXd& box_y = box_multiplier_;
  Eigen::VectorXd& rate_y = rate_multiplier_;
  Eigen::VectorXd x = start;
  const double scale = std::max(InfNorm(upper - lower), 1e-300);
  for (; last_iterations_ < kMaxIterations; ++last_iterations_) {
    x = inner_->Solve(error, box_z - box_y / sigma_, rate_z - rate_y / sigma_);
    const Eigen::VectorXd dx = Difference(x);
    const Eigen::VectorXd box_hat =
        kRelaxation * x + (1.0 - kRelaxation) * box_z;
    const Eigen::VectorXd rate_hat =
        kRelaxation * dx + (1.0 - kRelaxation) * rate_z;
    box_z = (box_hat + box_y / sigma_).cwiseMax(lower).cwiseMin(upper);
    rate_z =
        (rate_hat + rate_y / sigma_).cwiseMax(rate_lower).cwiseMin(rate_upper);
    box_y += sigma_ * (box_hat - box_z);
    rate_y += sigma_ * (rate_hat - rate_z);
    if ((last_iterations_ + 1) % kCheckEvery != 0) continue;
    const double primal = std::max(InfNorm(x - box_z), InfNorm(dx - rate_z));
    const Eigen::VectorXd gradient = cost_->Gradient(error, x);  // H x - c
    const Eigen::VectorXd multiplier_term = box_y + DifferenceAdjoint(rate_y);
    const double dual = InfNorm(gradient + multiplier_term);
    const double primal_scale = std::max(
        {InfNorm(x), InfNorm(dx), InfNorm(box_z), InfNorm(rate_z), scale});
    const double dual_scale =
        std::max({InfNorm(gradient + linear), InfNorm(multiplier_term),
                  InfNorm(linear), 1e-300});
    if (primal <= tolerance * primal_scale && dual <= tolerance * dual_scale) {
      last_converged_ = true;
      ++last_iterations_;
      break;
    }
    const double ratio = std::sqrt((primal / primal_scale + 1e-300) /
                                   (dual / dual_scale + 1e-300));
    if ((last_iterations_ + 1) % kAdaptEvery == 0 &&
        (ratio > kAdaptRatio || ratio < 1.0 / kAdaptRatio)) {
      Factorise(sigma_ * ratio);
    }
  }
  return x;
}

}  // namespace hbird
