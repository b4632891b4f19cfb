#include "hbird/laws/box_constrained_riccati.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "hbird/ilc/lifted_model.h"

namespace hbird {
namespace {

constexpr int kMaxNewtonIterations = 60;
// Primal-dual active-set iterations before falling back to projected
// Newton (PDAS terminates finitely on M-matrix Hessians; on others it may
// cycle, which the fallback catches).
constexpr int kMaxActiveSetIterations = 25;
constexpr double kArmijo = 1e-4;  // sufficient-decrease fraction

Eigen::VectorXd Clamp(const Eigen::VectorXd& x, const Eigen::VectorXd& lower,
                      const Eigen::VectorXd& upper) {
  return x.cwiseMax(lower).cwiseMin(upper);
}

}  // namespace

BoxConstrainedRiccatiSolver::BoxConstrainedRiccatiSolver(
    const DiscreteLinearModel& model, int num_samples,
    std::vector<int> relative_degrees, const Eigen::VectorXd& q,
    const Eigen::VectorXd& r, Eigen::VectorXd output_scale)
    : model_(model),
      num_samples_(num_samples),
      outputs_(model.c, num_samples, std::move(relative_degrees), q,
               std::move(output_scale)),
      r_(r) {
  CheckRiccatiProblem("constrained norm-optimal", model_, outputs_, r_);
  cost_next_.resize(num_samples_);
  gains_.resize(num_samples_);
}

void BoxConstrainedRiccatiSolver::Factorise(const std::vector<char>& held) {
  const int m = model_.num_inputs();
  // Times after the latest changed input keep their recursion: P(t) depends
  // only on what comes later.
  int start = num_samples_ - 1;
  Eigen::MatrixXd cost;
  if (factorised_) {
    start = -1;
    for (int i = static_cast<int>(held.size()) - 1; i >= 0; --i) {
      if (held[i] != held_[i]) {
        start = i / m;
        break;
      }
    }
    if (start < 0) return;  // same pattern: the factorisation holds
    cost = cost_next_[start];
  } else {
    cost = Eigen::MatrixXd::Zero(model_.num_states(), model_.num_states());
    outputs_.AddWeight(outputs_.last_time(), &cost);
    for (int t = outputs_.last_time() - 1; t >= num_samples_; --t) {
      cost = RiccatiStepWithoutInput(model_.a, cost);
      outputs_.AddWeight(t, &cost);
    }
  }
  ++last_factorisations_;
  for (int t = start; t >= 0; --t) {
    cost_next_[t] = cost;
    Eigen::MatrixXd free_b = model_.b;
    for (int i = 0; i < m; ++i) {
      if (held[t * m + i]) free_b.col(i).setZero();
    }
    cost = RiccatiInputStep(model_.a, free_b, r_, cost,
                            "constrained norm-optimal", &gains_[t]);
    outputs_.AddWeight(t, &cost);
  }
  held_ = held;
  factorised_ = true;
}

Eigen::VectorXd BoxConstrainedRiccatiSolver::SolveHeld(
    const Eigen::VectorXd& error, const Eigen::VectorXd& values) const {
  const HeldInputs held{held_, values, cost_next_};
  return SolveThroughGains(model_.a, model_.b, outputs_, gains_, error, &held);
}

Eigen::VectorXd BoxConstrainedRiccatiSolver::ApplyModel(
    const Eigen::VectorXd& du) const {
  const int m = model_.num_inputs();
  const int p = model_.num_outputs();
  Eigen::VectorXd y = Eigen::VectorXd::Zero(num_samples_ * p);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(model_.num_states());
  for (int t = 0; t <= outputs_.last_time(); ++t) {
    for (int c = 0; c < p; ++c) {
      const int sample = t - outputs_.relative_degrees()[c];
      if (sample >= 0 && sample < num_samples_) {
        y(sample * p + c) = outputs_.Scale(sample, c) * model_.c.row(c).dot(x);
      }
    }
    x = t < num_samples_
            ? Eigen::VectorXd(model_.a * x + model_.b * du.segment(t * m, m))
            : Eigen::VectorXd(model_.a * x);
  }
  return y;
}

Eigen::VectorXd BoxConstrainedRiccatiSolver::AdjointQ(
    const Eigen::VectorXd& weighted) const {
  const int m = model_.num_inputs();
  Eigen::VectorXd out(num_samples_ * m);
  Eigen::VectorXd costate = Eigen::VectorXd::Zero(model_.num_states());
  // lambda(t) = A^T lambda(t+1) + measured term; input t sees lambda(t+1).
  outputs_.AddTerm(outputs_.last_time(), weighted, &costate);
  for (int t = outputs_.last_time() - 1; t >= 0; --t) {
    if (t < num_samples_)
      out.segment(t * m, m) = model_.b.transpose() * costate;
    costate = model_.a.transpose() * costate;
    outputs_.AddTerm(t, weighted, &costate);
  }
  return out;
}

Eigen::VectorXd BoxConstrainedRiccatiSolver::Gradient(
    const Eigen::VectorXd& error, const Eigen::VectorXd& du) const {
  const Eigen::VectorXd r_lifted = r_.replicate(num_samples_, 1);
  return r_lifted.cwiseProduct(du) + AdjointQ(ApplyModel(du) - error);
}

double BoxConstrainedRiccatiSolver::Cost(const Eigen::VectorXd& error,
                                         const Eigen::VectorXd& du) const {
  const int p = model_.num_outputs();
  const Eigen::VectorXd residual = error - ApplyModel(du);
  double cost = 0.0;
  for (int i = 0; i < residual.size(); ++i) {
    cost += outputs_.q()(i % p) * residual(i) * residual(i);
  }
  const Eigen::VectorXd r_lifted = r_.replicate(num_samples_, 1);
  return cost + du.dot(r_lifted.cwiseProduct(du));
}

std::optional<Eigen::VectorXd> BoxConstrainedRiccatiSolver::SolveActiveSet(
    const Eigen::VectorXd& error, const Eigen::VectorXd& lower,
    const Eigen::VectorXd& upper, const Eigen::VectorXd& start) {
  const int size = num_samples_ * model_.num_inputs();
  // side: -1 held at lower, +1 at upper, 0 free. Warm start: the sides of
  // the last solve (a campaign's saturated stretch moves little from trial
  // to trial); else where the unconstrained step leaves the box.
  std::vector<signed char> side(size, 0);
  if (static_cast<int>(side_.size()) == size) {
    side = side_;
  } else {
    for (int i = 0; i < size; ++i) {
      side[i] = start(i) > upper(i) ? 1 : start(i) < lower(i) ? -1 : 0;
    }
  }
  std::vector<char> held(size);
  Eigen::VectorXd values = Eigen::VectorXd::Zero(size);
  for (int iteration = 0; iteration < kMaxActiveSetIterations; ++iteration) {
    ++last_iterations_;
    for (int i = 0; i < size; ++i) {
      held[i] = side[i] != 0;
      values(i) = side[i] > 0 ? upper(i) : side[i] < 0 ? lower(i) : 0.0;
    }
    Factorise(held);
    const Eigen::VectorXd x = SolveHeld(error, values);
    const Eigen::VectorXd gradient = Gradient(error, x);
    // The multiplier of a held input is -gradient (>= 0 at upper, <= 0 at
    // lower when right); a free one must lie inside the box.
    bool changed = false;
    for (int i = 0; i < size; ++i) {
      signed char next = side[i];
      if (side[i] > 0 && gradient(i) > 0.0) next = 0;
      if (side[i] < 0 && gradient(i) < 0.0) next = 0;
      if (side[i] == 0 && x(i) > upper(i)) next = 1;
      if (side[i] == 0 && x(i) < lower(i)) next = -1;
      changed = changed || next != side[i];
      side[i] = next;
    }
    if (!changed) {
      side_ = side;  // the KKT conditions hold: the optimum
      return x;
    }
  }
  side_.clear();
  return std::nullopt;
}

Eigen::VectorXd BoxConstrainedRiccatiSolver::Solve(const Eigen::VectorXd& error,
                                                   const Eigen::VectorXd& lower,
                                                   const Eigen::VectorXd& upper,
                                                   const Eigen::VectorXd& start,
                                                   double tolerance) {
  const int size = num_samples_ * model_.num_inputs();
  if (error.size() != num_samples_ * model_.num_outputs() ||
      lower.size() != size || upper.size() != size || start.size() != size) {
    throw std::invalid_argument("constrained norm-optimal: size mismatch");
  }
  if (!((upper - lower).array() >= 0.0).all()) {
    throw std::invalid_argument(
        "constrained norm-optimal: lower bound above upper bound");
  }
  last_iterations_ = 0;
  last_factorisations_ = 0;
  if (std::optional<Eigen::VectorXd> solved =
          SolveActiveSet(error, lower, upper, start)) {
    return *solved;
  }
  const double reference = AdjointQ(error).norm() + 1e-300;
  Eigen::VectorXd x = Clamp(start, lower, upper);
  double cost = Cost(error, x);
  std::vector<char> held(size);
  std::vector<char> previous_held;
  bool exact_step = false;  // the last step was the unclipped Newton point
  for (; last_iterations_ < kMaxNewtonIterations; ++last_iterations_) {
    const Eigen::VectorXd gradient = Gradient(error, x);
    // Held: on (or within a hair of) a bound with the gradient pushing out.
    Eigen::VectorXd projected = gradient;
    Eigen::VectorXd values = x;
    for (int i = 0; i < size; ++i) {
      const double hair = 1e-9 * (upper(i) - lower(i));
      const bool at_lower = x(i) - lower(i) <= hair && gradient(i) > 0.0;
      const bool at_upper = upper(i) - x(i) <= hair && gradient(i) < 0.0;
      held[i] = at_lower || at_upper;
      if (at_lower) values(i) = lower(i);
      if (at_upper) values(i) = upper(i);
      if ((x(i) <= lower(i) && gradient(i) > 0.0) ||
          (x(i) >= upper(i) && gradient(i) < 0.0)) {
        projected(i) = 0.0;
      }
    }
    if (projected.norm() <= tolerance * reference) break;
    // The exact minimiser on a face whose held set it confirms is the
    // optimum; the gradient test above can stall at round-off on long trials.
    if (exact_step && held == previous_held) break;
    previous_held = held;
    Factorise(held);
    const Eigen::VectorXd direction = SolveHeld(error, values) - x;
    // Armijo along the projection arc; the full step is exact once the
    // held set is right.
    double alpha = 1.0;
    bool moved = false;
    while (alpha > 1e-12) {
      const Eigen::VectorXd unclipped = x + alpha * direction;
      const Eigen::VectorXd trial = Clamp(unclipped, lower, upper);
      const double trial_cost = Cost(error, trial);
      if (trial_cost <= cost + 2.0 * kArmijo * gradient.dot(trial - x)) {
        moved = trial_cost < cost;
        exact_step = alpha == 1.0 && trial == unclipped;
        x = trial;
        cost = trial_cost;
        break;
      }
      alpha *= 0.5;
    }
    if (!moved) break;  // no descent left at round-off level
  }
  return x;
}

}  // namespace hbird
