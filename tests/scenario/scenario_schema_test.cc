// The schema table against its archives: the key list covers what the
// emitter writes, the listed defaults are what the reader gives, the
// disturbance type table agrees with the settings' fields, and the resolved
// YAML is a fixed point.
#include "hbird/scenario/scenario_schema.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "hbird/scenario/disturbance_types.h"
#include "hbird/scenario/scenario_file.h"
#include "hbird/scenario/scenario_keys.h"
#include "hbird/scenario/yaml_scalars.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_support.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

namespace fs = std::filesystem;

class ScenarioSchemaTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = temp_.path();
    fs::create_directories(root_ / "models");
    std::ofstream(root_ / "models/hummingbird_stand.xml") << "<mujoco/>\n";
    path_ = (root_ / "scenarios/s.yaml").string();
    fs::create_directories(root_ / "scenarios");
  }

  Scenario Parse(const std::string& text,
                 const std::vector<std::string>& overrides = {}) {
    return ParseScenario(text, path_, testing::BuiltinLaws(), overrides);
  }

  // One disturbance of every type, with values other than the defaults.
  std::string EveryDisturbance() const {
    return R"(
disturbances:
  - {type: paper_gust, scale_nm: 0.007, frame: world}
  - {type: rectangular_gust, force_n: [0.1, 0, 0], application_point_m: [0, 0.1, 0], start_s: 1.5, duration_s: 0.25}
  - {type: one_minus_cosine, peak_wind_mps: [0, 6, 0], start_s: 3, ramp_s: 0.5, hold_s: 0.1}
  - {type: dryden, repeating: false, severity: severe, height_m: 10, airspeed_floor_mps: 2, wind_mps: [2, 0, 0]}
  - {type: constant_wind, wind_mps: [0, 0, 1]}
render: {trials: [2, last], layout: side-by-side, camera: free}
trials: 5
events:
  - {name: calm, from_trial: 2, to_trial: 3, model: follows, set: {disturbances: [], perturbation.mass_scale: 1.5, reference.roll: {type: step, amplitude_rad: 0.1}}}
  - {from_trial: 4, reset_law: true}
)";
  }

  ::hbird::testing::TemporaryDirectory temp_{"hbird_schema_"};
  fs::path root_;
  std::string path_;
};

// Every key path in an emitted document, lists as "[]".
void CollectPaths(const YAML::Node& node, const std::string& prefix,
                  std::vector<std::string>* paths) {
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string path = prefix.empty()
                                   ? it->first.Scalar()
                                   : prefix + "." + it->first.Scalar();
      paths->push_back(path);
      CollectPaths(it->second, path, paths);
    }
  } else if (node.IsSequence()) {
    for (const YAML::Node& element : node) {
      CollectPaths(element, prefix + "[]", paths);
    }
  }
}

TEST_F(ScenarioSchemaTest, KeyListCoversEveryKeyTheEmitterWrites) {
  const Scenario scenario = Parse(EveryDisturbance());
  std::vector<std::string> emitted;
  CollectPaths(YAML::Load(EmitResolved(scenario)), "", &emitted);
  std::set<std::string> listed;
  for (const SchemaKey& key : ScenarioSchemaKeys()) listed.insert(key.path);
  ASSERT_GT(emitted.size(), 90u);  // all sections, five disturbance types
  for (const std::string& path : emitted) {
    // A law's settings belong to the law (see `hbird laws`).
    if (path.rfind("law.settings.", 0) == 0) continue;
    // So do an event's assignments: they are other keys' values.
    if (path.rfind("events[].set.", 0) == 0) continue;
    EXPECT_EQ(listed.count(path), 1u) << path;
  }
}

TEST_F(ScenarioSchemaTest, EveryListedKeyHasTypeDescriptionAndItsDefault) {
  const Scenario defaults = Parse("{}\n");
  for (const SchemaKey& key : ScenarioSchemaKeys()) {
    EXPECT_FALSE(key.type.empty()) << key.path;
    EXPECT_FALSE(key.description.empty()) << key.path;
    if (key.type == "map" || key.type == "list" ||
        key.path.find("[]") != std::string::npos ||
        key.path.rfind("reference.", 0) == 0 ||  // keys depend on the type
        key.path == "plant.model_file" || key.path == "name" ||
        key.path == "output.directory") {
      continue;  // sections, list elements and file-derived defaults
    }
    // Setting a key to its listed default changes nothing.
    EXPECT_EQ(Parse("{}\n", {key.path + "=" + key.default_value}), defaults)
        << key.path << " = " << key.default_value;
  }
}

