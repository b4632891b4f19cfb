// Law plugins: loading, the C boundary both ways (a plugin's law must give
// what the same mathematics gives built in), and every way a plugin can be
// broken, each a ConfigError or PluginError of one line.
#include <dlfcn.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "hbird/base/sha256.h"
#include "hbird/ilc/analytic_model.h"
#include "hbird/ilc/lifted_model.h"
#include "hbird/laws/law_registry.h"
#include "hbird/laws/plugin_law.h"
#include "hbird/laws/plugin_loader.h"
#include "hbird/laws/predicted_convergence.h"
#include "tests/support/random_normal.h"
#include "tests/support/temp_dir.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

namespace fs = std::filesystem;

// The stand's PD-stabilised axes over 40 samples: a realistic, small G.
StateSpaceLiftedModel SmallStandModel() {
  PdGains gains;
  gains.kp_nm_per_rad = {0.5, 0.5, 0.8};
  gains.kd_nms_per_rad = {0.05, 0.05, 0.08};
  const DiscreteLinearModel model =
      AnalyticAttitudeModel(AnalyticStandParameters{}, gains, 0.001, 0.01,
                            AnalyticDiscretisation::kZeroOrderHold);
  return StateSpaceLiftedModel(model, 40, RelativeDegrees(model));
}

