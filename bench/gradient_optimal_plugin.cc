// The built-in gradient-optimal law compiled into a plugin through the
// adapter (as "plugin-gradient-optimal"), so the benchmark can compare a
// campaign with the law behind the C boundary to the same law built in.
#include "hbird/laws/gradient_optimal_law.h"
#include "hbird/laws/plugin_adapter.h"

namespace {

class PluginGradientOptimalLaw final : public hbird::LearningLaw {
 public:
  explicit PluginGradientOptimalLaw(const hbird::LawConfig& config)
      : law_(config) {}
  static hbird::LawDescription Info() {
    hbird::LawDescription description = hbird::GradientOptimalLaw::Info();
    description.name = "plugin-gradient-optimal";
    description.aliases.clear();  // the built-in law keeps "G-ILC"
    return description;
  }
  std::vector<std::string> Reset(const hbird::LiftedModel& model) override {
    return law_.Reset(model);
  }
  Eigen::VectorXd Update(const Eigen::VectorXd& input,
                         const Eigen::VectorXd& error) override {
    return law_.Update(input, error);
  }
  double last_gain() const override { return law_.last_gain(); }

 private:
  hbird::GradientOptimalLaw law_;
};

}  // namespace

HBIRD_EXPORT_LAWS(PluginGradientOptimalLaw)
