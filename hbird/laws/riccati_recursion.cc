#include "hbird/laws/riccati_recursion.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace hbird {

MeasuredOutputWeights::MeasuredOutputWeights(const Eigen::MatrixXd& c,
                                             int num_samples,
                                             std::vector<int> relative_degrees,
                                             Eigen::VectorXd q,
                                             Eigen::VectorXd output_scale)
    : c_(c),
      num_samples_(num_samples),
      relative_degrees_(std::move(relative_degrees)),
      q_(std::move(q)),
      output_scale_(std::move(output_scale)) {
  last_time_ =
      num_samples_ - 1 +
      (relative_degrees_.empty() ? 0
                                 : *std::max_element(relative_degrees_.begin(),
                                                     relative_degrees_.end()));
}

void MeasuredOutputWeights::AddWeight(int time, Eigen::MatrixXd* weight) const {
  for (int c = 0; c < static_cast<int>(relative_degrees_.size()); ++c) {
    const int sample = time - relative_degrees_[c];
    if (sample < 0 || sample >= num_samples_) continue;
    const double s = Scale(sample, c);
    if (s == 0.0) continue;  // a free sample adds nothing
    *weight += (q_(c) * s * s) * c_.row(c).transpose() * c_.row(c);
  }
}

void MeasuredOutputWeights::AddTerm(int time, const Eigen::VectorXd& error,
                                    Eigen::VectorXd* costate) const {
  const int p = static_cast<int>(relative_degrees_.size());
  for (int c = 0; c < p; ++c) {
    const int sample = time - relative_degrees_[c];
    if (sample < 0 || sample >= num_samples_) continue;
    *costate += (q_(c) * Scale(sample, c) * error(sample * p + c)) *
                c_.row(c).transpose();
  }
}

void CheckRiccatiProblem(std::string_view who, const DiscreteLinearModel& model,
                         const MeasuredOutputWeights& outputs,
                         const Eigen::VectorXd& r) {
  CheckDimensions(model);
  const int p = model.num_outputs();
  const Eigen::VectorXd& q = outputs.q();
  const Eigen::VectorXd& scale = outputs.output_scale();
  const std::string name(who);
  if (outputs.num_samples() < 1 ||
      static_cast<int>(outputs.relative_degrees().size()) != p ||
      q.size() != p || r.size() != model.num_inputs()) {
    throw std::invalid_argument(
        name +
        ": need N >= 1 and one relative degree and q per output, one r per "
        "input");
  }
  if (!(q.minCoeff() > 0.0) || !(r.minCoeff() > 0.0)) {
    throw std::invalid_argument(name + ": q and r must be > 0");
  }
  if (scale.size() != 0 && (scale.size() != outputs.num_samples() * p ||
                            !(scale.array() >= 0.0).all())) {
    throw std::invalid_argument(name +
                                ": output scale needs N p elements >= 0");
  }
}

Eigen::MatrixXd RiccatiInputStep(const Eigen::MatrixXd& a,
                                 const Eigen::MatrixXd& b,
                                 const Eigen::VectorXd& r,
                                 const Eigen::MatrixXd& cost_next,
                                 std::string_view who, RiccatiGains* gains) {
  Eigen::MatrixXd s = b.transpose() * cost_next * b;
  s.diagonal() += r;
  const Eigen::LLT<Eigen::MatrixXd> s_factor(s);
  if (s_factor.info() != Eigen::Success) {
    throw std::runtime_error(std::string(who) +
                             ": R + B^T P B is not positive definite");
  }
  gains->feedback = s_factor.solve(b.transpose() * cost_next * a);
  gains->feedforward = s_factor.solve(b.transpose());
  const Eigen::MatrixXd closed_loop = a - b * gains->feedback;
  gains->closed_loop_transposed = closed_loop.transpose();
  const Eigen::MatrixXd propagated = a.transpose() * cost_next * closed_loop;
  return 0.5 * (propagated + propagated.transpose());
}

Eigen::MatrixXd RiccatiStepWithoutInput(const Eigen::MatrixXd& a,
                                        const Eigen::MatrixXd& cost_next) {
  const Eigen::MatrixXd propagated = a.transpose() * cost_next * a;
  return 0.5 * (propagated + propagated.transpose());
}

Eigen::VectorXd SolveThroughGains(const Eigen::MatrixXd& a,
                                  const Eigen::MatrixXd& b,
                                  const MeasuredOutputWeights& outputs,
                                  const std::vector<RiccatiGains>& gains,
                                  const Eigen::VectorXd& error,
                                  const HeldInputs* held) {
  const int m = static_cast<int>(b.cols());
  const int num_samples = outputs.num_samples();
  // Backward: g(t) = (A - B K_t)^T g(t+1) + measured term at t; keep the
  // feedforward S_t^{-1} B^T g(t+1) of every input time.
  Eigen::MatrixXd feedforward_terms(m, num_samples);
  Eigen::VectorXd costate = Eigen::VectorXd::Zero(a.rows());
  outputs.AddTerm(outputs.last_time(), error, &costate);
  Eigen::VectorXd forcing_input(m);
  for (int t = outputs.last_time() - 1; t >= 0; --t) {
    if (t < num_samples) {
      if (held == nullptr) {
        feedforward_terms.col(t) = gains[t].feedforward * costate;
        costate = gains[t].closed_loop_transposed * costate;
      } else {
        for (int i = 0; i < m; ++i) {
          forcing_input(i) =
              held->held[t * m + i] ? held->values(t * m + i) : 0.0;
        }
        const Eigen::VectorXd shifted =
            costate - held->cost_next[t] * (b * forcing_input);
        feedforward_terms.col(t) = gains[t].feedforward * shifted;
        costate = gains[t].closed_loop_transposed * shifted;
      }
    } else {
      costate = a.transpose() * costate;
    }
    outputs.AddTerm(t, error, &costate);
  }
  // Forward: the optimal input from x(0) = 0.
  Eigen::VectorXd step(num_samples * m);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(a.rows());
  for (int t = 0; t < num_samples; ++t) {
    Eigen::VectorXd du = feedforward_terms.col(t) - gains[t].feedback * x;
    if (held != nullptr) {
      for (int i = 0; i < m; ++i) {
        if (held->held[t * m + i]) du(i) = held->values(t * m + i);
      }
    }
    step.segment(t * m, m) = du;
    x = a * x + b * du;
  }
  return step;
}

}  // namespace hbird