// The ConfigError message of loading `path` (empty if it loads).
std::string LoadError(const std::string& path, LawRegistry& registry) {
  try {
    LoadLawPlugin(path, registry);
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "";
}

// The test-q-filtered fixture's count of updates (the plugin is loaded).
const int* QFilteredUpdates() {
  void* handle = dlopen(HBIRD_TEST_LAWS_PLUGIN, RTLD_NOW | RTLD_NOLOAD);
  if (handle == nullptr) return nullptr;
  const void* symbol = dlsym(handle, "hbird_test_q_filtered_updates");
  dlclose(handle);  // the registry keeps its own reference
  return static_cast<const int*>(symbol);
}

class PluginTest : public ::testing::Test {
 protected:
  void SetUp() override { root_ = temp_.path(); }

  // The first update of `name` from u = 0 on `model`.
  static Eigen::VectorXd FirstStep(
      const LawRegistry& registry, const std::string& name,
      const std::map<std::string, std::vector<double>>& settings,
      const LiftedModel& model, const Eigen::VectorXd& error) {
    auto law = registry.Create(name, settings, 3);
    law->Reset(model);
    return law->Update(Eigen::VectorXd::Zero(model.input_size()), error);
  }

  ::hbird::testing::TemporaryDirectory temp_{"hbird_plugin_"};
  fs::path root_;
  LawRegistry registry_ = LawRegistry::Builtin();
};

TEST_F(PluginTest, LoadsLawsWithSettingsAndRecordsTheFileHash) {
  LoadLawPlugin(HBIRD_TEST_LAWS_PLUGIN, registry_);
  const LawInfo* info = registry_.Find("test-gradient");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->origin, fs::path(HBIRD_TEST_LAWS_PLUGIN).string());
  ASSERT_EQ(info->settings.size(), 1u);
  EXPECT_EQ(info->settings[0].key, "beta");
  EXPECT_EQ(info->settings[0].description, "step size, (N m / rad)^2");
  EXPECT_EQ(info->settings[0].default_value, std::vector<double>{0.5});
  EXPECT_NE(registry_.Find("test-faulty"), nullptr);
  // The built-in laws stay, and loading the same file again changes nothing.
  EXPECT_NE(registry_.Find("norm-optimal"), nullptr);
  const std::size_t count = registry_.laws().size();
  LoadLawPlugin(HBIRD_TEST_LAWS_PLUGIN, registry_);
  EXPECT_EQ(registry_.laws().size(), count);

  ASSERT_EQ(registry_.plugins().size(), 1u);
  std::ifstream in(HBIRD_TEST_LAWS_PLUGIN, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  EXPECT_EQ(registry_.plugins()[0].sha256, Sha256Hex(bytes.str()));
  EXPECT_EQ(registry_.plugins()[0].law_names,
            (std::vector<std::string>{"test-gradient", "test-dense-gradient",
                                      "test-faulty", "test-p-type",
                                      "test-q-filtered"}));
}

// G^T e computed in the plugin through hbird's callbacks, and from the dense
// matrix handed over, must both equal the built-in gradient law's step.
TEST_F(PluginTest, PluginGradientStepEqualsTheBuiltInOne) {
  LoadLawPlugin(HBIRD_TEST_LAWS_PLUGIN, registry_);
  const StateSpaceLiftedModel g = SmallStandModel();
  const Eigen::VectorXd e = testing::RandomNormalVector(g.output_size(), 7);
  const std::map<std::string, std::vector<double>> beta = {{"beta", {300.0}}};
  const Eigen::VectorXd built_in = FirstStep(registry_, "gradient", beta, g, e);
  ASSERT_GT(built_in.norm(), 0.0);
  const Eigen::VectorXd via_operators =
      FirstStep(registry_, "test-gradient", beta, g, e);
  const Eigen::VectorXd via_dense =
      FirstStep(registry_, "test-dense-gradient", beta, g, e);
  EXPECT_LT((via_operators - built_in).norm(), 1e-12 * built_in.norm());
  EXPECT_LT((via_dense - built_in).norm(), 1e-12 * built_in.norm());
}

TEST_F(PluginTest, ResetWarningsAndGainCrossTheBoundary) {
  LoadLawPlugin(HBIRD_TEST_LAWS_PLUGIN, registry_);
  const StateSpaceLiftedModel g = SmallStandModel();
  auto law = registry_.Create("test-gradient", {{"beta", {2.5}}}, 3);
  EXPECT_EQ(law->Reset(g),
            std::vector<std::string>{"test-gradient: reset with N = 40"});
  EXPECT_EQ(law->last_gain(), 2.5);
  // It declares no form: never predicted as u + L e.
  EXPECT_EQ(law->form(), LawForm::kOther);
}

TEST_F(PluginTest, RejectedSettingIsAConfigErrorNamingTheKey) {
  LoadLawPlugin(HBIRD_TEST_LAWS_PLUGIN, registry_);
  try {
    registry_.Create("test-gradient", {{"beta", {1e7}}}, 3);
    FAIL() << "beta = 1e7 must be rejected";
  } catch (const ConfigError& error) {
    EXPECT_STREQ(error.what(),
                 "law.settings.beta: expected a step size <= 1e6, got "
                 "10000000.000000");
  }
  // hbird's own checks come first: unknown keys and ranges.
  EXPECT_THROW(registry_.Create("test-gradient", {{"betta", {1.0}}}, 3),
               ConfigError);
  EXPECT_THROW(registry_.Create("test-gradient", {{"beta", {-1.0}}}, 3),
               ConfigError);
}

// Each faulty update is one PluginError naming the law, its file and trial.
TEST_F(PluginTest, FaultyUpdatesAreOneLineErrors) {
  LoadLawPlugin(HBIRD_TEST_LAWS_PLUGIN, registry_);
  const StateSpaceLiftedModel g = SmallStandModel();
  const Eigen::VectorXd e = testing::RandomNormalVector(g.output_size(), 3);
  const std::string prefix = "plugin law 'test-faulty' (" +
                             std::string(HBIRD_TEST_LAWS_PLUGIN) + "): ";
  const std::vector<std::pair<double, std::string>> cases = {
      {1, "update after trial 2 returned 121 numbers, expected 120 (N m)"},
      {2,
       "update after trial 2 returned a non-finite value (nan) at element 1 "
       "(sample 0, input 1)"},
      {3,
       "update after trial 2 returned a non-finite value (inf) at element 0 "
       "(sample 0, input 0)"},
      {4, "update after trial 2 failed: test-faulty: deliberate failure"}};
  for (const auto& [fault, message] : cases) {
    auto law = registry_.Create(
        "test-faulty", {{"fault", {fault}}, {"fault_trial", {2.0}}}, 3);
    law->Reset(g);
    Eigen::VectorXd u = law->Update(Eigen::VectorXd::Zero(120), e);
    EXPECT_TRUE(u.isApprox(e));  // trial 1 is still fine: u = k e, k = 1
    try {
      law->Update(u, e);
      ADD_FAILURE() << "fault " << fault << " was not reported";
    } catch (const PluginError& error) {
      EXPECT_EQ(error.what(), prefix + message);
    }
  }
}

TEST_F(PluginTest, MissingFileAndNonLibraryAreOneLineConfigErrors) {
  const std::string missing = (root_ / "absent.so").string();
  EXPECT_EQ(LoadError(missing, registry_), missing + ": plugin file not found");
  const std::string text = (root_ / "text.so").string();
  std::ofstream(text) << "not a shared library\n";
  const std::string error = LoadError(text, registry_);
  EXPECT_EQ(error.rfind(text + ": not a loadable shared library (", 0), 0u)
      << error;
  EXPECT_THAT(error, Not(HasSubstr("\n")));
  EXPECT_EQ(LoadError(root_.string(), registry_),
            root_.string() + ": a plugin must be a file");
}

TEST_F(PluginTest, LibraryWithoutRegistrationFunctionIsRejected) {
  EXPECT_EQ(LoadError(HBIRD_TEST_NO_SYMBOL_PLUGIN, registry_),
            std::string(HBIRD_TEST_NO_SYMBOL_PLUGIN) +
                ": no hbird_register_laws function: not an hbird law plugin "
                "(see hbird/laws/plugin_abi.h)");
}

TEST_F(PluginTest, DifferentAbiVersionNamesBothVersions) {
  EXPECT_EQ(LoadError(HBIRD_TEST_ABI_MISMATCH_PLUGIN, registry_),
            std::string(HBIRD_TEST_ABI_MISMATCH_PLUGIN) +
                ": built for plugin ABI version 3, but this hbird loads "
                "versions 1 to 2 (build the plugin against this hbird's "
                "plugin_abi.h)");
  EXPECT_TRUE(registry_.plugins().empty());
}

TEST_F(PluginTest, NameClashesWithBuiltInOrAnotherPluginAreRejected) {
  EXPECT_EQ(LoadError(HBIRD_TEST_BUILTIN_CLASH_PLUGIN, registry_),
            std::string(HBIRD_TEST_BUILTIN_CLASH_PLUGIN) +
                ": law 'norm-optimal' clashes with the built-in law "
                "'norm-optimal'");
  LoadLawPlugin(HBIRD_TEST_LAWS_PLUGIN, registry_);
  // The same library under another name: its laws are taken already.
  const std::string copy = (root_ / "copy.so").string();
  fs::copy_file(HBIRD_TEST_LAWS_PLUGIN, copy);
  EXPECT_EQ(LoadError(copy, registry_),
            copy +
                ": law 'test-gradient' clashes with the law 'test-gradient' "
                "in " +
                std::string(HBIRD_TEST_LAWS_PLUGIN));
  EXPECT_EQ(registry_.plugins().size(), 1u);  // nothing half-registered
}

// ABI 2 carries what a built-in law's description has: the choice words and
// the aliases come out of the adapter exactly as Info() wrote them.
TEST_F(PluginTest, ChoicesAndAliasesCrossTheBoundary) {
  LoadLawPlugin(HBIRD_TEST_LAWS_PLUGIN, registry_);
  const LawInfo* info = registry_.Find("TEST-P");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->name, "test-p-type");
  EXPECT_EQ(info->aliases, std::vector<std::string>{"TEST-P"});
  ASSERT_EQ(info->settings.size(), 2u);
  EXPECT_EQ(info->settings[1].key, "signal");
  EXPECT_EQ(info->settings[1].choices,
            (std::vector<std::string>{"error", "adjoint"}));
  EXPECT_EQ(info->settings[1].default_value, std::vector<double>{1.0});
  // The word's index reaches the law: error (0) steps by gain e, adjoint
  // (1) by gain G^T e.
  const StateSpaceLiftedModel g = SmallStandModel();
  const Eigen::VectorXd e = testing::RandomNormalVector(g.output_size(), 11);
  const Eigen::VectorXd by_error =
      FirstStep(registry_, "TEST-P", {{"signal", {0.0}}}, g, e);
  const Eigen::VectorXd by_adjoint =
      FirstStep(registry_, "test-p-type", {{"signal", {1.0}}}, g, e);
  EXPECT_LT((by_error - 0.04 * e).norm(), 1e-15 * e.norm());
  EXPECT_LT((by_adjoint - 0.04 * g.Adjoint(e)).norm(),
            1e-12 * by_adjoint.norm());
  // A number that is no word's index fails as for a built-in choice.
  try {
    registry_.Create("test-p-type", {{"signal", {2.0}}}, 3);
    FAIL() << "signal = 2 must be rejected";
  } catch (const ConfigError& error) {
    EXPECT_STREQ(error.what(),
                 "law.settings.signal: expected one of error, adjoint, got 2");
  }
}

