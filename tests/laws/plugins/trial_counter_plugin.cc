// Test fixture: a plugin law that keeps state of its own between updates,
// state the plugin ABI has no way to hand to hbird:
//   test-counting   u_{k+1} = u_k + (beta / k) G^T e_k + m (u_k - u_{k-1})
// where k counts the law's own updates since Reset and u_{k-1} is the input
// of its previous update. A host that rebuilt the law between trials without
// replaying its history would restart k at 1 and lose u_{k-1}, so learning
// through `hbird learn` would drift from the in-process campaign.
#include "hbird/laws/plugin_adapter.h"

namespace {

using hbird::LawConfig;
using hbird::LawDescription;
using hbird::LiftedModel;

class TrialCountingLaw final : public hbird::LearningLaw {
 public:
  explicit TrialCountingLaw(const LawConfig& config)
      : beta_(config.Number("beta")), momentum_(config.Number("momentum")) {}
  static LawDescription Info() {
    return {
        "test-counting",
        "u += (beta / k) G^T e + momentum (u_k - u_{k-1}), k its own count",
        {{"beta", "step size of update 1, (N m / rad)^2", {0.02}, 0.0, false},
         {"momentum",
          "weight of the last change of input",
          {0.3},
          0.0,
          false}}};
  }
  std::vector<std::string> Reset(const LiftedModel& model) override {
    model_ = &model;
    updates_ = 0;
    previous_input_.resize(0);
    return {};
  }
  Eigen::VectorXd Update(const Eigen::VectorXd& u,
                         const Eigen::VectorXd& e) override {
    ++updates_;
    Eigen::VectorXd next = u + (beta_ / updates_) * model_->Adjoint(e);
    if (previous_input_.size() == u.size()) {
      next += momentum_ * (u - previous_input_);
    }
    previous_input_ = u;
    return next;
  }
  double last_gain() const override { return beta_ / updates_; }
  hbird::LawForm form() const override {
    return hbird::LawForm::kOther;  // it keeps state: no fixed map
  }

 private:
  double beta_;
  double momentum_;
  const LiftedModel* model_ = nullptr;
  int updates_ = 0;
  Eigen::VectorXd previous_input_;
};

}  // namespace

HBIRD_EXPORT_LAWS(TrialCountingLaw)
