// A law of a loaded plugin seen as an ordinary LearningLaw: calls its C
// callbacks (plugin_abi.h) and checks everything that comes back (status,
// size, finiteness), so a broken plugin is one clear error, never a crash
// or a silently wrong input.
#ifndef HBIRD_LAWS_PLUGIN_LAW_H_
#define HBIRD_LAWS_PLUGIN_LAW_H_

#include <Eigen/Dense>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "hbird/base/error_kinds.h"
#include "hbird/ilc/lifted_model.h"
#include "hbird/laws/law_config.h"
#include "hbird/laws/learning_law.h"
#include "hbird/laws/plugin_abi.h"
#include "hbird/laws/shared_library.h"

namespace hbird {

// A plugin law failed while running (reset or update, or what it returned):
// one line naming the law and its file.
class PluginError : public RunError {
 public:
  using RunError::RunError;
};

// One law's callbacks, kept together with the library that holds them.
struct PluginLawTable {
  hbird_law callbacks{};  // its string fields are not used after loading
  std::string name;
  std::string origin;  // the plugin file
  std::shared_ptr<const SharedLibrary> library;
};

class PluginLaw final : public LearningLaw {
 public:
  // Creates an instance from the validated settings; throws ConfigError
  // ("law.settings...: ...") if the law rejects them.
  PluginLaw(std::shared_ptr<const PluginLawTable> table,
            const LawConfig& config);
  ~PluginLaw() override;
  PluginLaw(const PluginLaw&) = delete;
  PluginLaw& operator=(const PluginLaw&) = delete;

  std::vector<std::string> Reset(const LiftedModel& model) override;
  Eigen::VectorXd Update(const Eigen::VectorXd& input,
                         const Eigen::VectorXd& error) override;
  double last_gain() const override;
  // The plugin's declared form (its form callback); kOther when it has
  // none. Throws PluginError for a value that is no HBIRD_LAW_FORM_*.
  LawForm form() const override;

 private:
  [[noreturn]] void Fail(const std::string& what) const;
  std::string LawError() const;

  std::shared_ptr<const PluginLawTable> table_;
  void* instance_ = nullptr;
  const LiftedModel* model_ = nullptr;
  std::vector<int> degrees_;
  Eigen::MatrixXd dense_;  // column-major, when the law asked and it fits
  hbird_lifted_model c_model_{};
  int trials_updated_ = 0;
};

}  // namespace hbird

#endif  // HBIRD_LAWS_PLUGIN_LAW_H_
