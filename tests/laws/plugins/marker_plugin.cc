// Test fixture: a plugin whose constructor leaves a mark, so a test sees
// whether hbird opened it at all (a constructor runs inside dlopen, before
// any registration function is called). It appends a line to the file named
// by HBIRD_TEST_PLUGIN_MARKER and registers one law, test-marker (u += e).
#include <cstdio>
#include <cstdlib>

#include "hbird/laws/plugin_adapter.h"

namespace {

__attribute__((constructor)) void LeaveMark() {
  const char* path = std::getenv("HBIRD_TEST_PLUGIN_MARKER");
  if (path == nullptr) return;
  if (std::FILE* file = std::fopen(path, "a")) {
    std::fputs("constructor ran\n", file);
    std::fclose(file);
  }
}

class MarkerLaw final : public hbird::LearningLaw {
 public:
  explicit MarkerLaw(const hbird::LawConfig&) {}
  static hbird::LawDescription Info() {
    return {"test-marker", "u += e, from a plugin that marks its loading", {}};
  }
  std::vector<std::string> Reset(const hbird::LiftedModel&) override {
    return {};
  }
  Eigen::VectorXd Update(const Eigen::VectorXd& u,
                         const Eigen::VectorXd& e) override {
    return u + e.head(u.size());
  }
};

}  // namespace

HBIRD_EXPORT_LAWS(MarkerLaw)
