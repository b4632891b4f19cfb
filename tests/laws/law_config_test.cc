// Settings validation: the one-line messages a scenario author sees.
#include "hbird/laws/law_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hbird/laws/law_registry.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

const std::vector<SettingSpec>& Specs() {
  static const std::vector<SettingSpec> specs = {
      {"beta", "step size", {1.0}, 0.0, false},
      {"zeta", "regulariser", {1e-8}, 0.0, false},
      {"kp", "gain per channel", {1.0}, 0.0, true},
      {"offset", "any finite number", {0.0}, -1e300, false},
      {"derived", "default from the model", {}, 0.0, false},
  };
  return specs;
}

// The message of the ConfigError `make` throws ("" if it does not throw).
template <typename Make>
std::string ErrorOf(Make make) {
  try {
    make();
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "";
}

TEST(LawConfigTest, UnknownKeyGetsTheNearestValidKey) {
  EXPECT_EQ(ErrorOf([] {
              LawConfig(Specs(), {{"bta", {1}}}, 3);
            }),
            "law.settings.bta: unknown setting (did you mean 'beta'?); valid: "
            "beta, zeta, kp, offset, derived");
  EXPECT_THAT(ErrorOf([] {
                LawConfig(Specs(), {{"zeat", {1}}}, 3);
              }),
              HasSubstr("(did you mean 'zeta'?)"));
}

TEST(LawConfigTest, PrefixIsUsedInMessages) {
  EXPECT_EQ(ErrorOf([] {
              LawConfig(Specs(), {{"beta", {-1}}}, 3, "campaign.law");
            }),
            "campaign.law.beta: expected a number > 0, got -1");
}

TEST(LawConfigTest, OutOfRangeValueIsRejectedWithItsKey) {
  EXPECT_EQ(ErrorOf([] {
              LawConfig(Specs(), {{"beta", {-1}}}, 3);
            }),
            "law.settings.beta: expected a number > 0, got -1");
  EXPECT_EQ(ErrorOf([] {
              LawConfig(Specs(), {{"zeta", {0}}}, 3);
            }),
            "law.settings.zeta: expected a number > 0, got 0");
  // The bound is exclusive but anything above it passes.
  EXPECT_EQ(ErrorOf([] { LawConfig(Specs(), {{"zeta", {1e-300}}}, 3); }), "");
}

TEST(LawConfigTest, NonFiniteValuesAreRejected) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ErrorOf([&] {
              LawConfig(Specs(), {{"beta", {nan}}}, 3);
            }),
            "law.settings.beta: expected a number > 0, got nan");
  EXPECT_EQ(ErrorOf([&] {
              LawConfig(Specs(), {{"offset", {inf}}}, 3);
            }),
            "law.settings.offset: expected a finite number, got inf");
}

TEST(LawConfigTest, PerChannelElementErrorsNameTheIndex) {
  EXPECT_EQ(ErrorOf([] {
              LawConfig(Specs(), {{"kp", {1, -2, 3}}}, 3);
            }),
            "law.settings.kp[1]: expected a number > 0, got -2");
}

TEST(LawConfigTest, ScalarBroadcastsToEveryChannel) {
  const LawConfig config(Specs(), {{"kp", {2.5}}}, 3);
  EXPECT_EQ(config.PerChannel("kp"), Eigen::Vector3d(2.5, 2.5, 2.5));
  // A scalar setting read per channel broadcasts too.
  EXPECT_EQ(config.PerChannel("beta"), Eigen::Vector3d(1, 1, 1));
}

TEST(LawConfigTest, OneValuePerChannelIsKept) {
  const LawConfig config(Specs(), {{"kp", {1, 2, 3}}}, 3);
  EXPECT_EQ(config.PerChannel("kp"), Eigen::Vector3d(1, 2, 3));
}

TEST(LawConfigTest, WrongCountIsRejected) {
  EXPECT_EQ(ErrorOf([] {
              LawConfig(Specs(), {{"kp", {1, 2}}}, 3);
            }),
            "law.settings.kp: expected 1 value or 3 (one per channel), got 2");
  EXPECT_EQ(ErrorOf([] {
              LawConfig(Specs(), {{"kp", {}}}, 3);
            }),
            "law.settings.kp: expected 1 value or 3 (one per channel), got 0");
  EXPECT_EQ(ErrorOf([] {
              LawConfig(Specs(), {{"beta", {1, 2, 3}}}, 3);
            }),
            "law.settings.beta: expected 1 value, got 3");
}