// The declared form crosses per instance; a law that declares none is not
// predicted as u + L e, and planning the prediction never calls it.
TEST_F(PluginTest, DeclaredFormDecidesThePrediction) {
  LoadLawPlugin(HBIRD_TEST_LAWS_PLUGIN, registry_);
  const StateSpaceLiftedModel g = SmallStandModel();
  const Eigen::VectorXd e = testing::RandomNormalVector(g.output_size(), 5);

  auto linear = registry_.Create("test-p-type", {}, 3);
  EXPECT_EQ(linear->form(), LawForm::kFixedLinear);
  linear->Reset(g);
  const LinearPrediction planned =
      PlanLinearPrediction(std::move(linear), "test-p-type", g, e);
  ASSERT_NE(planned.law, nullptr);
  EXPECT_FALSE(planned.frozen);
  EXPECT_TRUE(planned.skipped.empty());

  auto filtered = registry_.Create("test-q-filtered", {}, 3);
  filtered->Reset(g);
  const int* updates = QFilteredUpdates();
  ASSERT_NE(updates, nullptr);
  const int updates_before = *updates;
  EXPECT_EQ(filtered->form(), LawForm::kOther);
  const LinearPrediction skipped =
      PlanLinearPrediction(std::move(filtered), "test-q-filtered", g, e);
  EXPECT_EQ(skipped.law, nullptr);
  EXPECT_EQ(skipped.skipped,
            "law 'test-q-filtered' does not declare itself a fixed linear map "
            "u_(k+1) = u_k + L e_k, so it is not predicted as one");
  EXPECT_EQ(*updates, updates_before);  // planning never called the law
}

