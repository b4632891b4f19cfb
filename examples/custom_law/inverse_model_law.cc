// "inverse-model": u_{k+1} = u_k + gain G^-1 e_k, a law hbird does not ship.
// On the nominal model e_{k+1} = e_k - G (gain G^-1 e_k) = (1 - gain) e_k:
// every trial scales the error by |1 - gain| exactly, so 0 < gain < 2
// converges and gain = 1 is one-step (deadbeat) learning. Away from the
// nominal model the contraction depends on how well G^-1 inverts the plant.
//
// G is block lower-triangular Toeplitz in samples (lifted_model.h), so G x = e
// is solved by block forward substitution with the Markov blocks h_n (the
// response at sample n to a unit input at sample 0): three products with G
// in Reset, O(N^2 m p) per update, no dense matrix.
#include <Eigen/Dense>
#include <stdexcept>
#include <string>
#include <vector>

#include "hbird/laws/plugin_adapter.h"

namespace {

class InverseModelLaw final : public hbird::LearningLaw {
 public:
  explicit InverseModelLaw(const hbird::LawConfig& config)
      : gain_(config.Number("gain")) {
    if (gain_ >= 2.0) {
      throw hbird::ConfigError(
          "law.settings.gain: expected a gain in (0, 2) (the error is scaled "
          "by |1 - gain| per trial), got " +
          std::to_string(gain_));
    }
  }

  static hbird::LawDescription Info() {
    return {"inverse-model",
            "u += gain G^-1 e: inverse-model ILC, error scaled by |1 - gain| "
            "per trial on the nominal model",
            {{"gain",
              "learning gain, dimensionless, in (0, 2)",
              {0.5},
              0.0,
              false}}};
  }

  std::vector<std::string> Reset(const hbird::LiftedModel& model) override {
    num_samples_ = model.num_samples();
    m_ = model.num_inputs();
    p_ = model.num_outputs();
    if (m_ != p_) {
      throw std::invalid_argument(
          "inverse-model: needs as many inputs as outputs");
    }
    // Column i of every Markov block: G applied to a unit input i at sample 0.
    markov_.assign(num_samples_, Eigen::MatrixXd(p_, m_));
    for (int i = 0; i < m_; ++i) {
      const Eigen::VectorXd response =
          model.Apply(Eigen::VectorXd::Unit(model.input_size(), i));
      for (int n = 0; n < num_samples_; ++n) {
        markov_[n].col(i) = response.segment(n * p_, p_);
      }
    }
    first_block_.compute(markov_[0]);
    if (!first_block_.isInvertible()) {
      throw std::invalid_argument(
          "inverse-model: the first Markov block is singular (G has no "
          "inverse)");
    }
    return {};
  }

  Eigen::VectorXd Update(const Eigen::VectorXd& input,
                         const Eigen::VectorXd& error) override {
    // x = G^-1 e, sample by sample: h_0 x_n = e_n - sum_{j<n} h_{n-j} x_j.
    Eigen::VectorXd x(num_samples_ * m_);
    for (int n = 0; n < num_samples_; ++n) {
      Eigen::VectorXd rest = error.segment(n * p_, p_);
      for (int j = 0; j < n; ++j) {
        rest.noalias() -= markov_[n - j] * x.segment(j * m_, m_);
      }
      x.segment(n * m_, m_) = first_block_.solve(rest);
    }
    return input + gain_ * x;
  }

  double last_gain() const override { return gain_; }

  // u + L e with one L = gain G^-1 for the campaign: hbird may predict the
  // contraction before trial 1 (without this it makes no prediction).
  hbird::LawForm form() const override { return hbird::LawForm::kFixedLinear; }

 private:
  double gain_;
  int num_samples_ = 0;
  int m_ = 0;
  int p_ = 0;
  std::vector<Eigen::MatrixXd> markov_;
  Eigen::FullPivLU<Eigen::MatrixXd> first_block_;
};

}  // namespace

HBIRD_EXPORT_LAWS(InverseModelLaw)