TEST(LawConfigTest, MissingKeysTakeDefaults) {
  const LawConfig config(Specs(), {{"beta", {0.25}}}, 3);
  EXPECT_EQ(config.Number("beta"), 0.25);
  EXPECT_EQ(config.Number("zeta"), 1e-8);
  EXPECT_TRUE(config.Has("zeta"));
  // No default: left to the law (derived from the model at Reset).
  EXPECT_FALSE(config.Has("derived"));
  EXPECT_THROW(config.Number("derived"), ConfigError);
  EXPECT_EQ(config.num_channels(), 3);
}

TEST(LawConfigTest, NearestKeyIsLevenshteinNearest) {
  const std::vector<std::string> names = {"p-type", "pd-type", "gradient",
                                          "gradient-optimal", "norm-optimal"};
  EXPECT_EQ(NearestKey("norm-optimel", names), "norm-optimal");
  EXPECT_EQ(NearestKey("gradient-optimel", names), "gradient-optimal");
  EXPECT_EQ(NearestKey("pd_type", names), "pd-type");
  // Ties go to the first candidate listed ("pdtype" is 1 edit from both).
  EXPECT_EQ(NearestKey("pdtype", names), "p-type");
  EXPECT_EQ(NearestKey("x", {}), "");
}

TEST(LawConfigTest, RegistryValidatesEachLawsSettings) {
  const LawRegistry registry = LawRegistry::Builtin();
  EXPECT_EQ(ErrorOf([&] {
              registry.Create("gradient", {{"bta", {1}}}, 3);
            }),
            "law.settings.bta: unknown setting (did you mean 'beta'?); valid: "
            "beta, beta_relative");
  EXPECT_EQ(ErrorOf([&] {
              registry.Create("norm-optimal", {{"r", {1, 2}}}, 3);
            }),
            "law.settings.r: expected 1 value or 3 (one per channel), got 2");
  EXPECT_EQ(ErrorOf([&] {
              registry.Create("norm-optimal", {{"solver", {0.5}}}, 3);
            }),
            "law.settings.solver: expected one of dense, riccati, got 0.5");
  EXPECT_EQ(ErrorOf([&] {
              registry.Create("p-type", {{"kp", {-3}}}, 3);
            }),
            "law.settings.kp: expected a number > 0, got -3");
  EXPECT_NE(registry.Create("pd-type", {{"kp", {1, 2, 3}}}, 3), nullptr);
}

TEST(LawConfigTest, EverySettingHasADescriptionWithUnitsAndAValidDefault) {
  const LawRegistry registry = LawRegistry::Builtin();
  for (const LawInfo& info : registry.laws()) {
    EXPECT_FALSE(info.summary.empty()) << info.name;
    for (const SettingSpec& spec : info.settings) {
      EXPECT_FALSE(spec.description.empty()) << info.name << "." << spec.key;
      for (double value : spec.default_value) {
        EXPECT_GT(value, spec.min_exclusive) << info.name << "." << spec.key;
      }
    }
    // Defaults alone must make a usable law.
    EXPECT_NE(info.create(LawConfig(info.settings, {}, 3)), nullptr)
        << info.name;
  }
}

}  // namespace
}  // namespace hbird

namespace hbird {
namespace {

TEST(LawRegistryTest, ThePapersNamesFindTheirLaws) {
  const LawRegistry registry = LawRegistry::Builtin();
  ASSERT_NE(registry.Find("G-ILC"), nullptr);
  EXPECT_EQ(registry.Find("G-ILC"), registry.Find("gradient-optimal"));
  EXPECT_EQ(registry.Find("NO-ILC"), registry.Find("norm-optimal"));
  EXPECT_EQ(registry.Find("no-ilc"), nullptr);  // names are exact
  // An alias is taken like a name: no law may register it.
  LawRegistry clash = LawRegistry::Builtin();
  LawInfo info = *registry.Find("p-type");
  info.name = "NO-ILC";
  info.aliases.clear();
  EXPECT_THROW(clash.Register(info), std::invalid_argument);
}

TEST(LawConfigTest, AChoiceTakesTheIndexOfOneOfItsWords) {
  const std::vector<SettingSpec> specs = {
      {"mode", "how", {0.0}, -1.0, false, {"a", "b", "c"}}};
  EXPECT_EQ(LawConfig(specs, {{"mode", {2}}}, 3).Number("mode"), 2.0);
  for (double bad : {3.0, -1.0, 1.5}) {
    EXPECT_THROW(LawConfig(specs, {{"mode", {bad}}}, 3), ConfigError) << bad;
  }
}

}  // namespace
}  // namespace hbird