// Why the default matters: u + L e with L e = Update(0, e) would predict a
// Q-filtered law wrongly. On a linear plant its true error sequence (the
// law run in closed loop) differs from the u + L e iteration.
TEST_F(PluginTest, AQFilteredLawIsNotUPlusLe) {
  LoadLawPlugin(HBIRD_TEST_LAWS_PLUGIN, registry_);
  const StateSpaceLiftedModel g = SmallStandModel();
  const Eigen::VectorXd r = testing::RandomNormalVector(g.output_size(), 9);
  auto law = registry_.Create("test-q-filtered", {}, 3);
  law->Reset(g);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(g.input_size());
  for (int k = 0; k < 5; ++k) u = law->Update(u, r - g.Apply(u));
  EXPECT_EQ(law->last_gain(), 5.0);  // the fixture counts its updates
  auto probe = registry_.Create("test-q-filtered", {}, 3);
  probe->Reset(g);
  const ContractionPrediction as_u_plus_le =
      PredictContraction(*probe, g, r, 6, /*with_spectrum=*/false);
  const double truth = (r - g.Apply(u)).norm() / r.norm();
  EXPECT_GT(std::abs(as_u_plus_le.final_ratio - truth), 0.01 * truth)
      << "u + L e " << as_u_plus_le.final_ratio << ", closed loop " << truth;
}

