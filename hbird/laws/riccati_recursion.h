// The backward Riccati recursion the two structured norm-optimal solvers
// share (norm_optimal_riccati.h, box_constrained_riccati.h): the weight and
// costate term of the outputs measured at a time, one step of the
// recursion at an input time, and the costate and input passes of a solve.
// The box solver holds an input by zeroing its column of B (and forcing the
// state with its value); otherwise the two are the same lines, so they live
// here once.
#ifndef HBIRD_LAWS_RICCATI_RECURSION_H_
#define HBIRD_LAWS_RICCATI_RECURSION_H_

#include <Eigen/Dense>
#include <string_view>
#include <vector>

#include "hbird/ilc/linear_model.h"

namespace hbird {

// Output c's sample n is measured at time n + r_c (its relative degree), with
// weight q_c s(n, c)^2, s = sqrt(w) the point-to-point scale (empty: ones).
class MeasuredOutputWeights {
 public:
  // Sizes are the caller's to check (each solver names itself in its
  // messages); an empty `relative_degrees` gives last_time() = N - 1.
  MeasuredOutputWeights(const Eigen::MatrixXd& c, int num_samples,
                        std::vector<int> relative_degrees, Eigen::VectorXd q,
                        Eigen::VectorXd output_scale);

  int num_samples() const { return num_samples_; }
  // N - 1 + max r: the last time any output is measured.
  int last_time() const { return last_time_; }
  const std::vector<int>& relative_degrees() const { return relative_degrees_; }
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& output_scale() const { return output_scale_; }
  double Scale(int sample, int channel) const {
    return output_scale_.size() == 0
               ? 1.0
               : output_scale_(sample * c_.rows() + channel);
  }

  // weight += sum_c q_c s^2 C_c^T C_c over the outputs measured at `time`.
  void AddWeight(int time, Eigen::MatrixXd* weight) const;
  // costate += sum_c q_c s e_c C_c^T over the outputs measured at `time`
  // (e lifted, size N p).
  void AddTerm(int time, const Eigen::VectorXd& error,
               Eigen::VectorXd* costate) const;

 private:
  Eigen::MatrixXd c_;
  int num_samples_;
  int last_time_;
  std::vector<int> relative_degrees_;
  Eigen::VectorXd q_;
  Eigen::VectorXd output_scale_;
};

// The checks both solvers make of their problem: N >= 1, one relative
// degree and q (> 0) per output, one r (> 0) per input, an output scale of
// N p elements >= 0 (or none). Throws std::invalid_argument "<who>: ...".
void CheckRiccatiProblem(std::string_view who, const DiscreteLinearModel& model,
                         const MeasuredOutputWeights& outputs,
                         const Eigen::VectorXd& r);

// The gains of input time t: du(t) = -feedback x(t) + feedforward g(t+1),
// and (A - B K_t)^T, the costate transition while the inputs act.
struct RiccatiGains {
  Eigen::MatrixXd feedback;
  Eigen::MatrixXd feedforward;
  Eigen::MatrixXd closed_loop_transposed;
};

// One step at an input time: from P(t+1) (`cost_next`), the gains of the
// inputs `b` drives (a zero column: an input held at a known value) and
// P(t) before the weight measured at t is added, kept symmetric. Throws
// std::runtime_error "<who>: R + B^T P B is not positive definite".
Eigen::MatrixXd RiccatiInputStep(const Eigen::MatrixXd& a,
                                 const Eigen::MatrixXd& b,
                                 const Eigen::VectorXd& r,
                                 const Eigen::MatrixXd& cost_next,
                                 std::string_view who, RiccatiGains* gains);

// One step after the last input (A^T P A, kept symmetric).
Eigen::MatrixXd RiccatiStepWithoutInput(const Eigen::MatrixXd& a,
                                        const Eigen::MatrixXd& cost_next);

// Inputs held at known values in a solve (the box solver's active set):
// `held` per lifted input element (1: held at `values`), P(t+1) per input
// time; the gains are those of B with the held columns zero.
struct HeldInputs {
  const std::vector<char>& held;
  const Eigen::VectorXd& values;
  const std::vector<Eigen::MatrixXd>& cost_next;
};

// The step du (size N m) for the lifted error `error` through the gains of
// every input time: the costate backward (a held input is a known forcing
// B_H c(t) of the state), then the inputs forward from x(0) = 0. `held`
// null: every input free.
Eigen::VectorXd SolveThroughGains(const Eigen::MatrixXd& a,
                                  const Eigen::MatrixXd& b,
                                  const MeasuredOutputWeights& outputs,
                                  const std::vector<RiccatiGains>& gains,
                                  const Eigen::VectorXd& error,
                                  const HeldInputs* held = nullptr);

}  // namespace hbird

#endif  // HBIRD_LAWS_RICCATI_RECURSION_H_
