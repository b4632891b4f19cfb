// YAML aliases bounded (yaml_document.h): a document of under 1 KB whose
// aliases expand to 9^9 nodes ("billion laughs") is refused by name before
// anything walks it, as is an alias inside its own anchor; documents whose
// aliases stay small read as before.
#include "hbird/scenario/yaml_document.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "hbird/laws/law_registry.h"
#include "hbird/scenario/scenario_error.h"
#include "hbird/scenario/scenario_file.h"
#include "tests/support/billion_laughs.h"

namespace hbird {
namespace {

using ::testing::HasSubstr;

// Nine levels of nine aliases each: 9^9 = 387,420,489 scalars expanded.
std::string BillionLaughs(const std::string& key = "description") {
  return testing::BillionLaughAnchors() + key + ": *a8\n";
}

TEST(YamlDocumentTest, BillionLaughsIsRefusedNamingTheFile) {
  const std::string text = BillionLaughs();
  ASSERT_LT(text.size(), 1024u);
  try {
    LoadYamlDocument(text, "laughs.yaml");
    FAIL() << "accepted";
  } catch (const ScenarioError& error) {
    // The bound is crossed at the sixth level (9^7 > 2^20 nodes).
    EXPECT_EQ(std::string(error.what()),
              "laughs.yaml:7:10: YAML aliases expand to more than 1048576 "
              "nodes (expected a document that stays small when its aliases "
              "are expanded)");
  }
}

// The scenario reader, --set values and the count per collection all go
// through the same bound: each of these is refused, not walked.
TEST(YamlDocumentTest, EveryScenarioEntryPointIsBounded) {
  LawRegistry registry = LawRegistry::Builtin();
  EXPECT_THROW(ParseScenario(BillionLaughs(), "s.yaml", registry),
               ScenarioError);
  // One --set value of 10 aliases of 10 aliases of ... (flow style).
  const std::string value =
      "{a: &a [x, x, x, x, x, x, x, x, x, x], b: &b [*a, *a, *a, *a, *a, "
      "*a, *a, *a, *a, *a], c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, "
      "*b], d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c], e: &e [*d, *d, "
      "*d, *d, *d, *d, *d, *d, *d, *d], f: [*e, *e, *e, *e, *e, *e, *e, "
      "*e, *e, *e, *e]}";
  try {
    ParseScenario("trials: 2\n", "s.yaml", registry, {"description=" + value});
    FAIL() << "accepted";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("--set description=", 0), 0u)
        << error.what();
    EXPECT_THAT(std::string(error.what()), HasSubstr("YAML aliases expand"))
        << error.what();
  }
}

TEST(YamlDocumentTest, AnAliasInsideItsOwnAnchorIsRefused) {
  try {
    LoadYamlDocument("a: &x [1, *x]\n", "cycle.yaml");
    FAIL() << "accepted";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(std::string(error.what()),
              "cycle.yaml:1:11: YAML alias inside its own anchor (expected a "
              "document without cycles)");
  }
}

// Aliases that stay small are YAML like any other: the expanded count of a
// document just under the bound is accepted, one node over is not.
TEST(YamlDocumentTest, TheBoundIsOnExpandedNodes) {
  const YAML::Node small = LoadYamlDocument(
      "base: &b {kp: 1, kd: 2}\nroll: *b\npitch: *b\n", "small.yaml");
  EXPECT_EQ(small["pitch"]["kd"].as<int>(), 2);
  // A list of 1024 scalars and a list of n aliases to it.
  const auto document = [](int aliases) {
    std::string text = "a: &a [";
    for (int i = 0; i < 1024; ++i) text += i ? ",0" : "0";
    text += "]\nb: [";
    for (int i = 0; i < aliases; ++i) text += i ? ",*a" : "*a";
    return text + "]\n";
  };
  // Nodes: root map 1, "a" 1, list 1 + 1024, "b" 1, list 1, n * 1025.
  const auto nodes = [](long n) { return 1 + 1 + 1025 + 1 + 1 + n * 1025; };
  long fits = 0;
  while (nodes(fits + 1) <= static_cast<long>(kMaxYamlExpandedNodes)) ++fits;
  EXPECT_NO_THROW(LoadYamlDocument(document(static_cast<int>(fits)), "f.yaml"));
  EXPECT_THROW(LoadYamlDocument(document(static_cast<int>(fits) + 1), "f.yaml"),
               ScenarioError);
}

TEST(YamlDocumentTest, MoreThanOneDocumentIsStillRefused) {
  EXPECT_THROW(LoadYamlDocument("a: 1\n---\nb: 2\n", "two.yaml"),
               ScenarioError);
  EXPECT_TRUE(LoadYamlDocument("", "empty.yaml").IsNull());
}

// yaml-cpp reads bytes that are not UTF-8 but emits each as U+FFFD, so a
// name of such bytes would become a longer, different name in the resolved
// scenario (the fuzzer's finding): refused where the text comes in, at the
// line and column of the first such byte.
TEST(YamlDocumentTest, TextThatIsNotUtf8IsRefusedAtItsFirstBadByte) {
  try {
    LoadYamlDocument("seed: 1\nname: ab\xBD\xBD\n", "latin.yaml");
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& error) {
    EXPECT_THAT(error.what(),
                ::testing::HasSubstr("latin.yaml:2:9: expected UTF-8 text, "
                                     "got the byte 0xBD"));
  }
  EXPECT_THROW(LoadYamlDocument("\xC3", "cut.yaml"), ScenarioError);
  EXPECT_EQ(LoadYamlDocument("name: caf\xC3\xA9\n", "ok.yaml")["name"].Scalar(),
            "caf\xC3\xA9");
}

}  // namespace
}  // namespace hbird