// A plugin built against the frozen version-1 header still loads and runs;
// version 1 could not declare a form, so its law is kOther.
TEST_F(PluginTest, VersionOnePluginStillLoads) {
  LoadLawPlugin(HBIRD_TEST_V1_PLUGIN, registry_);
  const LawInfo* info = registry_.Find("v1-scale");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->summary, "u += k e, a version-1 plugin");
  EXPECT_TRUE(info->aliases.empty());
  ASSERT_EQ(info->settings.size(), 1u);
  EXPECT_EQ(info->settings[0].key, "k");
  EXPECT_EQ(info->settings[0].default_value, std::vector<double>{0.5});
  EXPECT_EQ(info->settings[0].min_exclusive, 0.0);
  EXPECT_TRUE(info->settings[0].choices.empty());
  const StateSpaceLiftedModel g = SmallStandModel();
  const Eigen::VectorXd e = testing::RandomNormalVector(g.output_size(), 13);
  auto law = registry_.Create("v1-scale", {{"k", {0.25}}}, 3);
  EXPECT_EQ(law->form(), LawForm::kOther);
  law->Reset(g);
  const Eigen::VectorXd u = testing::RandomNormalVector(g.input_size(), 17);
  EXPECT_LT((law->Update(u, e) - (u + 0.25 * e)).norm(), 1e-15 * u.norm());
  EXPECT_EQ(law->last_gain(), 0.25);
}

// A version-2 plugin in C from hbird_default_law / hbird_default_setting:
// the fields it sets arrive, those it leaves take hbird's defaults.
TEST_F(PluginTest, CPluginFromTheDefaults) {
  LoadLawPlugin(HBIRD_TEST_C_V2_PLUGIN, registry_);
  const LawInfo* info = registry_.Find("C-SCALE");
  ASSERT_NE(info, nullptr);
  EXPECT_EQ(info->name, "c-scale");
  ASSERT_EQ(info->settings.size(), 2u);
  EXPECT_EQ(info->settings[1].choices,
            (std::vector<std::string>{"plain", "doubled"}));
  EXPECT_EQ(info->settings[1].min_exclusive, -1e300);  // the default
  const StateSpaceLiftedModel g = SmallStandModel();
  const Eigen::VectorXd e = testing::RandomNormalVector(g.output_size(), 19);
  auto doubled = registry_.Create("c-scale", {{"mode", {1.0}}}, 3);
  EXPECT_EQ(doubled->form(), LawForm::kFixedLinear);
  doubled->Reset(g);
  EXPECT_LT((doubled->Update(Eigen::VectorXd::Zero(120), e) - 1.0 * e).norm(),
            1e-15 * e.norm());  // 2 k e, k = 0.5

  const LawInfo* bare = registry_.Find("c-bare");
  ASSERT_NE(bare, nullptr);
  EXPECT_TRUE(bare->settings.empty());
  EXPECT_TRUE(bare->aliases.empty());
  EXPECT_EQ(bare->summary, "");
  auto law = registry_.Create("c-bare", {}, 3);
  EXPECT_EQ(law->form(), LawForm::kOther);    // no form callback
  EXPECT_TRUE(std::isnan(law->last_gain()));  // no last_gain callback
}

TEST_F(PluginTest, TableNotFromTheDefaultsIsRefusedWithItsSize) {
  EXPECT_EQ(LoadError(HBIRD_TEST_BAD_TABLE_PLUGIN, registry_),
            std::string(HBIRD_TEST_BAD_TABLE_PLUGIN) +
                ": a law table has struct_size 8, expected at least " +
                std::to_string(offsetof(hbird_law, form) + sizeof(void*)) +
                " (start it from hbird_default_law)");
  EXPECT_TRUE(registry_.plugins().empty());
}

}  // namespace
}  // namespace hbird