TEST_F(ScenarioSchemaTest, NumericKeysCarryUnitsWhereTheNameSaysSo) {
  for (const SchemaKey& key : ScenarioSchemaKeys()) {
    const std::string& p = key.path;
    const bool unit_suffix =
        p.ends_with("_s") || p.ends_with("_m") || p.ends_with("_rad") ||
        p.ends_with("_nm") || p.ends_with("_n") || p.ends_with("_mps") ||
        p.ends_with("_px") || p.ends_with("_m2") || p.ends_with("_kgpm3");
    if (unit_suffix) EXPECT_FALSE(key.unit.empty()) << p;
  }
}

TEST_F(ScenarioSchemaTest, DisturbanceTypeTableMatchesTheSettingsFields) {
  std::set<std::string> fields;
  for (const SchemaKey& key : ScenarioSchemaKeys()) {
    if (key.path.rfind("disturbances[].", 0) == 0) {
      fields.insert(key.path.substr(std::string("disturbances[].").size()));
    }
  }
  std::set<std::string> taken = {"type", "repeating"};
  for (const DisturbanceType& type : DisturbanceTypes()) {
    EXPECT_EQ(FindDisturbanceType(type.name), &type);
    for (const std::string& key : type.keys) {
      EXPECT_EQ(fields.count(key), 1u) << type.name << "." << key;
      taken.insert(key);
    }
  }
  EXPECT_EQ(taken, fields);  // no field is taken by no type
  EXPECT_EQ(FindDisturbanceType("no_such"), nullptr);
}

TEST_F(ScenarioSchemaTest, EmitterWritesEachTypesKeysInTheTablesOrder) {
  const YAML::Node emitted =
      YAML::Load(EmitResolved(Parse(EveryDisturbance())))["disturbances"];
  ASSERT_EQ(emitted.size(), DisturbanceTypes().size());
  for (const YAML::Node& element : emitted) {
    std::vector<std::string> keys;
    for (auto it = element.begin(); it != element.end(); ++it) {
      keys.push_back(it->first.Scalar());
    }
    EXPECT_EQ(keys, DisturbanceKeys(element["type"].Scalar()));
  }
}

TEST_F(ScenarioSchemaTest, DisturbanceRejectsAnotherTypesKey) {
  try {
    Parse("disturbances:\n  - {type: paper_gust, wind_mps: [1, 0, 0]}\n");
    FAIL() << "accepted";
  } catch (const ScenarioError& error) {
    EXPECT_THAT(std::string(error.what()),
                HasSubstr("disturbances[0].wind_mps: unknown key 'wind_mps'"))
        << error.what();
  }
}

TEST_F(ScenarioSchemaTest, EmitParseEmitIsAFixedPointWithEveryDisturbance) {
  const Scenario first = Parse(EveryDisturbance());
  ASSERT_EQ(first.disturbances.size(), DisturbanceTypes().size());
  const std::string text = EmitResolved(first);
  const Scenario second = Parse(text);
  EXPECT_EQ(second, first);
  EXPECT_EQ(EmitResolved(second), text);
  EXPECT_EQ(second.disturbances[0].frame, TorqueFrame::kWorld);
  EXPECT_EQ(second.disturbances[3].severity, "severe");
  EXPECT_EQ(second.render.trials, (std::vector<int>{2, kLastTrial}));
  ASSERT_EQ(second.events.size(), 2u);
  EXPECT_EQ(second.events[0].set.size(), 3u);
  EXPECT_EQ(second.events[0].model, EventModel::kFollows);
  EXPECT_EQ(second.events[1].name, "event 2");
  EXPECT_TRUE(second.events[1].reset_law);
}

TEST(YamlScalarsTest, NumbersAreExactAndOnlyPlainScalarsAreNumbers) {
  EXPECT_EQ(ParseDouble(YAML::Load("0.1")), 0.1);
  EXPECT_EQ(ParseDouble(YAML::Load("+2.5e-3")), 2.5e-3);
  EXPECT_EQ(ParseDouble(YAML::Load("-.inf")), -HUGE_VAL);
  EXPECT_EQ(ParseDouble(YAML::Load("\"0.1\"")), std::nullopt);
  EXPECT_EQ(ParseDouble(YAML::Load("0.1x")), std::nullopt);
  EXPECT_EQ(ParseInteger<long long>(YAML::Load("+7")), 7);
  EXPECT_EQ(ParseInteger<long long>(YAML::Load("1e3")), std::nullopt);
  EXPECT_EQ(ParseInteger<long long>(YAML::Load("2.0")), std::nullopt);
  EXPECT_EQ(ParseInteger<std::uint64_t>(YAML::Load("-1")), std::nullopt);
  EXPECT_EQ(ParseBool(YAML::Load("yes")), std::nullopt);
  EXPECT_EQ(ParseBool(YAML::Load("False")), false);
}

}  // namespace
}  // namespace hbird
