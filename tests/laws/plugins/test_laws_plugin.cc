// Test fixture: a plugin with three laws written through plugin_adapter.h.
//   test-gradient        u += beta G^T e through the operator callbacks;
//                        rejects beta > 1e6 (a setting the law refuses)
//   test-dense-gradient  the same through the dense G hbird hands over
//   test-faulty          u += k e, then misbehaves after trial `fault_trial`
//                        as `fault` says: 1 wrong size, 2 NaN, 3 infinity,
//                        4 an error from update
//   test-p-type          (alias TEST-P) u += gain e or u += gain G^T e, as
//                        the choice setting `signal` says (error |
//                        adjoint); declares the fixed linear form
//   test-q-filtered      u_{k+1} = q (u_k + gain e_k): linear, but not
//                        u + L e, and it declares no form; last_gain is
//                        the instance's number of updates, and the
//                        exported hbird_test_q_filtered_updates counts
//                        every instance's (so a test sees whether hbird
//                        called it)
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hbird/laws/plugin_adapter.h"

// Updates of every test-q-filtered instance (read with dlsym by the tests).
extern "C" HBIRD_PLUGIN_EXPORT int hbird_test_q_filtered_updates = 0;

namespace {

using hbird::LawConfig;
using hbird::LawDescription;
using hbird::LiftedModel;

class TestGradientLaw final : public hbird::LearningLaw {
 public:
  explicit TestGradientLaw(const LawConfig& config)
      : beta_(config.Number("beta")) {
    if (beta_ > 1e6) {
      throw hbird::ConfigError(
          "law.settings.beta: expected a step size <= 1e6, got " +
          std::to_string(beta_));
    }
  }
  static LawDescription Info() {
    return {"test-gradient",
            "u += beta G^T e through the plugin boundary's operators",
            {{"beta", "step size, (N m / rad)^2", {0.5}, 0.0, false}}};
  }
  std::vector<std::string> Reset(const LiftedModel& model) override {
    model_ = &model;
    return {"test-gradient: reset with N = " +
            std::to_string(model.num_samples())};
  }
  Eigen::VectorXd Update(const Eigen::VectorXd& u,
                         const Eigen::VectorXd& e) override {
    return u + beta_ * model_->Adjoint(e);
  }
  double last_gain() const override { return beta_; }

 private:
  double beta_;
  const LiftedModel* model_ = nullptr;
};

class TestDenseGradientLaw final : public hbird::LearningLaw {
 public:
  static constexpr bool kWantsDenseModel = true;
  explicit TestDenseGradientLaw(const LawConfig& config)
      : beta_(config.Number("beta")) {}
  static LawDescription Info() {
    return {"test-dense-gradient",
            "u += beta G^T e with the dense G handed over",
            {{"beta", "step size, (N m / rad)^2", {0.5}, 0.0, false}}};
  }
  std::vector<std::string> Reset(const LiftedModel& model) override {
    const auto& borrowed =
        dynamic_cast<const hbird::plugin::BorrowedLiftedModel&>(model);
    if (!borrowed.has_dense()) {
      throw std::runtime_error("test-dense-gradient: no dense G was given");
    }
    g_ = model.ToDense();
    return {};
  }
  Eigen::VectorXd Update(const Eigen::VectorXd& u,
                         const Eigen::VectorXd& e) override {
    return u + beta_ * (g_.transpose() * e);
  }

 private:
  double beta_;
  Eigen::MatrixXd g_;
};

class TestFaultyLaw final : public hbird::LearningLaw {
 public:
  explicit TestFaultyLaw(const LawConfig& config)
      : k_(config.Number("k")),
        fault_(static_cast<int>(config.Number("fault"))),
        fault_trial_(static_cast<int>(config.Number("fault_trial"))) {}
  static LawDescription Info() {
    return {"test-faulty",
            "u += k e, then fails after trial fault_trial",
            {{"k", "learning gain, N m per rad", {1.0}, 0.0, false},
             {"fault",
              "0 none, 1 wrong size, 2 NaN, 3 inf, 4 error",
              {0.0},
              -1.0,
              false},
             {"fault_trial",
              "trial after which the fault shows",
              {1.0},
              0.0,
              false}}};
  }
  std::vector<std::string> Reset(const LiftedModel&) override { return {}; }
  Eigen::VectorXd Update(const Eigen::VectorXd& u,
                         const Eigen::VectorXd& e) override {
    ++trial_;
    Eigen::VectorXd next = u + k_ * e.head(u.size());
    if (trial_ < fault_trial_) return next;
    switch (fault_) {
      case 1:
        return Eigen::VectorXd::Zero(u.size() + 1);
      case 2:
        next[1] = std::numeric_limits<double>::quiet_NaN();
        return next;
      case 3:
        next[0] = std::numeric_limits<double>::infinity();
        return next;
      case 4:
        throw std::runtime_error("test-faulty: deliberate failure");
      default:
        return next;
    }
  }

 private:
  double k_;
  int fault_;
  int fault_trial_;
  int trial_ = 0;
};

class TestPTypeLaw final : public hbird::LearningLaw {
 public:
  explicit TestPTypeLaw(const LawConfig& config)
      : gain_(config.Number("gain")),
        adjoint_(config.Number("signal") == 1.0) {}
  static LawDescription Info() {
    return {"test-p-type",
            "u += gain e or gain G^T e, a choice and an alias",
            {{"gain", "learning gain, N m per rad", {0.04}, 0.0, false},
             {"signal",
              "error: u += gain e; adjoint: u += gain G^T e",
              {1.0},
              -1e300,
              false,
              {"error", "adjoint"}}},
            {"TEST-P"}};
  }
  std::vector<std::string> Reset(const LiftedModel& model) override {
    model_ = &model;
    return {};
  }
  Eigen::VectorXd Update(const Eigen::VectorXd& u,
                         const Eigen::VectorXd& e) override {
    return u + gain_ * (adjoint_ ? model_->Adjoint(e) : e);
  }
  hbird::LawForm form() const override { return hbird::LawForm::kFixedLinear; }

 private:
  double gain_;
  bool adjoint_;
  const LiftedModel* model_ = nullptr;
};

class TestQFilteredLaw final : public hbird::LearningLaw {
 public:
  explicit TestQFilteredLaw(const LawConfig& config)
      : gain_(config.Number("gain")), q_(config.Number("q")) {}
  static LawDescription Info() {
    return {"test-q-filtered",
            "u = q (u + gain e): a Q-filtered P-type law",
            {{"gain", "learning gain, N m per rad", {0.5}, 0.0, false},
             {"q", "filter factor, dimensionless", {0.9}, 0.0, false}}};
  }
  std::vector<std::string> Reset(const LiftedModel&) override { return {}; }
  Eigen::VectorXd Update(const Eigen::VectorXd& u,
                         const Eigen::VectorXd& e) override {
    ++updates_;
    __atomic_fetch_add(&hbird_test_q_filtered_updates, 1, __ATOMIC_RELAXED);
    return q_ * (u + gain_ * e);
  }
  double last_gain() const override { return updates_; }

 private:
  double gain_;
  double q_;
  int updates_ = 0;
};

}  // namespace

HBIRD_EXPORT_LAWS(TestGradientLaw, TestDenseGradientLaw, TestFaultyLaw,
                  TestPTypeLaw, TestQFilteredLaw)
